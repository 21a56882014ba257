//! `aup sweep CONFIG`: a grid of runs (conditions x tasks x curricula x seeds, and any config
//! key as an extra axis) carried out as a queue of `aup train` processes, several at once if
//! asked. Run again, it skips finished runs and resumes unfinished ones, so an interrupted
//! sweep continues where it stopped; a finished run whose `run.total_steps` the sweep file
//! has since raised is resumed to the new budget.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitCode, Stdio};
use std::time::Duration;

use anyhow::{bail, Context, Result};
use aup_proto::RunConfig;
use clap::Args;
use serde::{Deserialize, Serialize};

/// Options of `aup sweep`.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// The sweep file (TOML: `out`, `parallel`, `[base]`, `[grid]`, `[conditions.NAME]`).
    pub config: PathBuf,
    /// Runs at once (overrides the file's `parallel`).
    #[arg(long)]
    pub parallel: Option<usize>,
    /// Print the runs and what would happen to each, and start nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// A sweep file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Where the run directories go (relative to the working directory).
    pub out: PathBuf,
    /// Runs at once (1).
    #[serde(default = "one")]
    pub parallel: usize,
    /// Run every role in one process (`aup train --embedded`).
    #[serde(default)]
    pub embedded: bool,
    /// The run config every run starts from (the keys of `config.toml`).
    #[serde(default)]
    pub base: toml::Table,
    /// The axes.
    pub grid: Grid,
    /// Overrides per condition, as dotted keys (`"aux.explore_steps" = 10000`).
    #[serde(default)]
    pub conditions: BTreeMap<String, BTreeMap<String, toml::Value>>,
}

fn one() -> usize {
    1
}

/// The sweep's axes; every combination is one run.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// `run.condition` values.
    pub condition: Vec<String>,
    /// `run.task` values.
    pub task: Vec<String>,
    /// `curriculum.levels` values (N_env; 0 = a new level every episode).
    #[serde(default = "eight")]
    pub levels: Vec<u64>,
    /// `run.seed` values.
    pub seed: Vec<u64>,
    /// Further axes: any config key and its values (the paper's lambda*, |R|, Z sweeps).
    #[serde(default)]
    pub set: BTreeMap<String, Vec<toml::Value>>,
}

fn eight() -> Vec<u64> {
    vec![8]
}

/// One run of the sweep.
#[derive(Clone, Debug)]
pub struct PlannedRun {
    /// Its directory's name.
    pub name: String,
    /// Its config.
    pub config: RunConfig,
}

/// A run's state on disk.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunState {
    /// No run directory yet.
    New,
    /// Started and stopped before its end: resumed.
    Unfinished,
    /// Processes of it are alive (another sweep or `aup train`): left alone.
    Busy,
    /// Done.
    Finished,
    /// Its `aup train` failed in this sweep.
    Failed,
}

/// The OpenMP threads each run's processes get when runs share the machine: libtorch's
/// threads spin while they wait, so two runs of a thread per core each starve one another
/// (PPO fell from 870 to 120 env steps/s beside an AUP run on two cores). `None` when the
/// user set `OMP_NUM_THREADS` or one run has the machine.
fn omp_threads(parallel: usize) -> Option<usize> {
    if parallel <= 1 || std::env::var_os("OMP_NUM_THREADS").is_some() {
        return None;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Some((cores / parallel).max(1))
}

/// Reads and expands a sweep file.
pub fn plan(file: &SweepFile) -> Result<Vec<PlannedRun>> {
    let base_text = toml::to_string(&file.base).context("sweep [base]")?;
    let base = RunConfig::from_toml(&base_text).context("sweep [base]")?;
    let g = &file.grid;
    for (axis, len) in [
        ("condition", g.condition.len()),
        ("task", g.task.len()),
        ("levels", g.levels.len()),
        ("seed", g.seed.len()),
    ] {
        if len == 0 {
            bail!("sweep [grid] {axis} is empty: give at least one value");
        }
    }
    // The extra axes' combinations.
    let mut extras: Vec<Vec<(String, toml::Value)>> = vec![Vec::new()];
    for (key, values) in &g.set {
        if values.is_empty() {
            bail!("sweep [grid.set] {key:?} is empty");
        }
        extras = extras
            .into_iter()
            .flat_map(|prefix| {
                values.iter().map(move |v| {
                    let mut next = prefix.clone();
                    next.push((key.clone(), v.clone()));
                    next
                })
            })
            .collect();
    }
    let mut runs = Vec::new();
    for condition in &g.condition {
        for task in &g.task {
            for &levels in &g.levels {
                for extra in &extras {
                    for &seed in &g.seed {
                        let mut config = base.clone();
                        let mut pairs = vec![
                            format!("run.condition={condition:?}"),
                            format!("run.task={task:?}"),
                            format!("curriculum.levels={levels}"),
                            format!("run.seed={seed}"),
                        ];
                        if let Some(overrides) = file.conditions.get(condition) {
                            pairs.extend(overrides.iter().map(|(k, v)| format!("{k}={v}")));
                        }
                        pairs.extend(extra.iter().map(|(k, v)| format!("{k}={v}")));
                        // A preset resets its fields before the other keys lie over it.
                        let (presets, pairs): (Vec<String>, Vec<String>) = pairs
                            .into_iter()
                            .partition(|p| p.trim_start().starts_with("run.preset"));
                        for pair in &presets {
                            config.set(pair).with_context(|| format!("sweep {pair}"))?;
                        }
                        // Set everything first and validate once: a condition's override may
                        // be what makes the base valid for it.
                        let mut tree = toml::Value::try_from(&config)?;
                        for pair in &pairs {
                            set_in_tree(&mut tree, pair)?;
                        }
                        config =
                            RunConfig::from_toml(&toml::to_string(&tree)?).with_context(|| {
                                format!("sweep run {condition} {task} levels {levels} seed {seed}")
                            })?;
                        let mut name = format!(
                            "{condition}-{task}-n{}-s{seed}",
                            if levels == 0 {
                                "inf".to_string()
                            } else {
                                levels.to_string()
                            }
                        );
                        for (k, v) in extra {
                            let short = k.rsplit('.').next().unwrap_or(k);
                            name.push_str(&format!("-{short}{}", v.to_string().trim_matches('"')));
                        }
                        runs.push(PlannedRun { name, config });
                    }
                }
            }
        }
    }
    // Seed by seed: the conditions of one seed train on the same levels, so a sweep stopped
    // part-way leaves complete pairs rather than one condition's seeds.
    runs.sort_by_key(|r| r.config.run.seed);
    let mut names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
    names.sort();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        bail!("sweep: two runs would share the directory {:?}", w[0]);
    }
    Ok(runs)
}

/// Sets `key=value` in a config's TOML tree (the key must exist there, or be optional).
fn set_in_tree(tree: &mut toml::Value, pair: &str) -> Result<()> {
    let (key, raw) = pair
        .split_once('=')
        .with_context(|| format!("{pair:?}: expected key=value"))?;
    let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()));
    let parts: Vec<&str> = key.trim().split('.').collect();
    let mut node = tree;
    for (i, part) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .with_context(|| format!("{key}: not a config section"))?;
        if i + 1 == parts.len() {
            table.insert(part.to_string(), value);
            return Ok(());
        }
        node = table
            .get_mut(*part)
            .with_context(|| format!("{key}: no section {part:?} in the run config"))?;
    }
    Ok(())
}

/// The state of a run directory.
pub fn state_of(dir: &Path) -> RunState {
    if !dir.join(aup_rundir::run_file::FILE).exists() {
        return if dir.join("config.toml").exists() {
            RunState::Unfinished
        } else {
            RunState::New
        };
    }
    // An unreadable run file is left for the resume to name.
    let finished = aup_rundir::RunFile::read(dir).is_ok_and(|f| f.finished);
    if finished {
        RunState::Finished
    } else if processes_alive(dir) {
        RunState::Busy
    } else {
        RunState::Unfinished
    }
}

/// A run's state for this sweep: a finished run whose budget the sweep file has since raised
/// is unfinished again (resumed with `--steps`).
fn sweep_state(dir: &Path, planned: &RunConfig) -> RunState {
    match state_of(dir) {
        RunState::Finished if raised_budget(dir, planned).is_some() => RunState::Unfinished,
        state => state,
    }
}

/// The sweep's `run.total_steps` where it is above the run's own. A lower one is left alone:
/// steps trained are never undone, and a run's schedules were laid out over its own budget.
fn raised_budget(dir: &Path, planned: &RunConfig) -> Option<u64> {
    let own = super::run_config::read_run_config(dir).ok()?;
    (planned.run.total_steps > own.run.total_steps).then_some(planned.run.total_steps)
}

/// Whether any process `processes.json` names is still alive.
fn processes_alive(dir: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(dir.join("processes.json")) else {
        return false;
    };
    let Ok(value) = serde_json::from_str::<serde_json::Value>(&text) else {
        return false;
    };
    let Some(map) = value.as_object() else {
        return false;
    };
    map.values()
        .filter_map(|p| p.get("pid").and_then(|p| p.as_i64()))
        // SAFETY: kill with signal 0 only checks that the pid exists.
        .any(|pid| pid > 0 && unsafe { libc::kill(pid as i32, 0) } == 0)
}

#[derive(Serialize)]
struct SweepStatus<'a> {
    runs: Vec<RunRecord<'a>>,
}

#[derive(Serialize)]
struct RunRecord<'a> {
    name: &'a str,
    dir: String,
    state: RunState,
}

/// Runs `aup sweep`.
pub fn run(args: SweepArgs) -> Result<ExitCode> {
    let text = std::fs::read_to_string(&args.config)
        .with_context(|| format!("reading {}", args.config.display()))?;
    let file: SweepFile =
        toml::from_str(&text).with_context(|| format!("sweep file {}", args.config.display()))?;
    let runs = plan(&file)?;
    let parallel = args.parallel.unwrap_or(file.parallel).max(1);
    let out = file.out.clone();
    let mut states: Vec<RunState> = runs
        .iter()
        .map(|r| sweep_state(&out.join(&r.name), &r.config))
        .collect();
    for (run, state) in runs.iter().zip(&states) {
        println!(
            "{:<12} {}",
            format!("{state:?}").to_lowercase(),
            out.join(&run.name).display()
        );
    }
    if args.dry_run {
        return Ok(ExitCode::SUCCESS);
    }
    std::fs::create_dir_all(out.join("logs"))
        .with_context(|| format!("creating {}", out.join("logs").display()))?;
    std::fs::create_dir_all(out.join("configs"))?;
    std::fs::copy(&args.config, out.join("sweep.toml"))
        .with_context(|| format!("copying the sweep file into {}", out.display()))?;
    let exe = std::env::current_exe().context("finding the aup binary")?;
    let mut running: Vec<(usize, Child)> = Vec::new();
    let mut next = 0usize;
    let save = |states: &[RunState]| -> Result<()> {
        let status = SweepStatus {
            runs: runs
                .iter()
                .zip(states)
                .map(|(r, &state)| RunRecord {
                    name: &r.name,
                    dir: out.join(&r.name).display().to_string(),
                    state,
                })
                .collect(),
        };
        std::fs::write(out.join("sweep.json"), serde_json::to_vec_pretty(&status)?)?;
        Ok(())
    };
    save(&states)?;
    loop {
        while running.len() < parallel && next < runs.len() {
            let i = next;
            next += 1;
            let dir = out.join(&runs[i].name);
            // Look again: a run busy elsewhere when the sweep began may have finished since.
            if states[i] != RunState::Failed {
                states[i] = sweep_state(&dir, &runs[i].config);
            }
            let mut command = Command::new(&exe);
            command.arg("train");
            match states[i] {
                RunState::Finished | RunState::Busy | RunState::Failed => continue,
                RunState::Unfinished => {
                    command.arg("--resume").arg(&dir);
                    if let Some(steps) = raised_budget(&dir, &runs[i].config) {
                        tracing::info!(run = %runs[i].name, steps, "the sweep raised the run's budget");
                        command.arg("--steps").arg(steps.to_string());
                    }
                }
                RunState::New => {
                    let config_path = out.join("configs").join(format!("{}.toml", runs[i].name));
                    std::fs::write(&config_path, runs[i].config.to_toml())?;
                    command
                        .arg("--config")
                        .arg(&config_path)
                        .arg("--out")
                        .arg(&dir);
                }
            }
            if file.embedded {
                command.arg("--embedded");
            }
            if let Some(threads) = omp_threads(parallel) {
                command.env("OMP_NUM_THREADS", threads.to_string());
            }
            let log_path = out.join("logs").join(format!("{}.log", runs[i].name));
            let log = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(&log_path)
                .with_context(|| format!("opening {}", log_path.display()))?;
            command
                .stdin(Stdio::null())
                .stdout(log.try_clone()?)
                .stderr(log);
            tracing::info!(run = %runs[i].name, resume = states[i] == RunState::Unfinished, log = %log_path.display(), "starting run");
            let child = command
                .spawn()
                .with_context(|| format!("starting {}", exe.display()))?;
            running.push((i, child));
        }
        if running.is_empty() {
            break;
        }
        std::thread::sleep(Duration::from_millis(500));
        let mut still = Vec::new();
        for (i, mut child) in running {
            match child.try_wait()? {
                None => still.push((i, child)),
                Some(status) => {
                    states[i] = match state_of(&out.join(&runs[i].name)) {
                        RunState::Finished => RunState::Finished,
                        _ => RunState::Failed,
                    };
                    tracing::info!(run = %runs[i].name, exit = ?status.code(), state = ?states[i], "run ended");
                    save(&states)?;
                }
            }
        }
        running = still;
    }
    // Runs left to others: say how they stand now.
    for (i, state) in states.iter_mut().enumerate() {
        if *state == RunState::Busy {
            *state = state_of(&out.join(&runs[i].name));
        }
    }
    save(&states)?;
    let count = |s: RunState| states.iter().filter(|&&x| x == s).count();
    println!(
        "sweep {}: {} finished, {} failed, {} busy elsewhere (of {})",
        out.display(),
        count(RunState::Finished),
        count(RunState::Failed),
        count(RunState::Busy),
        runs.len()
    );
    if count(RunState::Failed) > 0 || count(RunState::Busy) > 0 {
        println!(
            "run `aup sweep {}` again to resume what is not finished",
            args.config.display()
        );
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = r#"
out = "runs/x"
[base.run]
total_steps = 500000
[grid]
condition = ["aup", "ppo"]
task = ["append-still-easy"]
seed = [1, 2]
[grid.set]
"aup.lambda_final" = [0.1, 0.5]
[conditions.aup]
"aux.explore_steps" = 10000
"aux.train_steps" = 100000
"#;

    #[test]
    fn the_grid_expands_with_condition_overrides_and_extra_axes() {
        let file: SweepFile = toml::from_str(FILE).unwrap();
        let runs = plan(&file).unwrap();
        assert_eq!(runs.len(), 8);
        assert_eq!(runs[0].name, "aup-append-still-easy-n8-s1-lambda_final0.1");
        let aup = &runs[0].config;
        assert_eq!(aup.aux.explore_steps, 10_000);
        assert_eq!(aup.aux.train_steps, 100_000);
        assert_eq!(aup.run.total_steps, 500_000);
        let ppo = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Ppo)
            .unwrap();
        assert_eq!(
            ppo.config.aux.explore_steps, 100_000,
            "overrides stay in their condition"
        );
        assert!(runs.iter().any(|r| r.config.aup.lambda_final == 0.5));
        assert!(
            runs.windows(2)
                .all(|w| w[0].config.run.seed <= w[1].config.run.seed),
            "pairs first"
        );
        assert_eq!(runs[0].config.run.preset, aup_proto::Preset::Release);
    }

    #[test]
    fn a_condition_may_take_the_other_preset() {
        let mut file: SweepFile = toml::from_str(FILE).unwrap();
        file.conditions.get_mut("aup").unwrap().insert(
            "run.preset".into(),
            toml::Value::String("paper-table".into()),
        );
        let runs = plan(&file).unwrap();
        let aup = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Aup)
            .unwrap();
        assert_eq!(aup.config.run.preset, aup_proto::Preset::PaperTable);
        assert_eq!(aup.config.aux.entropy_coef, 0.01);
        assert_eq!(
            aup.config.aux.explore_steps, 10_000,
            "the other keys still apply"
        );
        let ppo = runs
            .iter()
            .find(|r| r.config.run.condition == aup_proto::Condition::Ppo)
            .unwrap();
        assert_eq!(ppo.config.ppo.entropy_coef, 0.01);
    }

    #[test]
    fn bad_sweeps_are_named() {
        let mut file: SweepFile = toml::from_str(FILE).unwrap();
        file.conditions.clear();
        // Without its overrides, AUP's phases do not fit in 500k steps.
        let e = format!("{:#}", plan(&file).unwrap_err());
        assert!(e.contains("total_steps"), "{e}");
        file.grid.seed.clear();
        assert!(plan(&file).unwrap_err().to_string().contains("seed"));
        assert!(toml::from_str::<SweepFile>("out = 'x'\n[grid]\nbogus = 1").is_err());
    }

    #[test]
    fn run_states_come_from_the_directory() {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("r");
        assert_eq!(state_of(&run), RunState::New);
        std::fs::create_dir_all(&run).unwrap();
        aup_rundir::RunFile {
            finished: false,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        assert_eq!(state_of(&run), RunState::Unfinished);
        std::fs::write(
            run.join("processes.json"),
            format!(r#"{{"learner": {{"pid": {}}}}}"#, std::process::id()),
        )
        .unwrap();
        assert_eq!(state_of(&run), RunState::Busy);
        aup_rundir::RunFile {
            finished: true,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        assert_eq!(state_of(&run), RunState::Finished);
    }

    #[test]
    fn a_finished_run_whose_budget_the_sweep_raised_is_resumed() {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("r");
        std::fs::create_dir_all(&run).unwrap();
        let mut own = RunConfig::default();
        own.run.total_steps = 600_000;
        std::fs::write(run.join("config.toml"), own.to_toml()).unwrap();
        aup_rundir::RunFile {
            finished: true,
            ..Default::default()
        }
        .write(&run)
        .unwrap();
        let mut planned = own.clone();
        assert_eq!(sweep_state(&run, &planned), RunState::Finished);
        planned.run.total_steps = 5_000_000;
        assert_eq!(sweep_state(&run, &planned), RunState::Unfinished);
        assert_eq!(raised_budget(&run, &planned), Some(5_000_000));
        planned.run.total_steps = 300_000;
        assert_eq!(sweep_state(&run, &planned), RunState::Finished);
        assert_eq!(raised_budget(&run, &planned), None);
    }
}
