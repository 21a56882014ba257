//! The acting forward pass on the fused network: log pi(a|s), the value head and V(s) for a
//! batch of envs, as [`PolicyNet::infer`](crate::PolicyNet::infer) gives them on burn.

use super::FusedPolicy;
use crate::{NetsError, PolicyOutput};

impl FusedPolicy {
    /// The policy's log-probs, the value head and V(s) (the head's mean when it has several
    /// outputs) for `batch` CHW observations.
    pub fn infer(&self, observations: &[f32], batch: usize) -> Result<PolicyOutput, NetsError> {
        let out = self.forward_split(observations, batch)?;
        let (actions, values) = (self.shape.actions, self.shape.values);
        let mut log_probs = out.logits;
        for row in log_probs.chunks_exact_mut(actions) {
            let max = row.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            let sum: f32 = row.iter().map(|l| (l - max).exp()).sum();
            let log_sum = max + sum.ln();
            row.iter_mut().for_each(|l| *l -= log_sum);
        }
        let means = out
            .head
            .chunks_exact(values)
            .map(|row| row.iter().sum::<f32>() / values as f32)
            .collect();
        Ok(PolicyOutput {
            log_probs,
            values: means,
            head: out.head,
        })
    }
}
