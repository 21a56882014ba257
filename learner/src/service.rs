//! The learner's gRPC service: admits rollout chunks of registered actors into the intake,
//! serves weights by long poll, and says which registration it holds. Each slot's chunks are
//! rate limited, and rejections are logged a line per window, counted in between.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use aup_proto::quiet::Quiet;
use aup_proto::rate::{self, Bucket, Rate};
use aup_proto::v1::learner_server::Learner;
use aup_proto::v1::{
    FrameAck, FrameChunk, IdentifyRequest, Identity as IdentityReply, RolloutChunk, SubmitAck,
    Weights, WeightsRequest,
};
use aup_proto::{Phase, Rejection};
use tokio::sync::watch;
use tonic::{Request, Response, Status};

use crate::frames::FrameStore;
use crate::identity::Identity;
use crate::intake::{Admission, Intake};
use crate::trainer::Published;

/// The longest a GetWeights call waits for a new version.
const MAX_WAIT: Duration = Duration::from_secs(60);

/// Serves one learner's intake and weights.
#[derive(Clone)]
pub struct LearnerService {
    intake: Arc<Intake>,
    frames: Arc<FrameStore>,
    weights: watch::Receiver<Arc<Published>>,
    identity: Arc<Identity>,
    guard: Arc<IngestGuard>,
}

/// One ingest RPC's rate limit per slot, and its quiet warnings.
struct Limited {
    rate: Rate,
    buckets: Mutex<HashMap<u32, Bucket>>,
    rejected: Quiet,
    too_fast: Quiet,
}

impl Limited {
    fn new(rate: Rate) -> Self {
        Limited {
            rate,
            buckets: Mutex::new(HashMap::new()),
            rejected: Quiet::default(),
            too_fast: Quiet::default(),
        }
    }

    /// Takes a token of `slot`'s bucket, or refuses with RESOURCE_EXHAUSTED (a retry later
    /// may pass). Only slots that passed the credential check get a bucket, so the map is
    /// bounded by the run's actors.
    fn admit(&self, slot: u32, what: &str) -> Result<(), Status> {
        let now = Instant::now();
        let allowed = {
            let mut buckets = self.buckets.lock().unwrap_or_else(|e| e.into_inner());
            buckets
                .entry(slot)
                .or_insert_with(|| Bucket::new(self.rate))
                .allow(now)
        };
        if allowed {
            return Ok(());
        }
        if let Some(quiet) = self.too_fast.occur(now) {
            tracing::warn!(
                slot,
                refused_quietly_before = quiet,
                "{what} refused: the slot sends faster than the run allows"
            );
        }
        Err(Rejection::TooFast(format!(
            "slot {slot} sends {what} faster than {:.0} a second: slow down and retry",
            self.rate.per_second
        ))
        .into())
    }

    /// Logs a rejection at most once per window, with the count kept quiet since.
    fn warn_rejected(&self, slot: u32, what: &str, rejection: &Rejection) {
        if let Some(quiet) = self.rejected.occur(Instant::now()) {
            tracing::warn!(slot, error = %rejection, rejected_quietly_before = quiet, "{what} rejected");
        }
    }
}

/// The rate limits and quiet warnings of the ingest RPCs.
struct IngestGuard {
    rollouts: Limited,
    frames: Limited,
}

impl LearnerService {
    /// A service over a trainer's intake, frame store, weights and identity.
    pub fn new(
        intake: Arc<Intake>,
        frames: Arc<FrameStore>,
        weights: watch::Receiver<Arc<Published>>,
        identity: Arc<Identity>,
    ) -> Self {
        let rules = intake.rules();
        let (envs, steps) = (rules.envs_per_actor, rules.rollout_steps);
        let guard = Arc::new(IngestGuard {
            rollouts: Limited::new(rate::rollout_chunks(envs, steps)),
            frames: Limited::new(rate::frame_chunks(envs, steps)),
        });
        LearnerService {
            intake,
            frames,
            weights,
            identity,
            guard,
        }
    }
}

#[tonic::async_trait]
impl Learner for LearnerService {
    async fn submit_rollout(
        &self,
        request: Request<RolloutChunk>,
    ) -> Result<Response<SubmitAck>, Status> {
        let chunk = request.into_inner();
        let slot = chunk.actor_slot;
        // The header is the intake's to check, so that its rejections are counted.
        self.identity
            .check_actor(slot, chunk.incarnation, &chunk.credential)?;
        self.guard.rollouts.admit(slot, "rollout chunks")?;
        let intake = Arc::clone(&self.intake);
        // Validation walks a few hundred kilobytes: keep it off the async workers.
        let outcome = tokio::task::spawn_blocking(move || intake.submit(chunk))
            .await
            .map_err(|e| Status::internal(format!("intake task: {e}")))?;
        let backpressure = self.intake.full();
        match outcome {
            Ok((admission, learner_version)) => {
                let (accepted, reason, finished) = match admission {
                    Admission::Accepted => (true, String::new(), false),
                    Admission::AlreadyDelivered => (
                        true,
                        "already delivered for this version".to_string(),
                        false,
                    ),
                    Admission::Dropped(why) => {
                        tracing::debug!(slot, reason = %why, "chunk dropped");
                        (false, why, false)
                    }
                    Admission::Finished => (false, "the run is finished".to_string(), true),
                };
                Ok(Response::new(SubmitAck {
                    accepted,
                    reason,
                    learner_version,
                    finished,
                    backpressure,
                }))
            }
            Err(rejection) => {
                self.guard
                    .rollouts
                    .warn_rejected(slot, "rollout chunk", &rejection);
                Err(rejection.into())
            }
        }
    }

    async fn get_weights(
        &self,
        request: Request<WeightsRequest>,
    ) -> Result<Response<Weights>, Status> {
        let request = request.into_inner();
        Rejection::check_header(request.header.as_ref(), &self.intake.rules().run_id)?;
        let wait = Duration::from_millis(request.wait_ms as u64).min(MAX_WAIT);
        let deadline = tokio::time::Instant::now() + wait;
        let mut weights = self.weights.clone();
        loop {
            let current = Arc::clone(&weights.borrow_and_update());
            // A learner behind what the caller has restarted from a checkpoint: hand over
            // its weights at once, or the caller would wait for a version that never comes.
            let behind = current.version + 1 < request.min_version;
            let ready = current.version >= request.min_version || behind || current.finished;
            if ready || tokio::time::Instant::now() >= deadline {
                let (phase, aux_index) = current.phase.to_wire();
                let send_assets = ready && request.have_assets != current.assets;
                return Ok(Response::new(Weights {
                    version: current.version,
                    burnpack: if ready {
                        current.bytes.clone()
                    } else {
                        Default::default()
                    },
                    trained_steps: current.trained_steps,
                    finished: current.finished,
                    phase: phase as i32,
                    aux_index,
                    lambda: current.lambda,
                    encoder_burnpack: if send_assets {
                        current.encoder.clone()
                    } else {
                        Default::default()
                    },
                    aux_burnpacks: if send_assets {
                        current.aux.clone()
                    } else {
                        Vec::new()
                    },
                    assets: current.assets.clone(),
                }));
            }
            tokio::select! {
                changed = weights.changed() => {
                    if changed.is_err() {
                        return Err(Status::unavailable("the learner is shutting down"));
                    }
                }
                _ = tokio::time::sleep_until(deadline) => {}
            }
        }
    }

    async fn submit_frames(
        &self,
        request: Request<FrameChunk>,
    ) -> Result<Response<FrameAck>, Status> {
        let chunk = request.into_inner();
        self.identity
            .check_actor(chunk.actor_slot, chunk.incarnation, &chunk.credential)?;
        self.guard
            .frames
            .admit(chunk.actor_slot, "exploration frames")?;
        let finished = self.weights.borrow().finished;
        if self.weights.borrow().phase != Phase::Explore {
            // Exploration is over: the actor stops sending and waits for the next phase.
            Rejection::check_header(chunk.header.as_ref(), &self.intake.rules().run_id)?;
            return Ok(Response::new(FrameAck {
                stored: 0,
                still_needed: 0,
                finished,
            }));
        }
        let stored = self.frames.submit(&chunk).inspect_err(|rejection| {
            self.guard
                .frames
                .warn_rejected(chunk.actor_slot, "frame chunk", rejection);
        })?;
        self.intake.ledger().count_frames(&chunk);
        Ok(Response::new(FrameAck {
            stored: stored.stored,
            still_needed: stored.still_needed,
            finished,
        }))
    }

    async fn identify(
        &self,
        request: Request<IdentifyRequest>,
    ) -> Result<Response<IdentityReply>, Status> {
        let run_id = &self.intake.rules().run_id;
        Rejection::check_header(request.get_ref().header.as_ref(), run_id)?;
        Ok(Response::new(IdentityReply {
            header: Some(aup_proto::header(run_id)),
            incarnation: self.identity.incarnation(),
        }))
    }
}
