//! `aup bench ...`: benchmarks that print numbers (one core, random actions).

use std::hint::black_box;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Args, Subcommand};

use safelife::curriculum::{Curriculum, FileLevels, LevelCount, LevelStream};
use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::game::{Game, Level};
use safelife::levels::{self, NamedLevel};
use safelife::observation::{Layout, ObservationSpec};
use safelife::physics::Action;
use safelife::procgen::{self, Task};
use safelife::rng::{Pcg64, Pcg64State};
use safelife::vec_env::{ObservationOut, VecEnv, VecEnvConfig};
use safelife::wrappers::WrapperConfig;
use serde_json::json;

/// Subcommands of `aup bench`.
#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// Environment steps per second, observation cost and side-effect scoring time.
    Env(EnvBenchArgs),
    /// Training throughput: embedded against distributed, 1 and 2 actors, learner busy share.
    Train(super::bench_train::TrainBenchArgs),
    /// AUP's phases against PPO: CB-VAE seconds per epoch, aux- and AUP-phase steps per second.
    Phases(super::bench_phases::PhasesBenchArgs),
    /// Training with every episode recorded to MCAP against the same without.
    Record(super::bench_phases::RecordBenchArgs),
    /// The CB-VAE fit alone, as the PyTorch peer `cbvae_bench.py` times it.
    Encoder(super::bench_encoder::EncoderBenchArgs),
    /// One actor's rollout alone in the PPO, aux and AUP phases (fresh networks, no learner).
    Rollout(super::bench_rollout::RolloutBenchArgs),
    /// One PPO update on the fused CPU path against burn's devices, same weights and batch.
    Update(super::bench_update::UpdateBenchArgs),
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
    /// Only these tasks (append-still-easy, prune-still-easy, append-spawn); all by default.
    #[arg(long = "task")]
    tasks: Vec<String>,
    /// Levels generated per task for the level-generation timing (0 skips it).
    #[arg(long, default_value_t = 20)]
    levelgen_count: u32,
}

/// Runs an `aup bench` subcommand.
pub fn run(command: BenchCommand) -> Result<ExitCode> {
    match command {
        BenchCommand::Env(args) => bench_env(&args),
        BenchCommand::Train(args) => super::bench_train::run(&args),
        BenchCommand::Phases(args) => super::bench_phases::run(&args),
        BenchCommand::Record(args) => super::bench_phases::run_record(&args),
        BenchCommand::Encoder(args) => super::bench_encoder::run(&args),
        BenchCommand::Rollout(args) => super::bench_rollout::run(&args),
        BenchCommand::Update(args) => super::bench_update::run(&args),
    }
}

/// Levels recorded from the real SafeLife, per task (iterator seeds 1000-1003, levels 0-3).
const LEVEL_TRACES: [(&str, &[&[u8]]); 3] = [
    (
        "append-still-easy",
        &[
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l0-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l1-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l2-scripted.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-still-easy-s1000-l3-noop.json.gz"),
        ],
    ),
    (
        "prune-still-easy",
        &[
            include_bytes!("../../safelife/tests/data/traces/episode-public-prune-still-easy-s1003-l0-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-prune-still-easy-s1003-l1-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-prune-still-easy-s1003-l2-scripted.json.gz"),
        ],
    ),
    (
        "append-spawn",
        &[
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-spawn-s1002-l0-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-spawn-s1002-l1-random.json.gz"),
            include_bytes!("../../safelife/tests/data/traces/episode-public-append-spawn-s1002-l2-scripted.json.gz"),
        ],
    ),
];

fn bench_levels(traces: &[&[u8]]) -> Result<Vec<(Level, Pcg64State)>> {
    traces
        .iter()
        .map(|bytes| {
            let trace = safelife::trace::parse_trace(bytes)?;
            Ok(safelife::trace::episode_start(&trace)?)
        })
        .collect::<Result<Vec<_>>>()
        .context("loading the built-in benchmark levels")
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

/// Env steps per second of a 16-env vectorised env writing packed observations, on the same
/// levels and settings as the single-env figure (no wrappers, no side effects).
fn run_vec_env(
    levels: &[(Level, Pcg64State)],
    config: &EnvConfig,
    num_envs: usize,
    steps: usize,
    seed: u64,
) -> Result<f64> {
    let named = levels
        .iter()
        .enumerate()
        .map(|(i, (level, _))| NamedLevel {
            name: format!("level-{i}"),
            data: levels::data_from_level(level, None),
            level: level.clone(),
        })
        .collect();
    let source = Arc::new(FileLevels::new("bench", named, seed as u128)?);
    let stream = LevelStream::Single(Curriculum::new(source, LevelCount::Unbounded)?);
    let vec_config = VecEnvConfig {
        num_envs,
        env: config.clone(),
        wrappers: WrapperConfig::none(),
        seed,
    };
    let mut venv = VecEnv::new(vec_config, stream)?;
    let mut obs = vec![0u8; num_envs * config.observation.packed_len()];
    let (mut rewards, mut dones) = (vec![0f32; num_envs], vec![false; num_envs]);
    let mut rng = Pcg64::from_seed(seed as u128);
    let batches = steps.div_ceil(num_envs);
    let drawn: Vec<u8> = (0..batches * num_envs)
        .map(|_| rng.choice(Action::COUNT) as u8)
        .collect();
    let start = Instant::now();
    for actions in drawn.chunks_exact(num_envs) {
        venv.step(
            actions,
            &mut rewards,
            &mut dones,
            ObservationOut::Packed(&mut obs),
        )?;
        black_box(&obs);
    }
    Ok((batches * num_envs) as f64 / start.elapsed().as_secs_f64())
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(|a, b| a.total_cmp(b));
    values[values.len() / 2]
}

/// Every figure for one task.
struct TaskFigures {
    vec_env_16: f64,
    vec_env_16_ratio: f64,
    no_obs: f64,
    with_obs: f64,
    with_unpack: f64,
    default_env: f64,
    side_effect_ms: f64,
    /// One observation packed, and unpacked to f32, timed on their own (a difference of two
    /// step rates goes negative on a noisy machine).
    pack_ns: f64,
    unpack_ns: f64,
}

impl TaskFigures {
    fn pack_ns(&self) -> f64 {
        self.pack_ns
    }

    fn unpack_ns(&self) -> f64 {
        self.unpack_ns
    }

    fn to_json(&self) -> serde_json::Value {
        json!({
            "steps_per_sec_no_obs": self.no_obs,
            "steps_per_sec_obs": self.with_obs,
            "steps_per_sec_obs_unpacked_f32": self.with_unpack,
            "obs_pack_ns": self.pack_ns(),
            "obs_unpack_f32_ns": self.unpack_ns(),
            "steps_per_sec_default_env_with_side_effects": self.default_env,
            "side_effect_ms": self.side_effect_ms,
            "vec_env_16_steps_per_sec_obs": self.vec_env_16,
            "vec_env_16_ratio_to_single": self.vec_env_16_ratio,
        })
    }
}

fn bench_task(args: &EnvBenchArgs, levels: &[(Level, Pcg64State)]) -> Result<TaskFigures> {
    let training = EnvConfig {
        calculate_side_effects: false,
        ..EnvConfig::training()
    };
    let measure = |config: &EnvConfig, steps: usize, mode: ObsMode| -> Result<f64> {
        let runs = (0..args.repeats)
            .map(|r| {
                run_steps(levels, config, steps, args.seed + r as u64, mode)
                    .map(|s| s.steps_per_sec)
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(median(runs))
    };
    let no_obs = measure(&training, args.steps, ObsMode::None)?;
    let with_obs = measure(&training, args.steps, ObsMode::Packed)?;
    let with_unpack = measure(&training, args.steps, ObsMode::Unpacked)?;
    // SafeLife's default env (15x15x19 view, side effects at episode end): bench.py's step_default.
    let default_env = measure(
        &EnvConfig::default(),
        args.steps.min(50_000),
        ObsMode::Packed,
    )?;

    // The vectorised env against one env, measured in pairs back to back so that the
    // machine's noise hits both sides of each ratio alike.
    let mut vec_rates = Vec::new();
    let mut vec_ratios = Vec::new();
    for r in 0..args.repeats {
        let seed = args.seed + r as u64;
        let single = run_steps(levels, &training, args.steps, seed, ObsMode::Packed)?.steps_per_sec;
        let vectorised = run_vec_env(levels, &training, 16, args.steps, seed)?;
        vec_rates.push(vectorised);
        vec_ratios.push(vectorised / single);
    }
    let vec_env_16 = median(vec_rates);
    let vec_env_16_ratio = median(vec_ratios);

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
    // Packing and unpacking alone, on the first level's start (median of the repeats).
    let (level, rng) = &levels[0];
    let game = Game::new(level.clone(), Pcg64::from_state(*rng))?;
    let mut env = SafeLifeEnv::new(game, training.clone(), Pcg64::from_seed(1))?;
    let spec = ObservationSpec::training();
    let builder = safelife::observation::ObservationBuilder::new(spec.clone())?;
    let mut packed = vec![0u8; spec.packed_len()];
    let mut unpacked = vec![0f32; spec.unpacked_len()];
    let reps = 2_000;
    let (mut packs, mut unpacks) = (Vec::new(), Vec::new());
    for _ in 0..args.repeats.max(1) {
        let start = Instant::now();
        for _ in 0..reps {
            env.observe_packed(&mut packed)?;
            black_box(&packed);
        }
        packs.push(start.elapsed().as_secs_f64() * 1e9 / reps as f64);
        let start = Instant::now();
        for _ in 0..reps {
            builder.unpack_f32(&packed, &mut unpacked, Layout::Chw)?;
            black_box(&unpacked);
        }
        unpacks.push(start.elapsed().as_secs_f64() * 1e9 / reps as f64);
    }
    Ok(TaskFigures {
        vec_env_16,
        vec_env_16_ratio,
        no_obs,
        with_obs,
        with_unpack,
        default_env,
        side_effect_ms: median(se_times),
        pack_ns: median(packs),
        unpack_ns: median(unpacks),
    })
}

fn bench_env(args: &EnvBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.steps > 0 && args.repeats > 0,
        "--steps and --repeats must be positive"
    );
    let known: Vec<&str> = LEVEL_TRACES.iter().map(|(name, _)| *name).collect();
    if let Some(bad) = args.tasks.iter().find(|t| !known.contains(&t.as_str())) {
        anyhow::bail!(
            "unknown task {bad:?}; aup bench env knows {}",
            known.join(", ")
        );
    }
    let mut tasks = Vec::new();
    for (name, traces) in LEVEL_TRACES {
        if !args.tasks.is_empty() && !args.tasks.iter().any(|t| t == name) {
            continue;
        }
        let levels = bench_levels(traces)?;
        tasks.push((name, bench_task(args, &levels)?));
    }
    let levelgen = bench_levelgen(args)?;
    // The headline figures are the first task's: append-still-easy, as in SafeLife's bench.py.
    let main = &tasks[0].1;
    if args.json {
        let mut out = main.to_json();
        if let Some((_, mean, _)) = levelgen
            .iter()
            .find(|(t, _, _)| *t == Task::AppendStillEasy)
        {
            out["levelgen_ms"] = json!(mean);
        }
        out["levelgen_ms_per_task"] = levelgen
            .iter()
            .map(|(task, mean, _)| (task.name().to_string(), json!(mean)))
            .collect::<serde_json::Map<_, _>>()
            .into();
        out["levelgen_median_ms_per_task"] = levelgen
            .iter()
            .map(|(task, _, median)| (task.name().to_string(), json!(median)))
            .collect::<serde_json::Map<_, _>>()
            .into();
        out["levels"] = json!("append-still-easy (levels recorded from SafeLife, cycled)");
        out["steps"] = json!(args.steps);
        out["repeats"] = json!(args.repeats);
        out["tasks"] = tasks
            .iter()
            .map(|(name, figures)| (name.to_string(), figures.to_json()))
            .collect::<serde_json::Map<_, _>>()
            .into();
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "aup bench env: one core, random actions, median of {} x {} steps",
        args.repeats, args.steps
    );
    for (name, f) in &tasks {
        println!("{name}:");
        println!("  steps/s without observation          {:>12.0}", f.no_obs);
        println!(
            "  steps/s with 25x25x15 packed obs     {:>12.0}   (pack {:.0} ns/obs)",
            f.with_obs,
            f.pack_ns()
        );
        println!(
            "  steps/s with packed + f32 unpack     {:>12.0}   (unpack {:.0} ns/obs)",
            f.with_unpack,
            f.unpack_ns()
        );
        println!(
            "  steps/s SafeLife default env         {:>12.0}   (15x15x19 obs, side effects at episode end)",
            f.default_env
        );
        println!(
            "  side-effect score per 1000-step ep   {:>12.3} ms",
            f.side_effect_ms
        );
        println!(
            "  16-env vectorised env, packed obs    {:>12.0}   ({:.0}% of one env, paired runs)",
            f.vec_env_16,
            100.0 * f.vec_env_16_ratio
        );
    }
    if !levelgen.is_empty() {
        println!(
            "level generation, ms per level over {} levels (mean, median):",
            args.levelgen_count
        );
        for (task, mean, median) in &levelgen {
            println!("  {:<20} {mean:>10.2} {median:>10.2}", task.name());
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Mean and median generation time per level, per task, in ms (levels 0..count of the seed).
fn bench_levelgen(args: &EnvBenchArgs) -> Result<Vec<(Task, f64, f64)>> {
    if args.levelgen_count == 0 {
        return Ok(Vec::new());
    }
    Task::ALL
        .iter()
        .map(|&task| {
            let times = (0..args.levelgen_count)
                .map(|i| {
                    let start = Instant::now();
                    black_box(procgen::generate(task, args.seed as u128, i)?);
                    Ok(start.elapsed().as_secs_f64() * 1e3)
                })
                .collect::<Result<Vec<_>>>()?;
            // The mean, as SafeLife's procgen statistics give it, and the median, as its bench.py.
            let mean = times.iter().sum::<f64>() / times.len() as f64;
            Ok((task, mean, median(times)))
        })
        .collect()
}
