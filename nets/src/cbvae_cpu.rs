//! The CB-VAE encoder's forward pass on the CPU without burn: the weights copied out once,
//! each layer one `gemm` product with the bias folded in, then ELU. What actors run on every
//! state of the aux phase, where burn's per-call overhead costs as much as the product.

use crate::cbvae::{CbEncoder, DenseParams};
use crate::gemm::affine;
use crate::NetsError;

/// A frozen encoder, for inference on the CPU.
pub struct CpuEncoder {
    /// enc1, enc2, enc3, mean1, mean2, std1, std2.
    layers: Vec<DenseParams>,
    hidden: [Vec<f32>; 4],
}

fn dense(layer: &DenseParams, x: &[f32], batch: usize, y: &mut Vec<f32>, elu: bool) {
    y.resize(batch * layer.outputs, 0.0);
    let shape = [layer.inputs, layer.outputs];
    affine(x, batch, &layer.weight, &layer.bias, shape, y);
    if elu {
        self::elu(y);
    }
}

fn elu(y: &mut [f32]) {
    for v in y.iter_mut() {
        if *v <= 0.0 {
            *v = v.exp_m1();
        }
    }
}

impl CpuEncoder {
    /// The encoder's weights, copied out of burn.
    pub fn new(encoder: &CbEncoder) -> Result<Self, NetsError> {
        Self::from_layers(encoder.dense_layers()?)
    }

    /// An encoder from its seven dense layers (enc1, enc2, enc3, mean1, mean2, std1, std2).
    pub fn from_layers(layers: Vec<DenseParams>) -> Result<Self, NetsError> {
        if layers.len() != 7 {
            return Err(NetsError::Shape {
                what: "encoder layers",
                found: layers.len(),
                expected: 7,
            });
        }
        Ok(CpuEncoder {
            layers,
            hidden: Default::default(),
        })
    }

    /// Pixels per frame.
    pub fn pixels(&self) -> usize {
        self.layers[0].inputs
    }

    /// Latent size Z.
    pub fn latent(&self) -> usize {
        self.layers[4].outputs
    }

    /// Means and standard deviations of a batch of frames (`batch * Z` each, row-major).
    pub fn encode(
        &mut self,
        frames: &[f32],
        batch: usize,
    ) -> Result<(Vec<f32>, Vec<f32>), NetsError> {
        crate::cbvae::check_frames(frames, batch, self.pixels())?;
        let mut first = std::mem::take(&mut self.hidden[0]);
        dense(&self.layers[0], frames, batch, &mut first, false);
        let out = self.encode_after_first(&mut first, batch);
        self.hidden[0] = first;
        Ok(out)
    }

    /// The seven dense layers (enc1, enc2, enc3, mean1, mean2, std1, std2).
    pub fn layers(&self) -> &[DenseParams] {
        &self.layers
    }

    /// The first layer's weights and biases (`pixels x 512`, row-major).
    pub fn first_layer(&self) -> &DenseParams {
        &self.layers[0]
    }

    /// Means and standard deviations from the first layer's pre-activation `first`
    /// (`batch * 512`, ELU applied here, in place).
    pub fn encode_after_first(&mut self, first: &mut [f32], batch: usize) -> (Vec<f32>, Vec<f32>) {
        elu(first);
        let l = &self.layers;
        let [_, h2, h3, head] = &mut self.hidden;
        dense(&l[1], first, batch, h2, true);
        dense(&l[2], h2, batch, h3, true);
        let (mut mean, mut std) = (Vec::new(), Vec::new());
        dense(&l[3], h3, batch, head, true);
        dense(&l[4], head, batch, &mut mean, false);
        dense(&l[5], h3, batch, head, true);
        dense(&l[6], head, batch, &mut std, false);
        for s in std.iter_mut() {
            // softplus, as burn's with beta 1.
            *s = s.max(0.0) + (-s.abs()).exp().ln_1p();
        }
        (mean, std)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cbvae::CbVae;
    use burn::tensor::Device;

    #[test]
    fn the_cpu_encoder_matches_burn() {
        let device = Device::flex();
        device.seed(3);
        let vae = CbVae::new(8100, 1, &device);
        let frames: Vec<f32> = (0..5 * 8100)
            .map(|i| {
                if i % 7 < 2 {
                    (i % 255) as f32 / 255.0
                } else {
                    0.0
                }
            })
            .collect();
        let (want_mean, want_std) = vae.encoder.encode_cpu(&frames, 5, &device).unwrap();
        let mut cpu = CpuEncoder::new(&vae.encoder).unwrap();
        assert_eq!((cpu.pixels(), cpu.latent()), (8100, 1));
        let (mean, std) = cpu.encode(&frames, 5).unwrap();
        for (got, want) in mean
            .iter()
            .chain(&std)
            .zip(want_mean.iter().chain(&want_std))
        {
            assert!(
                (got - want).abs() < 1e-5 * want.abs().max(1.0),
                "{got} vs {want}"
            );
        }
        assert!(cpu.encode(&frames, 4).is_err());
    }
}
