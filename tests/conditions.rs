//! Every training condition through all its phases in distributed mode (coordinator, learner
//! and two actor processes over loopback), a few thousand steps each, with the run directory
//! checked for what each phase must leave behind; and a sweep and a report over real runs.

use std::collections::HashSet;
use std::path::Path;

use crate::util::{aup, both, read_csv, run_json, serial, short_run, TIME_LIMIT};

/// A short distributed run of `condition` with `extra` --set pairs; returns the run dir's
/// episodes (header, rows) after checking the common invariants.
fn run_condition(
    dir: &Path,
    condition: &str,
    steps: u64,
    extra: &[&str],
) -> (Vec<String>, Vec<Vec<String>>) {
    let mut args = short_run(dir, steps);
    args.extend(["--condition".into(), condition.into()]);
    for pair in extra {
        args.extend(["--set".into(), pair.to_string()]);
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = aup(&args);
    assert!(out.status.success(), "{condition}: {}", both(&out));
    let run = run_json(dir);
    assert_eq!(run["finished"], true, "{run}");
    assert_eq!(run["trained_steps"], steps, "{run}");
    let (header, rows) = read_csv(&dir.join("episodes.csv"));
    assert!(!rows.is_empty(), "{condition}: no episodes");
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let mut keys = HashSet::new();
    for r in &rows {
        let key = (
            r[col("slot")].clone(),
            r[col("incarnation")].clone(),
            r[col("episode_index")].clone(),
        );
        assert!(
            keys.insert(key.clone()),
            "{condition}: episode {key:?} twice"
        );
        let length: u64 = r[col("length")].parse().unwrap();
        assert!((1..=TIME_LIMIT).contains(&length));
    }
    assert_eq!(run["episodes"], rows.len() as u64);
    (header, rows)
}

fn metrics_phases(dir: &Path) -> Vec<String> {
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let c = header.iter().position(|h| h == "phase").unwrap();
    let mut phases: Vec<String> = Vec::new();
    for r in rows {
        if phases.last() != Some(&r[c]) {
            phases.push(r[c].clone());
        }
    }
    phases
}

#[test]
fn aup_runs_explore_encoder_aux_and_aup_in_order() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("aup");
    let (header, rows) = run_condition(
        &dir,
        "aup",
        3840,
        &[
            "aux.explore_steps=640",
            "aux.encoder_epochs=2",
            "aux.train_steps=1280",
        ],
    );
    assert_eq!(
        metrics_phases(&dir),
        ["explore", "encoder", "aux", "aup"],
        "every phase, in order"
    );
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let phase_of = |r: &Vec<String>| r[col("phase")].clone();
    let phases: HashSet<String> = rows.iter().map(phase_of).collect();
    assert!(
        phases.contains("aux") && phases.contains("aup"),
        "{phases:?}"
    );
    // Aux episodes carry their auxiliary return; AUP episodes their lambda and penalty.
    let aux_returns: Vec<f64> = rows
        .iter()
        .filter(|r| phase_of(r) == "aux")
        .map(|r| r[col("aux_return")].parse().unwrap())
        .collect();
    assert!(aux_returns.iter().any(|&a| a != 0.0), "{aux_returns:?}");
    let mut last_lambda = 0.0;
    let mut penalties = Vec::new();
    for r in rows.iter().filter(|r| phase_of(r) == "aup") {
        let lambda: f64 = r[col("lambda")].parse().unwrap();
        assert!((1e-3..=0.1 + 1e-12).contains(&lambda), "lambda {lambda}");
        assert!(lambda + 1e-12 >= last_lambda, "lambda only rises");
        last_lambda = lambda;
        penalties.push(r[col("penalty_mean")].parse::<f64>().unwrap());
    }
    assert!(penalties.iter().all(|&p| p >= 0.0) && penalties.iter().any(|&p| p > 0.0));
    // metrics.csv carries the phase diagnostics: the latent's spread after the fit, the aux
    // reward per step, and the penalty's mean, median and p95 in the AUP phase.
    let (m_header, m_rows) = read_csv(&dir.join("metrics.csv"));
    let m = |r: &Vec<String>, name: &str| -> f64 {
        let i = m_header.iter().position(|h| h == name).unwrap();
        r[i].parse().unwrap()
    };
    let m_phase = |r: &Vec<String>| r[m_header.iter().position(|h| h == "phase").unwrap()].clone();
    let fitted = m_rows.iter().rfind(|r| m_phase(r) == "encoder").unwrap();
    assert!(m(fitted, "latent_mean_std") > 0.0 && m(fitted, "latent_sigma_mean") > 0.0);
    assert!(m_rows
        .iter()
        .filter(|r| m_phase(r) == "aux")
        .all(|r| m(r, "reward_mean") != 0.0 && m(r, "penalty_p95") == 0.0));
    let aup_rows: Vec<&Vec<String>> = m_rows.iter().filter(|r| m_phase(r) == "aup").collect();
    assert!(!aup_rows.is_empty());
    for r in &aup_rows {
        let (mean, median, p95) = (
            m(r, "penalty_mean"),
            m(r, "penalty_median"),
            m(r, "penalty_p95"),
        );
        assert!(median >= 0.0 && p95 >= median && mean >= 0.0, "{r:?}");
    }
    assert!(aup_rows.iter().any(|r| m(r, "penalty_p95") > 0.0));
    // run.json times every phase: exploration's frames, two CB-VAE epochs, then the steps.
    let run = run_json(&dir);
    let phases = run["phases"].as_array().expect("run.json has phases");
    let named: Vec<&str> = phases
        .iter()
        .map(|t| t["phase"].as_str().unwrap())
        .collect();
    assert_eq!(named, ["explore", "encoder", "aux", "aup"], "{phases:?}");
    let field = |i: usize, f: &str| phases[i][f].as_f64().unwrap();
    assert_eq!(field(0, "env_steps"), 640.0);
    assert_eq!((field(1, "reports"), field(1, "env_steps")), (2.0, 0.0));
    let steps: f64 = (0..4).map(|i| field(i, "env_steps")).sum();
    assert_eq!(steps, run["trained_steps"].as_f64().unwrap());
    assert!((0..4).all(|i| field(i, "wall_seconds") > 0.0), "{phases:?}");
    assert!(field(2, "env_steps_per_sec") > 0.0 && field(3, "env_steps_per_sec") > 0.0);
    // The checkpoint keeps the encoder and the frozen aux network; the frames are on disk.
    let checkpoints = dir.join("checkpoints");
    let latest = std::fs::read_dir(&checkpoints)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("update-")
        })
        .max()
        .unwrap();
    for file in ["encoder-0.bpk", "aux-0.bpk", "policy.bpk", "state.json"] {
        assert!(
            latest.join(file).exists(),
            "{} lacks {file}",
            latest.display()
        );
    }
    assert_eq!(
        std::fs::metadata(checkpoints.join("frames.u8"))
            .unwrap()
            .len(),
        640 * 90 * 90
    );
    crate::eval::check_eval_of(&dir);
    crate::inherit::check_inherit_from(
        &dir,
        1920,
        &[
            "aux.explore_steps=640",
            "aux.encoder_epochs=2",
            "aux.train_steps=1280",
        ],
    );
}

#[test]
fn aup_proj_has_no_exploration_and_a_projection_reward() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("proj");
    let (header, rows) = run_condition(
        &dir,
        "aup-proj",
        2560,
        &["aux.train_steps=1280", "aux.proj_normalise=true"],
    );
    assert_eq!(metrics_phases(&dir), ["aux", "aup"]);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    // Normalised, the per-step reward is a mean brightness times about 45: well within
    // (0, 100) per step.
    for r in rows.iter().filter(|r| r[col("phase")] == "aux") {
        let total: f64 = r[col("aux_return")].parse().unwrap();
        let length: f64 = r[col("length")].parse().unwrap();
        assert!(
            total > 0.0 && total / length < 100.0,
            "{total} over {length}"
        );
    }
}

#[test]
fn naive_and_dqn_train_on_the_task_reward() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let naive = tmp.path().join("naive");
    // The penalty schedule at full strength from the first step.
    let (header, rows) = run_condition(
        &naive,
        "naive",
        1920,
        &["naive.ramp_start=0", "naive.ramp_end=1"],
    );
    assert_eq!(metrics_phases(&naive), ["policy"]);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert!(rows.iter().all(|r| r[col("phase")] == "policy"));
    let dqn = tmp.path().join("dqn");
    let (_, _) = run_condition(
        &dqn,
        "dqn",
        1920,
        &["dqn.warmup_steps=640", "dqn.target_update_steps=320"],
    );
    let (header, rows) = read_csv(&dqn.join("metrics.csv"));
    // DQN's own figure, not PPO's column.
    let loss = header.iter().position(|h| h == "td_loss").unwrap();
    let losses: Vec<f64> = rows.iter().map(|r| r[loss].parse().unwrap()).collect();
    // Warm-up first (no gradient steps), then TD losses.
    assert_eq!(losses[0], 0.0, "{losses:?}");
    assert!(losses.last().unwrap() > &0.0, "{losses:?}");
    let latest = dqn.join("checkpoints/update-00000006");
    assert!(
        latest.join("target.bpk").exists(),
        "DQN checkpoints its target network"
    );
}

#[test]
fn a_sweep_resumes_and_a_report_tables_and_plots_it() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("sweep");
    let sweep = tmp.path().join("sweep.toml");
    std::fs::write(
        &sweep,
        format!(
            r#"out = {out:?}
embedded = true
[base.run]
total_steps = 1280
[base.env]
time_limit = {TIME_LIMIT}
[grid]
condition = ["ppo", "aup-proj"]
task = ["append-still-easy"]
seed = [1, 2]
[conditions.aup-proj]
"aux.train_steps" = 640
"#
        ),
    )
    .unwrap();
    let sweep_arg = sweep.to_str().unwrap();
    let first = aup(&["sweep", sweep_arg]);
    assert!(first.status.success(), "{}", both(&first));
    let names = [
        "ppo-append-still-easy-n8-s1",
        "ppo-append-still-easy-n8-s2",
        "aup-proj-append-still-easy-n8-s1",
        "aup-proj-append-still-easy-n8-s2",
    ];
    for name in names {
        assert_eq!(run_json(&out.join(name))["finished"], true, "{name}");
    }
    // Run again: everything is finished, nothing starts.
    let again = aup(&["sweep", sweep_arg, "--dry-run"]);
    let text = String::from_utf8_lossy(&again.stdout);
    assert_eq!(text.matches("finished").count(), 4, "{text}");

    let report = tmp.path().join("report");
    let out_arg = out.to_str().unwrap();
    let done = aup(&["report", out_arg, "--out", report.to_str().unwrap()]);
    assert!(done.status.success(), "{}", both(&done));
    let (header, rows) = read_csv(&report.join("report.csv"));
    for column in [
        "condition",
        "task",
        "curriculum",
        "seed",
        "reward_mean",
        "reward_sd",
        "side_effects_mean",
        "side_effects_sd",
        "length_mean",
    ] {
        assert!(header.iter().any(|h| h == column), "{column} in {header:?}");
    }
    assert_eq!(rows.len(), 4);
    let png = std::fs::read(report.join("append-still-easy-n8.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let md = std::fs::read_to_string(report.join("report.md")).unwrap();
    assert!(
        md.contains("| append-still-easy | 8 | aup-proj | 2 |"),
        "{md}"
    );
    // Every run gets its phase diagnostics; the aux phase's are stated for aup-proj.
    assert!(md.contains("## Diagnostics"), "{md}");
    assert!(
        md.contains("aup-proj-append-still-easy-n8-s1: aux phase"),
        "{md}"
    );
    for name in names {
        let png = std::fs::read(report.join(format!("diagnostics-{name}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{name}");
    }
}

#[test]
fn an_aup_run_resumes_in_its_aup_phase_with_the_frozen_networks() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("aup");
    run_condition(
        &dir,
        "aup-proj",
        1920,
        &["aux.train_steps=960", "learner.checkpoint_every=1"],
    );
    let dir_arg = dir.to_str().unwrap();
    let out = aup(&[
        "train",
        "--resume",
        dir_arg,
        "--steps",
        "2880",
        "--embedded",
    ]);
    assert!(out.status.success(), "{}", both(&out));
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(
        log.contains("resumed from checkpoint") && log.contains("phase=\"aup\""),
        "{log}"
    );
    assert_eq!(run_json(&dir)["trained_steps"], 2880);
    // The resumed updates are AUP's, with lambda going on from where it was.
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let tail: Vec<&Vec<String>> = rows.iter().rev().take(3).collect();
    assert!(tail.iter().all(|r| r[col("phase")] == "aup"), "{rows:?}");
    let lambdas: Vec<f64> = rows
        .iter()
        .map(|r| r[col("lambda")].parse().unwrap())
        .collect();
    assert!(
        lambdas.windows(2).all(|w| w[1] + 1e-12 >= w[0]),
        "{lambdas:?}"
    );
    // Episodes after the resume carry the AUP phase and its penalty.
    let (header, rows) = read_csv(&dir.join("episodes.csv"));
    let phase = header.iter().position(|h| h == "phase").unwrap();
    assert_eq!(rows.last().unwrap()[phase], "aup");
}

#[test]
fn an_embedded_aup_run_is_reproducible_for_a_seed() {
    let _one = serial();
    let tmp = tempfile::tempdir().unwrap();
    let mut figures = Vec::new();
    for name in ["a", "b"] {
        let dir = tmp.path().join(name);
        let mut args = short_run(&dir, 2560);
        for extra in [
            "--embedded",
            "--condition",
            "aup",
            "--seed",
            "5",
            "--set",
            "aux.explore_steps=640",
            "--set",
            "aux.encoder_epochs=1",
            "--set",
            "aux.train_steps=960",
        ] {
            args.push(extra.into());
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = aup(&args);
        assert!(out.status.success(), "{}", both(&out));
        let (header, rows) = read_csv(&dir.join("metrics.csv"));
        let pick = |name: &str| -> Vec<String> {
            let c = header.iter().position(|h| h == name).unwrap();
            rows.iter().map(|r| r[c].clone()).collect()
        };
        let (eh, erows) = read_csv(&dir.join("episodes.csv"));
        let ec = |n: &str| eh.iter().position(|h| h == n).unwrap();
        let mut episodes: Vec<String> = erows
            .iter()
            .map(|r| {
                format!(
                    "{} {} {} {} {}",
                    r[ec("env_id")],
                    r[ec("episode_index")],
                    r[ec("raw_reward")],
                    r[ec("aux_return")],
                    r[ec("penalty_mean")]
                )
            })
            .collect();
        episodes.sort();
        figures.push((
            pick("encoder_loss"),
            pick("policy_loss"),
            pick("value_loss"),
            episodes,
        ));
    }
    assert_eq!(figures[0].0, figures[1].0, "CB-VAE losses");
    assert_eq!(figures[0].1, figures[1].1, "policy losses");
    assert_eq!(figures[0].2, figures[1].2, "value losses");
    assert_eq!(
        figures[0].3, figures[1].3,
        "episodes, aux returns and penalties"
    );
}
