//! aup's actor: registers with the coordinator, pulls the learner's weights, steps its slot's
//! SafeLife envs with that policy, streams fixed-length rollout chunks to the learner and
//! reports finished episodes to the coordinator. It reconnects forever with backoff, and a
//! restarted actor takes the current weights before it acts.
//!
//! # Layout
//! - [`rollout`]: one slot's envs and one chunk's collection, composed of [`behaviour`] (the
//!   acting network; DQN's in [`dqn_actor`]), [`phase_reward`] (the phase's reward) and the
//!   episode recorder of [`recording`].
//! - [`recording`]: recorded episodes, and the way back from a recording to a game.
//! - [`evaluation`]: `aup eval`'s player of a trained network on chosen levels.
//! - this file: the session with the coordinator and the learner, and its retry rules.

pub mod behaviour;
pub mod dqn_actor;
pub mod evaluation;
pub mod level_files;
pub mod phase_reward;
pub mod recording;
pub mod rollout;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use aup_nets::DeviceChoice;
use aup_proto::clients::{self, retryable, Backoff, CoordinatorClient, LearnerClient};
use aup_proto::transport::{Token, Transport};
use aup_proto::v1::{
    Episode, EpisodeReport, FrameAck, FrameChunk, RegisterRequest, Role, RolloutChunk, SubmitAck,
    WeightsRequest,
};
use aup_proto::{Phase, RunConfig, SyncMode};
use tonic::Code;

pub use rollout::Rollout;

/// Errors that end an actor.
#[derive(Debug, thiserror::Error)]
pub enum ActorError {
    /// An evaluation cannot be played as asked.
    #[error(transparent)]
    Eval(#[from] evaluation::EvalError),
    /// The run's level files cannot be played.
    #[error(transparent)]
    LevelFiles(#[from] level_files::LevelFilesError),
    /// The environment failed.
    #[error("environment: {0}")]
    Env(safelife::vec_env::VecEnvError),
    /// The network or device failed.
    #[error(transparent)]
    Nets(#[from] aup_nets::NetsError),
    /// A role refused the actor for good (wrong token, another run, another schema).
    #[error("{role} refused this actor: {message}")]
    Refused {
        /// Which role.
        role: &'static str,
        /// Its message.
        message: String,
    },
    /// Weights came for a phase this actor does not know or cannot act in.
    #[error("weights for phase {phase} (aux index {aux_index}), which is not a training phase: is the learner from another version?")]
    UnknownPhase {
        /// The message's phase number.
        phase: i32,
        /// Its aux index.
        aux_index: u32,
    },
    /// An address is unusable.
    #[error(transparent)]
    Transport(#[from] aup_proto::transport::TransportError),
    /// The coordinator's run config does not parse or fit.
    #[error(transparent)]
    RunConfig(#[from] aup_proto::ConfigError),
    /// The run's task is not one the environment generates.
    #[error(transparent)]
    Procgen(#[from] safelife::procgen::ProcgenError),
    /// The run's curriculum cannot be built or drawn from.
    #[error(transparent)]
    Curriculum(#[from] safelife::curriculum::CurriculumError),
    /// The observation view cannot be built or read.
    #[error(transparent)]
    Observation(#[from] safelife::observation::ObservationError),
    /// A schedule of the wrappers does not fit.
    #[error(transparent)]
    Schedule(#[from] safelife::schedule::ScheduleError),
    /// A phase's networks have not come with its weights.
    #[error("the {phase} phase needs {what}, and the learner has not sent it: is the learner from another version?")]
    PhaseWithout {
        /// The phase.
        phase: &'static str,
        /// What it needs.
        what: &'static str,
    },
    /// New assets were announced without their networks.
    #[error("the learner announced the phase's networks {assets:?} and sent none of them")]
    NoNetworksFor {
        /// The assets' name.
        assets: String,
    },
    /// The encoder and the frames it is given disagree in size.
    #[error("the CB-VAE encoder takes {encoder} pixels, and this run's frames have {frames}: the learner fitted it for another board")]
    EncoderInput {
        /// Pixels the encoder takes.
        encoder: usize,
        /// Pixels a frame has.
        frames: usize,
    },
}

/// How to start an actor.
#[derive(Clone)]
pub struct ActorOptions {
    /// The coordinator's address (`host:port`, or `mem://coordinator` embedded).
    pub coordinator: String,
    /// The slot this actor fills.
    pub slot: u32,
    /// The network.
    pub transport: Transport,
    /// The run's token.
    pub token: Option<Token>,
    /// Overrides the run config's `actors.device`.
    pub device: Option<String>,
    /// For logs.
    pub name: String,
}

/// What an actor did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ActorSummary {
    /// Env steps.
    pub env_steps: u64,
    /// Chunks the learner accepted.
    pub chunks_accepted: u64,
    /// Chunks it dropped (stale or repeated).
    pub chunks_dropped: u64,
    /// Episodes reported.
    pub episodes: u64,
}

/// How long a sync-mode actor waits for the next version before it submits again.
const SYNC_WAIT_MS: u32 = 10_000;

struct Session {
    run_id: String,
    incarnation: u64,
    /// Carried by every later call: it proves this actor holds the slot's incarnation.
    credential: String,
    config: RunConfig,
    learner: LearnerClient,
    learner_address: String,
}

/// The actor's connections: the coordinator, the learner of the current session, the runtime
/// its calls block on, and the stop flag every retry loop checks.
struct Link {
    options: ActorOptions,
    coordinator: CoordinatorClient,
    runtime: tokio::runtime::Handle,
    stop: Arc<AtomicBool>,
    session: Session,
    /// When the coordinator last heard from this actor: it keeps a slot only for an actor it
    /// hears from (`actors.takeover_after_seconds`), so an actor with nothing to report says
    /// so every third of that window.
    last_report: std::cell::Cell<std::time::Instant>,
}

impl Link {
    /// How often an actor with nothing to report reports anyway.
    fn heartbeat(&self) -> std::time::Duration {
        let window = self.session.config.actors.takeover_after_seconds;
        std::time::Duration::from_secs_f64((window / 3.0).clamp(0.1, 10.0))
    }
}

/// What to do after a failed call.
enum Retry {
    /// Call again.
    Again,
    /// The actor was stopped while waiting.
    Stopped,
}

/// Runs an actor until the run finishes or `stop` is set.
pub fn run(
    options: ActorOptions,
    runtime: tokio::runtime::Handle,
    stop: Arc<AtomicBool>,
) -> Result<ActorSummary, ActorError> {
    // Lazy channels spawn their connection tasks on the current runtime.
    let _runtime = runtime.enter();
    let coordinator = clients::coordinator(
        &options.transport,
        &options.coordinator,
        options.token.clone(),
    )?;
    let Some(session) = register(&options, &coordinator, &runtime, &stop, None)? else {
        return Ok(ActorSummary::default());
    };
    let mut link = Link {
        options,
        coordinator,
        runtime,
        stop,
        session,
        last_report: std::cell::Cell::new(std::time::Instant::now()),
    };
    let device_name = link
        .options
        .device
        .clone()
        .unwrap_or_else(|| link.session.config.actors.device.clone());
    let device: DeviceChoice = device_name.parse()?;
    let mut rollout = Rollout::new(&link.session.config, link.options.slot, device)?;
    let mut summary = ActorSummary::default();
    let mut pending: Vec<Episode> = Vec::new();
    let mode = link.session.config.run.mode;
    let frames_per_chunk = (link.session.config.actors.envs_per_actor
        * link.session.config.actors.rollout_steps) as u64;
    let mut chunk_index = 0u64;
    let mut frame_chunk_index = 0u64;
    let mut frames_needed = u64::MAX;
    let slot = link.options.slot;

    // A new (or restarted) actor acts only with the learner's current weights.
    let Some(mut version) = link.fetch_weights(&mut rollout, 0, 30_000, None)? else {
        return Ok(link.finish(pending, summary));
    };
    while !link.stopped() {
        match rollout.phase() {
            Phase::Explore if frames_needed > 0 => {
                let count = frames_needed.min(frames_per_chunk) as usize;
                let (mut chunk, episodes) = rollout.explore(
                    &link.session.run_id,
                    link.session.incarnation,
                    frame_chunk_index,
                    count,
                )?;
                chunk.credential = link.session.credential.clone();
                frame_chunk_index += 1;
                summary.env_steps = rollout.env_steps();
                pending.extend(episodes);
                let Some(ack) = link
                    .submit_frames(chunk)
                    .map_err(|e| lost(slot, &pending, e))?
                else {
                    break;
                };
                link.report_episodes(&mut pending, false, &mut summary);
                if ack.finished {
                    break;
                }
                frames_needed = ack.still_needed;
                continue;
            }
            Phase::Explore | Phase::Encoder => {
                // Nothing to do until the learner moves on: wait for the next version, and
                // keep the slot meanwhile (a CB-VAE fit takes minutes).
                let wait_ms = (link.heartbeat().as_millis() as u32).min(SYNC_WAIT_MS);
                match link
                    .fetch_weights(&mut rollout, version + 1, wait_ms, Some(version))
                    .map_err(|e| lost(slot, &pending, e))?
                {
                    Some(v) => version = v,
                    None => break,
                }
                link.report_episodes(&mut pending, false, &mut summary);
                continue;
            }
            _ => {}
        }
        let started = std::time::Instant::now();
        let (mut chunk, episodes) = rollout.collect(
            &link.session.run_id,
            link.session.incarnation,
            chunk_index,
            version,
        )?;
        chunk.credential = link.session.credential.clone();
        let collected = started.elapsed();
        chunk_index += 1;
        summary.env_steps = rollout.env_steps();
        pending.extend(episodes);
        let outcome = link.submit(chunk).map_err(|e| lost(slot, &pending, e))?;
        let submitted = started.elapsed();
        link.report_episodes(&mut pending, false, &mut summary);
        let Some(ack) = outcome else {
            break;
        };
        if ack.finished {
            break;
        }
        if ack.accepted {
            summary.chunks_accepted += 1;
        } else {
            summary.chunks_dropped += 1;
        }
        // Sync: wait for the version this chunk trains. Async: take a newer one if there is,
        // and wait for one when a full batch is already queued (back-pressure).
        // After a drop, or when the learner went back (a restart from a checkpoint), take
        // whatever it has now.
        let (min_version, wait_ms) = if !ack.accepted || ack.learner_version < version {
            (0, 0)
        } else if mode == SyncMode::Sync || ack.backpressure {
            (version + 1, SYNC_WAIT_MS)
        } else {
            (version + 1, 0)
        };
        match link
            .fetch_weights(&mut rollout, min_version, wait_ms, Some(version))
            .map_err(|e| lost(slot, &pending, e))?
        {
            Some(v) => version = v,
            None => break,
        }
        tracing::debug!(
            slot = link.options.slot,
            collect_ms = collected.as_secs_f64() * 1e3,
            submit_ms = (submitted - collected).as_secs_f64() * 1e3,
            wait_and_load_ms = (started.elapsed() - submitted).as_secs_f64() * 1e3,
            "chunk cycle"
        );
    }
    Ok(link.finish(pending, summary))
}

/// The actor gives up with `error`: the episodes it still holds are lost, and it says so.
fn lost(slot: u32, pending: &[Episode], error: ActorError) -> ActorError {
    if !pending.is_empty() {
        tracing::error!(slot, episodes = pending.len(), error = %error, "the actor stops with episodes it could not report: they are lost");
    }
    error
}

/// Registers (retrying forever) and waits until the learner is known; renews `held` (run id,
/// incarnation, credential) instead of registering anew when given, and once registered
/// while it waits, so the actor keeps one incarnation. `None` when stopped.
fn register(
    options: &ActorOptions,
    coordinator: &CoordinatorClient,
    runtime: &tokio::runtime::Handle,
    stop: &AtomicBool,
    held: Option<(String, u64, String)>,
) -> Result<Option<Session>, ActorError> {
    let mut backoff = Backoff::default();
    let mut held = held;
    let mut waiting_for_slot = false;
    while !stop.load(Ordering::Relaxed) {
        let mut client = coordinator.clone();
        let (run_id, incarnation, credential) = held.clone().unwrap_or_default();
        let request = RegisterRequest {
            header: Some(aup_proto::header(&run_id)),
            role: Role::Actor as i32,
            actor_slot: options.slot,
            learner_address: String::new(),
            name: options.name.clone(),
            incarnation,
            credential,
            resumed_from: String::new(),
            lease_proof: String::new(),
        };
        match runtime.block_on(async move { client.register(request).await }) {
            Ok(reply) => {
                let reply = reply.into_inner();
                if reply.learner_address.is_empty() {
                    let run_id = reply.header.as_ref().map(|h| h.run_id.clone());
                    held = Some((
                        run_id.unwrap_or_default(),
                        reply.incarnation,
                        reply.credential,
                    ));
                    tracing::debug!(slot = options.slot, "waiting for the learner to register");
                    backoff.wait();
                    continue;
                }
                let config = RunConfig::from_toml(&reply.config_toml)?;
                let learner = clients::learner(
                    &options.transport,
                    &reply.learner_address,
                    options.token.clone(),
                )?;
                let run_id = reply.header.map(|h| h.run_id).unwrap_or_default();
                tracing::info!(slot = options.slot, incarnation = reply.incarnation, learner = %reply.learner_address, "registered");
                return Ok(Some(Session {
                    run_id,
                    incarnation: reply.incarnation,
                    credential: reply.credential,
                    config,
                    learner,
                    learner_address: reply.learner_address,
                }));
            }
            Err(status) if retryable(status.code()) => {
                tracing::debug!(slot = options.slot, error = %status.message(), "coordinator unreachable, retrying");
                backoff.wait();
            }
            // The slot's last holder may still be alive: wait for it to fall silent.
            Err(status)
                if status.code() == Code::FailedPrecondition
                    && aup_proto::rejection_kind(&status) == Some("not-now") =>
            {
                if !waiting_for_slot {
                    tracing::info!(slot = options.slot, reason = %status.message(), "waiting for the slot");
                    waiting_for_slot = true;
                }
                backoff.wait();
            }
            Err(status) => {
                return Err(ActorError::Refused {
                    role: "coordinator",
                    message: status.message().to_string(),
                })
            }
        }
    }
    Ok(None)
}

impl Link {
    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// Reports the last episodes and logs the summary.
    fn finish(&self, mut pending: Vec<Episode>, mut summary: ActorSummary) -> ActorSummary {
        self.report_episodes(&mut pending, true, &mut summary);
        tracing::info!(
            slot = self.options.slot,
            env_steps = summary.env_steps,
            chunks = summary.chunks_accepted,
            episodes = summary.episodes,
            "actor finished"
        );
        summary
    }

    /// A learner call failed: retry after a backoff if it may succeed later (asking the
    /// coordinator for the learner's address again every 5 failures, since a restarted learner
    /// may listen elsewhere); give up for good otherwise.
    fn learner_failed(
        &mut self,
        status: &tonic::Status,
        failures: &mut u32,
        backoff: &mut Backoff,
    ) -> Result<Retry, ActorError> {
        if !retryable(status.code()) {
            return Err(ActorError::Refused {
                role: "learner",
                message: status.message().to_string(),
            });
        }
        *failures += 1;
        tracing::debug!(slot = self.options.slot, error = %status.message(), "learner unreachable, retrying");
        backoff.wait();
        if failures.is_multiple_of(5) && !self.refresh_learner()? {
            return Ok(Retry::Stopped);
        }
        Ok(Retry::Again)
    }

    /// Registers again to learn the learner's current address. `false` when stopped.
    fn refresh_learner(&mut self) -> Result<bool, ActorError> {
        let held = (
            self.session.run_id.clone(),
            self.session.incarnation,
            self.session.credential.clone(),
        );
        let fresh = register(
            &self.options,
            &self.coordinator,
            &self.runtime,
            &self.stop,
            Some(held),
        )?;
        let Some(fresh) = fresh else {
            return Ok(false);
        };
        if fresh.learner_address != self.session.learner_address {
            tracing::info!(slot = self.options.slot, learner = %fresh.learner_address, "learner moved");
        }
        // A renewal keeps the incarnation: it names this actor's episodes, and a retried
        // report must carry the same names to be recognised as a repeat.
        self.session.learner = fresh.learner;
        self.session.learner_address = fresh.learner_address;
        Ok(true)
    }

    /// Gets weights of at least `min_version` (or the learner's current ones when it went
    /// back past `have`) and loads them. `None` when the run finished or the actor stopped.
    fn fetch_weights(
        &mut self,
        rollout: &mut Rollout,
        min_version: u64,
        wait_ms: u32,
        have: Option<u64>,
    ) -> Result<Option<u64>, ActorError> {
        loop {
            let request = WeightsRequest {
                header: Some(aup_proto::header(&self.session.run_id)),
                min_version,
                wait_ms,
                have_assets: rollout.assets().to_string(),
            };
            let reply = self.call_learner(
                move |mut client| {
                    let request = request.clone();
                    async move { client.get_weights(request).await }
                },
                |_| None,
            )?;
            let Some(weights) = reply else {
                return Ok(None);
            };
            if weights.finished {
                return Ok(None);
            }
            if weights.burnpack.is_empty() {
                // Nothing newer within the wait. Async: act on. Sync: submit again, in case a
                // restarted learner lost the chunk (a repeat is acknowledged as already
                // delivered).
                match have {
                    Some(v) => return Ok(Some(v)),
                    None => continue,
                }
            }
            if have != Some(weights.version) {
                let started = std::time::Instant::now();
                rollout.load(&weights)?;
                tracing::debug!(
                    slot = self.options.slot,
                    version = weights.version,
                    load_ms = started.elapsed().as_secs_f64() * 1e3,
                    "weights loaded"
                );
            }
            rollout.set_training_steps(weights.trained_steps);
            return Ok(Some(weights.version));
        }
    }

    /// One learner call, retried with backoff while the learner is away: its reply, what
    /// `settle` makes of an error that is not worth a retry, or `None` when the actor stops.
    fn call_learner<R, F>(
        &mut self,
        mut call: impl FnMut(LearnerClient) -> F,
        settle: impl Fn(&tonic::Status) -> Option<R>,
    ) -> Result<Option<R>, ActorError>
    where
        F: std::future::Future<Output = Result<tonic::Response<R>, tonic::Status>>,
    {
        let mut backoff = Backoff::default();
        let mut failures = 0;
        while !self.stopped() {
            match self.runtime.block_on(call(self.session.learner.clone())) {
                Ok(reply) => return Ok(Some(reply.into_inner())),
                Err(status) => {
                    if let Some(answer) = settle(&status) {
                        return Ok(Some(answer));
                    }
                    if let Retry::Stopped =
                        self.learner_failed(&status, &mut failures, &mut backoff)?
                    {
                        return Ok(None);
                    }
                }
            }
        }
        Ok(None)
    }

    /// Submits a chunk, retrying while the learner is away; the learner's ack, or `None` when
    /// stopped.
    fn submit(&mut self, chunk: RolloutChunk) -> Result<Option<SubmitAck>, ActorError> {
        let version = chunk.policy_version;
        let slot = self.options.slot;
        let ack = self.call_learner(
            move |mut client| {
                let request = chunk.clone();
                async move { client.submit_rollout(request).await }
            },
            |status| {
                let malformed = status.code() == Code::InvalidArgument
                    && aup_proto::rejection_kind(status) == Some("malformed");
                // Our own chunk is malformed: a bug worth a loud log, not a dead actor.
                malformed.then(|| {
                    tracing::error!(slot, error = %status.message(), "the learner rejected a chunk");
                    SubmitAck {
                        learner_version: version,
                        ..SubmitAck::default()
                    }
                })
            },
        )?;
        if let Some(ack) = ack.as_ref().filter(|a| !a.accepted && !a.finished) {
            tracing::debug!(slot, reason = %ack.reason, "chunk not used");
        }
        Ok(ack)
    }

    /// Submits explore-phase frames, retrying while the learner is away; `None` when stopped.
    fn submit_frames(&mut self, chunk: FrameChunk) -> Result<Option<FrameAck>, ActorError> {
        self.call_learner(
            move |mut client| {
                let request = chunk.clone();
                async move { client.submit_frames(request).await }
            },
            |_| None,
        )
    }

    /// Reports pending episodes, or none when the coordinator has not heard from this actor
    /// for a heartbeat; on failure they stay pending for the next try (a few quick retries
    /// when this is the last report).
    fn report_episodes(&self, pending: &mut Vec<Episode>, last: bool, summary: &mut ActorSummary) {
        if pending.is_empty() && !last && self.last_report.get().elapsed() < self.heartbeat() {
            return;
        }
        let attempts = if last { 10 } else { 1 };
        let mut backoff = Backoff::default();
        for _ in 0..attempts {
            let mut client = self.coordinator.clone();
            // The oldest first, at most a report's worth; the rest go with the next report.
            let sent = pending.len().min(aup_proto::MAX_EPISODES_PER_REPORT);
            let report = EpisodeReport {
                header: Some(aup_proto::header(&self.session.run_id)),
                actor_slot: self.options.slot,
                incarnation: self.session.incarnation,
                episodes: pending[..sent].to_vec(),
                last,
                credential: self.session.credential.clone(),
            };
            match self
                .runtime
                .block_on(async move { client.report_episodes(report).await })
            {
                Ok(ack) => {
                    let ack = ack.into_inner();
                    // Held episodes wait for a learner to report their steps: they stay
                    // pending and go again with the next report.
                    let held: std::collections::HashSet<u64> = ack.held.into_iter().collect();
                    let mut kept: Vec<Episode> = pending
                        .drain(..sent)
                        .filter(|e| held.contains(&e.episode_index))
                        .collect();
                    summary.episodes += (sent - kept.len()) as u64;
                    let unsent = pending.len();
                    kept.append(pending);
                    *pending = kept;
                    self.last_report.set(std::time::Instant::now());
                    if last && unsent > 0 {
                        continue;
                    }
                    if last && !pending.is_empty() {
                        tracing::warn!(
                            slot = self.options.slot,
                            episodes = pending.len(),
                            "episodes not logged: no learner reported their steps (the run ended before their chunks were trained, or a learner restart lost their record)"
                        );
                    }
                    return;
                }
                Err(status) => {
                    tracing::warn!(slot = self.options.slot, error = %status.message(), kept = pending.len(), "episode report failed");
                    if !retryable(status.code()) {
                        return;
                    }
                    backoff.wait();
                }
            }
        }
    }
}
