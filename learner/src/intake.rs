//! Where rollout chunks wait for the next update: the policy-lag rules of the sync and async
//! modes, the counters, the ledger of episode ends, and the hand-off to the training thread.

use std::sync::{Condvar, Mutex};
use std::time::Duration;

use aup_proto::v1::RolloutChunk;
use aup_proto::{Rejection, SyncMode};

use crate::bounds::StepBounds;
use crate::done_ledger::DoneLedger;
use crate::validate::{ChunkRules, ValidChunk};

/// Counts of what came in (cumulative over the run, checkpointed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntakeCounters {
    /// Samples accepted into batches.
    pub accepted_steps: u64,
    /// Samples dropped because their policy was too old.
    pub stale_steps: u64,
    /// Chunks refused as invalid.
    pub rejected_chunks: u64,
    /// Chunks refused as repeats (sync mode: a slot delivered twice for one version).
    pub duplicate_chunks: u64,
}

/// What happened to a submitted chunk that was valid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Admission {
    /// In the next batch.
    Accepted,
    /// Sync mode: this slot's chunk for this version is already in the batch.
    AlreadyDelivered,
    /// Not used; the reason says why.
    Dropped(String),
    /// The run is over.
    Finished,
}

struct Pending {
    version: u64,
    chunks: Vec<ValidChunk>,
    slots_delivered: Vec<bool>,
    steps: u64,
    counters: IntakeCounters,
    finished: bool,
    /// Each phase's bounds from the policy version its weights start at, oldest first (the
    /// last two: async mode may still take a chunk of the phase before); none until the
    /// trainer sets them.
    bounds: Vec<(u64, StepBounds)>,
}

/// The queue between the learner service and the training thread.
pub struct Intake {
    rules: ChunkRules,
    mode: SyncMode,
    max_policy_lag: u64,
    batch_steps: u64,
    pending: Mutex<Pending>,
    ready: Condvar,
    ledger: DoneLedger,
}

impl Intake {
    /// An empty intake at `version`.
    pub fn new(
        rules: ChunkRules,
        mode: SyncMode,
        max_policy_lag: u64,
        batch_steps: u64,
        version: u64,
        counters: IntakeCounters,
    ) -> Self {
        let slots = rules.actors as usize;
        Intake {
            rules,
            mode,
            max_policy_lag,
            batch_steps,
            pending: Mutex::new(Pending {
                version,
                chunks: Vec::new(),
                slots_delivered: vec![false; slots],
                steps: 0,
                counters,
                finished: false,
                bounds: Vec::new(),
            }),
            ready: Condvar::new(),
            ledger: DoneLedger::new(),
        }
    }

    /// The episode ends and exploration frames received and not yet reported.
    pub fn ledger(&self) -> &DoneLedger {
        &self.ledger
    }

    /// The run's chunk rules.
    pub fn rules(&self) -> &ChunkRules {
        &self.rules
    }

    /// Holds the chunks of policy version `from` on to `bounds` (set on every phase change,
    /// before the phase's first weights go out).
    pub fn set_bounds(&self, from: u64, bounds: StepBounds) {
        let mut p = self.pending.lock().expect("intake lock");
        p.bounds.retain(|(v, _)| *v < from);
        p.bounds.push((from, bounds));
        let excess = p.bounds.len().saturating_sub(2);
        p.bounds.drain(..excess);
    }

    /// Validates and admits one chunk. Invalid chunks are counted and returned as errors; they
    /// never reach a batch.
    pub fn submit(&self, chunk: RolloutChunk) -> Result<(Admission, u64), Rejection> {
        let mut p = self.pending.lock().expect("intake lock");
        let version = p.version;
        let chunk = match self.rules.validate(chunk) {
            Ok(chunk) => chunk,
            Err(rejection) => {
                p.counters.rejected_chunks += 1;
                return Err(rejection);
            }
        };
        // Held to the bounds of the phase its version belongs to, whether it is current or
        // not: out of them it is refused, never taken into a batch in its slot's place.
        let bounds = p
            .bounds
            .iter()
            .rev()
            .find(|(from, _)| *from <= chunk.policy_version);
        if let Some(Err(rejection)) = bounds.map(|(_, b)| b.check(&chunk)) {
            p.counters.rejected_chunks += 1;
            return Err(rejection);
        }
        // Past its checks the chunk's steps were played, whatever becomes of it below.
        self.ledger.count_chunk(&chunk);
        if p.finished {
            return Ok((Admission::Finished, version));
        }
        let steps = (chunk.num_envs * chunk.num_steps) as u64;
        if chunk.policy_version > version.saturating_add(self.rules.max_ahead) {
            p.counters.rejected_chunks += 1;
            return Err(Rejection::Malformed(format!(
                "policy version {} is more than {} ahead of the learner's {version}: no actor can have seen it",
                chunk.policy_version, self.rules.max_ahead
            )));
        }
        if chunk.policy_version > version {
            // An actor ahead of the learner: the learner restarted from an older checkpoint.
            p.counters.stale_steps += steps;
            let why = format!(
                "ahead: policy version {} is newer than the learner's {version}; fetch the current weights",
                chunk.policy_version
            );
            return Ok((Admission::Dropped(why), version));
        }
        let lag = version - chunk.policy_version;
        let allowed = match self.mode {
            SyncMode::Sync => 0,
            SyncMode::Async => self.max_policy_lag,
        };
        if lag > allowed {
            p.counters.stale_steps += steps;
            let why = format!(
                "stale: policy version {} is {lag} behind the learner's {version} (allowed {allowed})",
                chunk.policy_version
            );
            return Ok((Admission::Dropped(why), version));
        }
        if self.mode == SyncMode::Sync {
            let slot = chunk.actor_slot as usize;
            if p.slots_delivered[slot] {
                // A retry of a chunk that arrived: idempotent, the batch keeps the first.
                p.counters.duplicate_chunks += 1;
                return Ok((Admission::AlreadyDelivered, version));
            }
            p.slots_delivered[slot] = true;
        }
        p.counters.accepted_steps += steps;
        p.steps += steps;
        p.chunks.push(chunk);
        if self.complete(&p) {
            self.ready.notify_all();
        }
        Ok((Admission::Accepted, version))
    }

    fn complete(&self, p: &Pending) -> bool {
        match self.mode {
            SyncMode::Sync => p.slots_delivered.iter().all(|&d| d),
            SyncMode::Async => p.steps >= self.batch_steps,
        }
    }

    /// Waits up to `timeout` for a full batch and takes it, in slot order (sync mode's order is
    /// fixed, so a seed gives one result).
    pub fn take_batch(&self, timeout: Duration) -> Option<(Vec<ValidChunk>, u64)> {
        let p = self.pending.lock().expect("intake lock");
        let (mut p, _) = self
            .ready
            .wait_timeout_while(p, timeout, |p| !self.complete(p) && !p.finished)
            .expect("intake lock");
        if p.finished || !self.complete(&p) {
            return None;
        }
        let version = p.version;
        let mut taken = Vec::new();
        let mut steps = 0u64;
        let chunks = std::mem::take(&mut p.chunks);
        let mut rest = Vec::new();
        for chunk in chunks {
            if steps < self.batch_steps {
                steps += (chunk.num_envs * chunk.num_steps) as u64;
                taken.push(chunk);
            } else {
                rest.push(chunk);
            }
        }
        p.chunks = rest;
        p.steps -= steps;
        // The slots stay marked until `advance`: a chunk of this version that arrives while
        // the batch trains (a replaced actor's) is a repeat, not the start of the next batch.
        taken.sort_by_key(|c| (c.actor_slot, c.incarnation, c.chunk_index));
        Some((taken, version))
    }

    /// Moves to the next version after an update; chunks now too old are dropped and counted.
    pub fn advance(&self, version: u64) {
        let mut p = self.pending.lock().expect("intake lock");
        p.version = version;
        p.slots_delivered.iter_mut().for_each(|d| *d = false);
        let allowed = match self.mode {
            SyncMode::Sync => 0,
            SyncMode::Async => self.max_policy_lag,
        };
        let chunks = std::mem::take(&mut p.chunks);
        let mut kept = Vec::new();
        for chunk in chunks {
            let steps = (chunk.num_envs * chunk.num_steps) as u64;
            if version - chunk.policy_version > allowed {
                p.counters.stale_steps += steps;
                p.counters.accepted_steps -= steps;
                p.steps -= steps;
            } else {
                kept.push(chunk);
            }
        }
        p.chunks = kept;
    }

    /// Whether a full batch is already waiting for the learner (async mode's back-pressure).
    pub fn full(&self) -> bool {
        let p = self.pending.lock().expect("intake lock");
        self.mode == SyncMode::Async && p.steps >= self.batch_steps
    }

    /// Marks the run finished: later chunks are answered with `finished`.
    pub fn finish(&self) {
        let mut p = self.pending.lock().expect("intake lock");
        p.finished = true;
        self.ready.notify_all();
    }

    /// The counters so far.
    pub fn counters(&self) -> IntakeCounters {
        self.pending.lock().expect("intake lock").counters
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate::tests_support::valid_chunk;
    use aup_proto::RunConfig;

    fn intake(mode: SyncMode) -> Intake {
        let rules = ChunkRules::new("run", &RunConfig::default());
        Intake::new(rules, mode, 1, 320, 0, IntakeCounters::default())
    }

    #[test]
    fn sync_mode_takes_one_chunk_per_slot_of_the_current_version() {
        let intake = intake(SyncMode::Sync);
        let rules = intake.rules().clone();
        assert_eq!(
            intake.submit(valid_chunk(&rules, 1)).unwrap().0,
            Admission::Accepted
        );
        assert_eq!(
            intake.submit(valid_chunk(&rules, 1)).unwrap().0,
            Admission::AlreadyDelivered
        );
        assert!(intake.take_batch(Duration::from_millis(1)).is_none());
        intake.submit(valid_chunk(&rules, 0)).unwrap();
        let (chunks, version) = intake.take_batch(Duration::from_millis(1)).unwrap();
        assert_eq!(version, 0);
        assert_eq!(
            chunks.iter().map(|c| c.actor_slot).collect::<Vec<_>>(),
            [0, 1]
        );
        intake.advance(1);
        let (admission, _) = intake.submit(valid_chunk(&rules, 0)).unwrap();
        assert!(matches!(admission, Admission::Dropped(w) if w.contains("stale")));
        let mut ahead = valid_chunk(&rules, 0);
        ahead.policy_version = 5;
        let (admission, _) = intake.submit(ahead).unwrap();
        assert!(matches!(admission, Admission::Dropped(w) if w.contains("ahead")));
        let mut far = valid_chunk(&rules, 0);
        far.policy_version = 1_000_000;
        let e = intake.submit(far).unwrap_err().to_string();
        assert!(e.contains("ahead of the learner"), "{e}");
        let counters = intake.counters();
        assert_eq!(counters.accepted_steps, 320);
        assert_eq!(counters.stale_steps, 320);
        assert_eq!(counters.rejected_chunks, 1);
        assert_eq!(counters.duplicate_chunks, 1);
    }

    #[test]
    fn a_chunk_of_the_version_in_training_is_a_repeat_not_half_the_next_batch() {
        let intake = intake(SyncMode::Sync);
        let rules = intake.rules().clone();
        intake.submit(valid_chunk(&rules, 0)).unwrap();
        intake.submit(valid_chunk(&rules, 1)).unwrap();
        intake.take_batch(Duration::from_millis(1)).unwrap();
        // While version 0 trains, a replacement of slot 1 sends its version-0 chunk.
        let (admission, _) = intake.submit(valid_chunk(&rules, 1)).unwrap();
        assert_eq!(admission, Admission::AlreadyDelivered);
        intake.advance(1);
        let mut next = valid_chunk(&rules, 0);
        next.policy_version = 1;
        intake.submit(next).unwrap();
        assert!(
            intake.take_batch(Duration::from_millis(1)).is_none(),
            "slot 1 has not delivered version 1"
        );
        let mut next = valid_chunk(&rules, 1);
        next.policy_version = 1;
        intake.submit(next).unwrap();
        let (chunks, version) = intake.take_batch(Duration::from_millis(1)).unwrap();
        assert_eq!((chunks.len(), version), (2, 1));
        assert_eq!(intake.counters().duplicate_chunks, 1);
    }

    #[test]
    fn async_mode_bounds_the_lag_and_invalid_chunks_are_counted() {
        let intake = intake(SyncMode::Async);
        let rules = intake.rules().clone();
        for _ in 0..3 {
            assert_eq!(
                intake.submit(valid_chunk(&rules, 0)).unwrap().0,
                Admission::Accepted
            );
        }
        let (chunks, _) = intake.take_batch(Duration::from_millis(1)).unwrap();
        assert_eq!(chunks.len(), 2);
        // The third chunk (version 0) is still fine at version 1 and too old at version 2.
        intake.advance(1);
        intake.advance(2);
        assert_eq!(intake.counters().stale_steps, 160);
        let mut bad = valid_chunk(&rules, 0);
        bad.rewards[0] = f32::NAN;
        assert!(intake.submit(bad).is_err());
        assert_eq!(intake.counters().rejected_chunks, 1);
        intake.finish();
        assert_eq!(
            intake.submit(valid_chunk(&rules, 0)).unwrap().0,
            Admission::Finished
        );
    }
}
