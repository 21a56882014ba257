//! The encoder phase's work between the trainer's reports: the exploration frames, the CB-VAE
//! fit under way (resumed from a checkpoint's fit state where there is one), one epoch at a
//! time, and the fitted encoder with its latent's spread at the last epoch.

use std::path::Path;
use std::time::Instant;

use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::{weights, Device, DeviceChoice};
use aup_proto::RunConfig;
use bytes::Bytes;
use safelife::rng::Pcg64;

use crate::checkpoint;
use crate::diagnostics::{self, LatentSpread};
use crate::encoder::{self, FitInProgress, FitSpec, FitState};
use crate::trainer::{frame_size, seeds};
use crate::LearnerError;

/// One epoch done.
pub struct Epoch {
    /// The encoder it fitted (one per aux reward).
    pub encoder: u32,
    /// Its epochs done, this one included.
    pub epoch: u32,
    /// The epoch's mean loss per frame.
    pub loss: f64,
    /// At the last epoch: the fitted encoder's weights and its latent over the frames.
    pub fitted: Option<(Bytes, LatentSpread)>,
}

/// The frames and the fit under way.
pub struct EncoderPhase {
    /// The exploration frames once complete.
    frames: Option<Vec<u8>>,
    /// SHA-256 of `frames` once a fit needs it (a fit checkpoint names its frames).
    frames_sha256: String,
    /// The fit under way, between epochs.
    fit: Option<FitInProgress>,
    /// A checkpoint's fit (epochs done, `FitState` bytes), to go on with.
    resumed: Option<(u32, Vec<u8>)>,
}

impl EncoderPhase {
    /// No frames yet (a run that explores first, or is past the encoder phase).
    pub fn empty() -> Self {
        EncoderPhase {
            frames: None,
            frames_sha256: String::new(),
            fit: None,
            resumed: None,
        }
    }

    /// A run resumed in the encoder phase: its frames from `frame_path`, and the checkpoint's
    /// fit (epochs done, its state, and the SHA-256 of the frames it was made on), which must
    /// be of these frames.
    pub fn resume(
        frame_path: &Path,
        fit: Option<(u32, Vec<u8>, String)>,
    ) -> Result<Self, LearnerError> {
        let frames = std::fs::read(frame_path).map_err(|e| LearnerError::Frames {
            path: frame_path.to_path_buf(),
            why: format!("{e}; the encoder phase needs the explore phase's frames"),
        })?;
        let mut phase = EncoderPhase::empty();
        if let Some((epochs, bytes, fit_frames)) = fit {
            let sha = checkpoint::sha256_hex(&frames);
            if sha != fit_frames {
                return Err(LearnerError::Frames {
                    path: frame_path.to_path_buf(),
                    why: format!("SHA-256 {sha}, but the checkpoint's CB-VAE fit was made on frames with {fit_frames}: these are other frames. Put the run's own frames back, or delete the checkpoint's fit.bin and set its state.json fit_epochs to 0 to fit from the first epoch"),
                });
            }
            phase.frames_sha256 = sha;
            phase.resumed = Some((epochs, bytes));
        }
        phase.frames = Some(frames);
        Ok(phase)
    }

    /// The exploration is complete: these are the frames to fit on.
    pub fn set_frames(&mut self, frames: Vec<u8>) {
        self.frames = Some(frames);
    }

    /// One more epoch of the fit of encoder `done` (the count fitted so far), started fresh
    /// from the run seed or from the resumed checkpoint's fit when it is the first.
    pub fn epoch(
        &mut self,
        config: &RunConfig,
        done: u32,
        device: &Device,
        device_choice: DeviceChoice,
    ) -> Result<Epoch, LearnerError> {
        let frames = self.frames.as_deref().unwrap_or_default();
        if self.frames_sha256.is_empty() {
            self.frames_sha256 = checkpoint::sha256_hex(frames);
        }
        if !matches!(&self.fit, Some(fit) if fit.encoder == done) {
            self.fit = Some(start(
                config,
                done,
                device,
                device_choice,
                self.resumed.take(),
            )?);
        }
        let started = Instant::now();
        let active = self.fit.as_mut().expect("a fit was started above");
        let loss = active.fit.epoch(frames);
        active.epochs += 1;
        let epoch = active.epochs;
        tracing::info!(
            encoder = done,
            epoch,
            epochs = config.aux.encoder_epochs,
            loss_per_frame = loss,
            seconds = started.elapsed().as_secs_f64(),
            "CB-VAE epoch"
        );
        if !loss.is_finite() {
            return Err(LearnerError::EncoderDiverged { epoch, loss });
        }
        let mut fitted = None;
        if epoch == config.aux.encoder_epochs {
            // Only the encoder is kept: it is all the aux reward needs.
            let finished = self.fit.take().expect("the fit of this epoch");
            let trained = finished.fit.trained()?;
            let spread =
                diagnostics::latent_spread(&mut CpuEncoder::new(&trained.encoder)?, frames)?;
            tracing::info!(
                encoder = done,
                latent_mean_std = spread.mean_std,
                latent_sigma_mean = spread.sigma_mean,
                "the encoder's latent over the exploration frames"
            );
            fitted = Some((Bytes::from(weights::to_bytes(&trained.encoder)?), spread));
        }
        Ok(Epoch {
            encoder: done,
            epoch,
            loss,
            fitted,
        })
    }

    /// What a checkpoint keeps of the fit under way: its epochs done, its state and the
    /// SHA-256 of its frames; none before its first epoch.
    pub fn checkpoint_part(&self) -> Result<Option<(u32, Vec<u8>, String)>, LearnerError> {
        match &self.fit {
            Some(active) if active.epochs > 0 => Ok(Some((
                active.epochs,
                active.fit.save_state()?.to_bytes(),
                self.frames_sha256.clone(),
            ))),
            _ => Ok(None),
        }
    }
}

/// A fresh fit of encoder `index`, seeded from the run seed, or `resumed`'s (epochs done,
/// state).
fn start(
    config: &RunConfig,
    index: u32,
    device: &Device,
    device_choice: DeviceChoice,
    resumed: Option<(u32, Vec<u8>)>,
) -> Result<FitInProgress, LearnerError> {
    let [rows, cols] = frame_size(config);
    let seeds = seeds(config).child(100 + index);
    device.seed(seeds.generate_state_u64(1)[0]);
    let kind = encoder::resolve(config.aux.encoder_fit, device_choice);
    let spec = FitSpec {
        pixels: rows * cols,
        z: config.aux.z as usize,
        batch: config.aux.encoder_batch as usize,
        learning_rate: config.aux.encoder_learning_rate,
    };
    let mut fit = encoder::new_fit(
        kind,
        &spec,
        Pcg64::from_seed_sequence(&seeds),
        device.clone(),
    )?;
    let mut epochs = 0;
    if let Some((done, bytes)) = resumed {
        if done >= config.aux.encoder_epochs {
            return Err(LearnerError::Checkpoint(format!(
                "the checkpoint's CB-VAE fit has done {done} epochs, and the run fits {} (aux.encoder_epochs): resume with the run's own config",
                config.aux.encoder_epochs
            )));
        }
        fit.load_state(&FitState::from_bytes(&bytes)?)?;
        epochs = done;
        tracing::info!(encoder = index, fit = ?kind, epochs_done = done, "CB-VAE fit resumed from its checkpoint");
    } else {
        tracing::info!(encoder = index, fit = ?kind, "CB-VAE fit");
    }
    Ok(FitInProgress {
        encoder: index,
        epochs,
        fit,
    })
}
