//! SafeLife's conv trunk (conv 32@5x5/2, 64@3x3/2, 64@3x3/1, ReLU after each), shared by the
//! policy and DQN networks; each keeps the layers as its own fields so that their weights keep
//! the names `conv1`..`conv3` in checkpoints.

use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Tensor};

/// The side of a valid (unpadded) convolution's output.
fn conv_out(size: usize, kernel: usize, stride: usize) -> usize {
    (size - kernel) / stride + 1
}

/// Freshly initialised trunk layers for `channels` planes, in SafeLife's order, and the length
/// of the flattened features they give for a `height x width` view.
pub(crate) fn layers(
    channels: usize,
    height: usize,
    width: usize,
    device: &Device,
) -> ([Conv2d; 3], usize) {
    let side = |s: usize| conv_out(conv_out(conv_out(s, 5, 2), 3, 2), 3, 1);
    let convs = [
        Conv2dConfig::new([channels, 32], [5, 5])
            .with_stride([2, 2])
            .init(device),
        Conv2dConfig::new([32, 64], [3, 3])
            .with_stride([2, 2])
            .init(device),
        Conv2dConfig::new([64, 64], [3, 3]).init(device),
    ];
    (convs, 64 * side(height) * side(width))
}

/// Flattened trunk features `[batch, 64 * h' * w']` of observations `[batch, c, h, w]`.
pub(crate) fn forward(convs: [&Conv2d; 3], observations: Tensor<4>) -> Tensor<2> {
    let x = relu(convs[0].forward(observations)); // [batch, 32, 11, 11] at 25x25
    let x = relu(convs[1].forward(x)); // [batch, 64, 5, 5]
    let x = relu(convs[2].forward(x)); // [batch, 64, 3, 3]
    x.flatten(1, 3) // [batch, 576]
}
