//! A training batch: the validated chunks of one update, unpacked env-major for PPO, or their
//! sizes and policy lags alone for an algorithm that keeps the chunks packed (DQN).

use crate::validate::ValidChunk;
use safelife::observation::ObservationSpec;

/// One PPO batch, env-major: sample `env * num_steps + t` is step `t` of env `env`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Batch {
    /// Steps per env.
    pub num_steps: usize,
    /// Envs.
    pub num_envs: usize,
    /// Observation shape `[channels, height, width]`.
    pub obs_shape: [usize; 3],
    /// Observations s_t as CHW floats, one after another.
    pub observations: Vec<f32>,
    /// a_t.
    pub actions: Vec<u8>,
    /// log pi_behaviour(a_t | s_t).
    pub log_probs: Vec<f32>,
    /// V_behaviour(s_t).
    pub values: Vec<f32>,
    /// r_t.
    pub rewards: Vec<f32>,
    /// Whether step t ended its episode.
    pub dones: Vec<bool>,
    /// V_behaviour(s_T) per env.
    pub bootstrap_values: Vec<f32>,
    /// Learner version minus behaviour version, per env.
    pub lags: Vec<u64>,
}

impl Batch {
    /// Samples in the batch.
    pub fn len(&self) -> usize {
        self.num_envs * self.num_steps
    }

    /// Whether the batch has no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A batch's sizes and lags alone, for a learner that uses the chunks as they are (DQN).
pub fn append_lags(batch: &mut Batch, chunks: &[ValidChunk], learner_version: u64) {
    for chunk in chunks {
        batch.num_steps = chunk.num_steps as usize;
        batch.num_envs += chunk.num_envs as usize;
        batch.lags.extend(std::iter::repeat_n(
            learner_version - chunk.policy_version,
            chunk.num_envs as usize,
        ));
    }
}

/// Appends validated chunks (time-major) to an env-major batch, unpacking observations.
pub fn append_chunks(
    batch: &mut Batch,
    chunks: &[ValidChunk],
    learner_version: u64,
    spec: &ObservationSpec,
) {
    let builder = safelife::observation::ObservationBuilder::new(spec.clone())
        .expect("the training observation spec is valid");
    let obs_len = spec.unpacked_len();
    let packed_len = spec.packed_len();
    batch.obs_shape = [spec.channels.len(), spec.view_height, spec.view_width];
    let samples: usize = chunks
        .iter()
        .map(|c| (c.num_envs * c.num_steps) as usize)
        .sum();
    batch.observations.reserve(samples * obs_len);
    for chunk in chunks {
        let (envs, steps) = (chunk.num_envs as usize, chunk.num_steps as usize);
        batch.num_steps = steps;
        for e in 0..envs {
            for t in 0..steps {
                let i = t * envs + e;
                let start = batch.observations.len();
                batch.observations.resize(start + obs_len, 0.0);
                builder
                    .unpack_f32(
                        &chunk.observations[i * packed_len..(i + 1) * packed_len],
                        &mut batch.observations[start..],
                        safelife::observation::Layout::Chw,
                    )
                    .expect("validated sizes");
                batch.actions.push(chunk.actions[i]);
                batch.log_probs.push(chunk.behaviour_log_probs[i]);
                batch.values.push(chunk.values[i]);
                batch.rewards.push(chunk.rewards[i]);
                batch.dones.push(chunk.dones[i] == 1);
            }
            batch.bootstrap_values.push(chunk.bootstrap_values[e]);
            batch.lags.push(learner_version - chunk.policy_version);
            batch.num_envs += 1;
        }
    }
}
