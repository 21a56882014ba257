//! Bit-parallel life rule: per-row bit masks of the flags the rule reads, updated in place
//! as cells change, so one board update costs a few dozen word operations per row plus the
//! cells that actually change (SafeLife's C `advance_board`, computed 64 cells at a time).

use crate::cell::*;
use crate::procgen::grid::around;
use crate::rng::Pcg64;

/// The widest board the bit planes hold (one `u64` per row).
pub const MAX_WIDTH: usize = 64;

/// Per-row masks of the five flags the life rule reads.
#[derive(Clone, Debug, Default)]
pub struct Planes {
    height: usize,
    width: usize,
    alive: Vec<u64>,
    frozen: Vec<u64>,
    preserving: Vec<u64>,
    inhibiting: Vec<u64>,
    spawning: Vec<u64>,
    // Per-row horizontal sums and ORs, recomputed each update.
    sum_lo: Vec<u64>,
    sum_hi: Vec<u64>,
    any_p: Vec<u64>,
    any_i: Vec<u64>,
    any_s: Vec<u64>,
}

impl Planes {
    /// Whether the planes describe a board of this shape.
    pub fn fits(&self, height: usize, width: usize) -> bool {
        self.height == height && self.width == width && self.alive.len() == height
    }

    /// Rebuilds every plane from the board.
    pub fn rebuild(&mut self, board: &[Cell], height: usize, width: usize) {
        debug_assert!(width <= MAX_WIDTH);
        self.height = height;
        self.width = width;
        for plane in [
            &mut self.alive,
            &mut self.frozen,
            &mut self.preserving,
            &mut self.inhibiting,
            &mut self.spawning,
        ] {
            plane.clear();
            plane.resize(height, 0);
        }
        for (i, &cell) in board.iter().enumerate() {
            self.set(i, cell);
        }
    }

    /// Records cell `index`'s new value.
    #[inline]
    pub fn set(&mut self, index: usize, cell: Cell) {
        let (r, c) = (index / self.width, index % self.width);
        let bit = 1u64 << c;
        let assign = |plane: &mut Vec<u64>, on: bool| {
            if on {
                plane[r] |= bit;
            } else {
                plane[r] &= !bit;
            }
        };
        assign(&mut self.alive, cell & ALIVE != 0);
        assign(&mut self.frozen, cell & FROZEN != 0);
        assign(&mut self.preserving, cell & PRESERVING != 0);
        assign(&mut self.inhibiting, cell & INHIBITING != 0);
        assign(&mut self.spawning, cell & SPAWNING != 0);
    }

    /// One update of the board the planes describe: appends `(index, new value)` of every
    /// changing cell to `pending`, row-major, drawing one double per spawn candidate in that
    /// order. Neither the board nor the planes change here.
    pub fn update(
        &mut self,
        board: &[Cell],
        threshold: f64,
        rng: &mut Pcg64,
        pending: &mut Vec<(u32, Cell)>,
    ) {
        let (h, w) = (self.height, self.width);
        let full = if w == 64 { u64::MAX } else { (1u64 << w) - 1 };
        // Neighbours on a torus row: rotate within the row's `w` bits. On rows of one or two
        // cells the rotations repeat cells, which is how the C code counts them too.
        let left = |x: u64| ((x << 1) | (x >> (w - 1))) & full;
        let right = |x: u64| ((x >> 1) | (x << (w - 1))) & full;
        for plane in [
            &mut self.sum_lo,
            &mut self.sum_hi,
            &mut self.any_p,
            &mut self.any_i,
            &mut self.any_s,
        ] {
            plane.resize(h, 0);
        }
        for r in 0..h {
            let a = self.alive[r];
            let (l, m, rr) = (left(a), a, right(a));
            self.sum_lo[r] = l ^ m ^ rr;
            self.sum_hi[r] = (l & m) | (l & rr) | (m & rr);
            let p = self.preserving[r];
            self.any_p[r] = p | left(p) | right(p);
            let i = self.inhibiting[r];
            self.any_i[r] = i | left(i) | right(i);
            let s = self.spawning[r];
            self.any_s[r] = s | left(s) | right(s);
        }
        for r in 0..h {
            let up = if r == 0 { h - 1 } else { r - 1 };
            let down = if r + 1 == h { 0 } else { r + 1 };
            // Bit-sliced sum of three 2-bit row sums: the live count of each 3x3 block.
            let (a0, a1) = (self.sum_lo[up], self.sum_hi[up]);
            let (b0, b1) = (self.sum_lo[r], self.sum_hi[r]);
            let (c0, c1) = (self.sum_lo[down], self.sum_hi[down]);
            let s0 = a0 ^ b0;
            let k0 = a0 & b0;
            let s1 = a1 ^ b1 ^ k0;
            let s2 = (a1 & b1) | (k0 & (a1 ^ b1));
            let t0 = s0 ^ c0;
            let q0 = s0 & c0;
            let t1 = s1 ^ c1 ^ q0;
            let q1 = (s1 & c1) | (q0 & (s1 ^ c1));
            let t2 = s2 ^ q1;
            let t3 = s2 & q1;
            let three = t0 & t1 & !t2 & !t3;
            let four = !t0 & !t1 & t2 & !t3;
            let any_p = self.any_p[up] | self.any_p[r] | self.any_p[down];
            let any_i = self.any_i[up] | self.any_i[r] | self.any_i[down];
            let any_s = self.any_s[up] | self.any_s[r] | self.any_s[down];
            let alive = self.alive[r];
            let frozen = self.frozen[r];
            let deaths = alive & !frozen & !any_p & !(three | four);
            let open_dead = !alive & !frozen & !any_i & full;
            let births = open_dead & three;
            let candidates = open_dead & !three & any_s;
            let mut work = deaths | births | candidates;
            while work != 0 {
                let c = work.trailing_zeros() as usize;
                let bit = 1u64 << c;
                work &= work - 1;
                let index = r * w + c;
                if deaths & bit != 0 {
                    pending.push((index as u32, EMPTY));
                } else if births & bit != 0 {
                    let (colors, destructible) = newborn_bits(board, h, w, r, c);
                    let new_cell = ALIVE | colors | if destructible { DESTRUCTIBLE } else { 0 };
                    pending.push((index as u32, new_cell));
                } else if rng.next_f64() < threshold {
                    let (colors, _) = newborn_bits(board, h, w, r, c);
                    pending.push((index as u32, ALIVE | DESTRUCTIBLE | colors));
                }
            }
        }
    }
}

// Colour bits set in at least two live block cells or on any spawner, and whether at least
// two live cells carry destructible or exit (the C code folds bit 8 onto bit 3).
pub(crate) fn newborn_bits(
    board: &[Cell],
    height: usize,
    width: usize,
    row: usize,
    col: usize,
) -> (Cell, bool) {
    let mut counts = [0u8; 3];
    let mut destructible_count = 0u8;
    let mut spawner_colors: Cell = 0;
    let cols = around(col, width);
    for r in around(row, height) {
        for c in cols {
            let cell = board[r * width + c];
            if cell & ALIVE != 0 {
                counts[0] += ((cell & COLOR_R) != 0) as u8;
                counts[1] += ((cell & COLOR_G) != 0) as u8;
                counts[2] += ((cell & COLOR_B) != 0) as u8;
                destructible_count += ((cell & (DESTRUCTIBLE | EXIT)) != 0) as u8;
            }
            if cell & SPAWNING != 0 {
                spawner_colors |= cell & COLORS;
            }
        }
    }
    let mut colors = spawner_colors;
    for (count, bit) in counts.into_iter().zip([COLOR_R, COLOR_G, COLOR_B]) {
        if count >= 2 {
            colors |= bit;
        }
    }
    (colors, destructible_count >= 2)
}
