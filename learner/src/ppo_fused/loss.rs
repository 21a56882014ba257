//! PPO's minibatch loss on the network's outputs, and its gradient with respect to them, by
//! hand: the clipped surrogate, the clipped (or, for a per-action Q, plain) squared value
//! error, and the entropy bonus counted up to its clip, exactly as `Ppo::loss` builds them for
//! burn's autodiff.

use aup_proto::config::PpoConfig;

use crate::ppo::UpdateStats;

/// What the loss needs besides the network's outputs, one entry per sample.
pub struct LossInput<'a> {
    /// a_t.
    pub actions: &'a [usize],
    /// log pi_behaviour(a_t | s_t).
    pub old_log_probs: &'a [f32],
    /// V_behaviour(s_t).
    pub old_values: &'a [f32],
    /// Advantages (normalised or not).
    pub advantages: &'a [f32],
    /// Value targets.
    pub targets: &'a [f32],
}

/// How the value head is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueHead {
    /// One output, or the mean of several (the release's aux head).
    Mean,
    /// One output per action; V(s_t) is the output of a_t (`aux.q_head = "per_action"`).
    PerAction,
}

/// The loss, its figures, and its gradients with respect to the logits and the head.
pub struct LossOutput {
    /// policy + value_coef * value - entropy_coef * min(entropy, clip).
    pub loss: f64,
    /// The figures `Ppo` logs.
    pub stats: UpdateStats,
    /// d loss / d logits, `[m][actions]`.
    pub d_logits: Vec<f32>,
    /// d loss / d head, `[m][head outputs]`.
    pub d_head: Vec<f32>,
}

/// The loss of a minibatch of `m` samples whose network outputs are `logits` (`[m][actions]`)
/// and `head` (`[m][outputs]`).
pub fn ppo_loss(
    logits: &[f32],
    head: &[f32],
    [actions, outputs]: [usize; 2],
    value_head: ValueHead,
    input: &LossInput<'_>,
    c: &PpoConfig,
) -> LossOutput {
    let m = input.actions.len();
    let inv_m = 1.0 / m as f32;
    let eps = c.clip_policy as f32;
    let eps_v = c.clip_value as f32;
    let mut d_logits = vec![0.0f32; m * actions];
    let mut d_head = vec![0.0f32; m * outputs];
    let mut log_p = vec![0.0f32; actions];
    let mut p = vec![0.0f32; actions];
    let (mut policy, mut value, mut entropy, mut kl, mut clipped_count) =
        (0f64, 0f64, 0f64, 0f64, 0usize);
    // The entropy's per-sample terms wait for the mean: its clip decides whether they count.
    let mut entropy_grads = vec![0.0f32; m * actions];
    for i in 0..m {
        let row = &logits[i * actions..(i + 1) * actions];
        let max = row.iter().cloned().fold(f32::NEG_INFINITY, f32::max);
        let sum: f32 = row.iter().map(|l| (l - max).exp()).sum();
        let lse = max + sum.ln();
        for j in 0..actions {
            log_p[j] = row[j] - lse;
            p[j] = log_p[j].exp();
        }
        let a = input.actions[i];
        let log_ratio = log_p[a] - input.old_log_probs[i];
        let ratio = log_ratio.exp();
        let adv = input.advantages[i];
        let unclipped = ratio * adv;
        let bounded = ratio.clamp(1.0 - eps, 1.0 + eps);
        let clipped = bounded * adv;
        // d min(rA, clip(r)A) / d log pi(a): r A through whichever branch is smaller, and the
        // clipped branch passes a gradient only inside its bounds.
        let passes = unclipped <= clipped || (1.0 - eps..=1.0 + eps).contains(&ratio);
        let d_surrogate = if passes { adv * ratio } else { 0.0 };
        policy -= unclipped.min(clipped) as f64;
        let d_log_p = -d_surrogate * inv_m;
        let h: f32 = -p.iter().zip(&log_p).map(|(p, l)| p * l).sum::<f32>();
        entropy += h as f64;
        let d_row = &mut d_logits[i * actions..(i + 1) * actions];
        let e_row = &mut entropy_grads[i * actions..(i + 1) * actions];
        for j in 0..actions {
            let indicator = if j == a { 1.0 } else { 0.0 };
            d_row[j] += d_log_p * (indicator - p[j]);
            // d(-H)/d logit_j = p_j (log p_j + H).
            e_row[j] = p[j] * (log_p[j] + h);
        }
        kl += ((ratio - 1.0) - log_ratio) as f64;
        if (ratio - 1.0).abs() > eps {
            clipped_count += 1;
        }
        // The value and its gradient.
        let head_row = &head[i * outputs..(i + 1) * outputs];
        let v = match value_head {
            ValueHead::PerAction => head_row[a],
            ValueHead::Mean => head_row.iter().sum::<f32>() / outputs as f32,
        };
        let target = input.targets[i];
        let d_v = match value_head {
            ValueHead::PerAction => {
                value += ((v - target) * (v - target)) as f64;
                2.0 * (v - target) * inv_m
            }
            ValueHead::Mean => {
                let old = input.old_values[i];
                let moved = (v - old).clamp(-eps_v, eps_v);
                let v_clipped = old + moved;
                let (l1, l2) = ((v - target).powi(2), (v_clipped - target).powi(2));
                value += l1.max(l2) as f64;
                if l1 >= l2 {
                    2.0 * (v - target) * inv_m
                } else if (-eps_v..=eps_v).contains(&(v - old)) {
                    2.0 * (v_clipped - target) * inv_m
                } else {
                    0.0
                }
            }
        } * c.value_coef as f32;
        let d_head_row = &mut d_head[i * outputs..(i + 1) * outputs];
        match value_head {
            ValueHead::PerAction => d_head_row[a] += d_v,
            ValueHead::Mean => {
                for d in d_head_row {
                    *d += d_v / outputs as f32;
                }
            }
        }
    }
    let mean = |x: f64| x / m as f64;
    let (policy, value, entropy) = (mean(policy), mean(value), mean(entropy));
    let bonus = entropy.min(c.entropy_clip);
    if entropy < c.entropy_clip {
        let scale = c.entropy_coef as f32 * inv_m;
        for (d, e) in d_logits.iter_mut().zip(&entropy_grads) {
            *d += scale * e;
        }
    }
    LossOutput {
        loss: policy + c.value_coef * value - c.entropy_coef * bonus,
        stats: UpdateStats {
            policy_loss: policy,
            value_loss: value,
            entropy,
            approx_kl: mean(kl),
            clip_fraction: clipped_count as f64 / m as f64,
            ..UpdateStats::default()
        },
        d_logits,
        d_head,
    }
}
