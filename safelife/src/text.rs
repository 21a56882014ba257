//! Text rendering of a board for terminals: SafeLife's glyphs, with ANSI colour on request.

use std::fmt::Write;

use crate::cell::*;

// 256-colour codes for the cell colours (gray .. white) and for goal backgrounds.
const FOREGROUND: [u8; 8] = [250, 196, 40, 220, 33, 201, 51, 231];
const GOAL_BACKGROUND: [u8; 8] = [0, 52, 22, 58, 17, 53, 23, 236];

/// Draws the board, one glyph per cell followed by a space; goals tint the background when
/// `color` is set, and are shown as lower-case letters on empty cells otherwise.
pub fn board_to_text(
    board: &[Cell],
    goals: &[Cell],
    height: usize,
    width: usize,
    color: bool,
) -> String {
    let mut out = String::with_capacity(height * (width * 12 + 8));
    for r in 0..height {
        for c in 0..width {
            let i = r * width + c;
            let cell = board[i];
            let goal_color = color_index(goals[i]);
            let mut ch = glyph(cell);
            if color {
                let fg = if cell & EXIT != 0 && cell & AGENT == 0 {
                    if cell & COLOR_R != 0 {
                        196
                    } else {
                        244
                    }
                } else if cell & (ALIVE | SPAWNING) != 0 || cell & AGENT != 0 {
                    FOREGROUND[color_index(cell)]
                } else {
                    244
                };
                let _ = write!(
                    out,
                    "\x1b[38;5;{fg}m\x1b[48;5;{}m{ch} ",
                    GOAL_BACKGROUND[goal_color]
                );
            } else {
                if cell == EMPTY && goal_color != 0 {
                    ch = ['.', 'r', 'g', 'y', 'b', 'm', 'c', ','][goal_color];
                }
                out.push(ch);
                out.push(' ');
            }
        }
        if color {
            out.push_str("\x1b[0m");
        }
        out.push('\n');
    }
    out
}

/// The legend for [`board_to_text`].
pub const LEGEND: &str = "> agent  z life  Z hard life  # wall  % crate  T tree  & plant  = ice cube  @ weed  ! parasite  + fountain  s spawner  S hard spawner  X exit";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_text_shows_glyphs_and_goals() {
        let board = [PROCGEN_AGENT | 0x1000, LIFE, WALL, EMPTY];
        let goals = [0, 0, 0, COLOR_B];
        assert_eq!(board_to_text(&board, &goals, 2, 2, false), "> z \n# b \n");
        assert!(board_to_text(&board, &goals, 2, 2, true).contains("\x1b[38;5;"));
    }
}
