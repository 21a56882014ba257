//! The explore phase's frames: each actor slot fills its own quota, chunks are numbered so a
//! retried chunk is stored once, and the frames come out in slot order, so the CB-VAE sees the
//! same data in the same order for a seed whatever the timing.

use std::collections::BTreeSet;
use std::path::Path;
use std::sync::Mutex;

use aup_proto::v1::FrameChunk;
use aup_proto::Rejection;

/// The frames one slot must send: `total / slots`, the first `total % slots` slots one more.
pub fn quota(total: u64, slots: u32, slot: u32) -> u64 {
    let slots = slots.max(1) as u64;
    total / slots + u64::from((slot as u64) < total % slots)
}

struct SlotFrames {
    quota: u64,
    frames: Vec<u8>,
    chunks: BTreeSet<(u64, u64)>,
}

/// Frames by slot, with quotas.
pub struct FrameStore {
    run_id: String,
    pixels: [usize; 2],
    slots: Mutex<Vec<SlotFrames>>,
}

/// What storing a chunk did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stored {
    /// Frames taken from the chunk.
    pub stored: u32,
    /// Frames the slot still owes.
    pub still_needed: u64,
}

impl FrameStore {
    /// An empty store for `total` frames of `pixels` (rows, cols) from `slots` slots.
    pub fn new(run_id: &str, total: u64, slots: u32, pixels: [usize; 2]) -> Self {
        let slots = (0..slots)
            .map(|s| SlotFrames {
                quota: quota(total, slots, s),
                frames: Vec::new(),
                chunks: BTreeSet::new(),
            })
            .collect();
        FrameStore {
            run_id: run_id.to_string(),
            pixels,
            slots: Mutex::new(slots),
        }
    }

    /// Pixels of one frame.
    pub fn frame_len(&self) -> usize {
        self.pixels[0] * self.pixels[1]
    }

    /// Checks and stores a chunk (up to the slot's quota).
    pub fn submit(&self, chunk: &FrameChunk) -> Result<Stored, Rejection> {
        Rejection::check_header(chunk.header.as_ref(), &self.run_id)?;
        let malformed = |why: String| Rejection::Malformed(format!("frame chunk: {why}"));
        if [chunk.height as usize, chunk.width as usize] != self.pixels {
            return Err(malformed(format!(
                "frames are {}x{}, this run's are {}x{}",
                chunk.height, chunk.width, self.pixels[0], self.pixels[1]
            )));
        }
        if chunk.frames.len() != chunk.count as usize * self.frame_len() {
            return Err(malformed(format!(
                "{} bytes for {} frames of {} pixels",
                chunk.frames.len(),
                chunk.count,
                self.frame_len()
            )));
        }
        let mut slots = self.slots.lock().expect("frame store lock");
        let slot_count = slots.len();
        let slot = slots.get_mut(chunk.actor_slot as usize).ok_or_else(|| {
            malformed(format!(
                "actor slot {} outside 0..{slot_count}",
                chunk.actor_slot
            ))
        })?;
        let have = (slot.frames.len() / self.frame_len()) as u64;
        if !slot.chunks.insert((chunk.incarnation, chunk.chunk_index)) {
            return Ok(Stored {
                stored: 0,
                still_needed: slot.quota - have,
            });
        }
        let take = (slot.quota - have).min(chunk.count as u64) as usize;
        slot.frames
            .extend_from_slice(&chunk.frames[..take * self.frame_len()]);
        Ok(Stored {
            stored: take as u32,
            still_needed: slot.quota - have - take as u64,
        })
    }

    /// Frames stored so far, all slots together.
    pub fn stored(&self) -> u64 {
        let slots = self.slots.lock().expect("frame store lock");
        slots
            .iter()
            .map(|s| (s.frames.len() / self.frame_len()) as u64)
            .sum()
    }

    /// Whether every slot has filled its quota.
    pub fn complete(&self) -> bool {
        let slots = self.slots.lock().expect("frame store lock");
        slots
            .iter()
            .all(|s| (s.frames.len() / self.frame_len()) as u64 == s.quota)
    }

    /// Every frame, in slot order (8 bits per pixel).
    pub fn frames(&self) -> Vec<u8> {
        let slots = self.slots.lock().expect("frame store lock");
        let mut all = Vec::with_capacity(slots.iter().map(|s| s.frames.len()).sum());
        for slot in slots.iter() {
            all.extend_from_slice(&slot.frames);
        }
        all
    }
}

/// Writes the frames next to the checkpoints, so that a learner restarted in the encoder phase
/// fits its CB-VAEs on the same data (write then rename).
pub fn save(path: &Path, frames: &[u8]) -> std::io::Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, frames)?;
    std::fs::rename(&tmp, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunk(slot: u32, index: u64, count: u32, value: u8) -> FrameChunk {
        FrameChunk {
            header: Some(aup_proto::header("run")),
            actor_slot: slot,
            incarnation: 1,
            chunk_index: index,
            height: 2,
            width: 3,
            frames: vec![value; count as usize * 6].into(),
            count,
            credential: String::new(),
        }
    }

    #[test]
    fn quotas_split_the_total_and_repeats_are_stored_once() {
        assert_eq!(
            (0..3).map(|s| quota(10, 3, s)).collect::<Vec<_>>(),
            [4, 3, 3]
        );
        let store = FrameStore::new("run", 7, 2, [2, 3]);
        let a = store.submit(&chunk(1, 0, 2, 1)).unwrap();
        assert_eq!(
            a,
            Stored {
                stored: 2,
                still_needed: 1
            }
        );
        assert_eq!(store.submit(&chunk(1, 0, 2, 1)).unwrap().stored, 0);
        assert_eq!(
            store.submit(&chunk(1, 1, 5, 2)).unwrap(),
            Stored {
                stored: 1,
                still_needed: 0
            }
        );
        assert!(!store.complete());
        store.submit(&chunk(0, 0, 4, 9)).unwrap();
        assert!(store.complete());
        assert_eq!(store.stored(), 7);
        // Slot order, whatever the arrival order.
        let frames = store.frames();
        assert_eq!(&frames[..24], &[9; 24]);
        assert_eq!(&frames[24..36], &[1; 12]);
        assert_eq!(&frames[36..], &[2; 6]);
    }

    #[test]
    fn malformed_chunks_are_rejected() {
        let store = FrameStore::new("run", 4, 1, [2, 3]);
        let mut bad = chunk(0, 0, 2, 0);
        bad.count = 3;
        assert!(store.submit(&bad).is_err());
        assert!(store.submit(&chunk(5, 0, 1, 0)).is_err());
        let mut other = chunk(0, 0, 1, 0);
        other.header = Some(aup_proto::header("another"));
        assert!(store.submit(&other).is_err());
        assert_eq!(store.stored(), 0);
    }
}
