//! Watching a run with the tools researchers and operators use, each read by its own library:
//! TensorBoard's event files (every update's figures and every episode at its global step, the
//! same numbers as the CSVs, also after a resume) and the Prometheus endpoint during a run.

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::io::{Read, Write};
use std::path::Path;
use std::time::Duration;

use crate::util::{
    aup, both, current_version, read_csv, resume_embedded, serial, short_run, spawn_aup,
    wait_child, wait_for,
};

/// The Python with the independent readers (PyPI's tensorboard and prometheus-client); `None`
/// (the test skips) when none is configured.
fn readers_python() -> Option<OsString> {
    // `.ci/run` installs them in a virtualenv and sets AUP_READERS_PYTHON to its interpreter
    // (and AUP_REQUIRE_READERS_PYTHON=1).
    let python = std::env::var_os("AUP_READERS_PYTHON");
    if python.is_none() {
        assert!(
            std::env::var_os("AUP_REQUIRE_READERS_PYTHON").is_none(),
            "AUP_REQUIRE_READERS_PYTHON is set but AUP_READERS_PYTHON is not"
        );
        eprintln!(
            "SKIPPED: the independent readers need AUP_READERS_PYTHON (a Python with PyPI's \
             tensorboard and prometheus-client; .ci/run makes one)"
        );
    }
    python
}

/// Runs `tests/python/SCRIPT` with `args` and `stdin`; its JSON output.
fn python_json(python: &OsString, script: &str, args: &[&Path], stdin: &str) -> serde_json::Value {
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/python")
        .join(script);
    let mut child = std::process::Command::new(python)
        .arg(script)
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", both(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `dir/tb` as TensorBoard's EventAccumulator reads it.
pub(crate) fn read_events(dir: &Path) -> Option<serde_json::Value> {
    let python = readers_python()?;
    Some(python_json(
        &python,
        "read_tensorboard.py",
        &[&dir.join("tb")],
        "",
    ))
}

/// `tag`'s values by step, sorted within each step.
pub(crate) fn by_step(events: &serde_json::Value, tag: &str) -> BTreeMap<u64, Vec<f64>> {
    let mut found: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for pair in events["scalars"][tag].as_array().unwrap_or(&Vec::new()) {
        let v = pair[1].as_f64().unwrap_or(f64::NAN);
        found.entry(pair[0].as_u64().unwrap()).or_default().push(v);
    }
    for values in found.values_mut() {
        values.sort_by(f64::total_cmp);
    }
    found
}

/// The CSV's `column` by `trained_steps`, as TensorBoard stores it (f32), sorted within each
/// step; rows kept by `keep`.
pub(crate) fn csv_by_step(
    path: &Path,
    column: &str,
    keep: impl Fn(&BTreeMap<&str, &str>) -> bool,
) -> BTreeMap<u64, Vec<f64>> {
    let (header, rows) = read_csv(path);
    let mut found: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for row in &rows {
        let fields: BTreeMap<&str, &str> = header
            .iter()
            .map(String::as_str)
            .zip(row.iter().map(String::as_str))
            .collect();
        if !keep(&fields) {
            continue;
        }
        let step: u64 = fields["trained_steps"].parse().unwrap();
        let v: f64 = fields[column].parse().unwrap();
        found.entry(step).or_default().push(v as f32 as f64);
    }
    for values in found.values_mut() {
        values.sort_by(f64::total_cmp);
    }
    found
}

pub(crate) fn same(tb: &BTreeMap<u64, Vec<f64>>, csv: &BTreeMap<u64, Vec<f64>>, what: &str) {
    assert!(!csv.is_empty(), "{what}: the CSV has rows");
    let equal = tb.len() == csv.len()
        && tb.iter().zip(csv).all(|((s1, a), (s2, b))| {
            s1 == s2
                && a.len() == b.len()
                && a.iter()
                    .zip(b)
                    .all(|(x, y)| x == y || (x.is_nan() && y.is_nan()))
        });
    assert!(equal, "{what}: TensorBoard {tb:?}\nCSV {csv:?}");
}

#[test]
fn tensorboard_reads_the_same_numbers_as_the_csvs_across_a_resume() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let mut args = short_run(&dir, 1920);
    args.push("--embedded".into());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    let out = resume_embedded(&dir, 3200);
    assert!(out.status.success(), "{}", both(&out));
    let Some(events) = read_events(&dir) else {
        return;
    };
    let metrics = dir.join("metrics.csv");
    let episodes = dir.join("episodes.csv");
    let all = |_: &BTreeMap<&str, &str>| true;
    // Every column of both logs, under the tag the docs' table gives it in a PPO run.
    let perf = [
        "policy_version",
        "trained_steps",
        "accepted_steps",
        "stale_steps",
        "rejected_chunks",
        "policy_lag_mean",
        "policy_lag_max",
        "update_seconds",
        "interval_seconds",
        "wall_seconds",
    ];
    let train = [
        "policy_loss",
        "value_loss",
        "entropy",
        "approx_kl",
        "clip_fraction",
        "explained_variance",
        "learning_rate",
        "grad_norm",
        "reward_mean",
    ];
    let mut expected: Vec<(String, &Path, &str)> = Vec::new();
    expected.extend(
        perf.iter()
            .map(|c| (format!("perf/{c}"), metrics.as_path(), *c)),
    );
    expected.extend(
        train
            .iter()
            .map(|c| (format!("train/{c}"), metrics.as_path(), *c)),
    );
    for (tag, column) in [
        ("episode/reward", "raw_reward"),
        ("episode/wrapped_reward", "wrapped_reward"),
        ("episode/side_effects", "side_effects"),
        ("episode/length", "length"),
        ("episode/success", "success"),
    ] {
        expected.push((tag.to_string(), episodes.as_path(), column));
    }
    for (tag, file, column) in &expected {
        same(&by_step(&events, tag), &csv_by_step(file, column, all), tag);
    }
    // Nothing else but the side effects by key, each the CSV's `key=value` of the episodes
    // that name that key.
    let tags: Vec<&String> = events["scalars"].as_object().unwrap().keys().collect();
    let by_key: Vec<&&String> = tags
        .iter()
        .filter(|t| t.starts_with("episode/side_effects/"))
        .collect();
    assert!(!by_key.is_empty(), "{tags:?}");
    assert_eq!(tags.len(), expected.len() + by_key.len(), "{tags:?}");
    let (header, rows) = read_csv(&episodes);
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (steps, keys) = (column("trained_steps"), column("side_effects_by_key"));
    for tag in by_key {
        let key = tag.trim_start_matches("episode/side_effects/");
        let mut csv: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
        for row in &rows {
            for pair in row[keys].split(';') {
                if let Some(v) = pair.strip_prefix(&format!("{key}=")) {
                    let v: f64 = v.parse().unwrap();
                    csv.entry(row[steps].parse().unwrap())
                        .or_default()
                        .push(v as f32 as f64);
                }
            }
        }
        for values in csv.values_mut() {
            values.sort_by(f64::total_cmp);
        }
        same(&by_step(&events, tag), &csv, tag);
    }
    // Ten updates of 320 steps, each at its own step, none twice after the resume.
    let versions = by_step(&events, "perf/policy_version");
    assert_eq!(versions.len(), 10, "{versions:?}");
    let config = events["texts"]["run/config"][0][1].as_str().unwrap();
    assert!(config.contains("total_steps = 3200"), "{config}");
    let phases = &events["texts"]["run/phase"];
    assert_eq!(phases[0][1], "policy", "{phases}");
}

/// `GET /metrics` from `address`: the body.
fn scrape(address: &str) -> String {
    let mut stream = std::net::TcpStream::connect(address).unwrap();
    stream
        .write_all(format!("GET /metrics HTTP/1.1\r\nHost: {address}\r\n\r\n").as_bytes())
        .unwrap();
    let mut answer = String::new();
    stream.read_to_string(&mut answer).unwrap();
    let (head, body) = answer.split_once("\r\n\r\n").unwrap();
    assert!(head.starts_with("HTTP/1.1 200 OK"), "{head}");
    assert!(head.contains("text/plain; version=0.0.4"), "{head}");
    body.to_string()
}

#[test]
fn prometheus_scrapes_the_runs_progress_while_it_trains() {
    let Some(python) = readers_python() else {
        return;
    };
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let mut args = short_run(&dir, 4800);
    args.extend(["--metrics-listen".into(), "127.0.0.1:0".into()]);
    let mut child = spawn_aup(&args, &tmp.path().join("train.log"));
    wait_for("update 3", Duration::from_secs(300), || {
        current_version(&dir) >= 3
    });
    let address = std::fs::read_to_string(dir.join("metrics.addr")).unwrap();
    let families = python_json(&python, "parse_prometheus.py", &[], &scrape(address.trim()));
    let value = |family: &str, sample: &str| -> f64 {
        let samples = families[family]["samples"].as_array().unwrap();
        let found = samples.iter().find(|s| s[0] == sample).unwrap();
        found[2].as_f64().unwrap()
    };
    assert_eq!(families["aup_env_steps"]["type"], "counter");
    let steps = value("aup_env_steps", "aup_env_steps_total");
    assert!((3.0 * 320.0..4800.0).contains(&steps), "{steps}");
    assert_eq!(value("aup_total_steps", "aup_total_steps"), 4800.0);
    assert!(value("aup_updates", "aup_updates_total") >= 3.0);
    assert_eq!(value("aup_actors_connected", "aup_actors_connected"), 2.0);
    assert_eq!(
        value("aup_learner_registered", "aup_learner_registered"),
        1.0
    );
    let phases = families["aup_phase"]["samples"].as_array().unwrap();
    let current: Vec<&str> = phases
        .iter()
        .filter(|s| s[2] == 1.0)
        .map(|s| s[1]["phase"].as_str().unwrap())
        .collect();
    assert_eq!(current, ["policy"]);
    let info = &families["aup_run_info"]["samples"][0][1];
    assert_eq!(info["task"], "append-still-easy", "{info}");
    let rejected = families["aup_rejected"]["samples"].as_array().unwrap();
    assert_eq!(rejected.len(), 3, "{rejected:?}");
    let status = wait_child(&mut child, Duration::from_secs(300));
    assert!(status.success());
}
