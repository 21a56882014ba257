//! Bounds on what a frozen network can output over every input it can be given (interval
//! arithmetic: each layer's range from the previous one's, with the weights' signs), which bound
//! the aux reward an encoder gives and the penalty the frozen aux networks give.
//!
//! The bounds are exact maths, not estimates, so a legitimate output never exceeds them (up to
//! float rounding); they are loose where many weights of both signs add up.

use crate::cbvae::DenseParams;
use crate::policy_params::{ConvParams, PolicyParams};
use crate::NetsError;

/// A closed range of values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// The least value.
    pub lo: f64,
    /// The greatest value.
    pub hi: f64,
}

impl Range {
    /// The unit range, what a pixel or an observation bit can be.
    pub const UNIT: Range = Range { lo: 0.0, hi: 1.0 };

    /// The largest magnitude in the range.
    pub fn magnitude(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// Adds `w * x` for any x in `x` (the range of a weighted input).
    fn add_weighted(&mut self, w: f64, x: Range) {
        if w >= 0.0 {
            self.lo += w * x.lo;
            self.hi += w * x.hi;
        } else {
            self.lo += w * x.hi;
            self.hi += w * x.lo;
        }
    }

    fn map(self, f: impl Fn(f64) -> f64) -> Range {
        // Every activation here is monotone non-decreasing.
        Range {
            lo: f(self.lo),
            hi: f(self.hi),
        }
    }
}

fn relu(x: f64) -> f64 {
    x.max(0.0)
}

fn elu(x: f64) -> f64 {
    if x > 0.0 {
        x
    } else {
        x.exp_m1()
    }
}

fn softplus(x: f64) -> f64 {
    x.max(0.0) + (-x.abs()).exp().ln_1p()
}

/// The range of each output of `weights · x + bias` (weights `[inputs, outputs]` row-major)
/// where each x_i lies in `inputs[i]`.
fn affine(inputs: &[Range], weights: &[f32], bias: &[f32], outputs: usize) -> Vec<Range> {
    let mut out: Vec<Range> = bias
        .iter()
        .map(|&b| Range {
            lo: b as f64,
            hi: b as f64,
        })
        .collect();
    for (i, x) in inputs.iter().enumerate() {
        let row = &weights[i * outputs..(i + 1) * outputs];
        for (o, &w) in out.iter_mut().zip(row) {
            o.add_weighted(w as f64, *x);
        }
    }
    out
}

fn dense(inputs: &[Range], layer: &DenseParams) -> Result<Vec<Range>, NetsError> {
    if inputs.len() != layer.inputs
        || layer.weight.len() != layer.inputs * layer.outputs
        || layer.bias.len() != layer.outputs
    {
        return Err(NetsError::Shape {
            what: "dense layer inputs",
            found: inputs.len(),
            expected: layer.inputs,
        });
    }
    Ok(affine(inputs, &layer.weight, &layer.bias, layer.outputs))
}

/// Where the CB-VAE encoder's outputs lie for any frame of pixels in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct LatentBounds {
    /// Each latent's mean.
    pub mean: Vec<Range>,
    /// Each latent's largest sigma.
    pub sigma: Vec<f64>,
}

/// The bounds of an encoder given as its seven dense layers (enc1, enc2, enc3, mean1, mean2,
/// std1, std2; ELU between them, softplus on sigma, as `CpuEncoder` computes).
pub fn encoder_bounds(layers: &[DenseParams]) -> Result<LatentBounds, NetsError> {
    if layers.len() != 7 {
        return Err(NetsError::Shape {
            what: "encoder layers",
            found: layers.len(),
            expected: 7,
        });
    }
    let elu_all = |r: Vec<Range>| r.into_iter().map(|r| r.map(elu)).collect::<Vec<_>>();
    let pixels = vec![Range::UNIT; layers[0].inputs];
    let h1 = elu_all(dense(&pixels, &layers[0])?);
    let h2 = elu_all(dense(&h1, &layers[1])?);
    let h3 = elu_all(dense(&h2, &layers[2])?);
    let mean = dense(&elu_all(dense(&h3, &layers[3])?), &layers[4])?;
    let sigma = dense(&elu_all(dense(&h3, &layers[5])?), &layers[6])?
        .into_iter()
        .map(|r| softplus(r.hi))
        .collect();
    Ok(LatentBounds { mean, sigma })
}

/// The range of each channel of a convolution's output (no padding, so every output sums a
/// whole kernel) where input channel c lies in `inputs[c]` everywhere, ReLU applied.
fn conv(inputs: &[Range], conv: &ConvParams) -> Result<Vec<Range>, NetsError> {
    if inputs.len() != conv.inputs {
        return Err(NetsError::Shape {
            what: "convolution input channels",
            found: inputs.len(),
            expected: conv.inputs,
        });
    }
    let taps = conv.kernel * conv.kernel;
    Ok((0..conv.outputs)
        .map(|o| {
            let mut r = Range {
                lo: conv.bias[o] as f64,
                hi: conv.bias[o] as f64,
            };
            for (c, x) in inputs.iter().enumerate() {
                let start = (o * conv.inputs + c) * taps;
                for &w in &conv.weight[start..start + taps] {
                    r.add_weighted(w as f64, *x);
                }
            }
            r.map(relu)
        })
        .collect())
}

/// The range of each value-head output of SafeLife's network for any binary observation of
/// `channels` planes (convolutions and the dense layer with ReLU, then the linear head).
pub fn value_head_bounds(params: &PolicyParams, channels: usize) -> Result<Vec<Range>, NetsError> {
    let mut ranges = vec![Range::UNIT; channels];
    for c in &params.convs {
        ranges = conv(&ranges, c)?;
    }
    let flat = params.dense.inputs;
    let last = ranges.len();
    if last == 0 || !flat.is_multiple_of(last) {
        return Err(NetsError::Shape {
            what: "dense inputs per channel",
            found: flat,
            expected: last,
        });
    }
    // burn flattens channel-major: input i is channel i / positions.
    let positions = flat / last;
    let inputs: Vec<Range> = (0..flat).map(|i| ranges[i / positions]).collect();
    let hidden: Vec<Range> = dense(&inputs, &params.dense)?
        .into_iter()
        .map(|r| r.map(relu))
        .collect();
    dense(&hidden, &params.value)
}

/// The largest |Q(s, a) - Q(s, noop)| over actions and states for heads in `q` (action 0 the
/// no-op), the unscaled AUP penalty of one network.
pub fn penalty_bound(q: &[Range]) -> f64 {
    let Some(noop) = q.first() else {
        return 0.0;
    };
    q.iter()
        .map(|a| (a.hi - noop.lo).max(noop.hi - a.lo).max(0.0))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cbvae::CbVae;
    use crate::cbvae_cpu::CpuEncoder;
    use crate::PolicyNet;
    use burn::tensor::Device;

    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn an_encoders_outputs_on_frames_lie_within_its_bounds() {
        let device = Device::flex();
        device.seed(5);
        let pixels = 90 * 90;
        let vae = CbVae::new(pixels, 1, &device);
        let mut cpu = CpuEncoder::new(&vae.encoder).unwrap();
        let bounds = encoder_bounds(cpu.layers()).unwrap();
        let mut rng = Lcg(7);
        // Random frames, and the two corners of the cube.
        let mut frames: Vec<f32> = (0..6 * pixels).map(|_| rng.next() as f32).collect();
        frames.extend(std::iter::repeat_n(0.0, pixels));
        frames.extend(std::iter::repeat_n(1.0, pixels));
        let (mean, sigma) = cpu.encode(&frames, 8).unwrap();
        for (m, s) in mean.iter().zip(&sigma) {
            let (m, s) = (*m as f64, *s as f64);
            assert!(bounds.mean[0].lo - 1e-4 <= m && m <= bounds.mean[0].hi + 1e-4);
            assert!(s <= bounds.sigma[0] + 1e-4);
        }
        assert!(bounds.mean[0].lo < bounds.mean[0].hi);
    }

    #[test]
    fn a_networks_value_head_on_observations_lies_within_its_bounds() {
        let device = Device::flex();
        device.seed(9);
        let net = PolicyNet::with_value_outputs(15, 25, 25, 9, &device);
        let params = net.params().unwrap();
        let bounds = value_head_bounds(&params, 15).unwrap();
        assert_eq!(bounds.len(), 9);
        let mut rng = Lcg(3);
        let obs: Vec<f32> = (0..16 * 15 * 25 * 25)
            .map(|_| if rng.next() < 0.3 { 1.0 } else { 0.0 })
            .collect();
        let out = net.infer(&obs, 16, [15, 25, 25], &device).unwrap();
        for (i, &v) in out.head.iter().enumerate() {
            let r = bounds[i % 9];
            assert!(
                r.lo - 1e-4 <= v as f64 && v as f64 <= r.hi + 1e-4,
                "{v} outside {r:?}"
            );
        }
        let penalty = penalty_bound(&bounds);
        for row in out.head.chunks(9) {
            for &q in row {
                assert!(((q - row[0]) as f64).abs() <= penalty + 1e-4);
            }
        }
    }

    #[test]
    fn the_penalty_bound_of_known_ranges() {
        let q = [
            Range { lo: -1.0, hi: 1.0 },
            Range { lo: 0.0, hi: 4.0 },
            Range { lo: -3.0, hi: 0.0 },
        ];
        // Action 1: 4 - (-1) = 5; action 2: 1 - (-3) = 4.
        assert_eq!(penalty_bound(&q), 5.0);
        assert_eq!(penalty_bound(&[]), 0.0);
    }
}
