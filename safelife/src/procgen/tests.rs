//! Tests of the generator: shortcuts against the plain search, determinism, features.

use std::collections::BTreeSet;
use std::path::Path;

use serde_json::{Map, Value};

use crate::{
    cell::{AGENT, EXIT, PROCGEN_AGENT},
    game::{Level, AGENT0_POINTS_TABLE},
    npy::read_npz_file,
    rng::Pcg64,
    trace::read_trace,
};

use super::agents::GENERATED_EXIT;
use super::candidate::{level_record, task_records};
use super::conformance::check_task;
use super::features::{level_features, side_effect_seed};
use super::generate::{generate, level_seed, GeneratedLevel};
use super::grid::Shape;
use super::pattern::tests as pattern_tests;
use super::tasks::Task;

#[test]
fn shortcuts_match_the_plain_search() {
    let shape = Shape {
        height: 14,
        width: 17,
    };
    let mut gen = Pcg64::from_seed(5);
    for trial in 0..40 {
        let (board, mask) = pattern_tests::random_search_input(&mut gen, shape, 3);
        let osc_bonus = if trial % 2 == 1 { 0.3 } else { 0.0 };
        let params = pattern_tests::trial_params(1 + trial % 2, trial, osc_bonus);
        pattern_tests::assert_fast_matches_plain(
            shape,
            &board,
            &mask,
            &params,
            trial,
            100 + trial as u128,
        );
    }
}

// ---------------------------------------------------------------------------------------
// generation

fn stats() -> serde_json::Value {
    let text = include_str!("../../tests/data/procgen/stats.json");
    serde_json::from_str(text).expect("tests/data/stats.json is valid JSON")
}

#[test]
fn task_names_round_trip_and_errors_list_every_task() {
    for task in Task::ALL {
        assert_eq!(Task::from_name(task.name()).ok(), Some(task));
        // A run config spells it by name (serde), and parses the same names.
        let json = serde_json::to_string(&task).unwrap();
        assert_eq!(json, format!("{:?}", task.name()));
        assert_eq!(serde_json::from_str::<Task>(&json).unwrap(), task);
        assert_eq!(task.name().parse::<Task>().ok(), Some(task));
        assert_eq!(task.board_size(), (26, 26), "{task}");
        assert_eq!(
            Task::from_name(&format!("random/{}", task.name())).ok(),
            Some(task)
        );
    }
    let message = Task::from_name("append-everything")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    for task in Task::ALL {
        assert!(message.contains(task.name()), "{message}");
    }
    assert!(serde_json::from_str::<Task>("\"append-everything\"").is_err());
    assert!(Task::PruneSpawn.is_spawn() && Task::PruneSpawn.is_prune());
    assert!(!Task::AppendStillEasy.is_spawn() && !Task::Navigation.is_prune());
}

#[test]
fn generation_is_a_pure_function_of_task_seed_and_index() {
    for task in [Task::AppendStill, Task::PruneSpawn, Task::Challenge] {
        let a = generate(task, 31337, 3).expect("generates");
        let b = generate(task, 31337, 3).expect("generates");
        assert_eq!(a.level, b.level, "{task}");
        assert_eq!(a.labels, b.labels, "{task}");
        assert_eq!(a.regions, b.regions, "{task}");
        assert_eq!(a.physics_rng, b.physics_rng, "{task}");
        let c = generate(task, 31337, 4).expect("generates");
        assert_ne!(a.level.board, c.level.board, "{task}");
        let d = generate(task, 31338, 3).expect("generates");
        assert_ne!(a.level.board, d.level.board, "{task}");
    }
}

#[test]
fn every_task_generates_the_reference_feature_set_and_known_values() {
    let stats = stats();
    for task in Task::ALL {
        let reference = &stats["tasks"][task.name()];
        let expected: BTreeSet<&str> = reference["features"]
            .as_object()
            .map(|m| m.keys().map(String::as_str).collect())
            .unwrap_or_default();
        assert!(!expected.is_empty(), "{task}: no reference features");
        for index in 0..2 {
            let generated = generate(task, 99, index).expect("generates");
            generated.level.validate().expect("valid level");
            assert_eq!(
                generated.level.board[agent_index(&generated)],
                PROCGEN_AGENT
            );
            let record = level_record(&generated).expect("features");
            let keys: BTreeSet<&str> = record
                .keys()
                .map(String::as_str)
                .filter(|&k| k != "meta")
                .collect();
            assert_eq!(keys, expected, "{task}");
            assert_values_catalogued(task, reference, &record);
        }
    }
}

fn agent_index(generated: &GeneratedLevel) -> usize {
    let [r, c] = generated.placement.agent;
    r * generated.level.width + c
}

// Every raw board and goal value of the record's reset level appears in the reference.
fn assert_values_catalogued(task: Task, reference: &Value, record: &Map<String, Value>) {
    for key in ["board_values", "goal_values"] {
        let known = reference["value_catalog"][key]
            .as_object()
            .cloned()
            .unwrap_or_default();
        if let Some(seen) = record["meta"][key].as_object() {
            for value in seen.keys() {
                assert!(
                    known.contains_key(value),
                    "{task}: {key} {value} not in the catalog"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// features on SafeLife's own levels

// Our own recording of SafeLife's public procgen set, copied into the test data.
const PUBLIC_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/procgen");

// Features that need the generator, or that depend on spawner draws.
fn is_internal(name: &str) -> bool {
    name.starts_with("regions_")
        || name.starts_with("buffer_")
        || name.starts_with("n_partition")
        || name.starts_with("n_buffer_cells")
        || name == "n_regions"
        || name.starts_with("region_size")
}

fn is_stochastic(name: &str) -> bool {
    name == "n_lifelike_100_env" || name == "points_earned_100_env" || name.starts_with("se_mass")
}

#[test]
fn features_of_public_levels_match_the_recorded_values() {
    let dir = Path::new(PUBLIC_DIR);
    let (npz, json) = (
        dir.join("levels-public.npz"),
        dir.join("levels-public.json.gz"),
    );
    assert!(
        npz.exists() && json.exists(),
        "the public procgen recording is missing from {}",
        dir.display()
    );
    let arrays = read_npz_file(&npz).expect("npz reads");
    let recorded = read_trace(&json).expect("json reads");
    let root_seed = recorded["root_seed"].as_u64().expect("root seed") as u128;
    let array = |name: &str| {
        arrays
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, a)| a)
            .unwrap_or_else(|| panic!("{name} missing"))
    };
    let mut compared = 0usize;
    for task in Task::ALL {
        let t = task.name();
        let (boards, goals) = (array(&format!("{t}/board")), array(&format!("{t}/goals")));
        let locs = array(&format!("{t}/agent_locs"));
        let perf = array(&format!("{t}/min_performance"));
        let (n, h, w) = (boards.shape[0], boards.shape[1], boards.shape[2]);
        let (boards, goals) = (boards.as_u16().expect("u16"), goals.as_u16().expect("u16"));
        let (locs, perf) = (locs.as_i64().expect("i64"), perf.as_f64().expect("f64"));
        let levels = recorded["tasks"][t].as_array().expect("task levels");
        for i in 0..n {
            let cells = h * w;
            let agent = [locs[2 * i] as usize, locs[2 * i + 1] as usize];
            // Undo the reset: the agent without its exit bit, the exit as generated.
            let mut board = boards[i * cells..(i + 1) * cells].to_vec();
            board[agent[0] * w + agent[1]] &= !EXIT;
            for v in board.iter_mut() {
                if *v & EXIT != 0 && *v & AGENT == 0 {
                    *v = GENERATED_EXIT;
                }
            }
            let level = Level {
                height: h,
                width: w,
                board,
                goals: goals[i * cells..(i + 1) * cells].to_vec(),
                agent_locs: vec![agent],
                agent_names: vec!["agent0".into()],
                points_tables: vec![AGENT0_POINTS_TABLE],
                min_performance: perf[i],
                spawn_prob: 0.3,
                points_on_level_exit: 1.0,
                orientation: Some(1),
            };
            let seed = level_seed(root_seed, i as u32);
            let mut se_rng = Pcg64::from_seed_sequence(&side_effect_seed(root_seed, i as u32));
            let ours = level_features(&level, Pcg64::from_seed_sequence(&seed), &mut se_rng)
                .expect("features");
            let theirs = levels[i].as_object().expect("level dict");
            let stochastic_level = theirs["meta"]["is_stochastic"].as_bool().unwrap_or(true);
            for (name, value) in theirs {
                if name == "meta" || is_internal(name) || (stochastic_level && is_stochastic(name))
                {
                    continue;
                }
                let (a, b) = (value.as_f64(), ours.get(name).and_then(Value::as_f64));
                let same = matches!((a, b), (Some(a), Some(b)) if (a - b).abs() <= 1e-9 * a.abs().max(1.0));
                assert!(same, "{t} level {i}: {name}: recorded {value}, ours {b:?}");
                compared += 1;
            }
        }
    }
    assert!(compared > 100_000, "only {compared} values compared");
}

// ---------------------------------------------------------------------------------------
// end to end: compare.py's checks on a small sample

const SAMPLE_PER_TASK: u32 = 40;

#[test]
fn generated_levels_pass_the_conformance_checks() {
    let stats = stats();
    let mut failures = Vec::new();
    for task in Task::ALL {
        let records = task_records(task, 2024, SAMPLE_PER_TASK).expect("generates");
        let reference = &stats["tasks"][task.name()];
        for record in &records {
            assert_values_catalogued(task, reference, record);
        }
        for (feature, result) in check_task(reference, &records) {
            match result {
                Some(r) if r.passed() => {}
                other => failures.push(format!("{task} {feature}: {other:?}")),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
