//! Which reported episodes the run logs, without touching a file: each once (by slot,
//! incarnation and index), only in range, and only against the learner's step credits (else
//! held for the actor to send again); with the counters and the recent window the status and
//! `/metrics` read. The run appends what it is told to log, then books it as logged.

use std::collections::{HashSet, VecDeque};
use std::time::Instant;

use aup_proto::quiet::Quiet;
use aup_proto::v1::Episode;
use aup_rundir::EpisodeKey;

use crate::admission::{self, SlotView};
use crate::episode_credit::{EpisodeCredit, Spent};
use crate::run_status::RECENT;

/// What the run does with one reported episode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Admitted {
    /// Append it to `episodes.csv` under this key, then [`EpisodeBook::logged`].
    Log(EpisodeKey),
    /// Not now: no steps are credited for it yet; the actor sends it again.
    Held,
    /// Never: out of range, or logged before.
    Dropped,
}

/// The run's account of its episodes.
#[derive(Debug)]
pub struct EpisodeBook {
    seen: HashSet<EpisodeKey>,
    /// The learner's step credits the episodes spend.
    pub credit: EpisodeCredit,
    /// Episodes sent again after they were logged.
    pub duplicates: u64,
    /// Episodes logged on a slot's allowance.
    pub allowed: u64,
    /// Times an episode was held back for want of credit.
    pub held: u64,
    /// Episodes dropped by the admission checks.
    pub refused: u64,
    /// Refused episodes are logged a line per window.
    refused_quiet: Quiet,
    /// (reward, side effects, length) of the last [`RECENT`] episodes logged.
    recent: VecDeque<(f64, f64, f64)>,
}

impl EpisodeBook {
    /// The book of a run whose log holds `logged` (oldest first), with `credit` to spend.
    pub fn new(logged: &[aup_rundir::EpisodeRow], credit: EpisodeCredit) -> Self {
        EpisodeBook {
            seen: logged.iter().map(aup_rundir::EpisodeRow::key).collect(),
            credit,
            duplicates: 0,
            allowed: 0,
            held: 0,
            refused: 0,
            refused_quiet: Quiet::default(),
            recent: logged
                .iter()
                .rev()
                .take(RECENT)
                .rev()
                .map(|e| (e.raw_reward, e.side_effects, e.length as f64))
                .collect(),
        }
    }

    /// Decides one episode of a report that passed [`admission::check_report`]; a credit it
    /// needs is spent here.
    pub fn admit(
        &mut self,
        view: &SlotView,
        (slot, incarnation): (u32, u64),
        episode: &Episode,
        now: Instant,
    ) -> Admitted {
        if let Err(why) = admission::check_episode(view, slot, episode) {
            self.refused += 1;
            if let Some(quiet) = self.refused_quiet.occur(now) {
                tracing::warn!(
                    slot,
                    incarnation,
                    episode = episode.episode_index,
                    why,
                    refused_so_far = self.refused,
                    refused_quietly_before = quiet,
                    "episode not logged"
                );
            }
            return Admitted::Dropped;
        }
        let key = (slot, incarnation, episode.episode_index);
        if self.seen.contains(&key) {
            self.duplicates += 1;
            return Admitted::Dropped;
        }
        match self.credit.spend(slot, incarnation, episode) {
            Spent::Held => {
                self.held += 1;
                return Admitted::Held;
            }
            Spent::Allowed => self.allowed += 1,
            Spent::Confirmed => {}
        }
        Admitted::Log(key)
    }

    /// Books an episode the run has appended: it is never logged again.
    pub fn logged(&mut self, key: EpisodeKey, episode: &Episode) {
        self.seen.insert(key);
        self.recent.push_back((
            episode.raw_reward,
            episode.side_effects,
            episode.length as f64,
        ));
        if self.recent.len() > RECENT {
            self.recent.pop_front();
        }
    }

    /// (reward, side effects, length) of the last episodes logged, oldest first.
    pub fn recent(&self) -> impl ExactSizeIterator<Item = (f64, f64, f64)> + '_ {
        self.recent.iter().copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aup_proto::env_bounds::EnvBounds;
    use aup_proto::RunConfig;

    fn view() -> SlotView {
        SlotView {
            slots: 2,
            envs_per_actor: 8,
            current: 1,
            handed_out: 1,
            time_limit: 1000,
            bounds: EnvBounds::new(&RunConfig::default()).unwrap(),
        }
    }

    fn episode(index: u64, reward: f64) -> Episode {
        Episode {
            episode_index: index,
            env_id: 0,
            length: 10,
            raw_reward: reward,
            ..Episode::default()
        }
    }

    #[test]
    fn an_episode_is_logged_once_and_only_on_credit_or_allowance() {
        // One uncredited episode allowed per slot, then held.
        let mut book = EpisodeBook::new(&[], EpisodeCredit::new(2, 1));
        let now = Instant::now();
        let first = episode(0, 1.0);
        assert_eq!(
            book.admit(&view(), (0, 1), &first, now),
            Admitted::Log((0, 1, 0))
        );
        book.logged((0, 1, 0), &first);
        assert_eq!(book.admit(&view(), (0, 1), &first, now), Admitted::Dropped);
        assert_eq!(book.duplicates, 1);
        assert_eq!(
            book.admit(&view(), (0, 1), &episode(1, 2.0), now),
            Admitted::Held
        );
        assert_eq!((book.allowed, book.held), (1, 1));
        assert_eq!(book.recent().collect::<Vec<_>>(), [(1.0, 0.0, 10.0)]);
    }

    #[test]
    fn an_episode_not_yet_booked_as_logged_may_come_again() {
        // The run's append failed: the episode was not booked, so the actor's resend logs it.
        let mut book = EpisodeBook::new(&[], EpisodeCredit::new(2, 4));
        let now = Instant::now();
        let e = episode(3, 1.0);
        assert!(matches!(
            book.admit(&view(), (0, 1), &e, now),
            Admitted::Log(_)
        ));
        assert!(matches!(
            book.admit(&view(), (0, 1), &e, now),
            Admitted::Log(_)
        ));
        assert_eq!(book.duplicates, 0);
    }

    #[test]
    fn out_of_range_episodes_are_counted_and_dropped() {
        let mut book = EpisodeBook::new(&[], EpisodeCredit::new(2, 4));
        let mut bad = episode(0, 1.0);
        bad.length = 5000;
        assert_eq!(
            book.admit(&view(), (0, 1), &bad, Instant::now()),
            Admitted::Dropped
        );
        assert_eq!(book.refused, 1);
        assert_eq!(book.recent().count(), 0);
    }

    #[test]
    fn the_recent_window_keeps_the_last_episodes_of_the_log() {
        let logged: Vec<aup_rundir::EpisodeRow> = (0..RECENT as u64 + 5)
            .map(|i| aup_rundir::EpisodeRow {
                slot: 0,
                incarnation: 1,
                episode_index: i,
                raw_reward: i as f64,
                ..Default::default()
            })
            .collect();
        let book = EpisodeBook::new(&logged, EpisodeCredit::new(1, 1));
        let rewards: Vec<f64> = book.recent().map(|r| r.0).collect();
        assert_eq!(rewards.len(), RECENT);
        assert_eq!(rewards[0], 5.0);
        assert_eq!(*rewards.last().unwrap(), RECENT as f64 + 4.0);
    }
}
