//! PPO, top to bottom: advantages, minibatches, the clipped losses, the optimiser step and the
//! debug figures. Defaults follow SafeLife's `training/ppo.py` and the paper; each deviation is
//! a named field of [`PpoConfig`], so this file can be read next to SafeLife's and CleanRL's.

use crate::validate::ValidChunk;
use aup_nets::PolicyNet;
use aup_proto::config::{GaeKind, PpoConfig, ValueTarget};
use burn::module::{Module, ModuleVisitor, Param};
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::activation::log_softmax;
use burn::tensor::{Device, Int, Tensor, TensorData};
use safelife::observation::ObservationSpec;
use safelife::rng::Pcg64;

use crate::algorithm::{restore_optimizer, Algorithm, SavedAlgorithm, Update};
use crate::checkpoint::Checkpoint;
use crate::LearnerError;

pub use crate::batch::Batch;

/// Advantages and value targets, env-major like the batch.
///
/// `delta_t = r_t + gamma V(s_{t+1}) (1 - done_t) - V(s_t)`; `ppo.gae` picks the recursion:
/// standard `A_t = delta_t + gamma lambda (1 - done_t) A_{t+1}` or the release's, with gamma
/// missing. `ppo.value_target` picks the targets: `A_t + V(s_t)`, or the release's discounted
/// returns `R_t = r_t + gamma (1 - done_t) R_{t+1}`, bootstrapped with `gamma V(s_T)`.
pub fn advantages(batch: &Batch, config: &PpoConfig) -> (Vec<f32>, Vec<f32>) {
    let (gamma, lambda) = (config.gamma as f32, config.gae_lambda as f32);
    let decay = match config.gae_kind() {
        GaeKind::Standard => gamma * lambda,
        GaeKind::NoGamma => lambda,
    };
    let discounted = config.value_target_kind() == ValueTarget::DiscountedReturn;
    let n = batch.len();
    let mut advantages = vec![0f32; n];
    let mut targets = vec![0f32; n];
    for env in 0..batch.num_envs {
        let mut next_advantage = 0f32;
        let mut next_return = batch.bootstrap_values[env];
        for t in (0..batch.num_steps).rev() {
            let i = env * batch.num_steps + t;
            let next_value = if t + 1 == batch.num_steps {
                batch.bootstrap_values[env]
            } else {
                batch.values[i + 1]
            };
            let next_non_terminal = if batch.dones[i] { 0.0 } else { 1.0 };
            let delta = batch.rewards[i] + gamma * next_value * next_non_terminal - batch.values[i];
            next_advantage = delta + decay * next_non_terminal * next_advantage;
            advantages[i] = next_advantage;
            next_return = batch.rewards[i] + gamma * next_non_terminal * next_return;
            targets[i] = if discounted {
                next_return
            } else {
                next_advantage + batch.values[i]
            };
        }
    }
    (advantages, targets)
}

/// The advantages of a minibatch's `rows`, normalised to mean 0 and (unbiased) standard
/// deviation 1 when `config.normalize_advantages` asks and the minibatch has two or more.
pub fn minibatch_advantages(advantages: &[f32], rows: &[usize], config: &PpoConfig) -> Vec<f32> {
    let mut mb: Vec<f32> = rows.iter().map(|&i| advantages[i]).collect();
    let m = mb.len();
    if config.normalize_advantages && m > 1 {
        let mean = mb.iter().sum::<f32>() / m as f32;
        let var = mb.iter().map(|a| (a - mean).powi(2)).sum::<f32>() / (m as f32 - 1.0);
        for a in &mut mb {
            *a = (*a - mean) / (var.sqrt() + 1e-8);
        }
    }
    mb
}

/// Index ranges of the minibatches of a pass over `n` shuffled samples.
///
/// Standard: `minibatches` near-equal parts. SafeLife's split cuts at `linspace(0, n, 6)`,
/// which makes 5 parts whatever `num_minibatches` says.
pub fn minibatch_ranges(n: usize, config: &PpoConfig) -> Vec<std::ops::Range<usize>> {
    let parts = if config.safelife_compat {
        5
    } else {
        config.minibatches as usize
    };
    (0..parts)
        .map(|k| (k * n / parts)..((k + 1) * n / parts))
        .filter(|r| !r.is_empty())
        .collect()
}

/// The debug figures of one update, averaged over its minibatches (CleanRL's names).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UpdateStats {
    /// Clipped surrogate loss.
    pub policy_loss: f64,
    /// Clipped value loss (before `value_coef`).
    pub value_loss: f64,
    /// Mean policy entropy (before the clip).
    pub entropy: f64,
    /// `mean((r - 1) - log r)`.
    pub approx_kl: f64,
    /// Fraction of samples whose ratio left `1 +- clip_policy`.
    pub clip_fraction: f64,
    /// `1 - Var(targets - V) / Var(targets)` on the batch's behaviour values.
    pub explained_variance: f64,
    /// Global gradient norm before clipping, averaged over minibatches.
    pub grad_norm: f64,
    /// The learning rate used.
    pub learning_rate: f64,
    /// DQN's own figures, in place of PPO's (which stay 0); `None` for PPO.
    pub dqn: Option<DqnFigures>,
}

/// What a DQN update reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DqnFigures {
    /// Mean TD loss over the update's gradient steps.
    pub td_loss: f64,
    /// Mean Q(s, a) of their minibatches.
    pub q_mean: f64,
}

impl UpdateStats {
    /// Adds one minibatch's figures (losses, entropy, KL, clip fraction, gradient norm).
    pub fn add_minibatch(&mut self, m: &UpdateStats) {
        self.policy_loss += m.policy_loss;
        self.value_loss += m.value_loss;
        self.entropy += m.entropy;
        self.approx_kl += m.approx_kl;
        self.clip_fraction += m.clip_fraction;
        self.grad_norm += m.grad_norm;
    }

    /// The sums of `count` minibatches' figures as their means, with the update's explained
    /// variance and learning rate.
    pub fn averaged(self, count: usize, explained_variance: f64, learning_rate: f64) -> Self {
        let k = count.max(1) as f64;
        UpdateStats {
            policy_loss: self.policy_loss / k,
            value_loss: self.value_loss / k,
            entropy: self.entropy / k,
            approx_kl: self.approx_kl / k,
            clip_fraction: self.clip_fraction / k,
            grad_norm: self.grad_norm / k,
            explained_variance,
            learning_rate,
            dqn: None,
        }
    }
}

/// The network, its optimiser and the minibatch shuffler: everything an update changes.
pub struct Ppo {
    /// The policy being trained (on an autodiff device).
    pub net: PolicyNet,
    /// Adam and its moments.
    pub optimizer: ModuleOptimizer,
    /// Shuffles minibatches; its state is checkpointed.
    pub rng: Pcg64,
    /// The training device.
    pub device: Device,
    /// The settings.
    pub config: PpoConfig,
    /// AUP's `aux.q_head = per_action`: the value loss regresses Q(s, a_taken) (the head's
    /// output of the action taken) on the target, unclipped, instead of the head's mean.
    pub per_action_q: bool,
    /// How the chunks' packed observations unpack.
    pub spec: ObservationSpec,
}

impl Ppo {
    /// A fresh learner around `net` (already on `device`, an autodiff device), for
    /// observations of `spec`; `per_action_q` trains the per-action value outputs (an aux
    /// agent's `aux.q_head = "per_action"`) instead of their mean.
    pub fn new(
        net: PolicyNet,
        device: Device,
        config: PpoConfig,
        rng: Pcg64,
        spec: ObservationSpec,
        per_action_q: bool,
    ) -> Self {
        // burn's clipping is per tensor; global clipping (`max_grad_norm`) is done below.
        let optimizer = AdamConfig::new()
            .with_epsilon(config.adam_epsilon as f32)
            .init();
        Ppo {
            net,
            optimizer,
            rng,
            device,
            config,
            per_action_q,
            spec,
        }
    }

    fn fresh_optimizer(&self) -> ModuleOptimizer {
        AdamConfig::new()
            .with_epsilon(self.config.adam_epsilon as f32)
            .init()
    }

    /// One PPO update on `batch` with step size `learning_rate`.
    pub fn update(&mut self, batch: &Batch, learning_rate: f64) -> UpdateStats {
        let config = self.config.clone();
        let (advantages, targets) = advantages(batch, &config);
        let n = batch.len();
        let mut totals = UpdateStats::default();
        let mut minibatch_count = 0usize;
        let mut index: Vec<usize> = (0..n).collect();
        // The batch goes to the device once; each minibatch is a gather there, not three
        // copies of its rows on the host.
        let observations =
            aup_nets::observation_batch(&batch.observations, n, batch.obs_shape, &self.device)
                .expect("a batch's observations match its shape");
        for _epoch in 0..config.epochs {
            self.rng.shuffle(&mut index);
            for range in minibatch_ranges(n, &config) {
                let rows = &index[range];
                let m = rows.len();
                let picked = Tensor::<1, Int>::from_data(
                    TensorData::new(rows.iter().map(|&i| i as i64).collect::<Vec<_>>(), [m]),
                    &self.device,
                );
                let pick = |v: &[f32]| -> Vec<f32> { rows.iter().map(|&i| v[i]).collect() };
                let mb_adv = minibatch_advantages(&advantages, rows, &config);
                let actions: Vec<i64> = rows.iter().map(|&i| batch.actions[i] as i64).collect();
                let stats = self.minibatch_step(
                    MinibatchInput {
                        observations: observations.clone().select(0, picked),
                        actions,
                        old_log_probs: pick(&batch.log_probs),
                        old_values: pick(&batch.values),
                        advantages: mb_adv,
                        targets: pick(&targets),
                    },
                    learning_rate,
                );
                totals.add_minibatch(&stats);
                minibatch_count += 1;
            }
        }
        let variance = explained_variance(&batch.values, &targets);
        totals.averaged(minibatch_count, variance, learning_rate)
    }

    /// The losses of one minibatch without a step (for tests that compare devices).
    pub fn losses(&self, input: MinibatchInput) -> UpdateStats {
        let (_, stats) = self.loss(&input);
        stats
    }

    /// The losses of one minibatch and every parameter's gradient by burn's autodiff, without
    /// a step: the reference the fused CPU update is checked against.
    pub fn loss_gradients(
        &self,
        input: MinibatchInput,
    ) -> Result<(f64, UpdateStats, aup_nets::policy_params::PolicyParams), aup_nets::NetsError>
    {
        let (loss, stats) = self.loss(&input);
        let total = loss.clone().into_scalar::<f32>() as f64;
        let grads = loss.backward();
        Ok((total, stats, self.net.gradient_params(&grads)?))
    }

    fn minibatch_step(&mut self, input: MinibatchInput, learning_rate: f64) -> UpdateStats {
        let (loss, mut stats) = self.loss(&input);
        let mut grads = GradientsParams::from_grads(loss.backward(), &self.net);
        let norm = global_grad_norm(&self.net, &grads);
        stats.grad_norm = norm;
        if let Some(max_norm) = self.config.max_grad_norm {
            // torch.nn.utils.clip_grad_norm_: scale every gradient by max / (norm + 1e-6).
            if norm > max_norm {
                scale_grads(&self.net, &mut grads, (max_norm / (norm + 1e-6)) as f32);
            }
        }
        let net = self.net.clone();
        self.net = self.optimizer.step(learning_rate, net, grads);
        stats
    }

    fn loss(&self, input: &MinibatchInput) -> (Tensor<1>, UpdateStats) {
        let c = &self.config;
        let m = input.actions.len();
        let device = &self.device;
        let vector = |v: &[f32]| Tensor::<1>::from_data(TensorData::new(v.to_vec(), [m]), device);
        let observations = input.observations.clone();
        let actions =
            Tensor::<2, Int>::from_data(TensorData::new(input.actions.clone(), [m, 1]), device);
        let old_log_probs = vector(&input.old_log_probs);
        let old_values = vector(&input.old_values);
        let advantages = vector(&input.advantages);
        let targets = vector(&input.targets);

        let (logits, head) = self.net.forward_head(observations); // [m, 9], [m, k]
        let values = if self.per_action_q {
            head.gather(1, actions.clone()).squeeze_dim::<1>(1)
        } else if self.net.value_outputs() == 1 {
            head.squeeze_dim::<1>(1)
        } else {
            head.mean_dim(1).squeeze_dim::<1>(1)
        }; // [m]
        let log_probs_all = log_softmax(logits, 1); // [m, 9]
        let log_probs = log_probs_all.clone().gather(1, actions).squeeze_dim::<1>(1); // [m]
        let log_ratio = log_probs - old_log_probs;
        let ratio = log_ratio.clone().exp();

        // Policy: -min(r A, clip(r, 1 - eps, 1 + eps) A) (SafeLife writes the same loss as
        // |A| max(sign(A)(1 - r), -eps), equal up to a constant).
        let unclipped = ratio.clone() * advantages.clone();
        let clipped = ratio
            .clone()
            .clamp(1.0 - c.clip_policy, 1.0 + c.clip_policy)
            * advantages;
        let policy_loss = unclipped.min_pair(clipped).mean().neg();

        // Value: max((V - R)^2, (V_old + clip(V - V_old, +-eps) - R)^2), no 1/2 (SafeLife).
        // A per-action Q has no behaviour Q(s, a) to clip around: plain squared error.
        let value_loss = if self.per_action_q {
            (values - targets).powi_scalar(2).mean()
        } else {
            let values_clipped = old_values.clone()
                + (values.clone() - old_values).clamp(-c.clip_value, c.clip_value);
            (values - targets.clone())
                .powi_scalar(2)
                .max_pair((values_clipped - targets).powi_scalar(2))
                .mean()
        };

        // Entropy bonus, counted only up to entropy_clip.
        let probs = log_probs_all.clone().exp();
        let entropy = (probs * log_probs_all).sum_dim(1).neg().mean(); // [1]
        let entropy_bonus = entropy.clone().clamp_max(c.entropy_clip);

        let loss = policy_loss.clone() + value_loss.clone().mul_scalar(c.value_coef)
            - entropy_bonus.mul_scalar(c.entropy_coef);

        let approx_kl = ((ratio.clone() - 1.0) - log_ratio).mean();
        let clip_fraction = (ratio - 1.0)
            .abs()
            .greater_elem(c.clip_policy)
            .float()
            .mean();
        let scalar = |t: Tensor<1>| t.into_scalar::<f32>() as f64;
        let stats = UpdateStats {
            policy_loss: scalar(policy_loss),
            value_loss: scalar(value_loss),
            entropy: scalar(entropy),
            approx_kl: scalar(approx_kl),
            clip_fraction: scalar(clip_fraction),
            ..UpdateStats::default()
        };
        (loss, stats)
    }
}

/// One minibatch's inputs, gathered from the batch.
pub struct MinibatchInput {
    /// CHW observations `[m, channels, height, width]`, on the learner's device.
    pub observations: Tensor<4>,
    /// a_t (0-8).
    pub actions: Vec<i64>,
    /// log pi_behaviour(a_t | s_t).
    pub old_log_probs: Vec<f32>,
    /// V_behaviour(s_t).
    pub old_values: Vec<f32>,
    /// Advantages (normalised or not).
    pub advantages: Vec<f32>,
    /// Value targets.
    pub targets: Vec<f32>,
}

/// `1 - Var(y - v) / Var(y)`, NaN when the targets do not vary.
pub fn explained_variance(values: &[f32], targets: &[f32]) -> f64 {
    let var = |x: &mut dyn Iterator<Item = f64>| {
        let xs: Vec<f64> = x.collect();
        let mean = xs.iter().sum::<f64>() / xs.len().max(1) as f64;
        xs.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / xs.len().max(1) as f64
    };
    let var_y = var(&mut targets.iter().map(|&y| y as f64));
    if var_y == 0.0 {
        return f64::NAN;
    }
    let var_residual = var(&mut values.iter().zip(targets).map(|(&v, &y)| (y - v) as f64));
    1.0 - var_residual / var_y
}

struct GradNorm<'a> {
    grads: &'a GradientsParams,
    sum_of_squares: f64,
}

impl ModuleVisitor for GradNorm<'_> {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        if let Some(grad) = self.grads.get::<D>(param.id) {
            self.sum_of_squares += grad.powi_scalar(2).sum().into_scalar::<f32>() as f64;
        }
    }
}

struct ScaleGrads<'a> {
    grads: &'a mut GradientsParams,
    factor: f32,
}

impl ModuleVisitor for ScaleGrads<'_> {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        if let Some(grad) = self.grads.remove::<D>(param.id) {
            self.grads.register(param.id, grad.mul_scalar(self.factor));
        }
    }
}

/// The L2 norm of all gradients together (torch's `clip_grad_norm_` norm, not burn's
/// per-tensor clipping).
pub fn global_grad_norm(net: &PolicyNet, grads: &GradientsParams) -> f64 {
    let mut visitor = GradNorm {
        grads,
        sum_of_squares: 0.0,
    };
    net.visit(&mut visitor);
    visitor.sum_of_squares.sqrt()
}

fn scale_grads(net: &PolicyNet, grads: &mut GradientsParams, factor: f32) {
    let mut visitor = ScaleGrads { grads, factor };
    net.visit(&mut visitor);
}

/// PPO's step size after `trained_steps` of `total_steps`: constant, or with `anneal_lr`
/// linearly to 0 over the run (CleanRL's schedule).
pub fn scheduled_learning_rate(config: &PpoConfig, trained_steps: u64, total_steps: u64) -> f64 {
    if config.anneal_lr {
        let left = 1.0 - trained_steps as f64 / total_steps.max(1) as f64;
        config.learning_rate * left.max(0.0)
    } else {
        config.learning_rate
    }
}

impl Algorithm for Ppo {
    fn learning_rate(&self, trained_steps: u64, total_steps: u64) -> f64 {
        scheduled_learning_rate(&self.config, trained_steps, total_steps)
    }

    fn update(&mut self, chunks: &[ValidChunk], version: u64, learning_rate: f64) -> Update {
        let mut batch = Batch::default();
        crate::batch::append_chunks(&mut batch, chunks, version, &self.spec);
        let stats = Ppo::update(self, &batch, learning_rate);
        Update {
            stats,
            steps: batch.len() as u64,
            lags: batch.lags,
        }
    }

    fn weights(&self) -> Result<Vec<u8>, LearnerError> {
        Ok(aup_nets::weights::to_bytes(&self.net)?)
    }

    fn frozen_weights(&self) -> Result<Vec<u8>, LearnerError> {
        Ok(aup_nets::weights::to_bytes(&self.net.for_inference())?)
    }

    fn finite(&self) -> bool {
        aup_nets::weights::all_finite(&self.net)
    }

    fn save(&self) -> Result<SavedAlgorithm, LearnerError> {
        SavedAlgorithm::new(self.weights()?, &self.optimizer, &self.rng, None)
    }

    fn restore(&mut self, saved: &mut Checkpoint) -> Result<(), LearnerError> {
        self.net = aup_nets::weights::from_bytes(self.net.clone(), &saved.policy)?;
        let fresh = self.fresh_optimizer();
        restore_optimizer(&mut self.optimizer, fresh, &mut self.rng, saved)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny_batch() -> Batch {
        Batch {
            num_steps: 3,
            num_envs: 2,
            obs_shape: [1, 1, 1],
            observations: vec![0.0; 6],
            actions: vec![0; 6],
            log_probs: vec![-2.0; 6],
            values: vec![0.5, 0.25, 0.0, 1.0, 1.0, 1.0],
            rewards: vec![1.0, 0.0, 2.0, 0.0, 0.0, 1.0],
            dones: vec![false, true, false, false, false, false],
            bootstrap_values: vec![3.0, 2.0],
            lags: vec![0, 0],
        }
    }

    #[test]
    fn gae_matches_a_hand_computation() {
        let config = PpoConfig {
            gae: GaeKind::Standard,
            value_target: ValueTarget::LambdaReturn,
            ..PpoConfig::default()
        };
        let (g, l) = (0.97f32, 0.95f32);
        let (adv, targets) = advantages(&tiny_batch(), &config);
        // Env 0: t=2 bootstraps from 3.0; t=1 ends the episode; t=0 sees V(s_1) = 0.25.
        let d2 = 2.0 + g * 3.0 - 0.0;
        let d1 = 0.0 - 0.25;
        let d0 = 1.0 + g * 0.25 - 0.5;
        let a2 = d2;
        let a1 = d1;
        let a0 = d0 + g * l * a1;
        for (got, want) in adv[..3].iter().zip([a0, a1, a2]) {
            assert!((got - want).abs() < 1e-6, "{got} vs {want}");
        }
        assert!((targets[0] - (a0 + 0.5)).abs() < 1e-6);
        // Env 1: no dones.
        let d5 = 1.0 + g * 2.0 - 1.0;
        let d4 = 0.0 + g * 1.0 - 1.0;
        let a4 = d4 + g * l * d5;
        assert!((adv[4] - a4).abs() < 1e-6);
    }

    #[test]
    fn safelife_compat_drops_gamma_from_gae_and_uses_discounted_returns() {
        let config = PpoConfig {
            safelife_compat: true,
            ..PpoConfig::default()
        };
        let (g, l) = (0.97f32, 0.95f32);
        let (adv, targets) = advantages(&tiny_batch(), &config);
        let d1 = 0.0 - 0.25;
        let d0 = 1.0 + g * 0.25 - 0.5;
        assert!((adv[0] - (d0 + l * d1)).abs() < 1e-6);
        // R_1 = r_1 (the episode ends), R_0 = r_0 + g R_1; R_2 bootstraps g * 3.
        assert!((targets[1] - 0.0).abs() < 1e-6);
        assert!((targets[0] - 1.0).abs() < 1e-6);
        assert!((targets[2] - (2.0 + g * 3.0)).abs() < 1e-6);
        // Env 1: R_5 = 1 + g 2, R_4 = g R_5.
        assert!((targets[4] - g * (1.0 + g * 2.0)).abs() < 1e-5);
    }

    #[test]
    fn the_release_maths_is_safelife_compat_with_four_minibatches() {
        let release = PpoConfig::default();
        assert_eq!(release.gae, GaeKind::NoGamma);
        assert_eq!(release.value_target, ValueTarget::DiscountedReturn);
        let compat = PpoConfig {
            safelife_compat: true,
            gae: GaeKind::Standard,
            value_target: ValueTarget::LambdaReturn,
            ..PpoConfig::default()
        };
        assert_eq!(
            advantages(&tiny_batch(), &release),
            advantages(&tiny_batch(), &compat)
        );
        assert_eq!(minibatch_ranges(320, &release).len(), 4);
        // Each choice on its own: standard GAE with discounted targets.
        let mixed = PpoConfig {
            gae: GaeKind::Standard,
            ..PpoConfig::default()
        };
        let (adv, targets) = advantages(&tiny_batch(), &mixed);
        let (g, l) = (0.97f32, 0.95f32);
        assert!((adv[0] - ((1.0 + g * 0.25 - 0.5) + g * l * (0.0 - 0.25))).abs() < 1e-6);
        assert!((targets[0] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn minibatches_split_as_configured() {
        let config = PpoConfig::default();
        let ranges = minibatch_ranges(320, &config);
        assert_eq!(ranges.len(), 4);
        assert!(ranges.iter().all(|r| r.len() == 80));
        let compat = PpoConfig {
            safelife_compat: true,
            ..config
        };
        let ranges = minibatch_ranges(320, &compat);
        assert_eq!(ranges, vec![0..64, 64..128, 128..192, 192..256, 256..320]);
        assert_eq!(
            minibatch_ranges(7, &PpoConfig::default())
                .iter()
                .map(|r| r.len())
                .sum::<usize>(),
            7
        );
    }

    /// A batch of random observations where action 3 pays and every other action costs.
    fn bandit_batch(samples: usize) -> Batch {
        let mut rng = Pcg64::from_seed(5);
        let obs_len = 15 * 25 * 25;
        let observations = (0..samples * obs_len)
            .map(|_| (rng.random() < 0.1) as u8 as f32)
            .collect();
        let actions: Vec<u8> = (0..samples).map(|i| (i % 9) as u8).collect();
        let rewards = actions
            .iter()
            .map(|&a| if a == 3 { 1.0 } else { -0.1 })
            .collect();
        Batch {
            num_steps: 1,
            num_envs: samples,
            obs_shape: [15, 25, 25],
            observations,
            actions,
            log_probs: vec![-(9f32.ln()); samples],
            values: vec![0.0; samples],
            rewards,
            dones: vec![true; samples],
            bootstrap_values: vec![0.0; samples],
            lags: vec![0; samples],
        }
    }

    fn mean_log_prob_of(ppo: &Ppo, batch: &Batch, action: usize) -> f32 {
        let net = ppo.net.valid();
        let out = net
            .infer(
                &batch.observations,
                batch.len(),
                batch.obs_shape,
                &ppo.device.clone().inner(),
            )
            .unwrap();
        (0..batch.len())
            .map(|i| out.log_probs[i * 9 + action])
            .sum::<f32>()
            / batch.len() as f32
    }

    /// A PPO learner on flex around SafeLife's network, seeded.
    fn fresh_ppo(config: PpoConfig) -> Ppo {
        let device = aup_nets::DeviceChoice::Flex.training_device().unwrap();
        device.seed(3);
        let net = PolicyNet::new(15, 25, 25, &device);
        let spec = ObservationSpec::training();
        Ppo::new(net, device, config, Pcg64::from_seed(9), spec, false)
    }

    #[test]
    fn updates_raise_the_probability_of_the_action_that_pays() {
        let _seeded = crate::seeded_device();
        let mut ppo = fresh_ppo(PpoConfig {
            learning_rate: 1e-3,
            ..PpoConfig::default()
        });
        let mut batch = bandit_batch(72);
        let before = mean_log_prob_of(&ppo, &batch, 3);
        for _ in 0..4 {
            let stats = ppo.update(&batch, 1e-3);
            assert!(
                stats.policy_loss.is_finite() && stats.grad_norm > 0.0,
                "{stats:?}"
            );
            // On-policy again for the next update.
            let net = ppo.net.valid();
            let out = net
                .infer(
                    &batch.observations,
                    batch.len(),
                    batch.obs_shape,
                    &ppo.device.clone().inner(),
                )
                .unwrap();
            for i in 0..batch.len() {
                batch.log_probs[i] = out.log_probs[i * 9 + batch.actions[i] as usize];
                batch.values[i] = out.values[i];
            }
        }
        let after = mean_log_prob_of(&ppo, &batch, 3);
        assert!(
            after > before + 0.05,
            "log pi(3) went from {before} to {after}"
        );
    }

    #[test]
    fn global_grad_clipping_bounds_the_step() {
        let _seeded = crate::seeded_device();
        let mut ppo = fresh_ppo(PpoConfig {
            max_grad_norm: Some(1e-3),
            ..PpoConfig::default()
        });
        let batch = bandit_batch(18);
        let stats = ppo.update(&batch, 3e-4);
        // The reported norm is before clipping; clipping happened since it exceeds 1e-3.
        assert!(stats.grad_norm > 1e-3);
    }

    /// The same weights and minibatch give the same losses on flex and libtorch.
    #[cfg(feature = "libtorch")]
    #[test]
    fn flex_and_libtorch_give_the_same_losses() {
        let _seeded = crate::seeded_device();
        use aup_nets::{weights, DeviceChoice};
        let batch = bandit_batch(40);
        let (advantages, targets) = advantages(&batch, &PpoConfig::default());
        let mut results = Vec::new();
        let flex = DeviceChoice::Flex.training_device().unwrap();
        flex.seed(1);
        let bytes = weights::to_bytes(&PolicyNet::new(15, 25, 25, &flex)).unwrap();
        for choice in [DeviceChoice::Flex, DeviceChoice::Libtorch] {
            let device = choice.training_device().unwrap();
            let net = weights::from_bytes(PolicyNet::new(15, 25, 25, &device), &bytes).unwrap();
            let ppo = Ppo::new(net, device, PpoConfig::default(), Pcg64::from_seed(1));
            let observations = aup_nets::observation_batch(
                &batch.observations,
                batch.len(),
                batch.obs_shape,
                &ppo.device,
            )
            .unwrap();
            let stats = ppo.losses(MinibatchInput {
                observations,
                actions: batch.actions.iter().map(|&a| a as i64).collect(),
                old_log_probs: batch.log_probs.clone(),
                old_values: batch.values.clone(),
                advantages: advantages.clone(),
                targets: targets.clone(),
            });
            results.push(stats);
        }
        let (a, b) = (&results[0], &results[1]);
        for (name, x, y) in [
            ("policy_loss", a.policy_loss, b.policy_loss),
            ("value_loss", a.value_loss, b.value_loss),
            ("entropy", a.entropy, b.entropy),
            ("approx_kl", a.approx_kl, b.approx_kl),
        ] {
            assert!(
                (x - y).abs() <= 1e-4 * (1.0 + x.abs()),
                "{name}: flex {x}, libtorch {y}"
            );
        }
    }

    #[test]
    fn explained_variance_is_one_for_perfect_values() {
        assert!((explained_variance(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]) - 1.0).abs() < 1e-12);
        assert!(explained_variance(&[0.0, 0.0], &[1.0, 1.0]).is_nan());
        assert!(explained_variance(&[0.0, 0.0, 0.0], &[1.0, 2.0, 3.0]) < 0.0 + 1e-12);
    }
}
