//! Where a learner starts: fresh from the run seed, from the newest good checkpoint, or from
//! another run's aux phase; and each phase's algorithm, built from the run seed.

use std::path::Path;

use aup_nets::{Device, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::config::{QHead, UpdateKind};
use aup_proto::{Condition, Phase, RunConfig};
use bytes::Bytes;
use safelife::rng::Pcg64;

use crate::algorithm::Algorithm;
use crate::checkpoint::{self, Checkpoint, LearnerState};
use crate::dqn::Dqn;
use crate::encoder::phase::EncoderPhase;
use crate::inherit;
use crate::intake::IntakeCounters;
use crate::ppo::Ppo;
use crate::ppo_fused::{FusedPpo, ValueHead};
use crate::trainer::seeds;
use crate::LearnerError;

/// The state a learner starts training from.
pub(crate) struct Start {
    /// The phase's algorithm, restored or fresh.
    pub algorithm: Box<dyn Algorithm>,
    pub phase: Phase,
    pub version: u64,
    pub trained_steps: u64,
    pub lambda: f64,
    /// Fitted encoders and frozen aux networks so far.
    pub encoders: Vec<Bytes>,
    pub aux: Vec<Bytes>,
    pub counters: IntakeCounters,
    /// The frames and the fit under way, for a learner that starts in the encoder phase.
    pub encoding: EncoderPhase,
    /// The version of the checkpoint it resumed from, if any.
    pub resumed: Option<u64>,
    /// The learning rate's factor after rollbacks, and their count.
    pub lr_scale: f64,
    pub rollbacks: u32,
}

/// Where the learner of `config` starts: from the newest good checkpoint in `checkpoint_dir`
/// when `resume` (fresh when there is none), else fresh or from `aux.from_checkpoint`.
pub(crate) fn start(
    config: &RunConfig,
    checkpoint_dir: &Path,
    resume: bool,
    training_device: &Device,
    device: DeviceChoice,
) -> Result<Start, LearnerError> {
    let schedule = config.schedule();
    let saved = match resume {
        true => newest_good(checkpoint_dir, config, training_device, device)?,
        false => None,
    };
    if resume && saved.is_none() {
        tracing::warn!(dir = %checkpoint_dir.display(), "--resume: no checkpoint yet, starting fresh");
    }
    if config.run.condition != Condition::Dqn {
        let path = config.ppo.update.resolve(device.is_cpu()).name();
        tracing::info!(update = %path, device = %device, "PPO's update");
    }
    let Some((mut saved, phase, algorithm)) = saved else {
        let phase = schedule.first_phase();
        let (mut trained_steps, mut lambda) = (0, 0.0);
        let (mut encoders, mut aux) = (Vec::new(), Vec::new());
        if let Some(path) = &config.aux.from_checkpoint {
            let inherited = inherit::inherit(path, config, training_device)?;
            for difference in &inherited.differences {
                tracing::warn!(source = %inherited.checkpoint.display(), %difference, "the aux phase taken was trained under another setting");
            }
            (trained_steps, _) = schedule.start();
            lambda = schedule.lambda_at(trained_steps);
            (encoders, aux) = (inherited.encoders, inherited.aux);
            tracing::info!(
                source = %inherited.checkpoint.display(),
                trained_steps,
                "aux phase taken from another run; starting at the AUP phase"
            );
        }
        let fresh = Start {
            algorithm: build_algorithm(config, phase, training_device, device)?,
            phase,
            version: 0,
            trained_steps,
            lambda,
            encoders,
            aux,
            counters: IntakeCounters::default(),
            encoding: EncoderPhase::empty(),
            resumed: None,
            lr_scale: 1.0,
            rollbacks: 0,
        };
        return Ok(fresh);
    };
    let state = &saved.state;
    let fit = saved
        .fit
        .take()
        .map(|bytes| (state.fit_epochs, bytes, state.frames_sha256.clone()));
    let encoding = if phase == Phase::Encoder {
        EncoderPhase::resume(&checkpoint_dir.join("frames.u8"), fit)?
    } else {
        EncoderPhase::empty()
    };
    // DQN's replay memory is not checkpointed: it warms up again.
    tracing::info!(
        version = state.policy_version,
        trained_steps = state.trained_steps,
        phase = phase.name(),
        condition = %config.run.condition,
        "resumed from checkpoint"
    );
    Ok(Start {
        algorithm,
        phase,
        version: state.policy_version,
        trained_steps: state.trained_steps,
        lambda: state.lambda,
        counters: IntakeCounters {
            accepted_steps: state.accepted_steps,
            stale_steps: state.stale_steps,
            rejected_chunks: state.rejected_chunks,
            duplicate_chunks: 0,
        },
        encoding,
        resumed: Some(state.policy_version),
        lr_scale: state.lr_scale,
        rollbacks: state.rollbacks,
        encoders: saved.encoders.into_iter().map(Bytes::from).collect(),
        aux: saved.aux.into_iter().map(Bytes::from).collect(),
    })
}

/// The condition's algorithm, fresh, for `phase`.
pub(crate) fn build_algorithm(
    config: &RunConfig,
    phase: Phase,
    device: &Device,
    choice: DeviceChoice,
) -> Result<Box<dyn Algorithm>, LearnerError> {
    match config.run.condition {
        Condition::Dqn => {
            let seeds = seeds(config).child(8);
            device.seed(seeds.generate_state_u64(1)[0]);
            Ok(Box::new(Dqn::new(
                config.dqn.clone(),
                &config.env.observation.spec(),
                Pcg64::from_seed_sequence(&seeds),
                device.clone(),
            )))
        }
        _ => match config.ppo.update.resolve(choice.is_cpu()) {
            UpdateKind::Fused => {
                // The fused update starts from a network made on the CPU device, so its run
                // does not depend on which burn device the binary has.
                let cpu = DeviceChoice::Flex.device()?;
                let ppo = build_ppo(config, phase, &cpu);
                let value_head = if ppo.per_action_q {
                    ValueHead::PerAction
                } else {
                    ValueHead::Mean
                };
                Ok(Box::new(FusedPpo::new(
                    &ppo.net, cpu, ppo.config, ppo.rng, value_head, ppo.spec,
                )?))
            }
            _ => Ok(Box::new(build_ppo(config, phase, device))),
        },
    }
}

/// A fresh PPO learner for `phase`: the aux agents have one value output per action and their
/// own entropy coefficient; the AUP and plain policies are SafeLife's network.
fn build_ppo(config: &RunConfig, phase: Phase, device: &Device) -> Ppo {
    let spec = config.env.observation.spec();
    let seeds = seeds(config);
    // Each phase's network starts from its own seed, so resuming anywhere re-creates it.
    let (stream, outputs) = match phase {
        Phase::Aux(i) => (10 + i, NUM_ACTIONS),
        Phase::Aup => (9, 1),
        _ => (0, 1),
    };
    let net_seed = if stream == 0 {
        seeds.generate_state_u64(1)[0]
    } else {
        seeds.child(stream).generate_state_u64(1)[0]
    };
    device.seed(net_seed);
    let net = PolicyNet::with_value_outputs(
        spec.channels.len(),
        spec.view_height,
        spec.view_width,
        outputs,
        device,
    );
    let rng = Pcg64::from_seed_sequence(&seeds.child(stream));
    let mut ppo_config = config.ppo.clone();
    let mut per_action_q = false;
    if let Phase::Aux(_) = phase {
        ppo_config.entropy_coef = config.aux.entropy_coef;
        per_action_q = config.aux.q_head == QHead::PerAction;
    }
    Ppo::new(net, device.clone(), ppo_config, rng, spec, per_action_q)
}

fn phase_from_state(state: &LearnerState) -> Result<Phase, LearnerError> {
    Phase::from_name(&state.phase, state.aux_index).ok_or_else(|| {
        LearnerError::Checkpoint(format!(
            "state.json names no phase: {:?} (one of explore, encoder, aux, aup, policy)",
            state.phase
        ))
    })
}

/// A checkpoint read back, its phase, and the algorithm restored from it.
type Resumed = (Checkpoint, Phase, Box<dyn Algorithm>);

/// The newest checkpoint in `dir` that verifies, parses and holds finite weights, restored;
/// each one passed over is named in a warning. None when there are none at all; an error
/// naming the newest one's problem when none is good.
pub(crate) fn newest_good(
    dir: &Path,
    config: &RunConfig,
    device: &Device,
    choice: DeviceChoice,
) -> Result<Option<Resumed>, LearnerError> {
    let candidates = checkpoint::list(dir)?;
    let mut newest_problem = None;
    for (version, path) in candidates.iter().rev() {
        let attempt = (|| {
            let mut saved = checkpoint::read(path)?;
            let phase = phase_from_state(&saved.state)?;
            let mut algorithm = build_algorithm(config, phase, device, choice)?;
            algorithm.restore(&mut saved)?;
            if !algorithm.finite() {
                return Err(LearnerError::NonFiniteWeights(path.clone()));
            }
            Ok((saved, phase, algorithm))
        })();
        match attempt {
            Ok(found) => {
                if newest_problem.is_some() {
                    tracing::warn!(checkpoint = %path.display(), "resuming from this earlier checkpoint instead");
                }
                return Ok(Some(found));
            }
            Err(e) => {
                tracing::warn!(version, error = %e, "checkpoint unusable; falling back to the previous one");
                newest_problem.get_or_insert(e);
            }
        }
    }
    match newest_problem {
        None => Ok(None),
        Some(e) => Err(LearnerError::NoUsableCheckpoint {
            dir: dir.to_path_buf(),
            tried: candidates.len(),
            newest: Box::new(e),
        }),
    }
}
