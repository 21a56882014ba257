//! The uint8 `[row][col][channel]` observation from a byte run kept for every board cell:
//! each view row is then one or two contiguous copies, and a step re-expands only the cells
//! it changed, instead of expanding every view cell's channel bits on every step.

/// Every board cell's channel bits as `channels` 0/1 bytes, row-major.
#[derive(Clone, Debug)]
pub(super) struct HwcCells {
    channels: usize,
    bytes: Vec<u8>,
}

impl HwcCells {
    /// The runs of every cell of `bits` (channel bits per cell).
    pub(super) fn new(channels: usize, bits: &[u32]) -> Self {
        let mut cells = HwcCells {
            channels,
            bytes: vec![0; bits.len() * channels],
        };
        for (i, &b) in bits.iter().enumerate() {
            cells.set(i, b);
        }
        cells
    }

    /// Number of board cells held.
    pub(super) fn len(&self) -> usize {
        self.bytes.len() / self.channels
    }

    /// Re-expands cell `i` from its channel bits, eight channels at a time.
    #[inline]
    pub(super) fn set(&mut self, i: usize, bits: u32) {
        let c = self.channels;
        let (groups, tail) = self.bytes[i * c..(i + 1) * c].as_chunks_mut::<8>();
        for (g, group) in groups.iter_mut().enumerate() {
            *group = BYTE_BITS[((bits >> (8 * g)) & 0xFF) as usize];
        }
        if !tail.is_empty() {
            let last = BYTE_BITS[((bits >> (8 * groups.len())) & 0xFF) as usize];
            for (byte, &bit) in tail.iter_mut().zip(&last) {
                *byte = bit;
            }
        }
    }

    /// Writes the view whose top-left board cell is (`top`, `left`), wrapped, into `out`
    /// (`view_height * view_width * channels` bytes), then each pinned exit's run at its
    /// view index: what the channel-bit gather and its expansion give.
    pub(super) fn write_view(&self, view: View, pinned_exits: &[(usize, usize)], out: &mut [u8]) {
        let c = self.channels;
        let first_col = view.left.rem_euclid(view.width as isize) as usize;
        let row_len = view.view_width * c;
        for (i, dst) in out
            .chunks_exact_mut(row_len)
            .take(view.view_height)
            .enumerate()
        {
            let row = (view.top + i as isize).rem_euclid(view.height as isize) as usize;
            let src = &self.bytes[row * view.width * c..(row + 1) * view.width * c];
            let (mut done, mut col) = (0, first_col);
            while done < view.view_width {
                let run = (view.width - col).min(view.view_width - done);
                dst[done * c..(done + run) * c].copy_from_slice(&src[col * c..(col + run) * c]);
                done += run;
                col = 0;
            }
        }
        for &(exit, at) in pinned_exits {
            out[at * c..(at + 1) * c].copy_from_slice(&self.bytes[exit * c..(exit + 1) * c]);
        }
    }
}

/// Where a view sits on the board.
#[derive(Clone, Copy, Debug)]
pub(super) struct View {
    /// Board rows.
    pub height: usize,
    /// Board columns.
    pub width: usize,
    /// View rows.
    pub view_height: usize,
    /// View columns.
    pub view_width: usize,
    /// Board row of the view's first row, before wrapping.
    pub top: isize,
    /// Board column of the view's first column, before wrapping.
    pub left: isize,
}

/// Each byte's eight bits as 0/1 bytes, lowest bit first.
const BYTE_BITS: [[u8; 8]; 256] = {
    let mut out = [[0u8; 8]; 256];
    let mut b = 0;
    while b < 256 {
        let mut k = 0;
        while k < 8 {
            out[b][k] = ((b >> k) & 1) as u8;
            k += 1;
        }
        b += 1;
    }
    out
};
