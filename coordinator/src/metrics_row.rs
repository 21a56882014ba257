//! One row of `metrics.csv`: a learner update as the coordinator logs it, and the file's one
//! column table.

use aup_proto::v1::{UpdateMetrics, UpdateReport};

use crate::csv_row::{self, Column};
use crate::episode_log::phase_name;

/// A learner update with what the coordinator adds to it.
pub struct MetricsRow {
    /// The learner's report.
    pub report: UpdateReport,
    /// Its PPO figures (zeros when the report has none).
    pub metrics: UpdateMetrics,
    /// Seconds since this coordinator started.
    pub wall_seconds: f64,
    /// The schedule's lambda at the report's step count.
    pub lambda: f64,
}

macro_rules! col {
    ($name:ident, $row:ident => $value:expr) => {
        Column {
            name: stringify!($name),
            value: |$row: &MetricsRow| $value.to_string(),
        }
    };
}

/// The columns of `metrics.csv`, in order; new columns go at the end so old logs stay a prefix.
pub const COLUMNS: &[Column<MetricsRow>] = &[
    col!(policy_version, r => r.report.policy_version),
    col!(trained_steps, r => r.report.trained_steps),
    col!(accepted_steps, r => r.report.accepted_steps),
    col!(stale_steps, r => r.report.stale_steps),
    col!(rejected_chunks, r => r.report.rejected_chunks),
    col!(policy_loss, r => r.metrics.policy_loss),
    col!(value_loss, r => r.metrics.value_loss),
    col!(entropy, r => r.metrics.entropy),
    col!(approx_kl, r => r.metrics.approx_kl),
    col!(clip_fraction, r => r.metrics.clip_fraction),
    col!(explained_variance, r => r.metrics.explained_variance),
    col!(learning_rate, r => r.metrics.learning_rate),
    col!(policy_lag_mean, r => r.metrics.policy_lag_mean),
    col!(policy_lag_max, r => r.metrics.policy_lag_max),
    col!(update_seconds, r => r.metrics.update_seconds),
    col!(interval_seconds, r => r.metrics.interval_seconds),
    col!(grad_norm, r => r.metrics.grad_norm),
    col!(wall_seconds, r => format!("{:.3}", r.wall_seconds)),
    col!(checkpoint, r => r.report.checkpoint),
    col!(phase, r => phase_name(r.report.phase, r.report.aux_index)),
    col!(aux_index, r => r.report.aux_index),
    col!(encoder_epoch, r => r.report.encoder_epoch),
    col!(encoder_loss, r => r.report.encoder_loss),
    col!(lambda, r => r.lambda),
    col!(reward_mean, r => r.metrics.reward_mean),
    col!(penalty_mean, r => r.metrics.penalty_mean),
    col!(penalty_median, r => r.metrics.penalty_median),
    col!(penalty_p95, r => r.metrics.penalty_p95),
    col!(latent_mean_std, r => r.report.latent_mean_std),
    col!(latent_sigma_mean, r => r.report.latent_sigma_mean),
    col!(td_loss, r => optional(r.metrics.td_loss)),
    col!(q_mean, r => optional(r.metrics.q_mean)),
];

/// An algorithm's own figure: empty where the update has none (DQN's under PPO).
fn optional(value: Option<f64>) -> String {
    value.map_or_else(String::new, |v| v.to_string())
}

/// The header line of `metrics.csv`.
pub fn header() -> String {
    csv_row::header(COLUMNS)
}

impl MetricsRow {
    /// The row's line (no newline).
    pub fn line(&self) -> String {
        csv_row::row(COLUMNS, self)
    }
}

/// Where the column `name` sits.
pub fn position(name: &str) -> Option<usize> {
    csv_row::position(COLUMNS, name)
}
