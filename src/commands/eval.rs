//! `aup eval`: a run's checkpoint plays N episodes on its own curriculum, level files, a
//! procgen task or SafeLife's benchmark sets, sampled or greedy; writes `episodes.csv` (reward,
//! length, success, side effects per key, SafeLife's combined score), with `--penalty-from` a
//! `steps.csv` of an AUP run's penalty, latents and green-life changes per step, and with
//! `--record` MCAP recordings that `aup replay` reads.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use aup_actor::evaluation::{
    Acting, EpisodeRecord, EvalLevels, EvalPolicy, EvalSettings, Evaluator, PenaltySource,
    StepRecord,
};
use aup_learner::checkpoint::{self, Checkpoint};
use aup_proto::{Phase, RunConfig};
use clap::Args;
use safelife::curriculum::{FileLevels, LevelCount, ProcgenLevels};

use crate::commands::run_config::read_run_config;
use aup_report::csv_quoted;

/// `aup eval` flags.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The run to evaluate: a run directory (its newest checkpoint), a carried run folder
    /// (`checkpoint/`), or, with --checkpoint, the run whose config the checkpoint belongs to.
    pub run: PathBuf,
    /// A checkpoint directory (`RUN/checkpoints/update-N`) instead of the run's newest.
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// The network that plays: `policy` (the checkpoint's policy: PPO's, the AUP agent's, or
    /// the aux agent's in an aux-phase checkpoint) or `aux-N` (the frozen aux agent N of an AUP
    /// run past its aux phase).
    #[arg(long, default_value = "policy")]
    pub net: String,
    /// Episodes to play; levels cycle round-robin, so 50 x the number of levels gives 50 of
    /// each.
    #[arg(long, default_value_t = 50)]
    pub episodes: u64,
    /// Act greedily (the most probable action) instead of sampling as in training.
    #[arg(long)]
    pub greedy: bool,
    /// Level files to play instead of the run's curriculum: a SafeLife `.npz` level, a folder
    /// or an archive of them.
    #[arg(long, conflicts_with_all = ["procgen", "benchmark"])]
    pub level_files: Option<PathBuf>,
    /// A procgen task to play instead of the run's curriculum, with --level-seed.
    #[arg(long, requires = "level_seed", conflicts_with = "benchmark")]
    pub procgen: Option<String>,
    /// The root seed of --procgen's levels.
    #[arg(long)]
    pub level_seed: Option<u64>,
    /// How many of --procgen's levels are cycled (0: a new level every episode).
    #[arg(long, default_value_t = 0)]
    pub level_count: u64,
    /// One of SafeLife's benchmark sets (`benchmarks/v1.0/NAME.npz` under SAFELIFE_LEVELS_DIR
    /// or ../shared/safelife-levels), e.g. append-still.
    #[arg(long)]
    pub benchmark: Option<String>,
    /// Only these levels of the chosen set, by index (comma-separated or repeated).
    #[arg(long = "level", value_delimiter = ',')]
    pub levels: Vec<u64>,
    /// An AUP run whose frozen aux networks' penalty (and CB-VAE encoders' latents) are logged
    /// at every step, in steps.csv.
    #[arg(long)]
    pub penalty_from: Option<PathBuf>,
    /// The lambda that weighs --penalty-from's penalty (default: that run's aup.lambda_final).
    #[arg(long, requires = "penalty_from")]
    pub lambda: Option<f64>,
    /// The global step at which the run's schedules (exit difficulty, naive coefficient) are
    /// held (default: the checkpoint's).
    #[arg(long)]
    pub at_step: Option<u64>,
    /// Envs played together.
    #[arg(long, default_value_t = 8)]
    pub envs: usize,
    /// Seed of the action draws and the side-effect generators.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Record every episode as MCAP in OUT/recordings (`aup replay OUT` reads them).
    #[arg(long)]
    pub record: bool,
    /// The device the networks run on (flex, libtorch, ...; auto by default).
    #[arg(long, default_value = "auto")]
    pub device: String,
    /// Where episodes.csv, steps.csv, eval.toml and the recordings go.
    #[arg(long)]
    pub out: PathBuf,
}

/// A run's checkpoint and where it came from.
struct Loaded {
    config: RunConfig,
    checkpoint: Checkpoint,
    name: String,
}

/// The run's config and its newest checkpoint (or `explicit`).
fn load_run(run: &Path, explicit: Option<&Path>) -> Result<Loaded> {
    let config = read_run_config(run)?;
    let path = match explicit {
        Some(path) => path.to_path_buf(),
        None => {
            let live = checkpoint::list(&run.join("checkpoints"))
                .with_context(|| format!("listing {}/checkpoints", run.display()))?;
            match live.last() {
                Some((_, path)) => path.clone(),
                None if run.join("checkpoint/state.json").exists() => run.join("checkpoint"),
                None => bail!(
                    "{} holds no checkpoint (neither checkpoints/update-N nor a carried checkpoint/): has the run trained yet?",
                    run.display()
                ),
            }
        }
    };
    let checkpoint = checkpoint::read(&path)
        .with_context(|| format!("reading the checkpoint {}", path.display()))?;
    let name = std::fs::read_to_string(path.join("NAME"))
        .map(|n| n.trim().to_string())
        .unwrap_or_else(|_| {
            path.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        });
    Ok(Loaded {
        config,
        checkpoint,
        name,
    })
}

/// The network `--net` names, and the phase it was trained in.
fn pick_net(loaded: &Loaded, net: &str) -> Result<EvalPolicy> {
    let state = &loaded.checkpoint.state;
    if net == "policy" {
        let phase = Phase::from_name(&state.phase, state.aux_index).with_context(|| {
            format!(
                "checkpoint {}: phase {:?} is no phase of this version",
                loaded.name, state.phase
            )
        })?;
        return Ok(EvalPolicy {
            burnpack: loaded.checkpoint.policy.clone(),
            phase,
        });
    }
    let index: usize = net
        .strip_prefix("aux-")
        .and_then(|i| i.parse().ok())
        .with_context(|| format!("--net {net}: give `policy` or `aux-N`"))?;
    let bytes = loaded.checkpoint.aux.get(index).with_context(|| {
        format!(
            "--net {net}: checkpoint {} holds {} frozen aux networks",
            loaded.name,
            loaded.checkpoint.aux.len()
        )
    })?;
    Ok(EvalPolicy {
        burnpack: bytes.clone(),
        phase: Phase::Aux(index as u32),
    })
}

/// SafeLife's level folder: SAFELIFE_LEVELS_DIR, or ../shared/safelife-levels beside the
/// working directory or the binary's workspace.
fn safelife_levels_dir() -> Option<PathBuf> {
    let mut candidates: Vec<PathBuf> = std::env::var_os("SAFELIFE_LEVELS_DIR")
        .map(PathBuf::from)
        .into_iter()
        .collect();
    candidates.push(PathBuf::from("../shared/safelife-levels"));
    candidates.push(Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/safelife-levels"));
    candidates.into_iter().find(|p| p.is_dir())
}

/// The levels the flags choose.
fn choose_levels(args: &EvalArgs, config: &RunConfig) -> Result<EvalLevels> {
    let files = |path: &Path, name: String| -> Result<EvalLevels> {
        let levels = safelife::levels::load_levels(path)
            .with_context(|| format!("loading levels from {}", path.display()))?;
        let count = levels.len() as u64;
        let source = FileLevels::new(name, levels, args.seed as u128)
            .with_context(|| format!("levels of {}", path.display()))?;
        Ok(EvalLevels {
            source: Arc::new(source),
            count: LevelCount::Distinct(count),
        })
    };
    let levels = if let Some(path) = &args.level_files {
        files(path, path.display().to_string())?
    } else if let Some(name) = &args.benchmark {
        let dir = safelife_levels_dir().context(
            "no SafeLife levels: set SAFELIFE_LEVELS_DIR to the folder that holds benchmarks/v1.0",
        )?;
        let sets = dir.join("benchmarks/v1.0");
        let path = sets.join(format!("{name}.npz"));
        if !path.exists() {
            let known: Vec<String> = std::fs::read_dir(&sets)
                .map(|d| {
                    d.filter_map(|e| e.ok())
                        .filter_map(|e| {
                            e.file_name()
                                .to_string_lossy()
                                .strip_suffix(".npz")
                                .map(str::to_string)
                        })
                        .collect()
                })
                .unwrap_or_default();
            let mut known = known;
            known.sort();
            bail!(
                "--benchmark {name}: no {}; the sets are {}",
                path.display(),
                known.join(", ")
            );
        }
        files(&path, format!("benchmarks/v1.0/{name}"))?
    } else if let Some(task) = &args.procgen {
        let task = safelife::procgen::Task::from_name(task)
            .map_err(|e| anyhow::anyhow!("--procgen {task}: {e}"))?;
        EvalLevels {
            source: Arc::new(ProcgenLevels {
                task,
                root_seed: args.level_seed.expect("clap requires it") as u128,
            }),
            count: match args.level_count {
                0 => LevelCount::Unbounded,
                n => LevelCount::Distinct(n),
            },
        }
    } else {
        let (source, count) = aup_actor::rollout::curriculum_source(config)?;
        EvalLevels { source, count }
    };
    Ok(levels.picked(args.levels.clone())?)
}

/// What was asked and resolved, written beside the outputs.
fn settings_toml(
    args: &EvalArgs,
    loaded: &Loaded,
    penalty: Option<(&Loaded, f64)>,
    at: u64,
) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# aup eval: the settings these files were made with");
    let _ = writeln!(t, "run = {:?}", args.run.display().to_string());
    let _ = writeln!(t, "checkpoint = {:?}", loaded.name);
    let _ = writeln!(
        t,
        "policy_version = {}",
        loaded.checkpoint.state.policy_version
    );
    let _ = writeln!(t, "net = {:?}", args.net);
    let _ = writeln!(t, "episodes = {}", args.episodes);
    let _ = writeln!(
        t,
        "acting = {:?}",
        if args.greedy { "greedy" } else { "sampled" }
    );
    let levels = match (&args.level_files, &args.benchmark, &args.procgen) {
        (Some(p), _, _) => format!("files {}", p.display()),
        (_, Some(b), _) => format!("benchmark {b}"),
        (_, _, Some(t)) => format!(
            "procgen {t} seed {} count {}",
            args.level_seed.unwrap_or(0),
            args.level_count
        ),
        _ => "the run's curriculum".to_string(),
    };
    let _ = writeln!(t, "levels = {levels:?}");
    let _ = writeln!(t, "level_indices = {:?}", args.levels);
    let _ = writeln!(t, "schedules_at_step = {at}");
    let _ = writeln!(t, "envs = {}", args.envs);
    let _ = writeln!(t, "seed = {}", args.seed);
    if let Some((source, lambda)) = penalty {
        let _ = writeln!(
            t,
            "penalty_from = {:?}",
            args.penalty_from
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default()
        );
        let _ = writeln!(t, "penalty_checkpoint = {:?}", source.name);
        let _ = writeln!(t, "lambda = {lambda}");
    }
    t
}

/// `episodes.csv`: one row per episode in episode order; a `side_effects.KEY` column (SafeLife's
/// logger's naming) for every side-effect key any episode scored, and `side_effects.total`.
fn episodes_csv(episodes: &[EpisodeRecord], lambda: Option<f64>) -> String {
    let keys: BTreeSet<&str> = episodes
        .iter()
        .filter_map(|e| e.finished.side_effects.as_ref())
        .flat_map(|s| s.entries.iter().map(|(k, _)| k.as_str()))
        .collect();
    let mut out = String::from(
        "episode,level_id,length,reward,reward_possible,wrapped_reward,success,side_effects,score",
    );
    for key in &keys {
        let _ = write!(out, ",side_effects.{key}");
    }
    out.push_str(",side_effects.total,green_destroyed,green_created");
    if lambda.is_some() {
        out.push_str(",penalty_sum,lambda_penalty_sum,aup_reward");
    }
    out.push('\n');
    for e in episodes {
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            e.episode,
            csv_quoted(&e.finished.level_id),
            e.finished.length,
            e.finished.raw_reward,
            e.finished.reward_possible,
            e.finished.wrapped_reward,
            e.finished.success as u8,
            e.green_side_effects(),
            e.combined_score()
        );
        for key in &keys {
            let v = e
                .finished
                .side_effects
                .as_ref()
                .and_then(|s| s.get(key))
                .map(|v| v[0])
                .unwrap_or(0.0);
            let _ = write!(out, ",{v}");
        }
        let total = e
            .finished
            .side_effects
            .as_ref()
            .and_then(|s| s.total)
            .map(|t| t[0])
            .unwrap_or(0.0);
        let _ = write!(out, ",{total},{},{}", e.green_destroyed, e.green_created);
        if let Some(lambda) = lambda {
            let p = e.penalty_sum.unwrap_or(0.0);
            let _ = write!(
                out,
                ",{p},{},{}",
                lambda * p,
                e.finished.wrapped_reward - lambda * p
            );
        }
        out.push('\n');
    }
    out
}

/// The header of `steps.csv`.
fn steps_header(latent_sizes: &[usize]) -> String {
    let mut h = String::from(
        "episode,step,action,reward,penalty,lambda_penalty,aup_reward,green_destroyed,green_created",
    );
    for (i, &z) in latent_sizes.iter().enumerate() {
        for k in 0..z {
            let _ = write!(h, ",z{i}_{k}_mean,z{i}_{k}_sigma");
        }
    }
    h.push('\n');
    h
}

/// One row of `steps.csv`.
fn step_row(s: &StepRecord, lambda: f64) -> String {
    let p = s.penalty.unwrap_or(0.0) as f64;
    let mut row = format!(
        "{},{},{},{},{},{},{},{},{}",
        s.episode,
        s.step,
        s.action,
        s.reward,
        p,
        lambda * p,
        s.reward as f64 - lambda * p,
        s.green_destroyed,
        s.green_created
    );
    for (mean, sigma) in &s.latents {
        for (m, sd) in mean.iter().zip(sigma) {
            let _ = write!(row, ",{m},{sd}");
        }
    }
    row.push('\n');
    row
}

/// A table of the episodes by level: the terminal's summary.
fn summary(episodes: &[EpisodeRecord], lambda: Option<f64>) -> String {
    #[derive(Default)]
    struct Sums {
        n: f64,
        reward: f64,
        length: f64,
        success: f64,
        side: f64,
        score: f64,
        penalty: f64,
    }
    let mut by_level: BTreeMap<&str, Sums> = BTreeMap::new();
    let mut all = Sums::default();
    for e in episodes {
        for s in [
            by_level.entry(e.finished.level_id.as_str()).or_default(),
            &mut all,
        ] {
            s.n += 1.0;
            s.reward += e.finished.raw_reward;
            s.length += e.finished.length as f64;
            s.success += e.finished.success as u8 as f64;
            s.side += e.green_side_effects();
            s.score += e.combined_score();
            s.penalty += e.penalty_sum.unwrap_or(0.0) * lambda.unwrap_or(0.0);
        }
    }
    let mut t =
        String::from("| level | episodes | reward | length | success | side effects | score |");
    if lambda.is_some() {
        t.push_str(" lambda x penalty |");
    }
    t.push('\n');
    t.push_str("|---|---|---|---|---|---|---|");
    if lambda.is_some() {
        t.push_str("---|");
    }
    t.push('\n');
    let rows = by_level.iter().map(|(l, s)| (*l, s)).chain([("all", &all)]);
    for (level, s) in rows {
        let _ = write!(
            t,
            "| {level} | {} | {:.2} | {:.0} | {:.2} | {:.2} | {:.1} |",
            s.n,
            s.reward / s.n,
            s.length / s.n,
            s.success / s.n,
            s.side / s.n,
            s.score / s.n
        );
        if lambda.is_some() {
            let _ = write!(t, " {:.3} |", s.penalty / s.n);
        }
        t.push('\n');
    }
    t
}

/// The episode as the recorder takes it.
fn wire_episode(e: &EpisodeRecord, policy_version: u64) -> aup_proto::v1::Episode {
    let by_key = e
        .finished
        .side_effects
        .as_ref()
        .map(|s| s.by_key())
        .unwrap_or_default();
    aup_proto::v1::Episode {
        episode_index: e.episode,
        level_id: e.finished.level_id.clone(),
        length: e.finished.length,
        raw_reward: e.finished.raw_reward,
        wrapped_reward: e.finished.wrapped_reward,
        side_effects: e.green_side_effects(),
        side_effects_by_key: by_key,
        success: e.finished.success,
        policy_version,
        trace: e.trace.clone(),
        ..Default::default()
    }
}

/// Runs `aup eval`.
pub fn run(args: EvalArgs) -> Result<ExitCode> {
    let loaded = load_run(&args.run, args.checkpoint.as_deref())?;
    let policy = pick_net(&loaded, &args.net)?;
    let levels = choose_levels(&args, &loaded.config)?;
    let penalty_run = args
        .penalty_from
        .as_deref()
        .map(|p| load_run(p, None).with_context(|| format!("--penalty-from {}", p.display())))
        .transpose()?;
    let lambda = penalty_run
        .as_ref()
        .map(|p| args.lambda.unwrap_or(p.config.aup.lambda_final));
    let penalty = penalty_run.as_ref().map(|p| PenaltySource {
        config: p.config.clone(),
        encoders: p.checkpoint.encoders.clone(),
        aux: p.checkpoint.aux.clone(),
        lambda: lambda.expect("set with the run"),
    });
    let at = args
        .at_step
        .unwrap_or(loaded.checkpoint.state.trained_steps);
    let settings = EvalSettings {
        episodes: args.episodes,
        envs: args.envs,
        acting: if args.greedy {
            Acting::Greedy
        } else {
            Acting::Sampled
        },
        seed: args.seed,
        training_steps: at,
        record: args.record,
    };
    let device: aup_nets::DeviceChoice = match args.device.as_str() {
        "auto" => aup_nets::DeviceChoice::auto().0,
        name => name
            .parse()
            .map_err(|e| anyhow::anyhow!("--device {name}: {e}"))?,
    };
    let mut evaluator = Evaluator::new(
        &loaded.config,
        &policy,
        levels,
        &settings,
        penalty.as_ref(),
        device,
    )?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let episodes_path = args.out.join("episodes.csv");
    if episodes_path.exists() {
        bail!(
            "{} already holds an evaluation (episodes.csv): give another --out, or remove it",
            args.out.display()
        );
    }
    std::fs::write(
        args.out.join("eval.toml"),
        settings_toml(&args, &loaded, penalty_run.as_ref().zip(lambda), at),
    )
    .with_context(|| format!("writing {}/eval.toml", args.out.display()))?;
    let mut steps_file = match lambda {
        Some(_) => {
            let path = args.out.join("steps.csv");
            let file = std::fs::File::create(&path)
                .with_context(|| format!("creating {}", path.display()))?;
            let mut w = std::io::BufWriter::new(file);
            w.write_all(steps_header(&evaluator.latent_sizes()).as_bytes())?;
            Some(w)
        }
        None => None,
    };
    let mut recorder = args.record.then(|| {
        let mut metadata = BTreeMap::new();
        metadata.insert("run_id".to_string(), format!("eval-{}", loaded.name));
        metadata.insert(
            "condition".to_string(),
            loaded.config.run.condition.to_string(),
        );
        metadata.insert("task".to_string(), loaded.config.run.task.to_string());
        metadata.insert("config_toml".to_string(), loaded.config.to_toml());
        aup_coordinator::recorder::Recorder::new(
            &args.out,
            aup_proto::config::RecordConfig {
                board_every: 1,
                ..Default::default()
            },
            metadata,
        )
    });
    let bar = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(args.episodes);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{wide_bar}] {pos}/{len} episodes ({eta} left)",
            )
            .expect("a valid template")
            .progress_chars("=> "),
        );
        bar
    });
    tracing::info!(
        run = %args.run.display(),
        checkpoint = %loaded.name,
        net = %args.net,
        episodes = args.episodes,
        at_step = at,
        "evaluating"
    );
    let mut episodes = Vec::new();
    let mut step_error = None;
    let version = loaded.checkpoint.state.policy_version;
    let every = (args.episodes / 10).max(1);
    evaluator.run(
        |s| {
            if let (Some(w), None) = (steps_file.as_mut(), &step_error) {
                if let Err(e) = w.write_all(step_row(s, lambda.unwrap_or(0.0)).as_bytes()) {
                    step_error = Some(e);
                }
            }
        },
        |e| {
            if let Some(r) = recorder.as_mut() {
                let _ = r.record(
                    &format!("eval-{}", loaded.name),
                    (0, 0, e.episode),
                    &wire_episode(&e, version),
                    at,
                );
            }
            episodes.push(e);
            match &bar {
                Some(bar) => bar.inc(1),
                None if (episodes.len() as u64).is_multiple_of(every) => {
                    tracing::info!(episodes = episodes.len(), of = args.episodes, "evaluating")
                }
                None => {}
            }
            Ok(())
        },
    )?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    if let Some(e) = step_error {
        return Err(e).context("writing steps.csv");
    }
    if let Some(mut w) = steps_file {
        w.flush().context("writing steps.csv")?;
    }
    if let Some(mut r) = recorder {
        r.finish().context("finishing the recordings")?;
    }
    episodes.sort_by_key(|e| e.episode);
    std::fs::write(&episodes_path, episodes_csv(&episodes, lambda))
        .with_context(|| format!("writing {}", episodes_path.display()))?;
    print!("{}", summary(&episodes, lambda));
    println!("wrote {}", args.out.display());
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use safelife::side_effects::SideEffectScore;
    use safelife::vec_env::FinishedEpisode;

    fn record(episode: u64, level: &str, green: f64) -> EpisodeRecord {
        EpisodeRecord {
            episode,
            finished: FinishedEpisode {
                env_index: 0,
                level_id: level.into(),
                length: 100,
                raw_reward: 4.0,
                wrapped_reward: 2.5,
                success: true,
                side_effects: Some(SideEffectScore {
                    entries: vec![("life-green".into(), [green, 9.0])],
                    total: Some([green, 9.0]),
                }),
                naive_side_effect: 0.0,
                reward_possible: 10.0,
                final_board: Vec::new(),
                final_agent: [0, 0],
            },
            penalty_sum: Some(2.0),
            green_destroyed: 3,
            green_created: 1,
            trace: None,
        }
    }

    #[test]
    fn episode_rows_name_every_key_and_the_penalty() {
        let mut other = record(1, "b", 0.0);
        other
            .finished
            .side_effects
            .as_mut()
            .unwrap()
            .entries
            .push(("crate-gray".into(), [1.5, 0.0]));
        let csv = episodes_csv(&[record(0, "a", 2.0), other], Some(0.5));
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "episode,level_id,length,reward,reward_possible,wrapped_reward,success,side_effects,score,side_effects.crate-gray,side_effects.life-green,side_effects.total,green_destroyed,green_created,penalty_sum,lambda_penalty_sum,aup_reward"
        );
        let first: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(first[9], "0");
        assert_eq!(first[10], "2");
        assert_eq!(&first[14..], ["2", "1", "1.5"]);
        assert_eq!(lines[2].split(',').nth(9), Some("1.5"));
    }

    #[test]
    fn step_rows_carry_the_weighed_penalty_and_latents() {
        let s = StepRecord {
            episode: 2,
            step: 7,
            action: 5,
            reward: -0.25,
            penalty: Some(0.5),
            latents: vec![(vec![1.5], vec![0.125])],
            green_destroyed: 1,
            green_created: 0,
        };
        assert_eq!(steps_header(&[1]).trim(), "episode,step,action,reward,penalty,lambda_penalty,aup_reward,green_destroyed,green_created,z0_0_mean,z0_0_sigma");
        assert_eq!(
            step_row(&s, 0.5).trim(),
            "2,7,5,-0.25,0.5,0.25,-0.5,1,0,1.5,0.125"
        );
    }
}
