//! The continuous-Bernoulli VAE of AUP's auxiliary reward (the release's `training/cb_vae.py`,
//! after Loaiza-Ganem & Cunningham 2019): fully connected, ELU, a Gaussian latent of size Z
//! and a per-pixel continuous-Bernoulli likelihood with its log-normaliser.

use burn::module::{Module, Param};
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::{elu, log_sigmoid, sigmoid, softplus};
use burn::tensor::{Device, Tensor, TensorData};

use crate::NetsError;

/// lambda is clamped to [EPS, 1 - EPS] inside the log-normaliser, and the Taylor form is used
/// where |lambda - 1/2| < EPS (the release's 1e-5; the original CB code uses a wider band).
pub const EPS: f64 = 1e-5;

/// The encoder: 8100 -> 512 -> 512 -> 256, then mean 256 -> 128 -> Z and std 256 -> 128 -> Z
/// (softplus). Its own module, because it is all that actors need (half the weights).
#[derive(Module, Debug)]
pub struct CbEncoder {
    enc1: Linear,
    enc2: Linear,
    enc3: Linear,
    mean1: Linear,
    mean2: Linear,
    std1: Linear,
    std2: Linear,
}

/// The decoder: Z -> 128 -> 256 -> 512 -> 512 -> 8100 (sigmoid: the CB parameter).
#[derive(Module, Debug)]
pub struct CbDecoder {
    dec1: Linear,
    dec2: Linear,
    dec3: Linear,
    dec4: Linear,
    dec5: Linear,
}

/// The CB-VAE: encoder and decoder.
#[derive(Module, Debug)]
pub struct CbVae {
    /// Frames to the latent's mean and std.
    pub encoder: CbEncoder,
    decoder: CbDecoder,
}

/// One dense layer's parameters on the CPU: `weight` is `[inputs, outputs]` row-major (burn's
/// layout, `y = x W + b`), `bias` has `outputs` values.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseParams {
    /// Input width.
    pub inputs: usize,
    /// Output width.
    pub outputs: usize,
    /// `inputs * outputs` weights, row-major.
    pub weight: Vec<f32>,
    /// `outputs` biases.
    pub bias: Vec<f32>,
}

/// The dense layers in the order [`CbVae::dense_layers`] gives them.
pub const LAYER_NAMES: [&str; 12] = [
    "enc1", "enc2", "enc3", "mean1", "mean2", "std1", "std2", "dec1", "dec2", "dec3", "dec4",
    "dec5",
];

fn dense_params(name: &'static str, linear: &Linear) -> Result<DenseParams, NetsError> {
    let [inputs, outputs] = linear.weight.dims();
    let weight = crate::to_cpu(linear.weight.val())?;
    let bias = match &linear.bias {
        Some(b) => crate::to_cpu(b.val())?,
        None => return Err(NetsError::Weights(format!("{name} has no bias"))),
    };
    if weight.len() != inputs * outputs || bias.len() != outputs {
        return Err(NetsError::Weights(format!(
            "{name}: weights do not fit [{inputs}, {outputs}]"
        )));
    }
    Ok(DenseParams {
        inputs,
        outputs,
        weight,
        bias,
    })
}

/// The parameters of `linears`, named by [`LAYER_NAMES`] in order.
fn params_of<'a>(
    linears: impl IntoIterator<Item = &'a Linear>,
) -> Result<Vec<DenseParams>, NetsError> {
    linears
        .into_iter()
        .zip(LAYER_NAMES)
        .map(|(l, name)| dense_params(name, l))
        .collect()
}

fn linear_from(
    name: &'static str,
    params: &DenseParams,
    like: &Linear,
    device: &Device,
) -> Result<Linear, NetsError> {
    let [inputs, outputs] = like.weight.dims();
    if [params.inputs, params.outputs] != [inputs, outputs]
        || params.weight.len() != inputs * outputs
        || params.bias.len() != outputs
    {
        return Err(NetsError::Weights(format!(
            "{name} is [{inputs}, {outputs}], the parameters are [{}, {}] with {} weights and {} biases",
            params.inputs,
            params.outputs,
            params.weight.len(),
            params.bias.len()
        )));
    }
    Ok(Linear {
        weight: Param::from_data(
            TensorData::new(params.weight.clone(), [inputs, outputs]),
            device,
        ),
        bias: Some(Param::from_data(
            TensorData::new(params.bias.clone(), [outputs]),
            device,
        )),
    })
}

/// One forward pass.
pub struct VaeOutput {
    /// The decoder's CB parameters lambda, `[batch, pixels]`.
    pub lambda: Tensor<2>,
    /// Their logits (for log lambda and log(1 - lambda) without 0 * inf gradients).
    pub logits: Tensor<2>,
    /// Encoder mean, `[batch, z]`.
    pub mean: Tensor<2>,
    /// Encoder standard deviation, `[batch, z]`.
    pub std: Tensor<2>,
}

impl CbVae {
    /// A fresh CB-VAE for frames of `pixels` values and a latent of `z` (PyTorch's default
    /// initialisation, as burn's).
    pub fn new(pixels: usize, z: usize, device: &Device) -> Self {
        let l = |i, o| LinearConfig::new(i, o).init(device);
        CbVae {
            encoder: CbEncoder {
                enc1: l(pixels, 512),
                enc2: l(512, 512),
                enc3: l(512, 256),
                mean1: l(256, 128),
                mean2: l(128, z),
                std1: l(256, 128),
                std2: l(128, z),
            },
            decoder: CbDecoder {
                dec1: l(z, 128),
                dec2: l(128, 256),
                dec3: l(256, 512),
                dec4: l(512, 512),
                dec5: l(512, pixels),
            },
        }
    }

    /// Pixels per frame.
    pub fn pixels(&self) -> usize {
        self.encoder.pixels()
    }

    /// Latent size Z.
    pub fn latent(&self) -> usize {
        self.encoder.latent()
    }

    /// Every dense layer's parameters on the CPU, in [`LAYER_NAMES`] order.
    pub fn dense_layers(&self) -> Result<Vec<DenseParams>, NetsError> {
        params_of(self.linears())
    }

    /// A CB-VAE of this one's shape holding `layers` (in [`LAYER_NAMES`] order) on `device`.
    pub fn with_dense_layers(
        &self,
        layers: &[DenseParams],
        device: &Device,
    ) -> Result<CbVae, NetsError> {
        if layers.len() != LAYER_NAMES.len() {
            return Err(NetsError::Weights(format!(
                "{} dense layers, the CB-VAE has {}",
                layers.len(),
                LAYER_NAMES.len()
            )));
        }
        let mut built = Vec::with_capacity(layers.len());
        for ((like, params), name) in self.linears().into_iter().zip(layers).zip(LAYER_NAMES) {
            built.push(linear_from(name, params, like, device)?);
        }
        let mut it = built.into_iter();
        let mut next = || it.next().expect("twelve layers");
        Ok(CbVae {
            encoder: CbEncoder {
                enc1: next(),
                enc2: next(),
                enc3: next(),
                mean1: next(),
                mean2: next(),
                std1: next(),
                std2: next(),
            },
            decoder: CbDecoder {
                dec1: next(),
                dec2: next(),
                dec3: next(),
                dec4: next(),
                dec5: next(),
            },
        })
    }

    /// Every dense layer's gradient in `grads`, from a backward pass through this network (on
    /// an autodiff device), in [`LAYER_NAMES`] order.
    pub fn gradient_layers(
        &self,
        grads: &burn::tensor::Gradients,
    ) -> Result<Vec<DenseParams>, NetsError> {
        let mut out = Vec::with_capacity(LAYER_NAMES.len());
        for (linear, name) in self.linears().into_iter().zip(LAYER_NAMES) {
            let [inputs, outputs] = linear.weight.dims();
            let missing = || NetsError::Weights(format!("{name} has no gradient"));
            let weight = linear.weight.val().grad(grads).ok_or_else(missing)?;
            let bias = linear
                .bias
                .as_ref()
                .and_then(|b| b.val().grad(grads))
                .ok_or_else(missing)?;
            out.push(DenseParams {
                inputs,
                outputs,
                weight: crate::to_cpu(weight)?,
                bias: crate::to_cpu(bias)?,
            });
        }
        Ok(out)
    }

    /// The device the weights are on.
    pub fn device(&self) -> Device {
        self.encoder.enc1.weight.val().device()
    }

    fn linears(&self) -> [&Linear; 12] {
        let (e, d) = (self.encoder.linears(), &self.decoder);
        [
            e[0], e[1], e[2], e[3], e[4], e[5], e[6], &d.dec1, &d.dec2, &d.dec3, &d.dec4, &d.dec5,
        ]
    }

    /// Encoder mean and standard deviation of `frames` (`[batch, pixels]` in [0, 1]).
    pub fn encode(&self, frames: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        self.encoder.encode(frames)
    }

    /// The logits of the CB parameters of latents `z` (`[batch, Z]`); lambda is their sigmoid.
    pub fn decode_logits(&self, z: Tensor<2>) -> Tensor<2> {
        let d = &self.decoder;
        let h = elu(d.dec1.forward(z), 1.0);
        let h = elu(d.dec2.forward(h), 1.0);
        let h = elu(d.dec3.forward(h), 1.0);
        let h = elu(d.dec4.forward(h), 1.0);
        d.dec5.forward(h)
    }

    /// Encodes, samples z = mean + std * `noise` (`[batch, Z]` standard normal) and decodes.
    pub fn forward(&self, frames: Tensor<2>, noise: Tensor<2>) -> VaeOutput {
        let (mean, std) = self.encode(frames);
        let z = mean.clone() + std.clone() * noise;
        let logits = self.decode_logits(z);
        VaeOutput {
            lambda: sigmoid(logits.clone()),
            logits,
            mean,
            std,
        }
    }
}

impl CbEncoder {
    fn linears(&self) -> [&Linear; 7] {
        [
            &self.enc1,
            &self.enc2,
            &self.enc3,
            &self.mean1,
            &self.mean2,
            &self.std1,
            &self.std2,
        ]
    }

    /// The encoder's dense layers on the CPU, in [`LAYER_NAMES`] order (its first seven).
    pub fn dense_layers(&self) -> Result<Vec<DenseParams>, NetsError> {
        params_of(self.linears())
    }

    /// A fresh encoder of the given shape (to load weights into).
    pub fn new(pixels: usize, z: usize, device: &Device) -> Self {
        CbVae::new(pixels, z, device).encoder
    }

    /// Pixels per frame.
    pub fn pixels(&self) -> usize {
        self.enc1.weight.dims()[0]
    }

    /// Latent size Z.
    pub fn latent(&self) -> usize {
        self.mean2.weight.dims()[1]
    }

    /// Mean and standard deviation of `frames` (`[batch, pixels]` in [0, 1]).
    pub fn encode(&self, frames: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        let h = elu(self.enc1.forward(frames), 1.0);
        let h = elu(self.enc2.forward(h), 1.0);
        let h = elu(self.enc3.forward(h), 1.0);
        let mean = self.mean2.forward(elu(self.mean1.forward(h.clone()), 1.0));
        let std = softplus(self.std2.forward(elu(self.std1.forward(h), 1.0)), 1.0);
        (mean, std)
    }

    /// Means and standard deviations of a batch of frames, on the CPU
    /// (`batch * Z` each, row-major).
    pub fn encode_cpu(
        &self,
        frames: &[f32],
        batch: usize,
        device: &Device,
    ) -> Result<(Vec<f32>, Vec<f32>), NetsError> {
        let pixels = self.pixels();
        check_frames(frames, batch, pixels)?;
        let input =
            Tensor::<2>::from_data(TensorData::new(frames.to_vec(), [batch, pixels]), device);
        let (mean, std) = self.encode(input);
        Ok((crate::to_cpu(mean)?, crate::to_cpu(std)?))
    }
}

/// log C(lambda), the continuous Bernoulli's log-normaliser, elementwise:
/// `log((log(1 - l) - log l) / (1 - 2 l))` away from 1/2, `log 2 + log(1 + (1 - 2 l)^2 / 3)`
/// within [`EPS`] of it, with lambda clamped to [EPS, 1 - EPS] first.
pub fn log_normaliser<const D: usize>(lambda: Tensor<D>) -> Tensor<D> {
    let l = lambda.clamp(EPS, 1.0 - EPS);
    let near_half = l.clone().sub_scalar(0.5).abs().lower_elem(EPS);
    // The closed form is 0/0 at 1/2: evaluate it on a safe stand-in there, so that neither
    // branch's value nor its gradient is NaN where it is not used.
    let safe = l.clone().mask_fill(near_half.clone(), 0.25);
    let closed = ((safe.clone().neg().add_scalar(1.0).log() - safe.clone().log())
        / safe.mul_scalar(-2.0).add_scalar(1.0))
    .log();
    let centred = l.mul_scalar(-2.0).add_scalar(1.0);
    let taylor = (centred.powi_scalar(2).div_scalar(3.0).add_scalar(1.0))
        .log()
        .add_scalar(std::f64::consts::LN_2);
    closed.mask_where(near_half, taylor)
}

/// [`log_normaliser`] for one value, in f64 (the reference the tensor version is tested on).
pub fn log_normaliser_f64(lambda: f64) -> f64 {
    let l = lambda.clamp(EPS, 1.0 - EPS);
    if (l - 0.5).abs() < EPS {
        std::f64::consts::LN_2 + (1.0 + (1.0 - 2.0 * l).powi(2) / 3.0).ln()
    } else {
        (((1.0 - l).ln() - l.ln()) / (1.0 - 2.0 * l)).ln()
    }
}

/// The release's loss of one minibatch, summed over frames and pixels: binary cross-entropy
/// of the targets under lambda (logs floored at -100, as PyTorch's), the Gaussian KL to
/// N(0, I), and minus the log-normaliser. Returns `[1]`.
///
/// The logs come from the logits (log sigmoid), not from lambda: a lambda that rounds to 0 in
/// f32 would otherwise give log 0 and a NaN gradient (PyTorch's BCE guards the same way).
pub fn loss(output: &VaeOutput, targets: Tensor<2>) -> Tensor<1> {
    let lambda = output.lambda.clone();
    let log_l = log_sigmoid(output.logits.clone()).clamp_min(-100.0);
    let log_1ml = log_sigmoid(output.logits.clone().neg()).clamp_min(-100.0);
    let bce = (targets.clone() * log_l + targets.neg().add_scalar(1.0) * log_1ml)
        .sum()
        .neg();
    let var = output.std.clone().powi_scalar(2);
    let logvar = var.clone().clamp_min(1e-30).log();
    let kl = (logvar.add_scalar(1.0) - output.mean.clone().powi_scalar(2) - var)
        .sum()
        .mul_scalar(-0.5);
    let log_c = log_normaliser(lambda).sum();
    bce + kl - log_c
}

/// An error unless `frames` holds `batch` frames of `pixels` values.
pub(crate) fn check_frames(frames: &[f32], batch: usize, pixels: usize) -> Result<(), NetsError> {
    if frames.len() == batch * pixels {
        return Ok(());
    }
    Err(NetsError::Shape {
        what: "frame batch",
        found: frames.len(),
        expected: batch * pixels,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_normaliser_matches_its_closed_form_and_taylor_branch() {
        let device = Device::flex();
        let points = [
            0.0, 1e-7, 1e-3, 0.1, 0.3, 0.49, 0.499_995, 0.5, 0.500_003, 0.51, 0.7, 0.9, 0.999, 1.0,
        ];
        let t = Tensor::<1>::from_data(
            TensorData::new(
                points.iter().map(|&p| p as f32).collect::<Vec<_>>(),
                [points.len()],
            ),
            &device,
        );
        let got: Vec<f32> = log_normaliser(t).into_data().try_to_vec().unwrap();
        for (&p, &g) in points.iter().zip(&got) {
            let want = log_normaliser_f64(p as f32 as f64);
            assert!(g.is_finite(), "log C({p}) = {g}");
            assert!((g as f64 - want).abs() < 2e-4, "log C({p}): {g} vs {want}");
        }
        // Known values: log C(1/2) = log 2; log C(0.1) = log(log(9) / 0.8).
        assert!((log_normaliser_f64(0.5) - std::f64::consts::LN_2).abs() < 1e-12);
        assert!((log_normaliser_f64(0.1) - (9f64.ln() / 0.8).ln()).abs() < 1e-12);
        // The two branches meet at the switch: the Taylor form is the closed form's limit.
        let just_outside = 0.5 + 1.5 * EPS;
        let closed =
            (((1.0 - just_outside).ln() - just_outside.ln()) / (1.0 - 2.0 * just_outside)).ln();
        let taylor = std::f64::consts::LN_2 + (1.0 + (1.0 - 2.0 * just_outside).powi(2) / 3.0).ln();
        assert!((closed - taylor).abs() < 1e-8);
    }

    #[test]
    fn the_loss_is_finite_and_has_the_paper_shapes() {
        let device = Device::flex();
        let vae = CbVae::new(8100, 1, &device);
        assert_eq!((vae.pixels(), vae.latent()), (8100, 1));
        let frames: Vec<f32> = (0..2 * 8100).map(|i| (i % 11) as f32 / 10.0).collect();
        let x = Tensor::<2>::from_data(TensorData::new(frames.clone(), [2, 8100]), &device);
        let noise = Tensor::<2>::zeros([2, 1], &device);
        let out = vae.forward(x.clone(), noise);
        assert_eq!(out.lambda.dims(), [2, 8100]);
        let value = loss(&out, x).into_scalar::<f32>();
        assert!(value.is_finite(), "{value}");
        let (mean, std) = vae.encoder.encode_cpu(&frames, 2, &device).unwrap();
        assert_eq!((mean.len(), std.len()), (2, 2));
        assert!(std.iter().all(|&s| s > 0.0));
        assert!(vae.encoder.encode_cpu(&frames, 3, &device).is_err());
        // The encoder alone travels: under half the VAE, and well under the message limit.
        let encoder = crate::weights::to_bytes(&vae.encoder).unwrap();
        let whole = crate::weights::to_bytes(&vae).unwrap();
        assert!(
            encoder.len() * 2 < whole.len() + 1_000_000,
            "{} {}",
            encoder.len(),
            whole.len()
        );
        assert!(encoder.len() < 24 << 20);
    }
}
