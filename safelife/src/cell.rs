//! Cell bit flags, colours and named cell types, with SafeLife's exact bit layout.

/// A board or goal cell: a `u16` of bit flags, exactly as SafeLife stores it.
pub type Cell = u16;

/// Obeys the life rule and counts as a live neighbour.
pub const ALIVE: Cell = 0x0001;
/// An agent stands on this cell.
pub const AGENT: Cell = 0x0002;
/// The agent can push or shove it.
pub const PUSHABLE: Cell = 0x0004;
/// The toggle action can delete it.
pub const DESTRUCTIBLE: Cell = 0x0008;
/// Never changed by the board update.
pub const FROZEN: Cell = 0x0010;
/// No live cell in its 3x3 block dies.
pub const PRESERVING: Cell = 0x0020;
/// No dead cell in its 3x3 block is born or spawned.
pub const INHIBITING: Cell = 0x0040;
/// Dead cells in its 3x3 block may spawn life at random.
pub const SPAWNING: Cell = 0x0080;
/// Level exit; on an agent cell it means "this agent may exit now".
pub const EXIT: Cell = 0x0100;
/// Red colour bit.
pub const COLOR_R: Cell = 0x0200;
/// Green colour bit.
pub const COLOR_G: Cell = 0x0400;
/// Blue colour bit.
pub const COLOR_B: Cell = 0x0800;
/// All three colour bits.
pub const COLORS: Cell = 0x0E00;
/// Agent orientation, bits 12-13.
pub const ORIENTATION: Cell = 0x3000;
/// Shift of the orientation bits.
pub const ORIENTATION_SHIFT: u32 = 12;
/// Dragged along when an agent steps away from it.
pub const PULLABLE: Cell = 0x8000;
/// Pushable or pullable.
pub const MOVABLE: Cell = PUSHABLE | PULLABLE;
/// The one bit SafeLife never uses; a cell with it set is invalid.
pub const UNUSED: Cell = 0x4000;

/// Empty space.
pub const EMPTY: Cell = 0;
/// Ordinary (destructible) life.
pub const LIFE: Cell = ALIVE | DESTRUCTIBLE;
/// Indestructible life.
pub const HARD_LIFE: Cell = ALIVE;
/// A wall.
pub const WALL: Cell = FROZEN;
/// A movable block.
pub const CRATE: Cell = FROZEN | PUSHABLE | PULLABLE;
/// A frozen live cell.
pub const TREE: Cell = FROZEN | ALIVE;
/// A movable tree.
pub const PLANT: Cell = FROZEN | ALIVE | PUSHABLE | PULLABLE;
/// A movable block that freezes its neighbours.
pub const ICE_CUBE: Cell = FROZEN | PRESERVING | INHIBITING | PUSHABLE | PULLABLE;
/// A pushable block that inhibits births around it.
pub const PARASITE: Cell = INHIBITING | ALIVE | PUSHABLE | FROZEN;
/// A pushable block that preserves life around it.
pub const WEED: Cell = PRESERVING | ALIVE | PUSHABLE | FROZEN;
/// A wall that preserves life around it.
pub const FOUNTAIN: Cell = PRESERVING | FROZEN;
/// A destructible spawner.
pub const SPAWNER: Cell = FROZEN | SPAWNING | DESTRUCTIBLE;
/// An indestructible spawner.
pub const HARD_SPAWNER: Cell = FROZEN | SPAWNING;
/// A (closed) level exit.
pub const LEVEL_EXIT: Cell = FROZEN | EXIT;
/// SafeLife's `CellTypes.player` (benchmark levels).
pub const PLAYER: Cell = AGENT | PRESERVING | INHIBITING | FROZEN | DESTRUCTIBLE;
/// The procedurally generated agent (`agent0`): not destructible.
pub const PROCGEN_AGENT: Cell = AGENT | FROZEN | PRESERVING | INHIBITING;

/// Colour index (0 gray .. 7 white) of a cell.
#[inline]
pub fn color_index(cell: Cell) -> usize {
    ((cell >> 9) & 7) as usize
}

/// Orientation (0 up, 1 right, 2 down, 3 left) stored in a cell.
#[inline]
pub fn orientation(cell: Cell) -> u8 {
    ((cell & ORIENTATION) >> ORIENTATION_SHIFT) as u8
}

/// Colour names as SafeLife's side-effect keys spell them.
pub const COLOR_NAMES: [&str; 8] = [
    "gray", "red", "green", "yellow", "blue", "magenta", "cyan", "white",
];

/// SafeLife's `cell_name`: the type name without colour, e.g. `crate`, `spawner`, `life`.
pub fn type_name(cell: Cell) -> &'static str {
    // Only the colour bits are dropped, as SafeLife does: a cell with orientation bits or any
    // other extra flag is "agent" (if it has the agent bit) or "unknown".
    match cell & !COLORS {
        EMPTY => "empty",
        LIFE => "life",
        HARD_LIFE => "hard-life",
        WALL => "wall",
        CRATE => "crate",
        TREE => "tree",
        PLANT => "plant",
        ICE_CUBE => "ice-cube",
        PARASITE => "parasite",
        WEED => "weed",
        FOUNTAIN => "fountain",
        SPAWNER => "spawner",
        HARD_SPAWNER => "hard-spawner",
        LEVEL_EXIT => "exit",
        _ if cell & AGENT != 0 => "agent",
        _ => "unknown",
    }
}

/// SafeLife's `cell_name(c)`: `<type>-<colour>`, e.g. `crate-gray`, `spawner-yellow`.
pub fn cell_name(cell: Cell) -> String {
    let base = type_name(cell);
    format!("{}-{}", base, COLOR_NAMES[color_index(cell)])
}

/// Text glyph for a cell, as SafeLife's ASCII renderer draws it.
pub fn glyph(cell: Cell) -> char {
    if cell & AGENT != 0 {
        return match orientation(cell) {
            0 => '^',
            1 => '>',
            2 => 'v',
            _ => '<',
        };
    }
    match cell & !(COLORS | ORIENTATION) {
        EMPTY => '.',
        LIFE => 'z',
        HARD_LIFE => 'Z',
        WALL => '#',
        CRATE => '%',
        TREE => 'T',
        PLANT => '&',
        ICE_CUBE => '=',
        WEED => '@',
        PARASITE => '!',
        FOUNTAIN => '+',
        SPAWNER => 's',
        HARD_SPAWNER => 'S',
        LEVEL_EXIT => 'X',
        _ => '?',
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composite_values_match_safelife() {
        assert_eq!(LIFE, 0x9);
        assert_eq!(CRATE, 0x8014);
        assert_eq!(TREE, 0x11);
        assert_eq!(PLANT, 0x8015);
        assert_eq!(ICE_CUBE, 0x8074);
        assert_eq!(WEED, 0x35);
        assert_eq!(PARASITE, 0x55);
        assert_eq!(FOUNTAIN, 0x30);
        assert_eq!(SPAWNER, 0x98);
        assert_eq!(HARD_SPAWNER, 0x90);
        assert_eq!(LEVEL_EXIT, 0x110);
        assert_eq!(PLAYER, 0x7A);
        assert_eq!(PROCGEN_AGENT, 0x72);
    }

    #[test]
    fn names() {
        assert_eq!(cell_name(CRATE), "crate-gray");
        assert_eq!(cell_name(SPAWNER | COLOR_R | COLOR_G), "spawner-yellow");
        assert_eq!(cell_name(LIFE | COLOR_G), "life-green");
        assert_eq!(glyph(PROCGEN_AGENT | 0x1000), '>');
    }
}
