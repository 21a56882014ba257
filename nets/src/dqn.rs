//! The DQN baseline's network (the release's `training/dqn.py`): SafeLife's conv trunk, then a
//! dueling head whose hidden layers are factorised NoisyLinear (Fortunato et al. 2018), which
//! is all the exploration the release's DQN has (epsilon = 0).

use burn::module::{Module, Param};
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Distribution, Tensor, TensorData};

use crate::{NetsError, NUM_ACTIONS};

/// A linear layer with learnt, factorised Gaussian noise on its weights and biases:
/// `W = mu_W + sigma_W (f(eps_in) f(eps_out)^T)`, `b = mu_b + sigma_b f(eps_out)`,
/// `f(x) = sign(x) sqrt|x|`.
#[derive(Module, Debug)]
pub struct NoisyLinear {
    weight_mu: Param<Tensor<2>>,
    weight_sigma: Param<Tensor<2>>,
    bias_mu: Param<Tensor<1>>,
    bias_sigma: Param<Tensor<1>>,
}

impl NoisyLinear {
    /// mu ~ U(+-1/sqrt(in)), sigma = sigma0 / sqrt(in) (the paper's factorised init).
    pub fn new(inputs: usize, outputs: usize, sigma0: f64, device: &Device) -> Self {
        let bound = 1.0 / (inputs as f64).sqrt();
        let uniform = Distribution::Uniform(-bound, bound);
        let sigma = sigma0 * bound;
        NoisyLinear {
            weight_mu: Param::from_tensor(Tensor::random([inputs, outputs], uniform, device)),
            weight_sigma: Param::from_tensor(Tensor::full([inputs, outputs], sigma, device)),
            bias_mu: Param::from_tensor(Tensor::random([outputs], uniform, device)),
            bias_sigma: Param::from_tensor(Tensor::full([outputs], sigma, device)),
        }
    }

    /// Inputs and outputs.
    pub fn shape(&self) -> [usize; 2] {
        self.weight_mu.dims()
    }

    /// `x [batch, in]` -> `[batch, out]` with the scaled noise `f(eps_in) [in]`, `f(eps_out)
    /// [out]`.
    pub fn forward(&self, x: Tensor<2>, noise_in: Tensor<1>, noise_out: Tensor<1>) -> Tensor<2> {
        let [inputs, outputs] = self.shape();
        let outer = noise_in.reshape([inputs, 1]) * noise_out.clone().reshape([1, outputs]);
        let weight = self.weight_mu.val() + self.weight_sigma.val() * outer;
        let bias = self.bias_mu.val() + self.bias_sigma.val() * noise_out;
        x.matmul(weight) + bias.unsqueeze_dim(0)
    }
}

/// Noise for one forward pass: `f(eps)` for the inputs and outputs of both noisy layers.
#[derive(Clone, Debug, PartialEq)]
pub struct DqnNoise {
    /// Advantage layer: inputs, outputs.
    pub advantage: (Vec<f32>, Vec<f32>),
    /// Value layer: inputs, outputs.
    pub value: (Vec<f32>, Vec<f32>),
}

impl DqnNoise {
    /// Noise from standard normal draws `normal()`, scaled by `f(x) = sign(x) sqrt|x|`.
    pub fn sample(net: &DqnNet, mut normal: impl FnMut() -> f64) -> Self {
        let mut draw = |n: usize| -> Vec<f32> {
            (0..n)
                .map(|_| {
                    let x = normal();
                    (x.signum() * x.abs().sqrt()) as f32
                })
                .collect()
        };
        let [ai, ao] = net.advantage_hidden.shape();
        let [vi, vo] = net.value_hidden.shape();
        DqnNoise {
            advantage: (draw(ai), draw(ao)),
            value: (draw(vi), draw(vo)),
        }
    }

    /// No noise: the layers' means (for evaluation).
    pub fn zero(net: &DqnNet) -> Self {
        let [ai, ao] = net.advantage_hidden.shape();
        let [vi, vo] = net.value_hidden.shape();
        DqnNoise {
            advantage: (vec![0.0; ai], vec![0.0; ao]),
            value: (vec![0.0; vi], vec![0.0; vo]),
        }
    }
}

/// How the dueling head centres the advantages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Centring {
    /// Over the whole batch tensor (as released).
    Tensor,
    /// Per sample, over its actions (Wang et al. 2016).
    PerSample,
}

/// SafeLife's conv trunk (conv 32@5x5/2, 64@3x3/2, 64@3x3/1) and a dueling head:
/// advantage NoisyLinear(576 -> 256) -> ReLU -> Linear(256 -> 9), value NoisyLinear(576 -> 256)
/// -> ReLU -> Linear(256 -> 1), Q = V + A - mean(A).
#[derive(Module, Debug)]
pub struct DqnNet {
    conv1: Conv2d,
    conv2: Conv2d,
    conv3: Conv2d,
    advantage_hidden: NoisyLinear,
    advantage_out: Linear,
    value_hidden: NoisyLinear,
    value_out: Linear,
}

impl DqnNet {
    /// A fresh network for `channels` planes of `height x width` cells.
    pub fn new(channels: usize, height: usize, width: usize, sigma0: f64, device: &Device) -> Self {
        let ([conv1, conv2, conv3], features) =
            crate::trunk::layers(channels, height, width, device);
        DqnNet {
            conv1,
            conv2,
            conv3,
            advantage_hidden: NoisyLinear::new(features, 256, sigma0, device),
            advantage_out: LinearConfig::new(256, NUM_ACTIONS).init(device),
            value_hidden: NoisyLinear::new(features, 256, sigma0, device),
            value_out: LinearConfig::new(256, 1).init(device),
        }
    }

    /// Q-values `[batch, 9]` of observations `[batch, channels, height, width]`.
    pub fn forward(
        &self,
        observations: Tensor<4>,
        noise: &DqnNoise,
        centring: Centring,
    ) -> Tensor<2> {
        let device = observations.device();
        let vector =
            |v: &[f32]| Tensor::<1>::from_data(TensorData::new(v.to_vec(), [v.len()]), &device);
        let x = crate::trunk::forward([&self.conv1, &self.conv2, &self.conv3], observations);
        let a = relu(self.advantage_hidden.forward(
            x.clone(),
            vector(&noise.advantage.0),
            vector(&noise.advantage.1),
        ));
        let a = self.advantage_out.forward(a); // [batch, 9]
        let v = relu(
            self.value_hidden
                .forward(x, vector(&noise.value.0), vector(&noise.value.1)),
        );
        let v = self.value_out.forward(v); // [batch, 1]
        let centre = match centring {
            Centring::Tensor => a.clone().mean().unsqueeze_dim::<2>(0), // [1, 1]
            Centring::PerSample => a.clone().mean_dim(1),               // [batch, 1]
        };
        v + a - centre
    }

    /// Q-values of a batch of CHW observations, on the CPU (`batch * 9`, row-major).
    pub fn q_values(
        &self,
        observations: &[f32],
        batch: usize,
        shape: [usize; 3],
        noise: &DqnNoise,
        centring: Centring,
        device: &Device,
    ) -> Result<Vec<f32>, NetsError> {
        let input = crate::observation_batch(observations, batch, shape, device)?;
        crate::to_cpu(self.forward(input, noise, centring))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_moves_q_and_the_dueling_mean_is_centred() {
        let device = Device::flex();
        let net = DqnNet::new(15, 25, 25, 0.5, &device);
        let obs: Vec<f32> = (0..2 * 15 * 625)
            .map(|i| (i % 5 == 0) as u8 as f32)
            .collect();
        let zero = DqnNoise::zero(&net);
        let mut seed = 1u64;
        let mut normal = || {
            // A small deterministic stand-in for normal draws.
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as f64 / (1u64 << 31) as f64) * 2.0 - 1.0
        };
        let noisy = DqnNoise::sample(&net, &mut normal);
        let q0 = net
            .q_values(&obs, 2, [15, 25, 25], &zero, Centring::PerSample, &device)
            .unwrap();
        let q1 = net
            .q_values(&obs, 2, [15, 25, 25], &noisy, Centring::PerSample, &device)
            .unwrap();
        assert_eq!(q0.len(), 18);
        assert!(
            q0.iter().zip(&q1).any(|(a, b)| (a - b).abs() > 1e-6),
            "noise changes Q"
        );
        // Per-sample centring: each sample's Q mean is its V; the whole-tensor centring differs
        // from it by a constant shift per sample.
        let qt = net
            .q_values(&obs, 2, [15, 25, 25], &zero, Centring::Tensor, &device)
            .unwrap();
        for b in 0..2 {
            let shift = qt[b * 9] - q0[b * 9];
            for a in 0..9 {
                assert!((qt[b * 9 + a] - q0[b * 9 + a] - shift).abs() < 1e-5);
            }
        }
        assert!(net
            .q_values(&obs, 3, [15, 25, 25], &zero, Centring::Tensor, &device)
            .is_err());
    }
}
