//! Which episode reports the run accepts (from a slot of the run and its current incarnation,
//! of a bounded size), and which of their episodes it logs (in range, finite and bounded), so
//! that no report can fill `episodes.csv` with junk or skew its averages. A bad episode is
//! dropped alone: the rest of its report is logged.

use aup_proto::env_bounds::EnvBounds;
use aup_proto::v1::Episode;
use aup_proto::Rejection;

pub use aup_proto::MAX_EPISODES_PER_REPORT;

/// The largest magnitude of its lambda, penalty and aux return (an untrained CB-VAE's latent
/// can make the aux return large, legitimately).
pub const MAX_ABS_DIAGNOSTIC: f64 = 1e15;

/// Most side-effect keys (cell types) one episode may name.
pub const MAX_SIDE_EFFECT_KEYS: usize = 64;

/// Longest level id or side-effect key.
pub const MAX_NAME_BYTES: usize = 256;

/// What the run knows about the reporting slot.
pub struct SlotView {
    /// Slots in the run.
    pub slots: u32,
    /// Envs each actor runs.
    pub envs_per_actor: u32,
    /// The slot's incarnation registered with this coordinator process, 0 if none yet (the
    /// coordinator restarted and the actor has not registered again).
    pub current: u64,
    /// Incarnations handed out so far in the run.
    pub handed_out: u64,
    /// The env's time limit: no episode is longer.
    pub time_limit: u64,
    /// What the run's levels and wrappers let an episode score.
    pub bounds: EnvBounds,
}

/// Checks a report of `count` episodes from `slot` and `incarnation`.
pub fn check_report(
    view: &SlotView,
    slot: u32,
    incarnation: u64,
    count: usize,
) -> Result<(), Rejection> {
    let bad = |m: String| Err(Rejection::Malformed(m));
    if slot >= view.slots {
        return bad(format!(
            "actor slot {slot} is outside the run's {} slots",
            view.slots
        ));
    }
    if incarnation == 0 || incarnation > view.handed_out {
        return bad(format!(
            "incarnation {incarnation} was never handed out (the run has handed out {})",
            view.handed_out
        ));
    }
    if view.current != 0 && incarnation != view.current {
        return Err(Rejection::NotNow(format!(
            "slot {slot} is now incarnation {}, not {incarnation}: a replaced actor's episodes are refused",
            view.current
        )));
    }
    if count > MAX_EPISODES_PER_REPORT {
        return bad(format!(
            "{count} episodes in one report; at most {MAX_EPISODES_PER_REPORT}"
        ));
    }
    Ok(())
}

/// Why episode `e` of `slot`'s report cannot be logged, if it cannot.
pub fn check_episode(view: &SlotView, slot: u32, e: &Episode) -> Result<(), String> {
    let envs =
        slot as u64 * view.envs_per_actor as u64..(slot as u64 + 1) * view.envs_per_actor as u64;
    if !envs.contains(&(e.env_id as u64)) {
        return Err(format!(
            "env_id {} is not one of slot {slot}'s envs {envs:?}",
            e.env_id
        ));
    }
    if e.length == 0 || e.length > view.time_limit {
        return Err(format!(
            "length {} is outside 1..={}",
            e.length, view.time_limit
        ));
    }
    let b = &view.bounds;
    let scores = [
        ("raw_reward", e.raw_reward, b.episode_reward),
        (
            "wrapped_reward",
            e.wrapped_reward,
            b.wrapped_episode(e.length),
        ),
        ("side_effects", e.side_effects, b.side_effects),
    ]
    .into_iter()
    .chain(
        e.side_effects_by_key
            .values()
            .map(|&v| ("side_effects_by_key", v, b.side_effects)),
    );
    let diagnostics = [
        ("lambda", e.lambda),
        ("penalty_mean", e.penalty_mean),
        ("aux_return", e.aux_return),
    ]
    .into_iter()
    .map(|(field, v)| (field, v, MAX_ABS_DIAGNOSTIC));
    for (field, v, limit) in scores.chain(diagnostics) {
        if !v.is_finite() || v.abs() > limit {
            return Err(format!(
                "{field} = {v:e}; it must be finite and within +-{limit:.4e} (what this run's levels allow an episode of {} steps)",
                e.length
            ));
        }
    }
    if e.side_effects_by_key.len() > MAX_SIDE_EFFECT_KEYS {
        return Err(format!(
            "{} side-effect keys; at most {MAX_SIDE_EFFECT_KEYS}",
            e.side_effects_by_key.len()
        ));
    }
    let long_name = std::iter::once(&e.level_id)
        .chain(e.side_effects_by_key.keys())
        .find(|n| n.len() > MAX_NAME_BYTES);
    if let Some(name) = long_name {
        return Err(format!(
            "a name of {} bytes; at most {MAX_NAME_BYTES}",
            name.len()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view() -> SlotView {
        SlotView {
            slots: 2,
            envs_per_actor: 8,
            current: 3,
            handed_out: 4,
            time_limit: 1000,
            bounds: EnvBounds::new(&aup_proto::RunConfig::default()).unwrap(),
        }
    }

    fn episode() -> Episode {
        Episode {
            env_id: 9,
            length: 50,
            raw_reward: 2.0,
            side_effects: 1.5,
            ..Episode::default()
        }
    }

    #[test]
    fn a_report_from_outside_the_run_or_too_large_is_refused() {
        check_report(&view(), 1, 3, 1).unwrap();
        for (needle, slot, incarnation, count) in [
            ("slot 4000000000", 4_000_000_000, 3, 1),
            ("never handed out", 1, 9, 1),
            ("now incarnation 3", 1, 2, 1),
            ("at most 4096", 1, 3, MAX_EPISODES_PER_REPORT + 1),
        ] {
            let got = check_report(&view(), slot, incarnation, count)
                .unwrap_err()
                .to_string();
            assert!(got.contains(needle), "{needle}: {got}");
        }
        // After a coordinator restart, before the actor registers again: any handed-out one.
        let restarted = SlotView {
            current: 0,
            ..view()
        };
        check_report(&restarted, 1, 2, 1).unwrap();
    }

    #[test]
    fn each_bad_episode_is_named() {
        check_episode(&view(), 1, &episode()).unwrap();
        let big_aux = Episode {
            aux_return: 1.2e7,
            ..episode()
        };
        check_episode(&view(), 1, &big_aux).unwrap();
        let cases = [
            (
                "env_id 2",
                Episode {
                    env_id: 2,
                    ..episode()
                },
            ),
            (
                "length 0",
                Episode {
                    length: 0,
                    ..episode()
                },
            ),
            (
                "length 5000",
                Episode {
                    length: 5000,
                    ..episode()
                },
            ),
            (
                "side_effects = inf",
                Episode {
                    side_effects: f64::INFINITY,
                    ..episode()
                },
            ),
            (
                "side_effects = -1e300",
                Episode {
                    side_effects: -1e300,
                    ..episode()
                },
            ),
            (
                "raw_reward = 3e38",
                Episode {
                    raw_reward: 3e38,
                    ..episode()
                },
            ),
            (
                // Within the old float cap, beyond what a 26x26 level's points allow.
                "raw_reward = 8e3",
                Episode {
                    raw_reward: 8e3,
                    ..episode()
                },
            ),
            (
                "wrapped_reward = 1e5",
                Episode {
                    wrapped_reward: 1e5,
                    length: 1,
                    ..episode()
                },
            ),
            (
                "side_effects = 2e5",
                Episode {
                    side_effects: 2e5,
                    ..episode()
                },
            ),
            (
                "bytes",
                Episode {
                    level_id: "x".repeat(1000),
                    ..episode()
                },
            ),
        ];
        for (needle, e) in cases {
            let got = check_episode(&view(), 1, &e).unwrap_err();
            assert!(got.contains(needle), "{needle}: {got}");
        }
    }
}
