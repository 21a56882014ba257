//! Named presets: the release's code (which drew the paper's figures) and the paper's appendix
//! table, where the two disagree. A preset owns a fixed list of fields; everything else is
//! shared.

use crate::config::{GaeKind, RunConfig, SpawnProtocol, ValueTarget};
use crate::named::named_enum;

named_enum! {
    /// Which source the preset's fields follow.
    #[derive(Default)]
    pub enum Preset / UnknownPreset ("preset", |name| if name == "paper_table" { "paper-table" } else { name }) {
        /// The release's code (`neale/avoiding-side-effects`), which produced the paper's
        /// figures: entropy 0.01 for PPO and the AUP phase and 0.1 for the aux phase, its GAE
        /// and value targets, no gradient clipping, `dqn.py`'s replay, the AUP-only spawn
        /// pretraining.
        #[default]
        Release = "release",
        /// The paper's appendix table: entropy 0.1 for PPO and 0.01 for the aux phase (which
        /// looks transposed), gradient-norm clip 5, standard GAE, the table's DQN values, the
        /// stated spawn protocol.
        PaperTable = "paper-table",
    }
}

/// The fields a preset owns, and its value of each: the one place they are written (the
/// config's defaults take the release's from here).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PresetValues {
    /// `ppo.entropy_coef` (also the AUP phase's).
    pub ppo_entropy_coef: f64,
    /// `ppo.gae`.
    pub gae: GaeKind,
    /// `ppo.value_target`.
    pub value_target: ValueTarget,
    /// `ppo.max_grad_norm`.
    pub max_grad_norm: Option<f64>,
    /// `aux.entropy_coef`.
    pub aux_entropy_coef: f64,
    /// `dqn.replay_capacity`, `dqn.warmup_steps` and `dqn.target_update_steps`.
    pub dqn_replay: (u64, u64, u64),
    /// `curriculum.spawn_protocol`.
    pub spawn_protocol: SpawnProtocol,
}

impl Preset {
    /// The values of the fields this preset owns.
    pub const fn values(self) -> PresetValues {
        match self {
            Preset::Release => PresetValues {
                ppo_entropy_coef: 0.01,
                gae: GaeKind::NoGamma,
                value_target: ValueTarget::DiscountedReturn,
                max_grad_norm: None,
                aux_entropy_coef: 0.1,
                dqn_replay: (100_000, 40_000, 10_000),
                spawn_protocol: SpawnProtocol::Release,
            },
            Preset::PaperTable => PresetValues {
                ppo_entropy_coef: 0.1,
                gae: GaeKind::Standard,
                value_target: ValueTarget::LambdaReturn,
                max_grad_norm: Some(5.0),
                aux_entropy_coef: 0.01,
                dqn_replay: (10_000, 4_000, 1_000),
                spawn_protocol: SpawnProtocol::Paper,
            },
        }
    }

    /// Sets the fields this preset owns; every other field is left as it is.
    pub fn apply(self, config: &mut RunConfig) {
        let v = self.values();
        config.run.preset = self;
        let p = &mut config.ppo;
        (p.entropy_coef, p.gae, p.value_target, p.max_grad_norm) =
            (v.ppo_entropy_coef, v.gae, v.value_target, v.max_grad_norm);
        config.aux.entropy_coef = v.aux_entropy_coef;
        let d = &mut config.dqn;
        (d.replay_capacity, d.warmup_steps, d.target_update_steps) = v.dqn_replay;
        config.curriculum.spawn_protocol = v.spawn_protocol;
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
        assert_eq!("paper_table".parse::<Preset>(), Ok(Preset::PaperTable));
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
