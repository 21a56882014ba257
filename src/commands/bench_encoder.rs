//! `aup bench encoder`: the CB-VAE fit alone (the paper's 90x90 frames, Z = 1, batch 64,
//! Adam 1e-4) on random frames of SafeLife-like sparsity, as the PyTorch peer
//! `cbvae_bench.py` times it: seconds per epoch, scaled to the paper's 100k frames.

use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use aup_learner::encoder::{self, FitSpec};
use aup_nets::DeviceChoice;
use aup_proto::EncoderFitKind;
use clap::{Args, ValueEnum};
use safelife::rng::Pcg64;
use serde_json::json;

/// Which fit to time.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum FitArg {
    /// The fused CPU fit.
    Fused,
    /// burn's autodiff on `--device`.
    Burn,
}

/// Options of `aup bench encoder`.
#[derive(Args, Debug)]
pub struct EncoderBenchArgs {
    /// Frames per epoch.
    #[arg(long, default_value_t = 10_000)]
    frames: usize,
    /// Epochs timed; the fastest is reported, as the peer does.
    #[arg(long, default_value_t = 2)]
    epochs: u32,
    /// The fit.
    #[arg(long, value_enum, default_value_t = FitArg::Fused)]
    fit: FitArg,
    /// The device of the weights' initialisation (and of the burn fit).
    #[arg(long, default_value = "flex")]
    device: String,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// Runs `aup bench encoder`.
pub fn run(args: &EncoderBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.frames >= 64 && args.epochs >= 1,
        "--frames must be at least one minibatch (64) and --epochs at least 1"
    );
    let choice: DeviceChoice = args.device.parse()?;
    let device = choice
        .training_device()
        .with_context(|| format!("device {}", args.device))?;
    device.seed(0);
    let pixels = 90 * 90;
    // The peer's data: 15% of pixels lit, uniformly bright (time does not depend on content).
    let mut rng = Pcg64::from_seed(0);
    let frames: Vec<u8> = (0..args.frames * pixels)
        .map(|_| {
            if rng.next_f64() < 0.15 {
                (rng.next_f64() * 255.0) as u8
            } else {
                0
            }
        })
        .collect();
    let kind = match args.fit {
        FitArg::Fused => EncoderFitKind::Fused,
        FitArg::Burn => EncoderFitKind::Burn,
    };
    let spec = FitSpec {
        pixels,
        z: 1,
        batch: 64,
        learning_rate: 1e-4,
    };
    let mut fit = encoder::new_fit(kind, &spec, Pcg64::from_seed(1), device)?;
    let mut seconds = Vec::new();
    let mut losses = Vec::new();
    for _ in 0..args.epochs {
        let start = Instant::now();
        losses.push(fit.epoch(&frames));
        seconds.push(start.elapsed().as_secs_f64());
    }
    let best = seconds.iter().copied().fold(f64::INFINITY, f64::min);
    let per_100k = best * 100_000.0 / args.frames as f64;
    if args.json {
        println!(
            "{}",
            json!({
                "fit": format!("{kind:?}").to_lowercase(),
                "device": args.device,
                "frames": args.frames,
                "epoch_seconds": seconds,
                "loss_per_frame": losses,
                "seconds_per_100k_frames": per_100k,
            })
        );
    } else {
        println!(
            "CB-VAE fit ({kind:?}, init on {}): epochs of {} frames took {seconds:.2?} s; {per_100k:.1} s per 100k frames; loss per frame {losses:.1?}",
            args.device, args.frames
        );
    }
    Ok(ExitCode::SUCCESS)
}
