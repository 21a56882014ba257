//! Who may write a run directory, and what a damaged one does: one owner at a time, roles that
//! die with `aup train`, directories without `run.json` refused, recordings never overwritten,
//! and checkpoints that prove themselves (a damaged newest one falls back to the previous).

use std::path::Path;
use std::time::Duration;

use sha2::{Digest, Sha256};

use crate::util::{
    aup, both, check_run, newest_checkpoint, pid_of, read_csv, resume_embedded, serial, short_run,
    signal, spawn_aup, wait_child, wait_for, Background, Expect,
};

fn alive(pid: i32) -> bool {
    // /proc/PID/stat's third field is the state: a zombie (Z) has exited.
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .ok()
        .and_then(|s| {
            s.rsplit(')')
                .next()
                .map(|rest| !rest.trim_start().starts_with('Z'))
        })
        .unwrap_or(false)
}

fn embedded_run(dir: &Path, steps: u64, extra: &[&str]) {
    let mut args = short_run(dir, steps);
    args.push("--embedded".into());
    args.extend(extra.iter().map(|s| s.to_string()));
    let out = aup(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(out.status.success(), "{}", both(&out));
}

#[test]
fn a_second_owner_is_refused_with_the_holders_pid() {
    let _one = serial();
    let mut run = Background::start(3840, 2);
    let dir = run.dir.clone();
    let out = resume_embedded(&dir, 3840);
    assert!(!out.status.success(), "{}", both(&out));
    let text = both(&out);
    assert!(
        text.contains("held by process") && text.contains(&run.child.id().to_string()),
        "{text}"
    );
    run.finish();
    check_run(&dir, &Expect::steps(3840));
}

#[test]
fn killing_aup_train_takes_its_roles_with_it_and_the_run_resumes() {
    let _one = serial();
    let mut run = Background::start(3840, 2);
    let dir = run.dir.clone();
    let roles: Vec<i32> = ["learner", "actor-0", "actor-1"]
        .iter()
        .map(|r| pid_of(&dir, r).unwrap_or_else(|| panic!("{r}'s pid")))
        .collect();
    signal(run.child.id() as i32, "KILL");
    wait_child(&mut run.child, Duration::from_secs(10));
    wait_for("the roles to exit", Duration::from_secs(60), || {
        roles.iter().all(|&pid| !alive(pid))
    });
    let log = run.tmp.path().join("resume.log");
    let args = ["train", "--resume", dir.to_str().unwrap()].map(String::from);
    let mut resumed = spawn_aup(&args, &log);
    let status = wait_child(&mut resumed, Duration::from_secs(300));
    let text = std::fs::read_to_string(&log).unwrap();
    let learner = std::fs::read_to_string(dir.join("logs/learner.log")).unwrap_or_default();
    let tail: String = learner
        .lines()
        .rev()
        .take(40)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect::<Vec<_>>()
        .join("\n");
    assert!(status.success(), "{text}\nthe learner's log ends:\n{tail}");
    check_run(&dir, &Expect::steps(3840));
}

#[test]
fn a_directory_with_outputs_but_no_run_json_is_refused_unless_forced() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    embedded_run(&dir, 640, &[]);
    let episodes = std::fs::read(dir.join("episodes.csv")).unwrap();
    std::fs::remove_file(dir.join("run.json")).unwrap();
    let mut args = short_run(&dir, 640);
    args.push("--embedded".into());
    let new = aup(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let resume = resume_embedded(&dir, 640);
    for out in [&new, &resume] {
        assert!(!out.status.success(), "{}", both(out));
        let text = both(out);
        assert!(
            text.contains("no run.json") && text.contains("--force"),
            "{text}"
        );
    }
    assert_eq!(std::fs::read(dir.join("episodes.csv")).unwrap(), episodes);
    embedded_run(&dir, 640, &["--force"]);
    check_run(&dir, &Expect::steps(640));
    let aside: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("replaced-")
        })
        .collect();
    assert_eq!(aside.len(), 1, "{aside:?}");
    assert_eq!(
        std::fs::read(aside[0].join("episodes.csv")).unwrap(),
        episodes,
        "the old outputs are moved aside intact"
    );
}

#[test]
fn a_lost_run_json_count_never_reuses_an_incarnation() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    embedded_run(&dir, 640, &[]);
    let path = dir.join("run.json");
    let mut run: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    run["incarnations"] = 0.into();
    std::fs::write(&path, serde_json::to_vec(&run).unwrap()).unwrap();
    let (_, before) = read_csv(&dir.join("episodes.csv"));
    // 80 more steps per env: every env ends an episode after the resume.
    let out = resume_embedded(&dir, 1920);
    assert!(out.status.success(), "{}", both(&out));
    // check_run fails on a key logged twice and on run.json counting more than is logged.
    check_run(&dir, &Expect::steps(1920));
    let (_, after) = read_csv(&dir.join("episodes.csv"));
    assert!(
        after.len() >= before.len() + 16,
        "the resumed part's episodes are logged, not dropped as repeats: {} then {}",
        before.len(),
        after.len()
    );
}

#[test]
fn a_removed_recording_is_never_overwritten() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let record = ["--set", "record.max_file_episodes=20"];
    embedded_run(&dir, 1920, &record);
    let recordings = dir.join("recordings");
    let first = recordings.join("episodes-0000.mcap");
    let second = recordings.join("episodes-0001.mcap");
    let kept = std::fs::read(&second).unwrap();
    std::fs::remove_file(&first).unwrap();
    let mut args = vec![
        "train",
        "--resume",
        dir.to_str().unwrap(),
        "--steps",
        "3200",
        "--embedded",
    ];
    args.extend(record);
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    assert_eq!(std::fs::read(&second).unwrap(), kept, "episodes-0001 kept");
    assert!(!first.exists(), "the removed number is not reused");
    assert!(recordings.join("episodes-0002.mcap").exists());
}

fn set_checksum(checkpoint: &Path, file: &str) {
    let path = checkpoint.join("state.json");
    let mut state: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let digest: String = Sha256::digest(std::fs::read(checkpoint.join(file)).unwrap())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    state["sha256"][file] = digest.into();
    std::fs::write(&path, serde_json::to_vec(&state).unwrap()).unwrap();
}

/// NaN bytes at the end of a burnpack file (its tensors' data), which still load.
fn poison(file: &Path) {
    let mut bytes = std::fs::read(file).unwrap();
    let n = bytes.len();
    bytes[n - 64..].fill(0xff);
    std::fs::write(file, bytes).unwrap();
}

#[test]
fn a_damaged_newest_checkpoint_falls_back_to_the_previous_one() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    embedded_run(&dir, 960, &["--set", "learner.checkpoint_every=1"]);
    let newest = newest_checkpoint(&dir);
    assert!(newest.ends_with("update-00000003"), "{}", newest.display());
    poison(&newest.join("policy.bpk"));
    let out = resume_embedded(&dir, 1280);
    assert!(out.status.success(), "{}", both(&out));
    let text = both(&out);
    assert!(
        text.contains("policy.bpk") && text.contains("damaged") && text.contains("falling back"),
        "{text}"
    );
    assert!(text.contains("version=2"), "resumed from update 2: {text}");
    // Version 3 is trained again; its first row is moved aside, not logged twice.
    check_run(&dir, &Expect::steps(1280));
    let (_, rewound) = read_csv(&dir.join("metrics-rewound.csv"));
    assert_eq!(rewound.len(), 1, "{rewound:?}");
    assert_eq!(rewound[0][0], "3");
}

#[test]
fn a_checkpoint_with_non_finite_weights_is_refused_by_name() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    embedded_run(&dir, 640, &[]);
    let newest = newest_checkpoint(&dir);
    // Checksums that match: the bytes were written this way (a diverged model), not damaged.
    poison(&newest.join("policy.bpk"));
    set_checksum(&newest, "policy.bpk");
    let out = resume_embedded(&dir, 1280);
    assert!(!out.status.success(), "{}", both(&out));
    let text = both(&out);
    let name = newest.file_name().unwrap().to_str().unwrap();
    assert!(
        text.contains("non-finite weights") && text.contains(name),
        "{text}"
    );
}
