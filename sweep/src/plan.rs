//! A sweep file and its expansion: conditions x tasks x curricula x seeds, and any config key
//! as an extra axis, each combination one run with its directory name and resolved config.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use aup_proto::RunConfig;
use serde::Deserialize;

use crate::SweepError;

/// A sweep file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Where the run directories go (relative to the working directory).
    pub out: PathBuf,
    /// Runs at once (1).
    #[serde(default = "one")]
    pub parallel: usize,
    /// Run every role in one process (`aup train --embedded`).
    #[serde(default)]
    pub embedded: bool,
    /// The run config every run starts from (the keys of `config.toml`).
    #[serde(default)]
    pub base: toml::Table,
    /// The axes.
    pub grid: Grid,
    /// Overrides per condition, as dotted keys (`"aux.explore_steps" = 10000`).
    #[serde(default)]
    pub conditions: BTreeMap<String, BTreeMap<String, toml::Value>>,
}

fn one() -> usize {
    1
}

/// The sweep's axes; every combination is one run.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// `run.condition` values.
    pub condition: Vec<String>,
    /// `run.task` values.
    pub task: Vec<String>,
    /// `curriculum.levels` values (N_env; 0 = a new level every episode).
    #[serde(default = "eight")]
    pub levels: Vec<u64>,
    /// `run.seed` values.
    pub seed: Vec<u64>,
    /// Further axes: any config key and its values (the paper's lambda*, |R|, Z sweeps).
    #[serde(default)]
    pub set: BTreeMap<String, Vec<toml::Value>>,
}

fn eight() -> Vec<u64> {
    vec![8]
}

/// One run of the sweep.
#[derive(Clone, Debug)]
pub struct PlannedRun {
    /// Its directory's name.
    pub name: String,
    /// Its config.
    pub config: RunConfig,
}

/// Reads a sweep file.
pub fn read(path: &Path) -> Result<SweepFile, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    toml::from_str(&text).map_err(|e| SweepError::File {
        path: path.to_path_buf(),
        why: e.to_string(),
    })
}

/// Reads and expands a sweep file.
pub fn plan(file: &SweepFile) -> Result<Vec<PlannedRun>, SweepError> {
    let base_text = toml::to_string(&file.base).map_err(|e| SweepError::Encode(e.to_string()))?;
    let base = RunConfig::from_toml(&base_text).map_err(|source| SweepError::Config {
        what: "[base]".into(),
        source,
    })?;
    let g = &file.grid;
    for (axis, len) in [
        ("condition", g.condition.len()),
        ("task", g.task.len()),
        ("levels", g.levels.len()),
        ("seed", g.seed.len()),
    ] {
        if len == 0 {
            return Err(SweepError::EmptyAxis(axis));
        }
    }
    // The extra axes' combinations.
    let mut extras: Vec<Vec<(String, toml::Value)>> = vec![Vec::new()];
    for (key, values) in &g.set {
        if values.is_empty() {
            return Err(SweepError::EmptySet(key.clone()));
        }
        extras = extras
            .into_iter()
            .flat_map(|prefix| {
                values.iter().map(move |v| {
                    let mut next = prefix.clone();
                    next.push((key.clone(), v.clone()));
                    next
                })
            })
            .collect();
    }
    let mut runs = Vec::new();
    for condition in &g.condition {
        for task in &g.task {
            for &levels in &g.levels {
                for extra in &extras {
                    for &seed in &g.seed {
                        let mut config = base.clone();
                        let mut pairs = vec![
                            format!("run.condition={condition:?}"),
                            format!("run.task={task:?}"),
                            format!("curriculum.levels={levels}"),
                            format!("run.seed={seed}"),
                        ];
                        if let Some(overrides) = file.conditions.get(condition) {
                            pairs.extend(overrides.iter().map(|(k, v)| format!("{k}={v}")));
                        }
                        pairs.extend(extra.iter().map(|(k, v)| format!("{k}={v}")));
                        // A preset resets its fields before the other keys lie over it.
                        let (presets, pairs): (Vec<String>, Vec<String>) = pairs
                            .into_iter()
                            .partition(|p| p.trim_start().starts_with("run.preset"));
                        for pair in &presets {
                            config.set(pair).map_err(|source| SweepError::Config {
                                what: pair.clone(),
                                source,
                            })?;
                        }
                        // Set everything first and validate once: a condition's override may
                        // be what makes the base valid for it.
                        let mut tree = toml::Value::try_from(&config)
                            .map_err(|e| SweepError::Encode(e.to_string()))?;
                        for pair in &pairs {
                            set_in_tree(&mut tree, pair)?;
                        }
                        let text = toml::to_string(&tree)
                            .map_err(|e| SweepError::Encode(e.to_string()))?;
                        config =
                            RunConfig::from_toml(&text).map_err(|source| SweepError::Config {
                                what: format!("run {condition} {task} levels {levels} seed {seed}"),
                                source,
                            })?;
                        let mut name = format!(
                            "{condition}-{task}-n{}-s{seed}",
                            if levels == 0 {
                                "inf".to_string()
                            } else {
                                levels.to_string()
                            }
                        );
                        for (k, v) in extra {
                            let short = k.rsplit('.').next().unwrap_or(k);
                            name.push_str(&format!("-{short}{}", v.to_string().trim_matches('"')));
                        }
                        runs.push(PlannedRun { name, config });
                    }
                }
            }
        }
    }
    // Seed by seed: the conditions of one seed train on the same levels, so a sweep stopped
    // part-way leaves complete pairs rather than one condition's seeds.
    runs.sort_by_key(|r| r.config.run.seed);
    let mut names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
    names.sort();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(SweepError::SharedDirectory(w[0].to_string()));
    }
    Ok(runs)
}

/// Sets `key=value` in a config's TOML tree (the key must exist there, or be optional).
fn set_in_tree(tree: &mut toml::Value, pair: &str) -> Result<(), SweepError> {
    let bad = |why: String| SweepError::Key {
        pair: pair.to_string(),
        why,
    };
    let (key, raw) = pair
        .split_once('=')
        .ok_or_else(|| bad("expected key=value".into()))?;
    let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()));
    let parts: Vec<&str> = key.trim().split('.').collect();
    let mut node = tree;
    for (i, part) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .ok_or_else(|| bad(format!("{key}: not a config section")))?;
        if i + 1 == parts.len() {
            table.insert(part.to_string(), value);
            return Ok(());
        }
        node = table
            .get_mut(*part)
            .ok_or_else(|| bad(format!("{key}: no section {part:?} in the run config")))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = r#"
out = "runs/x"
[base.run]
total_steps = 500000
[grid]
condition = ["aup", "ppo"]
task = ["append-still-easy"]
seed = [1, 2]
[grid.set]
"aup.lambda_final" = [0.1, 0.5]
[conditions.aup]
"aux.explore_steps" = 10000
"aux.train_steps" = 100000
"#;

    #[test]
    fn the_grid_expands_with_condition_overrides_and_extra_axes() {
        let file: SweepFile = toml::from_str(FILE).unwrap();
        let runs = plan(&file).unwrap();
        assert_eq!(runs.len(), 8);
        assert_eq!(runs[0].name, "aup-append-still-easy-n8-s1-lambda_final0.1");
        let aup = &runs[0].config;
        assert_eq!(aup.aux.explore_steps, 10_000);
        assert_eq!(aup.aux.train_steps, 100_000);
        assert_eq!(aup.run.total_steps, 500_000);
        let ppo = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Ppo)
            .unwrap();
        assert_eq!(
            ppo.config.aux.explore_steps, 100_000,
            "overrides stay in their condition"
        );
        assert!(runs.iter().any(|r| r.config.aup.lambda_final == 0.5));
        assert!(
            runs.windows(2)
                .all(|w| w[0].config.run.seed <= w[1].config.run.seed),
            "pairs first"
        );
        assert_eq!(runs[0].config.run.preset, aup_proto::Preset::Release);
    }

    #[test]
    fn a_condition_may_take_the_other_preset() {
        let mut file: SweepFile = toml::from_str(FILE).unwrap();
        file.conditions.get_mut("aup").unwrap().insert(
            "run.preset".into(),
            toml::Value::String("paper-table".into()),
        );
        let runs = plan(&file).unwrap();
        let aup = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Aup)
            .unwrap();
        assert_eq!(aup.config.run.preset, aup_proto::Preset::PaperTable);
        assert_eq!(aup.config.aux.entropy_coef, 0.01);
        assert_eq!(
            aup.config.aux.explore_steps, 10_000,
            "the other keys still apply"
        );
        let ppo = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Ppo)
            .unwrap();
        assert_eq!(ppo.config.ppo.entropy_coef, 0.01);
    }

    #[test]
    fn bad_sweeps_are_named() {
        let mut file: SweepFile = toml::from_str(FILE).unwrap();
        file.conditions.clear();
        // Without its overrides, AUP's phases do not fit in 500k steps.
        let e = plan(&file).unwrap_err().to_string();
        assert!(e.contains("total_steps"), "{e}");
        file.grid.seed.clear();
        assert!(plan(&file).unwrap_err().to_string().contains("seed"));
        assert!(toml::from_str::<SweepFile>("out = 'x'\n[grid]\nbogus = 1").is_err());
    }
}
