//! Fitting a CB-VAE on the explore phase's frames: one interface, two fits of the same model
//! on the same data order and noise — burn's autodiff on any device (the reference), and a
//! fused CPU fit built for this network — and the rule that picks one.
//!
//! - [`burn_fit`]: the reference, on the learner's burn device.
//! - [`fused`]: the purpose-built CPU fit.
//! - [`fit_state`]: a fit stopped between epochs, as bytes.
//! - [`phase`]: the encoder phase's frames and fits, one epoch at a time.

pub mod burn_fit;
pub mod fit_state;
pub mod fused;
pub mod phase;

use aup_nets::cbvae::CbVae;
use aup_nets::{DeviceChoice, NetsError};
use aup_proto::EncoderFitKind;
use burn::tensor::Device;
use safelife::rng::Pcg64;

pub use burn_fit::BurnFit;
pub use fit_state::{FitState, FitStateError};
pub use fused::FusedFit;

/// A CB-VAE being fitted, whichever code fits it.
pub trait CbVaeFit: Send {
    /// One epoch over `frames` (8-bit, value / 255), shuffled, the last partial minibatch
    /// dropped; returns the mean loss per frame.
    fn epoch(&mut self, frames: &[u8]) -> f64;

    /// The fitted network without autodiff, for inference and for the actors.
    fn trained(&self) -> Result<CbVae, NetsError>;

    /// Where the fit stands between epochs: enough to go on exactly as if never stopped.
    fn save_state(&self) -> Result<FitState, FitStateError>;

    /// Goes on from `state`, written by the same kind of fit on a network of this shape.
    fn load_state(&mut self, state: &FitState) -> Result<(), FitStateError>;
}

/// A CB-VAE fit under way: which encoder it fits and how many epochs it has done.
pub struct FitInProgress {
    /// The encoder's index (one per aux reward).
    pub encoder: u32,
    /// Epochs done.
    pub epochs: u32,
    /// The fit.
    pub fit: Box<dyn CbVaeFit>,
}

/// The fit `kind` resolves to on `device`.
pub fn resolve(kind: EncoderFitKind, device: DeviceChoice) -> EncoderFitKind {
    match kind {
        EncoderFitKind::Auto => match device {
            DeviceChoice::Flex | DeviceChoice::Libtorch | DeviceChoice::Ndarray => {
                EncoderFitKind::Fused
            }
            DeviceChoice::Cuda | DeviceChoice::Wgpu => EncoderFitKind::Burn,
        },
        other => other,
    }
}

/// What a fit needs to start.
#[derive(Clone, Copy, Debug)]
pub struct FitSpec {
    /// Pixels per frame.
    pub pixels: usize,
    /// Latent size Z.
    pub z: usize,
    /// Minibatch size.
    pub batch: usize,
    /// Adam's step size.
    pub learning_rate: f64,
}

/// A fresh fit of `kind` (resolved already: not `Auto`); the weights are initialised on
/// `device` (an autodiff device, seeded by the caller) either way, so both fits start alike.
pub fn new_fit(
    kind: EncoderFitKind,
    spec: &FitSpec,
    rng: Pcg64,
    device: Device,
) -> Result<Box<dyn CbVaeFit>, NetsError> {
    Ok(match kind {
        EncoderFitKind::Burn => Box::new(BurnFit::new(spec, rng, device)),
        EncoderFitKind::Fused | EncoderFitKind::Auto => Box::new(FusedFit::new(spec, rng, device)?),
    })
}

/// Standard normal draws by Box-Muller on our own generator, so a seed gives the same noise
/// on every device and in both fits.
pub fn normal(rng: &mut Pcg64, out: &mut Vec<f32>, n: usize) {
    out.clear();
    while out.len() < n {
        let u1 = rng.next_f64().max(f64::MIN_POSITIVE);
        let u2 = rng.next_f64();
        let r = (-2.0 * u1.ln()).sqrt();
        let theta = std::f64::consts::TAU * u2;
        out.push((r * theta.cos()) as f32);
        if out.len() < n {
            out.push((r * theta.sin()) as f32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals_have_unit_spread() {
        let mut rng = Pcg64::from_seed(3);
        let mut v = Vec::new();
        normal(&mut rng, &mut v, 20_001);
        assert_eq!(v.len(), 20_001);
        let mean = v.iter().map(|&x| x as f64).sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|&x| (x as f64 - mean).powi(2)).sum::<f64>() / v.len() as f64;
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.05,
            "{mean} {var}"
        );
    }

    #[test]
    fn both_fits_lower_the_loss_and_tell_two_kinds_of_frame_apart() {
        let _seeded = crate::seeded_device();
        // Dark and bright frames of 64 pixels: a VAE with one latent separates them quickly.
        let mut frames = Vec::new();
        for i in 0..64 {
            let v = if i % 2 == 0 { 30u8 } else { 220u8 };
            frames.extend(std::iter::repeat_n(v, 64));
        }
        let spec = FitSpec {
            pixels: 64,
            z: 1,
            batch: 16,
            learning_rate: 1e-3,
        };
        for kind in [EncoderFitKind::Burn, EncoderFitKind::Fused] {
            let device = DeviceChoice::Flex.training_device().unwrap();
            device.seed(5);
            let mut fit = new_fit(kind, &spec, Pcg64::from_seed(1), device).unwrap();
            let first = fit.epoch(&frames);
            let mut last = first;
            for _ in 0..15 {
                last = fit.epoch(&frames);
            }
            assert!(
                last.is_finite() && last < first,
                "{kind:?}: {first} -> {last}"
            );
            // The fitted network comes back as burn's, and its latent means differ.
            let vae = fit.trained().unwrap();
            let cpu = DeviceChoice::Flex.device().unwrap();
            let x: Vec<f32> = frames[..128].iter().map(|&b| b as f32 / 255.0).collect();
            let (mean, _) = vae.encoder.encode_cpu(&x, 2, &cpu).unwrap();
            assert!((mean[0] - mean[1]).abs() > 0.1, "{kind:?}: {mean:?}");
        }
    }

    #[test]
    fn a_fit_saved_between_epochs_goes_on_exactly_as_one_never_stopped() {
        let _seeded = crate::seeded_device();
        let frames: Vec<u8> = (0..48 * 64)
            .map(|i| ((i * 37 + i / 64 * 11) % 256) as u8)
            .collect();
        let spec = FitSpec {
            pixels: 64,
            z: 2,
            batch: 16,
            learning_rate: 1e-3,
        };
        let start = |kind, seed| {
            let device = DeviceChoice::Flex.training_device().unwrap();
            device.seed(seed);
            new_fit(kind, &spec, Pcg64::from_seed(seed as u128), device).unwrap()
        };
        let weights = |fit: &dyn CbVaeFit| -> Vec<u32> {
            let vae = fit.trained().unwrap();
            let layers = vae.dense_layers().unwrap();
            layers
                .iter()
                .flat_map(|l| l.weight.iter().chain(&l.bias).map(|v| v.to_bits()))
                .collect()
        };
        for kind in [EncoderFitKind::Fused, EncoderFitKind::Burn] {
            let mut whole = start(kind, 4);
            let whole_losses: Vec<f64> = (0..4).map(|_| whole.epoch(&frames)).collect();

            let mut first = start(kind, 4);
            first.epoch(&frames);
            first.epoch(&frames);
            let bytes = first.save_state().unwrap().to_bytes();
            drop(first);
            // Another seed: everything the fit goes on with must come from the state.
            let mut resumed = start(kind, 99);
            resumed
                .load_state(&FitState::from_bytes(&bytes).unwrap())
                .unwrap();
            let resumed_losses: Vec<f64> = (0..2).map(|_| resumed.epoch(&frames)).collect();
            assert_eq!(resumed_losses, whole_losses[2..], "{kind:?}");
            assert!(
                weights(&*resumed) == weights(&*whole),
                "{kind:?}: weights differ"
            );
        }
    }

    #[test]
    fn a_fit_state_loads_only_into_its_own_kind_and_shape() {
        let _seeded = crate::seeded_device();
        let spec = |pixels| FitSpec {
            pixels,
            z: 1,
            batch: 8,
            learning_rate: 1e-3,
        };
        let device = DeviceChoice::Flex.training_device().unwrap();
        let fit = |kind, pixels| {
            new_fit(kind, &spec(pixels), Pcg64::from_seed(1), device.clone()).unwrap()
        };
        let fused = fit(EncoderFitKind::Fused, 64).save_state().unwrap();
        let e = fit(EncoderFitKind::Burn, 64)
            .load_state(&fused)
            .unwrap_err();
        assert!(matches!(e, FitStateError::Kind { .. }), "{e}");
        let e = fit(EncoderFitKind::Fused, 81)
            .load_state(&fused)
            .unwrap_err();
        assert!(e.to_string().contains("enc1's inputs"), "{e}");
        let burn = fit(EncoderFitKind::Burn, 64).save_state().unwrap();
        let e = fit(EncoderFitKind::Burn, 81).load_state(&burn).unwrap_err();
        assert!(matches!(e, FitStateError::Record { .. }), "{e}");
    }

    #[test]
    fn auto_is_fused_on_cpu_devices_and_burn_on_accelerators() {
        use EncoderFitKind::*;
        assert_eq!(resolve(Auto, DeviceChoice::Flex), Fused);
        assert_eq!(resolve(Auto, DeviceChoice::Libtorch), Fused);
        assert_eq!(resolve(Auto, DeviceChoice::Cuda), Burn);
        assert_eq!(resolve(Burn, DeviceChoice::Flex), Burn);
    }
}
