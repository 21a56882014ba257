//! A token bucket per sender, so that no role, whatever its credentials, can make another
//! write run files or validate messages faster than a run ever needs (a flood is refused with
//! RESOURCE_EXHAUSTED, not queued); the coordinator's and the learner's rates.

use std::time::Instant;

/// Calls allowed per second, sustained, and in one burst.
#[derive(Clone, Copy, Debug)]
pub struct Rate {
    /// Tokens added per second.
    pub per_second: f64,
    /// The bucket's size.
    pub burst: f64,
}

/// The most env steps a second one actor is allowed: several times what the fastest actor
/// measured here does (about 4,300 a second acting with SafeLife's network on a CPU core).
pub const ACTOR_STEPS_PER_SECOND: f64 = 20_000.0;

/// Rollout chunks per actor slot at the learner: an actor of E envs and T steps a chunk sends
/// [`ACTOR_STEPS_PER_SECOND`] / (E x T) chunks a second at most, and never fewer than 50 are
/// allowed.
pub fn rollout_chunks(envs_per_actor: u32, rollout_steps: u32) -> Rate {
    let steps = (envs_per_actor as f64 * rollout_steps as f64).max(1.0);
    let per_second = (ACTOR_STEPS_PER_SECOND / steps).max(50.0);
    Rate {
        per_second,
        burst: 4.0 * per_second,
    }
}

/// Exploration frame chunks per actor slot at the learner (E x T frames a chunk, as rollout
/// chunks).
pub fn frame_chunks(envs_per_actor: u32, rollout_steps: u32) -> Rate {
    rollout_chunks(envs_per_actor, rollout_steps)
}

/// One sender's bucket.
#[derive(Clone, Debug)]
pub struct Bucket {
    rate: Rate,
    tokens: f64,
    last: Option<Instant>,
}

impl Bucket {
    /// A full bucket.
    pub fn new(rate: Rate) -> Self {
        Bucket {
            rate,
            tokens: rate.burst,
            last: None,
        }
    }

    /// Takes a token at `now` if there is one.
    pub fn allow(&mut self, now: Instant) -> bool {
        if let Some(last) = self.last {
            let refill = now.saturating_duration_since(last).as_secs_f64() * self.rate.per_second;
            self.tokens = (self.tokens + refill).min(self.rate.burst);
        }
        self.last = Some(now);
        if self.tokens >= 1.0 {
            self.tokens -= 1.0;
            true
        } else {
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_burst_is_allowed_then_the_sustained_rate() {
        let mut bucket = Bucket::new(Rate {
            per_second: 10.0,
            burst: 5.0,
        });
        let t0 = Instant::now();
        let allowed = (0..20).filter(|_| bucket.allow(t0)).count();
        assert_eq!(allowed, 5, "the burst");
        // A second later, ten more (and no more than the bucket holds).
        let t1 = t0 + Duration::from_secs(1);
        let allowed = (0..20).filter(|_| bucket.allow(t1)).count();
        assert_eq!(allowed, 5, "refilled to the burst size, not beyond");
        let t2 = t1 + Duration::from_millis(250);
        let allowed = (0..20).filter(|_| bucket.allow(t2)).count();
        assert_eq!(allowed, 2, "10 per second for a quarter second");
    }

    #[test]
    fn the_learner_allows_what_an_actor_of_any_shape_can_send() {
        // The release's actor: 8 envs x 20 steps, 160 steps a chunk.
        let release = rollout_chunks(8, 20);
        assert_eq!(release.per_second, 125.0);
        // One env, one step a chunk: 20,000 chunks a second, not 50.
        assert_eq!(rollout_chunks(1, 1).per_second, ACTOR_STEPS_PER_SECOND);
        // Huge chunks still get the floor.
        assert_eq!(rollout_chunks(1024, 1000).per_second, 50.0);
    }
}
