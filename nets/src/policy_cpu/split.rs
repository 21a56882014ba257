//! The fused network's passes with the batch cut in two fixed halves, one per thread: each
//! half runs [`FusedPolicy::forward`] and [`FusedPolicy::backward`] on its own core and the
//! weight gradients are summed. The cut depends only on the batch size, never on the
//! machine, so a seed gives the same result anywhere.

use super::{Cache, Cells, FusedParams, FusedPolicy};
use crate::NetsError;

/// Batches below this run whole on one thread: the halves would not pay for the handover.
const MIN_SPLIT: usize = 8;

/// A forward pass over a batch cut in two: each half's cache, and both halves' outputs.
pub struct SplitCache {
    /// The halves' caches (the second is `None` when the batch ran whole).
    parts: (Cache, Option<Cache>),
    /// Policy logits `[b][actions]` of the whole batch.
    pub logits: Vec<f32>,
    /// Value-head outputs `[b][values]` of the whole batch.
    pub head: Vec<f32>,
}

impl FusedPolicy {
    /// [`FusedPolicy::forward`] over `batch` observations, its two halves on two threads.
    pub fn forward_split(
        &self,
        observations: &[f32],
        batch: usize,
    ) -> Result<SplitCache, NetsError> {
        let cells = self.cells(observations, batch)?;
        self.forward_split_cells(&cells.iter().collect::<Vec<_>>())
    }

    /// [`FusedPolicy::forward_cells`] with the samples' two halves on two threads.
    pub fn forward_split_cells(&self, samples: &[&Cells]) -> Result<SplitCache, NetsError> {
        if samples.len() < MIN_SPLIT {
            let whole = self.forward_cells(samples)?;
            return Ok(SplitCache {
                logits: whole.logits.clone(),
                head: whole.head.clone(),
                parts: (whole, None),
            });
        }
        let (first, second) = samples.split_at(samples.len() / 2);
        let (a, b) = rayon::join(|| self.forward_cells(first), || self.forward_cells(second));
        let (a, b) = (a?, b?);
        Ok(SplitCache {
            logits: [a.logits.as_slice(), &b.logits].concat(),
            head: [a.head.as_slice(), &b.head].concat(),
            parts: (a, Some(b)),
        })
    }

    /// [`FusedPolicy::backward`] for a [`SplitCache`]: each half's gradients on its own
    /// thread, summed.
    pub fn backward_split(
        &self,
        cache: &SplitCache,
        d_logits: &[f32],
        d_head: &[f32],
    ) -> FusedParams {
        let (a, b) = match &cache.parts {
            (whole, None) => return self.backward(whole, d_logits, d_head),
            (a, Some(b)) => (a, b),
        };
        let (actions, values) = (self.shape.actions, self.shape.values);
        assert_eq!(
            d_logits.len(),
            (a.batch + b.batch) * actions,
            "logit gradients"
        );
        assert_eq!(
            d_head.len(),
            (a.batch + b.batch) * values,
            "value-head gradients"
        );
        let (l1, l2) = d_logits.split_at(a.batch * actions);
        let (h1, h2) = d_head.split_at(a.batch * values);
        let (mut g, g2) = rayon::join(|| self.backward(a, l1, h1), || self.backward(b, l2, h2));
        g.add(&g2);
        g
    }
}

impl FusedParams {
    /// `self += other`, tensor by tensor.
    pub fn add(&mut self, other: &FusedParams) {
        for (s, o) in self.slices_mut().into_iter().zip(other.slices()) {
            for (s, o) in s.iter_mut().zip(o) {
                *s += o;
            }
        }
    }
}
