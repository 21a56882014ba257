//! SafeLife's policy network as plain CPU arrays in burn's layouts, to and from a
//! [`PolicyNet`], and its gradients after a burn backward pass: what the fused CPU network is
//! loaded from and checked against, so that checkpoints stay burn's.

use burn::module::Param;
use burn::nn::conv::Conv2d;
use burn::nn::Linear;
use burn::tensor::{Device, Tensor, TensorData};

use crate::cbvae::DenseParams;
use crate::{NetsError, PolicyNet};

/// One convolution's parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvParams {
    /// Output channels.
    pub outputs: usize,
    /// Input channels.
    pub inputs: usize,
    /// Kernel side (square kernels).
    pub kernel: usize,
    /// Stride (the same both ways).
    pub stride: usize,
    /// `outputs * inputs * kernel * kernel` weights, `[o, c, ky, kx]` row-major (burn's).
    pub weight: Vec<f32>,
    /// `outputs` biases.
    pub bias: Vec<f32>,
}

/// Every parameter of a [`PolicyNet`], in burn's layouts (dense weights `[inputs, outputs]`).
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyParams {
    /// The three trunk convolutions.
    pub convs: [ConvParams; 3],
    /// The 576 -> 512 layer (its inputs in burn's flattening order, channel-major).
    pub dense: DenseParams,
    /// The 512 -> 9 policy head.
    pub policy: DenseParams,
    /// The 512 -> value-outputs head.
    pub value: DenseParams,
}

impl PolicyParams {
    /// Every parameter value, in a fixed order (convolutions, dense, policy, value; weight
    /// then bias): for norms and comparisons.
    pub fn flat(&self) -> Vec<f32> {
        let mut out = Vec::new();
        for c in &self.convs {
            out.extend_from_slice(&c.weight);
            out.extend_from_slice(&c.bias);
        }
        for d in [&self.dense, &self.policy, &self.value] {
            out.extend_from_slice(&d.weight);
            out.extend_from_slice(&d.bias);
        }
        out
    }
}

fn conv_params(
    name: &str,
    conv: &Conv2d,
    tensor: Option<Vec<f32>>,
) -> Result<ConvParams, NetsError> {
    let [outputs, inputs, kh, kw] = conv.weight.dims();
    if kh != kw || conv.stride[0] != conv.stride[1] {
        return Err(NetsError::Weights(format!("{name} is not square")));
    }
    let weight = match tensor {
        Some(w) => w,
        None => crate::to_cpu(conv.weight.val())?,
    };
    let bias = match &conv.bias {
        Some(b) => crate::to_cpu(b.val())?,
        None => return Err(NetsError::Weights(format!("{name} has no bias"))),
    };
    Ok(ConvParams {
        outputs,
        inputs,
        kernel: kh,
        stride: conv.stride[0],
        weight,
        bias,
    })
}

fn dense_params(name: &str, linear: &Linear) -> Result<DenseParams, NetsError> {
    let [inputs, outputs] = linear.weight.dims();
    let bias = match &linear.bias {
        Some(b) => crate::to_cpu(b.val())?,
        None => return Err(NetsError::Weights(format!("{name} has no bias"))),
    };
    Ok(DenseParams {
        inputs,
        outputs,
        weight: crate::to_cpu(linear.weight.val())?,
        bias,
    })
}

fn conv_from(
    name: &str,
    params: &ConvParams,
    like: &Conv2d,
    device: &Device,
) -> Result<Conv2d, NetsError> {
    let dims = like.weight.dims();
    let expected = dims.iter().product::<usize>();
    if params.weight.len() != expected || params.bias.len() != dims[0] {
        return Err(NetsError::Weights(format!(
            "{name} is {dims:?}, the parameters hold {} weights and {} biases",
            params.weight.len(),
            params.bias.len()
        )));
    }
    let mut conv = like.clone();
    conv.weight = keep_id(
        Param::from_data(TensorData::new(params.weight.clone(), dims), device),
        &like.weight,
    );
    conv.bias = Some(Param::from_data(
        TensorData::new(params.bias.clone(), [dims[0]]),
        device,
    ));
    if let (Some(bias), Some(old)) = (conv.bias.as_mut(), like.bias.as_ref()) {
        bias.id = old.id;
    }
    Ok(conv)
}

fn linear_from(
    name: &str,
    params: &DenseParams,
    like: &Linear,
    device: &Device,
) -> Result<Linear, NetsError> {
    let dims = like.weight.dims();
    if params.weight.len() != dims[0] * dims[1] || params.bias.len() != dims[1] {
        return Err(NetsError::Weights(format!(
            "{name} is {dims:?}, the parameters hold {} weights and {} biases",
            params.weight.len(),
            params.bias.len()
        )));
    }
    let mut bias = Param::from_data(TensorData::new(params.bias.clone(), [dims[1]]), device);
    if let Some(old) = &like.bias {
        bias.id = old.id;
    }
    Ok(Linear {
        weight: keep_id(
            Param::from_data(TensorData::new(params.weight.clone(), dims), device),
            &like.weight,
        ),
        bias: Some(bias),
    })
}

/// `param` under `like`'s id: optimiser state is keyed by parameter id, so a network rebuilt
/// from new values stays the same network to Adam and to checkpoints.
fn keep_id<const D: usize>(
    mut param: Param<Tensor<D>>,
    like: &Param<Tensor<D>>,
) -> Param<Tensor<D>> {
    param.id = like.id;
    param
}

impl PolicyNet {
    /// Every parameter on the CPU.
    pub fn params(&self) -> Result<PolicyParams, NetsError> {
        let (convs, [dense, policy, value]) = self.layers();
        Ok(PolicyParams {
            convs: [
                conv_params("conv1", convs[0], None)?,
                conv_params("conv2", convs[1], None)?,
                conv_params("conv3", convs[2], None)?,
            ],
            dense: dense_params("dense", dense)?,
            policy: dense_params("policy", policy)?,
            value: dense_params("value", value)?,
        })
    }

    /// Every parameter's id, in [`PolicyParams::flat`]'s order (what optimiser state is keyed
    /// by).
    pub fn param_ids(&self) -> [u64; 12] {
        let (convs, linears) = self.layers();
        let bias_id = |b: &Option<Param<Tensor<1>>>| b.as_ref().map_or(0, |b| b.id.val());
        let mut ids = [0u64; 12];
        for (l, conv) in convs.iter().enumerate() {
            ids[2 * l] = conv.weight.id.val();
            ids[2 * l + 1] = bias_id(&conv.bias);
        }
        for (l, linear) in linears.iter().enumerate() {
            ids[6 + 2 * l] = linear.weight.id.val();
            ids[7 + 2 * l] = bias_id(&linear.bias);
        }
        ids
    }

    /// A network of this one's shape and parameter ids holding `params`, on `device`.
    pub fn with_params(
        &self,
        params: &PolicyParams,
        device: &Device,
    ) -> Result<PolicyNet, NetsError> {
        let (convs, [dense, policy, value]) = self.layers();
        Ok(PolicyNet::from_layers(
            [
                conv_from("conv1", &params.convs[0], convs[0], device)?,
                conv_from("conv2", &params.convs[1], convs[1], device)?,
                conv_from("conv3", &params.convs[2], convs[2], device)?,
            ],
            [
                linear_from("dense", &params.dense, dense, device)?,
                linear_from("policy", &params.policy, policy, device)?,
                linear_from("value", &params.value, value, device)?,
            ],
        ))
    }

    /// Every parameter's gradient in `grads`, from a backward pass through this network (on
    /// an autodiff device), in the layouts of [`PolicyNet::params`].
    pub fn gradient_params(
        &self,
        grads: &burn::tensor::Gradients,
    ) -> Result<PolicyParams, NetsError> {
        let missing = |name: &str| NetsError::Weights(format!("{name} has no gradient"));
        let (convs, linears) = self.layers();
        let conv = |name: &str, c: &Conv2d| -> Result<ConvParams, NetsError> {
            let weight = c.weight.val().grad(grads).ok_or_else(|| missing(name))?;
            let bias = c
                .bias
                .as_ref()
                .and_then(|b| b.val().grad(grads))
                .ok_or_else(|| missing(name))?;
            let mut p = conv_params(name, c, Some(crate::to_cpu(weight)?))?;
            p.bias = crate::to_cpu(bias)?;
            Ok(p)
        };
        let dense = |name: &str, l: &Linear| -> Result<DenseParams, NetsError> {
            let [inputs, outputs] = l.weight.dims();
            let weight = l.weight.val().grad(grads).ok_or_else(|| missing(name))?;
            let bias = l
                .bias
                .as_ref()
                .and_then(|b| b.val().grad(grads))
                .ok_or_else(|| missing(name))?;
            Ok(DenseParams {
                inputs,
                outputs,
                weight: crate::to_cpu(weight)?,
                bias: crate::to_cpu(bias)?,
            })
        };
        Ok(PolicyParams {
            convs: [
                conv("conv1", convs[0])?,
                conv("conv2", convs[1])?,
                conv("conv3", convs[2])?,
            ],
            dense: dense("dense", linears[0])?,
            policy: dense("policy", linears[1])?,
            value: dense("value", linears[2])?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::module::Module;

    #[test]
    fn parameters_round_trip_through_a_network() {
        let device = Device::flex();
        let net = PolicyNet::with_value_outputs(15, 25, 25, 9, &device);
        let params = net.params().unwrap();
        assert_eq!(params.flat().len(), net.num_params());
        assert_eq!(
            (
                params.convs[0].outputs,
                params.convs[0].inputs,
                params.convs[0].kernel
            ),
            (32, 15, 5)
        );
        assert_eq!((params.dense.inputs, params.value.outputs), (576, 9));
        let mut changed = params.clone();
        changed.convs[1].bias[3] = 0.25;
        changed.value.weight[7] = -0.5;
        let back = net
            .with_params(&changed, &device)
            .unwrap()
            .params()
            .unwrap();
        assert_eq!(back, changed);
        let mut short = params;
        short.dense.bias.pop();
        assert!(net.with_params(&short, &device).is_err());
    }
}
