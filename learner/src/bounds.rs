//! What a chunk's rewards, values and penalties may be in each phase: the environment's
//! bounds (`aup_proto::env_bounds`) for the game's rewards, and the frozen networks' own
//! output bounds (`aup_nets::interval`) for the aux reward and AUP's penalty. A chunk outside
//! them is refused whole before it can reach a batch.

use aup_nets::cbvae::CbEncoder;
use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::interval::{encoder_bounds, penalty_bound, value_head_bounds};
use aup_nets::PolicyNet;
use aup_proto::config::{AupScale, RewardFrom};
use aup_proto::env_bounds::{EnvBounds, MAX_NORMAL_DRAW, REWARD_MARGIN};
use aup_proto::v1::RolloutChunk;
use aup_proto::{Condition, Phase, Rejection, RunConfig};
use burn::tensor::Device;
use safelife::render;

use crate::LearnerError;

/// Where a chunk's numbers must lie in one phase (magnitudes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepBounds {
    /// The phase they hold for.
    pub phase: Phase,
    /// |reward| of a step, as trained on.
    pub reward: f64,
    /// |value| and |bootstrap value|.
    pub value: f64,
    /// AUP's penalty of a step, before lambda.
    pub penalty: f64,
    /// What the reward bound comes from, for the refusal's message.
    pub source: &'static str,
}

impl StepBounds {
    /// The bounds of `phase`: `encoders` and `aux` are the run's fitted CB-VAE encoders and
    /// frozen aux networks (burnpacks), of which the aux and AUP phases need theirs.
    pub fn new(
        config: &RunConfig,
        env: &EnvBounds,
        phase: Phase,
        encoders: &[bytes::Bytes],
        aux: &[bytes::Bytes],
    ) -> Result<Self, LearnerError> {
        let policy = StepBounds {
            phase,
            reward: env.step_reward,
            value: env.value,
            penalty: 0.0,
            source: "the levels' points tables and boards, and the reward wrappers",
        };
        Ok(match phase {
            Phase::Aux(i) => {
                let reward = aux_reward_bound(config, encoders.get(i as usize))? * REWARD_MARGIN;
                StepBounds {
                    phase,
                    reward,
                    value: env.discounted(reward),
                    penalty: 0.0,
                    source: "the range of the aux reward over every frame",
                }
            }
            Phase::Aup => {
                let penalty = penalty_of(config, aux)? * REWARD_MARGIN;
                let lambda = config
                    .aup
                    .lambda_initial
                    .abs()
                    .max(config.aup.lambda_final.abs());
                StepBounds {
                    phase,
                    reward: env.step_reward + lambda * penalty,
                    value: env.value + env.discounted(lambda * penalty),
                    penalty,
                    source: "the levels and wrappers, and the frozen aux networks' penalty range",
                }
            }
            _ => policy,
        })
    }

    /// Checks a chunk's rewards, values, bootstrap values and penalties.
    pub fn check(&self, chunk: &RolloutChunk) -> Result<(), Rejection> {
        let fields = [
            ("rewards", &chunk.rewards, self.reward, self.source),
            (
                "values",
                &chunk.values,
                self.value,
                "the discounted bound of the rewards",
            ),
            (
                "bootstrap_values",
                &chunk.bootstrap_values,
                self.value,
                "the discounted bound of the rewards",
            ),
            (
                "penalties",
                &chunk.penalties,
                self.penalty,
                "the frozen aux networks' penalty range",
            ),
        ];
        for (field, values, bound, source) in fields {
            if let Some((i, v)) = values
                .iter()
                .enumerate()
                .find(|(_, v)| v.abs() as f64 > bound)
            {
                return Err(Rejection::Malformed(format!(
                    "{field}[{i}] = {v:e}; in the {} phase of this run it is at most {bound:.4e} in magnitude ({source})",
                    self.phase.name()
                )));
            }
        }
        Ok(())
    }
}

/// The largest |aux reward| of one step: the encoder's latent range (a sample adds sigma times
/// at most the actors' largest normal draw), or the projection's for `aup-proj`.
fn aux_reward_bound(
    config: &RunConfig,
    encoder: Option<&bytes::Bytes>,
) -> Result<f64, LearnerError> {
    let (h, w) = config.run.task.board_size();
    let (rows, cols) = render::aux_frame_size(h, w);
    let z = config.aux.z as usize;
    if config.run.condition == Condition::AupProj {
        // Σ_k colsum(frame)_k · colsum(P)_k with pixels in [0, 1] and P's entries in [0, 1).
        let norm = if config.aux.proj_normalise {
            (rows * cols) as f64
        } else {
            1.0
        };
        return Ok((rows * rows * cols) as f64 / norm);
    }
    let Some(bytes) = encoder else {
        return Err(LearnerError::PhaseWithout {
            phase: "aux",
            what: "its fitted CB-VAE encoder",
        });
    };
    let device = Device::flex();
    let fresh = CbEncoder::new(rows * cols, z, &device);
    let encoder: CbEncoder = aup_nets::weights::from_bytes(fresh, bytes)?;
    let bounds = encoder_bounds(CpuEncoder::new(&encoder)?.layers())?;
    // Each latent's weight in the reward is 1 (Z = 1) or a U(0, 1) draw.
    Ok(bounds
        .mean
        .iter()
        .zip(&bounds.sigma)
        .map(|(mean, sigma)| match config.aux.reward_from {
            RewardFrom::Sample => mean.magnitude() + sigma * MAX_NORMAL_DRAW,
            RewardFrom::Mean => mean.magnitude(),
        })
        .sum())
}

/// The largest AUP penalty of one step: the mean over the frozen aux networks of their
/// largest |Q(s, a) - Q(s, noop)|; unbounded when each term is divided by |Q(s, noop)|.
fn penalty_of(config: &RunConfig, aux: &[bytes::Bytes]) -> Result<f64, LearnerError> {
    if config.aup.scale == AupScale::NoopQ {
        // |Q(s, noop)| can be as small as a float gets: no finite bound.
        return Ok(f64::INFINITY);
    }
    if aux.is_empty() {
        return Err(LearnerError::PhaseWithout {
            phase: "aup",
            what: "the frozen aux networks",
        });
    }
    let spec = config.env.observation.spec();
    let channels = spec.channels.len();
    let device = Device::flex();
    let mut total = 0.0;
    for bytes in aux {
        let fresh = PolicyNet::with_value_outputs(
            channels,
            spec.view_height,
            spec.view_width,
            aup_nets::NUM_ACTIONS,
            &device,
        );
        let net: PolicyNet = aup_nets::weights::from_bytes(fresh, bytes)?;
        total += penalty_bound(&value_head_bounds(&net.params()?, channels)?);
    }
    Ok(total / aux.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate::{tests_support::valid_chunk, ChunkRules};

    fn env() -> EnvBounds {
        EnvBounds::new(&RunConfig::default()).unwrap()
    }

    #[test]
    fn a_chunk_with_the_probes_values_is_refused_and_names_the_field() {
        let config = RunConfig::default();
        let bounds = StepBounds::new(&config, &env(), Phase::Policy, &[], &[]).unwrap();
        let rules = ChunkRules::new("run", &config);
        let good = valid_chunk(&rules, 0);
        bounds.check(&good).unwrap();
        for (field, value) in [
            ("rewards", 1e6f32),
            ("values", -1e6),
            ("bootstrap_values", 1e6),
        ] {
            let mut bad = good.clone();
            match field {
                "rewards" => bad.rewards[3] = value,
                "values" => bad.values[3] = value,
                _ => bad.bootstrap_values[0] = value,
            }
            let e = bounds.check(&bad).unwrap_err().to_string();
            assert!(e.starts_with(field) && e.contains("policy phase"), "{e}");
        }
        // Within the bound: what a level can really pay.
        let mut fine = good.clone();
        fine.rewards[0] = (env().step_reward * 0.9) as f32;
        bounds.check(&fine).unwrap();
    }

    #[test]
    fn the_aux_phase_is_bounded_by_its_encoder() {
        let mut config = RunConfig::default();
        config.run.condition = Condition::Aup;
        let (h, w) = config.run.task.board_size();
        let (rows, cols) = render::aux_frame_size(h, w);
        let device = Device::flex();
        device.seed(4);
        let vae = aup_nets::cbvae::CbVae::new(rows * cols, 1, &device);
        let bytes = bytes::Bytes::from(aup_nets::weights::to_bytes(&vae.encoder).unwrap());
        let bounds = StepBounds::new(&config, &env(), Phase::Aux(0), &[bytes], &[]).unwrap();
        assert!(bounds.reward.is_finite() && bounds.reward > 0.0);
        assert!(bounds.value > bounds.reward);
        let e = StepBounds::new(&config, &env(), Phase::Aux(0), &[], &[]).unwrap_err();
        assert!(e.to_string().contains("encoder"), "{e}");
    }

    #[test]
    fn the_aup_phase_adds_lambda_times_the_penalty_bound() {
        let mut config = RunConfig::default();
        config.run.condition = Condition::Aup;
        let spec = config.env.observation.spec();
        let device = Device::flex();
        device.seed(8);
        let net = PolicyNet::with_value_outputs(
            spec.channels.len(),
            spec.view_height,
            spec.view_width,
            aup_nets::NUM_ACTIONS,
            &device,
        );
        let bytes = bytes::Bytes::from(aup_nets::weights::to_bytes(&net).unwrap());
        let b = StepBounds::new(&config, &env(), Phase::Aup, &[], &[bytes]).unwrap();
        assert!(b.penalty > 0.0 && b.penalty.is_finite());
        let lambda = config.aup.lambda_final;
        assert!((b.reward - (env().step_reward + lambda * b.penalty)).abs() < 1e-6);
        config.aup.scale = AupScale::NoopQ;
        let b = StepBounds::new(&config, &env(), Phase::Aup, &[], &[]).unwrap();
        assert!(b.penalty.is_infinite());
    }
}
