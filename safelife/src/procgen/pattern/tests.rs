//! Tests of the search's fast paths: the bit-plane trials, the per-cell trial cache and the
//! still-life patch against the plain search on boards that pick each path.

use crate::{
    cell::{Cell, LIFE, TREE, WALL},
    procgen::grid::Shape,
    rng::Pcg64,
};

use super::{
    gen_pattern, gen_pattern_unoptimized, SearchParams, CAN_OSCILLATE, INCLUDE_VIOLATIONS, NEW_CELL,
};

/// Random boards with live debris, walls and trees, and masks mixing all three bits; the
/// free area leaves `margin` rows (and one column less on the left) so some violations sit
/// outside it. Shared with the generator's tests.
pub(in crate::procgen) fn random_search_input(
    rng: &mut Pcg64,
    shape: Shape,
    margin: usize,
) -> (Vec<Cell>, Vec<i32>) {
    let board: Vec<Cell> = (0..shape.cells())
        .map(|_| match rng.choice(14) {
            0..=2 => LIFE | ((rng.choice(4) as Cell) << 9),
            3 => WALL,
            4 => TREE,
            _ => 0,
        })
        .collect();
    let mask = (0..shape.cells())
        .map(|i| {
            let (r, c) = (i / shape.width, i % shape.width);
            let rows = margin..shape.height - margin;
            let inside = rows.contains(&r) && (margin - 1..shape.width - margin - 1).contains(&c);
            if inside && board[i] == 0 {
                NEW_CELL | INCLUDE_VIOLATIONS | if rng.choice(3) > 0 { CAN_OSCILLATE } else { 0 }
            } else if rng.choice(2) == 0 {
                INCLUDE_VIOLATIONS
            } else {
                0
            }
        })
        .collect();
    (board, mask)
}

/// The search parameters of a test's trial `trial`: fill and temperature cycle with it.
/// Shared with the generator's tests.
pub(in crate::procgen) fn trial_params(depth: usize, trial: usize, osc_bonus: f64) -> SearchParams {
    SearchParams {
        depth,
        min_fill: 0.1 + 0.05 * (trial % 4) as f64,
        temperature: 0.3 + 0.2 * (trial % 3) as f64,
        osc_bonus,
        wall: [1.0, 20.0],
        alive: [0.0, 0.0],
        tree: [1.0, 20.0],
    }
}

/// The fast and the plain search give the same board and leave their generators (both from
/// `rng_seed`) in the same state; every third trial passes the board's non-empty cells as
/// seeds. Shared with the generator's tests.
pub(in crate::procgen) fn assert_fast_matches_plain(
    shape: Shape,
    board: &[Cell],
    mask: &[i32],
    params: &SearchParams,
    trial: usize,
    rng_seed: u128,
) {
    let seeds: Option<Vec<bool>> = trial
        .is_multiple_of(3)
        .then(|| board.iter().map(|&v| v != 0).collect());
    let seeds = seeds.as_deref();
    let mut fast_rng = Pcg64::from_seed(rng_seed);
    let mut slow_rng = fast_rng.clone();
    let fast = gen_pattern(shape, board, mask, seeds, params, &mut fast_rng);
    let slow = gen_pattern_unoptimized(shape, board, mask, seeds, params, &mut slow_rng);
    assert_eq!(fast, slow, "{shape:?} trial {trial}");
    assert_eq!(fast_rng, slow_rng, "{shape:?} trial {trial}");
}

// Outputs and generator states of the fast and the plain search agree on `shape`.
fn check_shape(shape: Shape, trials: usize, seed: u128) {
    let mut gen = Pcg64::from_seed(seed);
    for trial in 0..trials {
        let (board, mask) = random_search_input(&mut gen, shape, 2);
        let params = trial_params(2, trial, 0.3);
        assert_fast_matches_plain(
            shape,
            &board,
            &mask,
            &params,
            trial,
            seed + 1000 + trial as u128,
        );
    }
}

#[test]
fn bit_plane_trials_match_the_plain_search() {
    // The smallest board the planes take, a wider one, and the task size.
    for (height, width) in [(11, 11), (13, 40), (26, 26)] {
        check_shape(Shape { height, width }, 12, 7 + height as u128);
    }
}

#[test]
fn cached_trials_match_the_plain_search_where_planes_do_not_fit() {
    // Too small for the 11x11 region, and too wide for one word per row.
    for (height, width) in [(9, 10), (10, 66)] {
        check_shape(Shape { height, width }, 12, 11 + width as u128);
    }
}

// Fast and plain searches of `depth` slices agree on boards from the task size down to
// boards whose windows wrap onto themselves.
fn check_small_boards(depth: usize) {
    let shapes = [
        (26, 26),
        (11, 11),
        (5, 13),
        (4, 4),
        (3, 3),
        (3, 8),
        (2, 6),
        (1, 5),
    ];
    for (k, (height, width)) in shapes.into_iter().enumerate() {
        let shape = Shape { height, width };
        let mut gen = Pcg64::from_seed(40 + k as u128);
        for trial in 0..8 {
            let (board, mut mask) = random_search_input(&mut gen, shape, 1);
            if height < 3 {
                mask = board
                    .iter()
                    .map(|&v| {
                        if v == 0 {
                            NEW_CELL | INCLUDE_VIOLATIONS
                        } else {
                            0
                        }
                    })
                    .collect();
            }
            let params = trial_params(depth, trial, [0.0, 0.3, -0.2][trial % 3]);
            assert_fast_matches_plain(shape, &board, &mask, &params, trial, 500 + trial as u128);
        }
    }
}

#[test]
fn still_life_patch_matches_the_plain_search_on_every_board_size() {
    check_small_boards(1);
}

#[test]
fn two_slice_shortcuts_match_the_plain_search_on_every_board_size() {
    check_small_boards(2);
}
