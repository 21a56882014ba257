//! What the learner tells the coordinator about the steps it received: the episode ends
//! (`done` flags) per env in the rollout chunks that passed its checks, and the exploration
//! frames per actor, so that the coordinator logs only episodes whose steps reached a learner.

use std::collections::BTreeMap;
use std::sync::Mutex;

use aup_proto::v1::{FrameChunk, RolloutChunk, StepCredit};

/// Counts not yet reported, and the newest chunk counted per actor incarnation (a retried chunk
/// is counted once).
#[derive(Default)]
struct Counts {
    /// (slot, incarnation, env_id) -> episode ends.
    dones: BTreeMap<(u32, u64, u32), u64>,
    /// (slot, incarnation) -> exploration frames.
    frames: BTreeMap<(u32, u64), u64>,
    /// (slot, incarnation) -> the next rollout chunk index to count.
    next_chunk: BTreeMap<(u32, u64), u64>,
    /// (slot, incarnation) -> the next frame chunk index to count.
    next_frame_chunk: BTreeMap<(u32, u64), u64>,
}

/// The episode ends and frames received since the last report that reached the coordinator.
#[derive(Default)]
pub struct DoneLedger {
    counts: Mutex<Counts>,
}

impl DoneLedger {
    /// A ledger with nothing counted.
    pub fn new() -> Self {
        Self::default()
    }

    /// Counts the episode ends of a chunk that passed the learner's checks (whether it trains,
    /// went stale or arrived after the run's end: its steps were played either way). A chunk
    /// whose index its actor already sent is a retry and counts nothing.
    pub fn count_chunk(&self, chunk: &RolloutChunk) {
        let key = (chunk.actor_slot, chunk.incarnation);
        let mut c = self.counts.lock().expect("ledger lock");
        if !first_time(&mut c.next_chunk, key, chunk.chunk_index) {
            return;
        }
        let envs = chunk.env_ids.len();
        for (i, &done) in chunk.dones.iter().enumerate() {
            if done == 1 {
                let env_id = chunk.env_ids[i % envs];
                *c.dones.entry((key.0, key.1, env_id)).or_insert(0) += 1;
            }
        }
    }

    /// Counts the frames of an exploration chunk that passed the learner's checks, once per
    /// chunk index.
    pub fn count_frames(&self, chunk: &FrameChunk) {
        let key = (chunk.actor_slot, chunk.incarnation);
        let mut c = self.counts.lock().expect("ledger lock");
        if !first_time(&mut c.next_frame_chunk, key, chunk.chunk_index) {
            return;
        }
        *c.frames.entry(key).or_insert(0) += chunk.count as u64;
    }

    /// Takes what was counted since the last take, for an update report.
    pub fn take(&self) -> Vec<StepCredit> {
        let mut c = self.counts.lock().expect("ledger lock");
        let dones = std::mem::take(&mut c.dones);
        let frames = std::mem::take(&mut c.frames);
        let mut out: Vec<StepCredit> = dones
            .into_iter()
            .map(|((actor_slot, incarnation, env_id), dones)| StepCredit {
                actor_slot,
                incarnation,
                env_id,
                dones,
                frames: 0,
            })
            .collect();
        out.extend(
            frames
                .into_iter()
                .map(|((actor_slot, incarnation), frames)| StepCredit {
                    actor_slot,
                    incarnation,
                    env_id: 0,
                    dones: 0,
                    frames,
                }),
        );
        out
    }

    /// Puts back what a report that did not reach the coordinator carried.
    pub fn restore(&self, credits: Vec<StepCredit>) {
        let mut c = self.counts.lock().expect("ledger lock");
        for credit in credits {
            let key = (credit.actor_slot, credit.incarnation);
            if credit.dones > 0 {
                *c.dones.entry((key.0, key.1, credit.env_id)).or_insert(0) += credit.dones;
            }
            if credit.frames > 0 {
                *c.frames.entry(key).or_insert(0) += credit.frames;
            }
        }
    }
}

/// Whether chunk `index` of `key` is new: an actor sends its chunks in order, so an index below
/// the next expected one is a retry.
fn first_time(next: &mut BTreeMap<(u32, u64), u64>, key: (u32, u64), index: u64) -> bool {
    let expected = next.entry(key).or_insert(0);
    if index < *expected {
        return false;
    }
    *expected = index + 1;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunk(index: u64, dones: Vec<u8>) -> RolloutChunk {
        RolloutChunk {
            actor_slot: 1,
            incarnation: 3,
            chunk_index: index,
            num_envs: 2,
            num_steps: dones.len() as u32 / 2,
            env_ids: vec![2, 3],
            dones: dones.into(),
            ..RolloutChunk::default()
        }
    }

    fn dones_of(credits: &[StepCredit], env_id: u32) -> u64 {
        credits
            .iter()
            .filter(|c| c.env_id == env_id && c.frames == 0)
            .map(|c| c.dones)
            .sum()
    }

    #[test]
    fn dones_are_counted_per_env_once_per_chunk_index() {
        let ledger = DoneLedger::new();
        // Steps are step-major: index t * envs + e.
        ledger.count_chunk(&chunk(0, vec![0, 1, 1, 0, 0, 1]));
        ledger.count_chunk(&chunk(0, vec![0, 1, 1, 0, 0, 1])); // a retry
        ledger.count_chunk(&chunk(1, vec![1, 0, 0, 0, 0, 0]));
        let credits = ledger.take();
        assert_eq!(dones_of(&credits, 2), 2);
        assert_eq!(dones_of(&credits, 3), 2);
        assert!(credits
            .iter()
            .all(|c| c.actor_slot == 1 && c.incarnation == 3));
        assert!(ledger.take().is_empty(), "a take empties the ledger");
    }

    #[test]
    fn frames_count_once_and_a_failed_report_puts_its_counts_back() {
        let ledger = DoneLedger::new();
        let frames = FrameChunk {
            actor_slot: 0,
            incarnation: 1,
            chunk_index: 0,
            count: 160,
            ..FrameChunk::default()
        };
        ledger.count_frames(&frames);
        ledger.count_frames(&frames);
        ledger.count_chunk(&chunk(0, vec![1, 1]));
        let credits = ledger.take();
        assert_eq!(credits.iter().map(|c| c.frames).sum::<u64>(), 160);
        ledger.restore(credits);
        ledger.count_chunk(&chunk(1, vec![0, 1]));
        let again = ledger.take();
        assert_eq!(again.iter().map(|c| c.frames).sum::<u64>(), 160);
        assert_eq!(dones_of(&again, 2), 1);
        assert_eq!(dones_of(&again, 3), 2);
    }
}
