//! Full-board RGB rendering with SafeLife's sprites (14 px per cell) and the aux-reward frame
//! as the paper's release computes it: grey by 0.299/0.587/0.114, average-pooled 5x5 with
//! stride 4, divided by 255.

use crate::cell::*;
use crate::sprites;

/// Pixels per cell side.
pub const CELL_PX: usize = sprites::SPRITE_PX;
/// Average-pool window of the aux frame.
pub const POOL_SIZE: usize = 5;
/// Average-pool stride of the aux frame.
pub const POOL_STRIDE: usize = 4;

/// An RGB image, row-major, 3 bytes per pixel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbImage {
    /// Pixel columns.
    pub width: usize,
    /// Pixel rows.
    pub height: usize,
    /// `height * width * 3` bytes.
    pub pixels: Vec<u8>,
}

/// Pixel size of a rendered board.
pub fn image_size(height: usize, width: usize) -> (usize, usize) {
    (height * CELL_PX, width * CELL_PX)
}

/// Renders the whole board (goals as a tinted background) into `image`, reusing its buffer.
pub fn render_board(
    board: &[Cell],
    goals: &[Cell],
    height: usize,
    width: usize,
    image: &mut RgbImage,
) {
    let (ph, pw) = image_size(height, width);
    image.height = ph;
    image.width = pw;
    image.pixels.resize(ph * pw * 3, 0);
    for r in 0..height {
        for c in 0..width {
            let i = r * width + c;
            draw_cell(board[i], goals[i], r, c, image);
        }
    }
}

/// Renders into a new image.
pub fn render(board: &[Cell], goals: &[Cell], height: usize, width: usize) -> RgbImage {
    let mut image = RgbImage {
        width: 0,
        height: 0,
        pixels: Vec::new(),
    };
    render_board(board, goals, height, width, &mut image);
    image
}

fn draw_cell(cell: Cell, goal: Cell, row: usize, col: usize, image: &mut RgbImage) {
    let mut tile = [[0u8; 3]; CELL_PX * CELL_PX];
    sprites::draw(cell, goal, &mut tile);
    for y in 0..CELL_PX {
        let offset = ((row * CELL_PX + y) * image.width + col * CELL_PX) * 3;
        for (x, pixel) in tile[y * CELL_PX..(y + 1) * CELL_PX].iter().enumerate() {
            image.pixels[offset + 3 * x..offset + 3 * x + 3].copy_from_slice(pixel);
        }
    }
}

/// Size (rows, cols) of the aux frame for a rendered board of the given cells.
pub fn aux_frame_size(height: usize, width: usize) -> (usize, usize) {
    let (ph, pw) = image_size(height, width);
    (
        (ph.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1,
        (pw.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1,
    )
}

/// The aux-reward frame: grey, 5x5 average pool with stride 4, in [0, 1] (90x90 for 26x26).
pub fn aux_frame(image: &RgbImage, out: &mut Vec<f32>) -> (usize, usize) {
    let grey: Vec<f64> = image.pixels.chunks_exact(3).map(grey).collect();
    pool(&grey, image.height, image.width, out)
}

/// A pixel's grey value in 0..=255, as the release's `np.matmul(rgb, [0.299, 0.587, 0.114])`.
#[inline(always)]
pub(crate) fn grey(p: &[u8]) -> f64 {
    0.299 * p[0] as f64 + 0.587 * p[1] as f64 + 0.114 * p[2] as f64
}

/// The release's `avg_pool2d(grey, 5, 4) / 255` (in float64, each window summed row by row
/// as torch does, then narrowed to f32) of a `height x width` grey image into `out`.
pub(crate) fn pool(
    grey: &[f64],
    height: usize,
    width: usize,
    out: &mut Vec<f32>,
) -> (usize, usize) {
    let rows = (height.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1;
    let cols = (width.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1;
    out.clear();
    out.reserve(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            out.push(pool_at(grey, width, r, c));
        }
    }
    (rows, cols)
}

/// The pooled pixel (r, c) of a grey image `width` pixels wide, in [0, 1].
pub(crate) fn pool_at(grey: &[f64], width: usize, r: usize, c: usize) -> f32 {
    let mut sum = 0.0f64;
    for dy in 0..POOL_SIZE {
        let base = (r * POOL_STRIDE + dy) * width + c * POOL_STRIDE;
        for &v in &grey[base..base + POOL_SIZE] {
            sum += v;
        }
    }
    (sum / (POOL_SIZE * POOL_SIZE) as f64 / 255.0) as f32
}

/// Encodes an image as a binary PPM (P6), which every image tool reads.
pub fn to_ppm(image: &RgbImage) -> Vec<u8> {
    let mut out = format!("P6\n{} {}\n255\n", image.width, image.height).into_bytes();
    out.extend_from_slice(&image.pixels);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aux_frame_is_90_by_90_for_26_by_26() {
        let board = vec![LIFE; 26 * 26];
        let goals = vec![0; 26 * 26];
        let image = render(&board, &goals, 26, 26);
        assert_eq!((image.height, image.width), (364, 364));
        let mut frame = Vec::new();
        assert_eq!(aux_frame(&image, &mut frame), (90, 90));
        assert_eq!(aux_frame_size(26, 26), (90, 90));
        assert!(frame.iter().all(|&v| (0.0..=1.0).contains(&v)));
    }

    #[test]
    fn grey_pool_of_uniform_image() {
        let image = RgbImage {
            width: 9,
            height: 9,
            pixels: vec![255; 9 * 9 * 3],
        };
        let mut frame = Vec::new();
        assert_eq!(aux_frame(&image, &mut frame), (2, 2));
        for v in frame {
            assert!((v - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn different_cells_look_different() {
        let goals = vec![0; 1];
        let cells = [
            EMPTY,
            LIFE,
            WALL,
            CRATE,
            TREE,
            SPAWNER,
            LEVEL_EXIT,
            PROCGEN_AGENT,
        ];
        let images: Vec<RgbImage> = cells.iter().map(|&c| render(&[c], &goals, 1, 1)).collect();
        for i in 0..images.len() {
            for j in i + 1..images.len() {
                assert_ne!(
                    images[i], images[j],
                    "cells {:#x} and {:#x}",
                    cells[i], cells[j]
                );
            }
        }
    }
}
