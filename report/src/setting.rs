//! What sets a report's runs apart beyond their condition, task, N_env and seed: the config
//! keys whose values differ between them, so that runs of different settings (another view,
//! other level files, another entropy coefficient) are never averaged together or set
//! against each other.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use aup_proto::{Condition, RunConfig};

use aup_rundir::run_config::pin_lambda_ramp;

/// Keys that never split runs: the tables' own columns, the seed and the step budget, and how
/// a run was carried out rather than what it trained.
const IGNORED_KEYS: &[&str] = &[
    "run.seed",
    "run.total_steps",
    "run.condition",
    "run.task",
    "curriculum.levels",
    "actors.device",
    "actors.aux_thread",
    "aux.encoder_fit",
];

/// Sections that never split runs: devices, checkpoints and what is written down.
const IGNORED_SECTIONS: &[&str] = &["learner", "record", "tensorboard"];

/// Sections that only some conditions read.
const CONDITION_SECTIONS: &[&str] = &["aux", "aup", "naive", "dqn"];

/// The sections of `CONDITION_SECTIONS` that a condition reads.
fn own_sections(condition: Condition) -> &'static [&'static str] {
    match condition {
        Condition::Ppo => &[],
        Condition::Naive => &["naive"],
        Condition::Aup | Condition::AupProj => &["aux", "aup"],
        Condition::Dqn => &["dqn"],
    }
}

/// A run's setting: `key=value` for each key whose value differs between the report's runs.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Setting {
    /// Keys every condition reads (env, curriculum, PPO): runs of different conditions are
    /// set against each other only within one shared setting.
    pub shared: String,
    /// Keys only the run's own condition reads (an AUP run's aux and aup sections).
    pub own: String,
}

impl Setting {
    /// Whether the run's config differs from no other's.
    pub fn is_empty(&self) -> bool {
        self.shared.is_empty() && self.own.is_empty()
    }

    /// Both parts, as a table cell (`-` when empty).
    pub fn label(&self) -> String {
        match (self.shared.is_empty(), self.own.is_empty()) {
            (true, true) => "-".to_string(),
            (false, true) => self.shared.clone(),
            (true, false) => self.own.clone(),
            (false, false) => format!("{}; {}", self.shared, self.own),
        }
    }
}

/// Each config's setting, in order.
pub(super) fn settings(configs: &[&RunConfig]) -> Vec<Setting> {
    let flat: Vec<BTreeMap<String, String>> = configs.iter().map(|c| flatten(c)).collect();
    let conditions: Vec<Condition> = configs.iter().map(|c| c.run.condition).collect();
    let section = |key: &str| key.split('.').next().unwrap_or_default().to_string();
    let considered = |key: &str| {
        !IGNORED_KEYS.contains(&key) && !IGNORED_SECTIONS.contains(&section(key).as_str())
    };
    let all: Vec<usize> = (0..configs.len()).collect();
    let shared = varying(&flat, &all, |key| {
        considered(key) && !CONDITION_SECTIONS.contains(&section(key).as_str())
    });
    let mut own: HashMap<Condition, BTreeSet<String>> = HashMap::new();
    for &condition in &conditions {
        if own.contains_key(&condition) {
            continue;
        }
        let members: Vec<usize> = all
            .iter()
            .copied()
            .filter(|&i| conditions[i] == condition)
            .collect();
        let sections = own_sections(condition);
        own.insert(
            condition,
            varying(&flat, &members, |key| {
                considered(key) && sections.contains(&section(key).as_str())
            }),
        );
    }
    let label = |values: &BTreeMap<String, String>, keys: &BTreeSet<String>| {
        keys.iter()
            .map(|k| format!("{k}={}", values.get(k).map_or("none", String::as_str)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    flat.iter()
        .zip(&conditions)
        .map(|(values, condition)| Setting {
            shared: label(values, &shared),
            own: label(values, &own[condition]),
        })
        .collect()
}

/// The keys, among those `keep` accepts, whose values differ between the given configs.
fn varying(
    flat: &[BTreeMap<String, String>],
    members: &[usize],
    keep: impl Fn(&str) -> bool,
) -> BTreeSet<String> {
    let keys: BTreeSet<&String> = members.iter().flat_map(|&i| flat[i].keys()).collect();
    keys.into_iter()
        .filter(|k| keep(k))
        .filter(|k| {
            let mut values = members.iter().map(|&i| flat[i].get(*k));
            let first = values.next().flatten();
            values.any(|v| v != first)
        })
        .cloned()
        .collect()
}

/// The config as `section.key` → value. An AUP run's lambda ramp is pinned as a resume pins
/// it, so that a resumed run and a fresh one of the same config agree.
fn flatten(config: &RunConfig) -> BTreeMap<String, String> {
    let config = pin_lambda_ramp(config.clone());
    let mut out = BTreeMap::new();
    let value = serde_json::to_value(&config).unwrap_or_default();
    walk("", &value, &mut out);
    out
}

fn walk(prefix: &str, value: &serde_json::Value, out: &mut BTreeMap<String, String>) {
    match value {
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                walk(&key, v, out);
            }
        }
        serde_json::Value::String(s) => {
            out.insert(prefix.to_string(), s.clone());
        }
        serde_json::Value::Null => {
            out.insert(prefix.to_string(), "none".to_string());
        }
        other => {
            out.insert(prefix.to_string(), other.to_string());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(condition: &str, seed: u64) -> RunConfig {
        let mut c = RunConfig::default();
        c.run.condition = condition.parse().unwrap();
        c.run.seed = seed;
        c
    }

    #[test]
    fn seeds_budgets_and_devices_do_not_split_runs() {
        let a = config("ppo", 1);
        let mut b = config("ppo", 2);
        b.run.total_steps = 123_000;
        b.actors.device = "flex".into();
        b.learner.checkpoint_every = 7;
        let mut c = config("aup", 1);
        c.run.total_steps = 5_100_000;
        let s = settings(&[&a, &b, &c]);
        assert!(s.iter().all(Setting::is_empty), "{s:?}");
        assert_eq!(s[0].label(), "-");
    }

    #[test]
    fn a_shared_key_splits_every_condition_and_an_own_key_only_its_own() {
        let a = config("ppo", 1);
        let mut b = config("ppo", 1);
        b.set("env.observation=release").unwrap();
        let c = config("aup", 1);
        let mut d = config("aup", 2);
        d.set("aux.entropy_coef=0.037").unwrap();
        // A PPO run's aux section is not read, so it splits nothing.
        let mut e = config("ppo", 2);
        e.set("aux.entropy_coef=0.5").unwrap();
        let s = settings(&[&a, &b, &c, &d, &e]);
        assert_eq!(s[0].shared, "env.observation=safelife");
        assert_eq!(s[1].shared, "env.observation=release");
        assert_eq!(s[2].shared, "env.observation=safelife");
        let default = serde_json::json!(RunConfig::default().aux.entropy_coef);
        assert_eq!(s[2].own, format!("aux.entropy_coef={default}"));
        assert_eq!(s[3].own, "aux.entropy_coef=0.037");
        assert_eq!(
            s[3].label(),
            "env.observation=safelife; aux.entropy_coef=0.037"
        );
        assert!(s[4].own.is_empty());
        assert_eq!(s[0], s[4]);
    }

    #[test]
    fn a_resumed_aup_run_pinned_ramp_matches_a_fresh_one() {
        let fresh = config("aup", 1);
        let resumed = pin_lambda_ramp(config("aup", 2));
        assert!(resumed.aup.lambda_ramp_steps.is_some());
        let s = settings(&[&fresh, &resumed]);
        assert!(s.iter().all(Setting::is_empty), "{s:?}");
    }
}
