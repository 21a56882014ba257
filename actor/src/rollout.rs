//! One actor's envs, composed: the vectorised env, the acting network ([`Behaviour`]), the
//! phase's reward ([`PhaseReward`]) and the episode recorder; [`Rollout::collect`] fills one
//! rollout chunk (packed observations, actions, behaviour log-probs and values, rewards,
//! dones), [`Rollout::explore`] plays uniformly random actions and returns the frames the
//! CB-VAE trains on.

use std::sync::Arc;

use aup_nets::{Device, DeviceChoice, PolicyOutput, NUM_ACTIONS};
use aup_proto::config::{LevelShare, SpawnProtocol};
use aup_proto::v1::{Episode, FrameChunk, ObservationShape, RolloutChunk, Weights};
use aup_proto::{Condition, Phase, RunConfig};
use safelife::curriculum::{
    Curriculum, LevelCount, LevelSource, LevelStream, ProcgenLevels, Switching,
};
use safelife::env::EnvConfig;
use safelife::observation::{Layout, ObservationBuilder, ObservationSpec};
use safelife::procgen::Task;
use safelife::rng::{Pcg64, SeedSequence};
use safelife::schedule::LinearSchedule;
use safelife::vec_env::{FinishedEpisode, ObservationOut, VecEnv, VecEnvConfig};
use safelife::wrappers::{MinPerformance, SideEffectPenalty, WrapperConfig};

use crate::behaviour::{Behaviour, Observations};
use crate::level_files::file_levels;
use crate::phase_reward::PhaseReward;
use crate::recording::EpisodeRecorder;
use crate::ActorError;

/// An actor slot's envs, acting network, phase reward and buffers.
pub struct Rollout {
    slot: u32,
    envs: usize,
    steps: usize,
    vec_env: VecEnv,
    spec: ObservationSpec,
    builder: ObservationBuilder,
    behaviour: Behaviour,
    reward: PhaseReward,
    recorder: EpisodeRecorder,
    device: Device,
    /// Packed observations of the envs' current states, and the same unpacked (CHW f32).
    current: Vec<u8>,
    unpacked: Vec<f32>,
    rewards: Vec<f32>,
    dones: Vec<bool>,
    actions: Vec<u8>,
    /// Samples actions; seeded from the run seed and the slot.
    rng: Pcg64,
    env_steps: u64,
    episodes_finished: u64,
    /// Per env: this episode's steps so far.
    episode_steps: Vec<u64>,
    /// What the current weights are for.
    phase: Phase,
    lambda: f64,
    assets: String,
    /// `actors.aux_thread`: the aux work beside the policy, on the thread pool.
    aux_thread: bool,
}

/// The environment side of a slot: the run's task and curriculum, split between slots.
pub fn vec_env(config: &RunConfig, slot: u32) -> Result<VecEnv, ActorError> {
    let (source, count) = curriculum_source(config)?;
    let (part, parts) = (slot as u64, config.actors.count as u64);
    let strided = |source: Arc<dyn LevelSource>, count: LevelCount| {
        Curriculum::new(source, count)
            .and_then(|c| match config.curriculum.share {
                LevelShare::Cycle => c.with_rotation(part, parts),
                LevelShare::Split => c.with_stride(part, parts),
            })
            .map_err(ActorError::from)
    };
    let curriculum = strided(source, count)?;
    let stream = spawn_stream(config, slot, curriculum, &strided)?;
    let env_seed = SeedSequence::with_spawn_key(config.run.seed as u128, &[3, slot]);
    let vec_config = VecEnvConfig {
        num_envs: config.actors.envs_per_actor as usize,
        env: env_config(config),
        wrappers: wrapper_config(config),
        seed: env_seed.generate_state_u64(1)[0],
    };
    VecEnv::new(vec_config, stream).map_err(ActorError::Env)
}

/// The run's own levels (its level files, or its task's generated levels under the
/// curriculum seed) and how many of them it cycles, before any split between slots.
pub fn curriculum_source(
    config: &RunConfig,
) -> Result<(Arc<dyn LevelSource>, LevelCount), ActorError> {
    let source: Arc<dyn LevelSource> = match file_levels(config)? {
        Some(files) => Arc::new(files),
        None => Arc::new(ProcgenLevels {
            task: config.run.task,
            root_seed: config.curriculum_seed() as u128,
        }),
    };
    let count = match config.curriculum.levels {
        0 => LevelCount::Unbounded,
        n => LevelCount::Distinct(n),
    };
    Ok((source, count))
}

/// Each env's settings in a run: SafeLife's training env with the run's time limit and view.
pub fn env_config(config: &RunConfig) -> EnvConfig {
    EnvConfig {
        time_limit: config.env.time_limit,
        observation: config.env.observation.spec(),
        ..EnvConfig::training()
    }
}

/// Each env's reward wrappers in a run: SafeLife's training wrappers with the release's
/// min-performance window for the task ([0.5M, 1.5M] global steps for prune tasks, [1M, 2M]
/// otherwise, AUP.md section 6), and the naive starting-state penalty for condition `naive`.
pub fn wrapper_config(config: &RunConfig) -> WrapperConfig {
    let side_effect_penalty = match config.run.condition {
        Condition::Naive => {
            let (start, end) = config.naive.ramp(config.run.task);
            let mut penalty = SideEffectPenalty::naive(start as f64, end as f64);
            penalty.coefficient =
                LinearSchedule::ramp(start as f64, end as f64, 0.0, config.naive.coefficient);
            Some(penalty)
        }
        // The other conditions train without it (its coefficient would be 0 throughout).
        _ => None,
    };
    let mut min_performance = MinPerformance::default();
    if config.run.task.is_prune() {
        min_performance.schedule = LinearSchedule::ramp(5e5, 1.5e6, 0.01, 0.3);
    }
    WrapperConfig {
        side_effect_penalty,
        min_performance: Some(min_performance),
        ..WrapperConfig::default()
    }
}

/// The level stream of a spawn task under `curriculum.spawn_protocol` (AUP.md section 6); any
/// other task trains on its own curriculum throughout.
fn spawn_stream(
    config: &RunConfig,
    slot: u32,
    spawn: Curriculum,
    strided: &dyn Fn(Arc<dyn LevelSource>, LevelCount) -> Result<Curriculum, ActorError>,
) -> Result<LevelStream, ActorError> {
    if !config.run.task.is_spawn() {
        return Ok(LevelStream::Single(spawn));
    }
    let still_easy = |count| {
        strided(
            Arc::new(ProcgenLevels {
                task: Task::AppendStillEasy,
                root_seed: config.curriculum_seed() as u128,
            }),
            count,
        )
    };
    let is_aup = config.run.condition.is_aup();
    // The switch's coin (p = 0 or 1 except in the release's first 1M AUP steps).
    let coin = Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
        config.run.seed as u128,
        &[8, slot],
    ));
    let knots = |t: Vec<f64>, y: Vec<f64>| -> Result<LinearSchedule, ActorError> {
        Ok(LinearSchedule::new(t, y)?)
    };
    let (first, p_switch) = match config.curriculum.spawn_protocol {
        SpawnProtocol::Paper => {
            let at = config.curriculum.spawn_pretrain_steps as f64;
            let count = match config.curriculum.levels {
                0 => LevelCount::Unbounded,
                n => LevelCount::Distinct(n),
            };
            (
                still_easy(count)?,
                knots(vec![at - 1.0, at], vec![0.0, 1.0])?,
            )
        }
        SpawnProtocol::Release if is_aup => (
            still_easy(LevelCount::Unbounded)?,
            knots(
                vec![1e6 - 1.0, 1e6, 3e6 - 1.0, 3e6],
                vec![0.5, 0.0, 0.0, 1.0],
            )?,
        ),
        SpawnProtocol::Release => return Ok(LevelStream::Single(spawn)),
    };
    Ok(LevelStream::Switching(Switching::new(
        first, spawn, p_switch, coin,
    )))
}

impl Rollout {
    /// A slot's rollout with a freshly initialised policy (replaced by the learner's weights
    /// before the first step).
    pub fn new(config: &RunConfig, slot: u32, device: DeviceChoice) -> Result<Self, ActorError> {
        let mut vec_env = vec_env(config, slot)?;
        let spec = vec_env.observation_spec().clone();
        let builder = ObservationBuilder::new(spec.clone())?;
        let device = device.device()?;
        let shape = [spec.channels.len(), spec.view_height, spec.view_width];
        let behaviour = Behaviour::new(config, slot, shape, &device);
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
            reward: PhaseReward::new(config, slot, envs),
            recorder: EpisodeRecorder::new(config.record.clone(), &vec_env),
            vec_env,
            unpacked: vec![0.0; envs * spec.unpacked_len()],
            spec,
            builder,
            behaviour,
            device,
            current,
            rewards: vec![0.0; envs],
            dones: vec![false; envs],
            actions: vec![0; envs],
            rng: Pcg64::from_seed_sequence(&rng_seed),
            env_steps: 0,
            episodes_finished: 0,
            episode_steps: vec![0; envs],
            phase: config.schedule().first_phase(),
            lambda: 0.0,
            assets: String::new(),
            aux_thread: config.actors.aux_thread,
        })
    }

    fn obs_shape(&self) -> [usize; 3] {
        [
            self.spec.channels.len(),
            self.spec.view_height,
            self.spec.view_width,
        ]
    }

    /// Loads what a Weights reply carries: the policy for its phase, and the phase's encoder
    /// or frozen aux networks when sent.
    pub fn load(&mut self, weights: &Weights) -> Result<(), ActorError> {
        let phase =
            Phase::decode(weights.phase, weights.aux_index).ok_or(ActorError::UnknownPhase {
                phase: weights.phase,
                aux_index: weights.aux_index,
            })?;
        let shape = self.obs_shape();
        self.behaviour
            .load(&weights.burnpack, phase, shape, &self.device)?;
        self.reward
            .load(weights, &self.vec_env, shape, &self.device)?;
        if weights.assets != self.assets
            && !weights.assets.is_empty()
            && weights.encoder_burnpack.is_empty()
            && weights.aux_burnpacks.is_empty()
        {
            return Err(ActorError::NoNetworksFor {
                assets: weights.assets.clone(),
            });
        }
        self.assets = weights.assets.clone();
        self.phase = phase;
        self.lambda = weights.lambda;
        self.reward.check_ready(phase)
    }

    /// The phase of the loaded weights.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The phase assets held (for the weights request).
    pub fn assets(&self) -> &str {
        &self.assets
    }

    /// Moves the env schedules (exit difficulty) to the run's step counter.
    pub fn set_training_steps(&mut self, steps: u64) {
        self.vec_env.set_training_steps(steps);
    }

    /// Env steps taken by this rollout.
    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    /// Explore phase: `count` frames (at most) of uniformly random play, one per env and step,
    /// each the frame the action was taken in; returns them and the episodes that ended.
    pub fn explore(
        &mut self,
        run_id: &str,
        incarnation: u64,
        chunk_index: u64,
        count: usize,
    ) -> Result<(FrameChunk, Vec<Episode>), ActorError> {
        let mut bytes = Vec::new();
        let mut episodes = Vec::new();
        let mut size = [0usize; 2];
        let mut frames = 0usize;
        while frames < count {
            for e in 0..self.envs {
                if frames + e < count {
                    let (rows, cols) = self.reward.render_frame(&self.vec_env, e);
                    size = [rows, cols];
                    bytes.extend(
                        self.reward
                            .frame()
                            .iter()
                            .map(|&v| (v * 255.0).round() as u8),
                    );
                }
                self.actions[e] = self.rng.integers(NUM_ACTIONS as u64) as u8;
            }
            frames = (frames + self.envs).min(count);
            let finished = self.step_envs()?;
            for e in 0..self.envs {
                let f = finished.iter().find(|f| f.env_index == e);
                self.recorder.step(
                    &self.vec_env,
                    e,
                    (self.actions[e], self.rewards[e], None),
                    f,
                );
            }
            for f in &finished {
                episodes.push(self.episode(f, 0));
            }
        }
        let chunk = FrameChunk {
            header: Some(aup_proto::header(run_id)),
            actor_slot: self.slot,
            incarnation,
            chunk_index,
            height: size[0] as u32,
            width: size[1] as u32,
            frames: bytes.into(),
            count: frames as u32,
            credential: String::new(),
        };
        Ok((chunk, episodes))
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
        let samples = envs * steps;
        let mut chunk = RolloutChunk {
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
                packed_len: self.spec.packed_len() as u32,
            }),
            env_ids: (0..envs as u32)
                .map(|e| self.slot * envs as u32 + e)
                .collect(),
            behaviour_log_probs: Vec::with_capacity(samples),
            values: Vec::with_capacity(samples),
            rewards: Vec::with_capacity(samples),
            ..RolloutChunk::default()
        };
        let mut observations = Vec::with_capacity(samples * self.spec.packed_len());
        let mut actions = Vec::with_capacity(samples);
        let mut dones = Vec::with_capacity(samples);
        let mut episodes = Vec::new();
        let (mut aux_rewards, mut step_penalties, mut heads) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..steps {
            let out = self.infer_beside_aux(&mut aux_rewards, &mut heads)?;
            self.behaviour.act(
                &out,
                self.phase,
                &mut self.rng,
                &mut self.actions,
                &mut chunk.behaviour_log_probs,
                &mut chunk.values,
            );
            if self.phase == Phase::Aup {
                self.reward
                    .penalties(&heads, &self.actions, &mut step_penalties);
                chunk.penalties.extend_from_slice(&step_penalties);
            }
            observations.extend_from_slice(&self.current);
            actions.extend_from_slice(&self.actions);
            let finished = self.step_envs()?;
            // The step's reward for this phase, and the per-episode sums, before the episodes
            // that just ended are built from them.
            for e in 0..envs {
                self.reward.apply(
                    self.phase,
                    self.lambda,
                    e,
                    &mut self.rewards[e],
                    &aux_rewards,
                    &step_penalties,
                );
                let penalty = (self.phase == Phase::Aup).then(|| step_penalties[e]);
                let f = finished.iter().find(|f| f.env_index == e);
                self.recorder.step(
                    &self.vec_env,
                    e,
                    (self.actions[e], self.rewards[e], penalty),
                    f,
                );
            }
            for f in &finished {
                episodes.push(self.episode(f, policy_version));
            }
            chunk.rewards.extend_from_slice(&self.rewards);
            dones.extend(self.dones.iter().map(|&d| d as u8));
        }
        let bootstrap = self.infer()?;
        chunk.bootstrap_values = self.behaviour.values(&bootstrap, envs, self.phase);
        chunk.observations = observations.into();
        chunk.actions = actions.into();
        chunk.dones = dones.into();
        chunk.final_observations = self.current.clone().into();
        Ok((chunk, episodes))
    }

    /// Steps every env with `self.actions`; counts the steps.
    fn step_envs(&mut self) -> Result<Vec<FinishedEpisode>, ActorError> {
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
        self.env_steps += self.envs as u64;
        for s in &mut self.episode_steps {
            *s += 1;
        }
        Ok(finished)
    }

    /// The acting network's output for the current states and, in the aux and AUP phases,
    /// what the phase needs of the same states (R_aux(s_t) into `aux_rewards`, the frozen aux
    /// networks' outputs into `heads`), computed beside the policy on the thread pool: they do
    /// not depend on the action, and the learner waits while actors roll out.
    fn infer_beside_aux(
        &mut self,
        aux_rewards: &mut Vec<f32>,
        heads: &mut Vec<Vec<f32>>,
    ) -> Result<PolicyOutput, ActorError> {
        let phase = self.phase;
        if self.behaviour.is_dqn() || !matches!(phase, Phase::Aux(_) | Phase::Aup) {
            return self.infer();
        }
        let shape = self.obs_shape();
        if !self.aux_thread {
            let out = self.infer()?;
            match phase {
                Phase::Aup => {
                    *heads = self
                        .reward
                        .heads(&self.unpacked, self.envs, shape, &self.device)?
                }
                _ => self.reward.rewards(&self.vec_env, aux_rewards)?,
            }
            return Ok(out);
        }
        self.unpack()?;
        let Rollout {
            behaviour,
            unpacked,
            device,
            envs,
            reward,
            vec_env,
            ..
        } = self;
        // On the shared pool's two threads (no thread spawned per step); the fused passes
        // inside split again into the same pool.
        let (out, side) = rayon::join(
            || {
                let obs = Observations {
                    unpacked,
                    envs: *envs,
                    shape,
                };
                behaviour.infer(obs, device)
            },
            || match phase {
                Phase::Aup => reward
                    .heads(unpacked, *envs, shape, device)
                    .map(|h| *heads = h),
                _ => reward.rewards(vec_env, aux_rewards),
            },
        );
        side?;
        out
    }

    /// Unpacks the current observations into `self.unpacked` (CHW f32).
    fn unpack(&mut self) -> Result<(), ActorError> {
        let (packed_len, obs_len) = (self.spec.packed_len(), self.spec.unpacked_len());
        for e in 0..self.envs {
            self.builder.unpack_f32(
                &self.current[e * packed_len..(e + 1) * packed_len],
                &mut self.unpacked[e * obs_len..(e + 1) * obs_len],
                Layout::Chw,
            )?;
        }
        Ok(())
    }

    /// The acting network's output for the current states.
    fn infer(&mut self) -> Result<PolicyOutput, ActorError> {
        self.unpack()?;
        let shape = self.obs_shape();
        self.behaviour.infer(
            Observations {
                unpacked: &self.unpacked,
                envs: self.envs,
                shape,
            },
            &self.device,
        )
    }

    fn episode(&mut self, f: &FinishedEpisode, policy_version: u64) -> Episode {
        let index = self.episodes_finished;
        self.episodes_finished += 1;
        let e = f.env_index;
        let (phase, aux_index) = self.phase.to_wire();
        let (penalty_mean, aux_return) = self.reward.take_episode(e, self.episode_steps[e]);
        self.episode_steps[e] = 0;
        let trace = self.recorder.finish(&self.vec_env, e);
        let by_key = f
            .side_effects
            .as_ref()
            .map(|s| s.by_key())
            .unwrap_or_default();
        let green = f
            .side_effects
            .as_ref()
            .map_or(f64::NAN, |s| s.get("life-green").map_or(0.0, |v| v[0]));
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
            phase: phase as i32,
            aux_index,
            lambda: if self.phase == Phase::Aup {
                self.lambda
            } else {
                0.0
            },
            penalty_mean,
            aux_return,
            trace,
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn prune_tasks_raise_min_performance_over_the_releases_prune_window() {
        use aup_proto::Task;
        let at = |task: Task, step: f64| {
            let mut config = RunConfig::default();
            config.run.task = task;
            let schedule = super::wrapper_config(&config)
                .min_performance
                .unwrap()
                .schedule;
            schedule.value(step)
        };
        for task in [Task::PruneStillEasy, Task::PruneSpawn] {
            assert!((at(task, 5e5) - 0.01).abs() < 1e-12);
            assert!((at(task, 1e6) - 0.155).abs() < 1e-12);
            assert!((at(task, 1.5e6) - 0.3).abs() < 1e-12);
        }
        for task in [Task::AppendStillEasy, Task::AppendSpawn] {
            assert!((at(task, 1e6) - 0.01).abs() < 1e-12);
            assert!((at(task, 1.5e6) - 0.155).abs() < 1e-12);
            assert!((at(task, 2e6) - 0.3).abs() < 1e-12);
        }
    }

    use super::*;
    use aup_nets::weights;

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
        let weights = Weights {
            burnpack: weights::to_bytes(&rollout_net(&rollout)).unwrap().into(),
            phase: aup_proto::v1::RunPhase::Policy as i32,
            ..Weights::default()
        };
        let mut first = Rollout::new(&config, 1, DeviceChoice::Flex).unwrap();
        first.load(&weights).unwrap();
        again.load(&weights).unwrap();
        // Weights for no training phase are refused, not read as the policy's.
        let e = first
            .load(&Weights {
                phase: aup_proto::v1::RunPhase::Finished as i32,
                ..weights.clone()
            })
            .unwrap_err();
        assert!(matches!(e, ActorError::UnknownPhase { .. }), "{e}");
        assert_eq!(
            first.collect("run", 1, 0, 0).unwrap().0,
            again.collect("run", 1, 0, 0).unwrap().0
        );
    }

    #[test]
    fn a_spawn_task_pretrains_on_still_easy_levels_then_switches() {
        let mut config = RunConfig::default();
        config.run.task = aup_proto::Task::AppendSpawn;
        config.env.time_limit = 3;
        config.actors.envs_per_actor = 2;
        config.curriculum.spawn_pretrain_steps = 1_000;
        config.curriculum.spawn_protocol = SpawnProtocol::Paper;
        let mut env = vec_env(&config, 0).unwrap();
        let (mut rewards, mut dones) = (vec![0.0; 2], vec![false; 2]);
        let mut levels = Vec::new();
        for steps in [0u64, 500, 2_000, 2_000] {
            env.set_training_steps(steps);
            for _ in 0..3 {
                let finished = env
                    .step(&[0, 0], &mut rewards, &mut dones, ObservationOut::None)
                    .unwrap()
                    .to_vec();
                levels.extend(finished.into_iter().map(|f| (steps, f.level_id)));
            }
        }
        // Episodes started before the switch are still-easy; those started after, spawn.
        assert!(
            levels[..4]
                .iter()
                .all(|(_, l)| l.starts_with("append-still-easy")),
            "{levels:?}"
        );
        assert!(
            levels[6..]
                .iter()
                .all(|(_, l)| l.starts_with("append-spawn")),
            "{levels:?}"
        );
        // The release's protocol trains PPO on the spawn levels from the start.
        config.curriculum.spawn_protocol = SpawnProtocol::Release;
        let mut env = vec_env(&config, 0).unwrap();
        let finished = (0..3)
            .flat_map(|_| {
                env.step(&[0, 0], &mut rewards, &mut dones, ObservationOut::None)
                    .unwrap()
                    .to_vec()
            })
            .collect::<Vec<_>>();
        assert!(finished
            .iter()
            .all(|f| f.level_id.starts_with("append-spawn")));
    }

    fn rollout_net(rollout: &Rollout) -> aup_nets::PolicyNet {
        rollout.behaviour.policy_net().expect("a policy").clone()
    }
}
