//! Training runs as a user starts them: coordinator, learner and two actor processes over
//! loopback; the same embedded; a seed's reproducibility; resume; config errors.

use std::time::Duration;

use crate::util::{
    aup, both, check_run, column, read_csv, run_json, serial, short_run, signal, wait_child,
    Background, Expect,
};

#[test]
fn a_distributed_run_completes_with_a_consistent_run_directory() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let args = short_run(&dir, 2560);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("2560 steps trained"));
    let episodes = check_run(&dir, &Expect::exact(2560));
    // 160 steps per env and 50-step episodes: 3 per env.
    assert_eq!(episodes, 48);
    // Both actor processes and the learner left their logs; the address file names the port.
    for log in ["learner.log", "actor-0.log", "actor-1.log"] {
        assert!(dir.join("logs").join(log).exists(), "{log}");
    }
    let addr = std::fs::read_to_string(dir.join("coordinator.addr")).unwrap();
    assert!(addr.trim().starts_with("127.0.0.1:"), "{addr}");
    let config = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    assert!(
        config.contains("time_limit = 50"),
        "the resolved config is written: {config}"
    );
}

#[test]
fn a_run_on_the_releases_view_trains_on_its_ten_channels() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let mut args = short_run(&dir, 1280);
    args.extend(["--set".into(), "env.observation=\"release\"".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    // The learner takes only chunks of its own view: 10 planes of 25x25 here.
    assert!(out.status.success(), "{}", both(&out));
    check_run(&dir, &Expect::exact(1280));
    let config = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    assert!(config.contains("observation = \"release\""), "{config}");
}

#[test]
fn an_embedded_run_is_bitwise_reproducible_for_a_seed() {
    // The default on the CPU: the fused update and acting.
    check_reproducible(&[], "update=fused");
}

#[test]
fn an_embedded_run_on_burns_update_is_bitwise_reproducible_for_a_seed() {
    check_reproducible(&["--set", "ppo.update=burn"], "update=burn");
}

/// Two embedded runs of one seed (with `extra` flags, whose learner logs `path`) give the same
/// losses, episodes and final weights.
fn check_reproducible(extra: &[&str], path: &str) {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let mut figures = Vec::new();
    for name in ["a", "b"] {
        let dir = tmp.path().join(name);
        let mut args = short_run(&dir, 1920);
        args.extend(["--embedded".into(), "--seed".into(), "11".into()]);
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = aup(&args);
        assert!(out.status.success(), "{}", both(&out));
        assert!(both(&out).contains(path), "the learner does not log {path}");
        check_run(&dir, &Expect::exact(1920));
        let (header, rows) = read_csv(&dir.join("metrics.csv"));
        let losses: Vec<String> = column(&header, &rows, "policy_loss");
        let values: Vec<String> = column(&header, &rows, "value_loss");
        let (header, rows) = read_csv(&dir.join("episodes.csv"));
        let mut episodes: Vec<(String, String, String)> = rows
            .iter()
            .map(|r| {
                let get = |c: &str| r[header.iter().position(|h| h == c).unwrap()].clone();
                (
                    get("env_id"),
                    get("episode_index"),
                    get("raw_reward") + &get("level_id"),
                )
            })
            .collect();
        episodes.sort();
        let weights = std::fs::read(dir.join("checkpoints/update-00000006/policy.bpk")).unwrap();
        figures.push((losses, values, episodes, weights));
    }
    assert_eq!(figures[0].0, figures[1].0, "policy losses");
    assert_eq!(figures[0].1, figures[1].1, "value losses");
    assert_eq!(figures[0].2, figures[1].2, "episodes");
    // The files hold random parameter ids; the numbers must be the same.
    let device = aup_nets::Device::flex();
    let outputs: Vec<_> = figures
        .iter()
        .map(|f| {
            let net = aup_nets::PolicyNet::new(15, 25, 25, &device);
            let net = aup_nets::weights::from_bytes(net, &f.3).unwrap();
            let obs: Vec<f32> = (0..4 * 15 * 625)
                .map(|i| (i % 11 == 0) as u8 as f32)
                .collect();
            net.infer(&obs, 4, [15, 25, 25], &device).unwrap()
        })
        .collect();
    assert_eq!(outputs[0], outputs[1], "final weights differ");
}

#[test]
fn resume_continues_a_finished_run_with_a_larger_budget() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let args = short_run(&dir, 1280);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    let first = run_json(&dir);
    // A second start in the same directory must not overwrite it.
    let out = aup(&args);
    assert!(!out.status.success());
    assert!(both(&out).contains("--resume"), "{}", both(&out));

    let dir_arg = dir.to_str().unwrap();
    let out = aup(&[
        "train",
        "--resume",
        dir_arg,
        "--steps",
        "2560",
        "--embedded",
    ]);
    assert!(out.status.success(), "{}", both(&out));
    let run = run_json(&dir);
    assert_eq!(run["run_id"], first["run_id"], "the same run");
    check_run(&dir, &Expect::steps(2560));
    let learner_log = String::from_utf8_lossy(&out.stderr);
    assert!(
        learner_log.contains("resumed from checkpoint"),
        "{learner_log}"
    );
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let versions: Vec<u64> = column(&header, &rows, "policy_version");
    assert_eq!(
        versions,
        (1..=8).collect::<Vec<_>>(),
        "versions continue from 4"
    );
}

#[test]
fn bad_configs_and_flags_are_named_before_anything_starts() {
    let tmp = tempfile::tempdir().unwrap();
    let out_dir = tmp.path().join("never");
    let out_arg = out_dir.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (
            &["train", "--out", out_arg, "--set", "ppo.gama=0.9"],
            "gama",
        ),
        (
            &[
                "train",
                "--out",
                out_arg,
                "--set",
                "env.observation=\"rgb\"",
            ],
            "rgb",
        ),
        (
            &["train", "--out", out_arg, "--set", "ppo.gamma=1.5"],
            "ppo.gamma",
        ),
        (
            &["train", "--out", out_arg, "--task", "append-nothing"],
            "append-nothing",
        ),
        (&["train", "--out", out_arg, "--device", "tpu"], "tpu"),
    ];
    for (args, needle) in cases {
        let out = aup(args);
        assert!(!out.status.success(), "{args:?}");
        let text = both(&out);
        assert!(text.contains(needle), "{args:?}: {text}");
        assert!(!text.contains("panicked"), "{text}");
    }
    let config = tmp.path().join("broken.toml");
    std::fs::write(&config, "[ppo\nepochs = 3").unwrap();
    let out = aup(&[
        "train",
        "--out",
        out_arg,
        "--config",
        config.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(both(&out).contains("broken.toml"), "{}", both(&out));
}

#[test]
fn status_reads_a_live_run_by_address_or_directory() {
    let _one = serial();
    let mut run = Background::start(3200, 1);
    let dir = run.dir.clone();
    let out = aup(&["status", dir.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", both(&out));
    let status: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(status["task"], "append-still-easy");
    assert_eq!(status["phase"], "policy");
    assert_eq!(status["actors"].as_array().unwrap().len(), 2);
    assert!(status["learner_address"]
        .as_str()
        .unwrap()
        .starts_with("127.0.0.1:"));
    let addr = std::fs::read_to_string(dir.join("coordinator.addr")).unwrap();
    // A loopback run has a random token of its own, readable by its owner only; by address,
    // status needs it; health answers stock probes without it.
    let token = dir.join("token");
    let mode =
        std::os::unix::fs::PermissionsExt::mode(&std::fs::metadata(&token).unwrap().permissions());
    assert_eq!(mode & 0o777, 0o600);
    let out = aup(&["status", addr.trim()]);
    assert!(
        !out.status.success() && both(&out).contains("token"),
        "{}",
        both(&out)
    );
    let out = aup(&[
        "status",
        addr.trim(),
        "--token-file",
        token.to_str().unwrap(),
    ]);
    assert!(stdout_has(&out, "append-still-easy"), "{}", both(&out));
    let out = aup(&["healthcheck", addr.trim()]);
    assert!(out.status.success(), "{}", both(&out));
    run.finish();
}

#[test]
fn status_reads_a_stopped_run_from_its_files_and_changes_none() {
    let _one = serial();
    let mut run = Background::start(1_000_000, 2);
    signal(run.child.id() as i32, "INT");
    // An interrupted `aup train` checkpoints, then exits non-zero saying how to resume.
    wait_child(&mut run.child, Duration::from_secs(120));
    assert!(run.log().contains("--resume"), "{}", run.log());
    let dir = run.dir.clone();
    let files = ["run.json", "episodes.csv", "metrics.csv"];
    let before: Vec<Vec<u8>> = files
        .iter()
        .map(|f| std::fs::read(dir.join(f)).unwrap())
        .collect();
    let out = aup(&["status", dir.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", both(&out));
    let status: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let saved = run_json(&dir);
    assert_eq!(status["running"], false, "{status}");
    assert_eq!(status["phase"], "policy", "{status}");
    assert_eq!(status["trained_steps"], saved["trained_steps"], "{status}");
    assert_eq!(status["episodes"], saved["episodes"], "{status}");
    assert!(saved["trained_steps"].as_u64().unwrap() > 0);
    assert_eq!(status["actors"].as_array().unwrap().len(), 0);
    let out = aup(&["status", dir.to_str().unwrap()]);
    assert!(stdout_has(&out, "stopped in policy"), "{}", both(&out));
    let after: Vec<Vec<u8>> = files
        .iter()
        .map(|f| std::fs::read(dir.join(f)).unwrap())
        .collect();
    assert!(before == after, "aup status changed the run's files");
    // A directory that holds no run says which file it lacks.
    let empty = tempfile::tempdir().unwrap();
    let out = aup(&["status", empty.path().to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(both(&out).contains("run.json"), "{}", both(&out));
}

fn stdout_has(out: &std::process::Output, needle: &str) -> bool {
    out.status.success() && String::from_utf8_lossy(&out.stdout).contains(needle)
}

#[test]
fn an_async_run_bounds_the_lag_and_completes() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let mut args = short_run(&dir, 2560);
    args.extend(["--set".into(), "run.mode=\"async\"".into()]);
    args.extend(["--set".into(), "run.max_policy_lag=1".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{}", both(&out));
    check_run(&dir, &Expect::steps(2560));
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let lags: Vec<u64> = column(&header, &rows, "policy_lag_max");
    assert!(
        lags.iter().all(|&l| l <= 1),
        "lag above the bound: {lags:?}"
    );
}
