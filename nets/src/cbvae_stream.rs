//! The CB-VAE encoder over each env's stream of frames, as actors run it on every state of
//! the aux phase. Its first layer (every pixel into 512 units, most of the encoder's work)
//! is kept per env as a sum in fixed point and moved only by the pixels that changed since
//! that env's previous frame (an agent's move changes two cells' pixels); the other layers
//! are [`CpuEncoder`]'s. Integer sums are exact, so the kept sum is a function of the current
//! frame alone: the same bits as summing that frame from scratch, whatever came before it.

use crate::cbvae_cpu::CpuEncoder;
use crate::NetsError;

/// The fixed-point scale, 2^40 (a unit of 2^-40, far below f32's resolution of a
/// pre-activation); [`StreamEncoder::new`] checks that a frame's terms, each below
/// [`MAX_WEIGHT`] 2^40 in size, cannot overflow an i64.
const SCALE: f64 = (1u64 << 40) as f64;

/// The largest |weight| the fixed-point sums take.
const MAX_WEIGHT: f32 = 256.0;

/// `sums += fixed(new, w) - fixed(old, w)` over a pixel's weight row, where fixed(v, w) is
/// trunc(v w 2^40): the f32 product is exact in f64 and scaling by a power of two is exact,
/// so the terms do not depend on how the loop is compiled. The caller keeps |v| <= 1 and the
/// weights finite below [`MAX_WEIGHT`], so every term and sum fits an i64.
fn accumulate(sums: &mut [i64], row: &[f32], new: f32, old: f32) {
    #[inline(always)]
    fn generic(sums: &mut [i64], row: &[f32], new: f64, old: f64) {
        for (sum, &w) in sums.iter_mut().zip(row) {
            let w = w as f64;
            // SAFETY: |v w 2^40| < 2^48 for |v| <= 1 and finite |w| < 256, far inside i64.
            let (a, b) = unsafe {
                (
                    (new * w).to_int_unchecked::<i64>(),
                    (old * w).to_int_unchecked::<i64>(),
                )
            };
            *sum += a - b;
        }
    }
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq")]
    fn wide(sums: &mut [i64], row: &[f32], new: f64, old: f64) {
        generic(sums, row, new, old)
    }
    let (new, old) = (new as f64 * SCALE, old as f64 * SCALE);
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512dq") {
            // SAFETY: the CPU has AVX-512 F and DQ (DQ implies F), checked just above.
            return unsafe { wide(sums, row, new, old) };
        }
    }
    generic(sums, row, new, old)
}

/// One env's last frame and its first layer's fixed-point sums (biases excluded).
struct EnvState {
    frame: Vec<f32>,
    sums: Vec<i64>,
}

/// A frozen encoder reading one frame per env per call.
pub struct StreamEncoder {
    encoder: CpuEncoder,
    envs: Vec<EnvState>,
    /// The first layer's pre-activations of the current batch, `envs * units`.
    first: Vec<f32>,
}

impl StreamEncoder {
    /// A stream over `encoder`, with no frames seen yet; an error if its first layer has a
    /// weight that is not finite or not below 256 in size, or more pixels than the sums hold.
    pub fn new(encoder: CpuEncoder) -> Result<Self, NetsError> {
        let layer = encoder.first_layer();
        if let Some(w) = layer
            .weight
            .iter()
            .find(|w| !w.is_finite() || w.abs() >= MAX_WEIGHT)
        {
            return Err(NetsError::Weights(format!(
                "the CB-VAE encoder's first layer has a weight of {w}: its streamed sums take \
                 finite weights below {MAX_WEIGHT} in size (has the fit diverged?)"
            )));
        }
        // Every pixel at its largest term: the sums must stay inside an i64.
        if layer.inputs as f64 * MAX_WEIGHT as f64 * SCALE >= i64::MAX as f64 {
            return Err(NetsError::Shape {
                what: "frame pixels for a streamed encoder",
                found: layer.inputs,
                expected: (i64::MAX as f64 / (MAX_WEIGHT as f64 * SCALE)) as usize,
            });
        }
        Ok(StreamEncoder {
            encoder,
            envs: Vec::new(),
            first: Vec::new(),
        })
    }

    /// Pixels per frame.
    pub fn pixels(&self) -> usize {
        self.encoder.pixels()
    }

    /// Latent size Z.
    pub fn latent(&self) -> usize {
        self.encoder.latent()
    }

    /// Means and standard deviations (`batch * Z` each) of the current frame of each of
    /// `batch` envs (env after env), as [`CpuEncoder::encode`] gives them up to its f32
    /// rounding in the first layer. A call with another number of envs starts every stream
    /// afresh.
    pub fn encode(
        &mut self,
        frames: &[f32],
        batch: usize,
    ) -> Result<(Vec<f32>, Vec<f32>), NetsError> {
        let pixels = self.pixels();
        crate::cbvae::check_frames(frames, batch, pixels)?;
        let layer = self.encoder.first_layer();
        let units = layer.outputs;
        if self.envs.len() != batch {
            self.envs = (0..batch)
                .map(|_| EnvState {
                    frame: vec![0.0; pixels],
                    sums: vec![0; units],
                })
                .collect();
        }
        self.first.resize(batch * units, 0.0);
        for ((frame, state), first) in frames
            .chunks_exact(pixels)
            .zip(&mut self.envs)
            .zip(self.first.chunks_exact_mut(units))
        {
            for (p, (&new, old)) in frame.iter().zip(&mut state.frame).enumerate() {
                if new.to_bits() == old.to_bits() {
                    continue;
                }
                if !new.is_finite() || new.abs() > 1.0 {
                    return Err(NetsError::Input(format!(
                        "pixel {p} of a frame is {new}: the encoder reads grey levels in [0, 1]"
                    )));
                }
                accumulate(
                    &mut state.sums,
                    &layer.weight[p * units..(p + 1) * units],
                    new,
                    *old,
                );
                *old = new;
            }
            for ((f, &sum), &b) in first.iter_mut().zip(&state.sums).zip(&layer.bias) {
                *f = (sum as f64 / SCALE + b as f64) as f32;
            }
        }
        let mut first = std::mem::take(&mut self.first);
        let out = self.encoder.encode_after_first(&mut first, batch);
        self.first = first;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cbvae::CbVae;
    use burn::tensor::Device;

    /// A SafeLife-like frame: grey levels on about a third of the pixels, from `seed`.
    fn frame(seed: u64) -> Vec<f32> {
        (0..8100u64)
            .map(|i| {
                let h = (i ^ seed).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 40;
                if h.is_multiple_of(3) {
                    (h % 255) as f32 / 255.0
                } else {
                    0.0
                }
            })
            .collect()
    }

    #[test]
    fn a_stream_gives_the_encoders_latents_and_the_same_bits_whatever_came_before() {
        let device = Device::flex();
        device.seed(5);
        let vae = CbVae::new(8100, 2, &device);
        let mut stream = StreamEncoder::new(CpuEncoder::new(&vae.encoder).unwrap()).unwrap();
        let mut plain = CpuEncoder::new(&vae.encoder).unwrap();
        // Three envs whose frames change a few pixels a step, and once entirely.
        let mut frames: Vec<f32> = [1, 2, 3].iter().flat_map(|&s| frame(s)).collect();
        let mut last = None;
        for step in 0..20usize {
            for e in 0..3 {
                for k in 0..40 {
                    let p = (step * 131 + e * 977 + k * 53) % 8100;
                    frames[e * 8100 + p] = ((step + k) % 7) as f32 / 7.0;
                }
            }
            if step == 10 {
                frames[8100..16200].copy_from_slice(&frame(99));
            }
            let got = stream.encode(&frames, 3).unwrap();
            let want = plain.encode(&frames, 3).unwrap();
            for (g, w) in got.0.iter().chain(&got.1).zip(want.0.iter().chain(&want.1)) {
                assert!(
                    (g - w).abs() < 1e-5 * w.abs().max(1.0),
                    "step {step}: {g} vs {w}"
                );
            }
            last = Some(got);
        }
        // A fresh stream that sees only the last frames gives the same bits.
        let mut fresh = StreamEncoder::new(CpuEncoder::new(&vae.encoder).unwrap()).unwrap();
        assert_eq!(fresh.encode(&frames, 3).unwrap(), last.unwrap());
        assert!(stream.encode(&frames[1..], 3).is_err());
        // Out-of-range input and weights are refused, not summed.
        frames[5] = 2.0;
        let e = stream.encode(&frames, 3).unwrap_err().to_string();
        assert!(e.contains("pixel 5") && e.contains("[0, 1]"), "{e}");
        frames[5] = f32::NAN;
        assert!(stream.encode(&frames, 3).is_err());
        let mut layers = vae.encoder.dense_layers().unwrap();
        layers[0].weight[7] = f32::INFINITY;
        let bad = CpuEncoder::from_layers(layers).unwrap();
        let e = StreamEncoder::new(bad).err().unwrap().to_string();
        assert!(e.contains("diverged"), "{e}");
    }
}
