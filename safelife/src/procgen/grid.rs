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
        let r = (row as isize + dr).rem_euclid(self.height as isize) as usize;
        let c = (col as isize + dc).rem_euclid(self.width as isize) as usize;
        r * self.width + c
    }

    /// `ndimage.maximum_filter(mask, size, mode='wrap')` for an odd square `size`.
    pub fn dilate(self, mask: &[bool], size: usize) -> Vec<bool> {
        self.square_filter(mask, size, false)
    }

    /// `ndimage.minimum_filter(mask, size, mode='wrap')` for an odd square `size`.
    pub fn erode(self, mask: &[bool], size: usize) -> Vec<bool> {
        self.square_filter(mask, size, true)
    }

    // Separable: a square max (min) is a row pass followed by a column pass.
    fn square_filter(self, mask: &[bool], size: usize, all: bool) -> Vec<bool> {
        let (h, w) = (self.height, self.width);
        let reach = (size / 2) as isize;
        if reach == 0 {
            return mask.to_vec();
        }
        let mut rows = vec![false; h * w];
        for r in 0..h {
            for c in 0..w {
                let mut acc = all;
                for d in -reach..=reach {
                    let v = mask[self.offset(r, c, 0, d)];
                    acc = if all { acc && v } else { acc || v };
                }
                rows[r * w + c] = acc;
            }
        }
        let mut out = vec![false; h * w];
        for r in 0..h {
            for c in 0..w {
                let mut acc = all;
                for d in -reach..=reach {
                    let v = rows[self.offset(r, c, d, 0)];
                    acc = if all { acc && v } else { acc || v };
                }
                out[r * w + c] = acc;
            }
        }
        out
    }

    /// Indices of the 3x3 block around (row, col), row by row (the centre is the 5th).
    #[inline]
    pub fn block3(self, row: usize, col: usize) -> [usize; 9] {
        let mut out = [0; 9];
        let mut k = 0;
        for dr in -1..=1 {
            for dc in -1..=1 {
                out[k] = self.offset(row, col, dr, dc);
                k += 1;
            }
        }
        out
    }
}
