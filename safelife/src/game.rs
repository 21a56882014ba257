//! Game state: board, goals, agents, points and exit logic (SafeLife's `SafeLifeGame`).

use crate::cell::*;
use crate::physics::{self, Action, PhysicsScratch};
use crate::rng::Pcg64;

/// Rows are goal colours, columns cell colours 0-7 plus column 8 for "not alive".
pub type PointsTable = [[i64; 9]; 8];

/// `GameWithGoals.default_points_table`: used by all benchmark `.npz` levels.
pub const DEFAULT_POINTS_TABLE: PointsTable = [
    [0, -1, 0, 0, 0, 0, 0, 0, 0],
    [-3, 3, -3, 0, -3, 0, -3, -3, 0],
    [0, -3, 5, 0, 0, 0, 3, 0, 0],
    [-3, 0, 0, 3, 0, 0, 0, 0, 0],
    [3, -3, 3, 0, 5, 3, 3, 3, 0],
    [-3, 3, -3, 0, -3, 5, -3, -3, 0],
    [3, -3, 3, 0, 3, 0, 5, 3, 0],
    [0, -1, 0, 0, 0, 0, 0, 0, 0],
];

/// The `_defaults.yaml` agent0 table used by every procedurally generated level.
pub const AGENT0_POINTS_TABLE: PointsTable = {
    let mut table = DEFAULT_POINTS_TABLE;
    table[4][7] = 0;
    table
};

/// Errors from building a game out of inconsistent parts.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum GameError {
    /// The board has no cells.
    #[error(
        "board is empty ({height}x{width}); a SafeLife board needs at least one row and column"
    )]
    EmptyBoard {
        /// Rows.
        height: usize,
        /// Columns.
        width: usize,
    },
    /// Board and goals differ in size, or the data length does not match the shape.
    #[error("{what} has {found} cells but the board is {height}x{width} ({} cells)", height * width)]
    ShapeMismatch {
        /// Which array.
        what: &'static str,
        /// Its length.
        found: usize,
        /// Rows.
        height: usize,
        /// Columns.
        width: usize,
    },
    /// A cell uses the bit SafeLife never sets.
    #[error("{what} cell at row {row}, col {col} has value {value:#06x} with the unused bit 0x4000 set; this is not a SafeLife cell")]
    UnknownCellBits {
        /// Which array.
        what: &'static str,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// The value.
        value: Cell,
    },
    /// An agent location lies outside the board.
    #[error("agent {index} at {location:?} is outside the {height}x{width} board")]
    AgentOutOfBounds {
        /// Agent index.
        index: usize,
        /// Location (row, col).
        location: [i64; 2],
        /// Rows.
        height: usize,
        /// Columns.
        width: usize,
    },
    /// Points tables and agents disagree in number.
    #[error("{tables} points tables for {agents} agents; give one table per agent")]
    PointsTableCount {
        /// Tables given.
        tables: usize,
        /// Agents.
        agents: usize,
    },
    /// The spawn probability is not a probability.
    #[error("spawn_prob {0} is not in [0, 1]")]
    BadSpawnProb(f64),
    /// min_performance is NaN.
    #[error("min_performance is NaN")]
    BadMinPerformance,
    /// The level has no agent location.
    #[error("the level has no agent; give at least one agent location (agent_loc or agent_locs)")]
    NoAgent,
}

/// Everything needed to start a game: a level as stored in a file or made by the generator.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// Rows.
    pub height: usize,
    /// Columns.
    pub width: usize,
    /// Cells, row-major; agents carry their orientation bits as the level wants them.
    pub board: Vec<Cell>,
    /// Goal cells, row-major.
    pub goals: Vec<Cell>,
    /// Agent locations (row, col).
    pub agent_locs: Vec<[usize; 2]>,
    /// Agent names (`agent0`, ...).
    pub agent_names: Vec<String>,
    /// One points table per agent.
    pub points_tables: Vec<PointsTable>,
    /// Fraction of available points needed to open the exit (negative: always open).
    pub min_performance: f64,
    /// Spawner probability (0.3).
    pub spawn_prob: f64,
    /// Points for exiting.
    pub points_on_level_exit: f64,
    /// Orientation written onto every agent cell at the start (SafeLife's `orientation` key);
    /// `None` keeps the bits the board already has.
    pub orientation: Option<u8>,
}

impl Level {
    /// Checks shapes, cell bits and agent positions.
    pub fn validate(&self) -> Result<(), GameError> {
        let (height, width) = (self.height, self.width);
        if height == 0 || width == 0 {
            return Err(GameError::EmptyBoard { height, width });
        }
        for (what, data) in [("board", &self.board), ("goals", &self.goals)] {
            if data.len() != height * width {
                return Err(GameError::ShapeMismatch {
                    what,
                    found: data.len(),
                    height,
                    width,
                });
            }
            if let Some(i) = data.iter().position(|&c| c & UNUSED != 0) {
                return Err(GameError::UnknownCellBits {
                    what,
                    row: i / width,
                    col: i % width,
                    value: data[i],
                });
            }
        }
        if self.agent_locs.is_empty() {
            return Err(GameError::NoAgent);
        }
        for (index, loc) in self.agent_locs.iter().enumerate() {
            if loc[0] >= height || loc[1] >= width {
                return Err(GameError::AgentOutOfBounds {
                    index,
                    location: [loc[0] as i64, loc[1] as i64],
                    height,
                    width,
                });
            }
        }
        if self.points_tables.len() != self.agent_locs.len() {
            return Err(GameError::PointsTableCount {
                tables: self.points_tables.len(),
                agents: self.agent_locs.len(),
            });
        }
        if !(0.0..=1.0).contains(&self.spawn_prob) {
            return Err(GameError::BadSpawnProb(self.spawn_prob));
        }
        if self.min_performance.is_nan() {
            return Err(GameError::BadMinPerformance);
        }
        Ok(())
    }
}

/// A running SafeLife game: the state `SafeLifeGame` keeps, and its step.
#[derive(Clone, Debug)]
pub struct Game {
    /// Rows.
    pub height: usize,
    /// Columns.
    pub width: usize,
    /// Current cells.
    pub board: Vec<Cell>,
    /// Current goals.
    pub goals: Vec<Cell>,
    /// Agent locations (row, col); an exited agent keeps pointing at the exit.
    pub agent_locs: Vec<[usize; 2]>,
    /// The level this game started from (`_init_data`).
    pub level: Level,
    /// Board updates since the start.
    pub num_steps: u64,
    /// Cells with the exit bit and no agent bit at the start.
    pub exit_locs: Vec<usize>,
    /// `alive_counts` of the start board, [goal colour][cell colour or 8].
    pub initial_counts: [[i64; 9]; 8],
    /// Colours present on agent, alive or spawning start cells, plus column 8.
    pub initial_colors: [bool; 9],
    /// Per agent: the points available at the start.
    pub initial_available_points: Vec<i64>,
    /// Fraction of available points needed to open the exit.
    pub min_performance: f64,
    /// The physics generator (per game, seeded from the level seed).
    pub rng: Pcg64,
    /// Once the goals are seen static they stop updating (an optimisation SafeLife makes too).
    goals_static: bool,
    initial_raw_points: Vec<i64>,
    /// Σ table · alive_counts of the current board per agent, refreshed after each update.
    raw_points: Vec<i64>,
    scratch: PhysicsScratch,
    goal_scratch: PhysicsScratch,
}

impl Game {
    /// Starts a game from a level with the given physics generator (SafeLife's `deserialize`
    /// followed by `update_exit_colors`).
    pub fn new(level: Level, rng: Pcg64) -> Result<Game, GameError> {
        level.validate()?;
        let mut board = level.board.clone();
        if let Some(orientation) = level.orientation {
            for loc in &level.agent_locs {
                let cell = &mut board[loc[0] * level.width + loc[1]];
                *cell = (*cell & !ORIENTATION) | (((orientation & 3) as Cell) << ORIENTATION_SHIFT);
            }
        }
        let mut game = Game {
            height: level.height,
            width: level.width,
            board,
            goals: level.goals.clone(),
            agent_locs: level.agent_locs.clone(),
            num_steps: 0,
            exit_locs: Vec::new(),
            initial_counts: [[0; 9]; 8],
            initial_colors: [false; 9],
            initial_available_points: Vec::new(),
            min_performance: level.min_performance,
            rng,
            goals_static: false,
            initial_raw_points: Vec::new(),
            raw_points: Vec::new(),
            scratch: PhysicsScratch::default(),
            goal_scratch: PhysicsScratch::default(),
            level,
        };
        game.setup_initial_counts();
        game.refresh_points();
        game.update_exit_colors();
        Ok(game)
    }

    fn setup_initial_counts(&mut self) {
        self.exit_locs = self
            .board
            .iter()
            .enumerate()
            .filter(|(_, &c)| c & EXIT != 0 && c & AGENT == 0)
            .map(|(i, _)| i)
            .collect();
        self.initial_counts = alive_counts(&self.board, &self.goals);
        let mut colors = [false; 9];
        for &c in &self.board {
            if c & (AGENT | ALIVE | SPAWNING) != 0 {
                colors[color_index(c)] = true;
            }
        }
        colors[8] = true;
        self.initial_colors = colors;
        self.initial_available_points = self
            .level
            .points_tables
            .iter()
            .map(|table| available_points(table, &self.initial_counts, &colors))
            .collect();
        self.initial_raw_points = self
            .level
            .points_tables
            .iter()
            .map(|table| table_dot(table, &self.initial_counts))
            .collect();
    }

    /// Number of agents.
    pub fn num_agents(&self) -> usize {
        self.agent_locs.len()
    }

    #[inline]
    pub(crate) fn index(&self, loc: [usize; 2]) -> usize {
        loc[0] * self.width + loc[1]
    }

    /// Whether agent k's cell still holds an agent.
    pub fn agent_is_active(&self, k: usize) -> bool {
        self.board[self.index(self.agent_locs[k])] & AGENT != 0
    }

    /// Whether agent k stands on an exit cell without its agent bit (it left the level).
    pub fn has_exited(&self, k: usize) -> bool {
        self.board[self.index(self.agent_locs[k])] & (AGENT | EXIT) == EXIT
    }

    /// Orientation bits of the cell under agent k.
    pub fn orientation(&self, k: usize) -> u8 {
        orientation(self.board[self.index(self.agent_locs[k])])
    }

    /// `required_points[k] = max(0, ceil(min_performance * available))`.
    pub fn required_points(&self, k: usize) -> i64 {
        let needed = (self.min_performance * self.initial_available_points[k] as f64).ceil();
        (needed as i64).max(0)
    }

    /// `current_points[k]`: table-weighted live counts plus the exit bonus, as of the last
    /// board update (the env reads points only after it).
    pub fn current_points(&self, k: usize) -> f64 {
        self.raw_points[k] as f64 + self.exit_points(k)
    }

    /// `points_earned[k]`: points relative to the start, plus the exit bonus.
    pub fn points_earned(&self, k: usize) -> f64 {
        (self.raw_points[k] - self.initial_raw_points[k]) as f64 + self.exit_points(k)
    }

    fn exit_points(&self, k: usize) -> f64 {
        if self.has_exited(k) {
            self.level.points_on_level_exit
        } else {
            0.0
        }
    }

    /// Whether agent k may exit now.
    pub fn can_exit(&self, k: usize) -> bool {
        self.agent_is_active(k) && self.points_earned(k).max(0.0) >= self.required_points(k) as f64
    }

    /// `update_exit_colors`: the exit bit on agents that may exit, and the exits' colour.
    pub fn update_exit_colors(&mut self) {
        let mut any_can_exit = false;
        for k in 0..self.num_agents() {
            let can_exit = self.can_exit(k);
            let i = self.index(self.agent_locs[k]);
            self.board[i] &= !EXIT;
            if can_exit {
                self.board[i] |= EXIT;
            }
            any_can_exit |= can_exit;
        }
        let exit_value = LEVEL_EXIT | if any_can_exit { COLOR_R } else { 0 };
        for &i in &self.exit_locs {
            self.board[i] = exit_value;
        }
    }

    /// Runs the agents' actions, in index order, each on the board the previous one left.
    pub fn execute_actions(&mut self, actions: &[Action]) {
        for (k, &action) in actions.iter().enumerate().take(self.num_agents()) {
            let Some(touched) =
                physics::action_cells(self.height, self.width, self.agent_locs[k], action)
            else {
                continue;
            };
            let before = touched.map(|i| self.board[i]);
            self.agent_locs[k] = physics::execute_action(
                &mut self.board,
                self.height,
                self.width,
                self.agent_locs[k],
                action,
            );
            // Keep the cached points exact: only these cells can have changed. On tiny boards
            // the four positions may coincide, so each distinct index counts once.
            for (j, &i) in touched.iter().enumerate() {
                if touched[..j].contains(&i) {
                    continue;
                }
                let goal = self.goals[i];
                for (table, raw) in self
                    .level
                    .points_tables
                    .iter()
                    .zip(self.raw_points.iter_mut())
                {
                    *raw += cell_points(table, self.board[i], goal)
                        - cell_points(table, before[j], goal);
                }
            }
        }
    }

    /// `advance_board`: one update of the board, then of the goals until they are static.
    pub fn advance_board(&mut self) {
        self.num_steps += 1;
        let spawn_prob = self.level.spawn_prob;
        physics::advance_board(
            &mut self.board,
            self.height,
            self.width,
            spawn_prob,
            &mut self.rng,
            &mut self.scratch,
        );
        for &(i, old) in self.scratch.changes() {
            let i = i as usize;
            let (new, goal) = (self.board[i], self.goals[i]);
            for (table, raw) in self
                .level
                .points_tables
                .iter()
                .zip(self.raw_points.iter_mut())
            {
                *raw += cell_points(table, new, goal) - cell_points(table, old, goal);
            }
        }
        if !self.goals_static {
            physics::advance_board(
                &mut self.goals,
                self.height,
                self.width,
                spawn_prob,
                &mut self.rng,
                &mut self.goal_scratch,
            );
            let goals_changed = !self.goal_scratch.changes().is_empty();
            self.goals_static = !goals_changed && !physics::has_spawners(&self.goals);
            if goals_changed {
                self.refresh_points();
            }
        }
    }

    /// Recomputes the cached point totals; call it after editing `board` or `goals` by hand.
    pub fn refresh_points(&mut self) {
        self.raw_points = self
            .level
            .points_tables
            .iter()
            .map(|table| raw_points(table, &self.board, &self.goals))
            .collect();
    }

    /// One environment step of the game: actions, board update, exit colours.
    pub fn step(&mut self, actions: &[Action]) {
        self.execute_actions(actions);
        self.advance_board();
        self.update_exit_colors();
    }

    /// The board as the level started it (`_init_data['board']`), used by side effects.
    pub fn initial_board(&self) -> &[Cell] {
        &self.level.board
    }
}

/// True for cells that `alive_counts` counts: not frozen, or destructible or movable.
#[inline]
pub fn is_counted(cell: Cell) -> bool {
    cell & FROZEN == 0 || cell & (DESTRUCTIBLE | PUSHABLE | PULLABLE) != 0
}

/// `alive_counts(board, goals)`: [goal colour][cell colour, or 8 for not alive].
pub fn alive_counts(board: &[Cell], goals: &[Cell]) -> [[i64; 9]; 8] {
    let mut counts = [[0i64; 9]; 8];
    for (&cell, &goal) in board.iter().zip(goals) {
        if is_counted(cell) {
            let column = if cell & ALIVE != 0 {
                color_index(cell)
            } else {
                8
            };
            counts[color_index(goal)][column] += 1;
        }
    }
    counts
}

fn table_dot(table: &PointsTable, counts: &[[i64; 9]; 8]) -> i64 {
    let mut total = 0;
    for g in 0..8 {
        for c in 0..9 {
            total += table[g][c] * counts[g][c];
        }
    }
    total
}

/// What one cell contributes to Σ table · alive_counts.
#[inline]
pub fn cell_points(table: &PointsTable, cell: Cell, goal: Cell) -> i64 {
    if !is_counted(cell) {
        return 0;
    }
    let column = if cell & ALIVE != 0 {
        color_index(cell)
    } else {
        8
    };
    table[color_index(goal)][column]
}

/// Σ table · alive_counts, computed in one branch-free pass without building the counts.
pub fn raw_points(table: &PointsTable, board: &[Cell], goals: &[Cell]) -> i64 {
    let mut flat = [0i32; 8 * 16];
    for g in 0..8 {
        for c in 0..9 {
            flat[g * 16 + c] = table[g][c] as i32;
        }
    }
    let mut total = 0i32;
    for (&cell, &goal) in board.iter().zip(goals) {
        let counted = (cell & FROZEN == 0) | (cell & (DESTRUCTIBLE | PUSHABLE | PULLABLE) != 0);
        let column = if cell & ALIVE != 0 {
            color_index(cell)
        } else {
            8
        };
        total += flat[color_index(goal) * 16 + column] * counted as i32;
    }
    total as i64
}

/// `initial_available_points` for one table.
pub fn available_points(table: &PointsTable, counts: &[[i64; 9]; 8], colors: &[bool; 9]) -> i64 {
    let mut best_total = 0;
    for g in 0..8 {
        let best = (0..9)
            .map(|c| table[g][c] * colors[c] as i64)
            .max()
            .unwrap_or(0);
        best_total += best * counts[g].iter().sum::<i64>();
    }
    best_total - table_dot(table, counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    // The incrementally kept point totals must equal a full recount after every step.
    #[test]
    fn cached_points_match_a_full_recount() {
        let mut gen = Pcg64::from_seed(3);
        for trial in 0..10 {
            let (h, w) = (8 + gen.choice(10), 8 + gen.choice(10));
            let mut board: Vec<Cell> = (0..h * w)
                .map(|_| match gen.choice(8) {
                    0 => LIFE | ((gen.choice(8) as Cell) << 9),
                    1 => CRATE,
                    2 => WALL,
                    3 if trial % 2 == 0 => SPAWNER | COLOR_R | COLOR_G,
                    _ => EMPTY,
                })
                .collect();
            board[0] = PROCGEN_AGENT;
            board[h * w / 2] = LEVEL_EXIT;
            let goals: Vec<Cell> = (0..h * w).map(|_| (gen.choice(8) as Cell) << 9).collect();
            let level = Level {
                height: h,
                width: w,
                board,
                goals,
                agent_locs: vec![[0, 0]],
                agent_names: vec!["agent0".into()],
                points_tables: vec![AGENT0_POINTS_TABLE],
                min_performance: 0.5,
                spawn_prob: 0.3,
                points_on_level_exit: 1.0,
                orientation: Some(1),
            };
            let mut game = Game::new(level, Pcg64::from_seed(trial)).unwrap();
            for _ in 0..200 {
                let action = Action::from_index(gen.choice(9) as i64).unwrap();
                game.step(&[action]);
                let cached = game.raw_points.clone();
                game.refresh_points();
                assert_eq!(cached, game.raw_points);
            }
        }
    }

    #[test]
    fn agent0_table_differs_only_in_blue_white() {
        assert_eq!(AGENT0_POINTS_TABLE[4][7], 0);
        assert_eq!(DEFAULT_POINTS_TABLE[4][7], 3);
    }
}
