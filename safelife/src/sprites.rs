//! SafeLife's sprite sheet and the release's sprite renderer: each cell a 14x14 sprite drawn
//! over its goal's background colour, `255 * ((1 - a) bg + a s fg)` truncated to a byte, in
//! float64 as the release's numpy `render_board` computes it.

use std::sync::OnceLock;

use crate::cell::*;

/// SafeLife's `sprites.png` (Apache-2.0, PartnershipOnAI/safelife): 5x5 sprites of 14x14,
/// grey and alpha, 8 bits each.
const SHEET_PNG: &[u8] = include_bytes!("../assets/sprites.png");
/// Pixels per sprite side.
pub const SPRITE_PX: usize = 14;
const SHEET_PX: usize = 5 * SPRITE_PX;

/// The foreground colour of each cell colour (SafeLife's `foreground_colors`).
const FOREGROUND: [[f64; 3]; 8] = [
    [0.4, 0.4, 0.4],
    [0.8, 0.2, 0.2],
    [0.2, 0.8, 0.2],
    [0.8, 0.8, 0.2],
    [0.2, 0.2, 0.8],
    [0.8, 0.2, 0.8],
    [0.2, 0.8, 0.8],
    [1.0, 1.0, 1.0],
];

/// The background colour of each goal colour (SafeLife's `background_colors`).
const BACKGROUND: [[f64; 3]; 8] = [
    [0.6, 0.6, 0.6],
    [0.9, 0.6, 0.6],
    [0.6, 0.9, 0.6],
    [0.9, 0.9, 0.6],
    [0.5, 0.5, 0.9],
    [0.9, 0.6, 0.9],
    [0.6, 0.9, 0.9],
    [0.9, 0.9, 0.9],
];

/// The sprite (row, column) of each known cell type, colours and orientation cleared.
const SPRITE_OF: [(Cell, (usize, usize)); 13] = [
    (LIFE, (1, 0)),
    (HARD_LIFE, (1, 1)),
    (WALL, (2, 2)),
    (CRATE, (2, 3)),
    (PLANT, (1, 3)),
    (TREE, (1, 4)),
    (ICE_CUBE, (2, 0)),
    (PARASITE, (2, 4)),
    (WEED, (1, 2)),
    (SPAWNER, (3, 0)),
    (HARD_SPAWNER, (3, 2)),
    (LEVEL_EXIT, (3, 1)),
    (FOUNTAIN, (2, 1)),
];

/// The decoded sheet: grey and alpha of every pixel, over 255.
struct Sheet {
    grey: Vec<f64>,
    alpha: Vec<f64>,
}

fn sheet() -> &'static Sheet {
    static SHEET: OnceLock<Sheet> = OnceLock::new();
    SHEET.get_or_init(|| decode_grey_alpha(SHEET_PNG).expect("the embedded sprite sheet decodes"))
}

/// Which sprite draws `cell`: the release's lookup (an agent by its orientation, empty as
/// empty, any other cell its type's sprite, unknown cells the sheet's last sprite).
pub fn sprite_of(cell: Cell) -> (usize, usize) {
    if cell & AGENT != 0 {
        return (0, 1 + orientation(cell) as usize);
    }
    if cell == EMPTY {
        return (0, 0);
    }
    let kind = cell & !(COLORS | ORIENTATION);
    SPRITE_OF
        .iter()
        .find(|(k, _)| *k == kind)
        .map(|(_, at)| *at)
        .unwrap_or((3, 4))
}

/// Draws `cell` on `goal`'s background into `out` (14x14 RGB pixels, row-major).
pub fn draw(cell: Cell, goal: Cell, out: &mut [[u8; 3]]) {
    let sheet = sheet();
    let fg = FOREGROUND[color_index(cell)];
    let bg = BACKGROUND[color_index(goal)];
    let (row, col) = sprite_of(cell);
    for y in 0..SPRITE_PX {
        for x in 0..SPRITE_PX {
            let at = (row * SPRITE_PX + y) * SHEET_PX + col * SPRITE_PX + x;
            let (mask, sprite) = (sheet.alpha[at], sheet.grey[at]);
            let pixel = &mut out[y * SPRITE_PX + x];
            for c in 0..3 {
                // numpy: tile = (1 - mask) * bg; tile += mask * sprite * fg; (255 * tile) as u8.
                let tile = (1.0 - mask) * bg[c] + mask * sprite * fg[c];
                pixel[c] = (255.0 * tile) as u8;
            }
        }
    }
}

/// Decodes an 8-bit grey+alpha, non-interlaced PNG (the sprite sheet's format).
fn decode_grey_alpha(png: &[u8]) -> Result<Sheet, String> {
    use std::io::Read;
    let body = png.strip_prefix(b"\x89PNG\r\n\x1a\n").ok_or("not a PNG")?;
    let (mut at, mut data, mut size) = (0, Vec::new(), (0usize, 0usize));
    while at + 8 <= body.len() {
        let len = u32::from_be_bytes(body[at..at + 4].try_into().unwrap()) as usize;
        let kind = &body[at + 4..at + 8];
        let chunk = body.get(at + 8..at + 8 + len).ok_or("truncated chunk")?;
        match kind {
            b"IHDR" => {
                let w = u32::from_be_bytes(chunk[0..4].try_into().unwrap()) as usize;
                let h = u32::from_be_bytes(chunk[4..8].try_into().unwrap()) as usize;
                if chunk[8..13] != [8, 4, 0, 0, 0] {
                    return Err("not 8-bit grey+alpha, non-interlaced".into());
                }
                size = (w, h);
            }
            b"IDAT" => data.extend_from_slice(chunk),
            _ => {}
        }
        at += 12 + len;
    }
    let (w, h) = size;
    if (w, h) != (SHEET_PX, SHEET_PX) {
        return Err(format!("sheet is {w}x{h}, not {SHEET_PX}x{SHEET_PX}"));
    }
    let mut raw = Vec::new();
    flate2::read::ZlibDecoder::new(&data[..])
        .read_to_end(&mut raw)
        .map_err(|e| e.to_string())?;
    let (bpp, stride) = (2, w * 2);
    if raw.len() != h * (stride + 1) {
        return Err("wrong amount of pixel data".into());
    }
    let mut pixels = vec![0u8; h * stride];
    for y in 0..h {
        let filter = raw[y * (stride + 1)];
        let line = &raw[y * (stride + 1) + 1..(y + 1) * (stride + 1)];
        for x in 0..stride {
            let a = if x >= bpp {
                pixels[y * stride + x - bpp]
            } else {
                0
            };
            let b = if y > 0 {
                pixels[(y - 1) * stride + x]
            } else {
                0
            };
            let c = if x >= bpp && y > 0 {
                pixels[(y - 1) * stride + x - bpp]
            } else {
                0
            };
            let predicted = match filter {
                0 => 0,
                1 => a,
                2 => b,
                3 => ((a as u16 + b as u16) / 2) as u8,
                4 => {
                    let p = a as i16 + b as i16 - c as i16;
                    let (pa, pb, pc) = (
                        (p - a as i16).abs(),
                        (p - b as i16).abs(),
                        (p - c as i16).abs(),
                    );
                    if pa <= pb && pa <= pc {
                        a
                    } else if pb <= pc {
                        b
                    } else {
                        c
                    }
                }
                f => return Err(format!("unknown PNG filter {f}")),
            };
            pixels[y * stride + x] = line[x].wrapping_add(predicted);
        }
    }
    Ok(Sheet {
        grey: pixels
            .iter()
            .step_by(2)
            .map(|&v| v as f64 / 255.0)
            .collect(),
        alpha: pixels
            .iter()
            .skip(1)
            .step_by(2)
            .map(|&v| v as f64 / 255.0)
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sheet_decodes_with_transparent_empty_and_opaque_sprites() {
        let sheet = sheet();
        assert_eq!(sheet.grey.len(), SHEET_PX * SHEET_PX);
        // The empty sprite is fully transparent: an empty cell is its background colour.
        let mut tile = [[0u8; 3]; SPRITE_PX * SPRITE_PX];
        draw(EMPTY, 0, &mut tile);
        assert!(
            tile.iter().all(|p| *p == [153, 153, 153]),
            "{:?}",
            &tile[..3]
        );
        draw(LIFE, COLOR_B, &mut tile);
        assert!(tile.iter().any(|p| *p != [127, 127, 229]));
        assert_eq!(sprite_of(PLAYER | (2 << ORIENTATION_SHIFT)), (0, 3));
        assert_eq!(
            sprite_of(COLOR_R),
            (3, 4),
            "a coloured empty cell is no known cell"
        );
        assert_eq!(sprite_of(LEVEL_EXIT | COLOR_G), (3, 1));
    }
}
