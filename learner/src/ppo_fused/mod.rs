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

use aup_nets::DeviceChoice;
use aup_proto::UpdateKind;

/// The update `kind` resolves to on `device`. `auto` stays burn's until whole runs on the
/// fused path have been compared with burn's (`docs/benchmarks.md`); `fused` is taken on any
/// device, since it never uses the device. A new run's config.toml names the resolved path;
/// runs from before the field existed have none and trained on burn, which a change of this
/// default must keep for them.
pub fn resolve(kind: UpdateKind, _device: DeviceChoice) -> UpdateKind {
    match kind {
        UpdateKind::Auto => UpdateKind::Burn,
        other => other,
    }
}
