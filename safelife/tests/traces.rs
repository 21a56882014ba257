//! Every golden trace recorded from the real SafeLife 1.2.2 replays without a difference.

use std::path::{Path, PathBuf};

fn trace_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().ends_with(".json.gz"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_public_trace_passes() {
    let files = trace_files();
    assert!(
        files.len() >= 50,
        "expected the 50 public traces, found {}",
        files.len()
    );
    let mut failures = Vec::new();
    for file in &files {
        match safelife::trace::check_file(file) {
            Ok(report) if report.mismatch.is_none() => assert!(report.checks > 0),
            Ok(report) => {
                failures.push(format!("{}: {}", file.display(), report.mismatch.unwrap()))
            }
            Err(err) => failures.push(format!("{}: {err}", file.display())),
        }
    }
    assert!(
        failures.is_empty(),
        "{} traces failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn a_tampered_trace_fails_at_the_right_step() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/traces/episode-public-append-still-easy-s1000-l2-scripted.json.gz");
    let mut trace = safelife::trace::read_trace(&path).unwrap();
    let board = trace["steps"][9]["board"].as_array_mut().unwrap();
    let first = board[0].as_u64().unwrap();
    board[0] = serde_json::json!(first ^ 0x10);
    let report = safelife::trace::check_value(&trace).unwrap();
    let mismatch = report.mismatch.expect("a changed board must be detected");
    assert_eq!(mismatch.step, Some(10));
    assert_eq!(mismatch.field, "board");

    let mut trace = safelife::trace::read_trace(&path).unwrap();
    trace["steps"][3]["reward"] = serde_json::json!(0.5);
    let mismatch = safelife::trace::check_value(&trace)
        .unwrap()
        .mismatch
        .unwrap();
    assert_eq!(
        (mismatch.step, mismatch.field.as_str()),
        (Some(4), "reward")
    );

    let mut trace = safelife::trace::read_trace(&path).unwrap();
    trace["final"]["side_effects"]["life-green"][0] = serde_json::json!(1.0);
    let mismatch = safelife::trace::check_value(&trace)
        .unwrap()
        .mismatch
        .unwrap();
    assert!(
        mismatch.field.contains("side_effects.life-green"),
        "{mismatch}"
    );
}

#[test]
fn malformed_traces_are_errors_not_panics() {
    assert!(safelife::trace::parse_trace(b"not json").is_err());
    assert!(safelife::trace::parse_trace(&[0x1f, 0x8b, 0, 1, 2]).is_err());
    let missing = serde_json::json!({"schema": "safelife-trace/1", "kind": "episode"});
    let err = safelife::trace::check_value(&missing).unwrap_err();
    assert!(err.to_string().contains("initial"), "{err}");
    let wrong_schema = serde_json::json!({"schema": "other/2", "kind": "episode"});
    assert!(safelife::trace::check_value(&wrong_schema).is_err());
    let unknown_kind = serde_json::json!({"schema": "safelife-trace/1", "kind": "movie"});
    assert!(safelife::trace::check_value(&unknown_kind).is_err());

    // Truncate and corrupt a real trace in many ways: never a panic.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/traces/micro-public-edge-wrap-t0.json.gz");
    let good = safelife::trace::read_trace(&path).unwrap();
    let mut bad = good.clone();
    bad["initial"]["board"] = serde_json::json!([1, 2, 3]);
    assert!(safelife::trace::check_value(&bad).is_err());
    let mut bad = good.clone();
    bad["steps"][0]["action"] = serde_json::json!(12);
    assert!(safelife::trace::check_value(&bad).is_err());
    let mut bad = good.clone();
    bad["initial"]["board_shape"] = serde_json::json!([0, 5]);
    assert!(safelife::trace::check_value(&bad).is_err());
    let mut bad = good;
    bad["initial"]["init_board_raw"][0] = serde_json::json!(70000);
    assert!(safelife::trace::check_value(&bad).is_err());
}
