//! Full-board RGB rendering (our own palette, 14 px per cell) and the aux-reward frame:
//! grey by 0.299/0.587/0.114, average-pooled 5x5 with stride 4, values in [0, 1].

use crate::cell::*;

/// Pixels per cell side.
pub const CELL_PX: usize = 14;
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

type Rgb = [u8; 3];

// Colours of the eight cell colours when drawn as life (gray .. white).
const LIFE_RGB: [Rgb; 8] = [
    [150, 150, 150],
    [220, 50, 50],
    [60, 190, 70],
    [230, 200, 40],
    [60, 100, 230],
    [200, 60, 200],
    [50, 200, 210],
    [245, 245, 245],
];

const BACKGROUND: Rgb = [18, 18, 22];
const WALL_RGB: Rgb = [120, 120, 128];
const CRATE_RGB: Rgb = [150, 105, 55];
const TREE_RGB: Rgb = [35, 110, 40];
const AGENT_RGB: Rgb = [250, 250, 250];
const EXIT_CLOSED: Rgb = [120, 40, 40];
const EXIT_OPEN: Rgb = [240, 60, 60];

fn tint(color: Rgb, amount: f32) -> Rgb {
    let mix = |c: u8, b: u8| (b as f32 + (c as f32 - b as f32) * amount).round() as u8;
    [
        mix(color[0], BACKGROUND[0]),
        mix(color[1], BACKGROUND[1]),
        mix(color[2], BACKGROUND[2]),
    ]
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
    let goal_color = color_index(goal);
    // White goals only mark the buffer between regions; like the observation, leave them out.
    let background = if goal_color == 0 || goal_color == 7 {
        BACKGROUND
    } else {
        tint(LIFE_RGB[goal_color], 0.3)
    };
    let color = LIFE_RGB[color_index(cell)];
    let orientation_dir = orientation(cell);
    let half = (CELL_PX - 1) as f32 / 2.0;
    for y in 0..CELL_PX {
        for x in 0..CELL_PX {
            let (fy, fx) = (y as f32 - half, x as f32 - half);
            let inner = x >= 1 && y >= 1 && x < CELL_PX - 1 && y < CELL_PX - 1;
            let disc = fy * fy + fx * fx <= (half - 1.0) * (half - 1.0);
            let ring = disc && fy * fy + fx * fx >= (half - 3.5) * (half - 3.5);
            let pixel: Rgb = if cell & AGENT != 0 {
                // A triangle pointing in the agent's direction.
                let (along, across) = match orientation_dir {
                    0 => (-fy, fx),
                    1 => (fx, fy),
                    2 => (fy, fx),
                    _ => (-fx, fy),
                };
                if along <= half - 1.0
                    && across.abs() <= (half - 1.0 - along) / 2.0 + 0.5
                    && along >= -half + 1.0
                {
                    if cell & EXIT != 0 {
                        EXIT_OPEN
                    } else {
                        AGENT_RGB
                    }
                } else {
                    background
                }
            } else if cell & EXIT != 0 {
                let open = cell & COLOR_R != 0;
                if inner && (x % 4 < 2) == (y % 4 < 2) {
                    if open {
                        EXIT_OPEN
                    } else {
                        EXIT_CLOSED
                    }
                } else {
                    background
                }
            } else if cell & SPAWNING != 0 {
                if ring || (disc && (x + y) % 3 == 0) {
                    color
                } else {
                    background
                }
            } else if cell & ALIVE != 0 {
                if cell & FROZEN != 0 {
                    // Trees, plants, weeds and parasites: a dark disc with a coloured ring.
                    if ring {
                        color
                    } else if disc {
                        TREE_RGB
                    } else {
                        background
                    }
                } else if disc {
                    if cell & DESTRUCTIBLE == 0 && !ring {
                        tint(color, 0.6)
                    } else {
                        color
                    }
                } else {
                    background
                }
            } else if cell & FROZEN != 0 {
                let base = if cell & MOVABLE != 0 {
                    CRATE_RGB
                } else {
                    WALL_RGB
                };
                let edge = !inner || x == 1 || y == 1 || x == CELL_PX - 2 || y == CELL_PX - 2;
                if cell & (PRESERVING | INHIBITING) != 0 && disc && !ring {
                    color
                } else if edge {
                    tint(base, 0.7)
                } else {
                    base
                }
            } else {
                background
            };
            let py = row * CELL_PX + y;
            let px = col * CELL_PX + x;
            let offset = (py * image.width + px) * 3;
            image.pixels[offset..offset + 3].copy_from_slice(&pixel);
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
    let rows = (image.height.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1;
    let cols = (image.width.saturating_sub(POOL_SIZE)) / POOL_STRIDE + 1;
    let grey: Vec<f32> = image
        .pixels
        .chunks_exact(3)
        .map(|p| (0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32) / 255.0)
        .collect();
    out.clear();
    out.reserve(rows * cols);
    let norm = 1.0 / (POOL_SIZE * POOL_SIZE) as f32;
    for r in 0..rows {
        for c in 0..cols {
            let mut sum = 0.0f32;
            for dy in 0..POOL_SIZE {
                let base = (r * POOL_STRIDE + dy) * image.width + c * POOL_STRIDE;
                sum += grey[base..base + POOL_SIZE].iter().sum::<f32>();
            }
            out.push((sum * norm).clamp(0.0, 1.0));
        }
    }
    (rows, cols)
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
