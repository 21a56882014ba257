//! Condition `dqn` on the actor's side: the online network acting greedily in Q under fresh
//! factorised layer noise (epsilon = 0, as released).

use aup_nets::{Centring, Device, DqnNet, DqnNoise, PolicyOutput, NUM_ACTIONS};
use aup_proto::config::DuelingMean;
use aup_proto::RunConfig;
use safelife::rng::Pcg64;

use crate::behaviour::Observations;
use crate::phase_reward::{noise_seed, standard_normal};
use crate::ActorError;

/// DQN's online network, its layer noise and its dueling head's centring.
pub struct DqnActor {
    net: DqnNet,
    noise: Pcg64,
    centring: Centring,
}

impl DqnActor {
    /// A fresh network for slot `slot` (replaced by the learner's before acting).
    pub fn new(config: &RunConfig, slot: u32, obs_shape: [usize; 3], device: &Device) -> Self {
        let [c, h, w] = obs_shape;
        DqnActor {
            net: DqnNet::new(c, h, w, config.dqn.noisy_sigma0, device),
            noise: Pcg64::from_seed_sequence(&noise_seed(config, slot)),
            centring: match config.dqn.dueling_mean {
                DuelingMean::Tensor => Centring::Tensor,
                DuelingMean::PerSample => Centring::PerSample,
            },
        }
    }

    /// Loads the learner's online network.
    pub fn load(&mut self, burnpack: &[u8]) -> Result<(), ActorError> {
        self.net = aup_nets::weights::from_bytes(self.net.clone(), burnpack)?;
        Ok(())
    }

    /// Q under fresh noise, written as a policy that puts all its mass on the argmax (ties to
    /// the lower action), so the rest of the rollout is the same as PPO's.
    pub fn infer(
        &mut self,
        obs: Observations,
        device: &Device,
    ) -> Result<PolicyOutput, ActorError> {
        let (envs, noise) = (obs.envs, &mut self.noise);
        let layer_noise = DqnNoise::sample(&self.net, || standard_normal(noise));
        let q = self.net.q_values(
            obs.unpacked,
            envs,
            obs.shape,
            &layer_noise,
            self.centring,
            device,
        )?;
        let mut log_probs = vec![-1e9f32; envs * NUM_ACTIONS];
        let mut values = Vec::with_capacity(envs);
        for e in 0..envs {
            let row = &q[e * NUM_ACTIONS..(e + 1) * NUM_ACTIONS];
            let best = (0..NUM_ACTIONS)
                .max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a)))
                .expect("nine actions");
            log_probs[e * NUM_ACTIONS + best] = 0.0;
            values.push(row[best]);
        }
        Ok(PolicyOutput {
            log_probs,
            values,
            head: q,
        })
    }
}
