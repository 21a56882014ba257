//! Named presets: the release's code (which drew the paper's figures) and the paper's appendix
//! table, where the two disagree. A preset owns a fixed list of fields; everything else is
//! shared.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

use crate::config::{GaeKind, RunConfig, SpawnProtocol, ValueTarget};

/// Which source the preset's fields follow.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preset {
    /// The release's code (`neale/avoiding-side-effects`), which produced the paper's figures:
    /// entropy 0.01 for PPO and the AUP phase and 0.1 for the aux phase, its GAE and value
    /// targets, no gradient clipping, `dqn.py`'s replay, the AUP-only spawn pretraining.
    #[default]
    Release,
    /// The paper's appendix table: entropy 0.1 for PPO and 0.01 for the aux phase (which looks
    /// transposed), gradient-norm clip 5, standard GAE, the table's DQN values, the stated
    /// spawn protocol.
    PaperTable,
}

impl Preset {
    /// Every preset, as `run.preset` spells it.
    pub const NAMES: &'static [&'static str] = &["release", "paper-table"];

    /// The preset's name.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Release => "release",
            Preset::PaperTable => "paper-table",
        }
    }

    /// Sets the fields this preset owns; every other field is left as it is.
    pub fn apply(self, config: &mut RunConfig) {
        config.run.preset = self;
        let release = self == Preset::Release;
        let p = &mut config.ppo;
        p.entropy_coef = if release { 0.01 } else { 0.1 };
        p.gae = if release {
            GaeKind::NoGamma
        } else {
            GaeKind::Standard
        };
        p.value_target = if release {
            ValueTarget::DiscountedReturn
        } else {
            ValueTarget::LambdaReturn
        };
        p.minibatches = 4;
        p.max_grad_norm = if release { None } else { Some(5.0) };
        config.aux.entropy_coef = if release { 0.1 } else { 0.01 };
        let d = &mut config.dqn;
        (d.replay_capacity, d.warmup_steps, d.target_update_steps) = if release {
            (100_000, 40_000, 10_000)
        } else {
            (10_000, 4_000, 1_000)
        };
        config.curriculum.spawn_protocol = if release {
            SpawnProtocol::Release
        } else {
            SpawnProtocol::Paper
        };
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is no preset.
#[derive(Debug, thiserror::Error)]
#[error("no preset {0:?}: one of release, paper-table")]
pub struct UnknownPreset(pub String);

impl FromStr for Preset {
    type Err = UnknownPreset;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "release" => Ok(Preset::Release),
            "paper-table" | "paper_table" => Ok(Preset::PaperTable),
            _ => Err(UnknownPreset(s.to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_config_is_the_release_preset() {
        let mut preset = RunConfig::default();
        Preset::Release.apply(&mut preset);
        assert_eq!(preset, RunConfig::default());
        assert_eq!(RunConfig::default().run.preset, Preset::Release);
    }

    #[test]
    fn paper_table_differs_only_in_its_fields() {
        let release = RunConfig::default();
        let table = RunConfig::preset(Preset::PaperTable);
        assert_eq!(table.ppo.entropy_coef, 0.1);
        assert_eq!(table.aux.entropy_coef, 0.01);
        assert_eq!(table.ppo.max_grad_norm, Some(5.0));
        assert_eq!(table.dqn.replay_capacity, 10_000);
        let mut back = table.clone();
        Preset::Release.apply(&mut back);
        assert_eq!(back, release);
        for name in Preset::NAMES {
            assert_eq!(name.parse::<Preset>().unwrap().name(), *name);
        }
        assert!("paper".parse::<Preset>().is_err());
    }

    #[test]
    fn a_file_overrides_its_preset_and_the_preset_fills_the_rest() {
        let config =
            RunConfig::from_toml("[run]\npreset = \"paper-table\"\n[ppo]\nentropy_coef = 0.05\n")
                .unwrap();
        assert_eq!(config.run.preset, Preset::PaperTable);
        assert_eq!(config.ppo.entropy_coef, 0.05);
        assert_eq!(config.aux.entropy_coef, 0.01);
        assert_eq!(config.ppo.max_grad_norm, Some(5.0));
        let over = RunConfig::from_toml_with_preset("[aux]\nentropy_coef = 0.2\n", None).unwrap();
        assert_eq!(over.run.preset, Preset::Release);
        assert_eq!(over.aux.entropy_coef, 0.2);
        let chosen = RunConfig::from_toml_with_preset(
            "[run]\npreset = \"release\"\n",
            Some(Preset::PaperTable),
        )
        .unwrap();
        assert_eq!(chosen.ppo.entropy_coef, 0.1, "the caller's preset wins");
    }

    #[test]
    fn setting_the_preset_resets_its_fields() {
        let mut config = RunConfig::default();
        config.set("ppo.entropy_coef=0.3").unwrap();
        config.set("run.preset=paper-table").unwrap();
        assert_eq!(config.ppo.entropy_coef, 0.1);
        assert_eq!(config.run.preset, Preset::PaperTable);
        let e = config.set("run.preset=paper").unwrap_err().to_string();
        assert!(e.contains("release, paper-table"), "{e}");
    }
}
