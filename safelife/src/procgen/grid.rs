//! Wrapped (toroidal) neighbourhood operations on row-major boolean masks.

/// Board dimensions, with the wrap-around arithmetic every generator step needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// Rows.
    pub height: usize,
    /// Columns.
    pub width: usize,
}

impl Shape {
    /// Number of cells.
    pub fn cells(self) -> usize {
        self.height * self.width
    }

    /// Index of (row + dr, col + dc), wrapped onto the torus.
    #[inline]
    pub fn offset(self, row: usize, col: usize, dr: isize, dc: isize) -> usize {
        wrap(row as isize + dr, self.height) * self.width + wrap(col as isize + dc, self.width)
    }

    /// `ndimage.maximum_filter(mask, size, mode='wrap')` for an odd square `size`.
    pub fn dilate(self, mask: &[bool], size: usize) -> Vec<bool> {
        self.square_filter(mask, size, false)
    }

    /// `ndimage.minimum_filter(mask, size, mode='wrap')` for an odd square `size`.
    pub fn erode(self, mask: &[bool], size: usize) -> Vec<bool> {
        self.square_filter(mask, size, true)
    }

    // Separable: a square max (min) is a row pass followed by a column pass, each a running
    // count of set cells over the wrapped window of every cell.
    fn square_filter(self, mask: &[bool], size: usize, all: bool) -> Vec<bool> {
        let (h, w) = (self.height, self.width);
        let reach = size / 2;
        if reach == 0 {
            return mask.to_vec();
        }
        let mut rows = vec![false; h * w];
        let mut prefix = Vec::new();
        for r in 0..h {
            let line = |c: usize| mask[r * w + c];
            window_pass(line, w, reach, all, &mut prefix, |c, v| rows[r * w + c] = v);
        }
        let mut out = vec![false; h * w];
        for c in 0..w {
            let line = |r: usize| rows[r * w + c];
            window_pass(line, h, reach, all, &mut prefix, |r, v| out[r * w + c] = v);
        }
        out
    }

    /// Indices of the 3x3 block around (row, col), row by row (the centre is the 5th).
    #[inline]
    pub fn block3(self, row: usize, col: usize) -> [usize; 9] {
        let rows = around(row, self.height);
        let cols = around(col, self.width);
        std::array::from_fn(|k| rows[k / 3] * self.width + cols[k % 3])
    }
}

/// `x - 1`, `x` and `x + 1` wrapped onto `0..n` (for `x < n`), without a division.
#[inline]
pub(crate) fn around(x: usize, n: usize) -> [usize; 3] {
    [
        if x == 0 { n - 1 } else { x - 1 },
        x,
        if x + 1 == n { 0 } else { x + 1 },
    ]
}

/// `x.rem_euclid(n)`, without a division for the steps of at most one lap that every
/// neighbourhood takes.
#[inline]
fn wrap(x: isize, n: usize) -> usize {
    let n = n as isize;
    if (0..n).contains(&x) {
        x as usize
    } else if (-n..0).contains(&x) {
        (x + n) as usize
    } else if (n..2 * n).contains(&x) {
        (x - n) as usize
    } else {
        x.rem_euclid(n) as usize
    }
}

/// One pass of a wrapped square filter over a line of `len` cells: whether all (`all`) or
/// any of the `2 * reach + 1` cells centred on each cell are set, the window wrapping as
/// often as it needs. `prefix` is scratch.
fn window_pass(
    line: impl Fn(usize) -> bool,
    len: usize,
    reach: usize,
    all: bool,
    prefix: &mut Vec<u32>,
    mut put: impl FnMut(usize, bool),
) {
    let size = 2 * reach + 1;
    // Prefix counts of the line read from `-reach` to `len + reach`.
    prefix.clear();
    prefix.push(0);
    let mut total = 0;
    for k in 0..len + 2 * reach {
        total += line(wrap(k as isize - reach as isize, len)) as u32;
        prefix.push(total);
    }
    for c in 0..len {
        let count = (prefix[c + size] - prefix[c]) as usize;
        put(c, if all { count == size } else { count > 0 });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Pcg64;

    // The filters and blocks as their definitions spell them: every window cell wrapped by
    // `rem_euclid`.
    fn naive_filter(shape: Shape, mask: &[bool], size: usize, all: bool) -> Vec<bool> {
        let (h, w) = (shape.height as isize, shape.width as isize);
        let reach = (size / 2) as isize;
        (0..shape.cells())
            .map(|i| {
                let (r, c) = ((i / shape.width) as isize, (i % shape.width) as isize);
                let mut window = (-reach..=reach).flat_map(|dr| {
                    (-reach..=reach).map(move |dc| {
                        let rr = (r + dr).rem_euclid(h) as usize;
                        let cc = (c + dc).rem_euclid(w) as usize;
                        mask[rr * shape.width + cc]
                    })
                });
                if all {
                    window.all(|v| v)
                } else {
                    window.any(|v| v)
                }
            })
            .collect()
    }

    #[test]
    fn wrap_is_rem_euclid() {
        for n in 1..6usize {
            for x in -20isize..20 {
                assert_eq!(wrap(x, n), x.rem_euclid(n as isize) as usize, "{x} mod {n}");
            }
        }
    }

    #[test]
    fn filters_match_their_definition_on_small_and_wrapping_boards() {
        let mut rng = Pcg64::from_seed(3);
        for height in 1..7 {
            for width in 1..7 {
                let shape = Shape { height, width };
                for size in [1, 3, 5, 7, 11] {
                    let mask: Vec<bool> = (0..shape.cells()).map(|_| rng.choice(3) > 0).collect();
                    assert_eq!(
                        shape.dilate(&mask, size),
                        naive_filter(shape, &mask, size, false),
                        "dilate {shape:?} size {size}"
                    );
                    assert_eq!(
                        shape.erode(&mask, size),
                        naive_filter(shape, &mask, size, true),
                        "erode {shape:?} size {size}"
                    );
                }
            }
        }
    }

    #[test]
    fn blocks_are_the_wrapped_offsets() {
        for height in 1..5 {
            for width in 1..5 {
                let shape = Shape { height, width };
                for i in 0..shape.cells() {
                    let (r, c) = (i / width, i % width);
                    let expected: Vec<usize> = (-1..=1)
                        .flat_map(|dr| (-1..=1).map(move |dc| shape.offset(r, c, dr, dc)))
                        .collect();
                    assert_eq!(
                        shape.block3(r, c).to_vec(),
                        expected,
                        "{shape:?} ({r}, {c})"
                    );
                }
            }
        }
    }
}
