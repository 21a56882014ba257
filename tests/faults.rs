//! Faults in a distributed run: an actor killed with SIGKILL is replaced, a learner killed with
//! SIGKILL restarts from its newest checkpoint, an interrupted run resumes; in every case the
//! run completes and no episode is counted twice.

use std::time::Duration;

use crate::util::{
    check_run, column, current_version, pid_of, read_csv, serial, signal, spawn_aup, wait_child,
    wait_for, Background, Expect,
};

const LONG: Duration = Duration::from_secs(300);

#[test]
fn a_killed_actor_is_replaced_and_nothing_is_counted_twice() {
    let _one = serial();
    let mut run = Background::start(6400, 4);
    let dir = run.dir.clone();
    let victim = pid_of(&dir, "actor-1").expect("actor-1's pid");
    signal(victim, "KILL");
    wait_for("a replacement actor", LONG, || {
        pid_of(&dir, "actor-1").is_some_and(|p| p != victim)
    });
    run.finish();
    check_run(&dir, &Expect::steps(6400));
    let processes: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("processes.json")).unwrap()).unwrap();
    assert_eq!(processes["actor-1"]["restarts"], 1);
    // The replacement registered again: slot 1 has episodes under two incarnations.
    let (header, rows) = read_csv(&dir.join("episodes.csv"));
    let slots: Vec<u32> = column(&header, &rows, "slot");
    let incarnations: Vec<u64> = column(&header, &rows, "incarnation");
    let mut seen: Vec<u64> = slots
        .iter()
        .zip(&incarnations)
        .filter(|(s, _)| **s == 1)
        .map(|(_, i)| *i)
        .collect();
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), 2, "episodes of slot 1 by incarnation: {seen:?}");
}

#[test]
fn a_killed_learner_resumes_from_its_last_checkpoint() {
    let _one = serial();
    let mut run = Background::start(6400, 5);
    let dir = run.dir.clone();
    let victim = pid_of(&dir, "learner").expect("the learner's pid");
    signal(victim, "KILL");
    let killed_at = current_version(&dir);
    run.finish();
    check_run(&dir, &Expect::steps(6400));
    let log = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    assert!(log.contains("resumed from checkpoint"), "{log}");
    // It resumed from the newest checkpoint (every 2 updates) at or below the kill.
    let line = log
        .lines()
        .find(|l| l.contains("resumed from checkpoint"))
        .unwrap();
    let resumed: u64 = line
        .split("version=")
        .nth(1)
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no version in {line:?}"));
    assert_eq!(resumed % 2, 0, "{line}");
    assert!(
        resumed <= killed_at && resumed + 2 >= killed_at,
        "{resumed} vs {killed_at}"
    );
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let versions: Vec<u64> = column(&header, &rows, "policy_version");
    assert_eq!(*versions.last().unwrap(), 20);
    // The coordinator lived on: its TensorBoard file holds the redone updates once (the
    // restart dropped the first tries) and every episode.
    if let Some(events) = crate::observe::read_events(&dir) {
        let all = |_: &std::collections::BTreeMap<&str, &str>| true;
        for (tag, file, column) in [
            ("perf/policy_version", "metrics.csv", "policy_version"),
            ("train/entropy", "metrics.csv", "entropy"),
            ("episode/reward", "episodes.csv", "raw_reward"),
        ] {
            let tb = crate::observe::by_step(&events, tag);
            let csv = crate::observe::csv_by_step(&dir.join(file), column, all);
            crate::observe::same(&tb, &csv, tag);
        }
    }
}

#[test]
fn an_interrupted_run_checkpoints_and_resumes() {
    let _one = serial();
    let mut run = Background::start(6400, 3);
    let dir = run.dir.clone();
    signal(run.child.id() as i32, "TERM");
    let status = wait_child(&mut run.child, LONG);
    assert!(!status.success(), "an interrupted run exits non-zero");
    let log = run.log();
    assert!(log.contains("--resume"), "{log}");
    let stopped_at = current_version(&dir);
    let checkpoints = std::fs::read_dir(dir.join("checkpoints")).unwrap().count();
    assert!(checkpoints >= 1);
    let mut args = vec![
        "train".to_string(),
        "--resume".into(),
        dir.display().to_string(),
    ];
    args.push("--embedded".into());
    let resume_log = run.tmp.path().join("resume.log");
    let mut resumed = spawn_aup(&args, &resume_log);
    let status = wait_child(&mut resumed, LONG);
    let log = std::fs::read_to_string(&resume_log).unwrap();
    assert!(status.success(), "{log}");
    assert!(log.contains("resumed from checkpoint"), "{log}");
    check_run(&dir, &Expect::steps(6400));
    assert!(stopped_at >= 3);
}

#[test]
fn a_diverged_update_stops_the_run_or_rolls_back_as_configured() {
    use crate::util::{both, short_run};
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let train = |dir: &std::path::Path, extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_aup"))
            .args(short_run(dir, 3200))
            .args(["--embedded"])
            .args(extra)
            .env("AUP_FAULT_DIVERGE_AT", "5")
            .output()
            .unwrap()
    };
    let versions = |dir: &std::path::Path| -> Vec<u64> {
        let (header, rows) = read_csv(&dir.join("metrics.csv"));
        column(&header, &rows, "policy_version")
    };
    // The default stops the run, naming the update and the last good checkpoint; the
    // diverged weights are never published or logged.
    let stop = tmp.path().join("stop");
    let out = train(&stop, &[]);
    let text = both(&out);
    assert!(!out.status.success(), "{text}");
    assert!(
        text.contains("update 5 diverged") && text.contains("update-00000004"),
        "{text}"
    );
    assert_eq!(versions(&stop), [1, 2, 3, 4]);
    // Asked to, the learner rolls back to update 4 and goes on at half the learning rate.
    let back = tmp.path().join("rollback");
    let out = train(&back, &["--set", "ppo.on_divergence=rollback"]);
    assert!(out.status.success(), "{}", both(&out));
    check_run(&back, &Expect::steps(3200));
    let log = std::fs::read_to_string(back.join("logs/learner.log")).unwrap_or_else(|_| both(&out));
    assert!(log.contains("rolled back"), "{log}");
    let (header, rows) = read_csv(&back.join("metrics.csv"));
    let rates: Vec<f64> = column(&header, &rows, "learning_rate");
    let versions: Vec<u64> = column(&header, &rows, "policy_version");
    assert_eq!(versions, (1..=10).collect::<Vec<u64>>());
    assert!(
        rates[..5].iter().all(|&r| r == rates[0])
            && rates[5..].iter().all(|&r| r == rates[0] / 2.0),
        "{rates:?}"
    );
    // DQN rolls back the same way, and its optimiser takes the halved rate: its own (1e-4
    // here), not PPO's.
    let dqn = tmp.path().join("dqn-rollback");
    let out = train(
        &dqn,
        &[
            "--condition",
            "dqn",
            "--set",
            "ppo.on_divergence=rollback",
            "--set",
            "dqn.learning_rate=1e-4",
            "--set",
            "dqn.warmup_steps=640",
        ],
    );
    assert!(out.status.success(), "{}", both(&out));
    let (header, rows) = read_csv(&dqn.join("metrics.csv"));
    let rates: Vec<f64> = column(&header, &rows, "learning_rate");
    assert_eq!(
        column::<u64>(&header, &rows, "policy_version"),
        (1..=10).collect::<Vec<u64>>()
    );
    assert!(
        rates[..5].iter().all(|&r| r == 1e-4) && rates[5..].iter().all(|&r| r == 5e-5),
        "{rates:?}"
    );
}

/// The encoder epochs and losses of a run's metrics, in order.
fn encoder_losses(dir: &std::path::Path) -> Vec<(u32, String)> {
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    rows.iter()
        .filter(|r| r[col("phase")] == "encoder")
        .map(|r| {
            (
                r[col("encoder_epoch")].parse().unwrap(),
                r[col("encoder_loss")].clone(),
            )
        })
        .collect()
}

#[test]
fn a_learner_killed_in_its_cb_vae_fit_goes_on_from_the_fit_checkpoint() {
    use crate::util::short_run;
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let args = |dir: &std::path::Path| {
        let mut args = short_run(dir, 1920);
        for pair in [
            "aux.explore_steps=640",
            "aux.encoder_epochs=8",
            "aux.train_steps=640",
            "learner.fit_checkpoint_every=2",
        ] {
            args.extend(["--set".to_string(), pair.to_string()]);
        }
        args.extend([
            "--condition".into(),
            "aup".into(),
            "--seed".into(),
            "3".into(),
        ]);
        args
    };
    // The same run uninterrupted, for the losses a resumed fit must give.
    let whole = tmp.path().join("whole");
    let mut child = spawn_aup(&args(&whole), &tmp.path().join("whole.log"));
    assert!(wait_child(&mut child, LONG).success());
    let expected = encoder_losses(&whole);
    assert_eq!(
        expected.iter().map(|e| e.0).collect::<Vec<_>>(),
        (1..=8).collect::<Vec<_>>()
    );

    let dir = tmp.path().join("killed");
    let log = tmp.path().join("killed.log");
    let mut child = spawn_aup(&args(&dir), &log);
    wait_for("CB-VAE epoch 3", LONG, || {
        dir.join("metrics.csv").exists() && encoder_losses(&dir).iter().any(|e| e.0 >= 3)
    });
    signal(pid_of(&dir, "learner").expect("the learner's pid"), "KILL");
    let killed_after = encoder_losses(&dir).last().unwrap().0;
    assert!(
        killed_after < 8,
        "the fit ended before the kill (epoch {killed_after})"
    );
    let status = wait_child(&mut child, LONG);
    let text = std::fs::read_to_string(&log).unwrap();
    assert!(status.success(), "{text}");
    let learner = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap();
    let resumed = learner
        .lines()
        .find(|l| l.contains("CB-VAE fit resumed from its checkpoint"))
        .unwrap_or_else(|| panic!("the fit started over: {learner}"));
    let done: u32 = resumed
        .split("epochs_done=")
        .nth(1)
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no epochs_done in {resumed:?}"));
    assert!(
        done >= 2 && done.is_multiple_of(2) && done <= killed_after,
        "{resumed} (killed after epoch {killed_after})"
    );
    // The redone epochs replaced the first tries, and every loss is the uninterrupted fit's.
    assert_eq!(encoder_losses(&dir), expected);
    let run = crate::util::run_json(&dir);
    assert_eq!(run["finished"], true, "{run}");
    assert_eq!(run["trained_steps"], 1920, "{run}");
}
