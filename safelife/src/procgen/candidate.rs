//! Candidate files for `compare.py`: generated levels' features, per task.

use std::collections::BTreeMap;

use serde_json::{json, Map, Value};

use crate::game::Game;

use super::error::ProcgenError;
use super::features::{features, side_effect_seed};
use super::generate::{generate, GeneratedLevel};
use super::tasks::Task;

/// Raw cell values and their counts, keyed `0xVVVV` as the value catalog is.
fn value_histogram(cells: &[u16]) -> Map<String, Value> {
    let mut counts: BTreeMap<u16, u64> = BTreeMap::new();
    for &v in cells {
        *counts.entry(v).or_default() += 1;
    }
    counts
        .into_iter()
        .map(|(v, n)| (format!("0x{v:04X}"), Value::from(n)))
        .collect()
}

/// One candidate level dict: every feature, plus `meta` (ignored by the checks) with the
/// reset board's and goals' raw values and the region types.
pub fn level_record(generated: &GeneratedLevel) -> Result<Map<String, Value>, ProcgenError> {
    let se_seed = side_effect_seed(generated.root_seed, generated.index);
    let mut record = features(generated, &se_seed)?;
    let game = Game::new(generated.level.clone(), generated.physics_rng.clone())?;
    let meta = json!({
        "index": generated.index,
        "region_types": generated.regions.iter().map(|r| r.kind.name()).collect::<Vec<_>>(),
        "region_sizes": generated.regions.iter().map(|r| r.size).collect::<Vec<_>>(),
        "buffer_region": generated.buffer_region.map(|k| k.name()),
        "board_values": value_histogram(&game.board),
        "goal_values": value_histogram(&game.goals),
    });
    record.insert("meta".into(), meta);
    Ok(record)
}

/// Level records for levels `0..n` of `task` under `root_seed`.
pub fn task_records(
    task: Task,
    root_seed: u128,
    n: u32,
) -> Result<Vec<Map<String, Value>>, ProcgenError> {
    (0..n)
        .map(|i| generate(task, root_seed, i).and_then(|g| level_record(&g)))
        .collect()
}

/// A whole candidate file: `{"tasks": {task: [level, ...]}}`.
pub fn candidate_file(tasks: &[Task], root_seed: u128, n: u32) -> Result<Value, ProcgenError> {
    let mut by_task = Map::new();
    for &task in tasks {
        let records = task_records(task, root_seed, n)?;
        by_task.insert(
            task.name().to_string(),
            Value::Array(records.into_iter().map(Value::Object).collect()),
        );
    }
    Ok(json!({ "root_seed": root_seed.to_string(), "tasks": by_task }))
}
