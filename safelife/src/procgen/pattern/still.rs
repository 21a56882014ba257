//! Still-life (one-slice) trials scored from the 5x5 patch of the board around the picked
//! cell: the patch is read once per iteration, so each trial costs a few additions instead
//! of a wrapped walk over its cell's block.
//!
//! A trial changes only its cell, so its Δviolations is the cell's own change plus, when
//! the alive bit flips, the change of its eight neighbours under a count one higher or one
//! lower. With one slice a cell's violation is a function of its type and its live count,
//! so every cell keeps that pair as one key, and both neighbour changes are a table lookup
//! per cell, packed in two lanes that the 3x3 sums add at once. The weights and the pick
//! live in fixed arrays, and applying the pick touches only the cell's block: one slice has
//! nothing to re-evolve.

use crate::cell::{Cell, ALIVE};

use super::{
    exp_cache::ExpCache, next_alive, type_index, Search, CELL_TYPES, INCLUDE_VIOLATIONS, NEW_CELL,
};
use crate::rng::Pcg64;

/// Side of the patch: trial cells lie within 1 of the centre, their neighbours within 2.
const SIDE: usize = 5;

/// Most trials one iteration makes: three cell types on each of the 3x3 square's cells.
const MAX_TRIALS: usize = 27;

/// What turns a trial's Δviolations into its log-probability in this iteration.
pub(super) struct StillScore {
    /// 1 / temperature.
    pub beta: f64,
    /// The oscillation term, always `osc_bonus * 0`.
    pub no_osc: f64,
    /// Per-type penalty, by type index.
    pub penalty: [f64; 4],
}

impl Search<'_> {
    /// Fills `still_keys` from the cells and their counts.
    pub(super) fn still_init(&mut self) {
        self.still_keys = (0..self.cells)
            .map(|j| key(self.layers[j], self.neighbors[j]))
            .collect();
    }

    /// One iteration's trials around (r0, c0) and the Boltzmann draw among them (one double
    /// from `rng`, drawn even when there is no trial, as the general path does): the cell
    /// and value picked, if any.
    pub(super) fn still_pick(
        &self,
        r0: i32,
        c0: i32,
        score: &StillScore,
        exp_cache: &mut ExpCache,
        rng: &mut Pcg64,
    ) -> Option<(usize, Cell)> {
        let mut trials = Trials::default();
        self.still_trials(r0, c0, score, &mut trials);
        let count = trials.count;
        let mut max_log_prob = -1e100f64;
        for &lp in &trials.log_probs[..count] {
            if max_log_prob < lp {
                max_log_prob = lp;
            }
        }
        let cumulative = &mut trials.log_probs[..count];
        let mut total = 0.0;
        for lp in cumulative.iter_mut() {
            total += exp_cache.exp(*lp - max_log_prob);
            *lp = total;
        }
        let target = rng.next_f64() * total;
        let k = cumulative.iter().position(|&cum| cum > target)?;
        Some((
            trials.cells[k] as usize,
            CELL_TYPES[trials.kinds[k] as usize],
        ))
    }

    /// Puts `value` at cell `i` and rescores what that changes, as the general `swap` does
    /// for one slice: the cell alone, or its whole block (row by row) when its alive bit
    /// flips and the block's counts follow.
    pub(super) fn still_apply(&mut self, i: usize, value: Cell) {
        let old = self.layers[i];
        if old == value {
            return;
        }
        self.layers[i] = value;
        let delta = (value & ALIVE) as i32 - (old & ALIVE) as i32;
        if delta == 0 {
            self.still_rescore(i);
            return;
        }
        let width = self.width as usize;
        let (r, c) = ((i / width) as i32, (i % width) as i32);
        let rows: [usize; 3] =
            std::array::from_fn(|k| self.wrap(r - 1 + k as i32, 0).0 as usize * width);
        let cols: [usize; 3] = std::array::from_fn(|k| self.wrap(0, c - 1 + k as i32).1 as usize);
        for &row in &rows {
            for &col in &cols {
                self.neighbors[row + col] += delta;
            }
        }
        for &row in &rows {
            for &col in &cols {
                self.still_rescore(row + col);
            }
        }
    }

    // The general rescoring of one cell at one slice, and its key. A still life never
    // oscillates and nothing is irregular, so the oscillation state, which nothing on this
    // path reads, is left as it started.
    #[inline]
    fn still_rescore(&mut self, j: usize) {
        let key = key(self.layers[j], self.neighbors[j]);
        self.still_keys[j] = key;
        let viol = VIOLATES[key as usize] as i32;
        self.violations[j] = viol;
        if viol != 0 && self.mask[j] & INCLUDE_VIOLATIONS != 0 {
            self.bad.add(j);
        } else {
            self.bad.discard(j);
        }
    }

    /// Every still-life trial of the 3x3 square around (r0, c0) with its log-probability, in
    /// the order the plain loop makes them (cells row by row, then the three other types
    /// after the current one). Equal, trial for trial, to the plain path's.
    fn still_trials(&self, r0: i32, c0: i32, score: &StillScore, out: &mut Trials) {
        let width = self.width as usize;
        let rows: [usize; SIDE] =
            std::array::from_fn(|k| self.wrap(r0 - 2 + k as i32, 0).0 as usize * width);
        let cols: [usize; SIDE] =
            std::array::from_fn(|k| self.wrap(0, c0 - 2 + k as i32).1 as usize);
        let keys = &self.still_keys;
        let gains: [[u16; SIDE]; SIDE] = std::array::from_fn(|a| {
            std::array::from_fn(|b| GAINS[keys[rows[a] + cols[b]] as usize])
        });
        // Sums of three across, centred on the middle three columns.
        let across: [[u16; 3]; SIDE] = std::array::from_fn(|a| {
            std::array::from_fn(|b| gains[a][b] + gains[a][b + 1] + gains[a][b + 2])
        });
        // The log-probability of each (Δviolations, type), as the general path spells it.
        let log_prob = |d_viol: i32, kind: usize| {
            -score.beta * (d_viol as f64 - score.no_osc + score.penalty[kind])
        };
        let mut count = 0;
        for a in 1..SIDE - 1 {
            for b in 1..SIDE - 1 {
                let i = rows[a] + cols[b];
                if self.mask[i] & NEW_CELL == 0 {
                    continue;
                }
                let key = keys[i] as usize;
                let block = across[a - 1][b - 1] + across[a][b - 1] + across[a + 1][b - 1];
                let ring = block - gains[a][b];
                let kind = key / COUNTS;
                let alive = kind >> 1;
                let neighbor_flip = ((ring >> (8 * alive)) & 0xff) as i32 - 8;
                let own = &SELF_DELTA[key];
                for t in 1..4 {
                    let next = (kind + t) & 3;
                    let flips = ((next >> 1) ^ alive) as i32;
                    out.cells[count] = i as u32;
                    out.kinds[count] = next as u8;
                    out.log_probs[count] = log_prob(own[next] as i32 + neighbor_flip * flips, next);
                    count += 1;
                }
            }
        }
        out.count = count;
    }
}

/// One iteration's trials: cell, type index and log-probability.
struct Trials {
    cells: [u32; MAX_TRIALS],
    kinds: [u8; MAX_TRIALS],
    log_probs: [f64; MAX_TRIALS],
    count: usize,
}

impl Default for Trials {
    fn default() -> Self {
        Trials {
            cells: [0; MAX_TRIALS],
            kinds: [0; MAX_TRIALS],
            log_probs: [0.0; MAX_TRIALS],
            count: 0,
        }
    }
}

/// Live counts a block can hold (0-9): keys are `type index * COUNTS + count`.
const COUNTS: usize = 10;

/// A cell's key: its type index (alive bit, frozen bit) and its block's live count.
#[inline]
fn key(v: Cell, n: i32) -> u8 {
    (type_index(v) * COUNTS) as u8 + n as u8
}

/// `violates(v, v, n)` of a cell of type index `kind` (0-3): a frozen cell never violates a
/// still life.
const fn violation(kind: usize, n: i32) -> i8 {
    let frozen = kind & 1 != 0;
    let alive = (kind >> 1) as Cell;
    (!frozen && next_alive(alive, n) != alive) as i8
}

/// The violation of each key.
const VIOLATES: [u8; 4 * COUNTS] = {
    let mut out = [0u8; 4 * COUNTS];
    let mut k = 0;
    while k < 4 * COUNTS {
        out[k] = violation(k / COUNTS, (k % COUNTS) as i32) as u8;
        k += 1;
    }
    out
};

/// Each key's violation change when its count rises by one (low byte) and falls by one (high
/// byte), each plus one: a block's nine summed stay within their byte.
const GAINS: [u16; 4 * COUNTS] = {
    let mut out = [0u16; 4 * COUNTS];
    let mut k = 0;
    while k < 4 * COUNTS {
        let (kind, n) = (k / COUNTS, (k % COUNTS) as i32);
        let now = violation(kind, n);
        let up = (violation(kind, n + 1) - now + 1) as u16;
        let down = (violation(kind, n - 1) - now + 1) as u16;
        out[k] = up | (down << 8);
        k += 1;
    }
    out
};

/// The cell's own violation change when a cell of each key becomes each type (its count moves
/// with its own alive bit, since the block includes the cell).
const SELF_DELTA: [[i8; 4]; 4 * COUNTS] = {
    let mut out = [[0i8; 4]; 4 * COUNTS];
    let mut k = 0;
    while k < 4 * COUNTS {
        let (kind, n) = (k / COUNTS, (k % COUNTS) as i32);
        let mut next = 0;
        while next < 4 {
            let d_alive = (next >> 1) as i32 - (kind >> 1) as i32;
            out[k][next] = violation(next, n + d_alive) - violation(kind, n);
            next += 1;
        }
        k += 1;
    }
    out
};
