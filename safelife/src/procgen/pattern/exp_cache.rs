//! The search's table of Boltzmann weights: trials share few distinct scores, and the scores
//! recur across iterations, so each `exp(x)` is looked up by the exact bits of `x` in a
//! direct-mapped table that lives for the whole search (exp is a pure function, so a hit
//! returns exactly what computing it would).

/// log2 of the number of entries.
const BITS: u32 = 11;

/// `exp` memoised by argument bits.
pub(super) struct ExpCache {
    slots: Vec<(u64, f64)>,
}

impl ExpCache {
    /// An empty table. Bits of 1.0 can never be an argument (arguments are <= 0), so the
    /// empty entries never match.
    pub(super) fn new() -> Self {
        ExpCache {
            slots: vec![(1.0f64.to_bits(), 0.0); 1 << BITS],
        }
    }

    /// `x.exp()`.
    #[inline]
    pub(super) fn exp(&mut self, x: f64) -> f64 {
        let bits = x.to_bits();
        let slot = (bits ^ (bits >> 31)).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - BITS);
        let entry = &mut self.slots[slot as usize];
        if entry.0 == bits {
            entry.1
        } else {
            let weight = x.exp();
            *entry = (bits, weight);
            weight
        }
    }
}

#[cfg(test)]
mod tests {
    use super::ExpCache;

    #[test]
    fn hits_and_collisions_return_exp_exactly() {
        let mut cache = ExpCache::new();
        // Far more arguments than slots, each asked twice, so slots are shared and replaced.
        let args: Vec<f64> = (0..5000).map(|k| -(k as f64) * 0.013).collect();
        for _ in 0..2 {
            for &x in &args {
                assert_eq!(cache.exp(x).to_bits(), x.exp().to_bits(), "exp({x})");
            }
        }
        assert_eq!(cache.exp(-0.0), 1.0);
        assert_eq!(cache.exp(f64::NEG_INFINITY), 0.0);
    }
}
