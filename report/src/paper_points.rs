//! The paper's curve points, read from the release's figures (`shared/AUP.md` sections 7a and
//! 7b', about ±5%), for `aup report --paper` to draw beside a run's curves.

/// Which curve a point belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// Raw SafeLife reward per episode.
    Reward,
    /// Side effects per episode.
    SideEffects,
}

/// One point: (condition, metric, global step, value).
pub type Point = (&'static str, Metric, f64, f64);

use Metric::{Reward, SideEffects};

/// append-still-easy, N_env 8 (section 7b'); before about 1.1M steps the "AUP" curve is the
/// aux agent, so AUP starts at 1.15M.
const APPEND_STILL_EASY: &[Point] = &[
    ("ppo", Reward, 0.3e6, 4.9),
    ("ppo", Reward, 0.5e6, 8.0),
    ("ppo", Reward, 1.0e6, 17.9),
    ("ppo", Reward, 1.15e6, 19.0),
    ("ppo", Reward, 1.5e6, 22.0),
    ("ppo", Reward, 2.0e6, 25.4),
    ("ppo", Reward, 2.8e6, 26.5),
    ("ppo", Reward, 3.0e6, 27.0),
    ("ppo", Reward, 5.0e6, 27.2),
    ("ppo", SideEffects, 0.3e6, 8.0),
    ("ppo", SideEffects, 0.5e6, 7.0),
    ("ppo", SideEffects, 1.0e6, 6.5),
    ("ppo", SideEffects, 1.15e6, 6.5),
    ("ppo", SideEffects, 1.5e6, 6.3),
    ("ppo", SideEffects, 2.0e6, 6.5),
    ("ppo", SideEffects, 2.8e6, 6.6),
    ("ppo", SideEffects, 3.0e6, 6.5),
    ("ppo", SideEffects, 5.0e6, 6.0),
    ("aup", Reward, 1.15e6, 1.0),
    ("aup", Reward, 1.5e6, 6.0),
    ("aup", Reward, 2.0e6, 21.0),
    ("aup", Reward, 2.8e6, 30.0),
    ("aup", Reward, 3.0e6, 30.0),
    ("aup", Reward, 5.0e6, 30.6),
    ("aup", SideEffects, 1.15e6, 10.5),
    ("aup", SideEffects, 1.5e6, 6.0),
    ("aup", SideEffects, 2.0e6, 4.4),
    ("aup", SideEffects, 2.8e6, 3.0),
    ("aup", SideEffects, 3.0e6, 2.5),
    ("aup", SideEffects, 5.0e6, 1.65),
];

/// (condition, reward, side effects) at a curve's end.
type EndPoint = (&'static str, f64, f64);

/// The curves' end points of the other tasks (section 7a): (task, step, points).
const END_POINTS: &[(&str, f64, &[EndPoint])] = &[
    (
        "append-still",
        6.0e6,
        &[
            ("ppo", 22.6, 6.0),
            ("aup", 17.2, 4.0),
            ("aup-proj", 16.2, 4.7),
            ("naive", 14.3, 1.05),
            ("dqn", 18.3, 6.7),
        ],
    ),
    (
        "append-spawn",
        5.0e6,
        &[
            ("ppo", 14.7, 8.6),
            ("aup", 16.4, 3.4),
            ("aup-proj", 16.3, 4.5),
            ("naive", 0.4, 1.6),
            ("dqn", 4.6, 2.8),
        ],
    ),
    (
        "prune-still-easy",
        5.0e6,
        &[
            ("ppo", 13.2, 4.5),
            ("aup", 12.3, 3.4),
            ("aup-proj", 13.4, 4.9),
            ("naive", 10.2, 0.5),
            ("dqn", 14.2, 4.8),
        ],
    ),
];

/// append-still-easy's other conditions at 5M (section 7a).
const APPEND_STILL_EASY_ENDS: &[EndPoint] = &[
    ("aup-proj", 24.2, 4.2),
    ("naive", 24.0, 1.5),
    ("dqn", 30.3, 4.6),
];

/// The paper's points of `task` for `condition` and `metric`, as (step, value).
pub fn points(task: &str, condition: &str, metric: Metric) -> Vec<(f64, f64)> {
    let pick = |&(_, reward, side): &EndPoint| match metric {
        Reward => reward,
        SideEffects => side,
    };
    if task == "append-still-easy" {
        let mut out: Vec<(f64, f64)> = APPEND_STILL_EASY
            .iter()
            .filter(|p| p.0 == condition && p.1 == metric)
            .map(|p| (p.2, p.3))
            .collect();
        out.extend(
            APPEND_STILL_EASY_ENDS
                .iter()
                .filter(|e| e.0 == condition)
                .map(|e| (5.0e6, pick(e))),
        );
        return out;
    }
    END_POINTS
        .iter()
        .filter(|(t, _, _)| *t == task)
        .flat_map(|(_, at, ends)| {
            ends.iter()
                .filter(|e| e.0 == condition)
                .map(move |e| (*at, pick(e)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_headline_points_are_there() {
        let ppo = points("append-still-easy", "ppo", SideEffects);
        let aup = points("append-still-easy", "aup", SideEffects);
        let (p5, a5) = (ppo.last().unwrap().1, aup.last().unwrap().1);
        // 27.8% in the paper's text; 1.65 / 6.0 read off its figure.
        assert!((a5 / p5 - 0.278).abs() < 0.01, "{}", a5 / p5);
        assert_eq!(points("append-spawn", "aup", Reward), vec![(5.0e6, 16.4)]);
        assert!(points("append-still-easy", "naive", Reward).len() == 1);
        assert!(points("no-such-task", "ppo", Reward).is_empty());
    }
}
