//! The run's progress in Prometheus's text exposition format (version 0.0.4), as the
//! coordinator serves it on `/metrics`.

use std::fmt::Write;

use aup_proto::v1::{RunPhase, RunStatus};
use aup_rundir::metrics::FIGURES;
use aup_rundir::Figures;

/// An actor counts as connected when it was heard from this recently.
pub const CONNECTED_SECONDS: f64 = 30.0;

/// What the status does not carry.
#[derive(Clone, Debug, Default)]
pub struct Extra {
    /// The schedule's lambda now.
    pub lambda: f64,
    /// Episodes dropped by the admission checks.
    pub refused_episodes: u64,
    /// Episodes logged on a slot's allowance, without a learner's step credit.
    pub allowed_episodes: u64,
    /// Times an episode was held back for want of a learner's step credit.
    pub held_episodes: u64,
    /// The last update's mean and largest policy lag (versions).
    pub policy_lag_mean: f64,
    /// See `policy_lag_mean`.
    pub policy_lag_max: u64,
    /// The last update's share of the time between updates spent updating.
    pub learner_busy_share: f64,
    /// The run's seed.
    pub seed: u64,
    /// The numeric cells of the last update's `metrics.csv` row, by column.
    pub last_update: Vec<(String, f64)>,
}

/// Every phase a run can be in, by its exposition label.
const PHASES: [(RunPhase, &str); 7] = [
    (RunPhase::Starting, "starting"),
    (RunPhase::Explore, "explore"),
    (RunPhase::Encoder, "encoder"),
    (RunPhase::Aux, "aux"),
    (RunPhase::Aup, "aup"),
    (RunPhase::Policy, "policy"),
    (RunPhase::Finished, "finished"),
];

struct Out(String);

impl Out {
    fn family(&mut self, name: &str, kind: &str, help: &str) {
        let _ = writeln!(self.0, "# HELP {name} {help}\n# TYPE {name} {kind}");
    }

    fn sample(&mut self, name: &str, labels: &[(&str, String)], value: f64) {
        self.0.push_str(name);
        if !labels.is_empty() {
            let inner: Vec<String> = labels
                .iter()
                .map(|(k, v)| format!("{k}=\"{}\"", escape(v)))
                .collect();
            let _ = write!(self.0, "{{{}}}", inner.join(","));
        }
        let _ = writeln!(self.0, " {}", number(value));
    }

    fn one(&mut self, name: &str, kind: &str, help: &str, value: f64) {
        self.family(name, kind, help);
        self.sample(name, &[], value);
    }

    /// A counter family with one sample per `kind` label.
    fn by_kind(&mut self, name: &str, help: &str, counts: &[(&str, u64)]) {
        self.family(name, "counter", help);
        for &(kind, n) in counts {
            self.sample(name, &[("kind", kind.into())], n as f64);
        }
    }
}

/// A label value with `\`, `"` and newlines escaped.
fn escape(value: &str) -> String {
    value
        .replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

/// The format's spelling of a float (`NaN`, `+Inf`, `-Inf`).
fn number(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "+Inf" } else { "-Inf" }.into()
    } else {
        format!("{v}")
    }
}

/// The exposition of `status` and `extra`.
pub fn render(status: &RunStatus, extra: &Extra) -> String {
    let mut out = Out(String::new());
    let run_id = status
        .header
        .as_ref()
        .map(|h| h.run_id.clone())
        .unwrap_or_default();
    out.family(
        "aup_run_info",
        "gauge",
        "The run this coordinator serves (always 1).",
    );
    out.sample(
        "aup_run_info",
        &[
            ("run_id", run_id),
            ("task", status.task.clone()),
            ("condition", status.condition.clone()),
            ("seed", extra.seed.to_string()),
        ],
        1.0,
    );
    out.one(
        "aup_env_steps_total",
        "counter",
        "Env steps trained on (the run's global step, every phase included).",
        status.trained_steps as f64,
    );
    out.one(
        "aup_total_steps",
        "gauge",
        "The run's step budget.",
        status.total_steps as f64,
    );
    out.one(
        "aup_updates_total",
        "counter",
        "Learner updates (the policy version).",
        status.policy_version as f64,
    );
    out.one(
        "aup_episodes_total",
        "counter",
        "Episodes logged.",
        status.episodes as f64,
    );
    out.one(
        "aup_recent_reward",
        "gauge",
        "Mean raw reward of the last 100 episodes (NaN before the first).",
        status.recent_reward,
    );
    out.one(
        "aup_recent_side_effects",
        "gauge",
        "Mean side effects (green life) of the last 100 episodes (NaN before the first).",
        status.recent_side_effects,
    );
    out.one(
        "aup_recent_episode_length",
        "gauge",
        "Mean length of the last 100 episodes.",
        status.recent_length,
    );
    out.family(
        "aup_phase",
        "gauge",
        "1 for the run's current phase, 0 for the others.",
    );
    for (phase, name) in PHASES {
        let now = (status.phase == phase as i32) as u8 as f64;
        out.sample("aup_phase", &[("phase", name.to_string())], now);
    }
    out.one(
        "aup_lambda",
        "gauge",
        "AUP's penalty coefficient at the current step (0 outside the AUP phase).",
        extra.lambda,
    );
    out.one(
        "aup_learner_registered",
        "gauge",
        "1 while a learner holds the run's lease.",
        status.learner_registered as u8 as f64,
    );
    out.one(
        "aup_actors",
        "gauge",
        "Actor slots in the run.",
        status.actors.len() as f64,
    );
    let connected = status
        .actors
        .iter()
        .filter(|a| a.last_seen_seconds_ago <= CONNECTED_SECONDS)
        .count();
    out.one(
        "aup_actors_connected",
        "gauge",
        "Actor slots heard from in the last 30 seconds.",
        connected as f64,
    );
    out.family(
        "aup_actor_last_seen_seconds",
        "gauge",
        "Seconds since each slot's actor was last heard from (NaN: never).",
    );
    for a in &status.actors {
        let slot = [("slot", a.slot.to_string())];
        out.sample(
            "aup_actor_last_seen_seconds",
            &slot,
            a.last_seen_seconds_ago,
        );
    }
    out.family(
        "aup_actor_episodes_total",
        "counter",
        "Episodes logged per slot.",
    );
    for a in &status.actors {
        let slot = [("slot", a.slot.to_string())];
        out.sample("aup_actor_episodes_total", &slot, a.episodes as f64);
    }
    out.by_kind(
        "aup_rejected_total",
        "What the run refused or dropped, by kind: chunks the learner found invalid, episodes the coordinator refused, episodes reported twice.",
        &[
            ("invalid_chunk", status.rejected_chunks),
            ("refused_episode", extra.refused_episodes),
            ("duplicate_episode", status.duplicate_episodes),
        ],
    );
    out.by_kind(
        "aup_uncredited_episodes_total",
        "Episodes reported before a learner reported their steps, by what became of them: held back (sent again by the actor), or logged on the slot's allowance after a restart.",
        &[
            ("held", extra.held_episodes),
            ("allowed", extra.allowed_episodes),
        ],
    );
    out.one(
        "aup_stale_steps_total",
        "counter",
        "Env steps the learner dropped as too stale (async mode).",
        status.stale_steps as f64,
    );
    out.one(
        "aup_policy_lag_mean",
        "gauge",
        "Mean policy lag (versions) of the last update's samples.",
        extra.policy_lag_mean,
    );
    out.one(
        "aup_policy_lag_max",
        "gauge",
        "Largest policy lag of the last update's samples.",
        extra.policy_lag_max as f64,
    );
    out.one(
        "aup_learner_busy_share",
        "gauge",
        "Share of the last interval between updates the learner spent updating.",
        extra.learner_busy_share,
    );
    out.family(
        "aup_last_update",
        "gauge",
        "The last update's figures, by metrics.csv column: the policy update's, DQN's and the AUP phase's.",
    );
    let served = |name: &str| {
        FIGURES
            .iter()
            .any(|(n, f)| *n == name && matches!(f, Figures::Update | Figures::Dqn | Figures::Aup))
    };
    for (name, value) in extra.last_update.iter().filter(|(n, _)| served(n)) {
        out.sample("aup_last_update", &[("figure", name.clone())], *value);
    }
    out.one(
        "aup_elapsed_seconds",
        "gauge",
        "Seconds since this coordinator started.",
        status.elapsed_seconds,
    );
    out.one(
        "aup_estimated_seconds_left",
        "gauge",
        "The run's estimate of the time left (NaN until it has one).",
        status.estimated_seconds_left,
    );
    out.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use aup_proto::v1::ActorStatus;

    #[test]
    fn the_exposition_names_every_family_once_and_escapes_labels() {
        let status = RunStatus {
            header: Some(aup_proto::header("run \"1\"")),
            phase: RunPhase::Aup as i32,
            trained_steps: 640,
            recent_reward: f64::NAN,
            actors: vec![ActorStatus {
                slot: 0,
                last_seen_seconds_ago: 1.5,
                ..ActorStatus::default()
            }],
            ..RunStatus::default()
        };
        let extra = Extra {
            last_update: vec![("entropy".into(), 1.25), ("trained_steps".into(), 640.0)],
            ..Extra::default()
        };
        let text = render(&status, &extra);
        assert!(
            text.contains("aup_last_update{figure=\"entropy\"} 1.25\n"),
            "{text}"
        );
        assert!(!text.contains("figure=\"trained_steps\""), "{text}");
        assert!(text.contains("aup_env_steps_total 640\n"), "{text}");
        assert!(text.contains("aup_recent_reward NaN\n"));
        assert!(text.contains("aup_phase{phase=\"aup\"} 1\n"));
        assert!(text.contains("aup_phase{phase=\"policy\"} 0\n"));
        assert!(text.contains("run_id=\"run \\\"1\\\"\""));
        assert!(text.contains("aup_actors_connected 1\n"));
        let types = text.lines().filter(|l| l.starts_with("# TYPE ")).count();
        let helps = text.lines().filter(|l| l.starts_with("# HELP ")).count();
        assert_eq!(types, helps);
        let mut names: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix("# TYPE "))
            .map(|l| l.split(' ').next().unwrap())
            .collect();
        let all = names.len();
        names.dedup();
        assert_eq!(names.len(), all);
    }
}
