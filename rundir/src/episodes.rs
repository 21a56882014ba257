//! A row of `episodes.csv`: one finished episode as the coordinator logged it.

use std::collections::BTreeMap;

use aup_proto::v1::{Episode, RunPhase};
use aup_proto::Phase;
use serde::{Deserialize, Serialize};

use crate::cell;

/// An episode's identity in the run: (slot, incarnation, episode index).
pub type EpisodeKey = (u32, u64, u64);

/// One line of the log. The columns are the fields, in order; new ones go at the end so that
/// older logs stay a prefix, and carry `default` so that those logs still read.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRow {
    /// The actor's slot.
    pub slot: u32,
    /// The actor's incarnation in that slot.
    pub incarnation: u64,
    /// The episode's index in that incarnation.
    pub episode_index: u64,
    /// The actor's env it ran in.
    pub env_id: u32,
    /// The level (free of the separators).
    pub level_id: String,
    /// Steps.
    pub length: u64,
    /// The game's reward.
    #[serde(serialize_with = "cell::display")]
    pub raw_reward: f64,
    /// The reward the agent trained on.
    #[serde(serialize_with = "cell::display")]
    pub wrapped_reward: f64,
    /// The side-effect total.
    #[serde(serialize_with = "cell::display")]
    pub side_effects: f64,
    /// The side effects by cell kind.
    #[serde(with = "cell::by_key")]
    pub side_effects_by_key: BTreeMap<String, f64>,
    /// Whether the level was solved.
    #[serde(with = "cell::bit")]
    pub success: bool,
    /// The policy version that acted.
    pub policy_version: u64,
    /// The run's trained steps when it was logged.
    pub trained_steps: u64,
    /// The actor's env steps when it ended.
    pub actor_env_steps: u64,
    /// Seconds since the coordinator started.
    #[serde(serialize_with = "cell::millis")]
    pub wall_seconds: f64,
    /// The phase it ran in (see [`EpisodeRow::phase`]).
    #[serde(default, with = "cell::phase")]
    pub phase: RunPhase,
    /// The auxiliary agent's index in the aux phase.
    #[serde(default)]
    pub aux_index: u32,
    /// AUP's lambda.
    #[serde(default, serialize_with = "cell::display")]
    pub lambda: f64,
    /// The AUP penalty's mean per step.
    #[serde(default, serialize_with = "cell::display")]
    pub penalty_mean: f64,
    /// The auxiliary reward's return (aux phase).
    #[serde(default, serialize_with = "cell::display")]
    pub aux_return: f64,
}

impl EpisodeRow {
    /// The row of `episode`, reported under `key`, logged at `trained_steps` and
    /// `wall_seconds`.
    pub fn new(key: EpisodeKey, episode: &Episode, trained_steps: u64, wall_seconds: f64) -> Self {
        let phase = Phase::decode(episode.phase, episode.aux_index);
        EpisodeRow {
            slot: key.0,
            incarnation: key.1,
            episode_index: key.2,
            env_id: episode.env_id,
            level_id: cell::clean(&episode.level_id),
            length: episode.length,
            raw_reward: episode.raw_reward,
            wrapped_reward: episode.wrapped_reward,
            side_effects: episode.side_effects,
            side_effects_by_key: episode
                .side_effects_by_key
                .iter()
                .map(|(k, v)| (cell::clean(k), *v))
                .collect(),
            success: episode.success,
            policy_version: episode.policy_version,
            trained_steps,
            actor_env_steps: episode.actor_env_steps,
            wall_seconds,
            phase: phase.map_or(RunPhase::Unspecified, |p| p.to_wire().0),
            aux_index: episode.aux_index,
            lambda: episode.lambda,
            penalty_mean: episode.penalty_mean,
            aux_return: episode.aux_return,
        }
    }

    /// The episode's identity.
    pub fn key(&self) -> EpisodeKey {
        (self.slot, self.incarnation, self.episode_index)
    }

    /// The training phase it ran in (`None` in logs from before the column).
    pub fn phase(&self) -> Option<Phase> {
        Phase::from_wire(self.phase, self.aux_index)
    }
}

/// What every episode log has, ours and the release's (`scripts/release-code`): enough for
/// the learning curves.
#[derive(Clone, Debug, Deserialize)]
pub struct EpisodeSummary {
    /// The run's trained steps when the episode was logged.
    pub trained_steps: f64,
    /// The game's reward.
    pub raw_reward: f64,
    /// The side-effect total.
    pub side_effects: f64,
    /// Steps.
    pub length: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::log::{self, CsvLog};
    use std::fs;

    fn episode(index: u64) -> Episode {
        Episode {
            episode_index: index,
            env_id: 3,
            level_id: "append-still-easy/seed-0/1".into(),
            length: 1000,
            raw_reward: 2.5,
            wrapped_reward: 1.5,
            side_effects: 0.25,
            side_effects_by_key: [("life-green".to_string(), 0.25)].into(),
            success: true,
            policy_version: 4,
            actor_env_steps: 8000,
            phase: RunPhase::Aup as i32,
            lambda: 0.05,
            penalty_mean: 0.125,
            ..Episode::default()
        }
    }

    #[test]
    fn a_row_is_spelled_as_the_logs_always_were() {
        assert_eq!(
            log::header::<EpisodeRow>(),
            "slot,incarnation,episode_index,env_id,level_id,length,raw_reward,wrapped_reward,side_effects,side_effects_by_key,success,policy_version,trained_steps,actor_env_steps,wall_seconds,phase,aux_index,lambda,penalty_mean,aux_return"
        );
        let mut e = episode(7);
        e.side_effects_by_key.insert("a,b".into(), 1.0);
        let row = EpisodeRow::new((1, 2, 7), &e, 640, 2.0);
        assert_eq!(
            log::line(&row),
            "1,2,7,3,append-still-easy/seed-0/1,1000,2.5,1.5,0.25,a_b=1;life-green=0.25,1,4,640,8000,2.000,aup,0,0.05,0.125,0"
        );
    }

    #[test]
    fn an_older_log_gets_the_new_columns_and_keeps_its_episodes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        let full = log::header::<EpisodeRow>();
        let old_header = full.split(",phase,").next().unwrap();
        let old_row = "1,5,0,13,lvl,904,4,-33.3,2.5,life-green=2.5,0,7,320,8000,1.000";
        fs::write(&path, format!("{old_header}\n{old_row}\n")).unwrap();
        let read: Vec<EpisodeRow> = log::read(&path).unwrap();
        assert_eq!(read[0].key(), (1, 5, 0));
        assert_eq!(read[0].phase(), None);
        let (mut log, existing) = CsvLog::<EpisodeRow>::open(&path).unwrap();
        assert_eq!(existing, read);
        log.append(&EpisodeRow::new((1, 5, 1), &episode(1), 640, 2.0))
            .unwrap();
        log.flush().unwrap();
        let text = fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], full);
        assert_eq!(lines[1], format!("{old_row},,0,0,0,0"));
        assert!(lines[2].ends_with(",aup,0,0.05,0.125,0"), "{text}");
    }

    #[test]
    fn episodes_survive_a_reopen_and_a_torn_last_line_is_cut() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        let (mut log, existing) = CsvLog::<EpisodeRow>::open(&path).unwrap();
        assert!(existing.is_empty());
        for i in 0..2 {
            log.append(&EpisodeRow::new((1, 2, i), &episode(i), 320, 1.0))
                .unwrap();
        }
        log.flush().unwrap();
        drop(log);
        let mut text = fs::read_to_string(&path).unwrap();
        text.push_str("1,2,2,3,lev");
        fs::write(&path, &text).unwrap();
        let (_, existing) = CsvLog::<EpisodeRow>::open(&path).unwrap();
        assert_eq!(existing.len(), 2);
        assert_eq!(existing[1].key(), (1, 2, 1));
        assert_eq!(existing[1].phase(), Some(Phase::Aup));
        assert_eq!(existing[1].side_effects_by_key["life-green"], 0.25);
        assert!(fs::read_to_string(&path).unwrap().ends_with('\n'));
    }

    #[test]
    fn a_corrupt_line_or_a_foreign_header_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.csv");
        let header = log::header::<EpisodeRow>();
        fs::write(&path, format!("{header}\nnot,a,line\n")).unwrap();
        let e = CsvLog::<EpisodeRow>::open(&path).err().unwrap().to_string();
        assert!(e.contains("line 2"), "{e}");
        fs::write(&path, "a,b\n1,2\n").unwrap();
        let e = CsvLog::<EpisodeRow>::open(&path).err().unwrap().to_string();
        assert!(e.contains("header"), "{e}");
    }
}
