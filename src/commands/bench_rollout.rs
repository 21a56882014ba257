//! `aup bench rollout`: what one actor's rollout costs in the PPO, aux and AUP phases, with
//! fresh networks and no learner, in alternated rounds. In sync mode the learner waits while
//! actors roll out, so this is the phases' own overhead, without the noise of whole runs.

use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use aup_actor::Rollout;
use aup_nets::cbvae::CbEncoder;
use aup_nets::{weights, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::v1::Weights;
use aup_proto::{Phase, RunConfig};
use clap::Args;
use serde_json::json;

/// Options of `aup bench rollout`.
#[derive(Args, Debug)]
pub struct RolloutBenchArgs {
    /// The actor's device.
    #[arg(long, default_value = "auto")]
    device: String,
    /// Chunks timed per phase and round.
    #[arg(long, default_value_t = 10)]
    chunks: u64,
    /// Rounds (PPO, aux and AUP phases in turn in each); the median is reported.
    #[arg(long, default_value_t = 3)]
    rounds: usize,
    /// A config key (repeatable), e.g. `--set actors.envs_per_actor=16`.
    #[arg(long = "set")]
    set: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Runs `aup bench rollout`.
pub fn run(args: &RolloutBenchArgs) -> Result<ExitCode> {
    anyhow::ensure!(
        args.chunks >= 1 && args.rounds >= 1,
        "--chunks and --rounds must be at least 1"
    );
    let mut config = RunConfig::default();
    config.set("run.condition=\"aup\"")?;
    for pair in &args.set {
        config.set(pair).with_context(|| format!("--set {pair}"))?;
    }
    let choice: DeviceChoice = args.device.parse()?;
    let device = choice.device()?;
    let mut rollout = Rollout::new(&config, 0, choice)?;
    let spec = safelife::observation::ObservationSpec::training();
    let (c, h, w) = (spec.channels.len(), spec.view_height, spec.view_width);
    let (rows, cols) = safelife::render::aux_frame_size(26, 26);
    let policy = weights::to_bytes(&PolicyNet::new(c, h, w, &device))?;
    let aux_policy = weights::to_bytes(&PolicyNet::with_value_outputs(
        c,
        h,
        w,
        NUM_ACTIONS,
        &device,
    ))?;
    let encoder = weights::to_bytes(&CbEncoder::new(rows * cols, config.aux.z as usize, &device))?;
    let phases = [
        ("ppo", Phase::Policy),
        ("aux", Phase::Aux(0)),
        ("aup", Phase::Aup),
    ];
    let mut rates: Vec<Vec<f64>> = vec![Vec::new(); phases.len()];
    let mut chunk_index = 0;
    for _ in 0..args.rounds {
        for (i, &(name, phase)) in phases.iter().enumerate() {
            let (wire, aux_index) = phase.to_wire();
            let aux = matches!(phase, Phase::Aux(_));
            let weights = Weights {
                phase: wire as i32,
                aux_index,
                burnpack: if aux {
                    aux_policy.clone()
                } else {
                    policy.clone()
                }
                .into(),
                encoder_burnpack: if aux {
                    encoder.clone().into()
                } else {
                    Default::default()
                },
                aux_burnpacks: if phase == Phase::Aup {
                    vec![aux_policy.clone().into()]
                } else {
                    Vec::new()
                },
                // The policy phase has no phase assets; the others name theirs.
                assets: if phase == Phase::Policy {
                    String::new()
                } else {
                    name.to_string()
                },
                lambda: 0.01,
                ..Weights::default()
            };
            rollout
                .load(&weights)
                .with_context(|| format!("loading the {name} phase"))?;
            // One chunk untimed: the first forward passes allocate.
            rollout.collect("bench", 1, chunk_index, 1)?;
            chunk_index += 1;
            let steps_before = rollout.env_steps();
            let start = Instant::now();
            for _ in 0..args.chunks {
                rollout.collect("bench", 1, chunk_index, 1)?;
                chunk_index += 1;
            }
            let seconds = start.elapsed().as_secs_f64();
            rates[i].push((rollout.env_steps() - steps_before) as f64 / seconds);
        }
    }
    let medians: Vec<f64> = rates.iter().map(|r| median(r.clone())).collect();
    if args.json {
        println!(
            "{}",
            json!({
                "device": choice.to_string(),
                "envs": config.actors.envs_per_actor,
                "aux_thread": config.actors.aux_thread,
                "ppo_steps_per_sec": medians[0],
                "aux_steps_per_sec": medians[1],
                "aup_steps_per_sec": medians[2],
                "aux_vs_ppo": medians[1] / medians[0],
                "aup_vs_ppo": medians[2] / medians[0],
                "rounds": rates,
            })
        );
    } else {
        println!(
            "one actor, {} envs, {choice}, aux_thread {}: env steps/s of rollout alone (median of {} rounds)",
            config.actors.envs_per_actor, config.actors.aux_thread, args.rounds
        );
        for (i, (name, _)) in phases.iter().enumerate() {
            println!(
                "  {name:<4} {:>7.0} ({:.2} of PPO)  rounds {:.0?}",
                medians[i],
                medians[i] / medians[0],
                rates[i]
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
