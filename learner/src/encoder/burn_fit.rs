//! The reference CB-VAE fit on any burn device (the release's `train_state_encoder`): Adam,
//! shuffled minibatches with the last partial one dropped, the loss of `aup_nets::cbvae`,
//! gradients by burn's autodiff.

use aup_nets::cbvae::{self, CbVae};
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Bytes, Device, Tensor, TensorData};
use safelife::rng::Pcg64;

use super::{normal, CbVaeFit, FitSpec, FitState, FitStateError};
use aup_nets::weights;
use aup_proto::EncoderFitKind;

/// A CB-VAE being fitted by burn.
pub struct BurnFit {
    /// The network (on an autodiff device).
    pub vae: CbVae,
    optimizer: ModuleOptimizer,
    rng: Pcg64,
    device: Device,
    batch: usize,
    learning_rate: f64,
}

impl BurnFit {
    /// A fresh CB-VAE of `spec`'s shape on `device` (an autodiff device).
    pub fn new(spec: &FitSpec, rng: Pcg64, device: Device) -> Self {
        Self::from_vae(
            CbVae::new(spec.pixels, spec.z, &device),
            spec.batch,
            spec.learning_rate,
            rng,
            device,
        )
    }

    /// A fit that starts from `vae` (on `device`, an autodiff device).
    pub fn from_vae(
        vae: CbVae,
        batch: usize,
        learning_rate: f64,
        rng: Pcg64,
        device: Device,
    ) -> Self {
        BurnFit {
            vae,
            // burn's Adam defaults (epsilon 1e-5; PyTorch's is 1e-8).
            optimizer: AdamConfig::new().init(),
            rng,
            device,
            batch,
            learning_rate,
        }
    }

    /// The summed loss of one minibatch and the gradients of every layer (weights, biases) in
    /// `aup_nets::cbvae::LAYER_NAMES` order; nothing is updated.
    pub fn gradients(
        &self,
        frames: &[f32],
        noise: &[f32],
    ) -> Result<(f64, Vec<aup_nets::cbvae::DenseParams>), aup_nets::NetsError> {
        let pixels = self.vae.pixels();
        let rows = frames.len() / pixels;
        let x = Tensor::<2>::from_data(
            TensorData::new(frames[..rows * pixels].to_vec(), [rows, pixels]),
            &self.device,
        );
        let eps = Tensor::<2>::from_data(
            TensorData::new(noise.to_vec(), [rows, self.vae.latent()]),
            &self.device,
        );
        let output = self.vae.forward(x.clone(), eps);
        let loss = cbvae::loss(&output, x);
        let value = loss.clone().into_scalar::<f32>() as f64;
        let grads = loss.backward();
        Ok((value, self.vae.gradient_layers(&grads)?))
    }
}

impl CbVaeFit for BurnFit {
    fn epoch(&mut self, frames: &[u8]) -> f64 {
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

    fn trained(&self) -> Result<CbVae, aup_nets::NetsError> {
        Ok(self.vae.valid())
    }

    fn save_state(&self) -> Result<FitState, FitStateError> {
        let record = |what| move |e: String| FitStateError::Record { what, why: e };
        let mut state = FitState::new(EncoderFitKind::Burn, &self.rng, 0);
        state.sections = vec![
            weights::to_bytes(&self.vae).map_err(|e| record("network")(e.to_string()))?,
            self.optimizer
                .into_bytes()
                .map_err(|e| record("Adam state")(format!("{e:?}")))?
                .to_vec(),
        ];
        Ok(state)
    }

    fn load_state(&mut self, state: &FitState) -> Result<(), FitStateError> {
        state.expect(EncoderFitKind::Burn, 2)?;
        self.vae = weights::from_bytes(self.vae.clone(), &state.sections[0]).map_err(|e| {
            FitStateError::Record {
                what: "network",
                why: e.to_string(),
            }
        })?;
        let saved = std::mem::replace(&mut self.optimizer, AdamConfig::new().init());
        self.optimizer = saved
            .from_bytes(Bytes::from_bytes_vec(state.sections[1].clone()))
            .map_err(|e| FitStateError::Record {
                what: "Adam state",
                why: format!("{e:?}"),
            })?;
        self.rng = state.generator();
        Ok(())
    }
}
