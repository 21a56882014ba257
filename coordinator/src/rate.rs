//! A token bucket per sender, so that no role, whatever its credentials, can make the
//! coordinator write run files faster than a run ever needs (a flood is refused, not queued).

use std::time::Instant;

/// Calls allowed per second, sustained, and in one burst.
#[derive(Clone, Copy, Debug)]
pub struct Rate {
    /// Tokens added per second.
    pub per_second: f64,
    /// The bucket's size.
    pub burst: f64,
}

/// Episode reports per actor slot: an actor reports once per chunk (a few per second at
/// most), and a retry after an outage sends one more.
pub const EPISODE_REPORTS: Rate = Rate {
    per_second: 50.0,
    burst: 200.0,
};

/// New registrations of the whole run (each one rewrites `run.json`): a burst as large as the
/// most actors a run may have, so a whole cluster can start at once.
pub const REGISTRATIONS: Rate = Rate {
    per_second: 100.0,
    burst: 1024.0,
};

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
}
