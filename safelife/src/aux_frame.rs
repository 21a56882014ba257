//! The aux-reward frame drawn grey straight from the board: each (cell, goal colour) is drawn
//! once as a 14x14 grey tile and cached, and tiles are copied into a grey image that is then
//! pooled. Bit-identical to [`render::render_board`] followed by [`render::aux_frame`], which
//! stay the reference.

use std::collections::HashMap;

use crate::cell::{color_index, Cell};
use crate::render::{self, RgbImage, CELL_PX};

/// Draws aux frames, keeping its tile cache and buffers between frames.
#[derive(Default)]
pub struct AuxFrameRenderer {
    tiles: HashMap<(Cell, usize), Box<[f64]>>,
    tile_image: Option<RgbImage>,
    grey: Vec<f64>,
}

impl AuxFrameRenderer {
    /// A renderer with an empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// The grey tile of `cell` over `goal`, drawn once and cached.
    pub(crate) fn tile(&mut self, cell: Cell, goal: Cell) -> &[f64] {
        let key = (cell, color_index(goal));
        let image = &mut self.tile_image;
        self.tiles.entry(key).or_insert_with(|| {
            let image = image.get_or_insert_with(|| render::render(&[0], &[0], 1, 1));
            render::render_board(&[cell], &[goal], 1, 1, image);
            image.pixels.chunks_exact(3).map(render::grey).collect()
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
        let size = render::pool(&grey, ph, pw, out);
        self.grey = grey;
        size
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

    /// `tests/data/aux_frames.json`: random boards (every cell kind, colours, stray bits, an
    /// agent in each orientation) and the frames the release's own Python computes from them
    /// (`tests/data/make_aux_frames.py`: its numpy `render_board`, `preprocess_state` and
    /// torch's `avg_pool2d`).
    #[test]
    fn frames_match_the_release_on_its_own_fixture() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/aux_frames.json"
        ))
        .expect("the fixture");
        let fixture: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut renderer = AuxFrameRenderer::new();
        let mut frame = Vec::new();
        let cases = fixture["cases"].as_array().unwrap();
        assert_eq!(cases.len(), 5);
        for (n, case) in cases.iter().enumerate() {
            let cells = |key: &str| -> Vec<Cell> {
                case[key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_u64().unwrap() as Cell)
                    .collect()
            };
            let (board, goals) = (cells("board"), cells("goals"));
            let h = case["height"].as_u64().unwrap() as usize;
            let w = case["width"].as_u64().unwrap() as usize;
            let want = decode_f32(case["frame_f32_le_base64"].as_str().unwrap());
            let size = renderer.render(&board, &goals, h, w, &mut frame);
            assert_eq!(
                size,
                (
                    case["frame_rows"].as_u64().unwrap() as usize,
                    case["frame_cols"].as_u64().unwrap() as usize
                )
            );
            let differ = frame
                .iter()
                .zip(&want)
                .filter(|(a, b)| a.to_bits() != b.to_bits())
                .count();
            assert_eq!(
                differ,
                0,
                "case {n}: {differ} of {} pixels differ",
                want.len()
            );
        }
    }

    fn decode_f32(text: &str) -> Vec<f32> {
        const ALPHABET: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut bits = 0u32;
        let (mut count, mut bytes) = (0, Vec::new());
        for &c in text.as_bytes().iter().filter(|&&c| c != b'=') {
            let v = ALPHABET.iter().position(|&a| a == c).expect("base64") as u32;
            bits = (bits << 6) | v;
            count += 6;
            if count >= 8 {
                count -= 8;
                bytes.push((bits >> count) as u8);
            }
        }
        bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect()
    }
}
