//! Which reported episodes have steps behind them: the learner's step credits (episode ends
//! per env, exploration frames per actor) that an episode must spend to be logged, and the
//! small allowance that covers credits a restart lost.

use std::collections::HashMap;

use aup_proto::v1::{Episode, RunPhase, StepCredit};

/// What became of one episode against the credits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spent {
    /// A learner reported its steps.
    Confirmed,
    /// No credit, but the slot's allowance after a restart covered it.
    Allowed,
    /// Neither: not logged now; the actor sends it again.
    Held,
}

/// The credits the learner reported and the episodes have not spent yet.
#[derive(Debug)]
pub struct EpisodeCredit {
    /// (slot, incarnation, env_id) -> episode ends not yet spent.
    dones: HashMap<(u32, u64, u32), u64>,
    /// (slot, incarnation) -> exploration frames not yet spent.
    frames: HashMap<(u32, u64), u64>,
    /// Per slot: episodes it may still log without credit.
    allowance: Vec<u64>,
    /// What a slot's allowance is set back to.
    allowance_per_slot: u64,
}

impl EpisodeCredit {
    /// No credits yet, and every slot's allowance full (a coordinator that starts or restarts
    /// has lost whatever credits an earlier one held).
    pub fn new(slots: usize, allowance_per_slot: u64) -> Self {
        EpisodeCredit {
            dones: HashMap::new(),
            frames: HashMap::new(),
            allowance: vec![allowance_per_slot; slots],
            allowance_per_slot,
        }
    }

    /// The allowance a run with `envs_per_actor` envs per actor gives each slot: two episode
    /// ends per env, as many as the chunks a learner holds when it dies (the batch in training
    /// and the next one) can end when episodes outlast a chunk.
    pub fn allowance_for(envs_per_actor: u32) -> u64 {
        2 * envs_per_actor as u64
    }

    /// Adds a learner's credits; those of an incarnation that no longer holds its slot
    /// (`current[slot]`) are dropped, as that incarnation's episodes are refused anyway. A
    /// slot a restarted coordinator has not heard from yet (0) keeps them.
    pub fn add(&mut self, credits: &[StepCredit], current: &[u64]) {
        for c in credits {
            match current.get(c.actor_slot as usize) {
                Some(&now) if now == 0 || now == c.incarnation => {}
                _ => continue,
            }
            if c.dones > 0 {
                *self
                    .dones
                    .entry((c.actor_slot, c.incarnation, c.env_id))
                    .or_insert(0) += c.dones;
            }
            if c.frames > 0 {
                *self
                    .frames
                    .entry((c.actor_slot, c.incarnation))
                    .or_insert(0) += c.frames;
            }
        }
    }

    /// Sets every slot's allowance back to full: a new learner took the lease, and the credits
    /// of the steps its predecessor received but never reported are gone with it.
    pub fn lease_changed(&mut self) {
        self.allowance.fill(self.allowance_per_slot);
    }

    /// Drops the credits of a slot's earlier incarnations (it was registered anew).
    pub fn slot_taken(&mut self, slot: u32, incarnation: u64) {
        self.dones
            .retain(|&(s, i, _), _| s != slot || i == incarnation);
        self.frames
            .retain(|&(s, i), _| s != slot || i == incarnation);
    }

    /// Spends the credit `episode` needs: one episode end of its env, or, for an exploration
    /// episode, its length in frames.
    pub fn spend(&mut self, slot: u32, incarnation: u64, episode: &Episode) -> Spent {
        let spent = if episode.phase == RunPhase::Explore as i32 {
            match self.frames.get_mut(&(slot, incarnation)) {
                Some(frames) if *frames >= episode.length => {
                    *frames -= episode.length;
                    true
                }
                _ => false,
            }
        } else {
            match self.dones.get_mut(&(slot, incarnation, episode.env_id)) {
                Some(dones) if *dones > 0 => {
                    *dones -= 1;
                    true
                }
                _ => false,
            }
        };
        if spent {
            return Spent::Confirmed;
        }
        match self.allowance.get_mut(slot as usize) {
            Some(left) if *left > 0 => {
                *left -= 1;
                Spent::Allowed
            }
            _ => Spent::Held,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn credit(slot: u32, incarnation: u64, env_id: u32, dones: u64, frames: u64) -> StepCredit {
        StepCredit {
            actor_slot: slot,
            incarnation,
            env_id,
            dones,
            frames,
        }
    }

    fn episode(env_id: u32, phase: RunPhase, length: u64) -> Episode {
        Episode {
            env_id,
            phase: phase as i32,
            length,
            ..Episode::default()
        }
    }

    #[test]
    fn an_episode_is_logged_only_against_its_envs_episode_ends() {
        let mut ledger = EpisodeCredit::new(2, 0);
        let policy = |env| episode(env, RunPhase::Policy, 40);
        assert_eq!(ledger.spend(1, 4, &policy(8)), Spent::Held);
        ledger.add(&[credit(1, 4, 8, 2, 0)], &[1, 4]);
        assert_eq!(ledger.spend(1, 4, &policy(8)), Spent::Confirmed);
        assert_eq!(ledger.spend(1, 4, &policy(9)), Spent::Held, "another env");
        assert_eq!(ledger.spend(1, 4, &policy(8)), Spent::Confirmed);
        assert_eq!(ledger.spend(1, 4, &policy(8)), Spent::Held, "spent");
    }

    #[test]
    fn exploration_episodes_spend_frames_and_stale_incarnations_get_nothing() {
        let mut ledger = EpisodeCredit::new(2, 0);
        ledger.add(&[credit(0, 1, 0, 0, 100), credit(1, 2, 0, 0, 500)], &[1, 3]);
        let explore = |length| episode(0, RunPhase::Explore, length);
        assert_eq!(ledger.spend(0, 1, &explore(60)), Spent::Confirmed);
        assert_eq!(
            ledger.spend(0, 1, &explore(60)),
            Spent::Held,
            "40 frames left"
        );
        assert_eq!(ledger.spend(0, 1, &explore(40)), Spent::Confirmed);
        assert_eq!(
            ledger.spend(1, 2, &explore(10)),
            Spent::Held,
            "slot 1 is incarnation 3 now"
        );
        // A restarted coordinator that has not heard from slot 0 yet keeps its credits.
        ledger.add(&[credit(0, 7, 2, 1, 0)], &[0, 3]);
        assert_eq!(
            ledger.spend(0, 7, &episode(2, RunPhase::Policy, 9)),
            Spent::Confirmed
        );
        ledger.add(&[credit(1, 3, 5, 1, 0)], &[1, 3]);
        ledger.slot_taken(1, 4);
        assert_eq!(
            ledger.spend(1, 3, &episode(5, RunPhase::Policy, 9)),
            Spent::Held
        );
    }

    #[test]
    fn the_allowance_covers_a_few_uncredited_episodes_per_slot_and_a_lease_change_refills_it() {
        let mut ledger = EpisodeCredit::new(2, EpisodeCredit::allowance_for(1));
        let e = episode(0, RunPhase::Policy, 30);
        assert_eq!(ledger.spend(0, 1, &e), Spent::Allowed);
        assert_eq!(ledger.spend(0, 1, &e), Spent::Allowed);
        assert_eq!(ledger.spend(0, 1, &e), Spent::Held);
        assert_eq!(ledger.spend(1, 2, &e), Spent::Allowed, "per slot");
        ledger.lease_changed();
        assert_eq!(ledger.spend(0, 1, &e), Spent::Allowed);
    }
}
