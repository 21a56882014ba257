//! The training thread: takes full batches from the intake, runs PPO on the device, publishes
//! each new policy version, reports the update to the coordinator and writes checkpoints.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use aup_nets::{weights, DeviceChoice, PolicyNet};
use aup_proto::clients::CoordinatorClient;
use aup_proto::v1::{UpdateMetrics, UpdateReport};
use aup_proto::RunConfig;
use bytes::Bytes;
use safelife::observation::ObservationSpec;
use safelife::rng::{Pcg64, SeedSequence};
use tokio::sync::watch;

use crate::checkpoint::{self, Checkpoint, LearnerState};
use crate::intake::{Intake, IntakeCounters};
use crate::ppo::{Batch, Ppo};
use crate::validate::{append_chunks, ChunkRules};
use crate::LearnerError;

/// The policy as published to actors.
#[derive(Clone, Debug)]
pub struct Published {
    /// Its version (updates so far).
    pub version: u64,
    /// Burnpack bytes.
    pub bytes: Bytes,
    /// The run's step counter when it was made.
    pub trained_steps: u64,
    /// The run is over.
    pub finished: bool,
}

/// How to start a learner.
#[derive(Clone, Debug)]
pub struct LearnerSettings {
    /// The resolved run config.
    pub config: RunConfig,
    /// The run.
    pub run_id: String,
    /// Where checkpoints go (`RUN_DIR/checkpoints`).
    pub checkpoint_dir: PathBuf,
    /// Continue from the newest checkpoint there.
    pub resume: bool,
}

/// What a finished training thread reports.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainSummary {
    /// Updates done (the final policy version).
    pub policy_version: u64,
    /// Samples trained on.
    pub trained_steps: u64,
    /// Seconds spent inside updates (for the learner's busy fraction).
    pub busy_seconds: f64,
    /// Seconds the thread ran.
    pub wall_seconds: f64,
    /// Intake counters at the end.
    pub counters: IntakeCounters,
}

/// A learner ready to serve: its intake and weights feed the service; `run` trains.
pub struct Trainer {
    settings: LearnerSettings,
    ppo: Ppo,
    spec: ObservationSpec,
    trained_steps: u64,
    version: u64,
    /// Shared with the service: chunks in.
    pub intake: Arc<Intake>,
    weights_tx: watch::Sender<Arc<Published>>,
    /// Subscribe here for new versions.
    pub weights: watch::Receiver<Arc<Published>>,
}

impl Trainer {
    /// Builds the network and optimiser on `device` (fresh from the run seed, or from the
    /// newest checkpoint when resuming) and publishes version 0 or the checkpoint's.
    pub fn new(settings: LearnerSettings, device: DeviceChoice) -> Result<Self, LearnerError> {
        let config = &settings.config;
        let training_device = device.training_device()?;
        let spec = ObservationSpec::training();
        let seeds = SeedSequence::with_spawn_key(config.run.seed as u128, &[2]);
        training_device.seed(seeds.generate_state_u64(1)[0]);
        let net = PolicyNet::new(
            spec.channels.len(),
            spec.view_height,
            spec.view_width,
            &training_device,
        );
        let rng = Pcg64::from_seed_sequence(&seeds.child(0));
        let mut ppo = Ppo::new(net, training_device, config.ppo.clone(), rng);
        let mut counters = IntakeCounters::default();
        let (mut version, mut trained_steps) = (0, 0);
        if settings.resume {
            match checkpoint::read_latest(&settings.checkpoint_dir)? {
                Some(saved) => {
                    ppo.net = weights::from_bytes(ppo.net, &saved.policy)?;
                    ppo.optimizer = ppo
                        .optimizer
                        .from_bytes(burn::tensor::Bytes::from_bytes_vec(saved.optimizer))
                        .map_err(|e| LearnerError::Checkpoint(format!("optimizer state: {e:?}")))?;
                    ppo.rng = saved.state.rng().map_err(LearnerError::Checkpoint)?;
                    version = saved.state.policy_version;
                    trained_steps = saved.state.trained_steps;
                    counters = IntakeCounters {
                        accepted_steps: saved.state.accepted_steps,
                        stale_steps: saved.state.stale_steps,
                        rejected_chunks: saved.state.rejected_chunks,
                        duplicate_chunks: 0,
                    };
                    tracing::info!(version, trained_steps, "resumed from checkpoint");
                }
                None => tracing::warn!(
                    dir = %settings.checkpoint_dir.display(),
                    "--resume: no checkpoint yet, starting fresh"
                ),
            }
        }
        let rules = ChunkRules::new(&settings.run_id, config);
        let intake = Arc::new(Intake::new(
            rules,
            config.run.mode,
            config.run.max_policy_lag,
            config.batch_steps(),
            version,
            counters,
        ));
        let first = Published {
            version,
            bytes: Bytes::from(weights::to_bytes(&ppo.net)?),
            trained_steps,
            finished: trained_steps >= config.run.total_steps,
        };
        let (weights_tx, weights) = watch::channel(Arc::new(first));
        Ok(Trainer {
            settings,
            ppo,
            spec,
            trained_steps,
            version,
            intake,
            weights_tx,
            weights,
        })
    }

    /// Trains until the step budget is spent, the coordinator says the run is over, or `stop`
    /// is set; writes a final checkpoint either way.
    pub fn run(
        mut self,
        coordinator: CoordinatorClient,
        runtime: tokio::runtime::Handle,
        stop: Arc<AtomicBool>,
    ) -> Result<TrainSummary, LearnerError> {
        let config = self.settings.config.clone();
        let started = Instant::now();
        let mut busy = 0f64;
        let mut last_update = Instant::now();
        let mut last_checkpoint = String::new();
        let mut finished = self.trained_steps >= config.run.total_steps;
        while !finished && !stop.load(Ordering::Relaxed) {
            let Some((chunks, version)) = self.intake.take_batch(Duration::from_millis(200)) else {
                continue;
            };
            let update_start = Instant::now();
            let mut batch = Batch::default();
            append_chunks(&mut batch, &chunks, version, &self.spec);
            let learning_rate = if config.ppo.anneal_lr {
                let left = 1.0 - self.trained_steps as f64 / config.run.total_steps as f64;
                config.ppo.learning_rate * left.max(0.0)
            } else {
                config.ppo.learning_rate
            };
            let stats = self.ppo.update(&batch, learning_rate);
            self.version += 1;
            self.trained_steps += batch.len() as u64;
            finished = self.trained_steps >= config.run.total_steps;
            let update_seconds = update_start.elapsed().as_secs_f64();
            busy += update_seconds;
            let interval_seconds = last_update.elapsed().as_secs_f64();
            last_update = Instant::now();

            self.intake.advance(self.version);

            let checkpoint_due = self.version.is_multiple_of(config.learner.checkpoint_every);
            let checkpoint_name = if checkpoint_due || finished {
                let name = self.write_checkpoint()?;
                last_checkpoint = name.clone();
                name
            } else {
                String::new()
            };
            let lag_max = batch.lags.iter().copied().max().unwrap_or(0);
            let lag_mean = batch.lags.iter().sum::<u64>() as f64 / batch.lags.len().max(1) as f64;
            let counters = self.intake.counters();
            tracing::info!(
                version = self.version,
                trained_steps = self.trained_steps,
                policy_loss = stats.policy_loss,
                value_loss = stats.value_loss,
                entropy = stats.entropy,
                approx_kl = stats.approx_kl,
                clip_fraction = stats.clip_fraction,
                explained_variance = stats.explained_variance,
                steps_per_sec = batch.len() as f64 / interval_seconds.max(1e-9),
                policy_lag_max = lag_max,
                update_seconds,
                "update"
            );
            let report = UpdateReport {
                header: Some(aup_proto::header(&self.settings.run_id)),
                policy_version: self.version,
                trained_steps: self.trained_steps,
                accepted_steps: counters.accepted_steps,
                stale_steps: counters.stale_steps,
                rejected_chunks: counters.rejected_chunks,
                metrics: Some(UpdateMetrics {
                    policy_loss: stats.policy_loss,
                    value_loss: stats.value_loss,
                    entropy: stats.entropy,
                    approx_kl: stats.approx_kl,
                    clip_fraction: stats.clip_fraction,
                    explained_variance: stats.explained_variance,
                    learning_rate: stats.learning_rate,
                    policy_lag_mean: lag_mean,
                    policy_lag_max: lag_max,
                    update_seconds,
                    interval_seconds,
                    grad_norm: stats.grad_norm,
                }),
                checkpoint: checkpoint_name,
            };
            // The coordinator hears of an update before the actors do, so that it knows the
            // run is over by the time they stop.
            if report_update(&coordinator, &runtime, report) && !finished {
                tracing::info!("the coordinator ended the run");
                finished = true;
                if last_checkpoint != format!("update-{:08}", self.version) {
                    last_checkpoint = self.write_checkpoint()?;
                }
            }
            self.publish(finished)?;
        }
        if stop.load(Ordering::Relaxed) && !finished {
            // Interrupted: keep what was learnt since the last checkpoint.
            self.write_checkpoint()?;
        }
        self.intake.finish();
        tracing::info!(checkpoint = %last_checkpoint, version = self.version, "training finished");
        Ok(TrainSummary {
            policy_version: self.version,
            trained_steps: self.trained_steps,
            busy_seconds: busy,
            wall_seconds: started.elapsed().as_secs_f64(),
            counters: self.intake.counters(),
        })
    }

    fn publish(&self, finished: bool) -> Result<(), LearnerError> {
        let published = Published {
            version: self.version,
            bytes: Bytes::from(weights::to_bytes(&self.ppo.net)?),
            trained_steps: self.trained_steps,
            finished,
        };
        self.weights_tx.send_replace(Arc::new(published));
        Ok(())
    }

    fn write_checkpoint(&self) -> Result<String, LearnerError> {
        let counters = self.intake.counters();
        let saved = Checkpoint {
            state: LearnerState {
                policy_version: self.version,
                trained_steps: self.trained_steps,
                accepted_steps: counters.accepted_steps,
                stale_steps: counters.stale_steps,
                rejected_chunks: counters.rejected_chunks,
                rng: LearnerState::rng_fields(&self.ppo.rng),
            },
            policy: weights::to_bytes(&self.ppo.net)?,
            optimizer: self
                .ppo
                .optimizer
                .into_bytes()
                .map_err(|e| LearnerError::Checkpoint(format!("optimizer state: {e:?}")))?
                .to_vec(),
        };
        let name = checkpoint::write(
            &self.settings.checkpoint_dir,
            &saved,
            self.settings.config.learner.keep_checkpoints,
        )?;
        tracing::info!(checkpoint = %name, "checkpoint written");
        Ok(name)
    }
}

/// Sends one update report, retrying briefly; returns whether the coordinator ended the run.
/// A coordinator that stays away costs the metrics line, not the training.
fn report_update(
    coordinator: &CoordinatorClient,
    runtime: &tokio::runtime::Handle,
    report: UpdateReport,
) -> bool {
    for attempt in 0..5u32 {
        let mut client = coordinator.clone();
        let request = report.clone();
        match runtime.block_on(async move { client.report_update(request).await }) {
            Ok(reply) => return reply.into_inner().finished,
            Err(status) => {
                tracing::warn!(attempt, error = %status.message(), code = ?status.code(), "update report failed");
                std::thread::sleep(Duration::from_millis(100 << attempt));
            }
        }
    }
    false
}
