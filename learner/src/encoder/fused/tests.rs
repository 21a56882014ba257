//! The fused fit against burn's autodiff and burn's Adam: the same loss and gradients for one
//! minibatch, the same weights after Adam steps, and the same result twice for a seed.

use super::*;
use crate::encoder::BurnFit;
use aup_nets::relative_error;
use aup_nets::DeviceChoice;

/// A CB-VAE of `pixels` inputs whose decoder output sits away from lambda = 1/2, where burn's
/// f32 closed form of log C cancels (our logit form does not), so that the two agree to
/// rounding; the frames are SafeLife-like (mostly dark, some bright pixels).
fn setup(pixels: usize, rows: usize, seed: u64) -> (CbVae, Vec<f32>, Vec<f32>, Device) {
    let _seeded = crate::seeded_device();
    let device = DeviceChoice::Flex.training_device().unwrap();
    device.seed(seed);
    let vae = CbVae::new(pixels, 1, &device).valid();
    let mut layers = vae.dense_layers().unwrap();
    for (j, b) in layers[DEC5].bias.iter_mut().enumerate() {
        *b = -2.5 + 1.5 * ((j * 7919 % 1000) as f32 / 1000.0);
    }
    let vae = vae.with_dense_layers(&layers, &vae.device()).unwrap();
    let mut rng = Pcg64::from_seed(seed as u128);
    let frames: Vec<f32> = (0..rows * pixels)
        .map(|_| {
            let v = rng.next_f64();
            if v < 0.8 {
                0.0
            } else {
                (v as f32 - 0.8) * 5.0
            }
        })
        .collect();
    let mut noise = Vec::new();
    normal(&mut rng, &mut noise, rows);
    (vae, frames, noise, device)
}

#[test]
fn loss_and_gradients_match_burn_autodiff_on_the_paper_shapes() {
    let (vae, frames, noise, device) = setup(8100, 16, 11);
    let burn = BurnFit::from_vae(
        vae.with_dense_layers(&vae.dense_layers().unwrap(), &device)
            .unwrap(),
        16,
        1e-4,
        Pcg64::from_seed(1),
        device,
    );
    let (want_loss, want) = burn.gradients(&frames, &noise).unwrap();
    let mut fused = FusedFit::from_vae(vae, 16, 1e-4, Pcg64::from_seed(1)).unwrap();
    let (loss, got) = fused.gradients(&frames, &noise);
    assert!(
        ((loss - want_loss) / want_loss).abs() < 1e-5,
        "loss {loss} vs burn {want_loss}"
    );
    for ((g, w), name) in got.iter().zip(&want).zip(LAYER_NAMES) {
        assert_eq!((g.inputs, g.outputs), (w.inputs, w.outputs), "{name}");
        let (ew, eb) = (
            relative_error(&g.weight, &w.weight),
            relative_error(&g.bias, &w.bias),
        );
        assert!(ew < 1e-5 && eb < 1e-5, "{name}: weight {ew:e}, bias {eb:e}");
    }
}

#[test]
fn adam_steps_match_burn_adam_and_a_seed_repeats_bitwise() {
    let (vae, frames, _, device) = setup(900, 64, 5);
    let bytes: Vec<u8> = frames.iter().map(|&v| (v * 255.0) as u8).collect();
    let start = vae.dense_layers().unwrap();
    let mut burn = BurnFit::from_vae(
        vae.with_dense_layers(&start, &device).unwrap(),
        16,
        1e-3,
        Pcg64::from_seed(9),
        device,
    );
    let fused = || FusedFit::from_vae(vae.clone(), 16, 1e-3, Pcg64::from_seed(9)).unwrap();
    let (mut a, mut b) = (fused(), fused());
    // Four Adam steps each (64 frames, minibatches of 16).
    let (burn_loss, a_loss, b_loss) = (burn.epoch(&bytes), a.epoch(&bytes), b.epoch(&bytes));
    assert!(
        ((a_loss - burn_loss) / burn_loss).abs() < 1e-5,
        "{a_loss} vs burn {burn_loss}"
    );
    assert_eq!(a_loss.to_bits(), b_loss.to_bits());
    let want = burn.trained().unwrap().dense_layers().unwrap();
    let got = a.trained().unwrap().dense_layers().unwrap();
    let again = b.trained().unwrap().dense_layers().unwrap();
    for (((g, w), s), name) in got.iter().zip(&want).zip(&start).zip(LAYER_NAMES) {
        // Compare the moves (start to end), not the weights, so the check sees the steps.
        let moved = |p: &DenseParams| -> Vec<f32> {
            p.weight
                .iter()
                .zip(&s.weight)
                .map(|(&x, &x0)| x - x0)
                .collect()
        };
        let e = relative_error(&moved(g), &moved(w));
        assert!(e < 1e-3, "{name}: the Adam steps differ by {e:e}");
    }
    assert_eq!(got, again, "the same seed gave different weights");
}
