//! What the training loop drives: an algorithm that turns a full batch of chunks into an
//! update, gives the weights actors act with, and saves and restores what it owns. PPO and DQN
//! implement it in their own files.

use burn::optim::ModuleOptimizer;
use safelife::rng::Pcg64;

use crate::checkpoint::{Checkpoint, LearnerState};
use crate::ppo::UpdateStats;
use crate::validate::ValidChunk;
use crate::LearnerError;

/// What one update did.
#[derive(Clone, Debug, Default)]
pub struct Update {
    /// Losses and figures.
    pub stats: UpdateStats,
    /// Env steps it consumed.
    pub steps: u64,
    /// Learner version minus behaviour version, per env of the batch.
    pub lags: Vec<u64>,
}

/// What a checkpoint keeps of an algorithm.
pub struct SavedAlgorithm {
    /// The acting network (burnpack).
    pub policy: Vec<u8>,
    /// The optimiser's state.
    pub optimizer: Vec<u8>,
    /// The sampler's state (`LearnerState::rng_fields`).
    pub rng: [String; 4],
    /// A target network, where the algorithm has one.
    pub target: Option<Vec<u8>>,
}

/// A learning algorithm on the learner's device.
pub trait Algorithm: Send {
    /// One update on `chunks`, a full batch accepted at learner `version`.
    fn update(&mut self, chunks: &[ValidChunk], version: u64, learning_rate: f64) -> Update;

    /// The step size its schedule gives the update after `trained_steps` of a run of
    /// `total_steps` (before any rollback's factor).
    fn learning_rate(&self, trained_steps: u64, total_steps: u64) -> f64;

    /// The network actors act with, as burnpack bytes.
    fn weights(&self) -> Result<Vec<u8>, LearnerError>;

    /// The network as kept once its phase is over (AUP's frozen aux agents).
    fn frozen_weights(&self) -> Result<Vec<u8>, LearnerError> {
        self.weights()
    }

    /// Whether every weight is finite.
    fn finite(&self) -> bool;

    /// What a checkpoint keeps.
    fn save(&self) -> Result<SavedAlgorithm, LearnerError>;

    /// Takes back what [`Algorithm::save`] kept, from `saved` (its optimiser bytes are taken).
    fn restore(&mut self, saved: &mut Checkpoint) -> Result<(), LearnerError>;
}

/// What of an update is not finite (its losses, gradient norm or the weights), if anything.
pub fn divergence(update: &Update, algorithm: &dyn Algorithm) -> Option<String> {
    let s = &update.stats;
    let dqn = s.dqn.unwrap_or_default();
    let figures = [
        ("the policy loss", s.policy_loss),
        ("the value loss", s.value_loss),
        ("the entropy", s.entropy),
        ("the gradient norm", s.grad_norm),
        ("the TD loss", dqn.td_loss),
        ("the mean Q", dqn.q_mean),
    ];
    if let Some((name, value)) = figures.iter().find(|(_, v)| !v.is_finite()) {
        return Some(format!("{name} is {value}"));
    }
    (!algorithm.finite()).then(|| "the weights are not all finite".to_string())
}

impl SavedAlgorithm {
    /// What a checkpoint keeps of a network, its optimiser and sampler (and a target network).
    pub fn new(
        policy: Vec<u8>,
        optimizer: &ModuleOptimizer,
        rng: &Pcg64,
        target: Option<Vec<u8>>,
    ) -> Result<Self, LearnerError> {
        Ok(SavedAlgorithm {
            policy,
            optimizer: optimizer.into_bytes().map_err(optimizer_error)?.to_vec(),
            rng: LearnerState::rng_fields(rng),
            target,
        })
    }
}

/// Restores `optimizer` and `rng` from `saved` (whose optimiser bytes are taken); `fresh`
/// stands in while the saved state loads into the optimiser as configured.
pub(crate) fn restore_optimizer(
    optimizer: &mut ModuleOptimizer,
    fresh: ModuleOptimizer,
    rng: &mut Pcg64,
    saved: &mut Checkpoint,
) -> Result<(), LearnerError> {
    let bytes = burn::tensor::Bytes::from_bytes_vec(std::mem::take(&mut saved.optimizer));
    *optimizer = std::mem::replace(optimizer, fresh)
        .from_bytes(bytes)
        .map_err(optimizer_error)?;
    *rng = saved.state.rng().map_err(LearnerError::Checkpoint)?;
    Ok(())
}

fn optimizer_error(e: impl std::fmt::Debug) -> LearnerError {
    LearnerError::OptimizerState(format!("{e:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ppo::Ppo;
    use aup_nets::{DeviceChoice, PolicyNet};
    use aup_proto::config::PpoConfig;

    #[test]
    fn a_non_finite_figure_or_weight_is_named() {
        let _seeded = crate::seeded_device();
        let device = DeviceChoice::Flex.training_device().unwrap();
        let net = PolicyNet::new(15, 25, 25, &device);
        let ppo = Ppo::new(
            net,
            device,
            PpoConfig::default(),
            Pcg64::from_seed(1),
            safelife::observation::ObservationSpec::training(),
            false,
        );
        let mut update = Update::default();
        assert_eq!(divergence(&update, &ppo), None);
        update.stats.value_loss = f64::INFINITY;
        let what = divergence(&update, &ppo).unwrap();
        assert!(
            what.contains("value loss") && what.contains("inf"),
            "{what}"
        );
    }
}
