//! Helpers shared by the whole-flow tests: running the binary, short runs, reading a run
//! directory, and checking that its files agree with each other.

use std::collections::HashSet;
use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::sync::{Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// Runs the binary to completion.
pub fn aup(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aup"))
        .args(args)
        .output()
        .expect("the aup binary runs")
}

/// Starts the binary in the background (its output goes to `log`).
pub fn spawn_aup(args: &[String], log: &Path) -> Child {
    let file = std::fs::File::create(log).unwrap();
    Command::new(env!("CARGO_BIN_EXE_aup"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(file.try_clone().unwrap())
        .stderr(file)
        .spawn()
        .expect("the aup binary starts")
}

/// The output's stdout as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Both outputs as text, for failure messages.
pub fn both(out: &Output) -> String {
    format!(
        "stdout:\n{}\nstderr:\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

static TRAINING: Mutex<()> = Mutex::new(());

/// One training run at a time: two cores, and the fault tests time their kills.
pub fn serial() -> MutexGuard<'static, ()> {
    TRAINING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Episode length in the short runs: episodes end often enough to be counted.
pub const TIME_LIMIT: u64 = 50;

/// `aup train` arguments of a short run: 16 envs, 50-step episodes, a checkpoint every 2
/// updates.
pub fn short_run(out: &Path, steps: u64) -> Vec<String> {
    [
        "train",
        "--out",
        out.to_str().unwrap(),
        "--steps",
        &steps.to_string(),
        "--set",
        &format!("env.time_limit={TIME_LIMIT}"),
        "--set",
        "learner.checkpoint_every=2",
        // A killed actor's replacement takes its slot 3 s after it fell silent.
        "--set",
        "actors.takeover_after_seconds=3",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// `aup train --resume DIR --steps STEPS --embedded`.
pub fn resume_embedded(dir: &Path, steps: u64) -> Output {
    let steps = steps.to_string();
    aup(&[
        "train",
        "--resume",
        dir.to_str().unwrap(),
        "--steps",
        &steps,
        "--embedded",
    ])
}

/// The newest checkpoint directory of the run in `dir`.
pub fn newest_checkpoint(dir: &Path) -> std::path::PathBuf {
    let mut checkpoints: Vec<_> = std::fs::read_dir(dir.join("checkpoints"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    checkpoints.sort();
    checkpoints.pop().expect("a checkpoint")
}

/// A short run started in the background, with its directory and log.
pub struct Background {
    /// Holds the run directory.
    pub tmp: tempfile::TempDir,
    /// The run directory.
    pub dir: std::path::PathBuf,
    /// `aup train`.
    pub child: Child,
}

impl Background {
    /// Starts `aup train` on a short run of `steps` in a fresh directory, and waits until the
    /// learner has made `version`.
    pub fn start(steps: u64, version: u64) -> Self {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("run");
        let child = spawn_aup(&short_run(&dir, steps), &tmp.path().join("train.log"));
        wait_for(
            &format!("update {version}"),
            Duration::from_secs(300),
            || current_version(&dir) >= version,
        );
        Background { tmp, dir, child }
    }

    /// What `aup train` printed.
    pub fn log(&self) -> String {
        std::fs::read_to_string(self.tmp.path().join("train.log")).unwrap()
    }

    /// Waits for `aup train` to finish and asserts that it succeeded.
    pub fn finish(&mut self) {
        let status = wait_child(&mut self.child, Duration::from_secs(300));
        assert!(status.success(), "{}", self.log());
    }
}

/// A CSV file as its header and rows.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

/// One column of a CSV, parsed.
pub fn column<T: std::str::FromStr>(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<T>
where
    T::Err: std::fmt::Debug,
{
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    rows.iter().map(|r| r[i].parse().unwrap()).collect()
}

/// The run's `run.json`.
pub fn run_json(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("run.json")).unwrap()).unwrap()
}

/// What a finished run's files must agree on.
pub struct Expect {
    /// The step budget.
    pub total_steps: u64,
    /// Envs in the run.
    pub envs: u64,
    /// Env steps all actors took, when known exactly (sync mode without faults).
    pub exact_env_steps: Option<u64>,
}

impl Expect {
    /// A run of `total_steps` over the default 16 envs, with faults or resumes (so the actors'
    /// env steps are not known exactly).
    pub fn steps(total_steps: u64) -> Self {
        Expect {
            total_steps,
            envs: 16,
            exact_env_steps: None,
        }
    }

    /// A run of `total_steps` over 16 envs in sync mode without faults: every env stepped
    /// exactly its share.
    pub fn exact(total_steps: u64) -> Self {
        Expect {
            exact_env_steps: Some(total_steps),
            ..Expect::steps(total_steps)
        }
    }
}

/// Checks a finished run directory: counters, metrics, episodes and checkpoint agree, and no
/// episode appears twice. Returns the number of episodes.
pub fn check_run(dir: &Path, expect: &Expect) -> usize {
    let run = run_json(dir);
    assert_eq!(run["finished"], true, "{run}");
    assert_eq!(run["trained_steps"], expect.total_steps, "{run}");
    assert!(dir.join("config.toml").exists());

    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let trained: Vec<u64> = column(&header, &rows, "trained_steps");
    let versions: Vec<u64> = column(&header, &rows, "policy_version");
    assert_eq!(*trained.last().unwrap(), expect.total_steps);
    let final_version = *versions.last().unwrap();
    assert_eq!(
        final_version * 320,
        expect.total_steps,
        "320 steps per update"
    );
    for (v, t) in versions.iter().zip(&trained) {
        assert_eq!(v * 320, *t, "every update trains one 320-step batch");
    }
    for pair in versions.windows(2) {
        assert!(
            pair[0] < pair[1],
            "metrics.csv goes from version {} to {}: a version logged twice or out of order",
            pair[0],
            pair[1]
        );
    }

    let (header, rows) = read_csv(&dir.join("episodes.csv"));
    let slots: Vec<u32> = column(&header, &rows, "slot");
    let incarnations: Vec<u64> = column(&header, &rows, "incarnation");
    let indices: Vec<u64> = column(&header, &rows, "episode_index");
    let lengths: Vec<u64> = column(&header, &rows, "length");
    let mut keys = HashSet::new();
    for i in 0..rows.len() {
        assert!(
            keys.insert((slots[i], incarnations[i], indices[i])),
            "episode {:?} logged twice",
            (slots[i], incarnations[i], indices[i])
        );
        assert!(lengths[i] >= 1 && lengths[i] <= TIME_LIMIT);
    }
    assert_eq!(
        run["episodes"],
        rows.len() as u64,
        "run.json counts every logged episode"
    );
    if let Some(env_steps) = expect.exact_env_steps {
        let total: u64 = lengths.iter().sum();
        assert!(
            total <= env_steps,
            "{total} episode steps > {env_steps} env steps"
        );
        assert!(
            total + expect.envs * TIME_LIMIT > env_steps,
            "{total} episode steps: episodes are missing from {env_steps} env steps"
        );
    }

    let checkpoint = dir.join(format!("checkpoints/update-{final_version:08}"));
    for file in ["policy.bpk", "optimizer.bin", "state.json"] {
        assert!(
            checkpoint.join(file).exists(),
            "{} has no {file}",
            checkpoint.display()
        );
    }
    let state: serde_json::Value =
        serde_json::from_slice(&std::fs::read(checkpoint.join("state.json")).unwrap()).unwrap();
    assert_eq!(state["trained_steps"], expect.total_steps);
    rows.len()
}

/// Waits until `ready` holds, failing after `timeout`.
pub fn wait_for(what: &str, timeout: Duration, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// The last policy version in a run's metrics (0 before the first update).
pub fn current_version(dir: &Path) -> u64 {
    let path = dir.join("metrics.csv");
    let Ok(text) = std::fs::read_to_string(path) else {
        return 0;
    };
    text.lines()
        .skip(1)
        .last()
        .and_then(|l| l.split(',').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// A role's pid from `processes.json`.
pub fn pid_of(dir: &Path, role: &str) -> Option<i32> {
    let text = std::fs::read(dir.join("processes.json")).ok()?;
    let value: serde_json::Value = serde_json::from_slice(&text).ok()?;
    value[role]["pid"].as_i64().map(|p| p as i32)
}

/// Sends `signal` to `pid` with the `kill` command.
pub fn signal(pid: i32, signal: &str) {
    let status = Command::new("kill")
        .args([&format!("-{signal}"), &pid.to_string()])
        .status()
        .unwrap();
    assert!(status.success(), "kill -{signal} {pid}");
}

/// Waits for a child to exit within `timeout` and returns its status.
pub fn wait_child(child: &mut Child, timeout: Duration) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            panic!("the process did not finish within {timeout:?}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}
