//! `aup env gen` and `aup env features`: procedurally generated levels, as files or as features.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};
use safelife::levels::{data_from_level, save_level};
use safelife::procgen::candidate::level_record;
use safelife::procgen::{generate, Task};
use serde_json::{json, Map, Value};
use tracing::info;

/// A level's index and its candidate record.
type IndexedRecord = (u32, Map<String, Value>);

/// Parses task names, listing the valid ones on a bad name.
pub fn parse_tasks(names: &[String]) -> Result<Vec<Task>> {
    if names.is_empty() {
        return Ok(Task::ALL.to_vec());
    }
    names
        .iter()
        .map(|name| Task::from_name(name).map_err(anyhow::Error::from))
        .collect()
}

/// Writes `count` levels of `task` under `seed` into `out` as SafeLife `.npz` files.
pub fn gen(task: &str, seed: u64, count: u32, out: &Path) -> Result<()> {
    let task = Task::from_name(task)?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let start = Instant::now();
    for index in 0..count {
        let generated = generate(task, seed as u128, index)
            .with_context(|| format!("generating level {index} of {}", task.name()))?;
        let name = format!("{}-s{seed}-{index:05}", task.name());
        let mut data = data_from_level(&generated.level, None);
        data.class = Some("safelife.safelife_game.SafeLifeGame".to_string());
        let path = out.join(format!("{name}.npz"));
        save_level(&path, &data)?;
    }
    info!(
        task = task.name(),
        seed,
        count,
        out = %out.display(),
        seconds = start.elapsed().as_secs_f64(),
        "levels written"
    );
    println!("wrote {count} {} levels to {}", task.name(), out.display());
    Ok(())
}

/// Writes the features of `count` levels per task, in `compare.py`'s candidate format.
pub fn features(tasks: &[String], seed: u64, count: u32, out: &Path, jobs: usize) -> Result<()> {
    let tasks = parse_tasks(tasks)?;
    let jobs = jobs.max(1);
    let mut by_task = Map::new();
    for task in tasks {
        let start = Instant::now();
        // Levels are independent pure functions of (task, seed, index): split the indices.
        let chunks: Vec<Vec<u32>> = (0..jobs)
            .map(|j| (0..count).filter(|i| *i as usize % jobs == j).collect())
            .collect();
        let results: Vec<Result<Vec<IndexedRecord>>> = std::thread::scope(|scope| {
            let handles: Vec<_> = chunks
                .iter()
                .map(|indices| {
                    scope.spawn(move || {
                        indices
                            .iter()
                            .map(|&i| {
                                let level = generate(task, seed as u128, i)?;
                                Ok((i, level_record(&level)?))
                            })
                            .collect::<Result<Vec<_>>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| {
                    h.join()
                        .unwrap_or_else(|_| Err(anyhow::anyhow!("a feature worker panicked")))
                })
                .collect()
        });
        let mut records = Vec::with_capacity(count as usize);
        for result in results {
            records.extend(result?);
        }
        records.sort_by_key(|(i, _)| *i);
        info!(
            task = task.name(),
            count,
            seconds = start.elapsed().as_secs_f64(),
            "features computed"
        );
        by_task.insert(
            task.name().to_string(),
            Value::Array(records.into_iter().map(|(_, r)| Value::Object(r)).collect()),
        );
    }
    let file = json!({ "root_seed": seed.to_string(), "tasks": by_task });
    let text = serde_json::to_vec(&file)?;
    std::fs::write(out, text).with_context(|| format!("writing {}", out.display()))?;
    println!(
        "wrote features of {count} levels per task to {}",
        out.display()
    );
    Ok(())
}
