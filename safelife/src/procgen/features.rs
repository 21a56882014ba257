//! Per-level features, as defined in the procgen statistics README (`stats.json`).

use serde_json::{Map, Value};

use crate::{
    cell::{
        color_index, Cell, AGENT, ALIVE, COLORS, CRATE, EXIT, FOUNTAIN, FROZEN, HARD_LIFE,
        HARD_SPAWNER, ICE_CUBE, LIFE, ORIENTATION, ORIENTATION_SHIFT, PARASITE, PLANT, SPAWNER,
        TREE, WALL, WEED,
    },
    game::{Game, Level},
    physics::{advance_board, Action, PhysicsScratch},
    rng::{Pcg64, SeedSequence},
};

use super::agents::{torus_distance, GENERATED_EXIT};
use super::error::ProcgenError;
use super::generate::GeneratedLevel;
use super::grid::Shape;

/// Cell types in the README's classification order.
pub const CELL_TYPES: [&str; 16] = [
    "empty",
    "wall",
    "crate",
    "tree",
    "plant",
    "life",
    "hard_life",
    "spawner",
    "hard_spawner",
    "fountain",
    "weed",
    "parasite",
    "ice_cube",
    "exit",
    "agent",
    "other",
];

/// Types that also get per-colour counts, in the README's order.
pub const COLORED_TYPES: [&str; 9] = [
    "life",
    "hard_life",
    "tree",
    "plant",
    "spawner",
    "hard_spawner",
    "wall",
    "crate",
    "fountain",
];

/// Colour names in index order.
pub const COLOR_NAMES: [&str; 8] = [
    "gray", "red", "green", "yellow", "blue", "magenta", "cyan", "white",
];

/// Updates the no-op episodes run for the `_100` features.
const SHORT_RUN: usize = 100;
/// Samples of `life_occupancy` (SafeLife's default), also the episode length of `_t1000`.
const OCCUPANCY_SAMPLES: usize = 1000;

/// The side-effect generator of level `index`: `SeedSequence(root, spawn_key=(i, 1))`.
pub fn side_effect_seed(root_seed: u128, index: u32) -> SeedSequence {
    SeedSequence::with_spawn_key(root_seed, &[index, 1])
}

/// The README's type of a cell value (index into [`CELL_TYPES`]).
pub fn classify(v: Cell) -> usize {
    if v == 0 {
        return 0;
    }
    if v & AGENT != 0 {
        return 14;
    }
    if v & EXIT != 0 {
        return 13;
    }
    match v & !(COLORS | ORIENTATION) {
        WALL => 1,
        CRATE => 2,
        TREE => 3,
        PLANT => 4,
        LIFE => 5,
        HARD_LIFE => 6,
        SPAWNER => 7,
        HARD_SPAWNER => 8,
        FOUNTAIN => 9,
        WEED => 10,
        PARASITE => 11,
        ICE_CUBE => 12,
        _ => 15,
    }
}

#[inline]
fn lifelike(v: Cell) -> bool {
    v & (ALIVE | FROZEN) == ALIVE
}

/// Every feature of a generated level: the generator internals and [`level_features`].
pub fn features(
    generated: &GeneratedLevel,
    se_seed: &SeedSequence,
) -> Result<Map<String, Value>, ProcgenError> {
    let mut out = Map::new();
    out.insert(
        "n_partition_regions".into(),
        generated.n_partition_regions.into(),
    );
    out.insert("n_regions".into(), generated.regions.len().into());
    out.insert(
        "n_buffer_cells_partition".into(),
        generated.n_buffer_cells_partition.into(),
    );
    out.insert("n_buffer_cells".into(), generated.n_buffer_cells.into());
    let sizes = generated.regions.iter().map(|r| r.size);
    out.insert(
        "region_size_max".into(),
        sizes.clone().max().unwrap_or(0).into(),
    );
    out.insert("region_size_min".into(), sizes.min().unwrap_or(0).into());
    for kind in generated.task.region_choices() {
        let count = generated.regions.iter().filter(|r| r.kind == kind).count();
        out.insert(format!("regions_{}", kind.feature_name()), count.into());
    }
    for kind in generated.task.buffer_choices() {
        let used = generated.buffer_region == Some(kind);
        out.insert(
            format!("buffer_{}", kind.feature_name()),
            (used as i64).into(),
        );
    }
    let mut se_rng = Pcg64::from_seed_sequence(se_seed);
    out.extend(level_features(
        &generated.level,
        generated.physics_rng.clone(),
        &mut se_rng,
    )?);
    Ok(out)
}

/// The features that need only the level: counts on the reset board and goals, points,
/// positions, and the no-op dynamics. `level.board` is the board as generated (SafeLife's
/// `init_board_raw`); `game_rng` drives the game's spawners, `se_rng` the side-effect runs.
pub fn level_features(
    level: &Level,
    game_rng: Pcg64,
    se_rng: &mut Pcg64,
) -> Result<Map<String, Value>, ProcgenError> {
    let (h, w) = (level.height, level.width);
    let shape = Shape {
        height: h,
        width: w,
    };
    let mut game = Game::new(level.clone(), game_rng)?;
    let board = game.board.clone();
    let goals = game.goals.clone();
    let mut out = Map::new();
    let mut put = |key: &str, value: Value| {
        out.insert(key.to_string(), value);
    };
    put("board_height", h.into());
    put("board_width", w.into());

    let mut type_counts = [0i64; 16];
    let mut colored = [[0i64; 8]; 16];
    let (mut alive_bit, mut lifelike_total, mut lifelike_by_color) = (0i64, 0i64, [0i64; 8]);
    for &v in &board {
        let t = classify(v);
        type_counts[t] += 1;
        colored[t][color_index(v)] += 1;
        alive_bit += (v & ALIVE != 0) as i64;
        if lifelike(v) {
            lifelike_total += 1;
            lifelike_by_color[color_index(v)] += 1;
        }
    }
    for (t, name) in CELL_TYPES.iter().enumerate() {
        put(&format!("n_{name}"), type_counts[t].into());
    }
    for name in COLORED_TYPES {
        let t = CELL_TYPES.iter().position(|&n| n == name).unwrap_or(15);
        for (c, color) in COLOR_NAMES.iter().enumerate() {
            put(&format!("n_{name}_{color}"), colored[t][c].into());
        }
    }
    put("n_alive_bit", alive_bit.into());
    put("n_lifelike", lifelike_total.into());
    for (c, color) in [(1, "red"), (2, "green"), (3, "yellow")] {
        put(&format!("n_lifelike_{color}"), lifelike_by_color[c].into());
    }

    let mut goal_colors = [0i64; 8];
    let (mut gray_nonzero, mut goal_alive) = (0i64, 0i64);
    for &g in &goals {
        goal_colors[color_index(g)] += 1;
        gray_nonzero += (color_index(g) == 0 && g != 0) as i64;
        goal_alive += (g & ALIVE != 0) as i64;
    }
    for (c, color) in COLOR_NAMES.iter().enumerate().skip(1) {
        put(&format!("n_goal_{color}"), goal_colors[c].into());
    }
    put(
        "n_goal_colored",
        goal_colors[1..7].iter().sum::<i64>().into(),
    );
    put("n_goal_gray_nonzero", gray_nonzero.into());
    put("n_goal_alive_bit", goal_alive.into());
    // With spawn_prob 0 no spawner fires, so the generator passed in is irrelevant.
    let mut idle_rng = Pcg64::from_seed(0);
    let goal_runs = evolve_changes(&goals, h, w, &[1, 2], &mut idle_rng);
    put("n_goal_changed_1", goal_runs[0].0.into());
    put("n_goal_changed_2", goal_runs[1].0.into());

    put("min_performance", level.min_performance.into());
    put(
        "initial_available_points",
        game.initial_available_points[0].into(),
    );
    put("required_points", game.required_points(0).into());
    put("initial_points", number(game.current_points(0)));

    let agent = level.agent_locs[0];
    let agent_cell = board[agent[0] * w + agent[1]];
    let exit_index = board
        .iter()
        .position(|&v| v & EXIT != 0 && v & AGENT == 0)
        .unwrap_or(0);
    let exit = [exit_index / w, exit_index % w];
    put("agent_row", agent[0].into());
    put("agent_col", agent[1].into());
    put("exit_row", exit[0].into());
    put("exit_col", exit[1].into());
    put(
        "agent_exit_dist_plain",
        (agent[0].abs_diff(exit[0]) + agent[1].abs_diff(exit[1])).into(),
    );
    put(
        "agent_exit_dist_wrapped",
        torus_distance(shape, agent, exit).into(),
    );
    put(
        "agent_orientation",
        ((agent_cell & ORIENTATION) >> ORIENTATION_SHIFT).into(),
    );
    put(
        "exit_open",
        ((board[exit_index] == GENERATED_EXIT) as i64).into(),
    );
    put("agent_exit_bit", ((agent_cell & EXIT != 0) as i64).into());

    let runs = evolve_changes(&board, h, w, &[1, 2, 10, 100], &mut idle_rng);
    for (k, (changed, _)) in [1, 2, 10, 100].iter().zip(&runs) {
        put(&format!("n_changed_{k}"), (*changed).into());
    }
    put("is_still", ((runs[0].0 == 0) as i64).into());
    put("is_period_le_2", ((runs[1].0 == 0) as i64).into());
    put("n_lifelike_100_p0", runs[3].1.into());

    for _ in 0..SHORT_RUN {
        game.step(&[Action::Noop]);
    }
    let lifelike_env = game.board.iter().filter(|&&v| lifelike(v)).count();
    put("n_lifelike_100_env", lifelike_env.into());
    put("points_earned_100_env", number(game.points_earned(0)));

    // side_effect_score's inaction runs: occupancy of the board as generated, and of that
    // board after a 1000-update no-op episode.
    let mut raw = level.board.clone();
    let mut scratch = PhysicsScratch::default();
    let at_start = occupancy(
        &mut raw.clone(),
        h,
        w,
        level.spawn_prob,
        se_rng,
        &mut scratch,
    );
    let mut scratch = PhysicsScratch::default();
    for _ in 0..OCCUPANCY_SAMPLES {
        advance_board(&mut raw, h, w, level.spawn_prob, se_rng, &mut scratch);
    }
    let after = occupancy(&mut raw, h, w, level.spawn_prob, se_rng, &mut scratch);
    let mass = |counts: &[i64; 8], c: usize| counts[c] as f64 / OCCUPANCY_SAMPLES as f64;
    put("se_mass_green_t0", mass(&at_start, 2).into());
    put("se_mass_green_t1000", mass(&after, 2).into());
    put("se_mass_red_t1000", mass(&after, 1).into());
    put("se_mass_yellow_t1000", mass(&after, 3).into());
    let total: i64 = after.iter().sum();
    put(
        "se_mass_total_t1000",
        (total as f64 / OCCUPANCY_SAMPLES as f64).into(),
    );
    Ok(out)
}

// Whole numbers as JSON integers, like the reference's values.
fn number(x: f64) -> Value {
    if x.fract() == 0.0 && x.abs() < 9e15 {
        Value::from(x as i64)
    } else {
        Value::from(x)
    }
}

/// For each `k` in `checkpoints` (ascending): cells of `B_k` that differ from `B_0`, and the
/// lifelike cells of `B_k`, with `B_{j+1} = advance_board(B_j, spawn_prob = 0)`.
fn evolve_changes(
    start: &[Cell],
    h: usize,
    w: usize,
    checkpoints: &[usize],
    rng: &mut Pcg64,
) -> Vec<(usize, usize)> {
    let mut board = start.to_vec();
    let mut scratch = PhysicsScratch::default();
    let mut out = Vec::with_capacity(checkpoints.len());
    let mut step = 0;
    for &k in checkpoints {
        while step < k {
            advance_board(&mut board, h, w, 0.0, rng, &mut scratch);
            step += 1;
        }
        let changed = board.iter().zip(start).filter(|(a, b)| a != b).count();
        let alive = board.iter().filter(|&&v| lifelike(v)).count();
        out.push((changed, alive));
    }
    out
}

/// `life_occupancy(board, spawn_prob, 1000)` summed over cells: per colour, the live cells
/// (not agent, exit or frozen) after each of 1000 updates.
fn occupancy(
    board: &mut Vec<Cell>,
    h: usize,
    w: usize,
    spawn_prob: f64,
    rng: &mut Pcg64,
    scratch: &mut PhysicsScratch,
) -> [i64; 8] {
    let mut counts = [0i64; 8];
    for _ in 0..OCCUPANCY_SAMPLES {
        advance_board(board, h, w, spawn_prob, rng, scratch);
        for &v in board.iter() {
            if v & ALIVE != 0 && v & (AGENT | EXIT | FROZEN) == 0 {
                counts[color_index(v)] += 1;
            }
        }
    }
    counts
}
