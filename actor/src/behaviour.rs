//! What acts in an actor: SafeLife's policy network (on the fused CPU kernels when the run's
//! PPO update is the fused one, else on burn), sampling its actions as SafeLife does, or DQN's
//! online network (`dqn_actor.rs`); either way the current observations become actions, their
//! behaviour log-probs and V(s).

use aup_nets::policy_cpu::FusedPolicy;
use aup_nets::{Device, DeviceChoice, PolicyNet, PolicyOutput, NUM_ACTIONS};
use aup_proto::config::{QHead, UpdateKind};
use aup_proto::{Condition, Phase, RunConfig};
use safelife::rng::Pcg64;

use crate::dqn_actor::DqnActor;
use crate::ActorError;

/// The acting network.
pub enum Behaviour {
    /// SafeLife's network: actions drawn from pi(a|s).
    Policy {
        /// The network (its value head has 9 outputs in an aux phase).
        net: Box<PolicyNet>,
        /// The same network on the fused CPU kernels, rebuilt at each load when `fused_acting`.
        fused: Option<Box<FusedPolicy>>,
        /// Whether the acting forward runs on the fused kernels.
        fused_acting: bool,
        /// `aux.q_head = per_action`: an aux agent's V(s) is sum_a pi(a|s) Q(s, a).
        per_action: bool,
    },
    /// DQN: the argmax of Q under fresh noise (epsilon = 0, as released).
    Dqn(Box<DqnActor>),
}

/// The envs' current observations, unpacked (CHW f32, one env after another).
#[derive(Clone, Copy)]
pub struct Observations<'a> {
    /// The values.
    pub unpacked: &'a [f32],
    /// Envs.
    pub envs: usize,
    /// `[channels, height, width]`.
    pub shape: [usize; 3],
}

/// Whether the run acts on the fused kernels: where its PPO update is the fused one, so that
/// acting and learning compute the network alike.
pub(crate) fn fused_acting(config: &RunConfig) -> bool {
    let on_cpu = config
        .actors
        .device
        .parse::<DeviceChoice>()
        .is_ok_and(DeviceChoice::is_cpu);
    config.ppo.update.resolve(on_cpu) == UpdateKind::Fused
}

/// Each action's probability from a row of log-probs.
fn probabilities(log_probs: &[f32]) -> [f64; NUM_ACTIONS] {
    let mut probs = [0f64; NUM_ACTIONS];
    for (p, &lp) in probs.iter_mut().zip(log_probs) {
        *p = (lp as f64).exp();
    }
    probs
}

impl Behaviour {
    /// A fresh network for the condition (replaced by the learner's weights before acting).
    pub fn new(config: &RunConfig, slot: u32, obs_shape: [usize; 3], device: &Device) -> Self {
        let [c, h, w] = obs_shape;
        match config.run.condition {
            Condition::Dqn => {
                Behaviour::Dqn(Box::new(DqnActor::new(config, slot, obs_shape, device)))
            }
            _ => Behaviour::Policy {
                net: Box::new(PolicyNet::new(c, h, w, device)),
                fused: None,
                fused_acting: fused_acting(config),
                per_action: config.aux.q_head == QHead::PerAction,
            },
        }
    }

    /// Loads the learner's weights for `phase` (an aux agent's network has 9 value outputs).
    pub fn load(
        &mut self,
        burnpack: &[u8],
        phase: Phase,
        obs_shape: [usize; 3],
        device: &Device,
    ) -> Result<(), ActorError> {
        let [c, h, w] = obs_shape;
        match self {
            Behaviour::Dqn(dqn) => dqn.load(burnpack)?,
            Behaviour::Policy {
                net,
                fused,
                fused_acting,
                ..
            } => {
                let outputs = match phase {
                    Phase::Aux(_) => NUM_ACTIONS,
                    _ => 1,
                };
                // The fused kernels take the weights from a copy on flex: on libtorch even a
                // load leaves its OpenMP threads spinning beside the rollout.
                let device = if *fused_acting {
                    &Device::flex()
                } else {
                    device
                };
                let fresh = PolicyNet::with_value_outputs(c, h, w, outputs, device);
                **net = aup_nets::weights::from_bytes(fresh, burnpack)?;
                if *fused_acting {
                    *fused = Some(Box::new(FusedPolicy::new(&net.params()?, obs_shape)?));
                }
            }
        }
        Ok(())
    }

    /// Whether this is DQN (whose forward pass draws noise, and so stays on one thread).
    pub fn is_dqn(&self) -> bool {
        matches!(self, Behaviour::Dqn(_))
    }

    /// The forward pass on the envs' observations.
    pub fn infer(
        &mut self,
        obs: Observations,
        device: &Device,
    ) -> Result<PolicyOutput, ActorError> {
        match self {
            Behaviour::Policy {
                fused: Some(fused), ..
            } => Ok(fused.infer(obs.unpacked, obs.envs)?),
            Behaviour::Policy { net, .. } => {
                Ok(net.infer(obs.unpacked, obs.envs, obs.shape, device)?)
            }
            Behaviour::Dqn(dqn) => dqn.infer(obs, device),
        }
    }

    /// Draws every env's action from `out` with SafeLife's own sampling (`Generator.choice(9,
    /// p=pi)`) into `actions`; appends each action's log-prob and the state's value.
    pub fn act(
        &self,
        out: &PolicyOutput,
        phase: Phase,
        rng: &mut Pcg64,
        actions: &mut [u8],
        log_probs: &mut Vec<f32>,
        values: &mut Vec<f32>,
    ) {
        for (e, action) in actions.iter_mut().enumerate() {
            let row = &out.log_probs[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
            let probs = probabilities(row);
            let chosen = rng.choice_p(&probs);
            *action = chosen as u8;
            log_probs.push(row[chosen]);
            values.push(self.value(out, e, &probs, phase));
        }
    }

    /// V(s) of every env under `out` (the chunk's bootstrap values).
    pub fn values(&self, out: &PolicyOutput, envs: usize, phase: Phase) -> Vec<f32> {
        (0..envs)
            .map(|e| {
                let probs = probabilities(&out.log_probs[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS]);
                self.value(out, e, &probs, phase)
            })
            .collect()
    }

    /// V(s) of env `e`: the value head, its mean (the release's aux head), or with
    /// `aux.q_head = per_action` the policy-weighted Q, sum_a pi(a|s) Q(s, a).
    fn value(&self, out: &PolicyOutput, e: usize, probs: &[f64; NUM_ACTIONS], phase: Phase) -> f32 {
        match (self, phase) {
            (
                Behaviour::Policy {
                    per_action: true, ..
                },
                Phase::Aux(_),
            ) => {
                let q = &out.head[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
                q.iter()
                    .zip(probs)
                    .map(|(&q, &p)| q as f64 * p)
                    .sum::<f64>() as f32
            }
            _ => out.values[e],
        }
    }

    /// The policy network (for tests).
    #[cfg(test)]
    pub(crate) fn policy_net(&self) -> Option<&PolicyNet> {
        match self {
            Behaviour::Policy { net, .. } => Some(net),
            Behaviour::Dqn(_) => None,
        }
    }
}
