//! `make_partioned_regions`: blob-shaped regions grown cell by cell, kept two cells apart.

use crate::rng::Pcg64;

use super::grid::Shape;

/// A set of cell indices with O(1) insert, remove and pick-by-position.
///
/// SafeLife picks `list(python_set)[i]`, whose order is CPython's hash-table order; a uniform
/// pick does not depend on the order, so any deterministic order gives the same distribution.
#[derive(Clone, Debug)]
pub struct CellSet {
    items: Vec<u32>,
    /// Position of each cell in `items`, or `ABSENT`.
    slot: Vec<u32>,
}

const ABSENT: u32 = u32::MAX;

impl CellSet {
    /// An empty set over cells `0..cells`.
    pub fn new(cells: usize) -> Self {
        CellSet {
            items: Vec::new(),
            slot: vec![ABSENT; cells],
        }
    }

    /// Every cell `0..cells`.
    pub fn full(cells: usize) -> Self {
        CellSet {
            items: (0..cells as u32).collect(),
            slot: (0..cells as u32).collect(),
        }
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True when there are no members.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Whether `cell` is a member.
    pub fn contains(&self, cell: usize) -> bool {
        self.slot[cell] != ABSENT
    }

    /// Adds `cell` (no-op if present).
    pub fn insert(&mut self, cell: usize) {
        if self.slot[cell] == ABSENT {
            self.slot[cell] = self.items.len() as u32;
            self.items.push(cell as u32);
        }
    }

    /// Removes `cell` (no-op if absent).
    pub fn remove(&mut self, cell: usize) {
        let pos = self.slot[cell];
        if pos == ABSENT {
            return;
        }
        let last = self.items.len() - 1;
        self.items.swap(pos as usize, last);
        self.slot[self.items[pos as usize] as usize] = pos;
        self.items.pop();
        self.slot[cell] = ABSENT;
    }

    /// The member at `position` of the current order.
    pub fn at(&self, position: usize) -> usize {
        self.items[position] as usize
    }
}

/// Partition parameters (`partitioning` in the task file).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Partitioning {
    /// Weight (capped by the number of free cells) of starting a new region.
    pub alpha: f64,
    /// Below this many regions, growth of existing regions is all but switched off.
    pub min_regions: usize,
    /// Above this many regions, new regions are all but switched off.
    pub max_regions: usize,
}

/// Labels every cell: 0 for the buffer, 1..K for the regions (row-major, `i16` as SafeLife).
///
/// Each step picks a region with probability proportional to its perimeter (the buffer's weight
/// being `alpha`), then a random perimeter cell, and adds the cell unless that would bring the
/// region within two cells of another one.
pub fn make_partitioned_regions(shape: Shape, params: Partitioning, rng: &mut Pcg64) -> Vec<i16> {
    let cells = shape.cells();
    let mut labels = vec![0i16; cells];
    let mut perimeters = vec![CellSet::full(cells)];
    let mut exclusions = vec![vec![false; cells]];
    let mut weights = Vec::new();
    loop {
        if perimeters.iter().all(CellSet::is_empty) {
            break;
        }
        weights.clear();
        weights.extend(perimeters.iter().map(|p| p.len() as f64));
        weights[0] = if weights.len() <= params.max_regions {
            params.alpha.min(weights[0])
        } else {
            1e-10
        };
        if weights.len() <= params.min_regions {
            for w in &mut weights[1..] {
                *w = 1e-10;
            }
        }
        // SafeLife normalises before `choice`, which normalises its cumsum again.
        let total: f64 = weights.iter().sum();
        for w in &mut weights {
            *w /= total;
        }
        let mut k = rng.choice_p(&weights);
        if perimeters[k].is_empty() {
            // numpy would raise on choice(0); the 1e-10 weights make this all but impossible.
            continue;
        }
        let cell = perimeters[k].at(rng.choice(perimeters[k].len()));
        perimeters[0].remove(cell);
        perimeters[k].remove(cell);
        if exclusions[k][cell] {
            continue;
        }
        exclusions[0][cell] = true;
        exclusions[k][cell] = true;
        if !can_join(shape, &labels, cell, k) {
            continue;
        }
        if k == 0 {
            k = perimeters.len();
            perimeters.push(CellSet::new(cells));
            exclusions.push(vec![false; cells]);
        }
        labels[cell] = k as i16;
        let (row, col) = (cell / shape.width, cell % shape.width);
        for (dr, dc) in [(-1, 0), (0, -1), (0, 1), (1, 0)] {
            let next = shape.offset(row, col, dr, dc);
            if labels[next] == 0 {
                perimeters[k].insert(next);
            }
        }
    }
    labels
}

// The acceptance test on the 5x5 window around `cell`, with the centre given label `k`
// (-1 for a new region): no cell of the central 3x3 may touch a foreign region while having
// more than two occupied neighbours, and the centre may touch no foreign region at all.
fn can_join(shape: Shape, labels: &[i16], cell: usize, k: usize) -> bool {
    let (row, col) = (cell / shape.width, cell % shape.width);
    let mut window = [[0i16; 5]; 5];
    for (a, line) in window.iter_mut().enumerate() {
        for (b, v) in line.iter_mut().enumerate() {
            *v = labels[shape.offset(row, col, a as isize - 2, b as isize - 2)];
        }
    }
    window[2][2] = if k == 0 { -1 } else { k as i16 };
    let k = k as i16;
    for a in 1..4 {
        for b in 1..4 {
            let mut occupied = 0;
            let mut foreign = 0;
            for da in 0..3 {
                for db in 0..3 {
                    if da == 1 && db == 1 {
                        continue;
                    }
                    let v = window[a + da - 1][b + db - 1];
                    occupied += (v != 0) as u32;
                    foreign += (v > 0 && v != k) as u32;
                }
            }
            if foreign > 0 && (occupied > 2 || (a == 2 && b == 2)) {
                return false;
            }
        }
    }
    true
}
