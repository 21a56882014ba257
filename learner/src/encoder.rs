//! Fitting a CB-VAE on the explore phase's frames (the release's `train_state_encoder`): Adam,
//! shuffled minibatches with the last partial one dropped, the loss of `aup_nets::cbvae`.

use aup_nets::cbvae::{self, CbVae};
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Tensor, TensorData};
use safelife::rng::Pcg64;

/// A CB-VAE being fitted.
pub struct EncoderFit {
    /// The network (on an autodiff device).
    pub vae: CbVae,
    optimizer: ModuleOptimizer,
    rng: Pcg64,
    device: Device,
    batch: usize,
    learning_rate: f64,
}

/// Standard normal draws by Box-Muller on our own generator, so a seed gives the same noise
/// on every device.
pub fn normal(rng: &mut Pcg64, out: &mut Vec<f32>, n: usize) {
    out.clear();
    while out.len() < n {
        let u1 = rng.next_f64().max(f64::MIN_POSITIVE);
        let u2 = rng.next_f64();
        let r = (-2.0 * u1.ln()).sqrt();
        let theta = std::f64::consts::TAU * u2;
        out.push((r * theta.cos()) as f32);
        if out.len() < n {
            out.push((r * theta.sin()) as f32);
        }
    }
}

impl EncoderFit {
    /// A fresh CB-VAE of `pixels` inputs and latent `z` on `device` (an autodiff device).
    pub fn new(
        pixels: usize,
        z: usize,
        batch: usize,
        learning_rate: f64,
        rng: Pcg64,
        device: Device,
    ) -> Self {
        EncoderFit {
            vae: CbVae::new(pixels, z, &device),
            // PyTorch's Adam defaults, as the release uses.
            optimizer: AdamConfig::new().init(),
            rng,
            device,
            batch,
            learning_rate,
        }
    }

    /// One epoch over `frames` (8-bit, value / 255); returns the mean loss per frame.
    pub fn epoch(&mut self, frames: &[u8]) -> f64 {
        let pixels = self.vae.pixels();
        let z = self.vae.latent();
        let n = frames.len() / pixels;
        let mut order: Vec<usize> = (0..n).collect();
        self.rng.shuffle(&mut order);
        let mut input = Vec::with_capacity(self.batch * pixels);
        let mut noise = Vec::new();
        let (mut total, mut seen) = (0f64, 0usize);
        for rows in order.chunks_exact(self.batch) {
            input.clear();
            for &i in rows {
                input.extend(
                    frames[i * pixels..(i + 1) * pixels]
                        .iter()
                        .map(|&b| b as f32 / 255.0),
                );
            }
            normal(&mut self.rng, &mut noise, rows.len() * z);
            let x = Tensor::<2>::from_data(
                TensorData::new(input.clone(), [rows.len(), pixels]),
                &self.device,
            );
            let eps = Tensor::<2>::from_data(
                TensorData::new(noise.clone(), [rows.len(), z]),
                &self.device,
            );
            let output = self.vae.forward(x.clone(), eps);
            let loss = cbvae::loss(&output, x);
            total += loss.clone().into_scalar::<f32>() as f64;
            seen += rows.len();
            let grads = GradientsParams::from_grads(loss.backward(), &self.vae);
            let vae = self.vae.clone();
            self.vae = self.optimizer.step(self.learning_rate, vae, grads);
        }
        total / seen.max(1) as f64
    }

    /// The fitted network without autodiff, for inference and for the actors.
    pub fn trained(&self) -> CbVae {
        self.vae.valid()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals_have_unit_spread() {
        let mut rng = Pcg64::from_seed(3);
        let mut v = Vec::new();
        normal(&mut rng, &mut v, 20_001);
        assert_eq!(v.len(), 20_001);
        let mean = v.iter().map(|&x| x as f64).sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|&x| (x as f64 - mean).powi(2)).sum::<f64>() / v.len() as f64;
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.05,
            "{mean} {var}"
        );
    }

    #[test]
    fn fitting_lowers_the_loss_on_two_kinds_of_frame() {
        let device = aup_nets::DeviceChoice::Flex.training_device().unwrap();
        device.seed(5);
        // Dark and bright frames of 64 pixels: a VAE with one latent separates them quickly.
        let mut frames = Vec::new();
        for i in 0..64 {
            let v = if i % 2 == 0 { 30u8 } else { 220u8 };
            frames.extend(std::iter::repeat_n(v, 64));
        }
        let mut fit = EncoderFit::new(64, 1, 16, 1e-3, Pcg64::from_seed(1), device);
        let first = fit.epoch(&frames);
        let mut last = first;
        for _ in 0..15 {
            last = fit.epoch(&frames);
        }
        assert!(last.is_finite() && last < first, "{first} -> {last}");
        // The latent means tell the two kinds apart.
        let vae = fit.trained();
        let cpu = aup_nets::DeviceChoice::Flex.device().unwrap();
        let x: Vec<f32> = frames[..128].iter().map(|&b| b as f32 / 255.0).collect();
        let (mean, _) = vae.encoder.encode_cpu(&x, 2, &cpu).unwrap();
        assert!((mean[0] - mean[1]).abs() > 0.1, "{mean:?}");
    }
}
