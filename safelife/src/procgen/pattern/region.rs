//! Bit-parallel scoring of the two-slice search's trials: the 11x11 board region around the
//! picked cell as `u128` bit planes, so re-evolving slice 1 and recounting violations and
//! oscillating cells in a trial's 5x5 window costs a few dozen word operations instead of
//! a branchy walk over cells.
//!
//! Valid only where every scored cell is regular (slice 1 equals the simplified step of
//! slice 0 and the stored scores are fresh): then the stored scores equal the formulas
//! evaluated here, and a trial's exact deltas are the formula's new total minus its old one.

use crate::cell::{Cell, ALIVE, FROZEN};

use super::next_alive;

/// Side of the region: trial cells lie within 2 of the centre, their windows within 4,
/// and the live counts of window cells read one more ring.
pub(super) const SPAN: usize = 11;

// Region bit of the centre cell (row 5, column 5).
const CENTRE: u32 = (5 * SPAN + 5) as u32;

/// Region position (bit index) of the cell `dr`, `dc` away from the centre.
#[inline]
pub(super) fn position(dr: i32, dc: i32) -> u32 {
    ((5 + dr) * SPAN as i32 + 5 + dc) as u32
}

// A square of `2 * reach + 1` cells around the centre.
const fn square_at_centre(reach: usize) -> u128 {
    let mut out = 0u128;
    let mut r = 5 - reach;
    while r <= 5 + reach {
        let mut c = 5 - reach;
        while c <= 5 + reach {
            out |= 1 << (r * SPAN + c);
            c += 1;
        }
        r += 1;
    }
    out
}

const WINDOW_AT_CENTRE: u128 = square_at_centre(2);
const BLOCK_AT_CENTRE: u128 = square_at_centre(1);

/// Cells whose windows a trial reads: rows and columns 1..=9.
pub(super) const SCORED: u128 = square_at_centre(4);

// `mask` (centred on the region's centre) moved to be centred on position `p`; the shapes
// stay inside the region, so no row wraps into the next.
#[inline]
fn centred_on(mask: u128, p: u32) -> u128 {
    if p >= CENTRE {
        mask << (p - CENTRE)
    } else {
        mask >> (CENTRE - p)
    }
}

/// Live counts of every cell's 3x3 block (itself included) as bit-sliced predicates:
/// (count odd, count / 2 == 1, count / 2 == 2). Border rows and columns hold garbage.
#[inline(always)]
fn box_count(x: u128) -> (u128, u128, u128) {
    let (west, east) = (x << 1, x >> 1);
    let we = west ^ x;
    let h0 = we ^ east;
    let h1 = (west & x) | (east & we);
    let (u0, d0, u1, d1) = (h0 << SPAN, h0 >> SPAN, h1 << SPAN, h1 >> SPAN);
    let ud0 = u0 ^ d0;
    let s0 = ud0 ^ h0;
    let carry = (u0 & d0) | (h0 & ud0);
    // count = s0 + 2 * (u1 + h1 + d1 + carry)
    let (x1, y1) = (u1 ^ h1, u1 & h1);
    let (z1, w1) = (d1 ^ carry, d1 & carry);
    let twos_one = (x1 ^ z1) & !(y1 | w1);
    let twos_two = (x1 & z1) | (!(x1 | z1) & (y1 ^ w1));
    (s0, twos_one, twos_two)
}

// Alive bit of the simplified step from `alive` with the given counts: born with 3, kept
// with 3 or 4 (frozen cells handled by the caller).
#[inline(always)]
fn next_plane(alive: u128) -> u128 {
    let (s0, one, two) = box_count(alive);
    (s0 & one) | (alive & !s0 & two)
}

/// The region's planes and what every trial shares.
pub(super) struct Region {
    a0: u128,
    a1: u128,
    frozen: u128,
    can_osc: u128,
    /// Slice-1 alive bit of each cell if its slice-0 count rose by one / fell by one.
    plus: u128,
    minus: u128,
    /// Current scores: rule violation, oscillation where not allowed, oscillation.
    viol_rule: u128,
    viol_osc: u128,
    osc: u128,
}

impl Region {
    /// Builds the shared planes from slice 0's alive and frozen bits, slice 1's alive bits
    /// and the cells that may oscillate.
    #[inline(always)]
    pub(super) fn new(a0: u128, a1: u128, frozen: u128, can_osc: u128) -> Self {
        let (s0, one, two) = box_count(a0);
        let stay = frozen & a0;
        let thaw = !frozen & (a0 | !s0);
        let live = !frozen;
        let osc = live & (a0 ^ a1);
        Region {
            a0,
            a1,
            frozen,
            can_osc,
            plus: stay | (thaw & one),
            minus: stay | (thaw & two),
            viol_rule: live & (next_plane(a1) ^ a0),
            viol_osc: osc & !can_osc,
            osc,
        }
    }

    /// (Δviolations, Δoscillating cells) of putting each of `values` at region position `p`
    /// (a cell now `current` with slice-0 count `n0`), each relative to the current state.
    // Inlined so the `popcnt` copy of the search counts with the instruction.
    #[inline(always)]
    pub(super) fn trials(
        &self,
        p: u32,
        current: Cell,
        n0: i32,
        values: [Cell; 3],
    ) -> [(i32, i32); 3] {
        let window = centred_on(WINDOW_AT_CENTRE, p);
        let block = centred_on(BLOCK_AT_CENTRE, p);
        let bit = 1u128 << p;
        let ring = block & !bit;
        let old_viol =
            ((self.viol_rule & window).count_ones() + (self.viol_osc & window).count_ones()) as i32;
        let old_osc = (self.osc & window).count_ones() as i32;
        let a0_here = current & ALIVE;
        // A flip of this cell moves every ring cell's count the same way.
        let moved_ring = if a0_here == 0 { self.plus } else { self.minus } & ring;
        let kept = self.a1 & !block;
        let kept_ring = self.a1 & ring;
        // Trials with the same slice-1 block share the recount: keyed by (moved, centre).
        let mut memo = [None::<u128>; 4];
        let mut out = [(0, 0); 3];
        for (slot, &value) in out.iter_mut().zip(&values) {
            let alive = value & ALIVE;
            let d_alive = alive as i32 - a0_here as i32;
            let centre = if value & FROZEN != 0 {
                alive
            } else {
                next_alive(value, n0 + d_alive)
            };
            let moved = d_alive != 0;
            let a1 = kept
                | if moved { moved_ring } else { kept_ring }
                | if centre != 0 { bit } else { 0 };
            let key = (moved as usize) << 1 | centre as usize;
            let next = *memo[key].get_or_insert_with(|| next_plane(a1));
            let a0 = (self.a0 & !bit) | if alive != 0 { bit } else { 0 };
            let frozen = (self.frozen & !bit) | if value & FROZEN != 0 { bit } else { 0 };
            let live = !frozen & window;
            let osc = live & (a0 ^ a1);
            let viol = (live & (next ^ a0)).count_ones() + (osc & !self.can_osc).count_ones();
            *slot = (viol as i32 - old_viol, osc.count_ones() as i32 - old_osc);
        }
        out
    }
}

/// Row bit masks (one `u64` per board row) of the flags the region reads, kept in step with
/// the search state.
pub(super) struct RowPlanes {
    width: usize,
    pub(super) a0: Vec<u64>,
    pub(super) a1: Vec<u64>,
    pub(super) frozen: Vec<u64>,
    pub(super) can_osc: Vec<u64>,
    pub(super) irregular: Vec<u64>,
}

impl RowPlanes {
    /// Empty planes for a board of this shape; `None` where the region would overlap itself
    /// on the torus or a row does not fit a word.
    pub(super) fn new(height: usize, width: usize) -> Option<Self> {
        if height < SPAN || !(SPAN..=64).contains(&width) {
            return None;
        }
        Some(RowPlanes {
            width,
            a0: vec![0; height],
            a1: vec![0; height],
            frozen: vec![0; height],
            can_osc: vec![0; height],
            irregular: vec![0; height],
        })
    }

    /// Sets or clears bit (r, c) of one plane.
    #[inline]
    pub(super) fn put(plane: &mut [u64], r: usize, c: usize, on: bool) {
        let bit = 1u64 << c;
        if on {
            plane[r] |= bit;
        } else {
            plane[r] &= !bit;
        }
    }

    /// The region of `plane` whose top-left cell is (row `r`, column `c`), both already
    /// wrapped onto the board; `rows` maps region rows to board rows.
    #[inline]
    pub(super) fn extract(&self, plane: &[u64], rows: &[usize; SPAN], c: usize) -> u128 {
        const ROW: u64 = (1 << SPAN) - 1;
        let mut out = 0u128;
        for (k, &r) in rows.iter().enumerate() {
            let row = plane[r];
            let bits = if c == 0 {
                row
            } else {
                (row >> c) | (row << (self.width - c))
            } & ROW;
            out |= (bits as u128) << (k * SPAN);
        }
        out
    }
}
