//! `gen_pattern`: SafeLife's annealing search for still lifes and oscillators, and the Python
//! wrapper's retries (`_gen_pattern`).
//!
//! The search keeps `depth` time slices of the board. Each iteration picks a cell (one that
//! violates the life rule if any, else an unused seed, else any free cell), tries every other
//! cell type on each free cell of the surrounding (2·depth+1)² square, scores each trial by the
//! change in rule violations and oscillating cells plus a per-type penalty, and applies one
//! trial drawn from the Boltzmann weights. All randomness comes from the caller's generator:
//! `random_int` (masked 32-bit rejection) to pick the cell and one double to pick the trial.
//!
//! The fast paths change no result: still-life trials are scored from the 5x5 patch around
//! the picked cell ([`still`]), two-slice trials from bit planes of the region around it
//! ([`region`]) or, near cells the simplified rule does not describe, by making and undoing
//! each trial. Boards narrower than a trial's window take the plain path.

use crate::{
    cell::{Cell, ALIVE, DESTRUCTIBLE, FROZEN},
    physics::{advance_board, PhysicsScratch},
    rng::Pcg64,
};

use super::grid::Shape;

mod exp_cache;
mod region;
mod still;
#[cfg(test)]
pub(super) mod tests;

use exp_cache::ExpCache;
use region::{Region, RowPlanes, SPAN};
use still::StillScore;

/// `gen_mask` bit: the search may change this cell.
pub const NEW_CELL: i32 = 1;
/// `gen_mask` bit: this cell may oscillate.
pub const CAN_OSCILLATE: i32 = 2;
/// `gen_mask` bit: rule violations here must be resolved.
pub const INCLUDE_VIOLATIONS: i32 = 4;

/// The four cell types the search places, by type index (alive bit << 1 | frozen bit).
const CELL_TYPES: [Cell; 4] = [0, FROZEN, ALIVE | DESTRUCTIBLE, FROZEN | ALIVE];

/// The C default `max_iter`, relative to free area times depth.
const REL_MAX_ITER: f64 = 40.0;

/// Retries `_gen_pattern` allows before giving up and keeping the board unchanged.
const NUM_RETRIES: u32 = 10;

/// What one `gen_pattern` call receives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchParams {
    /// Number of time slices (the oscillation period searched for).
    pub depth: usize,
    /// Fraction of the free area that must be non-empty.
    pub min_fill: f64,
    /// Annealing temperature.
    pub temperature: f64,
    /// Reward per oscillating cell.
    pub osc_bonus: f64,
    /// (penalty at zero density, at full density) of walls, live cells and trees.
    pub wall: [f64; 2],
    /// See `wall`.
    pub alive: [f64; 2],
    /// See `wall`.
    pub tree: [f64; 2],
}

#[inline]
fn type_index(cell: Cell) -> usize {
    (((cell & ALIVE) << 1) | ((cell & FROZEN) >> 4)) as usize
}

/// Whether the simplified life step from `src` (with `n` live cells in its 3x3 block, itself
/// included) disagrees with `dst`.
#[inline]
fn violates(src: Cell, dst: Cell, n: i32) -> bool {
    if src & FROZEN != 0 {
        return src != dst;
    }
    next_alive(src, n) != (dst & ALIVE)
}

/// Alive bit after the simplified step of a non-frozen cell: live cells stay alive with 3 or
/// 4 live cells in their block (itself included), dead cells are born with exactly 3.
#[inline]
const fn next_alive(src: Cell, n: i32) -> Cell {
    const BY_ALIVE: [u32; 2] = [1 << 3, (1 << 3) | (1 << 4)];
    ((BY_ALIVE[(src & ALIVE) as usize] >> (n as u32 & 31)) & 1) as Cell
}

/// The simplified life step the search re-evolves later slices with: frozen cells stay,
/// live cells survive with 3 or 4 live cells in their block, dead cells become bare `ALIVE`
/// with exactly 3.
#[inline]
fn simple_step(src: Cell, n: i32) -> Cell {
    if src & FROZEN != 0 {
        return src;
    }
    match (src & ALIVE, next_alive(src, n)) {
        (0, 0) => src,
        (0, _) => ALIVE,
        (_, 0) => 0,
        _ => src,
    }
}

/// SafeLife's `iset`: a permutation of all cells whose first `size` entries are the members.
struct IndexSet {
    set: Vec<u32>,
    pos: Vec<u32>,
    size: usize,
}

impl IndexSet {
    fn new(cells: usize) -> Self {
        IndexSet {
            set: (0..cells as u32).collect(),
            pos: (0..cells as u32).collect(),
            size: 0,
        }
    }

    #[inline]
    fn add(&mut self, value: usize) {
        let k = self.pos[value] as usize;
        if k >= self.size {
            let displaced = self.set[self.size];
            self.set[self.size] = value as u32;
            self.pos[value] = self.size as u32;
            self.set[k] = displaced;
            self.pos[displaced as usize] = k as u32;
            self.size += 1;
        }
    }

    #[inline]
    fn discard(&mut self, value: usize) {
        let k = self.pos[value] as usize;
        if k < self.size {
            self.size -= 1;
            let displaced = self.set[self.size];
            self.set[self.size] = value as u32;
            self.pos[value] = self.size as u32;
            self.set[k] = displaced;
            self.pos[displaced as usize] = k as u32;
        }
    }

    // An empty set samples from the whole permutation, as the C code does.
    fn sample(&self, rng: &mut Pcg64) -> usize {
        let high = if self.size > 0 {
            self.size
        } else {
            self.set.len()
        };
        self.set[random_int(rng, high as u32) as usize] as usize
    }
}

/// The C `random_int(high)`: masked rejection on 32-bit draws; the mask is built from `high`
/// itself, so a power of two rejects about half the draws.
fn random_int(rng: &mut Pcg64, high: u32) -> u32 {
    if high == 0 {
        return 0;
    }
    let mut mask = high;
    mask |= mask >> 1;
    mask |= mask >> 2;
    mask |= mask >> 4;
    mask |= mask >> 8;
    mask |= mask >> 16;
    loop {
        let value = rng.next_u32() & mask;
        if value < high {
            return value;
        }
    }
}

/// The search state: all time slices, their live-neighbour counts, and per-cell scores.
struct Search<'a> {
    height: i32,
    width: i32,
    cells: usize,
    depth: usize,
    /// `depth` slices of the board, row-major each.
    layers: Vec<Cell>,
    /// Live cells in each cell's 3x3 block (itself included), per slice.
    neighbors: Vec<i32>,
    /// OR over slices of (alive + 1): 3 means the cell oscillates.
    oscillations: Vec<u8>,
    violations: Vec<i32>,
    mask: &'a [i32],
    /// Wrapped row / column for coordinates in `-WRAP_PAD..size + WRAP_PAD`.
    row_wrap: Vec<u32>,
    col_wrap: Vec<u32>,
    bad: IndexSet,
    /// The 3x3 block of every cell, row by row, wrapped.
    blocks: Vec<[u32; 9]>,
    /// The 5x5 window of every cell, row by row, wrapped (two-slice searches only).
    windows: Vec<[u32; 25]>,
    /// Slice-1 cells that differ from the simplified step of slice 0 (the real physics made
    /// them); the C code fixes them lazily, widening the area of any change that visits them.
    stale: Vec<bool>,
    /// Cells whose stored violation lacks the oscillation term (the initial scores omit it)
    /// until a change refreshes them.
    unscored: Vec<bool>,
    /// Number of cells that are stale or unscored.
    irregular: usize,
    /// Two-slice shortcut without bit planes: the last trial scores of each cell, while
    /// still valid.
    trial_scores: Vec<[(i32, i32); 3]>,
    /// See `trial_scores` (empty when the shortcut is off).
    cached: Vec<bool>,
    /// Two-slice shortcut: row bit planes for the bit-parallel trials (`None`: off).
    planes: Option<RowPlanes>,
    /// One-slice shortcut: each cell's type and live count as one key (empty when off).
    still_keys: Vec<u8>,
}

// The area a change affects grows while the slices disagree with the simplified rule; this
// covers any realistic growth, and `wrap_slow` the rest.
const WRAP_PAD: i32 = 64;

#[derive(Clone, Copy)]
struct Bounds {
    r1: i32,
    c1: i32,
    r2: i32,
    c2: i32,
}

impl<'a> Search<'a> {
    #[inline]
    fn index(&self, r: i32, c: i32) -> usize {
        let (rr, cc) = self.wrap(r, c);
        (rr * self.width as u32 + cc) as usize
    }

    #[inline(always)]
    fn wrap(&self, r: i32, c: i32) -> (u32, u32) {
        let rr = if (-WRAP_PAD..self.height + WRAP_PAD).contains(&r) {
            self.row_wrap[(r + WRAP_PAD) as usize]
        } else {
            r.rem_euclid(self.height) as u32
        };
        let cc = if (-WRAP_PAD..self.width + WRAP_PAD).contains(&c) {
            self.col_wrap[(c + WRAP_PAD) as usize]
        } else {
            c.rem_euclid(self.width) as u32
        };
        (rr, cc)
    }

    // Sets one cell of one slice; 0: unchanged, 1: changed but not its alive bit, 2: alive
    // bit flipped (the block's neighbour counts follow).
    #[inline]
    fn set_cell(&mut self, layer: usize, r: i32, c: i32, value: Cell) -> u8 {
        let base = layer * self.cells;
        let (rr, cc) = self.wrap(r, c);
        let i = base + (rr * self.width as u32 + cc) as usize;
        let old = self.layers[i];
        if old == value {
            return 0;
        }
        self.layers[i] = value;
        if let Some(planes) = &mut self.planes {
            let (rr, cc) = (rr as usize, cc as usize);
            if layer == 0 {
                RowPlanes::put(&mut planes.a0, rr, cc, value & ALIVE != 0);
                RowPlanes::put(&mut planes.frozen, rr, cc, value & FROZEN != 0);
            } else {
                RowPlanes::put(&mut planes.a1, rr, cc, value & ALIVE != 0);
            }
        }
        let delta = (value & ALIVE) as i32 - (old & ALIVE) as i32;
        if delta == 0 {
            return 1;
        }
        for dr in -1..=1 {
            for dc in -1..=1 {
                let j = base + self.index(r + dr, c + dc);
                self.neighbors[j] += delta;
            }
        }
        2
    }

    // Puts `value` at (r, c) of slice 0, re-evolves the later slices where they can have
    // changed, and refreshes the scores there. Returns (Δviolations, Δoscillating cells).
    fn swap(&mut self, r: i32, c: i32, value: Cell, track_bad: bool) -> (i32, i32) {
        let mut b = Bounds {
            r1: r,
            c1: c,
            r2: r,
            c2: c,
        };
        match self.set_cell(0, r, c, value) {
            0 => return (0, 0),
            1 => {}
            _ => {
                b.r1 -= 1;
                b.c1 -= 1;
                b.r2 += 1;
                b.c2 += 1;
            }
        }
        for layer in 1..self.depth {
            let mut any = 0u8;
            let prev = (layer - 1) * self.cells;
            // The bounds are read live: a change on the edge widens the rows and columns
            // still to come, as in the C loops.
            let mut rr = b.r1;
            while rr <= b.r2 {
                let mut cc = b.c1;
                while cc <= b.c2 {
                    let i = prev + self.index(rr, cc);
                    let (src, n) = (self.layers[i], self.neighbors[i]);
                    let next = if src & FROZEN != 0 {
                        src
                    } else if src & ALIVE != 0 {
                        if n == 3 || n == 4 {
                            src
                        } else {
                            0
                        }
                    } else if n == 3 {
                        ALIVE
                    } else {
                        src
                    };
                    let changed = self.set_cell(layer, rr, cc, next);
                    if layer == 1 {
                        let j = self.index(rr, cc);
                        self.clear_irregular(j, true);
                    }
                    any |= changed;
                    if changed != 0 {
                        if cc == b.c1 {
                            b.c1 -= 1;
                        }
                        if cc == b.c2 {
                            b.c2 += 1;
                        }
                        if rr == b.r1 {
                            b.r1 -= 1;
                        }
                        if rr == b.r2 {
                            b.r2 += 1;
                        }
                    }
                    cc += 1;
                }
                rr += 1;
            }
            if any == 0 {
                break;
            }
        }

        let last = (self.depth - 1) * self.cells;
        if track_bad && !self.cached.is_empty() {
            // Cached trial scores read the 5x5 window of their cell; all state this change
            // touched lies inside the final bounds.
            for rr in b.r1 - 2..=b.r2 + 2 {
                for cc in b.c1 - 2..=b.c2 + 2 {
                    let i = self.index(rr, cc);
                    self.cached[i] = false;
                }
            }
        }
        let (mut d_viol, mut d_osc) = (0, 0);
        for rr in b.r1..=b.r2 {
            for cc in b.c1..=b.c2 {
                let i = self.index(rr, cc);
                let first = self.layers[i];
                let (osc, mut viol) = if first & FROZEN != 0 {
                    (0u8, 0i32)
                } else {
                    let mut osc = (first & ALIVE) as u8 + 1;
                    for layer in 1..self.depth {
                        osc |= (self.layers[layer * self.cells + i] & ALIVE) as u8 + 1;
                    }
                    let src = self.layers[last + i];
                    (osc, violates(src, first, self.neighbors[last + i]) as i32)
                };
                if osc == 3 && self.mask[i] & CAN_OSCILLATE == 0 {
                    viol += 1;
                }
                d_viol += viol - self.violations[i];
                d_osc += (osc == 3) as i32 - (self.oscillations[i] == 3) as i32;
                self.violations[i] = viol;
                self.oscillations[i] = osc;
                self.clear_irregular(i, false);
                if track_bad {
                    if viol != 0 && self.mask[i] & INCLUDE_VIOLATIONS != 0 {
                        self.bad.add(i);
                    } else {
                        self.bad.discard(i);
                    }
                }
            }
        }
        (d_viol, d_osc)
    }
}

impl Search<'_> {
    #[inline]
    fn clear_irregular(&mut self, i: usize, visited: bool) {
        if self.irregular == 0 {
            return;
        }
        let flag = if visited {
            &mut self.stale[i]
        } else {
            &mut self.unscored[i]
        };
        if *flag {
            *flag = false;
            if !(self.stale[i] || self.unscored[i]) {
                self.irregular -= 1;
                if let Some(planes) = &mut self.planes {
                    let w = self.width as usize;
                    RowPlanes::put(&mut planes.irregular, i / w, i % w, false);
                }
            }
        }
    }

    // Whether the 5x5 window of cell `i` holds only regular cells. Then a change at `i`
    // re-evolves and rescores nothing beyond that window, every cell there already equals
    // what re-evolving and rescoring would give, and a trial can be scored without mutating
    // anything.
    #[inline]
    fn window_is_regular(&self, i: usize) -> bool {
        self.irregular == 0
            || self.windows[i]
                .iter()
                .all(|&j| !(self.stale[j as usize] || self.unscored[j as usize]))
    }

    // Two-slice search: (Δviolations, Δoscillating cells) of putting each of `values` at cell
    // `i` of slice 0, each relative to the current state, with slice 1 re-evolved on the 3x3
    // block. Only valid where `window_is_regular(i)`; equals the C swaps' cumulative deltas
    // there. Only cells whose inputs change are rescored: the changed cell, and the blocks
    // of slice-1 cells whose alive bit flips.
    fn dynamic_trials(&self, i: usize, values: [Cell; 3]) -> [(i32, i32); 3] {
        let n = self.cells;
        let block = &self.blocks[i];
        let window = &self.windows[i];
        let current = self.layers[i];
        let flip = 1 - 2 * (current & ALIVE) as i32;
        // Slice 1 of the block's other cells when the centre's alive bit flips; fresh cells
        // stay as they are when it does not.
        let mut flipped_next = [0 as Cell; 9];
        let mut flip_counts = [0i32; 25];
        let mut flip_touched = 0u32;
        for k in (0..9).filter(|&k| k != 4) {
            let j = block[k] as usize;
            let v = simple_step(self.layers[j], self.neighbors[j] + flip);
            flipped_next[k] = v;
            let f = (v & ALIVE) as i32 - (self.layers[n + j] & ALIVE) as i32;
            if f != 0 {
                flip_touched |= BLOCK_IN_WINDOW_MASK[k];
                for &w in &BLOCK_IN_WINDOW[k] {
                    flip_counts[w as usize] += f;
                }
            }
        }
        let score = |j: usize, first: Cell, second: Cell, d_n: i32| -> (i32, i32) {
            let (osc, mut viol) = if first & FROZEN != 0 {
                (false, 0)
            } else {
                let osc = (first ^ second) & ALIVE != 0;
                (
                    osc,
                    violates(second, first, self.neighbors[n + j] + d_n) as i32,
                )
            };
            if osc && self.mask[j] & CAN_OSCILLATE == 0 {
                viol += 1;
            }
            (
                viol - self.violations[j],
                osc as i32 - (self.oscillations[j] == 3) as i32,
            )
        };
        // The outer ring of the window only sees the neighbours' flips, the same for both
        // trials that flip the centre's alive bit: score it once.
        let mut outer_delta = (0, 0);
        let mut outer = flip_touched & OUTER_RING_MASK;
        while outer != 0 {
            let w = outer.trailing_zeros() as usize;
            outer &= outer - 1;
            let j = window[w] as usize;
            let (dv, dosc) = score(j, self.layers[j], self.layers[n + j], flip_counts[w]);
            outer_delta.0 += dv;
            outer_delta.1 += dosc;
        }

        let mut out = [(0, 0); 3];
        for (slot, &value) in out.iter_mut().zip(&values) {
            let d_alive = (value & ALIVE) as i32 - (current & ALIVE) as i32;
            let centre_next = simple_step(value, self.neighbors[i] + d_alive);
            let centre_flip = (centre_next & ALIVE) as i32 - (self.layers[n + i] & ALIVE) as i32;
            let moved = d_alive != 0;
            let mut ring = if moved {
                flip_touched & BLOCK_RING_MASK
            } else {
                0
            };
            if centre_flip != 0 {
                ring |= BLOCK_RING_MASK;
            }
            let count_at = |w: usize| {
                let base = if moved { flip_counts[w] } else { 0 };
                base + centre_flip
            };
            let (mut d_viol, mut d_osc) = score(i, value, centre_next, count_at(12));
            if moved {
                d_viol += outer_delta.0;
                d_osc += outer_delta.1;
            }
            while ring != 0 {
                let w = ring.trailing_zeros() as usize;
                ring &= ring - 1;
                let k = WINDOW_TO_BLOCK[w] as usize;
                let j = block[k] as usize;
                let second = if moved {
                    flipped_next[k]
                } else {
                    self.layers[n + j]
                };
                let (dv, dosc) = score(j, self.layers[j], second, count_at(w));
                d_viol += dv;
                d_osc += dosc;
            }
            *slot = (d_viol, d_osc);
        }
        out
    }
}

const NOT_IN_BLOCK: u8 = u8::MAX;

// 5x5 window positions (row-major) of the 3x3 block around each cell of the central block:
// block cell k sits at window (k/3 + 1, k%3 + 1).
const BLOCK_IN_WINDOW: [[u8; 9]; 9] = {
    let mut out = [[0u8; 9]; 9];
    let mut k = 0;
    while k < 9 {
        let (br, bc) = (k / 3 + 1, k % 3 + 1);
        let mut m = 0;
        while m < 9 {
            out[k][m] = ((br + m / 3 - 1) * 5 + bc + m % 3 - 1) as u8;
            m += 1;
        }
        k += 1;
    }
    out
};

const BLOCK_IN_WINDOW_MASK: [u32; 9] = {
    let mut out = [0u32; 9];
    let mut k = 0;
    while k < 9 {
        let mut m = 0;
        while m < 9 {
            out[k] |= 1 << BLOCK_IN_WINDOW[k][m];
            m += 1;
        }
        k += 1;
    }
    out
};

// Window positions of the central block, centre excluded.
const BLOCK_RING_MASK: u32 = BLOCK_IN_WINDOW_MASK[4] & !(1 << 12);

// Window positions outside the central block.
const OUTER_RING_MASK: u32 = ((1 << 25) - 1) & !BLOCK_IN_WINDOW_MASK[4];

// Block index of each window position, or NOT_IN_BLOCK.
const WINDOW_TO_BLOCK: [u8; 25] = {
    let mut out = [NOT_IN_BLOCK; 25];
    let mut k = 0;
    while k < 9 {
        out[(k / 3 + 1) * 5 + k % 3 + 1] = k as u8;
        k += 1;
    }
    out
};

/// Why a search ended without a pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaxIterReached;

/// One `speedups.gen_pattern` call. `board` is slice 0; `mask` the `gen_mask` bits; `seeds`
/// the preferred starting cells (`None`: every cell with a non-zero mask). On success returns
/// the new slice 0.
pub fn gen_pattern(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &SearchParams,
    rng: &mut Pcg64,
) -> Result<Vec<Cell>, MaxIterReached> {
    search_pattern(shape, board, mask, seeds, params, rng, true)
}

/// [`gen_pattern`] with the shortcuts switched off: every trial is made and undone on the
/// state, as the C code does. Slow; it exists to check the shortcuts.
pub fn gen_pattern_unoptimized(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &SearchParams,
    rng: &mut Pcg64,
) -> Result<Vec<Cell>, MaxIterReached> {
    search_pattern(shape, board, mask, seeds, params, rng, false)
}

fn search_pattern(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &SearchParams,
    rng: &mut Pcg64,
    shortcuts: bool,
) -> Result<Vec<Cell>, MaxIterReached> {
    // The bit-parallel trials count bits in every score; without the instruction the
    // count is a long shift-and-add sequence, so a second copy is compiled with it.
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("popcnt") {
        // SAFETY: the CPU was just checked to support `popcnt`.
        return unsafe { search_pattern_popcnt(shape, board, mask, seeds, params, rng, shortcuts) };
    }
    search_pattern_body(shape, board, mask, seeds, params, rng, shortcuts)
}

/// [`search_pattern_body`] compiled for CPUs with `popcnt`; same results.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "popcnt")]
unsafe fn search_pattern_popcnt(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &SearchParams,
    rng: &mut Pcg64,
    shortcuts: bool,
) -> Result<Vec<Cell>, MaxIterReached> {
    search_pattern_body(shape, board, mask, seeds, params, rng, shortcuts)
}

#[inline(always)]
fn search_pattern_body(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &SearchParams,
    rng: &mut Pcg64,
    shortcuts: bool,
) -> Result<Vec<Cell>, MaxIterReached> {
    let cells = shape.cells();
    let depth = params.depth.max(1);
    // The shortcuts read each trial's (2·depth+1)² window as distinct cells; on a board that
    // narrow the window wraps onto itself, so such boards take the plain path.
    let side = 2 * depth + 1;
    let shortcuts = shortcuts && shape.height >= side && shape.width >= side;
    let mut layers = Vec::with_capacity(cells * depth);
    layers.extend_from_slice(board);
    if depth > 1 {
        // The slices start from the real physics (spawn_prob 0, which still draws a double per
        // spawn candidate); only later re-evolution uses the simplified rule.
        let mut slice = board.to_vec();
        let mut scratch = PhysicsScratch::default();
        for _ in 1..depth {
            advance_board(
                &mut slice,
                shape.height,
                shape.width,
                0.0,
                rng,
                &mut scratch,
            );
            layers.extend_from_slice(&slice);
        }
    }
    let (h, w) = (shape.height as i32, shape.width as i32);
    let planes = if depth == 2 && shortcuts {
        RowPlanes::new(shape.height, shape.width)
    } else {
        None
    };
    // With the bit planes, the per-cell path only runs in the rare iterations near
    // irregular cells, too rarely for its trial cache to pay for the invalidation.
    let trial_cache = depth == 2 && shortcuts && planes.is_none();
    let still_patch = shortcuts && depth == 1;
    let mut search = Search {
        height: h,
        width: w,
        cells,
        depth,
        neighbors: vec![0; cells * depth],
        oscillations: vec![0; cells],
        violations: vec![0; cells],
        mask,
        row_wrap: (-WRAP_PAD..h + WRAP_PAD)
            .map(|r| r.rem_euclid(h) as u32)
            .collect(),
        col_wrap: (-WRAP_PAD..w + WRAP_PAD)
            .map(|c| c.rem_euclid(w) as u32)
            .collect(),
        bad: IndexSet::new(cells),
        // Only the two-slice per-cell trials read the blocks.
        blocks: if depth == 2 && shortcuts {
            (0..cells)
                .map(|i| {
                    shape
                        .block3(i / shape.width, i % shape.width)
                        .map(|j| j as u32)
                })
                .collect()
        } else {
            Vec::new()
        },
        windows: if depth == 2 {
            (0..cells)
                .map(|i| {
                    let (r, c) = (i / shape.width, i % shape.width);
                    let mut out = [0u32; 25];
                    for (k, o) in out.iter_mut().enumerate() {
                        *o = shape.offset(r, c, k as isize / 5 - 2, k as isize % 5 - 2) as u32;
                    }
                    out
                })
                .collect()
        } else {
            Vec::new()
        },
        stale: vec![false; cells],
        unscored: vec![false; cells],
        irregular: 0,
        trial_scores: if trial_cache {
            vec![[(0, 0); 3]; cells]
        } else {
            Vec::new()
        },
        cached: if trial_cache {
            vec![false; cells]
        } else {
            Vec::new()
        },
        planes,
        layers,
        still_keys: Vec::new(),
    };
    for layer in 0..depth {
        let base = layer * cells;
        for r in 0..h {
            for c in 0..w {
                let mut n = 0;
                for dr in -1..=1 {
                    for dc in -1..=1 {
                        n += (search.layers[base + search.index(r + dr, c + dc)] & ALIVE) as i32;
                    }
                }
                search.neighbors[base + (r * w + c) as usize] = n;
            }
        }
    }
    if still_patch {
        search.still_init();
    }
    let last = (depth - 1) * cells;
    let mut seed_set = IndexSet::new(cells);
    let mut free = IndexSet::new(cells);
    let mut totals = [0i64; 4];
    let mut area = 0i64;
    for i in 0..cells {
        let mut osc = 0u8;
        for layer in 0..depth {
            osc |= (search.layers[layer * cells + i] & ALIVE) as u8 + 1;
        }
        search.oscillations[i] = osc;
        // The initial scores omit the oscillation term that later updates add (as in C).
        let viol = violates(
            search.layers[last + i],
            search.layers[i],
            search.neighbors[last + i],
        ) as i32;
        search.violations[i] = viol;
        if depth == 2 {
            let (first, second) = (search.layers[i], search.layers[cells + i]);
            let stale = simple_step(first, search.neighbors[i]) != second;
            let unscored = first & FROZEN == 0 && osc == 3 && mask[i] & CAN_OSCILLATE == 0;
            search.stale[i] = stale;
            search.unscored[i] = unscored;
            search.irregular += (stale || unscored) as usize;
        }
        let is_seed = match seeds {
            Some(s) => s[i],
            None => mask[i] != 0,
        };
        if is_seed {
            seed_set.add(i);
        }
        if viol != 0 && mask[i] & INCLUDE_VIOLATIONS != 0 {
            search.bad.add(i);
        }
        if mask[i] & NEW_CELL != 0 {
            free.add(i);
            area += 1;
            totals[type_index(search.layers[i])] += 1;
        }
    }

    if let Some(planes) = &mut search.planes {
        for (i, &m) in mask.iter().enumerate().take(cells) {
            let (r, c) = (i / shape.width, i % shape.width);
            let (first, second) = (search.layers[i], search.layers[cells + i]);
            RowPlanes::put(&mut planes.a0, r, c, first & ALIVE != 0);
            RowPlanes::put(&mut planes.frozen, r, c, first & FROZEN != 0);
            RowPlanes::put(&mut planes.a1, r, c, second & ALIVE != 0);
            RowPlanes::put(&mut planes.can_osc, r, c, m & CAN_OSCILLATE != 0);
            RowPlanes::put(
                &mut planes.irregular,
                r,
                c,
                search.stale[i] || search.unscored[i],
            );
        }
    }
    let max_iter = (REL_MAX_ITER * area as f64 * depth as f64) as i64;
    let min_fill = params.min_fill * area as f64;
    let beta = 1.0 / params.temperature;
    let penalty_of = |pair: [f64; 2]| (pair[0], pair[1] - pair[0]);
    let type_penalties = [
        (0.0, 0.0),
        penalty_of(params.wall),
        penalty_of(params.alive),
        penalty_of(params.tree),
    ];
    let reach = depth as i32;
    let square = (2 * depth + 1) * (2 * depth + 1);
    let mut log_probs = Vec::with_capacity(3 * square);
    let mut trials: Vec<(i32, Cell)> = Vec::with_capacity(3 * square);
    let mut exp_cache = ExpCache::new();
    // The oscillation term of a still-life trial, spelt as the general score spells it so
    // that every log-probability rounds the same.
    let no_osc = params.osc_bonus * 0.0;

    for _ in 0..max_iter {
        let not_empty = area - totals[0];
        if search.bad.size == 0 && not_empty as f64 >= min_fill {
            return Ok(search.layers[..cells].to_vec());
        }
        let k0 = if search.bad.size > 0 {
            search.bad.sample(rng)
        } else if seed_set.size > 0 {
            seed_set.sample(rng)
        } else {
            free.sample(rng)
        };
        seed_set.discard(k0);
        let (r0, c0) = ((k0 / shape.width) as i32, (k0 % shape.width) as i32);

        let mut penalty = [0.0f64; 4];
        let t = not_empty as f64 / min_fill;
        // Empty cells cost as much as a lone live cell until the fill is nearly reached.
        penalty[0] = if t < 0.9 {
            2.0
        } else if t < 1.0 {
            20.0 * (1.0 - t)
        } else {
            0.0
        };
        for j in 1..4 {
            let share = totals[j] as f64 / (not_empty as f64 + 1.0);
            penalty[j] = type_penalties[j].0 + share * type_penalties[j].1;
        }

        if still_patch {
            let score = StillScore {
                beta,
                no_osc,
                penalty,
            };
            if let Some((i, value)) = search.still_pick(r0, c0, &score, &mut exp_cache, rng) {
                totals[type_index(search.layers[i])] -= 1;
                totals[type_index(value)] += 1;
                search.still_apply(i, value);
            }
            continue;
        }

        log_probs.clear();
        trials.clear();
        let mut max_log_prob = -1e100f64;
        let region = search.planes.as_ref().and_then(|planes| {
            let rows: [usize; SPAN] =
                std::array::from_fn(|k| search.wrap(r0 - 5 + k as i32, 0).0 as usize);
            let c = search.wrap(0, c0 - 5).1 as usize;
            let clean = search.irregular == 0
                || planes.extract(&planes.irregular, &rows, c) & region::SCORED == 0;
            clean.then(|| {
                Region::new(
                    planes.extract(&planes.a0, &rows, c),
                    planes.extract(&planes.a1, &rows, c),
                    planes.extract(&planes.frozen, &rows, c),
                    planes.extract(&planes.can_osc, &rows, c),
                )
            })
        });
        if let Some(region) = &region {
            // Every window is regular: all trials are scored from the region's planes, in
            // the order the plain loop visits them.
            for dr in -reach..=reach {
                for dc in -reach..=reach {
                    let i = search.index(r0 + dr, c0 + dc);
                    if mask[i] & NEW_CELL == 0 {
                        continue;
                    }
                    let current = search.layers[i];
                    let start = type_index(current) + 1;
                    let deltas = region.trials(
                        region::position(dr, dc),
                        current,
                        search.neighbors[i],
                        [
                            CELL_TYPES[start & 3],
                            CELL_TYPES[(start + 1) & 3],
                            CELL_TYPES[(start + 2) & 3],
                        ],
                    );
                    for (j, (d_viol, d_osc)) in (start..start + 3).zip(deltas) {
                        let lp = -beta
                            * (d_viol as f64 - params.osc_bonus * d_osc as f64 + penalty[j & 3]);
                        if max_log_prob < lp {
                            max_log_prob = lp;
                        }
                        log_probs.push(lp);
                        trials.push((i as i32, CELL_TYPES[j & 3]));
                    }
                }
            }
        }
        for r in r0 - reach..=r0 + reach {
            if region.is_some() {
                break;
            }
            for c in c0 - reach..=c0 + reach {
                let i = search.index(r, c);
                if mask[i] & NEW_CELL == 0 {
                    continue;
                }
                let current = search.layers[i];
                let start = type_index(current) + 1;
                let (mut d_viol, mut d_osc) = (0i32, 0i32);
                let virtual_trials = shortcuts && depth == 2 && search.window_is_regular(i);
                let trial_values = [
                    CELL_TYPES[start & 3],
                    CELL_TYPES[(start + 1) & 3],
                    CELL_TYPES[(start + 2) & 3],
                ];
                let virtual_deltas = if virtual_trials && search.cached.is_empty() {
                    search.dynamic_trials(i, trial_values)
                } else if virtual_trials {
                    if !search.cached[i] {
                        search.trial_scores[i] = search.dynamic_trials(i, trial_values);
                        search.cached[i] = true;
                    }
                    search.trial_scores[i]
                } else {
                    [(0, 0); 3]
                };
                // Each trial starts from the previous one, so the deltas accumulate.
                for j in start..start + 3 {
                    let candidate = CELL_TYPES[j & 3];
                    if virtual_trials {
                        (d_viol, d_osc) = virtual_deltas[j - start];
                    } else {
                        let (dv, dosc) = search.swap(r, c, candidate, false);
                        d_viol += dv;
                        d_osc += dosc;
                    }
                    let lp =
                        -beta * (d_viol as f64 - params.osc_bonus * d_osc as f64 + penalty[j & 3]);
                    if max_log_prob < lp {
                        max_log_prob = lp;
                    }
                    log_probs.push(lp);
                    trials.push((i as i32, candidate));
                }
                if !virtual_trials {
                    search.swap(r, c, current, false);
                }
            }
        }

        let mut total = 0.0;
        for lp in log_probs.iter_mut() {
            total += exp_cache.exp(*lp - max_log_prob);
            *lp = total;
        }
        let target = rng.next_f64() * total;
        if let Some(k) = log_probs.iter().position(|&cum| cum > target) {
            let (i, value) = trials[k];
            let i = i as usize;
            let old = search.layers[i];
            search.swap(
                (i / shape.width) as i32,
                (i % shape.width) as i32,
                value,
                true,
            );
            totals[type_index(old)] -= 1;
            totals[type_index(value)] += 1;
        }
    }
    Err(MaxIterReached)
}

/// `_gen_pattern`'s retry policy around [`gen_pattern`], for one layer's pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RetryParams {
    /// The search parameters of the first try.
    pub search: SearchParams,
    /// Fill above which a result is rejected (`None`: twice the first `min_fill`).
    pub max_fill: Option<f64>,
}

/// Runs the search with SafeLife's retries: a non-converging search is retried with 6% less
/// `min_fill`, an overfull result with 7% more `max_fill`; after ten retries the board is
/// returned unchanged.
pub fn gen_pattern_with_retries(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    seeds: Option<&[bool]>,
    params: &RetryParams,
    rng: &mut Pcg64,
) -> Vec<Cell> {
    let mut search = params.search;
    let mut max_fill = params.max_fill.unwrap_or(search.min_fill * 2.0);
    let area = mask.iter().filter(|&&m| m & NEW_CELL != 0).count();
    for retries_left in (0..=NUM_RETRIES).rev() {
        match gen_pattern(shape, board, mask, seeds, &search, rng) {
            Ok(new_board) => {
                let filled = new_board
                    .iter()
                    .zip(mask)
                    .filter(|(&v, &m)| v != 0 && m & NEW_CELL != 0)
                    .count();
                // An empty area divides 0 by 0 in numpy: NaN, which is never overfull.
                let overfull = area > 0 && filled as f64 / area as f64 > max_fill;
                if !overfull {
                    return new_board;
                }
                if retries_left == 0 {
                    break;
                }
                max_fill *= 1.07;
            }
            Err(MaxIterReached) => {
                if retries_left == 0 {
                    break;
                }
                search.min_fill *= 0.94;
            }
        }
    }
    board.to_vec()
}
