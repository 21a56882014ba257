//! aup's learner: admits rollout chunks from actors, trains the policy with PPO on a burn
//! device, publishes each new version, and checkpoints what it owns.
//!
//! # Layout
//! - [`ppo`]: the PPO math, top to bottom (GAE, minibatches, clipped losses, debug figures).
//! - [`validate`]: the checks every incoming chunk passes, and chunks to an env-major batch.
//! - [`intake`]: the queue between service and trainer, with the sync and async lag rules.
//! - [`trainer`]: the training thread.
//! - [`service`]: the `aup.v1.Learner` gRPC service.
//! - [`checkpoint`]: atomic checkpoints and resume.

pub mod checkpoint;
pub mod intake;
pub mod ppo;
pub mod service;
pub mod trainer;
pub mod validate;

pub use service::LearnerService;
pub use trainer::{LearnerSettings, Published, TrainSummary, Trainer};

/// Errors of the learner.
#[derive(Debug, thiserror::Error)]
pub enum LearnerError {
    /// The network or device failed.
    #[error(transparent)]
    Nets(#[from] aup_nets::NetsError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    CheckpointFile(#[from] checkpoint::CheckpointError),
    /// A checkpoint's content does not fit.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
}
