//! The DQN baseline, top to bottom (the release's `training/dqn.py`): a replay memory of
//! packed transitions, one gradient step of 1-step TD (max over the target network, not double
//! DQN, squared error) per `train_every` new transitions once warmed up, and a copy of the
//! online network to the target every `target_update_steps` transitions.

use aup_nets::{Centring, DqnNet, DqnNoise};
use aup_proto::config::{DqnConfig, DuelingMean};
use aup_proto::v1::RolloutChunk;

use crate::validate::ValidChunk;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Int, Tensor, TensorData};
use safelife::observation::{Layout, ObservationBuilder, ObservationSpec};
use safelife::rng::Pcg64;

use crate::algorithm::{restore_optimizer, Algorithm, SavedAlgorithm, Update};
use crate::checkpoint::Checkpoint;
use crate::encoder::normal;
use crate::ppo::{DqnFigures, UpdateStats};
use crate::LearnerError;

/// A ring of transitions (s, a, r, done, s'), observations packed.
pub struct Replay {
    capacity: usize,
    packed_len: usize,
    states: Vec<u8>,
    next_states: Vec<u8>,
    actions: Vec<u8>,
    rewards: Vec<f32>,
    dones: Vec<bool>,
    len: usize,
    next: usize,
}

impl Replay {
    /// An empty memory of `capacity` transitions of `packed_len`-byte observations.
    pub fn new(capacity: usize, packed_len: usize) -> Self {
        Replay {
            capacity,
            packed_len,
            states: vec![0; capacity * packed_len],
            next_states: vec![0; capacity * packed_len],
            actions: vec![0; capacity],
            rewards: vec![0.0; capacity],
            dones: vec![false; capacity],
            len: 0,
            next: 0,
        }
    }

    /// Transitions held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds one transition, overwriting the oldest when full.
    pub fn push(&mut self, state: &[u8], action: u8, reward: f32, done: bool, next: &[u8]) {
        let i = self.next;
        let p = self.packed_len;
        self.states[i * p..(i + 1) * p].copy_from_slice(state);
        self.next_states[i * p..(i + 1) * p].copy_from_slice(next);
        self.actions[i] = action;
        self.rewards[i] = reward;
        self.dones[i] = done;
        self.next = (i + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Adds a chunk's transitions (time-major), taking s' of the last step from its final
    /// observations; returns how many.
    pub fn push_chunk(&mut self, chunk: &RolloutChunk) -> usize {
        let (envs, steps) = (chunk.num_envs as usize, chunk.num_steps as usize);
        let p = self.packed_len;
        for t in 0..steps {
            for e in 0..envs {
                let i = t * envs + e;
                let state = &chunk.observations[i * p..(i + 1) * p];
                // After a done, s' is the next episode's first state; the target ignores it.
                let next = if t + 1 < steps {
                    &chunk.observations[(i + envs) * p..(i + envs + 1) * p]
                } else if chunk.final_observations.is_empty() {
                    state
                } else {
                    &chunk.final_observations[e * p..(e + 1) * p]
                };
                self.push(
                    state,
                    chunk.actions[i],
                    chunk.rewards[i],
                    chunk.dones[i] == 1,
                    next,
                );
            }
        }
        envs * steps
    }
}

/// The online and target networks, Adam, the replay memory and the schedule counters.
pub struct Dqn {
    /// The network actors act with.
    pub online: DqnNet,
    /// The bootstrap network.
    pub target: DqnNet,
    /// Adam and its moments.
    pub optimizer: ModuleOptimizer,
    /// Minibatch sampling and noise; checkpointed.
    pub rng: Pcg64,
    /// The replay memory (not checkpointed: a resumed run warms it up again).
    pub replay: Replay,
    device: Device,
    config: DqnConfig,
    builder: ObservationBuilder,
    shape: [usize; 3],
    /// New transitions not yet matched by a gradient step.
    owed: usize,
    /// Transitions since the last target copy.
    since_target: u64,
    /// Transitions seen in all.
    pub transitions: u64,
}

impl Dqn {
    /// A fresh DQN on `device` (an autodiff device), both networks equal.
    pub fn new(config: DqnConfig, spec: &ObservationSpec, rng: Pcg64, device: Device) -> Self {
        let online = DqnNet::new(
            spec.channels.len(),
            spec.view_height,
            spec.view_width,
            config.noisy_sigma0,
            &device,
        );
        Dqn {
            target: online.clone(),
            online,
            optimizer: AdamConfig::new().init(),
            rng,
            replay: Replay::new(config.replay_capacity as usize, spec.packed_len()),
            device,
            builder: ObservationBuilder::new(spec.clone()).expect("training spec is valid"),
            shape: [spec.channels.len(), spec.view_height, spec.view_width],
            config,
            owed: 0,
            since_target: 0,
            transitions: 0,
        }
    }

    fn centring(&self) -> Centring {
        match self.config.dueling_mean {
            DuelingMean::Tensor => Centring::Tensor,
            DuelingMean::PerSample => Centring::PerSample,
        }
    }

    fn noise(&mut self) -> DqnNoise {
        let mut buffer = Vec::new();
        let rng = &mut self.rng;
        DqnNoise::sample(&self.online, || {
            normal(rng, &mut buffer, 1);
            buffer[0] as f64
        })
    }

    /// Stores the chunks' transitions and takes the gradient steps they pay for, each with
    /// step size `learning_rate`; the figures are averaged over those steps (all zero while
    /// warming up).
    pub fn update(&mut self, chunks: &[ValidChunk], learning_rate: f64) -> UpdateStats {
        let mut new = 0;
        for chunk in chunks {
            new += self.replay.push_chunk(chunk);
        }
        self.transitions += new as u64;
        self.since_target += new as u64;
        let mut stats = UpdateStats {
            learning_rate,
            dqn: Some(DqnFigures::default()),
            ..UpdateStats::default()
        };
        if (self.replay.len() as u64) < self.config.warmup_steps {
            return stats;
        }
        self.owed += new;
        let every = self.config.train_every as usize;
        let steps = self.owed / every;
        self.owed %= every;
        for _ in 0..steps {
            let (loss, q) = self.step(learning_rate);
            let figures = stats.dqn.get_or_insert_with(DqnFigures::default);
            figures.td_loss += loss / steps as f64;
            figures.q_mean += q / steps as f64;
        }
        if self.since_target >= self.config.target_update_steps {
            self.target = self.online.clone();
            self.since_target = 0;
        }
        stats
    }

    /// One gradient step on a uniform minibatch; returns (TD loss, mean Q of the actions).
    fn step(&mut self, learning_rate: f64) -> (f64, f64) {
        let m = self.config.batch_size as usize;
        let obs_len: usize = self.shape.iter().product();
        let p = self.replay.packed_len;
        let mut states = vec![0f32; m * obs_len];
        let mut next_states = vec![0f32; m * obs_len];
        let (mut actions, mut rewards, mut not_done) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..m {
            let i = self.rng.integers(self.replay.len() as u64) as usize;
            for (from, to) in [
                (&self.replay.states, &mut states),
                (&self.replay.next_states, &mut next_states),
            ] {
                self.builder
                    .unpack_f32(
                        &from[i * p..(i + 1) * p],
                        &mut to[k * obs_len..(k + 1) * obs_len],
                        Layout::Chw,
                    )
                    .expect("replay holds validated observations");
            }
            actions.push(self.replay.actions[i] as i64);
            rewards.push(self.replay.rewards[i]);
            not_done.push(if self.replay.dones[i] { 0.0f32 } else { 1.0 });
        }
        let online_noise = self.noise();
        let target_noise = self.noise();
        let [c, h, w] = self.shape;
        let device = &self.device;
        let obs = |v: Vec<f32>| Tensor::<4>::from_data(TensorData::new(v, [m, c, h, w]), device);
        let vector = |v: Vec<f32>| Tensor::<1>::from_data(TensorData::new(v, [m]), device);
        let centring = self.centring();
        // y = r + gamma (1 - done) max_a Q_target(s', a), without gradient.
        let next_q = self
            .target
            .forward(obs(next_states), &target_noise, centring)
            .detach()
            .max_dim(1)
            .squeeze_dim::<1>(1);
        let targets = vector(rewards) + next_q * vector(not_done).mul_scalar(self.config.gamma);
        let q = self
            .online
            .forward(obs(states), &online_noise, centring)
            .gather(
                1,
                Tensor::<2, Int>::from_data(TensorData::new(actions, [m, 1]), device),
            )
            .squeeze_dim::<1>(1);
        let mean_q = q.clone().mean().into_scalar::<f32>() as f64;
        let loss = (q - targets.detach()).powi_scalar(2).mean();
        let value = loss.clone().into_scalar::<f32>() as f64;
        let grads = GradientsParams::from_grads(loss.backward(), &self.online);
        let online = self.online.clone();
        self.online = self.optimizer.step(learning_rate, online, grads);
        (value, mean_q)
    }
}

impl Algorithm for Dqn {
    fn learning_rate(&self, _trained_steps: u64, _total_steps: u64) -> f64 {
        self.config.learning_rate
    }

    fn update(&mut self, chunks: &[ValidChunk], version: u64, learning_rate: f64) -> Update {
        // DQN keeps the chunks packed in its replay memory; only their sizes and lags count.
        let mut batch = crate::batch::Batch::default();
        crate::batch::append_lags(&mut batch, chunks, version);
        let stats = Dqn::update(self, chunks, learning_rate);
        Update {
            stats,
            steps: batch.len() as u64,
            lags: batch.lags,
        }
    }

    fn weights(&self) -> Result<Vec<u8>, LearnerError> {
        Ok(aup_nets::weights::to_bytes(&self.online)?)
    }

    fn finite(&self) -> bool {
        aup_nets::weights::all_finite(&self.online) && aup_nets::weights::all_finite(&self.target)
    }

    fn save(&self) -> Result<SavedAlgorithm, LearnerError> {
        let target = aup_nets::weights::to_bytes(&self.target)?;
        SavedAlgorithm::new(self.weights()?, &self.optimizer, &self.rng, Some(target))
    }

    fn restore(&mut self, saved: &mut Checkpoint) -> Result<(), LearnerError> {
        self.online = aup_nets::weights::from_bytes(self.online.clone(), &saved.policy)?;
        if let Some(target) = &saved.target {
            self.target = aup_nets::weights::from_bytes(self.target.clone(), target)?;
        }
        let fresh = AdamConfig::new().init();
        restore_optimizer(&mut self.optimizer, fresh, &mut self.rng, saved)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_replay_ring_keeps_the_newest_and_links_next_states() {
        let mut replay = Replay::new(3, 2);
        for k in 0..5u8 {
            replay.push(&[k, k], k, k as f32, false, &[k + 1, k + 1]);
        }
        assert_eq!(replay.len(), 3);
        // Slots hold transitions 3, 4, 2 (ring order).
        assert_eq!(replay.actions, [3, 4, 2]);
        assert_eq!(&replay.next_states[2..4], &[5, 5]);
    }

    #[test]
    fn dqn_learns_a_constant_reward_and_respects_warmup() {
        let _seeded = crate::seeded_device();
        let device = aup_nets::DeviceChoice::Flex.training_device().unwrap();
        device.seed(3);
        let spec = ObservationSpec::training();
        let config = DqnConfig {
            warmup_steps: 64,
            batch_size: 16,
            train_every: 4,
            target_update_steps: 64,
            learning_rate: 1e-3,
            gamma: 0.0,
            ..DqnConfig::default()
        };
        let mut dqn = Dqn::new(config, &spec, Pcg64::from_seed(1), device);
        let (envs, steps) = (4u32, 8u32);
        let n = (envs * steps) as usize;
        let chunk = RolloutChunk {
            num_envs: envs,
            num_steps: steps,
            observations: vec![0u8; n * spec.packed_len()].into(),
            actions: vec![2u8; n].into(),
            rewards: vec![1.0; n],
            dones: vec![0u8; n].into(),
            ..RolloutChunk::default()
        };
        let chunk = ValidChunk::assume(chunk);
        // 32 transitions: still warming up, no step.
        let stats = dqn.update(std::slice::from_ref(&chunk), 1e-3);
        assert_eq!(stats.dqn, Some(DqnFigures::default()));
        assert_eq!(stats.policy_loss, 0.0);
        let mut last = 0.0;
        for _ in 0..30 {
            let stats = dqn.update(std::slice::from_ref(&chunk), 1e-3);
            last = stats.dqn.unwrap().q_mean;
        }
        // gamma 0: Q(s, 2) goes to the reward, 1.
        assert!((last - 1.0).abs() < 0.3, "mean Q {last}");
        // The step size given is the one taken (a rollback's lowered rate reaches Adam): at
        // 0 the network no longer moves.
        let before = dqn.weights().unwrap();
        let stats = Algorithm::update(&mut dqn, std::slice::from_ref(&chunk), 0, 0.0);
        assert_eq!(stats.stats.learning_rate, 0.0);
        assert_eq!(dqn.weights().unwrap(), before);
        assert_eq!(dqn.learning_rate(0, 1), 1e-3);
    }
}
