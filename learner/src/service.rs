//! The learner's gRPC service: admits rollout chunks into the intake and serves weights by
//! long poll.

use std::sync::Arc;
use std::time::Duration;

use aup_proto::v1::learner_server::Learner;
use aup_proto::v1::{RolloutChunk, SubmitAck, Weights, WeightsRequest};
use aup_proto::Rejection;
use tokio::sync::watch;
use tonic::{Request, Response, Status};

use crate::intake::{Admission, Intake};
use crate::trainer::Published;

/// The longest a GetWeights call waits for a new version.
const MAX_WAIT: Duration = Duration::from_secs(60);

/// Serves one learner's intake and weights.
#[derive(Clone)]
pub struct LearnerService {
    intake: Arc<Intake>,
    weights: watch::Receiver<Arc<Published>>,
}

impl LearnerService {
    /// A service over a trainer's intake and weights.
    pub fn new(intake: Arc<Intake>, weights: watch::Receiver<Arc<Published>>) -> Self {
        LearnerService { intake, weights }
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
                tracing::warn!(slot, error = %rejection, "chunk rejected");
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
                return Ok(Response::new(Weights {
                    version: current.version,
                    burnpack: if ready {
                        current.bytes.clone()
                    } else {
                        Default::default()
                    },
                    trained_steps: current.trained_steps,
                    finished: current.finished,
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
}
