//! `aux.from_checkpoint` on a real AUP run: a second run takes its encoder and frozen aux
//! network and trains only the AUP phase, from the first run's step counter on; and the
//! refused inputs write nothing.

use std::path::Path;

use crate::util::{aup, both, newest_checkpoint, read_csv, run_json, short_run};

/// Starts an AUP phase at another lambda* from `source` (a finished short AUP run whose aux
/// phase ends at `aup_start` global steps) and checks what the new run holds.
pub fn check_inherit_from(source: &Path, aup_start: u64, extra: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("lambda-0.5");
    let total = aup_start + 960;
    let run = |dir: &Path, from: &str, condition: &str| {
        let mut args = short_run(dir, total);
        args.extend(["--condition".into(), condition.into()]);
        for pair in extra {
            args.extend(["--set".into(), pair.to_string()]);
        }
        args.extend([
            "--set".into(),
            format!("aux.from_checkpoint={from:?}"),
            "--set".into(),
            "aup.lambda_final=0.5".into(),
        ]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        aup(&args)
    };
    let out = run(&dir, source.to_str().unwrap(), "aup");
    assert!(out.status.success(), "{}", both(&out));
    let learner_log = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    assert!(
        learner_log.contains("aux phase taken from another run"),
        "{learner_log}"
    );
    let summary = run_json(&dir);
    assert_eq!(summary["trained_steps"], total, "{summary}");
    // Only the AUP phase ran, and run.json credits it with its own steps, not the inherited.
    let phases = summary["phases"].as_array().unwrap();
    let named: Vec<&str> = phases
        .iter()
        .map(|t| t["phase"].as_str().unwrap())
        .collect();
    assert_eq!(named, ["aup"], "{phases:?}");
    assert_eq!(phases[0]["env_steps"].as_f64().unwrap(), 960.0);
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    assert!(rows.iter().all(|r| r[col("phase")] == "aup"), "{rows:?}");
    let first_steps: u64 = rows[0][col("trained_steps")].parse().unwrap();
    assert!(
        first_steps > aup_start && first_steps <= aup_start + 320,
        "{first_steps}"
    );
    let lambdas: Vec<f64> = rows
        .iter()
        .map(|r| r[col("lambda")].parse().unwrap())
        .collect();
    assert!(lambdas.windows(2).all(|w| w[1] >= w[0]), "{lambdas:?}");
    let last = lambdas[lambdas.len() - 1];
    assert!(
        lambdas[0] < 0.25 && last > 0.3 && last <= 0.5 + 1e-9,
        "{lambdas:?}"
    );
    let (header, rows) = read_csv(&dir.join("episodes.csv"));
    let phase = header.iter().position(|h| h == "phase").unwrap();
    let steps = header.iter().position(|h| h == "trained_steps").unwrap();
    assert!(!rows.is_empty());
    for r in &rows {
        assert_eq!(r[phase], "aup", "{r:?}");
        assert!(r[steps].parse::<u64>().unwrap() >= aup_start, "{r:?}");
    }
    // The new run's checkpoint holds the source's networks byte for byte, and no frames.
    let (theirs, ours) = (newest_checkpoint(source), newest_checkpoint(&dir));
    for file in ["encoder-0.bpk", "aux-0.bpk"] {
        assert_eq!(
            std::fs::read(theirs.join(file)).unwrap(),
            std::fs::read(ours.join(file)).unwrap(),
            "{file}"
        );
    }
    assert!(!dir.join("checkpoints/frames.u8").exists());
    let config = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    assert!(config.contains("from_checkpoint"), "{config}");

    // A path without a checkpoint is refused by name before anything trains.
    let missing = tmp.path().join("no-such-run");
    let refused = tmp.path().join("refused");
    let out = run(&refused, missing.to_str().unwrap(), "aup");
    assert!(!out.status.success());
    let text = both(&out);
    assert!(
        text.contains("no checkpoint there") && text.contains("no-such-run"),
        "{text}"
    );
    assert!(!refused.join("checkpoints").exists() || newest_exists_not(&refused));
    // A condition without an aux phase cannot take one.
    let ppo = tmp.path().join("ppo");
    let out = run(&ppo, source.to_str().unwrap(), "ppo");
    assert!(!out.status.success());
    let text = both(&out);
    assert!(text.contains("aux.from_checkpoint"), "{text}");
    assert!(!ppo.join("episodes.csv").exists());
}

/// No `update-*` checkpoint was written in `dir`.
fn newest_exists_not(dir: &Path) -> bool {
    std::fs::read_dir(dir.join("checkpoints"))
        .unwrap()
        .all(|e| {
            !e.unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("update-")
        })
}
