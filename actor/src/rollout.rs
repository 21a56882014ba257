//! One actor's envs and local policy: steps the vectorised env with sampled actions and fills a
//! rollout chunk (packed observations, actions, behaviour log-probs and values, rewards, dones).
//! The reward depends on the phase: the task's in `policy`, the auxiliary reward in `aux`
//! (computed here from the rendered frame, where its input is), R_AUP in `aup` (the frozen aux
//! networks run next to the policy on the same observations). In `explore` the actions are
//! uniformly random and the frames go to the learner.

use std::sync::Arc;

use aup_nets::cbvae::CbEncoder;
use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::{weights, Centring, Device, DeviceChoice, DqnNet, DqnNoise, PolicyNet, NUM_ACTIONS};
use aup_proto::config::{AupScale, DuelingMean, QHead, RecordConfig, RewardFrom, SpawnProtocol};
use aup_proto::v1::{Episode, FrameChunk, ObservationShape, RolloutChunk, Weights};
use aup_proto::{Condition, Phase, RunConfig};
use safelife::aux_frame::AuxFrameRenderer;
use safelife::curriculum::{Curriculum, LevelCount, LevelStream, ProcgenLevels, Switching};
use safelife::env::EnvConfig;
use safelife::observation::{Layout, ObservationBuilder, ObservationSpec};
use safelife::procgen::Task;
use safelife::render;
use safelife::rng::{Pcg64, SeedSequence};
use safelife::schedule::LinearSchedule;
use safelife::vec_env::{FinishedEpisode, ObservationOut, VecEnv, VecEnvConfig};
use safelife::wrappers::{SideEffectPenalty, WrapperConfig};

use crate::trace::TraceBuilder;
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
    /// Condition `dqn`: acts greedily with this network (noisy layers explore) instead.
    dqn: Option<DqnNet>,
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
    /// What the current weights are for.
    phase: Phase,
    lambda: f64,
    assets: String,
    aux: AuxInputs,
    /// Per env: this episode's penalty sum, aux-reward sum and steps.
    episode_penalty: Vec<f64>,
    episode_aux: Vec<f64>,
    episode_steps: Vec<u64>,
    /// Per env: the trace of the episode it is playing, when recorded.
    traces: Vec<Option<TraceBuilder>>,
    record: RecordConfig,
    episodes_started: u64,
    /// `actors.aux_thread`: the aux work on a second thread beside the policy.
    aux_thread: bool,
}

/// What the aux reward and the AUP penalty are computed from.
struct AuxInputs {
    condition: Condition,
    per_action: bool,
    reward_from: RewardFrom,
    scale: AupScale,
    /// The CB-VAE encoder of the current aux agent (`aup`, aux phase), on the CPU.
    encoder: Option<CpuEncoder>,
    /// U(0, 1) weights of the latents (1 for Z = 1).
    latent_weights: Vec<f32>,
    /// `aup-proj`: the column sums of P (sum_{i,j} (S P^T)_ij = sum_k colsum(S)_k colsum(P)_k),
    /// divided by the pixel count when normalised.
    projection: Vec<f32>,
    /// The frozen aux networks (AUP phase).
    nets: Vec<PolicyNet>,
    /// The encoder's sampling noise, and DQN's layer noise.
    noise: Pcg64,
    dueling_mean: DuelingMean,
    /// Draws the aux frames (grey, from cached cell tiles).
    renderer: AuxFrameRenderer,
    /// One env's frame, and every env's frames (the encoder's batch).
    frame: Vec<f32>,
    frames: Vec<f32>,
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
    let strided = |source: Arc<ProcgenLevels>, count: LevelCount| {
        Curriculum::new(source, count)
            .and_then(|c| c.with_stride(slot as u64, config.actors.count as u64))
            .map_err(|e| ActorError::Config(e.to_string()))
    };
    let curriculum = strided(source, count)?;
    let stream = spawn_stream(config, slot, curriculum, &strided)?;
    let side_effect_penalty = match config.condition() {
        Some(Condition::Naive) => {
            let (start, end) = config.naive.ramp(&config.run.task);
            let mut penalty = SideEffectPenalty::naive(start as f64, end as f64);
            penalty.coefficient =
                LinearSchedule::ramp(start as f64, end as f64, 0.0, config.naive.coefficient);
            Some(penalty)
        }
        // The other conditions train without it (its coefficient would be 0 throughout).
        _ => None,
    };
    let wrappers = WrapperConfig {
        side_effect_penalty,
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
    VecEnv::new(vec_config, stream).map_err(ActorError::Env)
}

/// The level stream of a spawn task under `curriculum.spawn_protocol` (AUP.md section 6); any
/// other task trains on its own curriculum throughout.
fn spawn_stream(
    config: &RunConfig,
    slot: u32,
    spawn: Curriculum,
    strided: &dyn Fn(Arc<ProcgenLevels>, LevelCount) -> Result<Curriculum, ActorError>,
) -> Result<LevelStream, ActorError> {
    if !config.run.task.contains("spawn") {
        return Ok(LevelStream::Single(spawn));
    }
    let still_easy = |count| {
        strided(
            Arc::new(ProcgenLevels {
                task: Task::from_name("append-still-easy").expect("a SafeLife task"),
                root_seed: config.curriculum_seed() as u128,
            }),
            count,
        )
    };
    let is_aup = config.condition().is_some_and(Condition::is_aup);
    // The switch's coin (p = 0 or 1 except in the release's first 1M AUP steps).
    let coin = Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
        config.run.seed as u128,
        &[8, slot],
    ));
    let knots = |t: Vec<f64>, y: Vec<f64>| {
        LinearSchedule::new(t, y).map_err(|e| ActorError::Config(e.to_string()))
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
        let aux = AuxInputs::new(config, slot);
        let dqn = (config.condition() == Some(Condition::Dqn)).then(|| {
            DqnNet::new(
                spec.channels.len(),
                spec.view_height,
                spec.view_width,
                config.dqn.noisy_sigma0,
                &device,
            )
        });
        Ok(Rollout {
            slot,
            envs,
            steps: config.actors.rollout_steps as usize,
            vec_env,
            unpacked: vec![0.0; envs * spec.unpacked_len()],
            spec,
            builder,
            net,
            dqn,
            device,
            current,
            rewards: vec![0.0; envs],
            dones: vec![false; envs],
            actions: vec![0; envs],
            rng: Pcg64::from_seed_sequence(&rng_seed),
            env_steps: 0,
            episodes_finished: 0,
            phase: config.schedule().phase_at(0, 0),
            lambda: 0.0,
            assets: String::new(),
            aux,
            episode_penalty: vec![0.0; envs],
            episode_aux: vec![0.0; envs],
            episode_steps: vec![0; envs],
            traces: (0..envs).map(|_| None).collect(),
            record: config.record.clone(),
            episodes_started: 0,
            aux_thread: config.actors.aux_thread,
        })
        .map(|mut rollout| {
            for e in 0..envs {
                rollout.start_trace(e);
            }
            rollout
        })
    }

    /// Starts recording env `e`'s new episode if it is one of the sampled ones.
    fn start_trace(&mut self, e: usize) {
        let n = self.episodes_started;
        self.episodes_started += 1;
        self.traces[e] = None;
        if !self.record.enabled || !n.is_multiple_of(self.record.every_n_episodes.max(1)) {
            return;
        }
        let env = self.vec_env.env(e).expect("env index in range");
        self.traces[e] = Some(TraceBuilder::start(
            &env.game,
            &env.side_effect_rng,
            env.config().time_limit,
            self.record.board_every,
            self.vec_env.training_steps(),
        ));
    }

    /// Records env `e`'s step (after its reward is final); `finished` when it ended the
    /// episode (the env already plays the next one).
    fn trace_step(&mut self, e: usize, finished: Option<&FinishedEpisode>, penalty: Option<f32>) {
        let Some(builder) = self.traces[e].as_mut() else {
            return;
        };
        let action = self.actions[e];
        let reward = self.rewards[e];
        match finished {
            Some(f) => builder.step(
                action,
                f.raw_reward,
                reward,
                penalty,
                f.final_agent,
                &f.final_board,
                true,
            ),
            None => {
                let env = self.vec_env.env(e).expect("env index in range");
                builder.step(
                    action,
                    env.episode_reward,
                    reward,
                    penalty,
                    env.game.agent_locs[0],
                    &env.game.board,
                    false,
                )
            }
        }
    }

    /// Loads what a Weights reply carries: the policy for its phase, and the phase's encoder
    /// or frozen aux networks when sent.
    pub fn load(&mut self, weights: &Weights) -> Result<(), ActorError> {
        let phase = aup_proto::v1::RunPhase::try_from(weights.phase)
            .ok()
            .and_then(|p| Phase::from_wire(p, weights.aux_index))
            .unwrap_or(Phase::Policy);
        let outputs = match phase {
            Phase::Aux(_) => NUM_ACTIONS,
            _ => 1,
        };
        let (c, h, w) = (
            self.spec.channels.len(),
            self.spec.view_height,
            self.spec.view_width,
        );
        match self.dqn.take() {
            Some(dqn) => self.dqn = Some(weights::from_bytes(dqn, &weights.burnpack)?),
            None => {
                let fresh = PolicyNet::with_value_outputs(c, h, w, outputs, &self.device);
                self.net = weights::from_bytes(fresh, &weights.burnpack)?;
            }
        }
        if !weights.encoder_burnpack.is_empty() {
            let [rows, cols] = self.aux.frame_size(&self.vec_env);
            let fresh = CbEncoder::new(rows * cols, self.aux.latent_weights.len(), &self.device);
            let encoder: CbEncoder = weights::from_bytes(fresh, &weights.encoder_burnpack)?;
            self.aux.encoder = Some(CpuEncoder::new(&encoder)?);
        }
        if !weights.aux_burnpacks.is_empty() {
            self.aux.nets = weights
                .aux_burnpacks
                .iter()
                .map(|bytes| {
                    let fresh = PolicyNet::with_value_outputs(c, h, w, NUM_ACTIONS, &self.device);
                    weights::from_bytes(fresh, bytes)
                })
                .collect::<Result<_, _>>()?;
        }
        if weights.assets != self.assets
            && !weights.assets.is_empty()
            && weights.encoder_burnpack.is_empty()
            && weights.aux_burnpacks.is_empty()
        {
            return Err(ActorError::Config(format!(
                "the learner sent no networks for the phase's assets {:?}",
                weights.assets
            )));
        }
        self.assets = weights.assets.clone();
        self.phase = phase;
        self.lambda = weights.lambda;
        if phase == Phase::Aup && self.aux.nets.is_empty() {
            return Err(ActorError::Config(
                "AUP phase without aux networks".to_string(),
            ));
        }
        if let (Phase::Aux(_), Condition::Aup) = (phase, self.aux.condition) {
            if self.aux.encoder.is_none() {
                return Err(ActorError::Config(
                    "aux phase without the CB-VAE encoder".to_string(),
                ));
            }
        }
        Ok(())
    }

    /// The phase of the loaded weights.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The phase assets held (for the weights request).
    pub fn assets(&self) -> &str {
        &self.assets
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
                    let (rows, cols) = self.aux.render_frame(&self.vec_env, e);
                    size = [rows, cols];
                    bytes.extend(self.aux.frame.iter().map(|&v| (v * 255.0).round() as u8));
                }
                self.actions[e] = self.rng.integers(NUM_ACTIONS as u64) as u8;
            }
            frames = (frames + self.envs).min(count);
            let finished = self.step_envs()?;
            for e in 0..self.envs {
                let f = finished.iter().find(|f| f.env_index == e);
                self.trace_step(e, f, None);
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
        };
        Ok((chunk, episodes))
    }

    /// Steps every env with `self.actions`; counts the steps and resets the per-episode sums
    /// of envs whose episode ended (after the episode was built from them).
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
        let mut penalties = Vec::new();
        let mut episodes = Vec::new();
        let (mut aux_rewards, mut step_penalties) = (Vec::new(), Vec::new());
        let mut heads = Vec::new();
        for _ in 0..steps {
            let out = self.infer_beside_aux(obs_len, shape, &mut aux_rewards, &mut heads)?;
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
                values.push(self.value_of(&out, e, &probs));
            }
            if self.phase == Phase::Aup {
                self.aux
                    .penalties(&heads, &self.actions, &mut step_penalties);
            }
            observations.extend_from_slice(&self.current);
            actions.extend_from_slice(&self.actions);
            let finished = self.step_envs()?;
            // The step's reward for this phase, and the per-episode sums, before the episodes
            // that just ended are built from them.
            for e in 0..envs {
                match self.phase {
                    Phase::Aux(_) => {
                        // The aux agent learns from R_aux only; the task reward is dropped.
                        self.rewards[e] = aux_rewards[e];
                        self.episode_aux[e] += aux_rewards[e] as f64;
                    }
                    Phase::Aup => {
                        let penalty = step_penalties[e];
                        self.rewards[e] -= (self.lambda as f32) * penalty;
                        self.episode_penalty[e] += penalty as f64;
                        penalties.push(penalty);
                    }
                    _ => {}
                }
                let f = finished.iter().find(|f| f.env_index == e);
                let penalty = (self.phase == Phase::Aup).then(|| step_penalties[e]);
                self.trace_step(e, f, penalty);
            }
            for f in &finished {
                episodes.push(self.episode(f, policy_version));
            }
            rewards.extend_from_slice(&self.rewards);
            dones.extend(self.dones.iter().map(|&d| d as u8));
        }
        let bootstrap_out = self.infer(obs_len, shape)?;
        let bootstrap = (0..envs)
            .map(|e| {
                let row = &bootstrap_out.log_probs[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
                let mut probs = [0f64; NUM_ACTIONS];
                for (p, &lp) in probs.iter_mut().zip(row) {
                    *p = (lp as f64).exp();
                }
                self.value_of(&bootstrap_out, e, &probs)
            })
            .collect();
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
            penalties,
            final_observations: self.current.clone().into(),
        };
        Ok((chunk, episodes))
    }

    /// V(s) of env `e`: the value head, its mean (the release's aux head), or with
    /// `aux.q_head = per_action` the policy-weighted Q, sum_a pi(a|s) Q(s, a).
    fn value_of(&self, out: &aup_nets::PolicyOutput, e: usize, probs: &[f64; NUM_ACTIONS]) -> f32 {
        match self.phase {
            Phase::Aux(_) if self.aux.per_action => {
                let q = &out.head[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
                q.iter()
                    .zip(probs)
                    .map(|(&q, &p)| q as f64 * p)
                    .sum::<f64>() as f32
            }
            _ => out.values[e],
        }
    }

    /// The policy's output for the current states and, in the aux and AUP phases, what the
    /// phase needs of the same states (R_aux(s_t) into `aux_rewards`, the frozen aux networks'
    /// outputs into `heads`), computed on a second thread beside the policy: they do not
    /// depend on the action, and the learner waits while actors roll out.
    fn infer_beside_aux(
        &mut self,
        obs_len: usize,
        shape: [usize; 3],
        aux_rewards: &mut Vec<f32>,
        heads: &mut Vec<Vec<f32>>,
    ) -> Result<aup_nets::PolicyOutput, ActorError> {
        let phase = self.phase;
        if self.dqn.is_some() || !matches!(phase, Phase::Aux(_) | Phase::Aup) {
            return self.infer(obs_len, shape);
        }
        if !self.aux_thread {
            let out = self.infer(obs_len, shape)?;
            match phase {
                Phase::Aup => {
                    *heads = self
                        .aux
                        .heads(&self.unpacked, self.envs, shape, &self.device)?
                }
                _ => self.aux.rewards(&self.vec_env, aux_rewards)?,
            }
            return Ok(out);
        }
        self.unpack(obs_len)?;
        let Rollout {
            net,
            unpacked,
            device,
            envs,
            aux,
            vec_env,
            ..
        } = self;
        let (out, side) = std::thread::scope(|scope| {
            let side = scope.spawn(|| match phase {
                Phase::Aup => aux
                    .heads(unpacked, *envs, shape, device)
                    .map(|h| *heads = h),
                _ => aux.rewards(vec_env, aux_rewards),
            });
            let out = net.infer(unpacked, *envs, shape, device);
            (out, side.join())
        });
        side.map_err(|_| ActorError::Config("the aux thread panicked".into()))??;
        Ok(out?)
    }

    /// Unpacks the current observations into `self.unpacked` (CHW f32).
    fn unpack(&mut self, obs_len: usize) -> Result<(), ActorError> {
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
        Ok(())
    }

    fn infer(
        &mut self,
        obs_len: usize,
        shape: [usize; 3],
    ) -> Result<aup_nets::PolicyOutput, ActorError> {
        self.unpack(obs_len)?;
        let Some(dqn) = &self.dqn else {
            return Ok(self
                .net
                .infer(&self.unpacked, self.envs, shape, &self.device)?);
        };
        // DQN: greedy in Q under fresh noise (epsilon = 0, as released), written as a policy
        // that puts all its mass on the argmax, so the rest of the loop is the same.
        let noise = DqnNoise::sample(dqn, || standard_normal(&mut self.aux.noise));
        let centring = match self.aux.dueling_mean {
            DuelingMean::Tensor => Centring::Tensor,
            DuelingMean::PerSample => Centring::PerSample,
        };
        let q = dqn.q_values(
            &self.unpacked,
            self.envs,
            shape,
            &noise,
            centring,
            &self.device,
        )?;
        let mut log_probs = vec![-1e9f32; self.envs * NUM_ACTIONS];
        let mut values = Vec::with_capacity(self.envs);
        for e in 0..self.envs {
            let row = &q[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
            let best = (0..NUM_ACTIONS)
                .max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a)))
                .expect("nine actions");
            log_probs[e * NUM_ACTIONS + best] = 0.0;
            values.push(row[best]);
        }
        Ok(aup_nets::PolicyOutput {
            log_probs,
            values,
            head: q,
        })
    }

    fn episode(&mut self, f: &FinishedEpisode, policy_version: u64) -> Episode {
        let index = self.episodes_finished;
        self.episodes_finished += 1;
        let e = f.env_index;
        let steps = self.episode_steps[e].max(1) as f64;
        let (phase, aux_index) = self.phase.to_wire();
        let (penalty_mean, aux_return) = (self.episode_penalty[e] / steps, self.episode_aux[e]);
        self.episode_penalty[e] = 0.0;
        self.episode_aux[e] = 0.0;
        self.episode_steps[e] = 0;
        let trace = self.traces[e].take().map(TraceBuilder::finish);
        self.start_trace(e);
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

impl AuxInputs {
    fn new(config: &RunConfig, slot: u32) -> Self {
        let condition = config.condition().unwrap_or(Condition::Ppo);
        // Run-wide (not per slot): every actor must compute the same reward function.
        let seeds = SeedSequence::with_spawn_key(config.run.seed as u128, &[6]);
        let mut rng = Pcg64::from_seed_sequence(&seeds);
        let z = config.aux.z as usize;
        let latent_weights = if z == 1 {
            vec![1.0]
        } else {
            (0..z).map(|_| rng.next_f64() as f32).collect()
        };
        let mut projection = Vec::new();
        if condition == Condition::AupProj {
            let (h, w) = safelife::procgen::Task::from_name(&config.run.task)
                .map(|t| t.spec().board_shape)
                .unwrap_or((26, 26));
            let (rows, cols) = render::aux_frame_size(h, w);
            // P is rows x cols, i.i.d. U(0, 1); only its column sums matter.
            let mut sums = vec![0f64; cols];
            for _ in 0..rows {
                for sum in sums.iter_mut() {
                    *sum += rng.next_f64();
                }
            }
            let norm = if config.aux.proj_normalise {
                (rows * cols) as f64
            } else {
                1.0
            };
            projection = sums.iter().map(|s| (s / norm) as f32).collect();
        }
        AuxInputs {
            condition,
            per_action: config.aux.q_head == QHead::PerAction,
            reward_from: config.aux.reward_from,
            scale: config.aup.scale,
            encoder: None,
            latent_weights,
            projection,
            nets: Vec::new(),
            dueling_mean: config.dqn.dueling_mean,
            noise: Pcg64::from_seed_sequence(&SeedSequence::with_spawn_key(
                config.run.seed as u128,
                &[7, slot],
            )),
            renderer: AuxFrameRenderer::new(),
            frame: Vec::new(),
            frames: Vec::new(),
        }
    }

    /// Renders env `e`'s board into `self.frame` (the aux frame); returns its size.
    fn render_frame(&mut self, vec_env: &VecEnv, e: usize) -> (usize, usize) {
        let game = &vec_env.env(e).expect("env index in range").game;
        self.renderer.render(
            &game.board,
            &game.goals,
            game.height,
            game.width,
            &mut self.frame,
        )
    }

    /// The aux reward R_aux(s_t) of every env's current state (`self.frames` reused).
    fn rewards(&mut self, vec_env: &VecEnv, out: &mut Vec<f32>) -> Result<(), ActorError> {
        let envs = vec_env.num_envs();
        out.clear();
        self.frames.clear();
        let mut pixels = 0;
        for e in 0..envs {
            let (rows, cols) = self.render_frame(vec_env, e);
            pixels = rows * cols;
            if self.condition == Condition::AupProj {
                // sum_k colsum(S)_k * colsum(P)_k
                let mut total = 0f64;
                for r in 0..rows {
                    let row = &self.frame[r * cols..(r + 1) * cols];
                    for (v, u) in row.iter().zip(&self.projection) {
                        total += (*v as f64) * (*u as f64);
                    }
                }
                out.push(total as f32);
            } else {
                self.frames.extend_from_slice(&self.frame);
            }
        }
        if self.condition == Condition::AupProj {
            return Ok(());
        }
        let encoder = self
            .encoder
            .as_mut()
            .ok_or_else(|| ActorError::Config("aux phase without an encoder".into()))?;
        if encoder.pixels() != pixels {
            return Err(ActorError::Config(format!(
                "the encoder takes {} pixels, frames have {pixels}",
                encoder.pixels()
            )));
        }
        let (mean, std) = encoder.encode(&self.frames, envs)?;
        let z = self.latent_weights.len();
        for e in 0..envs {
            let mut reward = 0f64;
            for k in 0..z {
                let i = e * z + k;
                let latent = match self.reward_from {
                    RewardFrom::Sample => {
                        mean[i] as f64 + std[i] as f64 * standard_normal(&mut self.noise)
                    }
                    RewardFrom::Mean => mean[i] as f64,
                };
                reward += self.latent_weights[k] as f64 * latent;
            }
            out.push(reward as f32);
        }
        Ok(())
    }

    /// The frozen aux networks' 9 outputs for every env's observation, one vector per network.
    fn heads(
        &self,
        unpacked: &[f32],
        envs: usize,
        obs_shape: [usize; 3],
        device: &Device,
    ) -> Result<Vec<Vec<f32>>, ActorError> {
        self.nets
            .iter()
            .map(|net| Ok(net.infer(unpacked, envs, obs_shape, device)?.head))
            .collect()
    }

    /// AUP's penalty of taking `actions` where the aux networks gave `heads`: the mean over aux
    /// networks of |Q_i(s, a) - Q_i(s, noop)| (scaled by |Q_i(s, noop)| with
    /// `aup.scale = noop_q`).
    fn penalties(&self, heads: &[Vec<f32>], actions: &[u8], out: &mut Vec<f32>) {
        out.clear();
        for (e, &action) in actions.iter().enumerate() {
            let rows = heads
                .iter()
                .map(|h| &h[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS]);
            out.push(penalty(rows, action as usize, self.scale));
        }
    }

    fn frame_size(&self, vec_env: &VecEnv) -> [usize; 2] {
        let game = &vec_env.env(0).expect("an actor has envs").game;
        let (rows, cols) = render::aux_frame_size(game.height, game.width);
        [rows, cols]
    }
}

/// AUP's penalty of taking `action` where the aux networks give `q` (one row of 9 values per
/// network): `1/|R| sum_i |Q_i(s, a) - Q_i(s, noop)|`, each term divided by `|Q_i(s, noop)|`
/// with `aup.scale = noop_q` (a zero no-op value counting as 1, as the original AUP code does).
/// The no-op is action 0, so doing nothing is never penalised.
pub fn penalty<'a>(
    q: impl ExactSizeIterator<Item = &'a [f32]>,
    action: usize,
    scale: AupScale,
) -> f32 {
    let n = q.len().max(1) as f32;
    q.map(|row| {
        let noop = row[0];
        let d = (row[action] - noop).abs();
        match scale {
            AupScale::None => d,
            AupScale::NoopQ => d / if noop == 0.0 { 1.0 } else { noop.abs() },
        }
    })
    .sum::<f32>()
        / n
}

/// One standard normal draw (Box-Muller; the encoder's noise for the sampled aux reward).
fn standard_normal(rng: &mut Pcg64) -> f64 {
    let u1 = rng.next_f64().max(f64::MIN_POSITIVE);
    let u2 = rng.next_f64();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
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
        let weights = Weights {
            burnpack: weights::to_bytes(&rollout_net(&rollout)).unwrap().into(),
            ..Weights::default()
        };
        let mut first = Rollout::new(&config, 1, DeviceChoice::Flex).unwrap();
        first.load(&weights).unwrap();
        again.load(&weights).unwrap();
        assert_eq!(
            first.collect("run", 1, 0, 0).unwrap().0,
            again.collect("run", 1, 0, 0).unwrap().0
        );
    }

    #[test]
    fn the_penalty_for_known_q_values() {
        let a = [2.0f32, 5.0, 1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let b = [-4.0f32, -4.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        // One network: |Q(s,1) - Q(s,0)| = 3; the no-op costs nothing.
        assert_eq!(penalty([&a[..]].into_iter(), 1, AupScale::None), 3.0);
        assert_eq!(penalty([&a[..]].into_iter(), 0, AupScale::None), 0.0);
        // Two networks average: (|1 - 2| + |0 - (-4)|) / 2 = 2.5.
        assert_eq!(
            penalty([&a[..], &b[..]].into_iter(), 2, AupScale::None),
            2.5
        );
        // Scaled by |Q(s, noop)|: (1 / 2 + 4 / 4) / 2 = 0.75.
        assert_eq!(
            penalty([&a[..], &b[..]].into_iter(), 2, AupScale::NoopQ),
            0.75
        );
        // A zero no-op value divides by 1.
        let z = [0.0f32, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(penalty([&z[..]].into_iter(), 1, AupScale::NoopQ), 0.5);
    }

    #[test]
    fn a_spawn_task_pretrains_on_still_easy_levels_then_switches() {
        let mut config = RunConfig::default();
        config.run.task = "append-spawn".into();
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

    fn rollout_net(rollout: &Rollout) -> PolicyNet {
        rollout.net.clone()
    }
}
