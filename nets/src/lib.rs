//! The burn networks that actors and the learner share, the device they run on, and their
//! weights as bytes.
//!
//! # Layout
//! - [`cbvae`]: the continuous-Bernoulli VAE of AUP's auxiliary reward; [`cbvae_cpu`]: its
//!   encoder's forward pass on the CPU without burn (what actors run per state).
//! - [`gemm`]: bounds-checked strided matrix products on the `gemm` crate, one or two cores.
//! - [`device`]: names (`flex`, `libtorch`, ...) to burn devices, with errors for devices not
//!   compiled in.
//! - [`dqn`]: the DQN baseline's dueling network with noisy layers.
//! - [`policy`]: SafeLife's policy and value network; [`policy_params`]: its parameters as
//!   CPU arrays in burn's layouts; [`policy_cpu`]: its forward and backward passes on the CPU
//!   without burn (a sparse first layer over the bit planes, `gemm` for the rest).
//! - [`weights`]: a network to and from burnpack bytes (what travels and what is checkpointed).

pub mod cbvae;
pub mod cbvae_cpu;
pub mod cbvae_stream;
pub mod device;
pub mod dqn;
pub mod gemm;
pub mod interval;
pub mod policy;
pub mod policy_cpu;
pub mod policy_params;
mod trunk;
pub mod weights;

pub use burn::tensor::Device;
pub use cbvae::CbVae;
pub use device::{DeviceChoice, NetsError};
pub use dqn::{Centring, DqnNet, DqnNoise};
pub use policy::{PolicyNet, PolicyOutput, NUM_ACTIONS};

/// A batch of CHW observations as a `[batch, c, h, w]` tensor, after checking its length.
pub fn observation_batch(
    observations: &[f32],
    batch: usize,
    shape: [usize; 3],
    device: &Device,
) -> Result<burn::tensor::Tensor<4>, NetsError> {
    let expected = batch * shape.iter().product::<usize>();
    if observations.len() != expected {
        return Err(NetsError::Shape {
            what: "observation batch",
            found: observations.len(),
            expected,
        });
    }
    Ok(burn::tensor::Tensor::from_data(
        burn::tensor::TensorData::new(observations.to_vec(), [batch, shape[0], shape[1], shape[2]]),
        device,
    ))
}

/// ||got - want|| / ||want|| in f64 (0 when both are zero): how the fused CPU paths are
/// checked against burn's.
pub fn relative_error(got: &[f32], want: &[f32]) -> f64 {
    assert_eq!(
        got.len(),
        want.len(),
        "comparing arrays of different lengths"
    );
    let diff: f64 = got
        .iter()
        .zip(want)
        .map(|(&g, &w)| (g as f64 - w as f64).powi(2))
        .sum();
    let norm: f64 = want.iter().map(|&w| (w as f64).powi(2)).sum();
    (diff / norm.max(1e-300)).sqrt()
}

/// A tensor's values on the CPU.
pub(crate) fn to_cpu<const D: usize>(
    tensor: burn::tensor::Tensor<D>,
) -> Result<Vec<f32>, NetsError> {
    tensor
        .into_data()
        .try_to_vec::<f32>()
        .map_err(|e| NetsError::Weights(format!("{e:?}")))
}
