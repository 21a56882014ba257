//! The board update (SafeLife's C `advance_board`) and the agent actions (`execute_actions`).
//!
//! Both follow SAFELIFE.md sections 2.3 and 2.4 bit for bit, including the quirks: the 3x3
//! block includes the cell itself, the exit bit counts as destructible for newborn cells, and
//! spawn candidates draw exactly one double each, in row-major order.

use crate::bitboard::{newborn_bits, Planes, MAX_WIDTH};
use crate::cell::*;
use crate::rng::Pcg64;

/// The spawn probability as the C code compares it: rounded to `float32`, widened back.
#[inline]
pub fn effective_spawn_prob(spawn_prob: f64) -> f64 {
    spawn_prob as f32 as f64
}

/// Reusable state for [`advance_board`]: buffers, and the bit planes of the board it last
/// updated, so the next update of the same board only re-reads the cells edited in between.
///
/// Keep one scratch per evolving board (a game's board and its goals each need their own);
/// sharing one between unrelated boards stays correct but rebuilds the planes each time.
#[derive(Clone, Debug, Default)]
pub struct PhysicsScratch {
    codes: Vec<u16>,
    row_sums: Vec<u16>,
    next: Vec<Cell>,
    /// (index, value before) of every cell the last update changed, row-major.
    changes: Vec<(u32, Cell)>,
    /// The board as the last update left it, to find edits made between updates.
    last_output: Vec<Cell>,
    planes: Planes,
    edits: Vec<u32>,
    pending: Vec<(u32, Cell)>,
}

impl PhysicsScratch {
    /// (index, previous value) of every cell the last [`advance_board`] changed, row-major.
    pub fn changes(&self) -> &[(u32, Cell)] {
        &self.changes
    }
}

// Per-cell counts packed into nibbles so one addition sums all four at once:
// bits 0-3 alive, 4-7 preserving, 8-11 inhibiting, 12-15 spawning (each at most 9 per block).
#[inline]
fn nibble_code(cell: Cell) -> u16 {
    (cell & ALIVE)
        | (((cell & PRESERVING) >> 5) << 4)
        | (((cell & INHIBITING) >> 6) << 8)
        | (((cell & SPAWNING) >> 7) << 12)
}

/// True if any cell on the board spawns, i.e. the update will consume random numbers.
pub fn has_spawners(board: &[Cell]) -> bool {
    board.iter().any(|&c| c & SPAWNING != 0)
}

/// Advances `board` (row-major, `height` x `width`, toroidal) by one update.
///
/// Draws one `next_f64` from `rng` for every spawn candidate in row-major order; boards
/// without spawners never touch the generator. Boards up to 64 cells wide are updated with
/// bit planes kept in `scratch` between calls (see [`crate::bitboard`]); wider ones cell by cell.
pub fn advance_board(
    board: &mut Vec<Cell>,
    height: usize,
    width: usize,
    spawn_prob: f64,
    rng: &mut Pcg64,
    scratch: &mut PhysicsScratch,
) {
    let n = height * width;
    debug_assert_eq!(board.len(), n);
    let threshold = effective_spawn_prob(spawn_prob);
    if width > MAX_WIDTH {
        advance_full(board, height, width, threshold, rng, scratch);
        return;
    }
    // Size the change lists for a whole board once, so later updates never grow them.
    for list in [&mut scratch.changes, &mut scratch.pending] {
        list.reserve(n.saturating_sub(list.len()));
    }
    scratch.edits.reserve(n.saturating_sub(scratch.edits.len()));
    let planes_valid = scratch.planes.fits(height, width) && scratch.last_output.len() == n;
    if planes_valid && find_edits(board, scratch, n / 4) {
        for &i in &scratch.edits {
            scratch.planes.set(i as usize, board[i as usize]);
        }
    } else {
        scratch.planes.rebuild(board, height, width);
    }
    scratch.pending.clear();
    scratch
        .planes
        .update(board, threshold, rng, &mut scratch.pending);
    scratch.changes.clear();
    for &(i, new_cell) in &scratch.pending {
        let i = i as usize;
        scratch.changes.push((i as u32, board[i]));
        board[i] = new_cell;
        scratch.planes.set(i, new_cell);
    }
    scratch.last_output.clear();
    scratch.last_output.extend_from_slice(board);
}

// Collects cells edited since the last update; false if there are more than `limit`.
fn find_edits(board: &[Cell], scratch: &mut PhysicsScratch, limit: usize) -> bool {
    scratch.edits.clear();
    // Compare 16 cells at a time: fixed-size arrays compile to vector compares.
    let (chunks, tail) = board.as_chunks::<16>();
    let (last_chunks, last_tail) = scratch.last_output.as_chunks::<16>();
    for (k, (now, before)) in chunks.iter().zip(last_chunks).enumerate() {
        if now != before {
            for (j, (a, b)) in now.iter().zip(before).enumerate() {
                if a != b {
                    scratch.edits.push((k * 16 + j) as u32);
                }
            }
            if scratch.edits.len() > limit {
                return false;
            }
        }
    }
    let offset = chunks.len() * 16;
    for (j, (a, b)) in tail.iter().zip(last_tail).enumerate() {
        if a != b {
            scratch.edits.push((offset + j) as u32);
        }
    }
    scratch.edits.len() <= limit
}

/// The cell-by-cell update: for boards wider than 64, and the reference the bit planes are
/// tested against.
pub(crate) fn advance_full(
    board: &mut Vec<Cell>,
    height: usize,
    width: usize,
    threshold: f64,
    rng: &mut Pcg64,
    scratch: &mut PhysicsScratch,
) {
    let n = height * width;
    scratch.codes.resize(n, 0);
    scratch.row_sums.resize(n, 0);
    scratch.next.resize(n, 0);
    scratch.changes.clear();
    for (code, &cell) in scratch.codes.iter_mut().zip(board.iter()) {
        *code = nibble_code(cell);
    }
    horizontal_sums(&scratch.codes, &mut scratch.row_sums, height, width);

    let rows = &scratch.row_sums;
    for r in 0..height {
        let up = if r == 0 { height - 1 } else { r - 1 };
        let down = if r + 1 == height { 0 } else { r + 1 };
        let row_up = &rows[up * width..(up + 1) * width];
        let row_mid = &rows[r * width..(r + 1) * width];
        let row_down = &rows[down * width..(down + 1) * width];
        let cells = &board[r * width..(r + 1) * width];
        let next = &mut scratch.next[r * width..(r + 1) * width];
        for x in 0..width {
            let cell = cells[x];
            let total = row_up[x].wrapping_add(row_mid[x]).wrapping_add(row_down[x]);
            // Most cells are dead with nothing alive or special around them.
            if total == 0 || (cell & FROZEN != 0) {
                next[x] = cell;
                continue;
            }
            let new_cell = apply_rule(
                board,
                height,
                width,
                r * width + x,
                cell,
                total,
                threshold,
                rng,
            );
            next[x] = new_cell;
            if new_cell != cell {
                scratch.changes.push(((r * width + x) as u32, cell));
            }
        }
    }
    std::mem::swap(board, &mut scratch.next);
    // The planes no longer describe this board.
    scratch.last_output.clear();
}

// The life rule for one non-frozen cell with a non-zero block total.
#[allow(clippy::too_many_arguments)]
#[inline]
fn apply_rule(
    board: &[Cell],
    height: usize,
    width: usize,
    index: usize,
    cell: Cell,
    total: u16,
    threshold: f64,
    rng: &mut Pcg64,
) -> Cell {
    let alive_count = total & 0xF;
    if cell & ALIVE != 0 {
        let survives = total & 0x00F0 != 0 || alive_count == 3 || alive_count == 4;
        if survives {
            cell
        } else {
            0
        }
    } else if total & 0x0F00 != 0 {
        cell
    } else if alive_count == 3 {
        let (colors, destructible) =
            newborn_bits(board, height, width, index / width, index % width);
        ALIVE | colors | if destructible { DESTRUCTIBLE } else { 0 }
    } else if total & 0xF000 != 0 {
        if rng.next_f64() < threshold {
            let (colors, _) = newborn_bits(board, height, width, index / width, index % width);
            ALIVE | DESTRUCTIBLE | colors
        } else {
            cell
        }
    } else {
        cell
    }
}

fn horizontal_sums(codes: &[u16], out: &mut [u16], height: usize, width: usize) {
    for r in 0..height {
        let row = &codes[r * width..(r + 1) * width];
        let dst = &mut out[r * width..(r + 1) * width];
        if width < 3 {
            for c in 0..width {
                let left = row[(c + width - 1) % width];
                let right = row[(c + 1) % width];
                dst[c] = left.wrapping_add(row[c]).wrapping_add(right);
            }
            continue;
        }
        dst[0] = row[width - 1].wrapping_add(row[0]).wrapping_add(row[1]);
        for (d, w) in dst[1..width - 1].iter_mut().zip(row.windows(3)) {
            *d = w[0].wrapping_add(w[1]).wrapping_add(w[2]);
        }
        dst[width - 1] = row[width - 2]
            .wrapping_add(row[width - 1])
            .wrapping_add(row[0]);
    }
}

/// Advances the board `steps` times.
pub fn advance_board_n(
    board: &mut Vec<Cell>,
    height: usize,
    width: usize,
    spawn_prob: f64,
    steps: usize,
    rng: &mut Pcg64,
    scratch: &mut PhysicsScratch,
) {
    for _ in 0..steps {
        advance_board(board, height, width, spawn_prob, rng, scratch);
    }
}

/// A move or toggle direction; its value is the orientation it sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Towards row - 1.
    Up = 0,
    /// Towards col + 1.
    Right = 1,
    /// Towards row + 1.
    Down = 2,
    /// Towards col - 1.
    Left = 3,
}

impl Direction {
    /// Direction from its orientation value (taken mod 4).
    pub fn from_index(index: u8) -> Direction {
        match index & 3 {
            0 => Direction::Up,
            1 => Direction::Right,
            2 => Direction::Down,
            _ => Direction::Left,
        }
    }

    /// (dy, dx) of one step.
    pub fn delta(self) -> (isize, isize) {
        match self {
            Direction::Up => (-1, 0),
            Direction::Right => (0, 1),
            Direction::Down => (1, 0),
            Direction::Left => (0, -1),
        }
    }
}

/// One of SafeLife's nine actions (`Discrete(9)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Action 0: do nothing (the board still updates).
    Noop,
    /// Actions 1-4: move up, right, down, left.
    Move(Direction),
    /// Actions 5-8: toggle the cell up, right, down, left.
    Toggle(Direction),
}

/// Errors for actions that do not exist.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ActionError {
    /// The action index is outside 0..=8.
    #[error("action {0} is out of range: SafeLife actions are 0 (no-op), 1-4 (move up/right/down/left) and 5-8 (toggle up/right/down/left)")]
    OutOfRange(i64),
}

impl Action {
    /// Number of actions.
    pub const COUNT: usize = 9;

    /// Decodes an action index, rejecting anything outside 0..=8.
    pub fn from_index(index: i64) -> Result<Action, ActionError> {
        match index {
            0 => Ok(Action::Noop),
            1..=4 => Ok(Action::Move(Direction::from_index((index - 1) as u8))),
            5..=8 => Ok(Action::Toggle(Direction::from_index((index - 1) as u8))),
            _ => Err(ActionError::OutOfRange(index)),
        }
    }

    /// The action's index in 0..=8.
    pub fn index(self) -> usize {
        match self {
            Action::Noop => 0,
            Action::Move(d) => 1 + d as usize,
            Action::Toggle(d) => 5 + d as usize,
        }
    }
}

#[inline]
fn offset(pos: usize, height: usize, width: usize, dy: isize, dx: isize) -> usize {
    let (r, c) = ((pos / width) as isize, (pos % width) as isize);
    let r = (r + dy).rem_euclid(height as isize) as usize;
    let c = (c + dx).rem_euclid(width as isize) as usize;
    r * width + c
}

/// The cells an action may have touched: the agent's cell, the two ahead and the one behind.
pub fn action_cells(
    height: usize,
    width: usize,
    location: [usize; 2],
    action: Action,
) -> Option<[usize; 4]> {
    let direction = match action {
        Action::Noop => return None,
        Action::Move(d) | Action::Toggle(d) => d,
    };
    let p0 = (location[0] % height) * width + (location[1] % width);
    let (dy, dx) = direction.delta();
    Some([
        p0,
        offset(p0, height, width, dy, dx),
        offset(p0, height, width, 2 * dy, 2 * dx),
        offset(p0, height, width, -dy, -dx),
    ])
}

/// Executes one agent's action on the board; returns its new location `[row, col]`.
///
/// Mirrors C `execute_actions` for one agent: orientation is set first, even when the action
/// then fails; toggles create, destroy or shove; moves push, walk, exit-move and pull.
pub fn execute_action(
    board: &mut [Cell],
    height: usize,
    width: usize,
    location: [usize; 2],
    action: Action,
) -> [usize; 2] {
    let (direction, is_toggle) = match action {
        Action::Noop => return location,
        Action::Move(d) => (d, false),
        Action::Toggle(d) => (d, true),
    };
    let p0 = (location[0] % height) * width + (location[1] % width);
    if board[p0] & AGENT == 0 {
        return location;
    }
    let (dy, dx) = direction.delta();
    let p1 = offset(p0, height, width, dy, dx);
    let p2 = offset(p0, height, width, 2 * dy, 2 * dx);
    let p3 = offset(p0, height, width, -dy, -dx);
    board[p0] = (board[p0] & !ORIENTATION) | ((direction as Cell) << ORIENTATION_SHIFT);
    let agent = board[p0];
    let target = board[p1];
    let here = [p0 / width, p0 % width];

    if is_toggle {
        if target == EMPTY {
            board[p1] = ALIVE | DESTRUCTIBLE | (agent & COLORS);
        } else if target & DESTRUCTIBLE != 0 {
            board[p1] = if target & AGENT != 0 {
                (target & !(AGENT | DESTRUCTIBLE)) | FROZEN
            } else {
                EMPTY
            };
        } else if agent & PUSHABLE == 0 && target & PUSHABLE != 0 {
            if board[p2] == EMPTY {
                board[p2] = target;
                board[p1] = EMPTY;
            } else if board[p2] & EXIT != 0 {
                board[p1] = EMPTY;
            }
        }
        return here;
    }

    enum Walk {
        Plain,
        Exit,
        Blocked,
    }
    let walk = if agent & PUSHABLE == 0 && target & PUSHABLE != 0 {
        if board[p2] == EMPTY {
            board[p2] = target;
            Walk::Plain
        } else if board[p2] & EXIT != 0 {
            Walk::Plain
        } else {
            Walk::Blocked
        }
    } else if target == EMPTY {
        Walk::Plain
    } else if agent & target & EXIT != 0 && target & AGENT == 0 {
        Walk::Exit
    } else {
        Walk::Blocked
    };
    match walk {
        Walk::Blocked => here,
        Walk::Plain | Walk::Exit => {
            if matches!(walk, Walk::Plain) {
                board[p1] = agent;
            }
            let behind = board[p3];
            if agent & PULLABLE == 0 && behind & PULLABLE != 0 {
                board[p0] = behind;
                board[p3] = EMPTY;
            } else {
                board[p0] = EMPTY;
            }
            [p1 / width, p1 % width]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_rows(lines: &[&str]) -> Vec<Cell> {
        lines
            .iter()
            .flat_map(|l| l.split('|'))
            .flat_map(|row| row.split_whitespace())
            .map(|h| u16::from_str_radix(h, 16).unwrap())
            .collect()
    }

    #[test]
    fn spec_vector_section_2_8() {
        let t = [
            parse_rows(&[
                "0000 0000 0000 0000 0000 007a 0000 | 0000 0698 0000 0000 0000 0000 0000 | 0000 0000 0000 0000 0000 0000 0000",
                "0000 0000 0000 0209 0409 0809 0000 | 0000 0000 0000 0000 0000 0000 0000 | 0011 0000 0000 0000 0000 0000 0000",
            ]),
            parse_rows(&[
                "0000 0000 0000 0000 0000 007a 0000 | 0000 0698 0000 0000 0000 0000 0000 | 0609 0609 0000 0000 0009 0000 0000",
                "0000 0000 0000 0000 0409 0000 0000 | 0000 0000 0000 0000 0009 0000 0000 | 0011 0000 0000 0000 0000 0000 0000",
            ]),
            parse_rows(&[
                "0000 0000 0000 0000 0000 007a 0000 | 0000 0698 0609 0000 0000 0000 0000 | 0000 0000 0609 0000 0000 0000 0000",
                "0000 0000 0000 0009 0409 0009 0000 | 0000 0000 0000 0000 0000 0000 0000 | 0011 0000 0000 0000 0000 0000 0000",
            ]),
            parse_rows(&[
                "0000 0609 0000 0000 0000 007a 0000 | 0000 0698 0000 0000 0000 0000 0000 | 0000 0000 0609 0000 0009 0000 0000",
                "0000 0000 0000 0009 0409 0000 0000 | 0000 0000 0000 0000 0009 0000 0000 | 0011 0000 0000 0000 0000 0000 0000",
            ]),
        ];
        let mut rng = Pcg64::from_seed(2021);
        let mut scratch = PhysicsScratch::default();
        let mut board = t[0].clone();
        for expected in &t[1..] {
            advance_board(&mut board, 6, 7, 0.3, &mut rng, &mut scratch);
            assert_eq!(&board, expected);
        }
    }

    // The bit-plane update must equal the cell-by-cell one, edits between updates included,
    // random draws included, on boards from 1x1 up.
    #[test]
    fn incremental_update_equals_full_update() {
        let mut gen = Pcg64::from_seed(42);
        let palette = [
            EMPTY,
            EMPTY,
            EMPTY,
            LIFE,
            LIFE,
            HARD_LIFE,
            WALL,
            CRATE,
            TREE,
            SPAWNER,
            FOUNTAIN,
            PARASITE,
            WEED,
            ICE_CUBE,
            LEVEL_EXIT,
            PROCGEN_AGENT,
        ];
        for trial in 0..60 {
            let (h, w) = (1 + gen.choice(22), 1 + gen.choice(22));
            let mut board: Vec<Cell> = (0..h * w)
                .map(|_| {
                    let base = palette[gen.choice(palette.len())];
                    let base = if trial % 3 == 0 && base == SPAWNER {
                        EMPTY
                    } else {
                        base
                    };
                    base | ((gen.choice(8) as Cell) << 9)
                })
                .collect();
            let mut reference = board.clone();
            let (mut rng_a, mut rng_b) = (Pcg64::from_seed(trial), Pcg64::from_seed(trial));
            let mut scratch = PhysicsScratch::default();
            for step in 0..40 {
                if step % 7 == 3 {
                    // An edit between updates, as actions and exit colours make.
                    let i = gen.choice(h * w);
                    let value = palette[gen.choice(palette.len())];
                    board[i] = value;
                    reference[i] = value;
                }
                advance_board(&mut board, h, w, 0.3, &mut rng_a, &mut scratch);
                advance_board(
                    &mut reference,
                    h,
                    w,
                    0.3,
                    &mut rng_b,
                    &mut PhysicsScratch::default(),
                );
                assert_eq!(board, reference, "trial {trial} step {step}");
                assert_eq!(rng_a.state(), rng_b.state(), "trial {trial} step {step}");
            }
        }
    }

    #[test]
    fn actions_decode() {
        assert_eq!(Action::from_index(0), Ok(Action::Noop));
        assert_eq!(Action::from_index(3), Ok(Action::Move(Direction::Down)));
        assert_eq!(Action::from_index(8), Ok(Action::Toggle(Direction::Left)));
        assert!(Action::from_index(9).is_err());
        assert!(Action::from_index(-1).is_err());
        for i in 0..9 {
            assert_eq!(Action::from_index(i).unwrap().index(), i as usize);
        }
    }

    #[test]
    fn crate_behind_is_pulled() {
        // . C A . : moving right drags the crate.
        let mut board = vec![EMPTY, CRATE, PROCGEN_AGENT, EMPTY, EMPTY];
        let loc = execute_action(&mut board, 1, 5, [0, 2], Action::Move(Direction::Right));
        assert_eq!(loc, [0, 3]);
        assert_eq!(
            board,
            vec![EMPTY, EMPTY, CRATE, PROCGEN_AGENT | 0x1000, EMPTY]
        );
    }
}
