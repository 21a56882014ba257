//! PPO on SafeLife's network on the CPU without burn's autodiff: the fused network of
//! [`aup_nets::policy_cpu`], PPO's loss and its gradient by hand ([`loss`]), the whole update
//! with Adam ([`update`]) and Adam's state in burn's record ([`optimizer_record`]), checked
//! against `Ppo`'s burn autodiff on the same weights, minibatches and checkpoints.

pub mod loss;
pub mod optimizer_record;
#[cfg(test)]
mod tests;
pub mod update;
#[cfg(test)]
mod update_tests;

pub use loss::{ppo_loss, LossInput, LossOutput, ValueHead};
pub use update::FusedPpo;
