//! PPO's update on the fused CPU network: the same advantages, shuffles, minibatches,
//! normalisation, loss, global gradient clipping and Adam as [`Ppo::update`], with the
//! forward and backward passes of [`FusedPolicy`] (each minibatch cut in two halves, one per
//! core) instead of burn's autodiff. Its checkpoints are burn's (network burnpack, optimiser record), so a run moves between the two.

use crate::validate::ValidChunk;
use aup_nets::policy_cpu::{Cells, FusedParams, FusedPolicy};
use aup_nets::policy_params::PolicyParams;
use aup_nets::{weights, PolicyNet};
use aup_proto::config::PpoConfig;
use burn::tensor::Device;
use safelife::observation::ObservationSpec;
use safelife::rng::Pcg64;

use super::loss::{ppo_loss, LossInput, ValueHead};
use super::optimizer_record::{self, AdamRecord};
use crate::adam::AdamStep;
use crate::algorithm::{Algorithm, SavedAlgorithm, Update};
use crate::checkpoint::{Checkpoint, LearnerState};
use crate::ppo::{
    advantages, explained_variance, minibatch_advantages, minibatch_ranges, Batch, UpdateStats,
};
use crate::LearnerError;

/// burn's `AdamConfig` defaults, which [`Ppo`](crate::ppo::Ppo) uses.
const BETA_1: f32 = 0.9;
const BETA_2: f32 = 0.999;

/// One tensor's (or half a tensor's) weights, moments and gradients for Adam's step.
type AdamSlices<'a> = (&'a mut [f32], &'a mut [f32], &'a mut [f32], &'a [f32]);

/// Adam's moments in the fused layouts.
struct Moments {
    m: FusedParams,
    v: FusedParams,
    /// Steps taken.
    time: usize,
}

/// The network, Adam's moments and the minibatch shuffler of a fused PPO learner.
pub struct FusedPpo {
    policy: FusedPolicy,
    /// The burn network the parameters load from and save to: its shapes and parameter ids
    /// (which key the optimiser record) are the checkpoint's.
    template: PolicyNet,
    /// The device `template` lives on (a plain CPU device).
    device: Device,
    /// `None` until the first step, as burn's Adam.
    moments: Option<Moments>,
    /// Shuffles minibatches; its state is checkpointed.
    pub rng: Pcg64,
    /// The settings.
    pub config: PpoConfig,
    /// How the value head is read.
    pub value_head: ValueHead,
    /// How the chunks' packed observations unpack.
    pub spec: ObservationSpec,
}

impl FusedPpo {
    /// A fresh learner holding `net`'s parameters, for observations `spec` (planes, height,
    /// width as the network's input). `device` is where burn copies of the network are made.
    pub fn new(
        net: &PolicyNet,
        device: Device,
        config: PpoConfig,
        rng: Pcg64,
        value_head: ValueHead,
        spec: ObservationSpec,
    ) -> Result<Self, LearnerError> {
        let template = net.for_inference();
        let policy = fused_from(&template, &spec)?;
        Ok(FusedPpo {
            policy,
            template,
            device,
            moments: None,
            rng,
            config,
            value_head,
            spec,
        })
    }

    /// The network as burn's, with the current parameters.
    pub fn net(&self) -> Result<PolicyNet, LearnerError> {
        Ok(self
            .template
            .with_params(&self.burn_params(), &self.device)?)
    }

    /// The current parameters in burn's layouts.
    pub fn burn_params(&self) -> PolicyParams {
        self.policy.to_burn(&self.template_params())
    }

    fn template_params(&self) -> PolicyParams {
        self.template
            .params()
            .expect("the template network's parameters read back on the CPU")
    }

    /// One PPO update on `batch` with step size `learning_rate`.
    pub fn update(
        &mut self,
        batch: &Batch,
        learning_rate: f64,
    ) -> Result<UpdateStats, LearnerError> {
        let config = self.config.clone();
        let (advantages, targets) = advantages(batch, &config);
        let n = batch.len();
        let [planes, height, width] = self.policy.shape().input;
        if batch.obs_shape != [planes, height, width] {
            return Err(LearnerError::Batch(format!(
                "the batch's observations are {:?}, the network reads {:?}",
                batch.obs_shape,
                [planes, height, width]
            )));
        }
        let shape = self.policy.shape();
        let mut totals = UpdateStats::default();
        let mut count = 0usize;
        let mut index: Vec<usize> = (0..n).collect();
        // Each observation's nonzero cells, found once for every epoch.
        let cells = self.policy.cells(&batch.observations, n)?;
        for _epoch in 0..config.epochs {
            self.rng.shuffle(&mut index);
            for range in minibatch_ranges(n, &config) {
                let rows = &index[range];
                let pick = |v: &[f32]| -> Vec<f32> { rows.iter().map(|&i| v[i]).collect() };
                let mb_adv = minibatch_advantages(&advantages, rows, &config);
                let actions: Vec<usize> = rows.iter().map(|&i| batch.actions[i] as usize).collect();
                let (old_log_probs, old_values, mb_targets) =
                    (pick(&batch.log_probs), pick(&batch.values), pick(&targets));
                let samples: Vec<&Cells> = rows.iter().map(|&i| &cells[i]).collect();
                let cache = self.policy.forward_split_cells(&samples)?;
                let out = ppo_loss(
                    &cache.logits,
                    &cache.head,
                    [shape.actions, shape.values],
                    self.value_head,
                    &LossInput {
                        actions: &actions,
                        old_log_probs: &old_log_probs,
                        old_values: &old_values,
                        advantages: &mb_adv,
                        targets: &mb_targets,
                    },
                    &config,
                );
                let mut grads = self
                    .policy
                    .backward_split(&cache, &out.d_logits, &out.d_head);
                let norm = grads.sum_of_squares().sqrt();
                if let Some(max_norm) = config.max_grad_norm {
                    // torch.nn.utils.clip_grad_norm_: scale every gradient by max / (norm + 1e-6).
                    if norm > max_norm {
                        let factor = (max_norm / (norm + 1e-6)) as f32;
                        for g in grads.slices_mut() {
                            g.iter_mut().for_each(|v| *v *= factor);
                        }
                    }
                }
                self.adam_step(&grads, learning_rate);
                totals.add_minibatch(&UpdateStats {
                    grad_norm: norm,
                    ..out.stats
                });
                count += 1;
            }
        }
        let variance = explained_variance(&batch.values, &targets);
        Ok(totals.averaged(count, variance, learning_rate))
    }

    fn adam_step(&mut self, grads: &FusedParams, learning_rate: f64) {
        let params = self.policy.params();
        let moments = self.moments.get_or_insert_with(|| Moments {
            m: params.zeros_like(),
            v: params.zeros_like(),
            time: 0,
        });
        moments.time += 1;
        let step = AdamStep::new(
            learning_rate,
            BETA_1,
            BETA_2,
            self.config.adam_epsilon as f32,
            moments.time as i32,
        );
        let (ms, vs) = (moments.m.slices_mut(), moments.v.slices_mut());
        // Every tensor cut in two halves, one per core: the step is elementwise, so the cut
        // changes nothing in the result.
        let (mut first, mut second) = (Vec::new(), Vec::new());
        for (((w, m), v), g) in self
            .policy
            .params_mut()
            .slices_mut()
            .into_iter()
            .zip(ms)
            .zip(vs)
            .zip(grads.slices())
        {
            let half = w.len() / 2;
            let ((w1, w2), (m1, m2)) = (w.split_at_mut(half), m.split_at_mut(half));
            let ((v1, v2), (g1, g2)) = (v.split_at_mut(half), g.split_at(half));
            first.push((w1, m1, v1, g1));
            second.push((w2, m2, v2, g2));
        }
        let run = |part: Vec<AdamSlices>| {
            for (w, m, v, g) in part {
                step.apply(w, m, v, g);
            }
        };
        rayon::join(|| run(first), || run(second));
    }

    /// Adam's state as burn records it (burn's layouts), if a step has been taken.
    fn adam_record(&self) -> Option<AdamRecord> {
        let like = self.template_params();
        self.moments.as_ref().map(|mo| AdamRecord {
            time: mo.time,
            moment_1: flat_tensors(&self.policy.to_burn_layout(&mo.m, &like)),
            moment_2: flat_tensors(&self.policy.to_burn_layout(&mo.v, &like)),
        })
    }
}

/// The fused network for `net`'s parameters and `spec`'s observation shape.
fn fused_from(net: &PolicyNet, spec: &ObservationSpec) -> Result<FusedPolicy, LearnerError> {
    let input = [spec.channels.len(), spec.view_height, spec.view_width];
    Ok(FusedPolicy::new(&net.params()?, input)?)
}

/// The twelve tensors of `p` in [`PolicyParams::flat`]'s order.
fn flat_tensors(p: &PolicyParams) -> Vec<Vec<f32>> {
    let mut out = Vec::with_capacity(12);
    for c in &p.convs {
        out.push(c.weight.clone());
        out.push(c.bias.clone());
    }
    for d in [&p.dense, &p.policy, &p.value] {
        out.push(d.weight.clone());
        out.push(d.bias.clone());
    }
    out
}

/// The tensors' shapes in burn's layouts, in [`flat_tensors`]' order.
fn burn_shapes(p: &PolicyParams) -> Vec<Vec<usize>> {
    let mut out = Vec::with_capacity(12);
    for c in &p.convs {
        out.push(vec![c.outputs, c.inputs, c.kernel, c.kernel]);
        out.push(vec![c.outputs]);
    }
    for d in [&p.dense, &p.policy, &p.value] {
        out.push(vec![d.inputs, d.outputs]);
        out.push(vec![d.outputs]);
    }
    out
}

/// `flat` (in [`flat_tensors`]' order) back into `like`'s structure.
fn unflatten(flat: &[Vec<f32>], like: &PolicyParams) -> PolicyParams {
    let mut p = like.clone();
    for (l, c) in p.convs.iter_mut().enumerate() {
        c.weight = flat[2 * l].clone();
        c.bias = flat[2 * l + 1].clone();
    }
    for (l, d) in [&mut p.dense, &mut p.policy, &mut p.value]
        .into_iter()
        .enumerate()
    {
        d.weight = flat[6 + 2 * l].clone();
        d.bias = flat[7 + 2 * l].clone();
    }
    p
}

impl Algorithm for FusedPpo {
    fn learning_rate(&self, trained_steps: u64, total_steps: u64) -> f64 {
        crate::ppo::scheduled_learning_rate(&self.config, trained_steps, total_steps)
    }

    fn update(&mut self, chunks: &[ValidChunk], version: u64, learning_rate: f64) -> Update {
        let mut batch = Batch::default();
        crate::batch::append_chunks(&mut batch, chunks, version, &self.spec);
        let stats = FusedPpo::update(self, &batch, learning_rate)
            .expect("a validated batch fits the network it was collected for");
        Update {
            stats,
            steps: batch.len() as u64,
            lags: batch.lags,
        }
    }

    fn weights(&self) -> Result<Vec<u8>, LearnerError> {
        Ok(weights::to_bytes(&self.net()?)?)
    }

    fn finite(&self) -> bool {
        self.policy
            .params()
            .slices()
            .iter()
            .all(|s| s.iter().all(|v| v.is_finite()))
    }

    fn save(&self) -> Result<SavedAlgorithm, LearnerError> {
        let like = self.template_params();
        let optimizer = optimizer_record::to_bytes(
            &self.template.param_ids(),
            &burn_shapes(&like),
            self.adam_record().as_ref(),
        )?;
        Ok(SavedAlgorithm {
            policy: self.weights()?,
            optimizer,
            rng: LearnerState::rng_fields(&self.rng),
            target: None,
        })
    }

    fn restore(&mut self, saved: &mut Checkpoint) -> Result<(), LearnerError> {
        // The checkpoint's parameter ids come with its network and key its optimiser record.
        let template = weights::from_bytes(self.template.clone(), &saved.policy)?;
        let policy = fused_from(&template, &self.spec)?;
        let like = template.params()?;
        let optimizer = std::mem::take(&mut saved.optimizer);
        let record =
            optimizer_record::from_bytes(&optimizer, &template.param_ids(), &burn_shapes(&like))?;
        let moments = match record {
            None => None,
            Some(r) => Some(Moments {
                m: policy.from_burn_layout(&unflatten(&r.moment_1, &like))?,
                v: policy.from_burn_layout(&unflatten(&r.moment_2, &like))?,
                time: r.time,
            }),
        };
        self.rng = saved.state.rng().map_err(LearnerError::Checkpoint)?;
        self.template = template;
        self.policy = policy;
        self.moments = moments;
        Ok(())
    }
}
