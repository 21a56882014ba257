//! PPO on SafeLife's network on the CPU without burn's autodiff: the fused network of
//! [`aup_nets::policy_cpu`], PPO's loss and its gradient by hand ([`loss`]), checked against
//! `Ppo`'s burn autodiff on the same weights and minibatches.

pub mod loss;
#[cfg(test)]
mod tests;

pub use loss::{ppo_loss, LossInput, LossOutput, ValueHead};
