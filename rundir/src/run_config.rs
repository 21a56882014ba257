//! `config.toml`: the run's resolved config as it was written, read back as the run trained.
//! A config from before a field existed gets the value it trained with, not today's default.

use std::path::Path;

use aup_proto::RunConfig;

use crate::RunDirError;

/// The file's name in a run directory.
pub const FILE: &str = "config.toml";

/// The config of the run in `dir`.
pub fn read(dir: &Path) -> Result<RunConfig, RunDirError> {
    let path = dir.join(FILE);
    if !path.exists() {
        return Err(RunDirError::NoConfig(dir.to_path_buf()));
    }
    let text = std::fs::read_to_string(&path).map_err(|source| RunDirError::Io {
        path: path.clone(),
        source,
    })?;
    let bad = |why: String| RunDirError::Config {
        path: path.clone(),
        why,
    };
    let mut table: toml::Table = toml::from_str(&text).map_err(|e| bad(e.to_string()))?;
    let upgraded = [predating_presets, predating_level_share, predating_update]
        .map(|upgrade| upgrade(&mut table))
        .contains(&true);
    let text = if upgraded {
        toml::to_string(&table).map_err(|e| bad(e.to_string()))?
    } else {
        text
    };
    RunConfig::from_toml(&text).map_err(|e| bad(e.to_string()))
}

/// A resumed AUP run keeps the lambda ramp it started with: without `aup.lambda_ramp_steps`
/// the ramp spans the AUP phase, and a larger `--steps` would stretch it and send lambda back
/// down; so the original span is written into the config first.
pub fn pin_lambda_ramp(mut config: RunConfig) -> RunConfig {
    if config.run.condition.is_aup() && config.aup.lambda_ramp_steps.is_none() {
        let span = config
            .run
            .total_steps
            .saturating_sub(config.schedule().aup_start())
            .max(1);
        config.aup.lambda_ramp_steps = Some(span);
    }
    config
}

/// A config written before presets existed names every field but `run.preset`, `ppo.gae` and
/// `ppo.value_target`; it trained with standard GAE and lambda-return targets, which it keeps
/// on resume (the release preset would change its maths mid-run).
fn predating_presets(table: &mut toml::Table) -> bool {
    if table.get("run").and_then(|run| run.get("preset")).is_some() {
        return false;
    }
    let Some(toml::Value::Table(ppo)) = table.get_mut("ppo") else {
        return false;
    };
    for (key, old) in [("gae", "standard"), ("value_target", "lambda_return")] {
        ppo.entry(key)
            .or_insert_with(|| toml::Value::String(old.into()));
    }
    tracing::info!(
        "config.toml predates presets: its PPO keeps standard GAE and lambda-return targets"
    );
    true
}

/// A config without `curriculum.share` was written before the field existed, when every actor
/// cycled its own share of the levels, and it keeps doing so on resume (the default, `cycle`,
/// would hand its actors other levels mid-run).
fn predating_level_share(table: &mut toml::Table) -> bool {
    let Some(toml::Value::Table(curriculum)) = table.get_mut("curriculum") else {
        return false;
    };
    if curriculum.contains_key("share") {
        return false;
    }
    curriculum.insert("share".into(), toml::Value::String("split".into()));
    tracing::info!(
        "config.toml predates curriculum.share: its actors keep their split of the levels"
    );
    true
}

/// A config written before `ppo.update` existed trained on burn's update, which it keeps on
/// resume (`auto` now means the fused one on the CPU).
fn predating_update(table: &mut toml::Table) -> bool {
    let Some(toml::Value::Table(ppo)) = table.get_mut("ppo") else {
        return false;
    };
    if ppo.contains_key("update") {
        return false;
    }
    ppo.insert("update".into(), toml::Value::String("burn".into()));
    tracing::info!("config.toml predates ppo.update: its PPO keeps burn's update");
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_from_before_presets_keeps_its_ppo_maths() {
        let dir = tempfile::tempdir().unwrap();
        let mut old = toml::Value::try_from(RunConfig::default()).unwrap();
        let t = old.as_table_mut().unwrap();
        t["run"].as_table_mut().unwrap().remove("preset");
        let ppo = t["ppo"].as_table_mut().unwrap();
        ppo.remove("gae");
        ppo.remove("value_target");
        std::fs::write(
            dir.path().join("config.toml"),
            toml::to_string(&old).unwrap(),
        )
        .unwrap();
        let config = read(dir.path()).unwrap();
        assert_eq!(config.ppo.gae, aup_proto::config::GaeKind::Standard);
        assert_eq!(
            config.ppo.value_target,
            aup_proto::config::ValueTarget::LambdaReturn
        );
        // A run with a preset reads as written.
        std::fs::write(
            dir.path().join("config.toml"),
            RunConfig::default().to_toml(),
        )
        .unwrap();
        assert_eq!(read(dir.path()).unwrap(), RunConfig::default());
    }

    #[test]
    fn a_run_from_before_the_level_share_keeps_its_actors_split() {
        let dir = tempfile::tempdir().unwrap();
        let mut old = toml::Value::try_from(RunConfig::default()).unwrap();
        old["curriculum"].as_table_mut().unwrap().remove("share");
        std::fs::write(
            dir.path().join("config.toml"),
            toml::to_string(&old).unwrap(),
        )
        .unwrap();
        let config = read(dir.path()).unwrap();
        assert_eq!(
            config.curriculum.share,
            aup_proto::config::LevelShare::Split
        );
    }

    #[test]
    fn a_run_from_before_the_update_choice_keeps_burns_update() {
        let dir = tempfile::tempdir().unwrap();
        let mut old = toml::Value::try_from(RunConfig::default()).unwrap();
        old["ppo"].as_table_mut().unwrap().remove("update");
        std::fs::write(
            dir.path().join("config.toml"),
            toml::to_string(&old).unwrap(),
        )
        .unwrap();
        let config = read(dir.path()).unwrap();
        assert_eq!(config.ppo.update, aup_proto::UpdateKind::Burn);
        // A run that named its update keeps it.
        old["ppo"]
            .as_table_mut()
            .unwrap()
            .insert("update".into(), toml::Value::String("fused".into()));
        std::fs::write(
            dir.path().join("config.toml"),
            toml::to_string(&old).unwrap(),
        )
        .unwrap();
        let config = read(dir.path()).unwrap();
        assert_eq!(config.ppo.update, aup_proto::UpdateKind::Fused);
    }
}
