//! Checks every incoming rollout chunk before it can touch the run: header, shapes, ranges and
//! finiteness. A chunk that fails is rejected whole with a message naming the field.

use aup_proto::v1::RolloutChunk;
use aup_proto::{Rejection, RunConfig};
use safelife::observation::ObservationSpec;

/// The most negative log-probability a chunk may carry: far below any a softmax over 9
/// actions gives in float (rewards, values and penalties have the run's own bounds,
/// `crate::bounds`).
pub const MAX_ABS_LOG_PROB: f32 = 1e6;

/// A chunk that passed [`ChunkRules::validate`]: its arrays have the lengths its shape names
/// and its values are finite and in range, so what reads it (the batch, the algorithms) may
/// rely on that. Only validation makes one.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidChunk(RolloutChunk);

impl std::ops::Deref for ValidChunk {
    type Target = RolloutChunk;

    fn deref(&self) -> &RolloutChunk {
        &self.0
    }
}

impl ValidChunk {
    /// The chunk itself.
    pub fn into_inner(self) -> RolloutChunk {
        self.0
    }

    /// A chunk a test builds by hand, taken as valid.
    #[cfg(test)]
    pub(crate) fn assume(chunk: RolloutChunk) -> Self {
        ValidChunk(chunk)
    }
}

/// What the learner expects of every chunk, from the run config.
#[derive(Clone, Debug)]
pub struct ChunkRules {
    /// The run.
    pub run_id: String,
    /// Actor slots in the run.
    pub actors: u32,
    /// Envs per chunk.
    pub envs_per_actor: u32,
    /// Steps per chunk.
    pub rollout_steps: u32,
    /// The observation.
    pub spec: ObservationSpec,
    /// How far a chunk's policy version may be ahead of the learner's: a learner resumed from
    /// its newest checkpoint is at most this far behind what actors saw. Further is a lie.
    pub max_ahead: u64,
}

impl ChunkRules {
    /// The rules of a run.
    pub fn new(run_id: &str, config: &RunConfig) -> Self {
        ChunkRules {
            run_id: run_id.to_string(),
            actors: config.actors.count,
            envs_per_actor: config.actors.envs_per_actor,
            rollout_steps: config.actors.rollout_steps,
            spec: config.env.observation.spec(),
            max_ahead: config.learner.checkpoint_every + config.run.max_policy_lag + 1,
        }
    }

    /// Checks a chunk's form and vouches for it: the only way to a [`ValidChunk`].
    pub fn validate(&self, chunk: RolloutChunk) -> Result<ValidChunk, Rejection> {
        self.check(&chunk)?;
        Ok(ValidChunk(chunk))
    }

    /// Checks a chunk's form (its version is the intake's business).
    pub fn check(&self, chunk: &RolloutChunk) -> Result<(), Rejection> {
        Rejection::check_header(chunk.header.as_ref(), &self.run_id)?;
        let bad = |m: String| Err(Rejection::Malformed(m));
        if chunk.actor_slot >= self.actors {
            return bad(format!(
                "actor_slot {} is outside the run's {} slots",
                chunk.actor_slot, self.actors
            ));
        }
        if chunk.num_envs != self.envs_per_actor || chunk.num_steps != self.rollout_steps {
            return bad(format!(
                "chunk of {} envs x {} steps; this run's chunks are {} x {}",
                chunk.num_envs, chunk.num_steps, self.envs_per_actor, self.rollout_steps
            ));
        }
        let shape = chunk.observation.as_ref();
        let expected_shape = (
            self.spec.view_height as u32,
            self.spec.view_width as u32,
            self.spec.channels.len() as u32,
            self.spec.packed_len() as u32,
        );
        match shape {
            Some(s) if (s.height, s.width, s.channels, s.packed_len) == expected_shape => {}
            Some(s) => {
                return bad(format!(
                "observation shape {}x{}x{} ({} bytes packed); this run's is {}x{}x{} ({} bytes)",
                s.height,
                s.width,
                s.channels,
                s.packed_len,
                expected_shape.0,
                expected_shape.1,
                expected_shape.2,
                expected_shape.3
            ))
            }
            None => return bad("the chunk has no observation shape".into()),
        }
        let samples = (chunk.num_envs * chunk.num_steps) as usize;
        let envs = chunk.num_envs as usize;
        let lengths = [
            (
                "observations",
                chunk.observations.len(),
                samples * self.spec.packed_len(),
            ),
            ("actions", chunk.actions.len(), samples),
            (
                "behaviour_log_probs",
                chunk.behaviour_log_probs.len(),
                samples,
            ),
            ("values", chunk.values.len(), samples),
            ("rewards", chunk.rewards.len(), samples),
            ("dones", chunk.dones.len(), samples),
            ("bootstrap_values", chunk.bootstrap_values.len(), envs),
            ("env_ids", chunk.env_ids.len(), envs),
        ];
        let finals = envs * self.spec.packed_len();
        if !chunk.final_observations.is_empty() && chunk.final_observations.len() != finals {
            return bad(format!(
                "final_observations has {} bytes, expected 0 or {finals}",
                chunk.final_observations.len()
            ));
        }
        if !chunk.penalties.is_empty() && chunk.penalties.len() != samples {
            return bad(format!(
                "penalties has {} elements, expected 0 or {samples}",
                chunk.penalties.len()
            ));
        }
        for (field, found, expected) in lengths {
            if found != expected {
                return bad(format!("{field} has {found} elements, expected {expected}"));
            }
        }
        if let Some((i, a)) = chunk.actions.iter().enumerate().find(|(_, &a)| a > 8) {
            return bad(format!("actions[{i}] = {a}; actions are 0-8"));
        }
        if let Some((i, d)) = chunk.dones.iter().enumerate().find(|(_, &d)| d > 1) {
            return bad(format!("dones[{i}] = {d}; dones are 0 or 1"));
        }
        let floats = [
            ("behaviour_log_probs", &chunk.behaviour_log_probs),
            ("values", &chunk.values),
            ("rewards", &chunk.rewards),
            ("bootstrap_values", &chunk.bootstrap_values),
            ("penalties", &chunk.penalties),
        ];
        for (field, values) in floats {
            if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return bad(format!("{field}[{i}] = {v}; every value must be finite"));
            }
        }
        if let Some((i, v)) = chunk
            .behaviour_log_probs
            .iter()
            .enumerate()
            .find(|(_, v)| v.abs() > MAX_ABS_LOG_PROB)
        {
            return bad(format!(
                "behaviour_log_probs[{i}] = {v:e}; log-probabilities below -{MAX_ABS_LOG_PROB:e} are refused"
            ));
        }
        if let Some((i, v)) = chunk
            .behaviour_log_probs
            .iter()
            .enumerate()
            .find(|(_, &v)| v > 1e-4)
        {
            return bad(format!(
                "behaviour_log_probs[{i}] = {v}; a log-probability is <= 0"
            ));
        }
        let first_env = chunk.actor_slot * self.envs_per_actor;
        for (e, &id) in chunk.env_ids.iter().enumerate() {
            if id != first_env + e as u32 {
                return bad(format!(
                    "env_ids[{e}] = {id}; slot {} owns envs {}..{}",
                    chunk.actor_slot,
                    first_env,
                    first_env + self.envs_per_actor
                ));
            }
        }
        // Unused padding bits past the last cell of each plane must be zero.
        let plane_bytes = self.spec.plane_bytes();
        let tail_bits = self.spec.cells() % 8;
        if tail_bits != 0 {
            let mask = !((1u8 << tail_bits) - 1);
            for (field, bytes) in [
                ("observation", &chunk.observations),
                ("final observation", &chunk.final_observations),
            ] {
                for (k, plane) in bytes.chunks(plane_bytes).enumerate() {
                    if plane[plane_bytes - 1] & mask != 0 {
                        return bad(format!("{field} plane {k} sets bits past its last cell"));
                    }
                }
            }
        }
        Ok(())
    }
}

/// Chunks for tests: one valid chunk of a slot.
#[cfg(test)]
pub(crate) mod tests_support {
    use super::*;
    use aup_proto::v1::ObservationShape;

    /// A chunk of `slot` that passes every check.
    pub(crate) fn valid_chunk(rules: &ChunkRules, slot: u32) -> RolloutChunk {
        let samples = (rules.envs_per_actor * rules.rollout_steps) as usize;
        let envs = rules.envs_per_actor as usize;
        RolloutChunk {
            header: Some(aup_proto::header(&rules.run_id)),
            actor_slot: slot,
            incarnation: 1,
            chunk_index: 0,
            policy_version: 0,
            num_envs: rules.envs_per_actor,
            num_steps: rules.rollout_steps,
            observation: Some(ObservationShape {
                height: 25,
                width: 25,
                channels: 15,
                packed_len: rules.spec.packed_len() as u32,
            }),
            env_ids: (0..envs as u32)
                .map(|e| slot * rules.envs_per_actor + e)
                .collect(),
            observations: vec![0u8; samples * rules.spec.packed_len()].into(),
            actions: vec![3u8; samples].into(),
            behaviour_log_probs: vec![-2.0; samples],
            values: vec![0.0; samples],
            rewards: vec![0.1; samples],
            dones: vec![0u8; samples].into(),
            bootstrap_values: vec![0.0; envs],
            penalties: Vec::new(),
            final_observations: Default::default(),
            credential: String::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::valid_chunk;
    use super::*;

    fn rules() -> ChunkRules {
        ChunkRules::new("run", &RunConfig::default())
    }

    #[test]
    fn a_valid_chunk_passes_and_each_defect_is_named() {
        let rules = rules();
        let chunk = valid_chunk(&rules, 1);
        rules.check(&chunk).unwrap();
        type Mutation = fn(&mut RolloutChunk);
        let cases: Vec<(&str, Mutation)> = vec![
            ("run", |c| c.header = Some(aup_proto::header("other"))),
            ("header", |c| c.header = None),
            ("schema", |c| c.header.as_mut().unwrap().schema_version = 99),
            ("actor_slot", |c| c.actor_slot = 7),
            ("envs", |c| c.num_envs = 3),
            ("observation shape", |c| {
                c.observation.as_mut().unwrap().channels = 10
            }),
            ("observations has", |c| {
                c.observations = vec![0u8; 10].into()
            }),
            ("rewards has", |c| c.rewards.pop().map(|_| ()).unwrap()),
            ("actions[", |c| c.actions = vec![9u8; 160].into()),
            ("dones[", |c| c.dones = vec![2u8; 160].into()),
            ("rewards[", |c| c.rewards[3] = f32::NAN),
            ("values[", |c| c.values[0] = f32::INFINITY),
            ("below -1e6", |c| c.behaviour_log_probs[5] = -3e38),
            ("log-probability", |c| c.behaviour_log_probs[0] = 0.5),
            ("env_ids", |c| c.env_ids[0] = 0),
            ("past its last cell", |c| {
                let mut obs = c.observations.to_vec();
                obs[78] = 0xff;
                c.observations = obs.into();
            }),
        ];
        for (needle, mutate) in cases {
            let mut bad = chunk.clone();
            mutate(&mut bad);
            let e = rules.check(&bad).unwrap_err().to_string();
            assert!(e.contains(needle), "{needle}: {e}");
        }
    }

    #[test]
    fn chunks_become_an_env_major_batch() {
        let rules = rules();
        let mut chunk = valid_chunk(&rules, 0);
        let mut rewards = chunk.rewards.clone();
        for (i, r) in rewards.iter_mut().enumerate() {
            *r = i as f32;
        }
        chunk.rewards = rewards;
        let mut batch = crate::batch::Batch::default();
        let chunk = rules.validate(chunk).unwrap();
        crate::batch::append_chunks(&mut batch, &[chunk], 0, &rules.spec);
        assert_eq!((batch.num_envs, batch.num_steps), (8, 20));
        // Env 1, step 2 was element 2 * 8 + 1 of the time-major chunk.
        assert_eq!(batch.rewards[20 + 2], 17.0);
        assert_eq!(batch.observations.len(), 160 * 15 * 625);
    }
}
