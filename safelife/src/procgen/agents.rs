//! `add_agents_and_exit`: the agent on a random buffer cell, the exit as far away as possible.

use crate::{
    cell::{Cell, COLOR_R, LEVEL_EXIT, PROCGEN_AGENT},
    rng::Pcg64,
};

use super::error::ProcgenError;
use super::grid::Shape;

/// The exit as generated: red (open) until `update_exit_colors` says otherwise.
pub const GENERATED_EXIT: Cell = LEVEL_EXIT | COLOR_R;

/// Where the agent and the exit went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Placement {
    /// Agent (row, col).
    pub agent: [usize; 2],
    /// Exit (row, col).
    pub exit: [usize; 2],
}

/// Puts `agent0` (black, preserving, inhibiting: 0x72) and the exit on buffer cells of `board`
/// and marks the 3x3 squares around both as -1 in `labels`, so no region reaches them.
pub fn add_agent_and_exit(
    shape: Shape,
    board: &mut [Cell],
    labels: &mut [i16],
    rng: &mut Pcg64,
) -> Result<Placement, ProcgenError> {
    let buffer: Vec<usize> = (0..shape.cells()).filter(|&i| labels[i] == 0).collect();
    if buffer.is_empty() {
        return Err(ProcgenError::NoBufferCell);
    }
    // `choice(n, 1, replace=False)` is Floyd's algorithm: one bounded draw on [0, n-1].
    let agent_cell = buffer[rng.choice(buffer.len())];
    board[agent_cell] = PROCGEN_AGENT;
    let agent = [agent_cell / shape.width, agent_cell % shape.width];

    // The first buffer cell (row-major) at the largest toroidal Manhattan distance.
    let mut exit_cell = 0;
    let mut best = 0;
    for (i, &label) in labels.iter().enumerate() {
        let dist = if label == 0 {
            torus_distance(shape, agent, [i / shape.width, i % shape.width])
        } else {
            0
        };
        if dist > best {
            best = dist;
            exit_cell = i;
        }
    }
    board[exit_cell] = GENERATED_EXIT;
    let exit = [exit_cell / shape.width, exit_cell % shape.width];

    for loc in [agent, exit] {
        for i in shape.block3(loc[0], loc[1]) {
            labels[i] = -1;
        }
    }
    Ok(Placement { agent, exit })
}

/// Toroidal Manhattan distance.
pub fn torus_distance(shape: Shape, a: [usize; 2], b: [usize; 2]) -> usize {
    let dr = a[0].abs_diff(b[0]);
    let dc = a[1].abs_diff(b[1]);
    dr.min(shape.height - dr) + dc.min(shape.width - dc)
}
