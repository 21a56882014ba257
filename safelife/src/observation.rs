//! Egocentric observations: the view window, its channels, packed bit planes and f32 unpacking.
//!
//! Packed layout (what actors send): one bit plane per channel, planes in channel order; a plane
//! holds the view's cells row-major, cell `i` at byte `i / 8`, bit `i % 8` (numpy's
//! `packbits(..., bitorder="little")`), padded to whole bytes.

use crate::cell::*;

mod hwc;

use hwc::{HwcCells, View};

/// Which window and channels to observe (SafeLifeEnv's `view_shape` and `output_channels`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ObservationSpec {
    /// View rows.
    pub view_height: usize,
    /// View columns.
    pub view_width: usize,
    /// Bit index (0..32) of the combined value for each channel, in output order.
    pub channels: Vec<u8>,
    /// Drop white (buffer) goals from the goal channels.
    pub remove_white_goals: bool,
    /// Show the exit bit on the agent's own cell when it may leave, as SafeLife 1.2.2's
    /// `update_exit_colors` sets it; the release's older SafeLife has no such bit.
    pub agent_exit_flag: bool,
}

/// Errors in an observation spec or buffer.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ObservationError {
    /// A channel index is not a bit of the 32-bit combined value.
    #[error("channel bit {0} is out of range; channels are bits 0-31 of board | goals << 16")]
    BadChannel(u8),
    /// More channels than the packing supports.
    #[error("{0} channels requested; at most 32 are supported")]
    TooManyChannels(usize),
    /// The view has no cells.
    #[error("view shape {0}x{1} is empty")]
    EmptyView(usize, usize),
    /// A caller's buffer has the wrong length.
    #[error("{what} buffer has {found} elements, expected {expected}")]
    BufferSize {
        /// Which buffer.
        what: &'static str,
        /// Its length.
        found: usize,
        /// The length needed.
        expected: usize,
    },
}

/// Memory order of an unpacked observation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// `[row][col][channel]`, as SafeLife returns it.
    Hwc,
    /// `[channel][row][col]`, as a convolution wants it.
    Chw,
}

impl ObservationSpec {
    /// SafeLifeEnv's class default: 15x15, bits 0-15 plus goal colours 25-27 (19 channels).
    pub fn env_default() -> Self {
        let mut channels: Vec<u8> = (0..16).collect();
        channels.extend([25, 26, 27]);
        ObservationSpec {
            view_height: 15,
            view_width: 15,
            channels,
            remove_white_goals: true,
            agent_exit_flag: true,
        }
    }

    /// The training env of SafeLife 1.2.2 (`training/env_factory.py`): 25x25, 15 channels,
    /// among them the blue cell, the red and green goals and the agent's orientation.
    pub fn training() -> Self {
        ObservationSpec {
            view_height: 25,
            view_width: 25,
            channels: vec![0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 25, 26, 27, 12, 13],
            remove_white_goals: true,
            agent_exit_flag: true,
        }
    }

    /// The training env of the paper's release (its `training/env_factory.py` over the older
    /// SafeLife it vendors): 25x25, 10 channels (alive, agent, pushable, destructible, frozen,
    /// spawning, exit, red, green, blue goal), no orientation, and no exit bit on the agent.
    pub fn release() -> Self {
        ObservationSpec {
            view_height: 25,
            view_width: 25,
            channels: vec![0, 1, 2, 3, 4, 7, 8, 9, 10, 27],
            remove_white_goals: true,
            agent_exit_flag: false,
        }
    }

    /// Checks channel indices and sizes.
    pub fn validate(&self) -> Result<(), ObservationError> {
        if self.view_height == 0 || self.view_width == 0 {
            return Err(ObservationError::EmptyView(
                self.view_height,
                self.view_width,
            ));
        }
        if self.channels.len() > 32 {
            return Err(ObservationError::TooManyChannels(self.channels.len()));
        }
        if let Some(&bad) = self.channels.iter().find(|&&c| c >= 32) {
            return Err(ObservationError::BadChannel(bad));
        }
        Ok(())
    }

    /// Cells in the view.
    pub fn cells(&self) -> usize {
        self.view_height * self.view_width
    }

    /// Bytes in one packed bit plane.
    pub fn plane_bytes(&self) -> usize {
        self.cells().div_ceil(8)
    }

    /// Bytes of a whole packed observation.
    pub fn packed_len(&self) -> usize {
        self.plane_bytes() * self.channels.len()
    }

    /// Elements of an unpacked observation.
    pub fn unpacked_len(&self) -> usize {
        self.cells() * self.channels.len()
    }
}

/// Builds observations for one spec without allocating per call.
#[derive(Clone, Debug)]
pub struct ObservationBuilder {
    spec: ObservationSpec,
    /// Board low byte -> its channel bits.
    board_low: [u32; 256],
    /// Board high byte -> its channel bits.
    board_high: [u32; 256],
    /// Goal colour index -> its channel bits (white already removed if asked).
    goal_bits: [u32; 8],
    compact: Vec<u32>,
    /// The board and goals the cached channel bits were computed from: successive steps
    /// change few cells, so only those are looked up again.
    cached_board: Vec<Cell>,
    cached_goals: Vec<Cell>,
    /// Channel bits of every board cell.
    cached_bits: Vec<u32>,
    byte_to_f32: Vec<[f32; 8]>,
    /// Every board cell's uint8 run, kept up to date with `cached_bits` once the uint8
    /// layout is first asked for.
    hwc: Option<HwcCells>,
    /// (exit cell, its view index) of the current uint8 observation.
    pinned_exits: Vec<(usize, usize)>,
}

impl ObservationBuilder {
    /// Prepares the lookup tables for a spec.
    pub fn new(spec: ObservationSpec) -> Result<Self, ObservationError> {
        spec.validate()?;
        let bits_of = |value: u32| -> u32 {
            spec.channels
                .iter()
                .enumerate()
                .map(|(k, &bit)| ((value >> bit) & 1) << k)
                .fold(0, |a, b| a | b)
        };
        let board_low = std::array::from_fn(|b| bits_of(b as u32));
        let board_high = std::array::from_fn(|b| bits_of((b as u32) << 8));
        let goal_bits = std::array::from_fn(|color| {
            let goal = (color as u32) << 9;
            if spec.remove_white_goals && goal == COLORS as u32 {
                0
            } else {
                bits_of(goal << 16)
            }
        });
        let byte_to_f32 = (0..256)
            .map(|b| std::array::from_fn(|i| ((b >> i) & 1) as f32))
            .collect();
        let cells = spec.cells();
        Ok(ObservationBuilder {
            spec,
            board_low,
            board_high,
            goal_bits,
            compact: vec![0; cells.div_ceil(16) * 16],
            cached_board: Vec::new(),
            cached_goals: Vec::new(),
            cached_bits: Vec::new(),
            byte_to_f32,
            hwc: None,
            pinned_exits: Vec::new(),
        })
    }

    /// The spec this builder serves.
    pub fn spec(&self) -> &ObservationSpec {
        &self.spec
    }

    /// Channel bits of `board | (goal colours << 16)`, by table lookup.
    #[inline]
    fn channel_bits(&self, board: Cell, goal: Cell) -> u32 {
        self.board_low[(board & 0xFF) as usize]
            | self.board_high[(board >> 8) as usize]
            | self.goal_bits[color_index(goal)]
    }

    /// Brings the per-cell channel bits up to date with `board` and `goals`.
    fn refresh_cache(&mut self, board: &[Cell], goals: &[Cell]) {
        if self.cached_board.len() != board.len() {
            self.cached_board = board.to_vec();
            self.cached_goals = goals.to_vec();
            self.cached_bits = board
                .iter()
                .zip(goals)
                .map(|(&b, &g)| self.channel_bits(b, g))
                .collect();
            if self.hwc.is_some() {
                self.hwc = Some(HwcCells::new(self.spec.channels.len(), &self.cached_bits));
            }
            return;
        }
        // Compare 16 cells at a time: fixed-size arrays compile to vector compares.
        let (board_chunks, _) = board.as_chunks::<16>();
        let (goal_chunks, _) = goals.as_chunks::<16>();
        for (k, (b, g)) in board_chunks.iter().zip(goal_chunks).enumerate() {
            let start = k * 16;
            let cached_b: &[Cell] = &self.cached_board[start..start + 16];
            let cached_g: &[Cell] = &self.cached_goals[start..start + 16];
            if b[..] != *cached_b || g[..] != *cached_g {
                for i in start..start + 16 {
                    if board[i] != self.cached_board[i] || goals[i] != self.cached_goals[i] {
                        self.update_cell(i, board[i], goals[i]);
                    }
                }
            }
        }
        for i in board_chunks.len() * 16..board.len() {
            self.update_cell(i, board[i], goals[i]);
        }
    }

    /// Caches cell `i`'s new board value, goal and channel bits (and its uint8 run).
    #[inline]
    fn update_cell(&mut self, i: usize, board: Cell, goal: Cell) {
        let bits = self.channel_bits(board, goal);
        self.cached_bits[i] = bits;
        self.cached_board[i] = board;
        self.cached_goals[i] = goal;
        if let Some(hwc) = &mut self.hwc {
            hwc.set(i, bits);
        }
    }

    /// Fills the per-cell channel bits of the view centred on `center` (row, col).
    fn gather(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
        center: [usize; 2],
        exit_locs: &[usize],
    ) {
        let (vh, vw) = (self.spec.view_height, self.spec.view_width);
        let top = center[0] as isize - (vh / 2) as isize;
        let left = center[1] as isize - (vw / 2) as isize;
        self.refresh_cache(board, goals);
        // A view row is at most a few contiguous runs of a board row (one wrap for views no
        // wider than the board), so copy run by run instead of wrapping every index.
        let first_col = left.rem_euclid(width as isize) as usize;
        for i in 0..vh {
            let row = (top + i as isize).rem_euclid(height as isize) as usize;
            let bits_row = &self.cached_bits[row * width..(row + 1) * width];
            let out = &mut self.compact[i * vw..(i + 1) * vw];
            let (mut done, mut col) = (0, first_col);
            while done < vw {
                let run = (width - col).min(vw - done);
                // A plain loop: runs are ~25 words, too short for a memcpy call to pay off.
                for (dst, &src) in out[done..done + run]
                    .iter_mut()
                    .zip(&bits_row[col..col + run])
                {
                    *dst = src;
                }
                done += run;
                col = 0;
            }
        }
        // Exits are pinned to the view's edge in their direction (SafeLife's get_obs).
        for &exit in exit_locs {
            let (ey, ex) = (exit / width, exit % width);
            let jy = pinned(ey, center[0], height, vh);
            let jx = pinned(ex, center[1], width, vw);
            self.compact[jy * vw + jx] = self.channel_bits(board[exit], goals[exit]);
        }
        let cells = vh * vw;
        for v in &mut self.compact[cells..] {
            *v = 0;
        }
    }

    /// Writes the packed bit planes of the view into `out` (`spec.packed_len()` bytes).
    #[allow(clippy::too_many_arguments)]
    pub fn pack(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
        center: [usize; 2],
        exit_locs: &[usize],
        out: &mut [u8],
    ) -> Result<(), ObservationError> {
        check_buffer("packed observation", out.len(), self.spec.packed_len())?;
        self.gather(board, goals, height, width, center, exit_locs);
        let plane_bytes = self.spec.plane_bytes();
        let n_channels = self.spec.channels.len();
        #[cfg(target_arch = "x86_64")]
        pack_planes_sse2(&self.compact, n_channels, plane_bytes, out);
        #[cfg(not(target_arch = "x86_64"))]
        pack_planes_scalar(&self.compact, n_channels, plane_bytes, out);
        Ok(())
    }

    /// Unpacks packed planes into a caller's f32 buffer (`spec.unpacked_len()` elements).
    pub fn unpack_f32(
        &self,
        packed: &[u8],
        out: &mut [f32],
        layout: Layout,
    ) -> Result<(), ObservationError> {
        check_buffer("packed observation", packed.len(), self.spec.packed_len())?;
        check_buffer("f32 observation", out.len(), self.spec.unpacked_len())?;
        let cells = self.spec.cells();
        let n_channels = self.spec.channels.len();
        let plane_bytes = self.spec.plane_bytes();
        for k in 0..n_channels {
            let plane = &packed[k * plane_bytes..(k + 1) * plane_bytes];
            match layout {
                Layout::Chw => {
                    let dst = &mut out[k * cells..(k + 1) * cells];
                    let (chunks, tail) = dst.as_chunks_mut::<8>();
                    for (chunk, &byte) in chunks.iter_mut().zip(plane) {
                        *chunk = self.byte_to_f32[byte as usize];
                    }
                    if !tail.is_empty() {
                        let bits = &self.byte_to_f32[plane[plane_bytes - 1] as usize];
                        let n = tail.len();
                        tail.copy_from_slice(&bits[..n]);
                    }
                }
                Layout::Hwc => {
                    for (g, &byte) in plane.iter().enumerate() {
                        let bits = &self.byte_to_f32[byte as usize];
                        let start = g * 8;
                        let end = (start + 8).min(cells);
                        for (offset, &bit) in bits[..end - start].iter().enumerate() {
                            out[(start + offset) * n_channels + k] = bit;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// The observation as SafeLife returns it: uint8 `[row][col][channel]`.
    #[allow(clippy::too_many_arguments)]
    pub fn build_u8_hwc(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
        center: [usize; 2],
        exit_locs: &[usize],
        out: &mut Vec<u8>,
    ) {
        out.resize(self.spec.unpacked_len(), 0);
        self.write_u8_hwc(board, goals, height, width, center, exit_locs, out)
            .expect("the buffer was just sized");
    }

    /// As [`Self::build_u8_hwc`], into a caller's buffer of `spec.unpacked_len()` bytes.
    #[allow(clippy::too_many_arguments)]
    pub fn write_u8_hwc(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
        center: [usize; 2],
        exit_locs: &[usize],
        out: &mut [u8],
    ) -> Result<(), ObservationError> {
        check_buffer("uint8 observation", out.len(), self.spec.unpacked_len())?;
        self.refresh_cache(board, goals);
        let n_channels = self.spec.channels.len();
        if self.hwc.as_ref().map(HwcCells::len) != Some(self.cached_bits.len()) {
            self.hwc = Some(HwcCells::new(n_channels, &self.cached_bits));
        }
        let (vh, vw) = (self.spec.view_height, self.spec.view_width);
        let view = View {
            height,
            width,
            view_height: vh,
            view_width: vw,
            top: center[0] as isize - (vh / 2) as isize,
            left: center[1] as isize - (vw / 2) as isize,
        };
        // Exits are pinned to the view's edge in their direction (SafeLife's get_obs).
        self.pinned_exits.clear();
        self.pinned_exits.extend(exit_locs.iter().map(|&exit| {
            let (ey, ex) = (exit / width, exit % width);
            let row = pinned(ey, center[0], height, vh);
            (exit, row * vw + pinned(ex, center[1], width, vw))
        }));
        if let Some(hwc) = &self.hwc {
            hwc.write_view(view, &self.pinned_exits, out);
        }
        Ok(())
    }
}

/// `Ok` when a caller's buffer has the length the spec needs.
fn check_buffer(what: &'static str, found: usize, expected: usize) -> Result<(), ObservationError> {
    if found == expected {
        Ok(())
    } else {
        Err(ObservationError::BufferSize {
            what,
            found,
            expected,
        })
    }
}

/// Bit-plane packing by 8x8 bit-matrix transposes (portable).
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
fn pack_planes_scalar(compact: &[u32], n_channels: usize, plane_bytes: usize, out: &mut [u8]) {
    for byte_index in 0..n_channels.div_ceil(8) {
        let shift = 8 * byte_index;
        let channels_here = (n_channels - shift).min(8);
        for (group, cells) in compact.chunks_exact(8).take(plane_bytes).enumerate() {
            let matrix = cells.iter().enumerate().fold(0u64, |m, (b, &v)| {
                m | ((((v >> shift) & 0xFF) as u64) << (8 * b))
            });
            let transposed = transpose8(matrix).to_le_bytes();
            for (k, &byte) in transposed.iter().enumerate().take(channels_here) {
                out[(shift + k) * plane_bytes + group] = byte;
            }
        }
    }
}

/// Bit-plane packing with SSE2 `movemask`: 16 cells of one channel per instruction.
#[cfg(target_arch = "x86_64")]
fn pack_planes_sse2(compact: &[u32], n_channels: usize, plane_bytes: usize, out: &mut [u8]) {
    use std::arch::x86_64::*;
    debug_assert_eq!(compact.len() % 16, 0);
    debug_assert!(out.len() >= n_channels * plane_bytes);
    let lanes = n_channels.div_ceil(8);
    // SAFETY: SSE2 is part of the x86_64 baseline, so these intrinsics are always available;
    // every load reads 16 bytes inside a `chunks_exact(16)` chunk of u32s (64 bytes).
    unsafe {
        let byte_mask = _mm_set1_epi32(0xFF);
        for lane in 0..lanes {
            let shift = _mm_cvtsi32_si128((8 * lane) as i32);
            let channels_here = (n_channels - 8 * lane).min(8);
            let planes = &mut out[8 * lane * plane_bytes..(8 * lane + channels_here) * plane_bytes];
            for (group, chunk) in compact.chunks_exact(16).enumerate() {
                let p = chunk.as_ptr() as *const __m128i;
                let b = [
                    _mm_loadu_si128(p),
                    _mm_loadu_si128(p.add(1)),
                    _mm_loadu_si128(p.add(2)),
                    _mm_loadu_si128(p.add(3)),
                ]
                .map(|w| _mm_and_si128(_mm_srl_epi32(w, shift), byte_mask));
                let mut bytes =
                    _mm_packus_epi16(_mm_packs_epi32(b[0], b[1]), _mm_packs_epi32(b[2], b[3]));
                // movemask reads bit 7 of each byte; doubling the bytes moves the next bit up.
                let mut masks = [0u16; 8];
                for k in (0..8).rev() {
                    masks[k] = _mm_movemask_epi8(bytes) as u16;
                    bytes = _mm_add_epi8(bytes, bytes);
                }
                let first_byte = 2 * group;
                let both = first_byte + 1 < plane_bytes;
                for (k, plane) in planes.chunks_exact_mut(plane_bytes).enumerate() {
                    let [lo, hi] = masks[k].to_le_bytes();
                    plane[first_byte] = lo;
                    if both {
                        plane[first_byte + 1] = hi;
                    }
                }
            }
        }
    }
}

// View index of an exit: wrapped offset from the agent, clamped into the window.
#[inline]
fn pinned(exit: usize, center: usize, size: usize, view: usize) -> usize {
    let half = (size / 2) as isize;
    let offset = (exit as isize - center as isize + half).rem_euclid(size as isize) - half;
    (offset + (view / 2) as isize).clamp(0, view as isize - 1) as usize
}

// 8x8 bit-matrix transpose (Hacker's Delight): bit 8r+c moves to bit 8c+r.
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline]
fn transpose8(mut x: u64) -> u64 {
    let t = (x ^ (x >> 7)) & 0x00AA_00AA_00AA_00AA;
    x ^= t ^ (t << 7);
    let t = (x ^ (x >> 14)) & 0x0000_CCCC_0000_CCCC;
    x ^= t ^ (t << 14);
    let t = (x ^ (x >> 28)) & 0x0000_0000_F0F0_F0F0;
    x ^= t ^ (t << 28);
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transpose_is_an_involution_and_moves_bits() {
        let x = 0x0123_4567_89AB_CDEFu64;
        assert_eq!(transpose8(transpose8(x)), x);
        for r in 0..8 {
            for c in 0..8 {
                let bit = 1u64 << (8 * r + c);
                assert_eq!(transpose8(bit), 1u64 << (8 * c + r));
            }
        }
    }

    #[test]
    fn pack_then_unpack_matches_direct_build() {
        let (h, w) = (7, 9);
        let board: Vec<Cell> = (0..h * w)
            .map(|i| (i as u16).wrapping_mul(7919) & !UNUSED)
            .collect();
        let goals: Vec<Cell> = (0..h * w)
            .map(|i| ((i as u16).wrapping_mul(31) & 7) << 9)
            .collect();
        let few = |channels: Vec<u8>| ObservationSpec {
            channels,
            ..ObservationSpec::env_default()
        };
        let specs = [
            ObservationSpec::env_default(),
            ObservationSpec::training(),
            few(vec![0, 1, 9]),
            few((0..8).collect()),
            few((0..10).collect()),
            few((0..32).collect()),
        ];
        for spec in specs {
            let mut builder = ObservationBuilder::new(spec.clone()).unwrap();
            let mut packed = vec![0u8; spec.packed_len()];
            builder
                .pack(&board, &goals, h, w, [3, 4], &[10], &mut packed)
                .unwrap();
            let mut direct = Vec::new();
            builder.build_u8_hwc(&board, &goals, h, w, [3, 4], &[10], &mut direct);
            let mut hwc = vec![0f32; spec.unpacked_len()];
            builder.unpack_f32(&packed, &mut hwc, Layout::Hwc).unwrap();
            let as_u8: Vec<u8> = hwc.iter().map(|&v| v as u8).collect();
            assert_eq!(as_u8, direct);
            let mut short = vec![0u8; spec.unpacked_len() - 1];
            assert!(matches!(
                builder.write_u8_hwc(&board, &goals, h, w, [3, 4], &[10], &mut short),
                Err(ObservationError::BufferSize { .. })
            ));
            let mut chw = vec![0f32; spec.unpacked_len()];
            builder.unpack_f32(&packed, &mut chw, Layout::Chw).unwrap();
            let c = spec.channels.len();
            for i in 0..spec.cells() {
                for k in 0..c {
                    assert_eq!(chw[k * spec.cells() + i], hwc[i * c + k]);
                }
            }
        }
    }

    #[test]
    fn uint8_views_follow_a_changing_board_and_agree_with_packing() {
        // Boards smaller and larger than the views, several exits, and views centred
        // everywhere, with the board changing a few cells (and its size) between calls and
        // the packed layout asked for in between; the reference is a fresh builder's.
        let mut rng = crate::rng::Pcg64::from_seed(9);
        let few = |channels: Vec<u8>, view: usize| ObservationSpec {
            channels,
            view_height: view,
            view_width: view + 2,
            ..ObservationSpec::env_default()
        };
        let specs = [
            ObservationSpec::env_default(),
            ObservationSpec::training(),
            ObservationSpec::release(),
            few(vec![0, 1, 9, 25], 5),
            few((0..32).collect(), 3),
        ];
        for spec in specs {
            let mut builder = ObservationBuilder::new(spec.clone()).unwrap();
            for (h, w) in [(7, 9), (26, 26), (7, 9), (4, 30)] {
                let mut board: Vec<Cell> = (0..h * w)
                    .map(|_| rng.next_u32() as u16 & !UNUSED)
                    .collect();
                let mut goals: Vec<Cell> = (0..h * w)
                    .map(|_| ((rng.next_u32() & 7) as u16) << 9)
                    .collect();
                let exits = [rng.choice(h * w), rng.choice(h * w), rng.choice(h * w)];
                for step in 0..12 {
                    for _ in 0..3 {
                        let i = rng.choice(h * w);
                        board[i] = rng.next_u32() as u16 & !UNUSED;
                        goals[(i * 7) % (h * w)] = ((rng.next_u32() & 7) as u16) << 9;
                    }
                    let center = [rng.choice(h), rng.choice(w)];
                    let exit_locs = &exits[..step % 4];
                    let mut packed = vec![0u8; spec.packed_len()];
                    if step % 3 == 0 {
                        builder
                            .pack(&board, &goals, h, w, center, exit_locs, &mut packed)
                            .unwrap();
                    }
                    let mut direct = vec![0u8; spec.unpacked_len()];
                    builder
                        .write_u8_hwc(&board, &goals, h, w, center, exit_locs, &mut direct)
                        .unwrap();
                    // The reference starts from empty caches.
                    ObservationBuilder::new(spec.clone())
                        .unwrap()
                        .pack(&board, &goals, h, w, center, exit_locs, &mut packed)
                        .unwrap();
                    let mut hwc = vec![0f32; spec.unpacked_len()];
                    builder.unpack_f32(&packed, &mut hwc, Layout::Hwc).unwrap();
                    let as_u8: Vec<u8> = hwc.iter().map(|&v| v as u8).collect();
                    assert_eq!(as_u8, direct, "{h}x{w} step {step} view {center:?}");
                }
            }
        }
    }

    #[test]
    fn scalar_and_simd_packing_agree() {
        let mut rng = crate::rng::Pcg64::from_seed(5);
        for cells in [1usize, 7, 16, 225, 625, 1000] {
            for n_channels in [1usize, 8, 15, 19, 32] {
                let mut compact: Vec<u32> = (0..cells)
                    .map(|_| rng.next_u32() & ((1u64 << n_channels) - 1) as u32)
                    .collect();
                compact.resize(cells.div_ceil(16) * 16, 0);
                let plane_bytes = cells.div_ceil(8);
                let mut a = vec![0u8; n_channels * plane_bytes];
                pack_planes_scalar(&compact, n_channels, plane_bytes, &mut a);
                #[cfg(target_arch = "x86_64")]
                {
                    let mut b = vec![0u8; n_channels * plane_bytes];
                    pack_planes_sse2(&compact, n_channels, plane_bytes, &mut b);
                    assert_eq!(a, b, "cells {cells}, channels {n_channels}");
                }
                for (i, &v) in compact[..cells].iter().enumerate() {
                    for k in 0..n_channels {
                        assert_eq!(
                            (a[k * plane_bytes + i / 8] >> (i % 8)) & 1,
                            ((v >> k) & 1) as u8
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn wrong_buffer_is_an_error() {
        let mut builder = ObservationBuilder::new(ObservationSpec::training()).unwrap();
        let board = vec![0; 4];
        let err = builder.pack(&board, &board, 2, 2, [0, 0], &[], &mut [0u8; 3]);
        assert!(matches!(err, Err(ObservationError::BufferSize { .. })));
        let bad = ObservationSpec {
            channels: vec![40],
            ..ObservationSpec::training()
        };
        assert!(ObservationBuilder::new(bad).is_err());
    }
}
