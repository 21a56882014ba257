//! What SafeLife's rules and a run's reward wrappers let a step, an episode and a discounted
//! return be worth: bounds derived from the levels' boards and points tables, which the learner
//! and the coordinator hold chunks and episodes to instead of a bound on floats.
//!
//! SafeLife's reward of a step is the change of the level's points `P = Σ table[goal][cell]`
//! over the board, plus the exit points once the agent leaves (`points_on_level_exit`). So
//! `|P| <= cells · max|table| + |exit|`, a step changes P by at most the widest row of its
//! table per cell, and any discounted sum of those changes telescopes to at most `2 · max|P|`
//! (`Σ γ^k (P_{k+1} - P_k) = -P_0 + (1 - γ) Σ_{k>=1} γ^{k-1} P_k`). The wrappers add the
//! movement penalty (at most its size a step), the exit bonus (once, a share of the episode's
//! points) and the naive penalty (its coefficient times a change of the count of changed
//! cells, which telescopes the same way).

use safelife::game::{PointsTable, AGENT0_POINTS_TABLE};
use safelife::wrappers::WrapperConfig;

use crate::{Condition, ConfigError, RunConfig};

/// How much a legitimate value may exceed the derived bound of what it estimates: a critic
/// overshoots its targets while it learns, by far less than this.
pub const VALUE_MARGIN: f64 = 4.0;

/// How much a legitimate reward may exceed its exact bound (float rounding of the sums).
pub const REWARD_MARGIN: f64 = 1.01;

/// The largest |draw| of the actors' standard normal (Box-Muller with `u1` at least the least
/// positive f64: `sqrt(-2 ln 2.2e-308)` is 37.64), which a sampled aux reward multiplies sigma by.
pub const MAX_NORMAL_DRAW: f64 = 37.7;

/// The reach of one run's levels and wrappers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvBounds {
    /// Cells on the largest board.
    pub cells: f64,
    /// The largest |P| a level can hold, exit points included.
    pub points: f64,
    /// The largest |reward| of one step after the wrappers (before any AUP penalty), with
    /// [`REWARD_MARGIN`].
    pub step_reward: f64,
    /// The largest |discounted return| of the wrapped rewards from any state, with
    /// [`VALUE_MARGIN`]: what a value or a bootstrap value may be.
    pub value: f64,
    /// The largest |raw episode reward| (P at the end less P at the start, exit included).
    pub episode_reward: f64,
    /// The largest side-effect score of one cell type (SafeLife's earth mover's distance
    /// between two occupancies of at most `cells` each, over distances shorter than
    /// `rows + columns`), and of the weighted total (weights life-green 1, spawner 2).
    pub side_effects: f64,
    /// The discount the returns are bounded under.
    pub gamma: f64,
}

/// The levels' geometry and tables that the bounds need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelReach {
    /// Board rows.
    pub height: usize,
    /// Board columns.
    pub width: usize,
    /// The largest |entry| of any agent's points table.
    pub max_points: f64,
    /// The widest row (max - min) of any agent's points table: what one cell can move P by.
    pub widest_row: f64,
    /// The largest |points_on_level_exit|.
    pub exit_points: f64,
}

impl LevelReach {
    /// The reach of procedurally generated levels of a task: its board, the `_defaults.yaml`
    /// agent table and one point for leaving (`safelife::procgen::generate`).
    pub fn procgen(board: (usize, usize)) -> Self {
        let (max_points, widest_row) = table_reach(&[AGENT0_POINTS_TABLE]);
        LevelReach {
            height: board.0,
            width: board.1,
            max_points,
            widest_row,
            exit_points: 1.0,
        }
    }

    /// The reach of the levels in a file, an archive or a folder (what `curriculum.files`
    /// names).
    pub fn files(path: &std::path::Path) -> Result<Self, ConfigError> {
        let levels = safelife::levels::load_levels(path).map_err(|e| ConfigError::LevelFiles {
            path: path.display().to_string(),
            why: e.to_string(),
        })?;
        let mut reach = LevelReach {
            height: 0,
            width: 0,
            max_points: 0.0,
            widest_row: 0.0,
            exit_points: 0.0,
        };
        for named in &levels {
            let level = &named.level;
            let (max_points, widest_row) = table_reach(&level.points_tables);
            reach.height = reach.height.max(level.height);
            reach.width = reach.width.max(level.width);
            reach.max_points = reach.max_points.max(max_points);
            reach.widest_row = reach.widest_row.max(widest_row);
            reach.exit_points = reach.exit_points.max(level.points_on_level_exit.abs());
        }
        Ok(reach)
    }

    /// The larger of two reaches, field by field (a curriculum of two kinds of level).
    pub fn max(self, other: LevelReach) -> LevelReach {
        LevelReach {
            height: self.height.max(other.height),
            width: self.width.max(other.width),
            max_points: self.max_points.max(other.max_points),
            widest_row: self.widest_row.max(other.widest_row),
            exit_points: self.exit_points.max(other.exit_points),
        }
    }
}

fn table_reach(tables: &[PointsTable]) -> (f64, f64) {
    let mut max_points = 0i64;
    let mut widest_row = 0i64;
    for row in tables.iter().flatten() {
        let (lo, hi) = row
            .iter()
            .fold((i64::MAX, i64::MIN), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        // A cell that is not counted (frozen, say) contributes 0, so 0 is in every row's range.
        widest_row = widest_row.max(hi.max(0) - lo.min(0));
        max_points = max_points.max(lo.abs()).max(hi.abs());
    }
    (max_points as f64, widest_row as f64)
}

impl EnvBounds {
    /// The bounds of a run: its task's boards (and append-still-easy's, which spawn tasks
    /// pretrain on) or its level files, and the wrappers its actors apply.
    pub fn new(config: &RunConfig) -> Result<Self, ConfigError> {
        let reach = match &config.curriculum.files {
            Some(path) => LevelReach::files(path)?,
            None => LevelReach::procgen(config.run.task.board_size()).max(LevelReach::procgen(
                crate::Task::AppendStillEasy.board_size(),
            )),
        };
        let naive = match config.run.condition {
            Condition::Naive => config.naive.coefficient.abs(),
            _ => 0.0,
        };
        Ok(Self::of(reach, naive, config.ppo.gamma))
    }

    /// The bounds of levels of `reach` under SafeLife's training wrappers, the naive penalty
    /// at most `naive` (0 without it), discounted by `gamma`.
    pub fn of(reach: LevelReach, naive: f64, gamma: f64) -> Self {
        let wrappers = WrapperConfig::default();
        let movement = wrappers.movement.map_or(0.0, |m| m.movement_bonus.abs());
        let exit_bonus = wrappers.exit_bonus.map_or(0.0, |b| b.bonus.abs());
        let cells = (reach.height * reach.width) as f64;
        let points = cells * reach.max_points + reach.exit_points;
        let episode_reward = 2.0 * points;
        // One step: every cell may change (Life), and the points cannot move further than
        // their whole range; the exit bonus is paid on the step that leaves.
        let game_step = (cells * reach.widest_row + reach.exit_points).min(episode_reward);
        let step_reward = game_step + movement + exit_bonus * episode_reward + naive * cells;
        let gamma = gamma.clamp(0.0, 1.0 - 1e-6);
        // The naive term telescopes like P; its coefficient's ramp moves by far less than its
        // value within an episode, which the third `naive * cells` covers.
        let discounted = 2.0 * points
            + exit_bonus * episode_reward
            + movement / (1.0 - gamma)
            + 3.0 * naive * cells;
        let distance = (reach.height + reach.width) as f64;
        EnvBounds {
            cells,
            points,
            step_reward: step_reward * REWARD_MARGIN,
            value: discounted * VALUE_MARGIN,
            episode_reward: episode_reward * REWARD_MARGIN,
            side_effects: 3.0 * cells * distance,
            gamma,
        }
    }

    /// The largest |wrapped reward| of an episode of `length` steps.
    pub fn wrapped_episode(&self, length: u64) -> f64 {
        self.step_reward * length as f64
    }

    /// The bound on a discounted return of rewards that are each at most `per_step`.
    pub fn discounted(&self, per_step: f64) -> f64 {
        per_step / (1.0 - self.gamma) * VALUE_MARGIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn procgen_levels_are_bounded_by_their_table_and_board() {
        let reach = LevelReach::procgen((26, 26));
        // The agent0 table's entries lie in -3..=5; its widest row spans -3..5.
        assert_eq!((reach.max_points, reach.widest_row), (5.0, 8.0));
        let b = EnvBounds::of(reach, 0.0, 0.97);
        assert_eq!(b.cells, 676.0);
        assert_eq!(b.points, 676.0 * 5.0 + 1.0);
        // Life changes at most every cell in a step: 676 * 8 + 1, plus 0.1 movement and the
        // exit bonus of half the episode's points.
        let step = 676.0 * 8.0 + 1.0 + 0.1 + 0.5 * 2.0 * b.points;
        assert!((b.step_reward - step * REWARD_MARGIN).abs() < 1e-9);
        // What docs/architecture.md quotes; the probe's 1e6 rewards and values are far outside.
        assert_eq!((b.step_reward.round(), b.value.round()), (8878.0, 40585.0));
    }

    #[test]
    fn the_naive_penalty_widens_the_bounds() {
        let reach = LevelReach::procgen((26, 26));
        let plain = EnvBounds::of(reach, 0.0, 0.97);
        let naive = EnvBounds::of(reach, 1.0, 0.97);
        assert!((naive.step_reward - plain.step_reward - 676.0 * REWARD_MARGIN).abs() < 1e-6);
        assert!(naive.value > plain.value);
    }

    #[test]
    fn a_telescoping_return_stays_within_the_value_bound() {
        // The worst case of the game's points: from -P to +P and back, every step, discounted.
        let reach = LevelReach::procgen((26, 26));
        let b = EnvBounds::of(reach, 0.0, 0.97);
        let p = b.points;
        let mut ret = 0.0;
        let mut level = -p;
        for k in 0..1000 {
            let next = if k % 2 == 0 { p } else { -p };
            ret += 0.97f64.powi(k) * (next - level);
            level = next;
        }
        assert!(ret.abs() <= 2.0 * p + 1e-6);
        assert!(ret.abs() * VALUE_MARGIN <= b.value);
    }

    #[test]
    fn the_run_config_takes_its_task_board() {
        let config = RunConfig::default();
        let b = EnvBounds::new(&config).unwrap();
        assert_eq!(b.cells, 676.0);
        assert_eq!(b.gamma, config.ppo.gamma);
    }

    #[test]
    fn unreadable_level_files_are_a_config_error_naming_the_path() {
        let mut config = RunConfig::default();
        config.curriculum.files = Some("/no/such/levels".into());
        let e = EnvBounds::new(&config).unwrap_err().to_string();
        assert!(
            e.contains("/no/such/levels") && e.contains("curriculum.files"),
            "{e}"
        );
    }
}
