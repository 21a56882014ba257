//! The `aup` binary as a user runs it: trace checking, showing levels, benchmarks, bad input.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{aup, stdout};

fn traces_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("safelife/tests/data/traces")
}

#[test]
fn check_traces_passes_every_public_trace() {
    let out = aup(&["env", "check-traces", traces_dir().to_str().unwrap()]);
    let text = stdout(&out);
    let last = text.lines().last().unwrap_or_default();
    assert_eq!(last, "50 passed, 0 failed", "{text}");
    assert!(out.status.success());
    assert_eq!(text.lines().filter(|l| l.contains(": OK")).count(), 50);
}

#[test]
fn check_traces_reports_the_first_difference_and_fails() {
    let tmp = tempfile::tempdir().unwrap();
    let src = traces_dir().join("micro-public-push-pull-shove-t0.json.gz");
    let mut trace = safelife::trace::read_trace(&src).unwrap();
    trace["steps"][4]["done"] = serde_json::json!(true);
    let bad = tmp.path().join("tampered.json");
    std::fs::write(&bad, serde_json::to_vec(&trace).unwrap()).unwrap();
    let junk = tmp.path().join("junk.json.gz");
    std::fs::write(&junk, b"\x1f\x8bnot really gzip").unwrap();
    let good = src.to_str().unwrap();
    let out = aup(&[
        "env",
        "check-traces",
        good,
        bad.to_str().unwrap(),
        junk.to_str().unwrap(),
    ]);
    let text = stdout(&out);
    assert!(!out.status.success());
    assert!(
        text.contains("tampered.json: FAIL step 5: field done"),
        "{text}"
    );
    assert!(text.contains("junk.json.gz: ERROR"), "{text}");
    assert_eq!(text.lines().last().unwrap(), "1 passed, 2 failed");
}

#[test]
fn show_draws_a_level_and_names_bad_files() {
    let tmp = tempfile::tempdir().unwrap();
    let trace = safelife::trace::read_trace(
        &traces_dir().join("episode-public-append-still-easy-s1000-l2-scripted.json.gz"),
    )
    .unwrap();
    let (level, _) = safelife::trace::episode_start(&trace).unwrap();
    let path = tmp.path().join("level.npz");
    safelife::levels::save_level(&path, &safelife::levels::data_from_level(&level, None)).unwrap();
    let out = aup(&["env", "show", path.to_str().unwrap()]);
    let text = stdout(&out);
    assert!(out.status.success(), "{text}");
    assert_eq!(text.lines().filter(|l| l.len() == 52).count(), 26, "{text}");
    assert!(
        text.contains("available points 69, required to open the exit 0, exit open"),
        "{text}"
    );

    let out = aup(&["env", "show", path.to_str().unwrap(), "--index", "3"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("holds 1 level"));
    let missing = tmp.path().join("missing.npz");
    let out = aup(&["env", "show", missing.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.npz"));
}

#[test]
fn play_without_a_terminal_says_what_to_do() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("x.npz");
    std::fs::write(&path, b"").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_aup"))
        .args(["env", "play", path.to_str().unwrap()])
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs a terminal"));
}

#[test]
fn bench_env_prints_the_documented_json_keys() {
    let out = aup(&[
        "bench",
        "env",
        "--json",
        "--steps",
        "3000",
        "--repeats",
        "1",
        "--side-effect-episodes",
        "1",
        "--levelgen-count",
        "1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let value: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "levelgen_ms",
        "steps_per_sec_obs",
        "steps_per_sec_no_obs",
        "side_effect_ms",
        "obs_unpack_f32_ns",
    ] {
        assert!(
            value[key]
                .as_f64()
                .is_some_and(|v| v.is_finite() && v > 0.0),
            "{key}: {value}"
        );
    }
}

#[test]
fn gen_writes_levels_that_load_and_features_writes_a_candidate_file() {
    let tmp = tempfile::tempdir().unwrap();
    let out = aup(&[
        "env",
        "gen",
        "--task",
        "prune-still",
        "--seed",
        "3",
        "--count",
        "2",
        "--out",
        tmp.path().to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let levels = safelife::levels::load_levels(tmp.path()).unwrap();
    assert_eq!(levels.len(), 2);
    // The files hold exactly the generated levels.
    let generated = safelife::procgen::generate(safelife::procgen::Task::PruneStill, 3, 1).unwrap();
    assert_eq!(levels[1].level.board, generated.level.board);

    let bad = aup(&[
        "env",
        "gen",
        "--task",
        "prune-everything",
        "--out",
        tmp.path().to_str().unwrap(),
    ]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("prune-everything")
            && err.contains("append-still-easy")
            && err.contains("navigation"),
        "{err}"
    );

    let file = tmp.path().join("features.json");
    let out = aup(&[
        "env",
        "features",
        "--seed",
        "4",
        "--count",
        "2",
        "--task",
        "append-still",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let value: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    let levels = value["tasks"]["append-still"].as_array().unwrap();
    assert_eq!(levels.len(), 2);
    for key in [
        "n_regions",
        "n_wall",
        "initial_available_points",
        "se_mass_green_t1000",
        "n_changed_100",
    ] {
        assert!(levels[0][key].is_number(), "{key}");
    }
}
