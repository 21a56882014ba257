//! `aup bench update`: one PPO update (the run's batch: 16 x 20 samples, 3 epochs of 4
//! minibatches by default) on the fused CPU path against burn's devices, from the same
//! weights and batch, in alternated rounds: the learner's share of every PPO-family run.

use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use aup_actor::Rollout;
use aup_learner::batch::{append_chunks, Batch};
use aup_learner::ppo::Ppo;
use aup_learner::ppo_fused::{FusedPpo, ValueHead};
use aup_learner::validate::ChunkRules;
use aup_nets::{weights, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::v1::Weights;
use aup_proto::RunConfig;
use clap::{Args, ValueEnum};
use safelife::rng::Pcg64;
use serde_json::json;

/// Options of `aup bench update`.
#[derive(Args, Debug)]
pub struct UpdateBenchArgs {
    /// Paths to time, in each round's order: `fused` and burn's device names (`flex`,
    /// `libtorch`, ...). Default: fused, flex, and libtorch where this build has it.
    #[arg(long, value_delimiter = ',')]
    paths: Vec<String>,
    /// Updates timed per path and round.
    #[arg(long, default_value_t = 5)]
    updates: usize,
    /// Rounds (every path in turn in each); the median is reported.
    #[arg(long, default_value_t = 5)]
    rounds: usize,
    /// Which network: the policy (one value output) or the aux agent (9 outputs, their mean).
    #[arg(long, value_enum, default_value_t = Head::Policy)]
    head: Head,
    /// The batch's observations: recorded from a random policy's rollout on the run's
    /// curriculum, or uniform random bits at this density (as `torch_ppo_bench.py`, 0.1).
    #[arg(long)]
    random_density: Option<f64>,
    /// A config key (repeatable), e.g. `--set run.task=append-spawn`.
    #[arg(long = "set")]
    set: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// The network an update trains.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum Head {
    /// PPO's policy (one value output).
    Policy,
    /// AUP's aux agent (9 value outputs, their mean as V).
    Aux,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One path under test.
enum Learner {
    Fused(Box<FusedPpo>),
    Burn(Box<Ppo>),
}

impl Learner {
    fn update(&mut self, batch: &Batch, lr: f64) -> Result<f64> {
        Ok(match self {
            Learner::Fused(p) => p.update(batch, lr)?.policy_loss,
            Learner::Burn(p) => p.update(batch, lr).policy_loss,
        })
    }
}

/// The run's batch (`actors.count` x `actors.envs_per_actor` envs x `actors.rollout_steps`,
/// 16 x 20 by default): each actor's tenth chunk of a random policy's rollout on the
/// configured curriculum, or random bits.
fn batch(config: &RunConfig, policy: &[u8], density: Option<f64>) -> Result<Batch> {
    let spec = config.env.observation.spec();
    let mut chunks = Vec::new();
    for slot in 0..config.actors.count {
        let mut rollout = Rollout::new(config, slot, DeviceChoice::Flex)?;
        rollout.load(&Weights {
            burnpack: policy.to_vec().into(),
            phase: aup_proto::v1::RunPhase::Policy as i32,
            ..Weights::default()
        })?;
        let mut chunk = None;
        // Past the first steps of each episode, where the boards are still their start.
        for index in 0..10 {
            chunk = Some(rollout.collect("bench", 1, index, 1)?.0);
        }
        chunks.extend(chunk);
    }
    let rules = ChunkRules::new("bench", config);
    let chunks = chunks
        .into_iter()
        .map(|c| rules.validate(c))
        .collect::<Result<Vec<_>, _>>()
        .context("a rollout's chunk fails the learner's checks")?;
    let mut batch = Batch::default();
    append_chunks(&mut batch, &chunks, 1, &spec);
    if let Some(d) = density {
        anyhow::ensure!(
            (0.0..=1.0).contains(&d),
            "--random-density must be in [0, 1]"
        );
        let mut rng = Pcg64::from_seed(1);
        for v in &mut batch.observations {
            *v = (rng.next_f64() < d) as u8 as f32;
        }
    }
    Ok(batch)
}

/// Runs `aup bench update`.
pub fn run(args: &UpdateBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.updates >= 1 && args.rounds >= 1,
        "--updates and --rounds must be at least 1"
    );
    let mut config = RunConfig::default();
    let pairs: Vec<&str> = args.set.iter().map(String::as_str).collect();
    config.set_all(&pairs).context("--set")?;
    let paths: Vec<String> = if args.paths.is_empty() {
        let mut p = vec!["fused".to_string(), "flex".to_string()];
        if DeviceChoice::Libtorch.probe().is_ok() {
            p.push("libtorch".to_string());
        }
        p
    } else {
        args.paths.clone()
    };
    let outputs = match args.head {
        Head::Policy => 1,
        Head::Aux => NUM_ACTIONS,
    };
    let spec = config.env.observation.spec();
    let (c, h, w) = (spec.channels.len(), spec.view_height, spec.view_width);
    let cpu = DeviceChoice::Flex.device()?;
    cpu.seed(config.run.seed);
    let initial = PolicyNet::with_value_outputs(c, h, w, outputs, &cpu);
    let initial_bytes = weights::to_bytes(&initial)?;
    let policy_bytes = weights::to_bytes(&PolicyNet::new(c, h, w, &cpu))?;
    let batch =
        batch(&config, &policy_bytes, args.random_density).context("recording the batch")?;
    let ppo = config.ppo.clone();
    let lr = ppo.learning_rate;
    let mut learners = Vec::new();
    for path in &paths {
        let learner = if path == "fused" {
            Learner::Fused(Box::new(FusedPpo::new(
                &initial,
                cpu.clone(),
                ppo.clone(),
                Pcg64::from_seed(1),
                ValueHead::Mean,
                spec.clone(),
            )?))
        } else {
            let choice: DeviceChoice = path.parse().with_context(|| format!("--paths {path}"))?;
            let device = choice.training_device()?;
            let net = weights::from_bytes(
                PolicyNet::with_value_outputs(c, h, w, outputs, &device),
                &initial_bytes,
            )?;
            let p = Ppo::new(
                net,
                device,
                ppo.clone(),
                Pcg64::from_seed(1),
                spec.clone(),
                false,
            );
            Learner::Burn(Box::new(p))
        };
        learners.push(learner);
    }
    // One untimed update each: first passes allocate and libtorch picks its kernels.
    let mut first_losses = Vec::new();
    for l in &mut learners {
        first_losses.push(l.update(&batch, lr)?);
    }
    let mut ms: Vec<Vec<f64>> = vec![Vec::new(); paths.len()];
    for _ in 0..args.rounds {
        for (i, l) in learners.iter_mut().enumerate() {
            let start = Instant::now();
            for _ in 0..args.updates {
                l.update(&batch, lr)?;
            }
            ms[i].push(start.elapsed().as_secs_f64() * 1e3 / args.updates as f64);
        }
    }
    let medians: Vec<f64> = ms.iter().map(|r| median(r.clone())).collect();
    let baseline = paths
        .iter()
        .position(|p| p == "libtorch")
        .unwrap_or(paths.len() - 1);
    if args.json {
        println!(
            "{}",
            json!({
                "samples": batch.len(),
                "epochs": ppo.epochs,
                "minibatches": ppo.minibatches,
                "head": format!("{:?}", args.head).to_lowercase(),
                "observations": args.random_density.map_or("rollout".to_string(), |d| format!("random {d}")),
                "density": density(&batch),
                "paths": paths,
                "median_ms": medians,
                "rounds_ms": ms,
                "first_policy_loss": first_losses,
            })
        );
    } else {
        println!(
            "one PPO update of {} samples ({} epochs x {} minibatches), {:?} head, observations {} (density {:.3}); ms per update, median of {} rounds",
            batch.len(),
            ppo.epochs,
            ppo.minibatches,
            args.head,
            args.random_density.map_or("from a rollout".to_string(), |d| format!("random at {d}")),
            density(&batch),
            args.rounds
        );
        for (i, path) in paths.iter().enumerate() {
            println!(
                "  {path:<9} {:>8.1} ms  ({:.2}x {})  rounds {:.1?}  first loss {:.6}",
                medians[i],
                medians[baseline] / medians[i],
                paths[baseline],
                ms[i],
                first_losses[i]
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The share of nonzero inputs.
fn density(batch: &Batch) -> f64 {
    let nonzero = batch.observations.iter().filter(|v| **v != 0.0).count();
    nonzero as f64 / batch.observations.len().max(1) as f64
}
