//! `aup eval` on a real AUP run's checkpoint: episodes and per-step penalty files, the frozen
//! aux agent as the player, the same seed giving the same files, and refused inputs.

use std::path::Path;

use crate::util::{aup, both, read_csv};

fn eval(args: &[&str]) -> std::process::Output {
    let mut all = vec!["eval"];
    all.extend_from_slice(args);
    aup(&all)
}

/// Plays `run` (a finished short AUP run) with its own penalty and checks what `aup eval` writes.
pub fn check_eval_of(run: &Path) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("policy");
    let run_s = run.to_str().unwrap();
    let args = [
        run_s,
        "--episodes",
        "5",
        "--envs",
        "2",
        "--seed",
        "3",
        "--penalty-from",
        run_s,
        "--lambda",
        "0.5",
        "--device",
        "flex",
        "--out",
    ];
    let with_out = |dir: &Path| {
        let mut a: Vec<&str> = args.to_vec();
        a.push(dir.to_str().unwrap());
        eval(&a)
    };
    let o = with_out(&out);
    assert!(o.status.success(), "{}", both(&o));
    assert!(out.join("eval.toml").exists());
    let (header, rows) = read_csv(&out.join("episodes.csv"));
    assert_eq!(rows.len(), 5, "one row per episode");
    let col = |h: &[String], name: &str| {
        h.iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no {name} in {h:?}"))
    };
    let episodes: Vec<u64> = rows
        .iter()
        .map(|r| r[col(&header, "episode")].parse().unwrap())
        .collect();
    assert_eq!(episodes, [0, 1, 2, 3, 4]);
    for name in [
        "score",
        "side_effects",
        "penalty_sum",
        "lambda_penalty_sum",
        "aup_reward",
    ] {
        col(&header, name);
    }
    let (s_header, steps) = read_csv(&out.join("steps.csv"));
    for name in [
        "penalty",
        "lambda_penalty",
        "aup_reward",
        "green_destroyed",
        "z0_0_mean",
        "z0_0_sigma",
    ] {
        col(&s_header, name);
    }
    let lengths: u64 = rows
        .iter()
        .map(|r| r[col(&header, "length")].parse::<u64>().unwrap())
        .sum();
    assert_eq!(
        steps.len() as u64,
        lengths,
        "one step row per step of a reported episode"
    );
    // Each episode's step penalties add up to its penalty_sum, and lambda weighs them.
    for r in &rows {
        let e = &r[col(&header, "episode")];
        let sum: f64 = steps
            .iter()
            .filter(|s| &s[0] == e)
            .map(|s| s[col(&s_header, "penalty")].parse::<f64>().unwrap())
            .sum();
        let recorded: f64 = r[col(&header, "penalty_sum")].parse().unwrap();
        assert!(
            (sum - recorded).abs() <= 1e-3 * recorded.abs().max(1.0),
            "{sum} {recorded}"
        );
        let weighed: f64 = r[col(&header, "lambda_penalty_sum")].parse().unwrap();
        assert!((weighed - 0.5 * recorded).abs() < 1e-6 * recorded.abs().max(1.0));
    }
    assert!(steps
        .iter()
        .any(|s| s[col(&s_header, "penalty")].parse::<f64>().unwrap() > 0.0));
    // The same seed plays the same episodes.
    let again = tmp.path().join("again");
    let o = with_out(&again);
    assert!(o.status.success(), "{}", both(&o));
    for file in ["episodes.csv", "steps.csv"] {
        assert_eq!(
            std::fs::read(out.join(file)).unwrap(),
            std::fs::read(again.join(file)).unwrap(),
            "{file} differs between two runs of one seed"
        );
    }
    // An output folder that holds an evaluation is not overwritten.
    let o = with_out(&out);
    assert!(!o.status.success());
    assert!(
        both(&o).contains("already holds an evaluation"),
        "{}",
        both(&o)
    );

    // The frozen aux agent plays greedily, on one picked level.
    let aux = tmp.path().join("aux");
    let o = eval(&[
        run_s,
        "--net",
        "aux-0",
        "--greedy",
        "--level",
        "0",
        "--episodes",
        "2",
        "--envs",
        "1",
        "--device",
        "flex",
        "--out",
        aux.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", both(&o));
    let (_, rows) = read_csv(&aux.join("episodes.csv"));
    assert_eq!(rows.len(), 2);

    // Bad choices are named.
    let bad = tmp.path().join("bad");
    let bad_s = bad.to_str().unwrap();
    for (flags, says) in [
        (vec!["--net", "aux-3"], "holds 1 frozen aux networks"),
        (vec!["--net", "value"], "give `policy` or `aux-N`"),
        (vec!["--level", "99"], "level index 99 is out of range"),
        (
            vec!["--procgen", "no-such-task", "--level-seed", "1"],
            "--procgen no-such-task",
        ),
    ] {
        let mut a = vec![run_s];
        a.extend(flags);
        a.extend(["--out", bad_s]);
        let o = eval(&a);
        assert!(!o.status.success(), "{a:?} succeeded");
        assert!(both(&o).contains(says), "{a:?}: {}", both(&o));
    }
    assert!(
        !bad.join("episodes.csv").exists(),
        "a refused eval writes no episodes"
    );
}
