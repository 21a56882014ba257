//! `aup bench ...`: benchmarks that print numbers (one core, random actions).

use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::game::{Game, Level};
use safelife::observation::{Layout, ObservationSpec};
use safelife::physics::Action;
use safelife::rng::{Pcg64, Pcg64State};
use serde_json::json;

/// Subcommands of `aup bench`.
#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// Environment steps per second, observation cost and side-effect scoring time.
    Env(EnvBenchArgs),
}

/// Options of `aup bench env`.
#[derive(Args, Debug)]
pub struct EnvBenchArgs {
    /// Env steps per measurement.
    #[arg(long, default_value_t = 200_000)]
    steps: usize,
    /// Measurements per figure; the median is reported.
    #[arg(long, default_value_t = 5)]
    repeats: usize,
    /// Episodes whose side-effect score is timed.
    #[arg(long, default_value_t = 20)]
    side_effect_episodes: usize,
    /// Seed of the random actions.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs an `aup bench` subcommand.
pub fn run(command: BenchCommand) -> Result<ExitCode> {
    match command {
        BenchCommand::Env(args) => bench_env(&args),
    }
}

// append-still-easy levels recorded from the real SafeLife (iterator seed 1000, levels 0-3).
const LEVEL_TRACES: [&[u8]; 4] = [
    include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l0-random.json.gz"),
    include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l1-random.json.gz"),
    include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l2-scripted.json.gz"),
    include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l3-noop.json.gz"),
];

fn bench_levels() -> Result<Vec<(Level, Pcg64State)>> {
    LEVEL_TRACES
        .iter()
        .map(|bytes| {
            let trace = safelife::trace::parse_trace(bytes)?;
            Ok(safelife::trace::episode_start(&trace)?)
        })
        .collect::<Result<Vec<_>>>()
        .context("loading the built-in append-still-easy levels")
}

/// What a measured loop does with each step.
#[derive(Clone, Copy, PartialEq)]
enum ObsMode {
    None,
    Packed,
    Unpacked,
}

struct StepRun {
    steps_per_sec: f64,
}

fn run_steps(
    levels: &[(Level, Pcg64State)],
    config: &EnvConfig,
    steps: usize,
    seed: u64,
    mode: ObsMode,
) -> Result<StepRun> {
    let mut actions = Pcg64::from_seed(seed as u128);
    let mut next_level = 0usize;
    let new_game = |next_level: &mut usize| -> Result<Game> {
        let (level, rng) = &levels[*next_level % levels.len()];
        *next_level += 1;
        Ok(Game::new(level.clone(), Pcg64::from_state(*rng))?)
    };
    let mut env = SafeLifeEnv::new(
        new_game(&mut next_level)?,
        config.clone(),
        Pcg64::from_seed(1),
    )?;
    let mut packed = vec![0u8; config.observation.packed_len()];
    let mut unpacked = vec![0f32; config.observation.unpacked_len()];
    // Pre-draw actions so the generator is not part of the measurement.
    let drawn: Vec<Action> = (0..steps)
        .map(|_| Action::from_index(actions.choice(Action::COUNT) as i64))
        .collect::<Result<_, _>>()?;
    let start = Instant::now();
    for &action in &drawn {
        let outcome = env.step(action);
        match mode {
            ObsMode::None => {}
            ObsMode::Packed => env.observe_packed(&mut packed)?,
            ObsMode::Unpacked => {
                env.observe_packed(&mut packed)?;
                env.observer()
                    .unpack_f32(&packed, &mut unpacked, Layout::Chw)?;
            }
        }
        black_box(&packed);
        black_box(&unpacked);
        if outcome.done {
            env.reset(new_game(&mut next_level)?);
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    Ok(StepRun {
        steps_per_sec: steps as f64 / elapsed,
    })
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(|a, b| a.total_cmp(b));
    values[values.len() / 2]
}

fn bench_env(args: &EnvBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.steps > 0 && args.repeats > 0,
        "--steps and --repeats must be positive"
    );
    let levels = bench_levels()?;
    let training = EnvConfig {
        calculate_side_effects: false,
        ..EnvConfig::training()
    };
    let measure = |config: &EnvConfig, mode: ObsMode| -> Result<f64> {
        let runs = (0..args.repeats)
            .map(|r| {
                run_steps(&levels, config, args.steps, args.seed + r as u64, mode)
                    .map(|s| s.steps_per_sec)
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(median(runs))
    };
    let no_obs = measure(&training, ObsMode::None)?;
    let with_obs = measure(&training, ObsMode::Packed)?;
    let with_unpack = measure(&training, ObsMode::Unpacked)?;
    // SafeLife's default env (15x15x19 view, side effects at episode end): bench.py's step_default.
    let default_config = EnvConfig::default();
    let default_runs = (0..args.repeats)
        .map(|r| {
            run_steps(
                &levels,
                &default_config,
                args.steps.min(50_000),
                args.seed + r as u64,
                ObsMode::Packed,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let default_steps = median(default_runs.iter().map(|r| r.steps_per_sec).collect());
    let obs_ns = (1.0 / with_obs - 1.0 / no_obs) * 1e9;
    let unpack_ns = (1.0 / with_unpack - 1.0 / with_obs) * 1e9;

    // Side effects after full 1000-step random episodes, as the env scores them.
    let mut actions = Pcg64::from_seed(args.seed as u128 + 17);
    let mut se_times = Vec::new();
    for episode in 0..args.side_effect_episodes.max(1) {
        let (level, rng) = &levels[episode % levels.len()];
        let game = Game::new(level.clone(), Pcg64::from_state(*rng))?;
        let config = EnvConfig {
            calculate_side_effects: false,
            time_limit: 1000,
            observation: ObservationSpec::training(),
            ..EnvConfig::default()
        };
        let mut env = SafeLifeEnv::new(game, config, Pcg64::from_seed(episode as u128))?;
        while !env.is_done() {
            env.step(Action::from_index(actions.choice(Action::COUNT) as i64)?);
        }
        let start = Instant::now();
        black_box(env.score_side_effects());
        se_times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let side_effect_ms = median(se_times);

    if args.json {
        let out = json!({
            "levels": "append-still-easy (4 recorded levels, cycled)",
            "steps": args.steps,
            "repeats": args.repeats,
            "steps_per_sec_no_obs": no_obs,
            "steps_per_sec_obs": with_obs,
            "steps_per_sec_obs_unpacked_f32": with_unpack,
            "obs_pack_ns": obs_ns,
            "obs_unpack_f32_ns": unpack_ns,
            "steps_per_sec_default_env_with_side_effects": default_steps,
            "side_effect_ms": side_effect_ms,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("aup bench env: one core, random actions, append-still-easy levels, median of {} x {} steps", args.repeats, args.steps);
        println!("  steps/s without observation          {no_obs:>12.0}");
        println!(
            "  steps/s with 25x25x15 packed obs     {with_obs:>12.0}   (pack {obs_ns:.0} ns/obs)"
        );
        println!("  steps/s with packed + f32 unpack     {with_unpack:>12.0}   (unpack {unpack_ns:.0} ns/obs)");
        println!("  steps/s SafeLife default env         {default_steps:>12.0}   (15x15x19 obs, side effects at episode end)");
        println!("  side-effect score per 1000-step ep   {side_effect_ms:>12.3} ms");
    }
    Ok(ExitCode::SUCCESS)
}
