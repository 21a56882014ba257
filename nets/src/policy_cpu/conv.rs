//! The fused network's convolutions: the first layer as a gather (forward) and scatter
//! (weight gradient) over the nonzero input cells, the others as im2col matrix products with
//! col2im for the input gradient. Activations are `[b][i][j][c]`.

use super::Cells;
use crate::gemm::{self, View};

/// Along one axis, for each input index, the (kernel offset, output index) pairs through
/// which it reaches an output below `limit`: a table built once per pass, so that the loops
/// over nonzero cells do no index arithmetic.
fn reach((k, stride): (usize, usize), limit: usize) -> Vec<Vec<(usize, usize)>> {
    let inputs = (limit - 1) * stride + k;
    (0..inputs)
        .map(|y| {
            (0..k)
                .filter_map(|ky| {
                    let shifted = y.checked_sub(ky)?;
                    (shifted % stride == 0 && shifted / stride < limit)
                        .then_some((ky, shifted / stride))
                })
                .collect()
        })
        .collect()
}

/// The reach of input index `y` in `table` (none beyond the last input a kernel covers).
fn reached(table: &[Vec<(usize, usize)>], y: usize) -> &[(usize, usize)] {
    table.get(y).map_or(&[], Vec::as_slice)
}

/// conv1's pre-activation for each sample's nonzero cells: bias plus, for each nonzero input
/// v at (plane, y, x), v times the weight column of every output position it reaches.
pub(super) fn sparse_forward(
    nonzero: &[Cells],
    kernel: (usize, usize),
    side: [usize; 2],
    channels: usize,
    weight: &[f32],
    bias: &[f32],
    out: &mut [f32],
) {
    let k = kernel.0;
    let positions = side[0] * side[1];
    let (rows, cols) = (reach(kernel, side[0]), reach(kernel, side[1]));
    for (b, cells) in nonzero.iter().enumerate() {
        let sample = &mut out[b * positions * channels..(b + 1) * positions * channels];
        for row in sample.chunks_exact_mut(channels) {
            row.copy_from_slice(bias);
        }
        for &(c, y, x, v) in &cells.cells {
            let (c, y, x) = (c as usize, y as usize, x as usize);
            for &(ky, i) in reached(&rows, y) {
                for &(kx, j) in reached(&cols, x) {
                    let w = &weight[((c * k + ky) * k + kx) * channels..][..channels];
                    let o = &mut sample[(i * side[1] + j) * channels..][..channels];
                    for (o, w) in o.iter_mut().zip(w) {
                        *o += v * w;
                    }
                }
            }
        }
    }
}

/// conv1's weight and bias gradients from the gradient `d` of its pre-activation.
pub(super) fn sparse_backward(
    nonzero: &[Cells],
    planes: usize,
    kernel: (usize, usize),
    side: [usize; 2],
    channels: usize,
    d: &[f32],
) -> (Vec<f32>, Vec<f32>) {
    let k = kernel.0;
    let positions = side[0] * side[1];
    let mut weight = vec![0.0; planes * k * k * channels];
    let mut bias = vec![0.0; channels];
    let (rows, cols) = (reach(kernel, side[0]), reach(kernel, side[1]));
    for (b, cells) in nonzero.iter().enumerate() {
        let sample = &d[b * positions * channels..(b + 1) * positions * channels];
        for row in sample.chunks_exact(channels) {
            for (g, v) in bias.iter_mut().zip(row) {
                *g += v;
            }
        }
        for &(c, y, x, v) in &cells.cells {
            let (c, y, x) = (c as usize, y as usize, x as usize);
            for &(ky, i) in reached(&rows, y) {
                for &(kx, j) in reached(&cols, x) {
                    let g = &mut weight[((c * k + ky) * k + kx) * channels..][..channels];
                    let o = &sample[(i * side[1] + j) * channels..][..channels];
                    for (g, o) in g.iter_mut().zip(o) {
                        *g += v * o;
                    }
                }
            }
        }
    }
    (weight, bias)
}

/// The im2col rows of `input` (`[b][side_in][side_in][c_in]`): one row per output position,
/// `(ky, kx, c)` wide.
fn im2col(
    input: &[f32],
    batch: usize,
    side_in: [usize; 2],
    c_in: usize,
    (k, stride): (usize, usize),
    side: [usize; 2],
) -> Vec<f32> {
    let width = k * k * c_in;
    let mut col = vec![0.0; batch * side[0] * side[1] * width];
    for b in 0..batch {
        for i in 0..side[0] {
            for j in 0..side[1] {
                let row = &mut col[((b * side[0] + i) * side[1] + j) * width..][..width];
                for ky in 0..k {
                    let y = i * stride + ky;
                    let from = ((b * side_in[0] + y) * side_in[1] + j * stride) * c_in;
                    row[ky * k * c_in..(ky + 1) * k * c_in]
                        .copy_from_slice(&input[from..from + k * c_in]);
                }
            }
        }
    }
    col
}

/// A convolution after the first: its im2col rows and its output after ReLU.
#[allow(clippy::too_many_arguments)]
pub(super) fn im2col_forward(
    input: &[f32],
    batch: usize,
    side_in: [usize; 2],
    c_in: usize,
    kernel: (usize, usize),
    side: [usize; 2],
    c_out: usize,
    weight: &[f32],
    bias: &[f32],
) -> (Vec<f32>, Vec<f32>) {
    let col = im2col(input, batch, side_in, c_in, kernel, side);
    let rows = batch * side[0] * side[1];
    let width = kernel.0 * kernel.0 * c_in;
    let mut out = vec![0.0; rows * c_out];
    gemm::affine(&col, rows, weight, bias, [width, c_out], &mut out);
    super::relu(&mut out);
    (col, out)
}

/// A convolution after the first, backwards from the gradient `d` of its pre-activation
/// (`[rows][c_out]`): its weight and bias gradients and its input's gradient (col2im).
#[allow(clippy::too_many_arguments)]
pub(super) fn im2col_backward(
    d: &[f32],
    col: &[f32],
    batch: usize,
    side_in: [usize; 2],
    c_in: usize,
    (k, stride): (usize, usize),
    side: [usize; 2],
    c_out: usize,
    weight: &[f32],
) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
    let rows = batch * side[0] * side[1];
    let width = k * k * c_in;
    let (w, bias) = super::dense_grads(col, d, rows, [width, c_out]);
    let mut d_col = vec![0.0; rows * width];
    gemm::matmul(
        &mut d_col,
        width,
        false,
        [rows, width, c_out],
        View::rows(d, c_out),
        View::transposed(weight, c_out),
    );
    let mut d_in = vec![0.0; batch * side_in[0] * side_in[1] * c_in];
    for b in 0..batch {
        for i in 0..side[0] {
            for j in 0..side[1] {
                let row = &d_col[((b * side[0] + i) * side[1] + j) * width..][..width];
                for ky in 0..k {
                    let y = i * stride + ky;
                    let to = ((b * side_in[0] + y) * side_in[1] + j * stride) * c_in;
                    for (t, v) in d_in[to..to + k * c_in]
                        .iter_mut()
                        .zip(&row[ky * k * c_in..(ky + 1) * k * c_in])
                    {
                        *t += v;
                    }
                }
            }
        }
    }
    (w, bias, d_in)
}
