//! The training thread: walks the run's phases (explore, encoder, aux, AUP, or plain policy
//! training), takes full batches from the intake, runs PPO on the device, fits the CB-VAEs,
//! publishes each new version with what actors need for its phase, reports every update to the
//! coordinator (whose schedule says when a phase ends) and writes checkpoints.

use aup_proto::checkpoint_name::CheckpointName;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use aup_nets::{Device, DeviceChoice};
use aup_proto::clients::{retryable, Backoff, CoordinatorClient};
use aup_proto::config::OnDivergence;
use aup_proto::env_bounds::EnvBounds;
use aup_proto::v1::{UpdateAck, UpdateMetrics, UpdateReport};
use aup_proto::{Phase, RunConfig};
use bytes::Bytes;
use safelife::rng::SeedSequence;
use tokio::sync::watch;

use crate::algorithm::{divergence, Algorithm, Update};
use crate::bounds::StepBounds;
use crate::checkpoint::{self, Checkpoint, LearnerState};
use crate::diagnostics::{self, LatentSpread};
use crate::encoder::phase::EncoderPhase;
use crate::frames::{self, FrameStore};
use crate::identity::Identity;
use crate::intake::{Intake, IntakeCounters};
use crate::start;
use crate::validate::ChunkRules;
use crate::LearnerError;

/// What actors act with, as published.
#[derive(Clone, Debug)]
pub struct Published {
    /// Its version (updates and phase changes so far).
    pub version: u64,
    /// The policy as burnpack bytes (in the explore and encoder phases an unused fresh one).
    pub bytes: Bytes,
    /// The run's global step counter when it was made.
    pub trained_steps: u64,
    /// The run is over.
    pub finished: bool,
    /// The phase the policy acts in.
    pub phase: Phase,
    /// AUP phase: lambda for this version.
    pub lambda: f64,
    /// Aux phase of `aup`: the CB-VAE encoder that gives the reward.
    pub encoder: Bytes,
    /// Names `encoder` and `aux` (`aux-0`, `aup`), so an actor that holds them is not sent
    /// them again with every version.
    pub assets: String,
    /// AUP phase: the frozen aux networks.
    pub aux: Vec<Bytes>,
}

impl Published {
    /// What goes out before the first update: the starting version's counters, no weights
    /// yet (`publish` fills them in).
    fn initial(start: &start::Start) -> Self {
        Published {
            version: start.version,
            bytes: Bytes::new(),
            trained_steps: start.trained_steps,
            finished: false,
            phase: start.phase,
            lambda: start.lambda,
            encoder: Bytes::new(),
            aux: Vec::new(),
            assets: String::new(),
        }
    }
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
    /// The global step counter at the end.
    pub trained_steps: u64,
    /// Seconds spent inside updates and CB-VAE epochs (for the learner's busy fraction).
    pub busy_seconds: f64,
    /// Seconds the thread ran.
    pub wall_seconds: f64,
    /// Intake counters at the end.
    pub counters: IntakeCounters,
}

/// A learner ready to serve: its intake, frame store and weights feed the service; `run`
/// trains.
pub struct Trainer {
    settings: LearnerSettings,
    device: Device,
    /// Which device `device` is (it decides which CB-VAE fit runs).
    device_choice: DeviceChoice,
    /// PPO of the current phase, or DQN.
    algorithm: Box<dyn Algorithm>,
    trained_steps: u64,
    version: u64,
    phase: Phase,
    lambda: f64,
    /// Fitted CB-VAE encoders, one per aux reward (`aup`).
    encoders: Vec<Bytes>,
    /// Trained aux networks, frozen.
    aux: Vec<Bytes>,
    /// The exploration frames and the CB-VAE fit under way; checkpoints hold the fit.
    encoding: EncoderPhase,
    /// Shared with the service: chunks in.
    pub intake: Arc<Intake>,
    /// Shared with the service: frames in.
    pub frames: Arc<FrameStore>,
    weights_tx: watch::Sender<Arc<Published>>,
    /// Subscribe here for new versions.
    pub weights: watch::Receiver<Arc<Published>>,
    /// Shared with the service and the role: the lease once granted.
    pub identity: Arc<Identity>,
    /// The version of the checkpoint this learner resumed from, if any.
    resumed: Option<u64>,
    /// The learning rate's factor after rollbacks, and their count.
    lr_scale: f64,
    rollbacks: u32,
    /// What the run's levels and wrappers let a step be worth (the chunks' bounds).
    env_bounds: EnvBounds,
}

/// The size (rows, cols) of the task's aux frames.
pub fn frame_size(config: &RunConfig) -> [usize; 2] {
    let (h, w) = config.run.task.board_size();
    let (rows, cols) = safelife::render::aux_frame_size(h, w);
    [rows, cols]
}

/// The learner's seeds, from the run seed.
pub(crate) fn seeds(config: &RunConfig) -> SeedSequence {
    SeedSequence::with_spawn_key(config.run.seed as u128, &[2])
}

impl Trainer {
    /// Builds the network and optimiser on `device` (fresh from the run seed, or from the
    /// newest checkpoint when resuming) and publishes version 0 or the checkpoint's.
    pub fn new(settings: LearnerSettings, device: DeviceChoice) -> Result<Self, LearnerError> {
        let config = &settings.config;
        let training_device = device.training_device()?;
        let start = start::start(
            config,
            &settings.checkpoint_dir,
            settings.resume,
            &training_device,
            device,
        )?;
        let env_bounds = EnvBounds::new(config)?;
        let intake = Arc::new(Intake::new(
            ChunkRules::new(&settings.run_id, config),
            config.run.mode,
            config.run.max_policy_lag,
            config.batch_steps(),
            start.version,
            start.counters,
        ));
        let bounds = StepBounds::new(
            config,
            &env_bounds,
            start.phase,
            &start.encoders,
            &start.aux,
        )?;
        intake.set_bounds(start.version, bounds);
        let explore = match start.phase {
            Phase::Explore => config.aux.explore_steps,
            _ => 0,
        };
        let frames = FrameStore::new(
            &settings.run_id,
            explore,
            config.actors.count,
            frame_size(config),
        );
        let (weights_tx, weights) = watch::channel(Arc::new(Published::initial(&start)));
        let trainer = Trainer {
            settings,
            device: training_device,
            device_choice: device,
            algorithm: start.algorithm,
            trained_steps: start.trained_steps,
            version: start.version,
            phase: start.phase,
            lambda: start.lambda,
            encoders: start.encoders,
            aux: start.aux,
            encoding: start.encoding,
            intake,
            frames: Arc::new(frames),
            weights_tx,
            weights,
            identity: Arc::new(Identity::new()),
            resumed: start.resumed,
            lr_scale: start.lr_scale,
            rollbacks: start.rollbacks,
            env_bounds,
        };
        trainer.publish(trainer.trained_steps >= trainer.settings.config.run.total_steps)?;
        Ok(trainer)
    }

    /// The phase the learner is in.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Trains until the step budget is spent, the coordinator says the run is over, or `stop`
    /// is set; writes a final checkpoint either way.
    pub fn run(
        mut self,
        coordinator: CoordinatorClient,
        runtime: tokio::runtime::Handle,
        stop: Arc<AtomicBool>,
    ) -> Result<TrainSummary, LearnerError> {
        let total_steps = self.settings.config.run.total_steps;
        let link = Link {
            coordinator: &coordinator,
            runtime: &runtime,
            stop: &stop,
        };
        let started = Instant::now();
        let mut clock = Clock {
            busy: 0.0,
            last_update: Instant::now(),
            last_checkpoint: String::new(),
        };
        let mut finished = self.trained_steps >= total_steps;
        while !finished && !stop.load(Ordering::Relaxed) {
            let step = match self.phase {
                Phase::Explore => self.explore(&link)?,
                Phase::Encoder => self.encode(&link, &mut clock)?,
                Phase::Aux(_) | Phase::Aup | Phase::Policy => self.update(&link, &mut clock)?,
            };
            let (ack, mut foreseen) = match step {
                Step::Waiting => continue,
                Step::Stopped => break,
                Step::Reported { ack, foreseen } => (ack, foreseen),
            };
            // The coordinator hears of an update before the actors do, so that it knows the
            // run is over by the time they stop.
            finished = ack.finished || self.trained_steps >= total_steps;
            if ack.finished && self.trained_steps < total_steps {
                tracing::info!("the coordinator ended the run");
                if clock.last_checkpoint != CheckpointName(self.version).to_string() {
                    clock.last_checkpoint = self.write_checkpoint()?;
                }
            }
            let next = Phase::decode(ack.phase, ack.aux_index);
            let phase_changes = matches!(next, Some(next) if next != self.phase);
            if let Some(lambda) = foreseen.filter(|_| !finished) {
                if phase_changes || lambda != ack.lambda {
                    // The coordinator decides; the learner only ran ahead on the same pure
                    // schedule, so two answers mean the two read different configs or the
                    // schedule is not pure: a bug, not a case to smooth over.
                    tracing::error!(
                        foreseen_lambda = lambda,
                        lambda = ack.lambda,
                        phase_changes,
                        "the learner's schedule disagrees with the coordinator's: please report this bug"
                    );
                }
            }
            self.lambda = ack.lambda;
            match next {
                Some(next) if next != self.phase && !finished => {
                    self.enter(next)?;
                    clock.last_checkpoint = self.write_checkpoint()?;
                    foreseen = None;
                }
                _ => {}
            }
            if foreseen.is_none() || finished {
                self.publish(finished)?;
            }
        }
        if stop.load(Ordering::Relaxed) && !finished {
            // Interrupted: keep what was learnt since the last checkpoint. The intake stays
            // open: telling actors the run is over would end them, and the run is not over.
            self.write_checkpoint()?;
        } else {
            self.intake.finish();
        }
        tracing::info!(checkpoint = %clock.last_checkpoint, version = self.version, "training finished");
        Ok(TrainSummary {
            policy_version: self.version,
            trained_steps: self.trained_steps,
            busy_seconds: clock.busy,
            wall_seconds: started.elapsed().as_secs_f64(),
            counters: self.intake.counters(),
        })
    }

    /// Explore phase: once every actor's frames are in, saves them and reports the steps.
    fn explore(&mut self, link: &Link) -> Result<Step, LearnerError> {
        if !self.frames.complete() {
            std::thread::sleep(Duration::from_millis(50));
            return Ok(Step::Waiting);
        }
        let data = self.frames.frames();
        let path = self.settings.checkpoint_dir.join("frames.u8");
        std::fs::create_dir_all(&self.settings.checkpoint_dir)
            .and_then(|_| frames::save(&path, &data))
            .map_err(|e| LearnerError::Frames {
                path: path.clone(),
                why: e.to_string(),
            })?;
        self.trained_steps += self.frames.stored();
        tracing::info!(frames = self.frames.stored(), "exploration done");
        self.encoding.set_frames(data);
        let ack = self.report(link, None, String::new(), (0, 0.0), LatentSpread::default())?;
        Ok(Step::Reported {
            ack,
            foreseen: None,
        })
    }

    /// Encoder phase: fits the CB-VAEs; the last epoch's report moves the run on.
    fn encode(&mut self, link: &Link, clock: &mut Clock) -> Result<Step, LearnerError> {
        let fit_start = Instant::now();
        let ack = self.fit_encoders(link)?;
        clock.busy += fit_start.elapsed().as_secs_f64();
        Ok(match ack {
            Some(ack) => Step::Reported {
                ack,
                foreseen: None,
            },
            None => Step::Stopped,
        })
    }

    /// A training phase: one update on the next full batch, its checkpoint and its report.
    fn update(&mut self, link: &Link, clock: &mut Clock) -> Result<Step, LearnerError> {
        let total_steps = self.settings.config.run.total_steps;
        let checkpoint_every = self.settings.config.learner.checkpoint_every;
        let learning_rate = self.lr_scale
            * self
                .algorithm
                .learning_rate(self.trained_steps, total_steps);
        let Some((chunks, version)) = self.intake.take_batch(Duration::from_millis(200)) else {
            return Ok(Step::Waiting);
        };
        tracing::debug!(version, chunks = chunks.len(), "batch complete");
        let update_start = Instant::now();
        let update = self.algorithm.update(&chunks, version, learning_rate);
        let injected = injected_divergence(self.version + 1);
        if let Some(what) = divergence(&update, &*self.algorithm).or(injected) {
            // Either way the diverged weights are never published; a rollback publishes the
            // restored ones as the next version, so actors waiting for it go on.
            self.roll_back(what, clock)?;
        }
        self.version += 1;
        self.trained_steps += update.steps;
        let update_seconds = update_start.elapsed().as_secs_f64();
        clock.busy += update_seconds;
        let interval_seconds = clock.last_update.elapsed().as_secs_f64();
        clock.last_update = Instant::now();
        self.intake.advance(self.version);
        let done = self.trained_steps >= total_steps;
        // The coordinator's answer is a pure function of the counters (the same schedule):
        // when it cannot end the run or change the phase, the weights go out now, and the
        // report, the checkpoint and the logs overlap the actors' next rollout instead of
        // delaying it.
        let mut foreseen = None;
        if !done {
            foreseen = self.foresee();
            if let Some(lambda) = foreseen {
                self.lambda = lambda;
                self.publish(false)?;
            }
        }
        let checkpoint_name = if self.version.is_multiple_of(checkpoint_every) || done {
            let name = self.write_checkpoint()?;
            clock.last_checkpoint = name.clone();
            name
        } else {
            String::new()
        };
        self.log_update(&update, interval_seconds, update_seconds);
        let mut metrics = self.metrics(&update, update_seconds, interval_seconds);
        let figures = diagnostics::batch(&chunks);
        metrics.reward_mean = figures.reward_mean;
        metrics.penalty_mean = figures.penalty_mean;
        metrics.penalty_median = figures.penalty_median;
        metrics.penalty_p95 = figures.penalty_p95;
        let ack = self.report(
            link,
            Some(metrics),
            checkpoint_name,
            (0, 0.0),
            LatentSpread::default(),
        )?;
        Ok(Step::Reported { ack, foreseen })
    }

    /// An update diverged (`what` is not finite): stops the run, or, with
    /// `ppo.on_divergence = "rollback"` and rollbacks left, restores the newest good checkpoint
    /// of this phase and lowers the learning rate. The counters go on: the batch was spent.
    fn roll_back(&mut self, what: String, clock: &Clock) -> Result<(), LearnerError> {
        let ppo = &self.settings.config.ppo;
        let diverged = |what: String| LearnerError::Diverged {
            version: self.version + 1,
            what,
            checkpoint: match clock.last_checkpoint.as_str() {
                "" => "the one this run started from, if any".to_string(),
                name => name.to_string(),
            },
        };
        if ppo.on_divergence == OnDivergence::Stop {
            return Err(diverged(what));
        }
        if self.rollbacks >= ppo.max_rollbacks {
            return Err(diverged(format!(
                "{what}, after {} rollbacks (ppo.max_rollbacks)",
                self.rollbacks
            )));
        }
        let restored = start::newest_good(
            &self.settings.checkpoint_dir,
            &self.settings.config,
            &self.device,
            self.device_choice,
        )?;
        let (saved, algorithm) = match restored {
            Some((saved, phase, algorithm)) if phase == self.phase => (saved, algorithm),
            _ => {
                return Err(diverged(format!(
                    "{what}; no good checkpoint of the {} phase to roll back to",
                    self.phase.name()
                )))
            }
        };
        self.algorithm = algorithm;
        self.rollbacks += 1;
        self.lr_scale *= ppo.rollback_lr_factor;
        tracing::warn!(
            update = self.version + 1,
            what,
            restored = saved.state.policy_version,
            rollback = self.rollbacks,
            of = ppo.max_rollbacks,
            learning_rate_factor = self.lr_scale,
            "update diverged: rolled back to the newest good checkpoint with a lower learning rate"
        );
        Ok(())
    }

    /// Fits the CB-VAEs not yet fitted, reporting every epoch; the last report's ack (which
    /// moves the run to the aux phase). `None` when stopped.
    fn fit_encoders(&mut self, link: &Link) -> Result<Option<UpdateAck>, LearnerError> {
        let config = self.settings.config.clone();
        let mut ack = None;
        while (self.encoders.len() as u32) < config.aux.count {
            if link.stop.load(Ordering::Relaxed) {
                // The fit stays: the interrupted run's checkpoint keeps it.
                return Ok(None);
            }
            let started = Instant::now();
            let done = self.encoders.len() as u32;
            let epoch = self
                .encoding
                .epoch(&config, done, &self.device, self.device_choice)?;
            let mut spread = LatentSpread::default();
            let mut checkpoint_name = String::new();
            if let Some((encoder, latent)) = epoch.fitted {
                self.encoders.push(encoder);
                spread = latent;
            } else if epoch
                .epoch
                .is_multiple_of(config.learner.fit_checkpoint_every)
            {
                checkpoint_name = self.write_checkpoint()?;
            }
            let metrics = UpdateMetrics {
                update_seconds: started.elapsed().as_secs_f64(),
                ..UpdateMetrics::default()
            };
            ack = Some(self.report(
                link,
                Some(metrics),
                checkpoint_name,
                (epoch.epoch, epoch.loss),
                spread,
            )?);
        }
        Ok(ack)
    }

    /// Moves to `next`: an aux agent that finished is frozen, and the next phase's network
    /// starts fresh. Publishes a new version, so actors switch.
    fn enter(&mut self, next: Phase) -> Result<(), LearnerError> {
        if let Phase::Aux(_) = self.phase {
            self.aux.push(Bytes::from(self.algorithm.frozen_weights()?));
        }
        tracing::info!(
            from = self.phase.name(),
            to = next.name(),
            trained_steps = self.trained_steps,
            "phase change"
        );
        if next.trains_policy() {
            self.algorithm = start::build_algorithm(
                &self.settings.config,
                next,
                &self.device,
                self.device_choice,
            )?;
        }
        self.phase = next;
        self.version += 1;
        let bounds = StepBounds::new(
            &self.settings.config,
            &self.env_bounds,
            next,
            &self.encoders,
            &self.aux,
        )?;
        self.intake.set_bounds(self.version, bounds);
        self.intake.advance(self.version);
        Ok(())
    }

    fn log_update(&self, update: &Update, interval: f64, seconds: f64) {
        let stats = &update.stats;
        tracing::info!(
            version = self.version,
            phase = self.phase.name(),
            trained_steps = self.trained_steps,
            policy_loss = stats.policy_loss,
            value_loss = stats.value_loss,
            entropy = stats.entropy,
            approx_kl = stats.approx_kl,
            clip_fraction = stats.clip_fraction,
            explained_variance = stats.explained_variance,
            grad_norm = stats.grad_norm,
            learning_rate = stats.learning_rate,
            steps_per_sec = update.steps as f64 / interval.max(1e-9),
            policy_lag_max = update.lags.iter().copied().max().unwrap_or(0),
            update_seconds = seconds,
            "update"
        );
    }

    fn metrics(
        &self,
        update: &Update,
        update_seconds: f64,
        interval_seconds: f64,
    ) -> UpdateMetrics {
        let (stats, lags) = (&update.stats, &update.lags);
        let lag_max = lags.iter().copied().max().unwrap_or(0);
        let lag_mean = lags.iter().sum::<u64>() as f64 / lags.len().max(1) as f64;
        UpdateMetrics {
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
            td_loss: stats.dqn.map(|d| d.td_loss),
            q_mean: stats.dqn.map(|d| d.q_mean),
            ..UpdateMetrics::default()
        }
    }

    /// Reports the current counters; the coordinator's answer, or the local schedule's when
    /// the coordinator cannot be reached (the same pure function of the counters).
    fn report(
        &self,
        link: &Link,
        metrics: Option<UpdateMetrics>,
        checkpoint: String,
        (encoder_epoch, encoder_loss): (u32, f64),
        spread: LatentSpread,
    ) -> Result<UpdateAck, LearnerError> {
        let counters = self.intake.counters();
        let (phase, aux_index) = self.phase.to_wire();
        let checkpoint_digest = if checkpoint.is_empty() {
            String::new()
        } else {
            checkpoint::state_digest(&self.settings.checkpoint_dir.join(&checkpoint))?
        };
        let report = UpdateReport {
            header: Some(aup_proto::header(&self.settings.run_id)),
            policy_version: self.version,
            trained_steps: self.trained_steps,
            accepted_steps: counters.accepted_steps,
            stale_steps: counters.stale_steps,
            rejected_chunks: counters.rejected_chunks,
            metrics,
            checkpoint,
            phase: phase as i32,
            aux_index,
            encoders_done: self.encoders.len() as u32,
            encoder_loss,
            encoder_epoch,
            latent_mean_std: spread.mean_std,
            latent_sigma_mean: spread.sigma_mean,
            credential: self.identity.credential(),
            checkpoint_digest,
            step_credits: self.intake.ledger().take(),
        };
        let credits = report.step_credits.clone();
        let answer = report_update(link.coordinator, link.runtime, report);
        if !matches!(answer, Ok(Some(_))) {
            // Not delivered: the next report carries these credits too.
            self.intake.ledger().restore(credits);
        }
        Ok(answer?.unwrap_or_else(|| {
            let schedule = self.settings.config.schedule();
            let (phase, aux_index) = schedule
                .phase_at(self.trained_steps, self.encoders.len() as u32)
                .to_wire();
            UpdateAck {
                finished: false,
                phase: phase as i32,
                aux_index,
                lambda: schedule.lambda_at(self.trained_steps),
            }
        }))
    }

    /// The checkpoint this learner resumed from (`update-NNNNNNNN`), "" when it started fresh:
    /// what it tells the coordinator when it asks for the lease.
    pub fn resumed_from(&self) -> String {
        self.resumed
            .map(|v| CheckpointName(v).to_string())
            .unwrap_or_default()
    }

    /// The proof this learner gives for the lease: over the coordinator's `challenge` and the
    /// `address` it serves at, keyed by the digest of the checkpoint it resumed from ("" when
    /// it started fresh, or the checkpoint cannot be read back).
    pub fn lease_proof(&self, challenge: &str, address: &str) -> String {
        let Some(version) = self.resumed else {
            return String::new();
        };
        match checkpoint::state_digest(
            &self
                .settings
                .checkpoint_dir
                .join(CheckpointName(version).to_string()),
        ) {
            Ok(digest) => aup_proto::lease_proof::prove(&digest, challenge, address),
            Err(e) => {
                tracing::warn!(error = %e, "the checkpoint resumed from cannot be read back: no lease proof");
                String::new()
            }
        }
    }

    /// The lambda of the next version when the schedule keeps the current phase after this
    /// update; `None` when the phase changes (the coordinator's answer is awaited then).
    fn foresee(&self) -> Option<f64> {
        let schedule = self.settings.config.schedule();
        let phase = schedule.phase_at(self.trained_steps, self.encoders.len() as u32);
        (phase == self.phase).then(|| schedule.lambda_at(self.trained_steps))
    }

    fn publish(&self, finished: bool) -> Result<(), LearnerError> {
        let encoder = match self.phase {
            Phase::Aux(i) => self.encoders.get(i as usize).cloned().unwrap_or_default(),
            _ => Bytes::new(),
        };
        let aux = if self.phase == Phase::Aup {
            self.aux.clone()
        } else {
            Vec::new()
        };
        let assets = match self.phase {
            Phase::Aux(i) if !encoder.is_empty() => format!("aux-{i}"),
            Phase::Aup => format!("aup-{}", self.aux.len()),
            _ => String::new(),
        };
        let bytes = self.algorithm.weights()?;
        let published = Published {
            version: self.version,
            bytes: Bytes::from(bytes),
            trained_steps: self.trained_steps,
            finished,
            phase: self.phase,
            lambda: self.lambda,
            encoder,
            aux,
            assets,
        };
        self.weights_tx.send_replace(Arc::new(published));
        tracing::debug!(version = self.version, finished, "weights published");
        Ok(())
    }

    fn write_checkpoint(&self) -> Result<String, LearnerError> {
        let counters = self.intake.counters();
        let saved = self.algorithm.save()?;
        let (fit, fit_epochs, frames_sha256) = match self.encoding.checkpoint_part()? {
            Some((epochs, state, sha)) => (Some(state), epochs, sha),
            None => (None, 0, String::new()),
        };
        let checkpoint = Checkpoint {
            state: LearnerState {
                policy_version: self.version,
                trained_steps: self.trained_steps,
                accepted_steps: counters.accepted_steps,
                stale_steps: counters.stale_steps,
                rejected_chunks: counters.rejected_chunks,
                rng: saved.rng,
                phase: self.phase.name().to_string(),
                aux_index: self.phase.aux_index(),
                encoders_done: self.encoders.len() as u32,
                aux_done: self.aux.len() as u32,
                lambda: self.lambda,
                has_target: saved.target.is_some(),
                lr_scale: self.lr_scale,
                rollbacks: self.rollbacks,
                fit_epochs,
                frames_sha256,
                // Filled in by checkpoint::write from the bytes it writes.
                sha256: Default::default(),
            },
            policy: saved.policy,
            optimizer: saved.optimizer,
            encoders: self.encoders.iter().map(|b| b.to_vec()).collect(),
            aux: self.aux.iter().map(|b| b.to_vec()).collect(),
            target: saved.target,
            fit,
        };
        let name = checkpoint::write(
            &self.settings.checkpoint_dir,
            &checkpoint,
            self.settings.config.learner.keep_checkpoints,
        )?;
        tracing::info!(checkpoint = %name, phase = self.phase.name(), "checkpoint written");
        Ok(name)
    }
}

/// What the training thread talks to and checks while it trains.
struct Link<'a> {
    coordinator: &'a CoordinatorClient,
    runtime: &'a tokio::runtime::Handle,
    stop: &'a AtomicBool,
}

/// Wall-time bookkeeping of the training loop.
struct Clock {
    /// Seconds inside updates and CB-VAE epochs.
    busy: f64,
    last_update: Instant,
    last_checkpoint: String,
}

/// What one pass of the training loop came to.
enum Step {
    /// Nothing to do yet (frames or a batch still coming).
    Waiting,
    /// Stopped in the middle of a phase.
    Stopped,
    /// A report went to the coordinator: its answer, and the lambda the weights already went
    /// out with if the learner published ahead of it.
    Reported {
        ack: UpdateAck,
        foreseen: Option<f64>,
    },
}

/// The fault-injection hook behind the divergence tests: `AUP_FAULT_DIVERGE_AT=V` makes the
/// update to version V count as diverged (once per process), as a NaN loss would.
fn injected_divergence(version: u64) -> Option<String> {
    static FIRED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    let at: u64 = std::env::var("AUP_FAULT_DIVERGE_AT").ok()?.parse().ok()?;
    (at == version && !FIRED.swap(true, Ordering::Relaxed))
        .then(|| "a non-finite loss injected by AUP_FAULT_DIVERGE_AT".to_string())
}

/// Sends one update report, retrying briefly; the coordinator's ack, or `None` when it stays
/// away (which costs the metrics line, not the training). A report refused as not the lease
/// holder's ends this learner.
fn report_update(
    coordinator: &CoordinatorClient,
    runtime: &tokio::runtime::Handle,
    report: UpdateReport,
) -> Result<Option<UpdateAck>, LearnerError> {
    let mut backoff = Backoff::new(Duration::from_millis(100), Duration::from_millis(1600));
    for attempt in 0..5u32 {
        let mut client = coordinator.clone();
        let request = report.clone();
        match runtime.block_on(async move { client.report_update(request).await }) {
            Ok(reply) => return Ok(Some(reply.into_inner())),
            Err(status) if status.code() == tonic::Code::PermissionDenied => {
                return Err(LearnerError::LostLease(status.message().to_string()));
            }
            Err(status) if !retryable(status.code()) => {
                // Refused for what the report is: sending it again changes nothing.
                tracing::warn!(error = %status.message(), code = ?status.code(), "update report refused");
                return Ok(None);
            }
            Err(status) => {
                tracing::warn!(attempt, error = %status.message(), code = ?status.code(), "update report failed");
                backoff.wait();
            }
        }
    }
    Ok(None)
}
