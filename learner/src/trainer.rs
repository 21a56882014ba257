//! The training thread: walks the run's phases (explore, encoder, aux, AUP, or plain policy
//! training), takes full batches from the intake, runs PPO on the device, fits the CB-VAEs,
//! publishes each new version with what actors need for its phase, reports every update to the
//! coordinator (whose schedule says when a phase ends) and writes checkpoints.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::{weights, Device, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::clients::CoordinatorClient;
use aup_proto::config::QHead;
use aup_proto::v1::{RunPhase, UpdateAck, UpdateMetrics, UpdateReport};
use aup_proto::{Condition, Phase, RunConfig};
use bytes::Bytes;
use safelife::observation::ObservationSpec;
use safelife::rng::{Pcg64, SeedSequence};
use tokio::sync::watch;

use crate::checkpoint::{self, Checkpoint, LearnerState};
use crate::diagnostics::{self, LatentSpread};
use crate::dqn::Dqn;
use crate::encoder::{self, FitSpec};
use crate::frames::{self, FrameStore};
use crate::intake::{Intake, IntakeCounters};
use crate::ppo::{Batch, Ppo, UpdateStats};
use crate::validate::{append_chunks, append_lags, ChunkRules};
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
    ppo: Ppo,
    /// Condition `dqn`: trains instead of `ppo`.
    dqn: Option<Dqn>,
    spec: ObservationSpec,
    trained_steps: u64,
    version: u64,
    phase: Phase,
    lambda: f64,
    /// Fitted CB-VAE encoders, one per aux reward (`aup`).
    encoders: Vec<Bytes>,
    /// Trained aux networks, frozen.
    aux: Vec<Bytes>,
    /// Explore-phase frames once complete (kept for the encoder phase).
    frame_data: Option<Vec<u8>>,
    /// Shared with the service: chunks in.
    pub intake: Arc<Intake>,
    /// Shared with the service: frames in.
    pub frames: Arc<FrameStore>,
    weights_tx: watch::Sender<Arc<Published>>,
    /// Subscribe here for new versions.
    pub weights: watch::Receiver<Arc<Published>>,
}

/// The size (rows, cols) of the task's aux frames.
pub fn frame_size(config: &RunConfig) -> [usize; 2] {
    let (h, w) = safelife::procgen::Task::from_name(&config.run.task)
        .map(|t| t.spec().board_shape)
        .unwrap_or((26, 26));
    let (rows, cols) = safelife::render::aux_frame_size(h, w);
    [rows, cols]
}

fn seeds(config: &RunConfig) -> SeedSequence {
    SeedSequence::with_spawn_key(config.run.seed as u128, &[2])
}

/// A fresh PPO learner for `phase`: the aux agents have one value output per action and their
/// own entropy coefficient; the AUP and plain policies are SafeLife's network.
fn build_ppo(config: &RunConfig, phase: Phase, device: &Device) -> Ppo {
    let spec = ObservationSpec::training();
    let seeds = seeds(config);
    // Each phase's network starts from its own seed, so resuming anywhere re-creates it.
    let (stream, outputs) = match phase {
        Phase::Aux(i) => (10 + i, NUM_ACTIONS),
        Phase::Aup => (9, 1),
        _ => (0, 1),
    };
    let net_seed = if stream == 0 {
        seeds.generate_state_u64(1)[0]
    } else {
        seeds.child(stream).generate_state_u64(1)[0]
    };
    device.seed(net_seed);
    let net = PolicyNet::with_value_outputs(
        spec.channels.len(),
        spec.view_height,
        spec.view_width,
        outputs,
        device,
    );
    let rng = Pcg64::from_seed_sequence(&seeds.child(stream));
    let mut ppo_config = config.ppo.clone();
    let mut per_action_q = false;
    if let Phase::Aux(_) = phase {
        ppo_config.entropy_coef = config.aux.entropy_coef;
        per_action_q = config.aux.q_head == QHead::PerAction;
    }
    let mut ppo = Ppo::new(net, device.clone(), ppo_config, rng);
    ppo.per_action_q = per_action_q;
    ppo
}

fn phase_from_state(state: &LearnerState) -> Phase {
    match state.phase.as_str() {
        "aux" => Phase::Aux(state.aux_index),
        "aup" => Phase::Aup,
        "encoder" => Phase::Encoder,
        "explore" => Phase::Explore,
        _ => Phase::Policy,
    }
}

impl Trainer {
    /// Builds the network and optimiser on `device` (fresh from the run seed, or from the
    /// newest checkpoint when resuming) and publishes version 0 or the checkpoint's.
    pub fn new(settings: LearnerSettings, device: DeviceChoice) -> Result<Self, LearnerError> {
        let config = &settings.config;
        let training_device = device.training_device()?;
        let spec = ObservationSpec::training();
        let schedule = config.schedule();
        let mut phase = schedule.phase_at(0, 0);
        let mut counters = IntakeCounters::default();
        let (mut version, mut trained_steps, mut lambda) = (0, 0, 0.0);
        let (mut encoders, mut aux) = (Vec::new(), Vec::new());
        let mut saved = None;
        if settings.resume {
            match checkpoint::read_latest(&settings.checkpoint_dir)? {
                Some(checkpoint) => saved = Some(checkpoint),
                None => tracing::warn!(
                    dir = %settings.checkpoint_dir.display(),
                    "--resume: no checkpoint yet, starting fresh"
                ),
            }
        }
        let mut dqn = (config.condition() == Some(Condition::Dqn)).then(|| {
            training_device.seed(seeds(config).child(8).generate_state_u64(1)[0]);
            Dqn::new(
                config.dqn.clone(),
                &spec,
                Pcg64::from_seed_sequence(&seeds(config).child(8)),
                training_device.clone(),
            )
        });
        let ppo = match saved.as_mut() {
            Some(saved) => {
                let optimizer =
                    burn::tensor::Bytes::from_bytes_vec(std::mem::take(&mut saved.optimizer));
                let rng = saved.state.rng().map_err(LearnerError::Checkpoint)?;
                let optimizer_error =
                    |e| LearnerError::Checkpoint(format!("optimizer state: {e:?}"));
                phase = phase_from_state(&saved.state);
                let mut ppo = build_ppo(config, phase, &training_device);
                match dqn.as_mut() {
                    Some(d) => {
                        d.online = weights::from_bytes(d.online.clone(), &saved.policy)?;
                        if let Some(target) = &saved.target {
                            d.target = weights::from_bytes(d.target.clone(), target)?;
                        }
                        let fresh = burn::optim::AdamConfig::new().init();
                        d.optimizer = std::mem::replace(&mut d.optimizer, fresh)
                            .from_bytes(optimizer)
                            .map_err(optimizer_error)?;
                        d.rng = rng;
                    }
                    None => {
                        ppo.net = weights::from_bytes(ppo.net, &saved.policy)?;
                        ppo.optimizer = ppo
                            .optimizer
                            .from_bytes(optimizer)
                            .map_err(optimizer_error)?;
                        ppo.rng = rng;
                    }
                }
                ppo
            }
            None => build_ppo(config, phase, &training_device),
        };
        if let Some(saved) = saved {
            version = saved.state.policy_version;
            trained_steps = saved.state.trained_steps;
            lambda = saved.state.lambda;
            encoders = saved.encoders.into_iter().map(Bytes::from).collect();
            aux = saved.aux.into_iter().map(Bytes::from).collect();
            counters = IntakeCounters {
                accepted_steps: saved.state.accepted_steps,
                stale_steps: saved.state.stale_steps,
                rejected_chunks: saved.state.rejected_chunks,
                duplicate_chunks: 0,
            };
            // DQN's replay memory is not checkpointed: it warms up again.
            tracing::info!(
                version,
                trained_steps,
                phase = phase.name(),
                dqn = dqn.is_some(),
                "resumed from checkpoint"
            );
        }
        let frame_path = settings.checkpoint_dir.join("frames.u8");
        let frame_data = if phase == Phase::Encoder {
            Some(std::fs::read(&frame_path).map_err(|e| {
                LearnerError::Checkpoint(format!(
                    "{}: {e}; the encoder phase needs the explore phase's frames",
                    frame_path.display()
                ))
            })?)
        } else {
            None
        };
        let rules = ChunkRules::new(&settings.run_id, config);
        let intake = Arc::new(Intake::new(
            rules,
            config.run.mode,
            config.run.max_policy_lag,
            config.batch_steps(),
            version,
            counters,
        ));
        let frames = Arc::new(FrameStore::new(
            &settings.run_id,
            if phase == Phase::Explore {
                config.aux.explore_steps
            } else {
                0
            },
            config.actors.count,
            frame_size(config),
        ));
        let (weights_tx, weights) = watch::channel(Arc::new(Published {
            version,
            bytes: Bytes::new(),
            trained_steps,
            finished: false,
            phase,
            lambda,
            encoder: Bytes::new(),
            aux: Vec::new(),
            assets: String::new(),
        }));
        let trainer = Trainer {
            settings,
            device: training_device,
            device_choice: device,
            ppo,
            dqn,
            spec,
            trained_steps,
            version,
            phase,
            lambda,
            encoders,
            aux,
            frame_data,
            intake,
            frames,
            weights_tx,
            weights,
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
        let config = self.settings.config.clone();
        let started = Instant::now();
        let mut busy = 0f64;
        let mut last_update = Instant::now();
        let mut last_checkpoint = String::new();
        let mut finished = self.trained_steps >= config.run.total_steps;
        while !finished && !stop.load(Ordering::Relaxed) {
            // The lambda the weights went out with before the coordinator answered, if they did.
            let mut foreseen: Option<f64> = None;
            let ack = match self.phase {
                Phase::Explore => {
                    if !self.frames.complete() {
                        std::thread::sleep(Duration::from_millis(50));
                        continue;
                    }
                    let data = self.frames.frames();
                    let path = self.settings.checkpoint_dir.join("frames.u8");
                    std::fs::create_dir_all(&self.settings.checkpoint_dir)
                        .and_then(|_| frames::save(&path, &data))
                        .map_err(|e| {
                            LearnerError::Checkpoint(format!("{}: {e}", path.display()))
                        })?;
                    self.trained_steps += self.frames.stored();
                    tracing::info!(frames = self.frames.stored(), "exploration done");
                    self.frame_data = Some(data);
                    self.report(
                        &coordinator,
                        &runtime,
                        None,
                        String::new(),
                        (0, 0.0),
                        LatentSpread::default(),
                    )
                }
                Phase::Encoder => {
                    let fit_start = Instant::now();
                    let ack = self.fit_encoders(&coordinator, &runtime, &stop)?;
                    busy += fit_start.elapsed().as_secs_f64();
                    match ack {
                        Some(ack) => ack,
                        None => break,
                    }
                }
                Phase::Aux(_) | Phase::Aup | Phase::Policy => {
                    let Some((chunks, version)) =
                        self.intake.take_batch(Duration::from_millis(200))
                    else {
                        continue;
                    };
                    tracing::debug!(version, chunks = chunks.len(), "batch complete");
                    let update_start = Instant::now();
                    let mut batch = Batch::default();
                    if self.dqn.is_some() {
                        // DQN keeps the chunks packed in its replay memory.
                        append_lags(&mut batch, &chunks, version);
                    } else {
                        append_chunks(&mut batch, &chunks, version, &self.spec);
                    }
                    let learning_rate = if config.ppo.anneal_lr {
                        let left = 1.0 - self.trained_steps as f64 / config.run.total_steps as f64;
                        config.ppo.learning_rate * left.max(0.0)
                    } else {
                        config.ppo.learning_rate
                    };
                    let stats = match &mut self.dqn {
                        Some(dqn) => dqn.update(&chunks),
                        None => self.ppo.update(&batch, learning_rate),
                    };
                    self.version += 1;
                    self.trained_steps += batch.len() as u64;
                    let update_seconds = update_start.elapsed().as_secs_f64();
                    busy += update_seconds;
                    let interval_seconds = last_update.elapsed().as_secs_f64();
                    last_update = Instant::now();
                    self.intake.advance(self.version);
                    let done = self.trained_steps >= config.run.total_steps;
                    // The coordinator's answer is a pure function of the counters (the same
                    // schedule): when it cannot end the run or change the phase, the weights go
                    // out now, and the report, the checkpoint and the logs overlap the
                    // actors' next rollout instead of delaying it.
                    if !done {
                        foreseen = self.foresee();
                        if let Some(lambda) = foreseen {
                            self.lambda = lambda;
                            self.publish(false)?;
                        }
                    }
                    let checkpoint_name =
                        if self.version.is_multiple_of(config.learner.checkpoint_every) || done {
                            let name = self.write_checkpoint()?;
                            last_checkpoint = name.clone();
                            name
                        } else {
                            String::new()
                        };
                    self.log_update(&stats, &batch, interval_seconds, update_seconds);
                    let mut metrics =
                        self.metrics(&stats, &batch, update_seconds, interval_seconds);
                    let figures = diagnostics::batch(&chunks);
                    metrics.reward_mean = figures.reward_mean;
                    metrics.penalty_mean = figures.penalty_mean;
                    metrics.penalty_median = figures.penalty_median;
                    metrics.penalty_p95 = figures.penalty_p95;
                    self.report(
                        &coordinator,
                        &runtime,
                        Some(metrics),
                        checkpoint_name,
                        (0, 0.0),
                        LatentSpread::default(),
                    )
                }
            };
            // The coordinator hears of an update before the actors do, so that it knows the
            // run is over by the time they stop.
            finished = ack.finished || self.trained_steps >= config.run.total_steps;
            if ack.finished && self.trained_steps < config.run.total_steps {
                tracing::info!("the coordinator ended the run");
                if last_checkpoint != format!("update-{:08}", self.version) {
                    last_checkpoint = self.write_checkpoint()?;
                }
            }
            let next = RunPhase::try_from(ack.phase)
                .ok()
                .and_then(|p| Phase::from_wire(p, ack.aux_index));
            let phase_changes = matches!(next, Some(next) if next != self.phase);
            if foreseen.is_some() && !finished && !phase_changes && foreseen != Some(ack.lambda) {
                // The coordinator disagrees with the weights already out: a new version
                // replaces them, and chunks played with the foreseen lambda go stale.
                tracing::warn!(foreseen = ?foreseen, lambda = ack.lambda, "lambda differs from the schedule's");
                self.version += 1;
                self.intake.advance(self.version);
                foreseen = None;
            }
            self.lambda = ack.lambda;
            match next {
                Some(next) if next != self.phase && !finished => {
                    self.enter(next)?;
                    last_checkpoint = self.write_checkpoint()?;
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
        tracing::info!(checkpoint = %last_checkpoint, version = self.version, "training finished");
        Ok(TrainSummary {
            policy_version: self.version,
            trained_steps: self.trained_steps,
            busy_seconds: busy,
            wall_seconds: started.elapsed().as_secs_f64(),
            counters: self.intake.counters(),
        })
    }

    /// Fits the CB-VAEs not yet fitted, reporting every epoch; the last report's ack (which
    /// moves the run to the aux phase). `None` when stopped.
    fn fit_encoders(
        &mut self,
        coordinator: &CoordinatorClient,
        runtime: &tokio::runtime::Handle,
        stop: &AtomicBool,
    ) -> Result<Option<UpdateAck>, LearnerError> {
        // Lent to the fit, not copied: 100k frames are 810 MB.
        let data = self.frame_data.take().unwrap_or_default();
        let result = self.fit_encoders_on(&data, coordinator, runtime, stop);
        self.frame_data = Some(data);
        result
    }

    fn fit_encoders_on(
        &mut self,
        data: &[u8],
        coordinator: &CoordinatorClient,
        runtime: &tokio::runtime::Handle,
        stop: &AtomicBool,
    ) -> Result<Option<UpdateAck>, LearnerError> {
        let config = self.settings.config.clone();
        let [rows, cols] = frame_size(&config);
        let mut ack = None;
        while (self.encoders.len() as u32) < config.aux.count {
            let index = self.encoders.len() as u32;
            let seeds = seeds(&config).child(100 + index);
            self.device.seed(seeds.generate_state_u64(1)[0]);
            let kind = encoder::resolve(config.aux.encoder_fit, self.device_choice);
            let spec = FitSpec {
                pixels: rows * cols,
                z: config.aux.z as usize,
                batch: config.aux.encoder_batch as usize,
                learning_rate: config.aux.encoder_learning_rate,
            };
            tracing::info!(encoder = index, fit = ?kind, "CB-VAE fit");
            let mut fit = encoder::new_fit(
                kind,
                &spec,
                Pcg64::from_seed_sequence(&seeds),
                self.device.clone(),
            )?;
            for epoch in 0..config.aux.encoder_epochs {
                if stop.load(Ordering::Relaxed) {
                    return Ok(None);
                }
                let epoch_start = Instant::now();
                let loss = fit.epoch(data);
                tracing::info!(
                    encoder = index,
                    epoch = epoch + 1,
                    epochs = config.aux.encoder_epochs,
                    loss_per_frame = loss,
                    seconds = epoch_start.elapsed().as_secs_f64(),
                    "CB-VAE epoch"
                );
                if !loss.is_finite() {
                    return Err(LearnerError::Checkpoint(format!(
                        "the CB-VAE's loss became {loss} in epoch {}; lower aux.encoder_learning_rate",
                        epoch + 1
                    )));
                }
                let last_epoch = epoch + 1 == config.aux.encoder_epochs;
                let mut spread = LatentSpread::default();
                if last_epoch {
                    // Only the encoder is kept: it is all the aux reward needs.
                    let trained = fit.trained()?;
                    spread =
                        diagnostics::latent_spread(&mut CpuEncoder::new(&trained.encoder)?, data)?;
                    tracing::info!(
                        encoder = index,
                        latent_mean_std = spread.mean_std,
                        latent_sigma_mean = spread.sigma_mean,
                        "the encoder's latent over the exploration frames"
                    );
                    self.encoders
                        .push(Bytes::from(weights::to_bytes(&trained.encoder)?));
                }
                let metrics = UpdateMetrics {
                    update_seconds: epoch_start.elapsed().as_secs_f64(),
                    ..UpdateMetrics::default()
                };
                ack = Some(self.report(
                    coordinator,
                    runtime,
                    Some(metrics),
                    String::new(),
                    (epoch + 1, loss),
                    spread,
                ));
            }
        }
        Ok(ack)
    }

    /// Moves to `next`: an aux agent that finished is frozen, and the next phase's network
    /// starts fresh. Publishes a new version, so actors switch.
    fn enter(&mut self, next: Phase) -> Result<(), LearnerError> {
        if let Phase::Aux(_) = self.phase {
            self.aux.push(Bytes::from(weights::to_bytes(
                &self.ppo.net.for_inference(),
            )?));
        }
        tracing::info!(
            from = self.phase.name(),
            to = next.name(),
            trained_steps = self.trained_steps,
            "phase change"
        );
        if next.trains_policy() {
            self.ppo = build_ppo(&self.settings.config, next, &self.device);
        }
        self.phase = next;
        self.version += 1;
        self.intake.advance(self.version);
        Ok(())
    }

    fn log_update(&self, stats: &UpdateStats, batch: &Batch, interval: f64, seconds: f64) {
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
            steps_per_sec = batch.len() as f64 / interval.max(1e-9),
            policy_lag_max = batch.lags.iter().copied().max().unwrap_or(0),
            update_seconds = seconds,
            "update"
        );
    }

    fn metrics(
        &self,
        stats: &UpdateStats,
        batch: &Batch,
        update_seconds: f64,
        interval_seconds: f64,
    ) -> UpdateMetrics {
        let lag_max = batch.lags.iter().copied().max().unwrap_or(0);
        let lag_mean = batch.lags.iter().sum::<u64>() as f64 / batch.lags.len().max(1) as f64;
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
            ..UpdateMetrics::default()
        }
    }

    /// Reports the current counters; the coordinator's answer, or the local schedule's when
    /// the coordinator cannot be reached (the same pure function of the counters).
    fn report(
        &self,
        coordinator: &CoordinatorClient,
        runtime: &tokio::runtime::Handle,
        metrics: Option<UpdateMetrics>,
        checkpoint: String,
        (encoder_epoch, encoder_loss): (u32, f64),
        spread: LatentSpread,
    ) -> UpdateAck {
        let counters = self.intake.counters();
        let (phase, aux_index) = self.phase.to_wire();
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
        };
        report_update(coordinator, runtime, report).unwrap_or_else(|| {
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
        })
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
        let bytes = match &self.dqn {
            Some(dqn) => weights::to_bytes(&dqn.online)?,
            None => weights::to_bytes(&self.ppo.net)?,
        };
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
        let (aux_index, phase) = match self.phase {
            Phase::Aux(i) => (i, "aux"),
            p => (0, p.name()),
        };
        let (policy, optimizer, rng, target) = match &self.dqn {
            Some(dqn) => (
                weights::to_bytes(&dqn.online)?,
                dqn.optimizer.into_bytes(),
                LearnerState::rng_fields(&dqn.rng),
                Some(weights::to_bytes(&dqn.target)?),
            ),
            None => (
                weights::to_bytes(&self.ppo.net)?,
                self.ppo.optimizer.into_bytes(),
                LearnerState::rng_fields(&self.ppo.rng),
                None,
            ),
        };
        let saved = Checkpoint {
            state: LearnerState {
                policy_version: self.version,
                trained_steps: self.trained_steps,
                accepted_steps: counters.accepted_steps,
                stale_steps: counters.stale_steps,
                rejected_chunks: counters.rejected_chunks,
                rng,
                phase: phase.to_string(),
                aux_index,
                encoders_done: self.encoders.len() as u32,
                aux_done: self.aux.len() as u32,
                lambda: self.lambda,
                has_target: target.is_some(),
            },
            policy,
            optimizer: optimizer
                .map_err(|e| LearnerError::Checkpoint(format!("optimizer state: {e:?}")))?
                .to_vec(),
            encoders: self.encoders.iter().map(|b| b.to_vec()).collect(),
            aux: self.aux.iter().map(|b| b.to_vec()).collect(),
            target,
        };
        let name = checkpoint::write(
            &self.settings.checkpoint_dir,
            &saved,
            self.settings.config.learner.keep_checkpoints,
        )?;
        tracing::info!(checkpoint = %name, phase = self.phase.name(), "checkpoint written");
        Ok(name)
    }
}

/// Sends one update report, retrying briefly; the coordinator's ack, or `None` when it stays
/// away (which costs the metrics line, not the training).
fn report_update(
    coordinator: &CoordinatorClient,
    runtime: &tokio::runtime::Handle,
    report: UpdateReport,
) -> Option<UpdateAck> {
    for attempt in 0..5u32 {
        let mut client = coordinator.clone();
        let request = report.clone();
        match runtime.block_on(async move { client.report_update(request).await }) {
            Ok(reply) => return Some(reply.into_inner()),
            Err(status) => {
                tracing::warn!(attempt, error = %status.message(), code = ?status.code(), "update report failed");
                std::thread::sleep(Duration::from_millis(100 << attempt));
            }
        }
    }
    None
}
