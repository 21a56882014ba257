//! The aux-reward frame drawn grey straight from the board: each (cell, goal colour) is drawn
//! once as a 14x14 grey tile and cached, tiles are copied into a grey image, and the 5x5
//! stride-4 average pool reuses each row's window sums. Bit-identical to
//! [`render::render_board`] followed by [`render::aux_frame`], which stay the reference.

use std::collections::HashMap;

use crate::cell::{color_index, Cell};
use crate::render::{self, RgbImage, CELL_PX, POOL_SIZE, POOL_STRIDE};

/// Draws aux frames, keeping its tile cache and buffers between frames.
#[derive(Default)]
pub struct AuxFrameRenderer {
    tiles: HashMap<(Cell, usize), Box<[f32]>>,
    tile_image: Option<RgbImage>,
    grey: Vec<f32>,
    window_sums: Vec<f32>,
}

/// A pixel's grey value, with the reference's arithmetic.
#[inline(always)]
fn grey(p: &[u8]) -> f32 {
    (0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32) / 255.0
}

impl AuxFrameRenderer {
    /// A renderer with an empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    fn tile(&mut self, cell: Cell, goal: Cell) -> &[f32] {
        let key = (cell, color_index(goal));
        let image = &mut self.tile_image;
        self.tiles.entry(key).or_insert_with(|| {
            let image = image.get_or_insert_with(|| render::render(&[0], &[0], 1, 1));
            render::render_board(&[cell], &[goal], 1, 1, image);
            image.pixels.chunks_exact(3).map(grey).collect()
        })
    }

    /// The aux frame of a board (`height x width` cells) into `out`; returns (rows, cols).
    pub fn render(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
        out: &mut Vec<f32>,
    ) -> (usize, usize) {
        let (ph, pw) = render::image_size(height, width);
        let (rows, cols) = render::aux_frame_size(height, width);
        let mut grey = std::mem::take(&mut self.grey);
        grey.resize(ph * pw, 0.0);
        for r in 0..height {
            for c in 0..width {
                let i = r * width + c;
                let tile = self.tile(board[i], goals[i]);
                for y in 0..CELL_PX {
                    let at = (r * CELL_PX + y) * pw + c * CELL_PX;
                    grey[at..at + CELL_PX].copy_from_slice(&tile[y * CELL_PX..(y + 1) * CELL_PX]);
                }
            }
        }
        // Each image row's window sums, left to right as the reference adds them; each row
        // serves up to two pooled rows.
        let sums = &mut self.window_sums;
        sums.resize(ph * cols, 0.0);
        for y in 0..ph {
            let line = &grey[y * pw..(y + 1) * pw];
            for c in 0..cols {
                let window = &line[c * POOL_STRIDE..c * POOL_STRIDE + POOL_SIZE];
                sums[y * cols + c] = window.iter().sum::<f32>();
            }
        }
        out.clear();
        out.reserve(rows * cols);
        let norm = 1.0 / (POOL_SIZE * POOL_SIZE) as f32;
        for r in 0..rows {
            for c in 0..cols {
                let mut sum = 0.0f32;
                for dy in 0..POOL_SIZE {
                    sum += sums[(r * POOL_STRIDE + dy) * cols + c];
                }
                out.push((sum * norm).clamp(0.0, 1.0));
            }
        }
        self.grey = grey;
        (rows, cols)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::procgen::{self, Task};
    use crate::rng::Pcg64;

    #[test]
    fn frames_are_bit_identical_to_the_rgb_reference() {
        let mut renderer = AuxFrameRenderer::new();
        let (mut fast, mut reference) = (Vec::new(), Vec::new());
        let mut image = render::render(&[0], &[0], 1, 1);
        let mut rng = Pcg64::from_seed(4);
        for task in [Task::AppendStillEasy, Task::PruneStill, Task::AppendSpawn] {
            for seed in 0..3u64 {
                let level = procgen::generate(task, seed as u128, 0)
                    .expect("a level")
                    .level;
                let mut board = level.board.clone();
                // Scribble random cells over it too, so every kind of cell is drawn.
                for cell in board.iter_mut() {
                    if rng.next_f64() < 0.3 {
                        *cell = (rng.next_u64() & 0xffff) as Cell;
                    }
                }
                let (h, w) = (level.height, level.width);
                render::render_board(&board, &level.goals, h, w, &mut image);
                let want = render::aux_frame(&image, &mut reference);
                let got = renderer.render(&board, &level.goals, h, w, &mut fast);
                assert_eq!(got, want);
                assert!(
                    fast.iter()
                        .zip(&reference)
                        .all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{task:?} seed {seed}: the frames differ"
                );
            }
        }
    }
}
