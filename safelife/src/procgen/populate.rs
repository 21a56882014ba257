//! `populate_region`: paints one region's layers into a fresh board and goals array.

use crate::{
    cell::{
        Cell, ALIVE, COLORS, DESTRUCTIBLE, FOUNTAIN, LIFE, MOVABLE, SPAWNER, SPAWNING, TREE, WALL,
    },
    physics::{advance_board, PhysicsScratch},
    rng::Pcg64,
};

use super::error::ProcgenError;
use super::fence::build_fence;
use super::grid::Shape;
use super::pattern::{
    gen_pattern_with_retries, RetryParams, SearchParams, CAN_OSCILLATE, INCLUDE_VIOLATIONS,
    NEW_CELL,
};
use super::regions::{RegionKind, Target};

/// The spawn probability the generator uses when it plays oscillators forward.
const SPAWN_PROB: f64 = 0.3;

/// The C default reward per oscillating cell.
const DEFAULT_OSC_BONUS: f64 = 0.3;

/// The board and goals of one region; both are zero outside the region.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionLayers {
    /// Cells to add to the level's board.
    pub board: Vec<Cell>,
    /// Cells to add to the level's goals.
    pub goals: Vec<Cell>,
}

/// Paints the recipe of `kind` into the cells of `region` (a row-major mask).
pub fn populate_region(
    shape: Shape,
    region: &[bool],
    kind: RegionKind,
    rng: &mut Pcg64,
) -> Result<RegionLayers, ProcgenError> {
    let cells = shape.cells();
    let grown = shape.dilate(region, 3);
    // The ring just outside the region is not free, but violations there still count, so
    // nothing the region holds can spill over.
    let mut gen_mask: Vec<i32> = (0..cells)
        .map(|i| {
            if region[i] {
                NEW_CELL | CAN_OSCILLATE | INCLUDE_VIOLATIONS
            } else if grown[i] {
                INCLUDE_VIOLATIONS
            } else {
                0
            }
        })
        .collect();
    let mut board = vec![0 as Cell; cells];
    let mut foreground = vec![false; cells];
    let mut background = vec![false; cells];
    let mut background_color = vec![false; cells];
    let mut seeds: Option<Vec<bool>> = None;
    let mut max_period = 1u32;

    for (layer_index, layer) in kind.layers().iter().enumerate() {
        // Random values resolve in the recipe's YAML key order: colour, then fences, then
        // hardened_life (no recipe used here has another random key).
        let color = layer.color.resolve(rng).bits();
        let fence_prob = layer.fences.resolve(rng);
        let hardened_prob = layer.hardened_life.resolve(rng);

        let old_board = board.clone();
        let free_before: Vec<bool> = gen_mask.iter().map(|&m| m & NEW_CELL != 0).collect();
        let interior = shape.erode(&free_before, 3);

        if fence_prob > 0.0 {
            let fence = build_fence(shape, &free_before, rng);
            let keep = rng.coinflips(fence_prob, cells);
            for i in 0..cells {
                if fence[i] && keep[i] {
                    gen_mask[i] &= !(NEW_CELL | CAN_OSCILLATE);
                    board[i] = board[i].wrapping_add(WALL);
                }
            }
        }

        if layer.spawners > 0.0 {
            let candidates: Vec<bool> = (0..cells).map(|i| free_before[i] && interior[i]).collect();
            let flips = rng.coinflips(layer.spawners, cells);
            let mut chosen: Vec<bool> = (0..cells).map(|i| candidates[i] && flips[i]).collect();
            if !chosen.iter().any(|&c| c) {
                // At least one spawner whenever there is room for one.
                let spots: Vec<usize> = (0..cells).filter(|&i| candidates[i]).collect();
                if !spots.is_empty() {
                    chosen[spots[rng.choice(spots.len())]] = true;
                }
            }
            for i in 0..cells {
                if chosen[i] {
                    gen_mask[i] ^= NEW_CELL;
                    board[i] = SPAWNER + color;
                }
            }
        }

        if layer.tree_lattice {
            // `tree_lattice: true` means stagger on, spacing 5: columns 13 apart, shifted by
            // 5 each row, so every empty cell touches about one tree.
            for r in 0..shape.height {
                for c in 0..shape.width {
                    let i = r * shape.width + c;
                    if (c + r * 5) % 13 == 0 && gen_mask[i] & NEW_CELL != 0 {
                        board[i] = TREE + color;
                    }
                }
            }
        }

        let mut period = 1;
        if let Some(spec) = &layer.pattern {
            period = spec.period;
            let (search_mask, depth, osc_bonus) = match period {
                1 => (
                    gen_mask
                        .iter()
                        .map(|&m| m & !CAN_OSCILLATE)
                        .collect::<Vec<_>>(),
                    max_period,
                    0.0,
                ),
                0 => (
                    gen_mask.iter().map(|&m| m & !INCLUDE_VIOLATIONS).collect(),
                    max_period,
                    0.0,
                ),
                p if p < max_period => {
                    return Err(ProcgenError::PeriodBelowEarlierLayer {
                        region: kind.name(),
                        layer: layer_index,
                        period: p,
                        max_period,
                    })
                }
                p => {
                    max_period = p;
                    (
                        gen_mask.clone(),
                        p,
                        spec.osc_bonus.unwrap_or(DEFAULT_OSC_BONUS),
                    )
                }
            };
            let params = RetryParams {
                search: SearchParams {
                    depth: depth as usize,
                    min_fill: spec.min_fill,
                    temperature: spec.temperature,
                    osc_bonus,
                    wall: spec.wall,
                    alive: spec.alive,
                    tree: spec.tree,
                },
                max_fill: spec.max_fill,
            };
            board = gen_pattern_with_retries(
                shape,
                &board,
                &search_mask,
                seeds.as_deref(),
                &params,
                rng,
            );

            // Freeze the pattern against later layers: still cells and oscillators, and the
            // cells next to oscillators, whose changes would reach them in later phases.
            let mut ever = board.iter().map(|&v| v != 0).collect::<Vec<_>>();
            let mut always = ever.clone();
            let mut phase = board.clone();
            let mut scratch = PhysicsScratch::default();
            for _ in 1..max_period {
                advance_board(
                    &mut phase,
                    shape.height,
                    shape.width,
                    SPAWN_PROB,
                    rng,
                    &mut scratch,
                );
                for i in 0..cells {
                    ever[i] |= phase[i] != 0;
                    always[i] &= phase[i] != 0;
                }
            }
            let oscillating: Vec<bool> = (0..cells).map(|i| ever[i] && !always[i]).collect();
            let near_oscillating = shape.dilate(&oscillating, 3);
            for i in 0..cells {
                if oscillating[i] {
                    gen_mask[i] &= !(NEW_CELL | INCLUDE_VIOLATIONS);
                }
                if always[i] || near_oscillating[i] {
                    gen_mask[i] &= !(NEW_CELL | CAN_OSCILLATE);
                }
            }
            for i in 0..cells {
                if board[i] != old_board[i] && board[i] & ALIVE != 0 {
                    board[i] = board[i].wrapping_add(color);
                }
            }
            seeds = Some(
                (0..cells)
                    .map(|i| board[i] & ALIVE != 0 && region[i])
                    .collect(),
            );
        }

        let changed: Vec<bool> = (0..cells).map(|i| board[i] != old_board[i]).collect();
        // Each conversion draws a full board of coin flips, even where nothing qualifies.
        let convert =
            |board: &mut [Cell], prob: f64, from: Cell, rng: &mut Pcg64, to: fn(Cell) -> Cell| {
                if prob <= 0.0 {
                    return;
                }
                let flips = rng.coinflips(prob, cells);
                for i in 0..cells {
                    if flips[i] && changed[i] && board[i] & !COLORS == from {
                        board[i] = to(board[i]);
                    }
                }
            };
        convert(&mut board, layer.movable_walls, WALL, rng, |v| {
            v.wrapping_add(MOVABLE)
        });
        convert(&mut board, layer.movable_trees, TREE, rng, |v| {
            v.wrapping_add(MOVABLE)
        });
        convert(&mut board, hardened_prob, LIFE, rng, |v| {
            v.wrapping_sub(DESTRUCTIBLE)
        });

        let buffer_size = layer.buffer_zone as usize * 2 + 1;
        let alive: Vec<bool> = board.iter().map(|&v| v & ALIVE != 0).collect();
        for (i, near) in shape.dilate(&alive, buffer_size).into_iter().enumerate() {
            if near {
                gen_mask[i] &= !NEW_CELL;
            }
        }

        for i in 0..cells {
            if !changed[i] {
                continue;
            }
            match layer.target {
                Target::Board => {
                    foreground[i] = true;
                    if period > 0 {
                        background[i] = true;
                    }
                }
                Target::Goals => {
                    background[i] = true;
                    background_color[i] = true;
                    if board[i] & ALIVE == 0 {
                        foreground[i] = true;
                    }
                }
                Target::Both => {
                    foreground[i] = true;
                    if period > 0 {
                        background[i] = true;
                        background_color[i] = true;
                    }
                }
            }
        }

        if layer.fountains > 0.0 {
            let flips = rng.coinflips(layer.fountains, cells);
            let fountains: Vec<bool> = (0..cells)
                .map(|i| flips[i] && gen_mask[i] & NEW_CELL != 0)
                .collect();
            let ring: Vec<bool> = shape
                .dilate(&fountains, 3)
                .into_iter()
                .zip(&gen_mask)
                .map(|(near, &m)| near && m & NEW_CELL != 0)
                .collect();
            for i in 0..cells {
                if ring[i] {
                    gen_mask[i] = INCLUDE_VIOLATIONS;
                }
            }
            if buffer_size > 1 {
                for (i, near) in shape.dilate(&ring, buffer_size).into_iter().enumerate() {
                    if near {
                        gen_mask[i] &= !NEW_CELL;
                    }
                }
            }
            for i in 0..cells {
                if ring[i] {
                    board[i] = WALL + color;
                    background[i] = true;
                    background_color[i] = true;
                }
            }
            for i in 0..cells {
                if fountains[i] {
                    board[i] = FOUNTAIN + color;
                    foreground[i] = true;
                }
            }
        }
    }

    let mut goals = vec![0 as Cell; cells];
    for i in 0..cells {
        if background[i] {
            let mut g = board[i] & !SPAWNING;
            if !background_color[i] {
                g &= !COLORS;
            }
            goals[i] = g;
        }
        if !foreground[i] {
            board[i] = 0;
        }
    }
    Ok(RegionLayers { board, goals })
}
