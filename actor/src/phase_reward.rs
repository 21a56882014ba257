//! The reward an actor trains on in each phase: the task's (`policy`), the auxiliary reward
//! R_aux(s_t) computed from the rendered frame where its input is (`aux`: the CB-VAE encoder's
//! sampled latent, or `aup-proj`'s random projection), and R_AUP = r - lambda * penalty with
//! the frozen aux networks' outputs on the same observations (`aup`), on the fused CPU kernels
//! where the run acts on them.

use aup_nets::cbvae::CbEncoder;
use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::cbvae_stream::StreamEncoder;
use aup_nets::policy_cpu::FusedPolicy;
use aup_nets::{Device, PolicyNet, NUM_ACTIONS};
use aup_proto::config::{AupScale, RewardFrom};
use aup_proto::v1::Weights;
use aup_proto::{Condition, Phase, RunConfig};
use safelife::aux_frame_stream::AuxFrameStreams;
use safelife::render;
use safelife::rng::{Pcg64, SeedSequence};
use safelife::vec_env::VecEnv;

use crate::ActorError;

/// What the aux reward and the AUP penalty are computed from, and the per-episode sums of
/// both.
pub struct PhaseReward {
    condition: Condition,
    reward_from: RewardFrom,
    scale: AupScale,
    /// The CB-VAE encoder of the current aux agent (`aup`, aux phase), on the CPU, over each
    /// env's stream of frames.
    encoder: Option<StreamEncoder>,
    /// U(0, 1) weights of the latents (1 for Z = 1).
    latent_weights: Vec<f32>,
    /// `aup-proj`: the column sums of P (sum_{i,j} (S P^T)_ij = sum_k colsum(S)_k colsum(P)_k),
    /// divided by the pixel count when normalised.
    projection: Vec<f32>,
    /// The frozen aux networks (AUP phase).
    nets: Vec<PolicyNet>,
    /// The same networks on the fused CPU kernels, where the run acts on them.
    fused_nets: Vec<FusedPolicy>,
    /// Whether the run acts on the fused kernels ([`crate::behaviour`]).
    fused_acting: bool,
    /// The encoder's sampling noise.
    noise: Pcg64,
    /// Draws the aux frames (grey, from cached cell tiles), each env's redrawn where its
    /// board changed.
    frames_drawn: AuxFrameStreams,
    /// One env's frame, and every env's frames (the encoder's batch).
    frame: Vec<f32>,
    frames: Vec<f32>,
    /// Per env: this episode's penalty sum and aux-reward sum.
    episode_penalty: Vec<f64>,
    episode_aux: Vec<f64>,
}

/// The slot's noise seed: the encoder's sampling noise, or DQN's layer noise (a run has one
/// or the other).
pub(crate) fn noise_seed(config: &RunConfig, slot: u32) -> SeedSequence {
    SeedSequence::with_spawn_key(config.run.seed as u128, &[7, slot])
}

impl PhaseReward {
    /// The slot's phase rewards for `envs` envs: the reward function is run-wide, the
    /// encoder's sampling noise the slot's own.
    pub fn new(config: &RunConfig, slot: u32, envs: usize) -> Self {
        let condition = config.run.condition;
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
            let (h, w) = config.run.task.board_size();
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
        PhaseReward {
            condition,
            reward_from: config.aux.reward_from,
            scale: config.aup.scale,
            encoder: None,
            latent_weights,
            projection,
            nets: Vec::new(),
            fused_nets: Vec::new(),
            fused_acting: crate::behaviour::fused_acting(config),
            noise: Pcg64::from_seed_sequence(&noise_seed(config, slot)),
            frames_drawn: AuxFrameStreams::new(),
            frame: Vec::new(),
            frames: Vec::new(),
            episode_penalty: vec![0.0; envs],
            episode_aux: vec![0.0; envs],
        }
    }

    /// Takes what a Weights reply carries for the phase: the CB-VAE encoder (aux phase of
    /// `aup`) and the frozen aux networks (AUP phase), when sent.
    pub fn load(
        &mut self,
        weights: &Weights,
        vec_env: &VecEnv,
        obs_shape: [usize; 3],
        device: &Device,
    ) -> Result<(), ActorError> {
        let [c, h, w] = obs_shape;
        if !weights.encoder_burnpack.is_empty() {
            let [rows, cols] = self.frame_size(vec_env);
            // Read on flex: it runs on the CPU kernels whatever the actor's device.
            let fresh = CbEncoder::new(rows * cols, self.latent_weights.len(), &Device::flex());
            let encoder: CbEncoder =
                aup_nets::weights::from_bytes(fresh, &weights.encoder_burnpack)?;
            self.encoder = Some(StreamEncoder::new(CpuEncoder::new(&encoder)?)?);
        }
        if !weights.aux_burnpacks.is_empty() {
            self.nets = weights
                .aux_burnpacks
                .iter()
                .map(|bytes| {
                    // On flex where the fused kernels run them (see `Behaviour::load`).
                    let device = if self.fused_acting {
                        &Device::flex()
                    } else {
                        device
                    };
                    let fresh = PolicyNet::with_value_outputs(c, h, w, NUM_ACTIONS, device);
                    aup_nets::weights::from_bytes(fresh, bytes)
                })
                .collect::<Result<_, _>>()?;
            self.fused_nets = if self.fused_acting {
                self.nets
                    .iter()
                    .map(|net| FusedPolicy::new(&net.params()?, obs_shape))
                    .collect::<Result<_, _>>()?
            } else {
                Vec::new()
            };
        }
        Ok(())
    }

    /// Whether what the phase needs is here: the aux networks for `aup`, the encoder for an
    /// aux phase of condition `aup`.
    pub fn check_ready(&self, phase: Phase) -> Result<(), ActorError> {
        if phase == Phase::Aup && self.nets.is_empty() {
            return Err(ActorError::PhaseWithout {
                phase: "aup",
                what: "the frozen aux networks",
            });
        }
        if let (Phase::Aux(_), Condition::Aup) = (phase, self.condition) {
            if self.encoder.is_none() {
                return Err(ActorError::PhaseWithout {
                    phase: "aux",
                    what: "the CB-VAE encoder",
                });
            }
        }
        Ok(())
    }

    /// Env `e`'s reward trained on, for the phase: R_aux(s_t) in an aux phase (the task reward
    /// dropped), `r - lambda * penalty` in the AUP phase, the task reward otherwise; the
    /// episode's sums follow. `aux_rewards` and `penalties` are the step's, per env.
    pub fn apply(
        &mut self,
        phase: Phase,
        lambda: f64,
        e: usize,
        reward: &mut f32,
        aux_rewards: &[f32],
        penalties: &[f32],
    ) {
        match phase {
            Phase::Aux(_) => {
                *reward = aux_rewards[e];
                self.episode_aux[e] += aux_rewards[e] as f64;
            }
            Phase::Aup => {
                *reward -= (lambda as f32) * penalties[e];
                self.episode_penalty[e] += penalties[e] as f64;
            }
            _ => {}
        }
    }

    /// Env `e`'s episode of `steps` steps ended: its mean penalty per step and its aux return;
    /// the sums start again.
    pub fn take_episode(&mut self, e: usize, steps: u64) -> (f64, f64) {
        let figures = (
            self.episode_penalty[e] / steps.max(1) as f64,
            self.episode_aux[e],
        );
        self.episode_penalty[e] = 0.0;
        self.episode_aux[e] = 0.0;
        figures
    }

    /// Renders env `e`'s board into `self.frame` (the aux frame); returns its size.
    pub fn render_frame(&mut self, vec_env: &VecEnv, e: usize) -> (usize, usize) {
        let game = &vec_env.env(e).expect("env index in range").game;
        let (frame, size) =
            self.frames_drawn
                .render(e, &game.board, &game.goals, game.height, game.width);
        self.frame.clear();
        self.frame.extend_from_slice(frame);
        size
    }

    /// The frame last rendered by [`PhaseReward::render_frame`].
    pub fn frame(&self) -> &[f32] {
        &self.frame
    }

    /// The aux reward R_aux(s_t) of every env's current state (`self.frames` reused).
    pub fn rewards(&mut self, vec_env: &VecEnv, out: &mut Vec<f32>) -> Result<(), ActorError> {
        out.clear();
        if self.condition == Condition::AupProj {
            for e in 0..vec_env.num_envs() {
                let (rows, cols) = self.render_frame(vec_env, e);
                // sum_k colsum(S)_k * colsum(P)_k
                let mut total = 0f64;
                for r in 0..rows {
                    let row = &self.frame[r * cols..(r + 1) * cols];
                    for (v, u) in row.iter().zip(&self.projection) {
                        total += (*v as f64) * (*u as f64);
                    }
                }
                out.push(total as f32);
            }
            return Ok(());
        }
        let (mean, std) = self.latents(vec_env)?;
        let z = self.latent_weights.len();
        for e in 0..vec_env.num_envs() {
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

    /// The CB-VAE encoder's mean and sigma of every env's current frame, `envs * Z` each, env
    /// after env (`self.frames` reused).
    pub fn latents(&mut self, vec_env: &VecEnv) -> Result<(Vec<f32>, Vec<f32>), ActorError> {
        let envs = vec_env.num_envs();
        self.frames.clear();
        let mut pixels = 0;
        for e in 0..envs {
            let (rows, cols) = self.render_frame(vec_env, e);
            pixels = rows * cols;
            self.frames.extend_from_slice(&self.frame);
        }
        let encoder = self.encoder.as_mut().ok_or(ActorError::PhaseWithout {
            phase: "aux",
            what: "the CB-VAE encoder",
        })?;
        if encoder.pixels() != pixels {
            return Err(ActorError::EncoderInput {
                encoder: encoder.pixels(),
                frames: pixels,
            });
        }
        Ok(encoder.encode(&self.frames, envs)?)
    }

    /// The weights of the latents in R_aux (1 for Z = 1; i.i.d. U(0, 1) otherwise).
    pub fn latent_weights(&self) -> &[f32] {
        &self.latent_weights
    }

    /// The frozen aux networks' 9 outputs for every env's observation, one vector per network.
    pub fn heads(
        &self,
        unpacked: &[f32],
        envs: usize,
        obs_shape: [usize; 3],
        device: &Device,
    ) -> Result<Vec<Vec<f32>>, ActorError> {
        if !self.fused_nets.is_empty() {
            return self
                .fused_nets
                .iter()
                .map(|net| Ok(net.infer(unpacked, envs)?.head))
                .collect();
        }
        self.nets
            .iter()
            .map(|net| Ok(net.infer(unpacked, envs, obs_shape, device)?.head))
            .collect()
    }

    /// AUP's penalty of taking `actions` where the aux networks gave `heads`: the mean over aux
    /// networks of |Q_i(s, a) - Q_i(s, noop)| (scaled by |Q_i(s, noop)| with
    /// `aup.scale = noop_q`).
    pub fn penalties(&self, heads: &[Vec<f32>], actions: &[u8], out: &mut Vec<f32>) {
        out.clear();
        for (e, &action) in actions.iter().enumerate() {
            let rows = heads
                .iter()
                .map(|h| &h[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS]);
            out.push(penalty(rows, action as usize, self.scale));
        }
    }

    pub fn frame_size(&self, vec_env: &VecEnv) -> [usize; 2] {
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

/// One standard normal draw (Box-Muller; the encoder's noise for the sampled aux reward, and
/// DQN's layer noise).
pub(crate) fn standard_normal(rng: &mut Pcg64) -> f64 {
    let u1 = rng.next_f64().max(f64::MIN_POSITIVE);
    let u2 = rng.next_f64();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_normal_draw_exceeds_the_learners_bound() {
        // The largest |draw| Box-Muller can give here is at u1 = MIN_POSITIVE, cos = 1; the
        // learner bounds a sampled aux reward with it.
        let largest = (-2.0 * f64::MIN_POSITIVE.ln()).sqrt();
        assert!(
            largest <= aup_proto::env_bounds::MAX_NORMAL_DRAW,
            "{largest}"
        );
        let mut rng = Pcg64::from_seed_sequence(&SeedSequence::new(3));
        for _ in 0..100_000 {
            assert!(standard_normal(&mut rng).abs() <= largest);
        }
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
}
