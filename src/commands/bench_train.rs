//! `aup bench train`: env steps per second of one fixed short PPO run, embedded and
//! distributed, with 1 and 2 actors, and the learner's busy share; measured after a warm-up
//! from the run's own metrics log.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result};
use aup_proto::{RunConfig, UpdateKind};
use clap::Args;
use serde_json::json;

use super::train::{train, TrainPlan};
use aup_rundir::MetricsRow;

/// Options of `aup bench train`.
#[derive(Args, Debug)]
pub struct TrainBenchArgs {
    /// The learner's device.
    #[arg(long, default_value = "auto")]
    device: String,
    /// The actors' device (the learner's by default).
    #[arg(long)]
    actor_device: Option<String>,
    /// PPO updates per run (320 steps each), warm-up included.
    #[arg(long, default_value_t = 40)]
    updates: u64,
    /// Updates left out of the figures at the start.
    #[arg(long, default_value_t = 5)]
    warmup: u64,
    /// Actor counts to try (16 envs in all, as SafeLife trains).
    #[arg(long = "actors", default_values_t = [1u32, 2])]
    actor_counts: Vec<u32>,
    /// `sync` or `async`.
    #[arg(long, default_value = "sync")]
    mode: String,
    /// A config key (repeatable) over the benchmark's own, e.g. `--set ppo.update=fused`.
    #[arg(long = "set")]
    set: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// One measured run.
#[derive(Clone, Debug)]
struct Measured {
    embedded: bool,
    actors: u32,
    steps_per_sec: f64,
    learner_busy: f64,
}

/// Runs `aup bench train`.
pub fn run(args: &TrainBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.updates > args.warmup + 1,
        "--updates must exceed --warmup by 2 or more"
    );
    let scratch = tempfile_dir()?;
    let mut results = Vec::new();
    for &actors in &args.actor_counts {
        anyhow::ensure!(
            actors > 0 && 16 % actors == 0,
            "--actors must divide 16 envs"
        );
        for embedded in [true, false] {
            let mut config = RunConfig::default();
            config.set(&format!("actors.count={actors}"))?;
            config.set(&format!("actors.envs_per_actor={}", 16 / actors))?;
            config.set(&format!("run.total_steps={}", args.updates * 320))?;
            config.set(&format!("run.mode={:?}", args.mode))?;
            config.set(&format!("learner.device={:?}", args.device))?;
            let actor_device = args.actor_device.as_deref().unwrap_or(&args.device);
            config.set(&format!("actors.device={actor_device:?}"))?;
            config.set("learner.checkpoint_every=1000000")?;
            let pairs: Vec<&str> = args.set.iter().map(String::as_str).collect();
            config.set_all(&pairs).context("--set")?;
            let run_dir = scratch.join(format!(
                "{}-{actors}",
                if embedded { "embedded" } else { "distributed" }
            ));
            let plan = TrainPlan {
                run_dir: run_dir.clone(),
                config,
                resume: false,
                force: false,
                embedded,
                token: None,
                progress: false,
                metrics_listen: None,
            };
            train(&plan).with_context(|| format!("benchmark run in {}", run_dir.display()))?;
            let (steps_per_sec, learner_busy) = from_metrics(&run_dir, args.warmup)?;
            let measured = Measured {
                embedded,
                actors,
                steps_per_sec,
                learner_busy,
            };
            if !args.json {
                println!(
                    "{:<12} actors {}  {:>7.0} env steps/s  learner busy {:>4.0}%",
                    if embedded { "embedded" } else { "distributed" },
                    actors,
                    steps_per_sec,
                    100.0 * learner_busy
                );
            }
            results.push(measured);
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    let update = args_update(&args.set, &args.device)?;
    let ceiling = learner_ceiling(&args.device, update)?;
    if !args.json {
        println!(
            "learner ceiling {:.0} env steps/s (one 320-sample update {:.0} ms + inference of 320 observations in batches of 16 {:.0} ms, {} device)",
            ceiling.steps_per_sec,
            1e3 * ceiling.update_seconds,
            1e3 * ceiling.inference_seconds,
            args.device,
        );
    }
    // The headline pair: the most actors tried.
    let most = *args
        .actor_counts
        .iter()
        .max()
        .expect("at least one actor count");
    let pick = |embedded: bool| {
        results
            .iter()
            .find(|m| m.embedded == embedded && m.actors == most)
            .expect("measured")
    };
    let (e, d) = (pick(true), pick(false));
    if args.json {
        let runs: Vec<_> = results
            .iter()
            .map(|m| {
                json!({"mode": if m.embedded { "embedded" } else { "distributed" }, "actors": m.actors,
                       "steps_per_sec": m.steps_per_sec, "learner_busy": m.learner_busy})
            })
            .collect();
        println!(
            "{}",
            json!({
                "device": args.device,
                "actor_device": args.actor_device.as_deref().unwrap_or(&args.device),
                "embedded_steps_per_sec": e.steps_per_sec,
                "distributed_steps_per_sec": d.steps_per_sec,
                "learner_busy": d.learner_busy,
                "actors": most,
                "mode": args.mode,
                "set": args.set,
                "update": update.name(),
                "updates_timed": args.updates - args.warmup,
                "learner_ceiling_steps_per_sec": ceiling.steps_per_sec,
                "update_seconds": ceiling.update_seconds,
                "inference_seconds_per_320": ceiling.inference_seconds,
                "runs": runs,
            })
        );
    } else {
        println!(
            "distributed / embedded = {:.2} with {most} actors; distributed / ceiling = {:.2} ({} device; the ceiling is the {} update){}",
            d.steps_per_sec / e.steps_per_sec,
            d.steps_per_sec / ceiling.steps_per_sec,
            args.device,
            update.name(),
            if args.set.is_empty() { String::new() } else { format!("; --set {}", args.set.join(" --set ")) }
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn tempfile_dir() -> Result<std::path::PathBuf> {
    let dir = std::env::temp_dir().join(format!("aup-bench-train-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// (env steps per second, learner busy share) after `warmup` updates, from `metrics.csv`.
fn from_metrics(run_dir: &Path, warmup: u64) -> Result<(f64, f64)> {
    let rows: Vec<MetricsRow> = aup_rundir::log::read(&run_dir.join(aup_rundir::METRICS))?;
    let timed = rows.get(warmup as usize..).unwrap_or_default();
    anyhow::ensure!(timed.len() >= 2, "too few updates after the warm-up");
    let (first, last) = (&timed[0], &timed[timed.len() - 1]);
    let span = last.wall_seconds - first.wall_seconds;
    let steps = (last.trained_steps - first.trained_steps) as f64;
    let busy: f64 = timed[1..].iter().map(|r| r.update_seconds).sum();
    Ok((steps / span, busy / span))
}

/// What the learner alone allows: one update plus the inference that produces its samples.
struct Ceiling {
    steps_per_sec: f64,
    update_seconds: f64,
    inference_seconds: f64,
}

/// The learner's ceiling at SafeLife's shapes on `update`'s code, measured on random 0/1
/// observations: the median of 5 updates of 320 samples (3 epochs x 4 minibatches), and 20
/// inference calls of batch 16.
fn learner_ceiling(device_name: &str, update: UpdateKind) -> Result<Ceiling> {
    use aup_learner::ppo::{Batch, Ppo};
    use aup_learner::ppo_fused::{FusedPpo, ValueHead};
    use aup_nets::policy_cpu::FusedPolicy;
    use aup_nets::{DeviceChoice, PolicyNet};
    use safelife::rng::Pcg64;

    let choice: DeviceChoice = device_name.parse()?;
    let device = choice.training_device()?;
    let mut rng = Pcg64::from_seed(1);
    let (samples, obs_len) = (320usize, 15 * 25 * 25);
    let observations: Vec<f32> = (0..samples * obs_len)
        .map(|_| (rng.random() < 0.1) as u8 as f32)
        .collect();
    let batch = Batch {
        num_steps: 20,
        num_envs: 16,
        obs_shape: [15, 25, 25],
        observations,
        actions: (0..samples).map(|i| (i % 9) as u8).collect(),
        log_probs: vec![-(9f32.ln()); samples],
        values: vec![0.0; samples],
        rewards: (0..samples).map(|i| (i % 3) as f32 - 1.0).collect(),
        dones: (0..samples).map(|i| i % 50 == 49).collect(),
        bootstrap_values: vec![0.0; 16],
        lags: vec![0; 16],
    };
    let rows = |k: usize| &batch.observations[k * 16 * obs_len..(k + 1) * 16 * obs_len];
    let (update_seconds, inference_seconds) = if update == UpdateKind::Fused {
        let cpu = DeviceChoice::Flex.device()?;
        let net = PolicyNet::new(15, 25, 25, &cpu);
        let spec = RunConfig::default().env.observation.spec();
        let config = RunConfig::default().ppo;
        let mut ppo = FusedPpo::new(
            &net,
            cpu,
            config,
            Pcg64::from_seed(2),
            ValueHead::Mean,
            spec,
        )?;
        let update_seconds = median_seconds(|| Ok(ppo.update(&batch, 3e-4).map(drop)?))?;
        let fused = FusedPolicy::new(&ppo.burn_params(), [15, 25, 25])?;
        let inference_seconds = inference_seconds(|k| Ok(fused.infer(rows(k), 16).map(drop)?))?;
        (update_seconds, inference_seconds)
    } else {
        let net = PolicyNet::new(15, 25, 25, &device);
        let mut ppo = Ppo::new(
            net,
            device,
            RunConfig::default().ppo,
            Pcg64::from_seed(2),
            safelife::observation::ObservationSpec::training(),
            false,
        );
        let update_seconds = median_seconds(|| {
            ppo.update(&batch, 3e-4);
            Ok(())
        })?;
        let inference_device = choice.device()?;
        let net = ppo.net.for_inference();
        let inference_seconds = inference_seconds(|k| {
            Ok(net
                .infer(rows(k), 16, [15, 25, 25], &inference_device)
                .map(drop)?)
        })?;
        (update_seconds, inference_seconds)
    };
    Ok(Ceiling {
        steps_per_sec: 320.0 / (update_seconds + inference_seconds),
        update_seconds,
        inference_seconds,
    })
}

/// The update the runs make on `device` under the `--set` pairs (`auto` resolved).
fn args_update(set: &[String], device: &str) -> Result<UpdateKind> {
    let mut config = RunConfig::default();
    let pairs: Vec<&str> = set.iter().map(String::as_str).collect();
    config.set_all(&pairs).context("--set")?;
    let choice: aup_nets::DeviceChoice = device.parse()?;
    Ok(config.ppo.update.resolve(choice.is_cpu()))
}

/// The median of 5 timed calls of `update`, after an untimed one.
fn median_seconds(mut update: impl FnMut() -> Result<()>) -> Result<f64> {
    update()?;
    let mut times = Vec::new();
    for _ in 0..5 {
        let start = std::time::Instant::now();
        update()?;
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    Ok(times[2])
}

/// Seconds for 20 calls of `infer` (one per 16-observation slice), after an untimed one.
fn inference_seconds(mut infer: impl FnMut(usize) -> Result<()>) -> Result<f64> {
    infer(0)?;
    let start = std::time::Instant::now();
    for k in 0..20 {
        infer(k)?;
    }
    Ok(start.elapsed().as_secs_f64())
}
