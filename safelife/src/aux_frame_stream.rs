//! Aux frames of several envs' boards, step after step: each env keeps its grey image and
//! pooled frame, and a new board redraws only the cells that changed since that env's last
//! frame and re-pools only the frame pixels over them. Bit-identical to
//! [`AuxFrameRenderer::render`], which draws and pools the whole board.

use crate::aux_frame::AuxFrameRenderer;
use crate::cell::Cell;
use crate::render::{self, CELL_PX, POOL_SIZE, POOL_STRIDE};

/// One env's last board and what was drawn from it.
struct EnvFrame {
    height: usize,
    width: usize,
    board: Vec<Cell>,
    goals: Vec<Cell>,
    grey: Vec<f64>,
    frame: Vec<f32>,
    rows: usize,
    cols: usize,
}

/// Draws aux frames env by env, keeping each env's last frame.
#[derive(Default)]
pub struct AuxFrameStreams {
    renderer: AuxFrameRenderer,
    envs: Vec<Option<EnvFrame>>,
    /// Frame pixels to re-pool (scratch).
    dirty: Vec<bool>,
}

impl AuxFrameStreams {
    /// Streams with no frames yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The aux frame of env `env`'s board (`height x width` cells) and its (rows, cols).
    pub fn render(
        &mut self,
        env: usize,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
    ) -> (&[f32], (usize, usize)) {
        if self.envs.len() <= env {
            self.envs.resize_with(env + 1, || None);
        }
        let fits = self.envs[env]
            .as_ref()
            .is_some_and(|f| (f.height, f.width) == (height, width));
        if !fits {
            self.envs[env] = Some(self.draw_whole(board, goals, height, width));
        } else {
            self.redraw_changes(env, board, goals);
        }
        let f = self.envs[env].as_ref().expect("drawn just above");
        (&f.frame, (f.rows, f.cols))
    }

    fn draw_whole(
        &mut self,
        board: &[Cell],
        goals: &[Cell],
        height: usize,
        width: usize,
    ) -> EnvFrame {
        let (ph, pw) = render::image_size(height, width);
        let mut grey = vec![0.0; ph * pw];
        for r in 0..height {
            for c in 0..width {
                let i = r * width + c;
                copy_tile(&mut grey, pw, r, c, self.renderer.tile(board[i], goals[i]));
            }
        }
        let mut frame = Vec::new();
        let (rows, cols) = render::pool(&grey, ph, pw, &mut frame);
        EnvFrame {
            height,
            width,
            board: board.to_vec(),
            goals: goals.to_vec(),
            grey,
            frame,
            rows,
            cols,
        }
    }

    fn redraw_changes(&mut self, env: usize, board: &[Cell], goals: &[Cell]) {
        let f = self.envs[env].as_mut().expect("a frame to update");
        let (_, pw) = render::image_size(f.height, f.width);
        self.dirty.clear();
        self.dirty.resize(f.rows * f.cols, false);
        let mut any = false;
        for r in 0..f.height {
            for c in 0..f.width {
                let i = r * f.width + c;
                if board[i] == f.board[i] && goals[i] == f.goals[i] {
                    continue;
                }
                (f.board[i], f.goals[i]) = (board[i], goals[i]);
                copy_tile(
                    &mut f.grey,
                    pw,
                    r,
                    c,
                    self.renderer.tile(board[i], goals[i]),
                );
                for fr in covering(r, f.rows) {
                    for fc in covering(c, f.cols) {
                        self.dirty[fr * f.cols + fc] = true;
                    }
                }
                any = true;
            }
        }
        if !any {
            return;
        }
        for (k, _) in self.dirty.iter().enumerate().filter(|(_, d)| **d) {
            f.frame[k] = render::pool_at(&f.grey, pw, k / f.cols, k % f.cols);
        }
    }
}

/// Copies a cell's tile into the grey image at cell (r, c).
fn copy_tile(grey: &mut [f64], pw: usize, r: usize, c: usize, tile: &[f64]) {
    for y in 0..CELL_PX {
        let at = (r * CELL_PX + y) * pw + c * CELL_PX;
        grey[at..at + CELL_PX].copy_from_slice(&tile[y * CELL_PX..(y + 1) * CELL_PX]);
    }
}

/// The frame rows (or columns) below `limit` whose pooling windows reach cell row (or
/// column) `cell`.
fn covering(cell: usize, limit: usize) -> std::ops::Range<usize> {
    // Window k covers pixels [k S, k S + P); the cell covers [cell C, cell C + C).
    let (first, last) = (cell * CELL_PX, cell * CELL_PX + CELL_PX - 1);
    let lo = (first + POOL_STRIDE).saturating_sub(POOL_SIZE) / POOL_STRIDE;
    let lo = if lo * POOL_STRIDE + POOL_SIZE <= first {
        lo + 1
    } else {
        lo
    };
    let hi = (last / POOL_STRIDE + 1).min(limit);
    lo.min(hi)..hi
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::procgen::{self, Task};
    use crate::rng::Pcg64;

    #[test]
    fn streamed_frames_are_bit_identical_to_whole_ones() {
        let mut streams = AuxFrameStreams::new();
        let mut whole = AuxFrameRenderer::new();
        let mut want = Vec::new();
        let mut rng = Pcg64::from_seed(8);
        let levels: Vec<_> = [Task::AppendStillEasy, Task::AppendSpawn]
            .iter()
            .map(|&t| procgen::generate(t, 3, 0).expect("a level").level)
            .collect();
        let mut boards: Vec<Vec<Cell>> = levels.iter().map(|l| l.board.clone()).collect();
        for step in 0..40 {
            for (env, level) in levels.iter().enumerate() {
                let board = &mut boards[env];
                // A few cells a step, as a move or a spawner changes them; the whole board
                // once.
                let changes = if step == 20 { board.len() } else { 3 };
                for _ in 0..changes {
                    let i = rng.integers(board.len() as u64) as usize;
                    board[i] = (rng.next_u64() & 0xffff) as Cell;
                }
                let (h, w) = (level.height, level.width);
                let size = whole.render(board, &level.goals, h, w, &mut want);
                let (got, got_size) = streams.render(env, board, &level.goals, h, w);
                assert_eq!(got_size, size);
                let differ = got
                    .iter()
                    .zip(&want)
                    .filter(|(a, b)| a.to_bits() != b.to_bits())
                    .count();
                assert_eq!(differ, 0, "step {step}, env {env}: {differ} pixels differ");
            }
        }
    }

    #[test]
    fn the_windows_over_a_cell_are_the_ones_that_read_it() {
        for limit in [1, 5, 90] {
            for cell in 0..26 {
                let want: Vec<usize> = (0..limit)
                    .filter(|k| {
                        let (a, b) = (k * POOL_STRIDE, k * POOL_STRIDE + POOL_SIZE);
                        a < cell * CELL_PX + CELL_PX && b > cell * CELL_PX
                    })
                    .collect();
                assert_eq!(
                    covering(cell, limit).collect::<Vec<_>>(),
                    want,
                    "cell {cell}"
                );
            }
        }
    }
}
