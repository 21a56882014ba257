//! `aup bench phases` and `aup bench record`: the cost of AUP's phases against plain PPO, in one sitting: CB-VAE
//! seconds per epoch, and env steps per second in the aux phase (frames rendered and encoded
//! on the actors) and the AUP phase (the frozen aux network beside the policy), next to a PPO
//! run of the same length; all embedded, read from the runs' own metrics logs.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result};
use aup_proto::{Phase, RunConfig};
use aup_rundir::MetricsRow;
use clap::Args;
use serde_json::json;

use super::train::{train, TrainPlan};

/// Options of `aup bench phases`.
#[derive(Args, Debug)]
pub struct PhasesBenchArgs {
    /// The learner's and actors' device.
    #[arg(long, default_value = "auto")]
    device: String,
    /// Exploration frames (the CB-VAE's data).
    #[arg(long, default_value_t = 2560)]
    frames: u64,
    /// CB-VAE epochs.
    #[arg(long, default_value_t = 2)]
    epochs: u32,
    /// Env steps of each timed phase (aux, AUP, and the PPO baseline).
    #[arg(long, default_value_t = 6400)]
    steps: u64,
    /// Updates at the start of each phase left out of its figure.
    #[arg(long, default_value_t = 3)]
    warmup: usize,
    /// A config key for every run (repeatable), e.g. `--set actors.count=1`.
    #[arg(long = "set")]
    set: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// Env steps per second over the metrics rows of `phase`, after `warmup` of them.
fn steps_per_sec(rows: &[MetricsRow], phase: &str, warmup: usize) -> Result<f64> {
    let timed: Vec<&MetricsRow> = rows
        .iter()
        .filter(|r| r.phase().map(Phase::name) == Some(phase))
        .skip(warmup)
        .collect();
    anyhow::ensure!(
        timed.len() >= 2,
        "too few {phase} updates after the warm-up"
    );
    let (a, b) = (timed[0], timed[timed.len() - 1]);
    let span = b.wall_seconds - a.wall_seconds;
    Ok((b.trained_steps - a.trained_steps) as f64 / span)
}

/// Env steps per second of the explore phase, from the run's phase timings in `run.json`.
fn explore_rate(dir: &Path) -> Result<f64> {
    let file = aup_rundir::RunFile::read(dir)?;
    let explore = file
        .phases
        .iter()
        .find(|t| t.phase == "explore" && t.env_steps > 0)
        .with_context(|| format!("{} has no timed explore phase", dir.display()))?;
    Ok(explore.env_steps_per_sec)
}

fn embedded_run(dir: &Path, config: RunConfig) -> Result<Vec<MetricsRow>> {
    let plan = TrainPlan {
        run_dir: dir.to_path_buf(),
        config,
        resume: false,
        force: false,
        embedded: true,
        token: None,
        progress: false,
        metrics_listen: None,
    };
    train(&plan).with_context(|| format!("benchmark run in {}", dir.display()))?;
    Ok(aup_rundir::log::read(&dir.join(aup_rundir::METRICS))?)
}

/// Runs `aup bench phases`.
pub fn run(args: &PhasesBenchArgs) -> Result<ExitCode> {
    let scratch = std::env::temp_dir().join(format!("aup-bench-phases-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    let mut base = RunConfig::default();
    base.set(&format!("learner.device={:?}", args.device))?;
    base.set(&format!("actors.device={:?}", args.device))?;
    base.set("learner.checkpoint_every=1000000")?;
    // The fit's epochs are what is timed, not its checkpoints' writes.
    base.set("learner.fit_checkpoint_every=1000000")?;
    for pair in &args.set {
        base.set(pair).with_context(|| format!("--set {pair}"))?;
    }

    let mut ppo = base.clone();
    ppo.set(&format!("run.total_steps={}", args.steps))?;
    let ppo_rows = embedded_run(&scratch.join("ppo"), ppo)?;
    let ppo_rate = steps_per_sec(&ppo_rows, "policy", args.warmup)?;

    let mut aup = base;
    aup.set("run.condition=\"aup\"")?;
    aup.set(&format!("aux.explore_steps={}", args.frames))?;
    aup.set(&format!("aux.encoder_epochs={}", args.epochs))?;
    aup.set(&format!("aux.train_steps={}", args.steps))?;
    aup.set(&format!("run.total_steps={}", args.frames + 2 * args.steps))?;
    let rows = embedded_run(&scratch.join("aup"), aup)?;
    let epochs: Vec<f64> = rows
        .iter()
        .filter(|r| r.encoder_epoch.is_some_and(|e| e > 0))
        .map(|r| r.update_seconds)
        .collect();
    anyhow::ensure!(!epochs.is_empty(), "the AUP run logged no CB-VAE epoch");
    let epoch_seconds = epochs.iter().sum::<f64>() / epochs.len() as f64;
    let per_100k = epoch_seconds * 100_000.0 / args.frames as f64;
    let aux_rate = steps_per_sec(&rows, "aux", args.warmup)?;
    let aup_rate = steps_per_sec(&rows, "aup", args.warmup)?;
    let explore_rate = explore_rate(&scratch.join("aup"))?;
    // The paper's AUP protocol: 100k exploration frames, 50 CB-VAE epochs over them, 1M aux
    // steps, 4M AUP steps; and a 5M-step PPO trial.
    let trial_seconds = 100_000.0 / explore_rate
        + 50.0 * per_100k
        + 1_000_000.0 / aux_rate
        + 4_000_000.0 / aup_rate;
    let trial_hours = trial_seconds / 3600.0;
    let ppo_hours = 5_000_000.0 / ppo_rate / 3600.0;
    let _ = std::fs::remove_dir_all(&scratch);
    if args.json {
        println!(
            "{}",
            json!({
                "device": args.device,
                "frames": args.frames,
                "encoder_epoch_seconds": epoch_seconds,
                "encoder_epoch_seconds_per_100k_frames": per_100k,
                "ppo_steps_per_sec": ppo_rate,
                "aux_steps_per_sec": aux_rate,
                "aup_steps_per_sec": aup_rate,
                "aux_vs_ppo": aux_rate / ppo_rate,
                "aup_vs_ppo": aup_rate / ppo_rate,
                "explore_steps_per_sec": explore_rate,
                "trial_hours_estimate": trial_hours,
                "ppo_5m_hours_estimate": ppo_hours,
            })
        );
    } else {
        println!(
            "CB-VAE epoch over {} frames: {epoch_seconds:.1} s ({per_100k:.0} s per 100k frames, the paper's buffer; {} device)",
            args.frames, args.device
        );
        println!("PPO phase      {ppo_rate:>7.0} env steps/s");
        println!(
            "aux phase      {aux_rate:>7.0} env steps/s ({:.2} of PPO)",
            aux_rate / ppo_rate
        );
        println!(
            "AUP phase      {aup_rate:>7.0} env steps/s ({:.2} of PPO)",
            aup_rate / ppo_rate
        );
        println!("explore phase  {explore_rate:>7.0} env steps/s");
        println!(
            "the paper's AUP trial (100k explore, 50 epochs, 1M aux, 4M AUP): about {trial_hours:.2} h; a 5M-step PPO trial: about {ppo_hours:.2} h"
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// Options of `aup bench record`.
#[derive(Args, Debug)]
pub struct RecordBenchArgs {
    /// Env steps per run.
    #[arg(long, default_value_t = 9600)]
    steps: u64,
    /// Pairs of runs (recording off, on), alternated so that drift in the machine's load hits
    /// both.
    #[arg(long, default_value_t = 2)]
    rounds: u32,
    /// Episode length (short episodes record more often: the harder case).
    #[arg(long, default_value_t = 200)]
    time_limit: u64,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// Runs `aup bench record`: PPO with every episode recorded to MCAP against the same run
/// without recording, embedded, in one sitting.
pub fn run_record(args: &RecordBenchArgs) -> Result<ExitCode> {
    let scratch = std::env::temp_dir().join(format!("aup-bench-record-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    let (mut off, mut on) = (Vec::new(), Vec::new());
    let mut bytes = 0u64;
    for round in 0..args.rounds {
        for record in [false, true] {
            let mut config = RunConfig::default();
            config.set(&format!("run.total_steps={}", args.steps))?;
            config.set(&format!("env.time_limit={}", args.time_limit))?;
            config.set("learner.checkpoint_every=1000000")?;
            config.set(&format!("record.enabled={record}"))?;
            let dir = scratch.join(format!("{round}-{record}"));
            let rows = embedded_run(&dir, config)?;
            let rate = steps_per_sec(&rows, "policy", 3)?;
            if record {
                bytes = aup_coordinator::recorder::files(&dir.join("recordings"))
                    .iter()
                    .filter_map(|f| std::fs::metadata(f).ok())
                    .map(|m| m.len())
                    .sum();
                on.push(rate);
            } else {
                off.push(rate);
            }
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let (off_rate, on_rate) = (mean(&off), mean(&on));
    let per_step = bytes as f64 / args.steps as f64;
    if args.json {
        println!(
            "{}",
            json!({
                "steps_per_sec_without": off_rate,
                "steps_per_sec_with": on_rate,
                "ratio": on_rate / off_rate,
                "bytes_per_step": per_step,
                "rounds": args.rounds,
            })
        );
    } else {
        println!("without recording {off_rate:>7.0} env steps/s  (rounds: {off:.0?})");
        println!("recording all     {on_rate:>7.0} env steps/s  (rounds: {on:.0?})");
        println!(
            "ratio {:.3}; {per_step:.0} bytes of MCAP per env step ({:.1} GB for 5M steps)",
            on_rate / off_rate,
            per_step * 5e6 / 1e9
        );
    }
    Ok(ExitCode::SUCCESS)
}
