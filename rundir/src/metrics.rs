//! A row of `metrics.csv`: one learner update as the coordinator logged it; and the rows a
//! learner resumed from an earlier checkpoint redoes, moved aside to `metrics-rewound.csv`.

use std::path::Path;

use aup_proto::v1::{RunPhase, UpdateMetrics, UpdateReport};
use aup_proto::Phase;
use serde::{Deserialize, Serialize};

use crate::log::CsvLog;
use crate::{cell, RunDirError};

/// Which figures a `metrics.csv` column holds: what TensorBoard files it under and what
/// `/metrics` serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figures {
    /// Counters and timings of every update (TensorBoard's `perf/`).
    Perf,
    /// The policy update's (`train/` in the policy and AUP phases, `aux/` in the aux phase;
    /// `/metrics`' `aup_last_update`).
    Update,
    /// DQN's own (`train/`; empty for PPO).
    Dqn,
    /// The AUP phase's (`aup/`).
    Aup,
    /// The CB-VAE fit's (`encoder/`).
    Encoder,
}

/// Every numeric column of `metrics.csv` but `aux_index`, in column order, with its figures:
/// the one table the TensorBoard tags and the Prometheus samples are made from (a test holds
/// it to [`MetricsRow`]'s fields).
pub const FIGURES: &[(&str, Figures)] = &[
    ("policy_version", Figures::Perf),
    ("trained_steps", Figures::Perf),
    ("accepted_steps", Figures::Perf),
    ("stale_steps", Figures::Perf),
    ("rejected_chunks", Figures::Perf),
    ("policy_loss", Figures::Update),
    ("value_loss", Figures::Update),
    ("entropy", Figures::Update),
    ("approx_kl", Figures::Update),
    ("clip_fraction", Figures::Update),
    ("explained_variance", Figures::Update),
    ("learning_rate", Figures::Update),
    ("policy_lag_mean", Figures::Perf),
    ("policy_lag_max", Figures::Perf),
    ("update_seconds", Figures::Perf),
    ("interval_seconds", Figures::Perf),
    ("grad_norm", Figures::Update),
    ("wall_seconds", Figures::Perf),
    ("encoder_epoch", Figures::Encoder),
    ("encoder_loss", Figures::Encoder),
    ("lambda", Figures::Aup),
    ("reward_mean", Figures::Update),
    ("penalty_mean", Figures::Aup),
    ("penalty_median", Figures::Aup),
    ("penalty_p95", Figures::Aup),
    ("latent_mean_std", Figures::Encoder),
    ("latent_sigma_mean", Figures::Encoder),
    ("td_loss", Figures::Dqn),
    ("q_mean", Figures::Dqn),
];

/// The columns holding `figures`, in column order.
pub fn figures(figures: Figures) -> impl Iterator<Item = &'static str> {
    FIGURES
        .iter()
        .filter(move |(_, f)| *f == figures)
        .map(|(name, _)| *name)
}

/// One line of the log. The columns are the fields, in order; new ones go at the end so that
/// older logs stay a prefix, and are optional (empty in those logs' rows).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MetricsRow {
    /// The policy version the update made.
    pub policy_version: u64,
    /// The run's trained (global) steps.
    pub trained_steps: u64,
    /// Steps of chunks accepted.
    pub accepted_steps: u64,
    /// Steps of chunks dropped as stale.
    pub stale_steps: u64,
    /// Chunks that failed their checks.
    pub rejected_chunks: u64,
    /// PPO's clipped surrogate loss.
    #[serde(serialize_with = "cell::display")]
    pub policy_loss: f64,
    /// PPO's value loss.
    #[serde(serialize_with = "cell::display")]
    pub value_loss: f64,
    /// The policy's entropy.
    #[serde(serialize_with = "cell::display")]
    pub entropy: f64,
    /// The approximate KL divergence of the update.
    #[serde(serialize_with = "cell::display")]
    pub approx_kl: f64,
    /// The share of samples clipped.
    #[serde(serialize_with = "cell::display")]
    pub clip_fraction: f64,
    /// The value head's explained variance.
    #[serde(serialize_with = "cell::display")]
    pub explained_variance: f64,
    /// The learning rate used.
    #[serde(serialize_with = "cell::display")]
    pub learning_rate: f64,
    /// The mean policy lag of the batch (versions).
    #[serde(serialize_with = "cell::display")]
    pub policy_lag_mean: f64,
    /// The largest policy lag of the batch.
    pub policy_lag_max: u64,
    /// Seconds the update took.
    #[serde(serialize_with = "cell::display")]
    pub update_seconds: f64,
    /// Seconds since the previous update.
    #[serde(serialize_with = "cell::display")]
    pub interval_seconds: f64,
    /// The gradient norm before clipping.
    #[serde(serialize_with = "cell::display")]
    pub grad_norm: f64,
    /// Seconds since the coordinator started.
    #[serde(serialize_with = "cell::millis")]
    pub wall_seconds: f64,
    /// The checkpoint written with the update, if any.
    pub checkpoint: String,
    /// The phase the update ran in (see [`MetricsRow::phase`]).
    #[serde(default, with = "cell::phase")]
    pub phase: RunPhase,
    /// The auxiliary agent's index in the aux phase.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub aux_index: Option<u32>,
    /// The CB-VAE fit's epoch (0 outside the fit).
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub encoder_epoch: Option<u32>,
    /// The CB-VAE's loss.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub encoder_loss: Option<f64>,
    /// The schedule's lambda at the update's steps.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub lambda: Option<f64>,
    /// The mean reward the update trained on.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub reward_mean: Option<f64>,
    /// The AUP penalty's mean per step.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub penalty_mean: Option<f64>,
    /// The AUP penalty's median per step.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub penalty_median: Option<f64>,
    /// The AUP penalty's 95th percentile per step.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub penalty_p95: Option<f64>,
    /// The spread of the CB-VAE's latent means.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub latent_mean_std: Option<f64>,
    /// The CB-VAE's mean sigma.
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub latent_sigma_mean: Option<f64>,
    /// DQN's TD loss (empty for PPO).
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub td_loss: Option<f64>,
    /// DQN's mean Q value (empty for PPO).
    #[serde(default, serialize_with = "cell::display_or_empty")]
    pub q_mean: Option<f64>,
}

impl MetricsRow {
    /// The row of `report` (its figures zero where it has none), logged at `wall_seconds`
    /// with the schedule's `lambda`.
    pub fn new(report: &UpdateReport, wall_seconds: f64, lambda: f64) -> Self {
        let m: UpdateMetrics = report.metrics.unwrap_or_default();
        let phase = Phase::decode(report.phase, report.aux_index);
        MetricsRow {
            policy_version: report.policy_version,
            trained_steps: report.trained_steps,
            accepted_steps: report.accepted_steps,
            stale_steps: report.stale_steps,
            rejected_chunks: report.rejected_chunks,
            policy_loss: m.policy_loss,
            value_loss: m.value_loss,
            entropy: m.entropy,
            approx_kl: m.approx_kl,
            clip_fraction: m.clip_fraction,
            explained_variance: m.explained_variance,
            learning_rate: m.learning_rate,
            policy_lag_mean: m.policy_lag_mean,
            policy_lag_max: m.policy_lag_max,
            update_seconds: m.update_seconds,
            interval_seconds: m.interval_seconds,
            grad_norm: m.grad_norm,
            wall_seconds,
            checkpoint: report.checkpoint.clone(),
            phase: phase.map_or(RunPhase::Unspecified, |p| p.to_wire().0),
            aux_index: Some(report.aux_index),
            encoder_epoch: Some(report.encoder_epoch),
            encoder_loss: Some(report.encoder_loss),
            lambda: Some(lambda),
            reward_mean: Some(m.reward_mean),
            penalty_mean: Some(m.penalty_mean),
            penalty_median: Some(m.penalty_median),
            penalty_p95: Some(m.penalty_p95),
            latent_mean_std: Some(report.latent_mean_std),
            latent_sigma_mean: Some(report.latent_sigma_mean),
            td_loss: m.td_loss,
            q_mean: m.q_mean,
        }
    }

    /// The training phase of the update (`None` in logs from before the column).
    pub fn phase(&self) -> Option<Phase> {
        Phase::from_wire(self.phase, self.aux_index.unwrap_or(0))
    }

    /// Where the update sits in the run: (policy version, CB-VAE epoch).
    pub fn position(&self) -> (u64, u32) {
        (self.policy_version, self.encoder_epoch.unwrap_or(0))
    }
}

/// Moves the rows of `log` at or past `from` (policy version, CB-VAE epoch) to the end of
/// `aside` (created with a header when new) and returns them: a learner resumed from an
/// earlier checkpoint redoes them. `aside` is synced before `log` is rewritten, so a crash
/// between the two leaves the rows in both files, never in neither.
pub fn rewind(
    log: &mut CsvLog<MetricsRow>,
    rows: &[MetricsRow],
    from: (u64, u32),
    aside: &Path,
) -> Result<Vec<MetricsRow>, RunDirError> {
    let (moved, kept): (Vec<MetricsRow>, Vec<MetricsRow>) =
        rows.iter().cloned().partition(|row| row.position() >= from);
    if moved.is_empty() {
        return Ok(moved);
    }
    let (mut set_aside, _) = CsvLog::<MetricsRow>::open(aside)?;
    for row in &moved {
        set_aside.append(row)?;
    }
    set_aside.sync()?;
    log.replace(&kept)?;
    Ok(moved)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::log;
    use aup_proto::v1::UpdateReport;

    fn report(version: u64) -> UpdateReport {
        UpdateReport {
            policy_version: version,
            trained_steps: 320 * version,
            phase: RunPhase::Aup as i32,
            checkpoint: format!("update-{version:08}"),
            metrics: Some(UpdateMetrics {
                entropy: 1.5,
                learning_rate: 0.0003,
                ..UpdateMetrics::default()
            }),
            ..UpdateReport::default()
        }
    }

    #[test]
    fn a_row_is_spelled_as_the_logs_always_were() {
        let row = MetricsRow::new(&report(3), 12.3456, 0.01);
        assert_eq!(
            log::line(&row),
            "3,960,0,0,0,0,0,1.5,0,0,0,0.0003,0,0,0,0,0,12.346,update-00000003,aup,0,0,0,0.01,0,0,0,0,0,0,,"
        );
        assert_eq!(log::header::<MetricsRow>().split(',').count(), 32);
        let numbers = log::numbers(&row);
        assert!(numbers.contains(&("entropy".to_string(), 1.5)));
        assert!(!numbers
            .iter()
            .any(|(name, _)| name == "td_loss" || name == "phase"));
    }

    #[test]
    fn the_figures_table_is_every_numeric_column_in_order() {
        let header = log::header::<MetricsRow>();
        let columns: Vec<&str> = header
            .split(',')
            .filter(|c| !["checkpoint", "phase", "aux_index"].contains(c))
            .collect();
        let table: Vec<&str> = FIGURES.iter().map(|(name, _)| *name).collect();
        assert_eq!(table, columns);
    }

    #[test]
    fn an_older_log_is_upgraded_with_empty_cells_and_rewinds_by_position() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("metrics.csv");
        let full = log::header::<MetricsRow>();
        let old_header = full.split(",phase,").next().unwrap();
        let old_row = "1,320,320,0,0,0.1,0.2,1.3,0,0,0,0.0003,0,0,0.5,1,0.9,2.000,";
        std::fs::write(&path, format!("{old_header}\n{old_row}\n")).unwrap();
        let (mut log, mut rows) = CsvLog::<MetricsRow>::open(&path).unwrap();
        assert_eq!(rows[0].phase(), None);
        assert_eq!(rows[0].reward_mean, None);
        for v in 2..5 {
            let row = MetricsRow::new(&report(v), v as f64, 0.0);
            log.append(&row).unwrap();
            rows.push(row);
        }
        log.flush().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text.lines().nth(1).unwrap(),
            format!("{old_row}{}", ",".repeat(13))
        );
        let aside = dir.path().join("metrics-rewound.csv");
        let moved = rewind(&mut log, &rows, (3, 0), &aside).unwrap();
        assert_eq!(moved.len(), 2);
        let kept: Vec<MetricsRow> = log::read(&path).unwrap();
        assert_eq!(kept, rows[..2]);
        let set_aside: Vec<MetricsRow> = log::read(&aside).unwrap();
        assert_eq!(set_aside, moved);
        log.append(&rows[2]).unwrap();
        log.flush().unwrap();
        assert_eq!(log::read::<MetricsRow>(&path).unwrap().len(), 3);
    }
}
