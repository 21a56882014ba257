//! SafeLife's policy and value network (`training/models.py::SafeLifePolicyNetwork`).

use burn::module::Module;
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::{log_softmax, relu};
use burn::tensor::{Device, Tensor};

use crate::NetsError;

/// SafeLife's actions: no-op, four moves, four toggles.
pub const NUM_ACTIONS: usize = 9;

/// Conv 32@5x5/2 -> conv 64@3x3/2 -> conv 64@3x3/1 -> dense 512 -> policy logits (9) and value.
///
/// Every layer keeps burn's default initialisation, which is PyTorch's (weights and biases
/// uniform in +-1/sqrt(fan_in)), so the network starts as SafeLife's does.
#[derive(Module, Debug)]
pub struct PolicyNet {
    conv1: Conv2d,
    conv2: Conv2d,
    conv3: Conv2d,
    dense: Linear,
    policy: Linear,
    value: Linear,
}

/// What inference returns, on the CPU.
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyOutput {
    /// log pi(a | s), `batch * NUM_ACTIONS`, row-major.
    pub log_probs: Vec<f32>,
    /// V(s), `batch`: the value head, or the mean of its outputs when it has several.
    pub values: Vec<f32>,
    /// The value head's outputs, `batch * value_outputs`, row-major (AUP's Q(s, .) when the
    /// head has one output per action).
    pub head: Vec<f32>,
}

impl PolicyNet {
    /// A freshly initialised network for `channels` planes of `height x width` cells (SafeLife
    /// trains on 15 x 25 x 25), with one value output.
    pub fn new(channels: usize, height: usize, width: usize, device: &Device) -> Self {
        Self::with_value_outputs(channels, height, width, 1, device)
    }

    /// As [`PolicyNet::new`] with `value_outputs` outputs in the value head: AUP's auxiliary
    /// network has one per action (`NUM_ACTIONS`).
    pub fn with_value_outputs(
        channels: usize,
        height: usize,
        width: usize,
        value_outputs: usize,
        device: &Device,
    ) -> Self {
        assert!(
            height >= 15 && width >= 15,
            "the network needs a view of at least 15x15"
        );
        let ([conv1, conv2, conv3], features) =
            crate::trunk::layers(channels, height, width, device);
        PolicyNet {
            conv1,
            conv2,
            conv3,
            dense: LinearConfig::new(features, 512).init(device),
            policy: LinearConfig::new(512, NUM_ACTIONS).init(device),
            value: LinearConfig::new(512, value_outputs).init(device),
        }
    }

    /// The layers, for [`crate::policy_params`]: the convolutions, then dense, policy, value.
    pub(crate) fn layers(&self) -> ([&Conv2d; 3], [&Linear; 3]) {
        (
            [&self.conv1, &self.conv2, &self.conv3],
            [&self.dense, &self.policy, &self.value],
        )
    }

    /// A network of these layers (shapes checked by the caller).
    pub(crate) fn from_layers(
        [conv1, conv2, conv3]: [Conv2d; 3],
        [dense, policy, value]: [Linear; 3],
    ) -> Self {
        PolicyNet {
            conv1,
            conv2,
            conv3,
            dense,
            policy,
            value,
        }
    }

    /// A copy without autodiff, for inference next to training.
    pub fn for_inference(&self) -> Self {
        self.valid()
    }

    /// Outputs of the value head (1, or `NUM_ACTIONS` for AUP's auxiliary network).
    pub fn value_outputs(&self) -> usize {
        self.value.weight.dims()[1]
    }

    /// Policy logits and values; a head with several outputs gives their mean as the value
    /// (the release's auxiliary "Q" head).
    ///
    /// # Shapes
    /// - `observations`: `[batch, channels, height, width]`, 0/1 floats
    /// - returns `([batch, 9], [batch])`
    pub fn forward(&self, observations: Tensor<4>) -> (Tensor<2>, Tensor<1>) {
        let (logits, head) = self.forward_head(observations);
        let values = if self.value_outputs() == 1 {
            head.squeeze_dim::<1>(1)
        } else {
            head.mean_dim(1).squeeze_dim::<1>(1)
        };
        (logits, values)
    }

    /// Policy logits and the value head's raw outputs.
    ///
    /// # Shapes
    /// - `observations`: `[batch, channels, height, width]`, 0/1 floats
    /// - returns `([batch, 9], [batch, value_outputs])`
    pub fn forward_head(&self, observations: Tensor<4>) -> (Tensor<2>, Tensor<2>) {
        let x = crate::trunk::forward([&self.conv1, &self.conv2, &self.conv3], observations);
        let x = relu(self.dense.forward(x)); // [batch, 512]
        let logits = self.policy.forward(x.clone()); // [batch, 9]
        let head = self.value.forward(x); // [batch, value_outputs]
        (logits, head)
    }

    /// Log-probabilities and values of a batch given as CHW floats, returned to the CPU.
    pub fn infer(
        &self,
        observations: &[f32],
        batch: usize,
        shape: [usize; 3],
        device: &Device,
    ) -> Result<PolicyOutput, NetsError> {
        let input = crate::observation_batch(observations, batch, shape, device)?;
        let (logits, head) = self.forward_head(input);
        let log_probs = log_softmax(logits, 1);
        let log_probs = crate::to_cpu(log_probs)?;
        let head = crate::to_cpu(head)?;
        let k = self.value_outputs();
        let values = head
            .chunks_exact(k)
            .map(|row| row.iter().sum::<f32>() / k as f32)
            .collect();
        Ok(PolicyOutput {
            log_probs,
            values,
            head,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_follow_safelife() {
        let device = Device::flex();
        let net = PolicyNet::new(15, 25, 25, &device);
        assert_eq!(net.num_params(), 368_010);
        let obs = vec![0.0f32; 3 * 15 * 25 * 25];
        let out = net.infer(&obs, 3, [15, 25, 25], &device).unwrap();
        assert_eq!(out.log_probs.len(), 27);
        assert_eq!(out.values.len(), 3);
        let total: f32 = out.log_probs[..9].iter().map(|l| l.exp()).sum();
        assert!((total - 1.0).abs() < 1e-5);
        assert!(net.infer(&obs, 2, [15, 25, 25], &device).is_err());
    }

    #[test]
    fn a_q_head_reports_its_outputs_and_their_mean() {
        let device = Device::flex();
        let net = PolicyNet::with_value_outputs(15, 25, 25, NUM_ACTIONS, &device);
        assert_eq!(net.value_outputs(), 9);
        let obs: Vec<f32> = (0..2 * 15 * 25 * 25)
            .map(|i| (i % 3 == 0) as u8 as f32)
            .collect();
        let out = net.infer(&obs, 2, [15, 25, 25], &device).unwrap();
        assert_eq!(out.head.len(), 18);
        for b in 0..2 {
            let mean = out.head[b * 9..(b + 1) * 9].iter().sum::<f32>() / 9.0;
            assert!((out.values[b] - mean).abs() < 1e-6);
        }
    }
}
