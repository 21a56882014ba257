//! An observation as the fused network's first layer reads it: the nonzero cells of its
//! (mostly empty) bit planes, found once and reusable across the epochs of an update.

use super::FusedPolicy;
use crate::NetsError;

/// One CHW observation's nonzero values as (plane, row, column, value), with its shape.
#[derive(Clone, Debug, PartialEq)]
pub struct Cells {
    /// `[planes, height, width]` of the observation.
    pub(super) shape: [usize; 3],
    /// The nonzero values, in CHW order.
    pub(super) cells: Vec<(u32, u32, u32, f32)>,
}

impl Cells {
    /// The nonzero cells of `obs`, a `shape` (`[planes, height, width]`) observation.
    pub fn of(obs: &[f32], shape: [usize; 3]) -> Result<Self, NetsError> {
        let [c, h, w] = shape;
        if obs.len() != c * h * w {
            return Err(NetsError::Shape {
                what: "observation",
                found: obs.len(),
                expected: c * h * w,
            });
        }
        // The planes are mostly empty: an OR of each block's bits (which vectorises) skips
        // the empty blocks, and only the others are read value by value.
        const BLOCK: usize = 32;
        let mut cells = Vec::new();
        for (b, block) in obs.chunks(BLOCK).enumerate() {
            if block.iter().fold(0u32, |any, v| any | v.to_bits()) == 0 {
                continue;
            }
            for (k, &v) in block.iter().enumerate() {
                if v != 0.0 {
                    let i = b * BLOCK + k;
                    cells.push(((i / (h * w)) as u32, (i / w % h) as u32, (i % w) as u32, v));
                }
            }
        }
        Ok(Cells { shape, cells })
    }

    /// How many cells are nonzero.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether every cell is zero.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }
}

impl FusedPolicy {
    /// The cells of `batch` CHW observations of the network's input shape.
    pub fn cells(&self, observations: &[f32], batch: usize) -> Result<Vec<Cells>, NetsError> {
        let len: usize = self.shape.input.iter().product();
        if observations.len() != batch * len {
            return Err(NetsError::Shape {
                what: "observation batch",
                found: observations.len(),
                expected: batch * len,
            });
        }
        observations
            .chunks_exact(len.max(1))
            .map(|obs| Cells::of(obs, self.shape.input))
            .collect()
    }

    /// An error unless every sample has the network's input shape.
    pub(super) fn check_cells(&self, samples: &[&Cells]) -> Result<(), NetsError> {
        match samples.iter().find(|s| s.shape != self.shape.input) {
            None => Ok(()),
            Some(s) => Err(NetsError::Shape {
                what: "observation cells",
                found: s.shape.iter().product(),
                expected: self.shape.input.iter().product(),
            }),
        }
    }
}
