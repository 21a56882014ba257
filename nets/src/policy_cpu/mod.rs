//! SafeLife's policy network on the CPU without burn: the forward pass with what its backward
//! pass needs, and the backward pass from the outputs' gradients to every parameter's, in
//! layouts chosen for it (activations height-width-channel, weights ready for `gemm`). The
//! first layer reads only the nonzero cells of the (mostly empty) bit planes; the others are
//! im2col products. Parameters load from and gradients convert to burn's layouts
//! ([`PolicyParams`]), so burn's autodiff checks it and checkpoints stay burn's.

mod cells;
mod conv;
mod infer;
mod split;
#[cfg(test)]
mod tests;

use crate::cbvae::DenseParams;
use crate::gemm::{self, View};
use crate::policy_params::{ConvParams, PolicyParams};
use crate::NetsError;

pub use cells::Cells;
pub use split::SplitCache;

/// Hidden width of the dense layer.
const HIDDEN: usize = 512;

/// The network's shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// Input planes, height, width.
    pub input: [usize; 3],
    /// Output sides of the three convolutions.
    pub sides: [[usize; 2]; 3],
    /// Channels out of the three convolutions.
    pub channels: [usize; 3],
    /// Kernel sides and strides of the three convolutions.
    pub kernels: [(usize, usize); 3],
    /// Value-head outputs.
    pub values: usize,
    /// Policy outputs (actions).
    pub actions: usize,
}

impl Shape {
    fn features(&self) -> usize {
        self.channels[2] * self.sides[2][0] * self.sides[2][1]
    }

    fn positions(&self, layer: usize) -> usize {
        self.sides[layer][0] * self.sides[layer][1]
    }
}

/// The network's parameters in the fused layouts.
#[derive(Clone, Debug, PartialEq)]
pub struct FusedParams {
    /// conv1 `[c][ky][kx][o]`.
    pub w1: Vec<f32>,
    /// conv1 biases.
    pub b1: Vec<f32>,
    /// conv2 as a `[(ky, kx, c), o]` matrix.
    pub w2: Vec<f32>,
    /// conv2 biases.
    pub b2: Vec<f32>,
    /// conv3 as a `[(ky, kx, c), o]` matrix.
    pub w3: Vec<f32>,
    /// conv3 biases.
    pub b3: Vec<f32>,
    /// dense `[(y, x, c), hidden]` (rows in our feature order).
    pub wd: Vec<f32>,
    /// dense biases.
    pub bd: Vec<f32>,
    /// policy head `[hidden, actions]`.
    pub wp: Vec<f32>,
    /// policy biases.
    pub bp: Vec<f32>,
    /// value head `[hidden, values]`.
    pub wv: Vec<f32>,
    /// value biases.
    pub bv: Vec<f32>,
}

impl FusedParams {
    /// The twelve tensors in [`PolicyParams::flat`]'s order (weight then bias per layer).
    pub fn slices(&self) -> [&[f32]; 12] {
        [
            &self.w1, &self.b1, &self.w2, &self.b2, &self.w3, &self.b3, &self.wd, &self.bd,
            &self.wp, &self.bp, &self.wv, &self.bv,
        ]
    }

    /// The twelve tensors, mutable, in [`FusedParams::slices`]'s order.
    pub fn slices_mut(&mut self) -> [&mut [f32]; 12] {
        [
            &mut self.w1,
            &mut self.b1,
            &mut self.w2,
            &mut self.b2,
            &mut self.w3,
            &mut self.b3,
            &mut self.wd,
            &mut self.bd,
            &mut self.wp,
            &mut self.bp,
            &mut self.wv,
            &mut self.bv,
        ]
    }

    /// Zeros of the same shapes (fresh optimiser moments).
    pub fn zeros_like(&self) -> Self {
        let z = |v: &Vec<f32>| vec![0.0; v.len()];
        FusedParams {
            w1: z(&self.w1),
            b1: z(&self.b1),
            w2: z(&self.w2),
            b2: z(&self.b2),
            w3: z(&self.w3),
            b3: z(&self.b3),
            wd: z(&self.wd),
            bd: z(&self.bd),
            wp: z(&self.wp),
            bp: z(&self.bp),
            wv: z(&self.wv),
            bv: z(&self.bv),
        }
    }

    /// The sum of squares of every value (in f64).
    pub fn sum_of_squares(&self) -> f64 {
        // Eight running sums, so that the loop vectorises.
        let mut lanes = [0f64; 8];
        for s in self.slices() {
            for block in s.chunks(8) {
                for (l, &v) in lanes.iter_mut().zip(block) {
                    *l += (v as f64) * (v as f64);
                }
            }
        }
        lanes.iter().sum()
    }
}

/// What one forward pass keeps for the backward pass.
pub struct Cache {
    batch: usize,
    /// Per sample, the nonzero inputs.
    nonzero: Vec<Cells>,
    /// conv1's output after ReLU, `[b][i][j][o]`.
    a1: Vec<f32>,
    /// conv2's im2col rows, `[b * positions][(ky, kx, c)]`.
    col2: Vec<f32>,
    /// conv2's output after ReLU.
    a2: Vec<f32>,
    /// conv3's im2col rows.
    col3: Vec<f32>,
    /// conv3's output after ReLU: the features, `[b][(y, x, c)]`.
    a3: Vec<f32>,
    /// The dense layer's output after ReLU, `[b][hidden]`.
    hidden: Vec<f32>,
    /// Policy logits `[b][actions]`.
    pub logits: Vec<f32>,
    /// Value-head outputs `[b][values]`.
    pub head: Vec<f32>,
}

/// SafeLife's network, fused.
#[derive(Clone, Debug)]
pub struct FusedPolicy {
    shape: Shape,
    params: FusedParams,
}

fn conv_side(side: usize, kernel: usize, stride: usize) -> usize {
    (side - kernel) / stride + 1
}

/// burn's `[o][c][ky][kx]` to `[(ky, kx, c)][o]`.
fn conv_matrix(p: &ConvParams) -> Vec<f32> {
    let (o, c, k) = (p.outputs, p.inputs, p.kernel);
    let mut out = vec![0.0; o * c * k * k];
    for oi in 0..o {
        for ci in 0..c {
            for ky in 0..k {
                for kx in 0..k {
                    out[((ky * k + kx) * c + ci) * o + oi] =
                        p.weight[((oi * c + ci) * k + ky) * k + kx];
                }
            }
        }
    }
    out
}

/// `[(ky, kx, c)][o]` back to burn's `[o][c][ky][kx]`.
fn conv_from_matrix(m: &[f32], like: &ConvParams) -> Vec<f32> {
    let (o, c, k) = (like.outputs, like.inputs, like.kernel);
    let mut out = vec![0.0; o * c * k * k];
    for oi in 0..o {
        for ci in 0..c {
            for ky in 0..k {
                for kx in 0..k {
                    out[((oi * c + ci) * k + ky) * k + kx] = m[((ky * k + kx) * c + ci) * o + oi];
                }
            }
        }
    }
    out
}

/// burn's conv1 `[o][c][ky][kx]` to `[c][ky][kx][o]`, and back.
fn first_layer(p: &ConvParams) -> Vec<f32> {
    let (o, c, k) = (p.outputs, p.inputs, p.kernel);
    let mut out = vec![0.0; o * c * k * k];
    for oi in 0..o {
        for rest in 0..c * k * k {
            out[rest * o + oi] = p.weight[oi * c * k * k + rest];
        }
    }
    out
}

fn first_layer_back(m: &[f32], like: &ConvParams) -> Vec<f32> {
    let (o, c, k) = (like.outputs, like.inputs, like.kernel);
    let mut out = vec![0.0; o * c * k * k];
    for oi in 0..o {
        for rest in 0..c * k * k {
            out[oi * c * k * k + rest] = m[rest * o + oi];
        }
    }
    out
}

/// burn's dense rows are the features in channel-major order (c, y, x); ours are (y, x, c).
fn feature_row(ours: usize, channels: usize, positions: usize) -> usize {
    let (p, c) = (ours / channels, ours % channels);
    c * positions + p
}

impl FusedPolicy {
    /// The network holding `params` (burn's layouts) for `input` = [planes, height, width].
    pub fn new(params: &PolicyParams, input: [usize; 3]) -> Result<Self, NetsError> {
        let [c, h, w] = input;
        let mut sides = [[0; 2]; 3];
        let mut side = [h, w];
        for (l, conv) in params.convs.iter().enumerate() {
            if side[0] < conv.kernel || side[1] < conv.kernel {
                return Err(NetsError::Weights(format!(
                    "conv{} needs a {}x{} input, it gets {side:?}",
                    l + 1,
                    conv.kernel,
                    conv.kernel
                )));
            }
            side = [
                conv_side(side[0], conv.kernel, conv.stride),
                conv_side(side[1], conv.kernel, conv.stride),
            ];
            sides[l] = side;
        }
        let shape = Shape {
            input,
            sides,
            channels: [
                params.convs[0].outputs,
                params.convs[1].outputs,
                params.convs[2].outputs,
            ],
            kernels: [0, 1, 2].map(|l| (params.convs[l].kernel, params.convs[l].stride)),
            values: params.value.outputs,
            actions: params.policy.outputs,
        };
        let chained = params.convs[0].inputs == c
            && params.convs[1].inputs == shape.channels[0]
            && params.convs[2].inputs == shape.channels[1]
            && params.dense.inputs == shape.features()
            && params.dense.outputs == HIDDEN
            && params.policy.inputs == HIDDEN
            && params.value.inputs == HIDDEN;
        if !chained {
            return Err(NetsError::Weights(format!(
                "the layers do not chain for a {c}x{h}x{w} input"
            )));
        }
        let params = fused_layout(&shape, params);
        Ok(FusedPolicy { shape, params })
    }

    /// The shapes.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The parameters in the fused layouts.
    pub fn params(&self) -> &FusedParams {
        &self.params
    }

    /// The parameters in the fused layouts (for the optimiser).
    pub fn params_mut(&mut self) -> &mut FusedParams {
        &mut self.params
    }

    /// Parameters (or optimiser moments) in burn's layouts, converted to the fused ones; the
    /// shapes must be this network's.
    pub fn from_burn_layout(&self, p: &PolicyParams) -> Result<FusedParams, NetsError> {
        let theirs = [
            &p.convs[0].weight,
            &p.convs[0].bias,
            &p.convs[1].weight,
            &p.convs[1].bias,
            &p.convs[2].weight,
            &p.convs[2].bias,
            &p.dense.weight,
            &p.dense.bias,
            &p.policy.weight,
            &p.policy.bias,
            &p.value.weight,
            &p.value.bias,
        ];
        let fits = theirs
            .iter()
            .zip(self.params.slices())
            .all(|(a, b)| a.len() == b.len());
        if !fits {
            return Err(NetsError::Weights(
                "the parameters do not have this network's shapes".to_string(),
            ));
        }
        Ok(fused_layout(&self.shape, p))
    }

    /// The parameters in burn's layouts (`like` gives the shapes: the network they came from).
    pub fn to_burn(&self, like: &PolicyParams) -> PolicyParams {
        self.to_burn_layout(&self.params, like)
    }

    /// Parameters (or gradients) in the fused layouts, converted to burn's.
    pub fn to_burn_layout(&self, p: &FusedParams, like: &PolicyParams) -> PolicyParams {
        let (channels, positions) = (self.shape.channels[2], self.shape.positions(2));
        let mut wd = vec![0.0; p.wd.len()];
        for ours in 0..self.shape.features() {
            let theirs = feature_row(ours, channels, positions);
            wd[theirs * HIDDEN..(theirs + 1) * HIDDEN]
                .copy_from_slice(&p.wd[ours * HIDDEN..(ours + 1) * HIDDEN]);
        }
        let conv = |l: usize, weight: Vec<f32>, bias: &[f32]| ConvParams {
            weight,
            bias: bias.to_vec(),
            ..like.convs[l].clone()
        };
        let dense = |like: &DenseParams, weight: Vec<f32>, bias: &[f32]| DenseParams {
            weight,
            bias: bias.to_vec(),
            ..like.clone()
        };
        PolicyParams {
            convs: [
                conv(0, first_layer_back(&p.w1, &like.convs[0]), &p.b1),
                conv(1, conv_from_matrix(&p.w2, &like.convs[1]), &p.b2),
                conv(2, conv_from_matrix(&p.w3, &like.convs[2]), &p.b3),
            ],
            dense: dense(&like.dense, wd, &p.bd),
            policy: dense(&like.policy, p.wp.clone(), &p.bp),
            value: dense(&like.value, p.wv.clone(), &p.bv),
        }
    }

    /// The forward pass over `batch` CHW observations (0/1 planes; any value works).
    pub fn forward(&self, observations: &[f32], batch: usize) -> Result<Cache, NetsError> {
        let cells = self.cells(observations, batch)?;
        self.forward_cells(&cells.iter().collect::<Vec<_>>())
    }

    /// The forward pass over observations given by their nonzero cells.
    pub fn forward_cells(&self, samples: &[&Cells]) -> Result<Cache, NetsError> {
        self.check_cells(samples)?;
        let s = &self.shape;
        let p = &self.params;
        let batch = samples.len();
        let nonzero: Vec<Cells> = samples.iter().map(|&c| c.clone()).collect();
        let [ch1, ch2, ch3] = s.channels;
        let mut a1 = vec![0.0; batch * s.positions(0) * ch1];
        conv::sparse_forward(
            &nonzero,
            s.kernels[0],
            s.sides[0],
            ch1,
            &p.w1,
            &p.b1,
            &mut a1,
        );
        relu(&mut a1);
        let (col2, a2) = conv::im2col_forward(
            &a1,
            batch,
            s.sides[0],
            ch1,
            s.kernels[1],
            s.sides[1],
            ch2,
            &p.w2,
            &p.b2,
        );
        let (col3, a3) = conv::im2col_forward(
            &a2,
            batch,
            s.sides[1],
            ch2,
            s.kernels[2],
            s.sides[2],
            ch3,
            &p.w3,
            &p.b3,
        );
        let mut hidden = vec![0.0; batch * HIDDEN];
        gemm::affine(
            &a3,
            batch,
            &p.wd,
            &p.bd,
            [s.features(), HIDDEN],
            &mut hidden,
        );
        relu(&mut hidden);
        let mut logits = vec![0.0; batch * s.actions];
        gemm::affine(
            &hidden,
            batch,
            &p.wp,
            &p.bp,
            [HIDDEN, s.actions],
            &mut logits,
        );
        let mut head = vec![0.0; batch * s.values];
        gemm::affine(&hidden, batch, &p.wv, &p.bv, [HIDDEN, s.values], &mut head);
        Ok(Cache {
            batch,
            nonzero,
            a1,
            col2,
            a2,
            col3,
            a3,
            hidden,
            logits,
            head,
        })
    }

    /// Every parameter's gradient (fused layouts) given the loss's gradients with respect to
    /// the logits and the value-head outputs of `cache`'s forward pass.
    pub fn backward(&self, cache: &Cache, d_logits: &[f32], d_head: &[f32]) -> FusedParams {
        let s = &self.shape;
        let p = &self.params;
        let b = cache.batch;
        let [ch1, ch2, ch3] = s.channels;
        assert_eq!(d_logits.len(), b * s.actions, "logit gradients");
        assert_eq!(d_head.len(), b * s.values, "value-head gradients");
        let (wp, bp) = dense_grads(&cache.hidden, d_logits, b, [HIDDEN, s.actions]);
        let (wv, bv) = dense_grads(&cache.hidden, d_head, b, [HIDDEN, s.values]);
        // Through the heads into the hidden layer, then its ReLU.
        let mut d_hidden = vec![0.0; b * HIDDEN];
        let shape = [b, HIDDEN, s.actions];
        gemm::matmul(
            &mut d_hidden,
            HIDDEN,
            false,
            shape,
            View::rows(d_logits, s.actions),
            View::transposed(&p.wp, s.actions),
        );
        let shape = [b, HIDDEN, s.values];
        gemm::matmul(
            &mut d_hidden,
            HIDDEN,
            true,
            shape,
            View::rows(d_head, s.values),
            View::transposed(&p.wv, s.values),
        );
        relu_backward(&mut d_hidden, &cache.hidden);
        let features = s.features();
        let (wd, bd) = dense_grads(&cache.a3, &d_hidden, b, [features, HIDDEN]);
        let mut d_a3 = vec![0.0; b * features];
        gemm::matmul(
            &mut d_a3,
            features,
            false,
            [b, features, HIDDEN],
            View::rows(&d_hidden, HIDDEN),
            View::transposed(&p.wd, HIDDEN),
        );
        relu_backward(&mut d_a3, &cache.a3);
        let (w3, b3, d_a2) = conv::im2col_backward(
            &d_a3,
            &cache.col3,
            b,
            s.sides[1],
            ch2,
            s.kernels[2],
            s.sides[2],
            ch3,
            &p.w3,
        );
        let mut d_a2 = d_a2;
        relu_backward(&mut d_a2, &cache.a2);
        let (w2, b2, d_a1) = conv::im2col_backward(
            &d_a2,
            &cache.col2,
            b,
            s.sides[0],
            ch1,
            s.kernels[1],
            s.sides[1],
            ch2,
            &p.w2,
        );
        let mut d_a1 = d_a1;
        relu_backward(&mut d_a1, &cache.a1);
        let (w1, b1) = conv::sparse_backward(
            &cache.nonzero,
            s.input[0],
            s.kernels[0],
            s.sides[0],
            ch1,
            &d_a1,
        );
        FusedParams {
            w1,
            b1,
            w2,
            b2,
            w3,
            b3,
            wd,
            bd,
            wp,
            bp,
            wv,
            bv,
        }
    }
}

/// burn's layouts to the fused ones.
fn fused_layout(shape: &Shape, params: &PolicyParams) -> FusedParams {
    let (channels, positions) = (shape.channels[2], shape.positions(2));
    let mut wd = vec![0.0; params.dense.weight.len()];
    for ours in 0..shape.features() {
        let theirs = feature_row(ours, channels, positions);
        wd[ours * HIDDEN..(ours + 1) * HIDDEN]
            .copy_from_slice(&params.dense.weight[theirs * HIDDEN..(theirs + 1) * HIDDEN]);
    }
    FusedParams {
        w1: first_layer(&params.convs[0]),
        b1: params.convs[0].bias.clone(),
        w2: conv_matrix(&params.convs[1]),
        b2: params.convs[1].bias.clone(),
        w3: conv_matrix(&params.convs[2]),
        b3: params.convs[2].bias.clone(),
        wd,
        bd: params.dense.bias.clone(),
        wp: params.policy.weight.clone(),
        bp: params.policy.bias.clone(),
        wv: params.value.weight.clone(),
        bv: params.value.bias.clone(),
    }
}

fn relu(x: &mut [f32]) {
    for v in x {
        *v = v.max(0.0);
    }
}

/// `d *= (y > 0)` for a ReLU's output `y`.
fn relu_backward(d: &mut [f32], y: &[f32]) {
    // A select rather than a branch, so that the loop vectorises.
    for (d, &y) in d.iter_mut().zip(y) {
        *d = if y > 0.0 { *d } else { 0.0 };
    }
}

/// A dense layer's weight and bias gradients: `x^T d` and the column sums of `d`.
fn dense_grads(
    x: &[f32],
    d: &[f32],
    batch: usize,
    [inputs, outputs]: [usize; 2],
) -> (Vec<f32>, Vec<f32>) {
    let mut w = vec![0.0; inputs * outputs];
    gemm::matmul(
        &mut w,
        outputs,
        false,
        [inputs, outputs, batch],
        View::transposed(x, inputs),
        View::rows(d, outputs),
    );
    let mut bias = vec![0.0; outputs];
    for row in d.chunks_exact(outputs) {
        for (b, v) in bias.iter_mut().zip(row) {
            *b += v;
        }
    }
    (w, bias)
}
