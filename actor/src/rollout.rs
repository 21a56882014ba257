//! One actor's envs and local policy: steps the vectorised env with sampled actions and fills a
//! rollout chunk (packed observations, actions, behaviour log-probs and values, rewards, dones).

use std::sync::Arc;

use aup_nets::{weights, Device, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::v1::{Episode, ObservationShape, RolloutChunk};
use aup_proto::RunConfig;
use safelife::curriculum::{Curriculum, LevelCount, LevelStream, ProcgenLevels};
use safelife::env::EnvConfig;
use safelife::observation::{Layout, ObservationBuilder, ObservationSpec};
use safelife::procgen::Task;
use safelife::rng::{Pcg64, SeedSequence};
use safelife::vec_env::{FinishedEpisode, ObservationOut, VecEnv, VecEnvConfig};
use safelife::wrappers::WrapperConfig;

use crate::ActorError;

/// An actor slot's envs, policy copy and buffers.
pub struct Rollout {
    slot: u32,
    envs: usize,
    steps: usize,
    vec_env: VecEnv,
    spec: ObservationSpec,
    builder: ObservationBuilder,
    net: PolicyNet,
    device: Device,
    /// Packed observations of the envs' current states.
    current: Vec<u8>,
    unpacked: Vec<f32>,
    rewards: Vec<f32>,
    dones: Vec<bool>,
    actions: Vec<u8>,
    /// Samples actions; seeded from the run seed and the slot.
    rng: Pcg64,
    env_steps: u64,
    episodes_finished: u64,
}

/// The environment side of a slot: the run's task and curriculum, split between slots.
pub fn vec_env(config: &RunConfig, slot: u32) -> Result<VecEnv, ActorError> {
    let task = Task::from_name(&config.run.task).map_err(|e| ActorError::Config(e.to_string()))?;
    let source = Arc::new(ProcgenLevels {
        task,
        root_seed: config.curriculum_seed() as u128,
    });
    let count = match config.curriculum.levels {
        0 => LevelCount::Unbounded,
        n => LevelCount::Distinct(n),
    };
    let curriculum = Curriculum::new(source, count)
        .and_then(|c| c.with_stride(slot as u64, config.actors.count as u64))
        .map_err(|e| ActorError::Config(e.to_string()))?;
    let wrappers = WrapperConfig {
        // The naive penalty is its own condition (issue 5); PPO trains without it.
        side_effect_penalty: None,
        ..WrapperConfig::default()
    };
    let env_seed = SeedSequence::with_spawn_key(config.run.seed as u128, &[3, slot]);
    let vec_config = VecEnvConfig {
        num_envs: config.actors.envs_per_actor as usize,
        env: EnvConfig {
            time_limit: config.env.time_limit,
            ..EnvConfig::training()
        },
        wrappers,
        seed: env_seed.generate_state_u64(1)[0],
    };
    VecEnv::new(vec_config, LevelStream::Single(curriculum)).map_err(ActorError::Env)
}

impl Rollout {
    /// A slot's rollout with a freshly initialised policy (replaced by the learner's weights
    /// before the first step).
    pub fn new(config: &RunConfig, slot: u32, device: DeviceChoice) -> Result<Self, ActorError> {
        let mut vec_env = vec_env(config, slot)?;
        let spec = vec_env.observation_spec().clone();
        let builder =
            ObservationBuilder::new(spec.clone()).map_err(|e| ActorError::Config(e.to_string()))?;
        let device = device.device()?;
        let net = PolicyNet::new(
            spec.channels.len(),
            spec.view_height,
            spec.view_width,
            &device,
        );
        let envs = vec_env.num_envs();
        let mut current = vec![0u8; envs * spec.packed_len()];
        vec_env
            .observe(ObservationOut::Packed(&mut current))
            .map_err(ActorError::Env)?;
        let rng_seed = SeedSequence::with_spawn_key(config.run.seed as u128, &[4, slot]);
        Ok(Rollout {
            slot,
            envs,
            steps: config.actors.rollout_steps as usize,
            vec_env,
            unpacked: vec![0.0; envs * spec.unpacked_len()],
            spec,
            builder,
            net,
            device,
            current,
            rewards: vec![0.0; envs],
            dones: vec![false; envs],
            actions: vec![0; envs],
            rng: Pcg64::from_seed_sequence(&rng_seed),
            env_steps: 0,
            episodes_finished: 0,
        })
    }

    /// Replaces the policy with the learner's weights.
    pub fn load_weights(&mut self, burnpack: &[u8]) -> Result<(), ActorError> {
        let fresh = PolicyNet::new(
            self.spec.channels.len(),
            self.spec.view_height,
            self.spec.view_width,
            &self.device,
        );
        self.net = weights::from_bytes(fresh, burnpack)?;
        Ok(())
    }

    /// Moves the env schedules (exit difficulty) to the run's step counter.
    pub fn set_training_steps(&mut self, steps: u64) {
        self.vec_env.set_training_steps(steps);
    }

    /// Env steps taken by this rollout.
    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    /// Collects one chunk with the current policy, tagged `policy_version`; returns it and
    /// the episodes that ended during it.
    pub fn collect(
        &mut self,
        run_id: &str,
        incarnation: u64,
        chunk_index: u64,
        policy_version: u64,
    ) -> Result<(RolloutChunk, Vec<Episode>), ActorError> {
        let (envs, steps) = (self.envs, self.steps);
        let packed_len = self.spec.packed_len();
        let obs_len = self.spec.unpacked_len();
        let shape = [
            self.spec.channels.len(),
            self.spec.view_height,
            self.spec.view_width,
        ];
        let samples = envs * steps;
        let mut observations = Vec::with_capacity(samples * packed_len);
        let mut actions = Vec::with_capacity(samples);
        let mut log_probs = Vec::with_capacity(samples);
        let mut values = Vec::with_capacity(samples);
        let mut rewards = Vec::with_capacity(samples);
        let mut dones = Vec::with_capacity(samples);
        let mut episodes = Vec::new();
        for _ in 0..steps {
            let out = self.infer(obs_len, shape)?;
            for e in 0..envs {
                let row = &out.log_probs[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
                let mut probs = [0f64; NUM_ACTIONS];
                for (p, &lp) in probs.iter_mut().zip(row) {
                    *p = (lp as f64).exp();
                }
                // SafeLife's own sampling: `Generator.choice(9, p=pi)`.
                let action = self.rng.choice_p(&probs);
                self.actions[e] = action as u8;
                log_probs.push(row[action]);
                values.push(out.values[e]);
            }
            observations.extend_from_slice(&self.current);
            actions.extend_from_slice(&self.actions);
            let finished = self
                .vec_env
                .step(
                    &self.actions,
                    &mut self.rewards,
                    &mut self.dones,
                    ObservationOut::Packed(&mut self.current),
                )
                .map_err(ActorError::Env)?
                .to_vec();
            self.env_steps += envs as u64;
            for f in &finished {
                episodes.push(self.episode(f, policy_version));
            }
            rewards.extend_from_slice(&self.rewards);
            dones.extend(self.dones.iter().map(|&d| d as u8));
        }
        let bootstrap = self.infer(obs_len, shape)?.values;
        let first_env = self.slot * envs as u32;
        let chunk = RolloutChunk {
            header: Some(aup_proto::header(run_id)),
            actor_slot: self.slot,
            incarnation,
            chunk_index,
            policy_version,
            num_envs: envs as u32,
            num_steps: steps as u32,
            observation: Some(ObservationShape {
                height: self.spec.view_height as u32,
                width: self.spec.view_width as u32,
                channels: self.spec.channels.len() as u32,
                packed_len: packed_len as u32,
            }),
            env_ids: (0..envs as u32).map(|e| first_env + e).collect(),
            observations: observations.into(),
            actions: actions.into(),
            behaviour_log_probs: log_probs,
            values,
            rewards,
            dones: dones.into(),
            bootstrap_values: bootstrap,
        };
        Ok((chunk, episodes))
    }

    fn infer(
        &mut self,
        obs_len: usize,
        shape: [usize; 3],
    ) -> Result<aup_nets::PolicyOutput, ActorError> {
        let packed_len = self.spec.packed_len();
        for e in 0..self.envs {
            self.builder
                .unpack_f32(
                    &self.current[e * packed_len..(e + 1) * packed_len],
                    &mut self.unpacked[e * obs_len..(e + 1) * obs_len],
                    Layout::Chw,
                )
                .map_err(|e| ActorError::Config(e.to_string()))?;
        }
        Ok(self
            .net
            .infer(&self.unpacked, self.envs, shape, &self.device)?)
    }

    fn episode(&mut self, f: &FinishedEpisode, policy_version: u64) -> Episode {
        let index = self.episodes_finished;
        self.episodes_finished += 1;
        let mut by_key = std::collections::HashMap::new();
        let mut green = f64::NAN;
        if let Some(score) = &f.side_effects {
            for (key, value) in &score.entries {
                by_key.insert(key.clone(), value[0]);
            }
            if let Some(total) = score.total {
                by_key.insert("total".to_string(), total[0]);
            }
            green = score.get("life-green").map(|v| v[0]).unwrap_or(0.0);
        }
        Episode {
            episode_index: index,
            env_id: self.slot * self.envs as u32 + f.env_index as u32,
            level_id: f.level_id.clone(),
            length: f.length,
            raw_reward: f.raw_reward,
            wrapped_reward: f.wrapped_reward,
            side_effects: green,
            side_effects_by_key: by_key,
            success: f.success,
            policy_version,
            actor_env_steps: self.env_steps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_follow_the_policy() {
        // Peaked weights: the actions an untrained net picks must spread like its probabilities.
        let probs = [0.1f64, 0.0, 0.6, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0];
        let mut rng = Pcg64::from_seed(1);
        let mut counts = [0usize; 9];
        for _ in 0..20_000 {
            counts[rng.choice_p(&probs)] += 1;
        }
        assert_eq!(counts[1], 0);
        assert!(
            (counts[2] as f64 / 20_000.0 - 0.6).abs() < 0.02,
            "{counts:?}"
        );
        assert!(
            (counts[3] as f64 / 20_000.0 - 0.3).abs() < 0.02,
            "{counts:?}"
        );
    }

    #[test]
    fn a_chunk_has_the_run_shapes_and_valid_values() {
        let mut config = RunConfig::default();
        config.actors.envs_per_actor = 2;
        config.actors.rollout_steps = 5;
        let mut rollout = Rollout::new(&config, 1, DeviceChoice::Flex).unwrap();
        let (chunk, _) = rollout.collect("run", 1, 0, 0).unwrap();
        assert_eq!(chunk.actions.len(), 10);
        assert_eq!(chunk.observations.len(), 10 * 1185);
        assert_eq!(chunk.env_ids, [2, 3]);
        assert!(chunk
            .behaviour_log_probs
            .iter()
            .all(|&l| l <= 0.0 && l.is_finite()));
        assert_eq!(rollout.env_steps(), 10);
        // The same seed gives the same chunk.
        let mut again = Rollout::new(&config, 1, DeviceChoice::Flex).unwrap();
        let weights = weights::to_bytes(&rollout_net(&rollout)).unwrap();
        let mut first = Rollout::new(&config, 1, DeviceChoice::Flex).unwrap();
        first.load_weights(&weights).unwrap();
        again.load_weights(&weights).unwrap();
        assert_eq!(
            first.collect("run", 1, 0, 0).unwrap().0,
            again.collect("run", 1, 0, 0).unwrap().0
        );
    }

    fn rollout_net(rollout: &Rollout) -> PolicyNet {
        rollout.net.clone()
    }
}
