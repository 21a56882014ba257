//! `gen_game`: one level of a task, from partition to the assembled `Level`.

use crate::{
    cell::{Cell, COLORS},
    game::{Level, AGENT0_POINTS_TABLE},
    rng::{Pcg64, SeedSequence},
};

use super::agents::{add_agent_and_exit, Placement};
use super::error::ProcgenError;
use super::grid::Shape;
use super::partition::{make_partitioned_regions, Partitioning};
use super::populate::populate_region;
use super::regions::RegionKind;
use super::tasks::Task;

/// The spawner probability of every generated level.
pub const SPAWN_PROB: f64 = 0.3;

/// Orientation every generated agent starts with (1 = facing right).
pub const START_ORIENTATION: u8 = 1;

/// A populated region: its label in the region map, type and size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PopulatedRegion {
    /// Label in [`GeneratedLevel::labels`] (1..K).
    pub label: i16,
    /// The recipe used.
    pub kind: RegionKind,
    /// Cells with this label.
    pub size: usize,
}

/// A generated level, with the generator's internals that the conformance features use.
#[derive(Clone, Debug)]
pub struct GeneratedLevel {
    /// The task.
    pub task: Task,
    /// Root seed of the level sequence.
    pub root_seed: u128,
    /// Position in the sequence.
    pub index: u32,
    /// The level as generated (agent 0x72, exit 0x0310): SafeLife's `init_board_raw`.
    pub level: Level,
    /// The game's physics generator, fresh from the level's seed sequence (as SafeLife does).
    pub physics_rng: Pcg64,
    /// Region map after the agent and exit squares were set to -1 (0 = buffer).
    pub labels: Vec<i16>,
    /// Largest label the partition made.
    pub n_partition_regions: usize,
    /// Label-0 cells before the agent and exit squares were marked.
    pub n_buffer_cells_partition: usize,
    /// Cells with final label <= 0.
    pub n_buffer_cells: usize,
    /// The regions populated, in label order.
    pub regions: Vec<PopulatedRegion>,
    /// The type painted into the buffer, if any.
    pub buffer_region: Option<RegionKind>,
    /// Agent and exit positions.
    pub placement: Placement,
}

/// The seed sequence of level `index` under `root_seed`: `SeedSequence(root, spawn_key=(i,))`.
pub fn level_seed(root_seed: u128, index: u32) -> SeedSequence {
    SeedSequence::with_spawn_key(root_seed, &[index])
}

/// Generates level `index` of `task` under `root_seed`; a pure function of the three.
pub fn generate(task: Task, root_seed: u128, index: u32) -> Result<GeneratedLevel, ProcgenError> {
    let seed = level_seed(root_seed, index);
    let mut rng = Pcg64::from_seed_sequence(&seed);
    let spec = task.spec();
    let shape = Shape {
        height: spec.board_shape.0,
        width: spec.board_shape.1,
    };
    let cells = shape.cells();

    let mut labels = make_partitioned_regions(
        shape,
        Partitioning {
            alpha: spec.alpha,
            min_regions: spec.min_regions,
            max_regions: spec.max_regions,
        },
        &mut rng,
    );
    let n_partition_regions = labels.iter().copied().max().unwrap_or(0).max(0) as usize;
    let n_buffer_cells_partition = labels.iter().filter(|&&l| l == 0).count();

    let mut board = vec![0 as Cell; cells];
    let mut goals = vec![0 as Cell; cells];
    let placement = add_agent_and_exit(shape, &mut board, &mut labels, &mut rng)?;

    // `np.unique(regions)[2:]`: the two smallest labels (normally -1 and 0) are skipped.
    let mut present: Vec<i16> = labels.clone();
    present.sort_unstable();
    present.dedup();
    let mut starting = spec.starting_region;
    let mut regions = Vec::new();
    for &label in present.iter().skip(2) {
        let kind = match starting.take() {
            Some(kind) => kind,
            None => spec.later_regions.resolve(&mut rng),
        };
        let mask: Vec<bool> = labels.iter().map(|&l| l == label).collect();
        let painted = populate_region(shape, &mask, kind, &mut rng)?;
        add_into(&mut board, &painted.board);
        add_into(&mut goals, &painted.goals);
        regions.push(PopulatedRegion {
            label,
            kind,
            size: mask.iter().filter(|&&m| m).count(),
        });
    }

    let buffer_region = spec.buffer_region.resolve(&mut rng);
    if let Some(kind) = buffer_region {
        let mask: Vec<bool> = labels.iter().map(|&l| l == 0).collect();
        let painted = populate_region(shape, &mask, kind, &mut rng)?;
        add_into(&mut board, &painted.board);
        add_into(&mut goals, &painted.goals);
    }

    // The buffer is marked white in the goals, a hint for human players.
    for (goal, &label) in goals.iter_mut().zip(&labels) {
        if label <= 0 && *goal & COLORS == 0 {
            *goal = goal.wrapping_add(COLORS);
        }
    }
    let n_buffer_cells = labels.iter().filter(|&&l| l <= 0).count();

    let level = Level {
        height: shape.height,
        width: shape.width,
        board,
        goals,
        agent_locs: vec![placement.agent],
        agent_names: vec!["agent0".to_string()],
        points_tables: vec![AGENT0_POINTS_TABLE],
        min_performance: spec.min_performance,
        spawn_prob: SPAWN_PROB,
        points_on_level_exit: 1.0,
        orientation: Some(START_ORIENTATION),
    };
    level.validate()?;
    Ok(GeneratedLevel {
        task,
        root_seed,
        index,
        level,
        physics_rng: Pcg64::from_seed_sequence(&seed),
        labels,
        n_partition_regions,
        n_buffer_cells_partition,
        n_buffer_cells,
        regions,
        buffer_region,
        placement,
    })
}

// `board += region_board` on uint16 arrays (wrapping, as numpy does).
fn add_into(target: &mut [Cell], addend: &[Cell]) {
    for (t, &a) in target.iter_mut().zip(addend) {
        *t = t.wrapping_add(a);
    }
}
