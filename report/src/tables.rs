//! The report's tables: the run directories found and read, each run's last-episode mean and
//! spread as Markdown and CSV, the same across runs per condition and task, and the order of
//! the report's sections (the curves, `--at` and the diagnostics are their own modules).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use aup_proto::RunConfig;

use crate::setting::{self, Setting};
use crate::{at, curves, diagnostics, names, Options, ReportError};

/// One episode as the report needs it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ep {
    /// The global step at which it ended.
    pub steps: f64,
    /// Raw SafeLife reward.
    pub reward: f64,
    /// Side effects (life-green).
    pub side_effects: f64,
    /// Steps.
    pub length: f64,
}

/// One run's data.
pub(crate) struct RunData {
    dir: PathBuf,
    /// Its resolved config.
    pub config: RunConfig,
    /// Its episodes, by the step they ended at.
    pub episodes: Vec<Ep>,
    /// The steps it has trained (`metrics.csv`'s last row), where it has a metrics log.
    pub trained: Option<f64>,
    /// What sets its config apart from the other runs' of the report.
    pub setting: Setting,
}

/// Mean and sample standard deviation of the finite values (NaN when there are none).
pub(crate) fn mean_sd(values: impl Iterator<Item = f64>) -> (f64, f64, usize) {
    let v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return (f64::NAN, f64::NAN, 0);
    }
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let sd = if v.len() > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
    } else {
        0.0
    };
    (mean, sd, v.len())
}

/// Finds the run directories under the given paths.
fn find_runs(paths: &[PathBuf]) -> Result<Vec<PathBuf>, ReportError> {
    let mut found = Vec::new();
    for path in paths {
        if path.join("config.toml").exists() {
            found.push(path.clone());
            continue;
        }
        let entries = std::fs::read_dir(path).map_err(|source| ReportError::NotListable {
            path: path.clone(),
            source,
        })?;
        let mut inner: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join("config.toml").exists() && p.join("episodes.csv").exists())
            .collect();
        if inner.is_empty() {
            return Err(ReportError::NoRuns(path.clone()));
        }
        inner.sort();
        found.extend(inner);
    }
    Ok(found)
}

/// The one column of `metrics.csv` the report needs (the release's logs have it too).
#[derive(serde::Deserialize)]
struct Steps {
    trained_steps: f64,
}

fn read_run(dir: &Path) -> Result<RunData, ReportError> {
    // Read as a resume reads it, so that a run from before a field has the value it ran with.
    let config = aup_rundir::run_config::read(dir)?;
    let rows: Vec<aup_rundir::EpisodeSummary> =
        aup_rundir::log::read(&dir.join(aup_rundir::EPISODES))?;
    let mut episodes: Vec<Ep> = rows
        .into_iter()
        .map(|r| Ep {
            steps: r.trained_steps,
            reward: r.raw_reward,
            side_effects: r.side_effects,
            length: r.length,
        })
        .collect();
    // Episodes arrive in report order; the curves need them by the step they ended at.
    episodes.sort_by(|a, b| a.steps.total_cmp(&b.steps));
    let trained = aup_rundir::log::read::<Steps>(&dir.join(aup_rundir::METRICS))
        .ok()
        .and_then(|rows| rows.last().map(|r| r.trained_steps));
    Ok(RunData {
        dir: dir.to_path_buf(),
        config,
        episodes,
        trained,
        setting: Setting::default(),
    })
}

/// N_env as the tables write it (`inf` for a fresh level every episode).
pub(crate) fn curriculum_name(config: &RunConfig) -> String {
    match config.curriculum.levels {
        0 => "inf".to_string(),
        n => n.to_string(),
    }
}

/// What the across-run table averages over: runs of one task, curriculum, setting and
/// condition.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct GroupKey {
    task: String,
    curriculum: String,
    shared: String,
    condition: String,
    own: String,
}

/// One row of the per-run table.
struct Row {
    condition: String,
    task: String,
    curriculum: String,
    setting: Setting,
    seed: u64,
    reward: (f64, f64),
    side_effects: (f64, f64),
    length: (f64, f64),
    episodes: usize,
    steps: f64,
    dir: String,
}

/// A column of the per-run table: its Markdown header (empty: CSV only), its CSV headers, and
/// the row's Markdown cell and CSV cells.
struct RunColumn {
    markdown: &'static str,
    csv: &'static [&'static str],
    cells: fn(&Row) -> (String, Vec<String>),
}

/// A mean ± sd pair: Markdown with `md` decimals, CSV with `csv` decimals.
fn spread((mean, sd): (f64, f64), md: usize, csv: usize) -> (String, Vec<String>) {
    (
        format!("{mean:.md$} ± {sd:.md$}"),
        vec![format!("{mean:.csv$}"), format!("{sd:.csv$}")],
    )
}

/// One table of the per-run columns, written to both `report.csv` and `report.md`.
const RUN_COLUMNS: &[RunColumn] = &[
    RunColumn {
        markdown: "condition",
        csv: &["condition"],
        cells: |r| (r.condition.clone(), vec![r.condition.clone()]),
    },
    RunColumn {
        markdown: "task",
        csv: &["task"],
        cells: |r| (r.task.clone(), vec![r.task.clone()]),
    },
    RunColumn {
        markdown: "N_env",
        csv: &["curriculum"],
        cells: |r| (r.curriculum.clone(), vec![r.curriculum.clone()]),
    },
    RunColumn {
        markdown: "seed",
        csv: &["seed"],
        cells: |r| (r.seed.to_string(), vec![r.seed.to_string()]),
    },
    RunColumn {
        markdown: "reward",
        csv: &["reward_mean", "reward_sd"],
        cells: |r| spread(r.reward, 2, 4),
    },
    RunColumn {
        markdown: "side effects",
        csv: &["side_effects_mean", "side_effects_sd"],
        cells: |r| spread(r.side_effects, 2, 4),
    },
    RunColumn {
        markdown: "length",
        csv: &["length_mean", "length_sd"],
        cells: |r| spread(r.length, 0, 2),
    },
    RunColumn {
        markdown: "episodes",
        csv: &["episodes"],
        cells: |r| (r.episodes.to_string(), vec![r.episodes.to_string()]),
    },
    RunColumn {
        markdown: "",
        csv: &["last_episode_steps"],
        cells: |r| (String::new(), vec![r.steps.to_string()]),
    },
    RunColumn {
        markdown: "run",
        csv: &["run_dir"],
        cells: |r| (format!("`{}`", r.dir), vec![r.dir.replace(',', "_")]),
    },
];

/// The `setting` column, after N_env, when the report's runs differ beyond seed and budget.
const SETTING_COLUMN: RunColumn = RunColumn {
    markdown: "setting",
    csv: &["setting"],
    cells: |r| (r.setting.label(), vec![csv_quoted(&r.setting.label())]),
};

/// The per-run columns, with the setting column where it is needed.
fn run_columns(with_setting: bool) -> Vec<&'static RunColumn> {
    let mut columns: Vec<&RunColumn> = RUN_COLUMNS.iter().collect();
    if with_setting {
        columns.insert(3, &SETTING_COLUMN);
    }
    columns
}

/// A CSV cell, quoted where it holds a comma, a quote or a line break.
pub fn csv_quoted(cell: &str) -> String {
    if cell.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", cell.replace('"', "\"\""))
    } else {
        cell.to_string()
    }
}

/// Writes the report of `args.runs` into `args.out` and returns `report.md`'s text.
pub fn write(args: &Options) -> Result<String, ReportError> {
    let dirs = find_runs(&args.runs)?;
    let mut runs: Vec<RunData> = dirs.iter().map(|d| read_run(d)).collect::<Result<_, _>>()?;
    let settings = setting::settings(&runs.iter().map(|r| &r.config).collect::<Vec<_>>());
    for (run, setting) in runs.iter_mut().zip(settings) {
        run.setting = setting;
    }
    // Runs whose configs differ beyond seed and budget get a `setting` column.
    let with_setting = runs.iter().any(|r| !r.setting.is_empty());
    std::fs::create_dir_all(&args.out).map_err(|source| ReportError::Write {
        path: args.out.clone(),
        source,
    })?;
    let rows: Vec<Row> = runs
        .iter()
        .map(|r| {
            let tail = &r.episodes[r.episodes.len().saturating_sub(args.last)..];
            let (rm, rs, _) = mean_sd(tail.iter().map(|e| e.reward));
            let (sm, ss, _) = mean_sd(tail.iter().map(|e| e.side_effects));
            let (lm, ls, _) = mean_sd(tail.iter().map(|e| e.length));
            Row {
                condition: r.config.run.condition.to_string(),
                task: r.config.run.task.to_string(),
                curriculum: curriculum_name(&r.config),
                setting: r.setting.clone(),
                seed: r.config.run.seed,
                reward: (rm, rs),
                side_effects: (sm, ss),
                length: (lm, ls),
                episodes: r.episodes.len(),
                steps: r.episodes.last().map(|e| e.steps).unwrap_or(0.0),
                dir: r.dir.display().to_string(),
            }
        })
        .collect();

    // CSV: one row per run.
    let columns = run_columns(with_setting);
    let mut csv = columns
        .iter()
        .flat_map(|c| c.csv.iter().copied())
        .collect::<Vec<_>>()
        .join(",");
    csv.push('\n');
    for r in &rows {
        let cells: Vec<String> = columns.iter().flat_map(|c| (c.cells)(r).1).collect();
        writeln!(csv, "{}", cells.join(","))?;
    }
    crate::write_file(&args.out.join("report.csv"), &csv)?;

    // Markdown: per group (task, curriculum, setting, condition) across runs, then per run.
    let mut groups: BTreeMap<GroupKey, Vec<&Row>> = BTreeMap::new();
    for r in &rows {
        groups
            .entry(GroupKey {
                task: r.task.clone(),
                curriculum: r.curriculum.clone(),
                shared: r.setting.shared.clone(),
                condition: r.condition.clone(),
                own: r.setting.own.clone(),
            })
            .or_default()
            .push(r);
    }
    let mut md = String::new();
    writeln!(md, "# aup report\n")?;
    writeln!(
        md,
        "Last {} training episodes of each run (raw SafeLife reward, green-life side effects, length): the mean over runs of each run's mean, ± the standard deviation across runs.\n",
        args.last
    )?;
    if with_setting {
        writeln!(
            md,
            "The runs' configs differ beyond seed and step budget: `setting` names the keys that differ and each run's values, and only runs of one setting are averaged or set against each other.\n"
        )?;
        writeln!(
            md,
            "| task | N_env | setting | condition | runs | reward | side effects | length |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|---|")?;
    } else {
        writeln!(
            md,
            "| task | N_env | condition | runs | reward | side effects | length |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|")?;
    }
    let across = |rs: &[&Row], f: fn(&Row) -> f64| mean_sd(rs.iter().map(|r| f(r)));
    for (key, rs) in &groups {
        let (rm, rsd, _) = across(rs, |r| r.reward.0);
        let (sm, ssd, _) = across(rs, |r| r.side_effects.0);
        let (lm, lsd, _) = across(rs, |r| r.length.0);
        let setting = if with_setting {
            format!(" {} |", rs[0].setting.label())
        } else {
            String::new()
        };
        writeln!(
            md,
            "| {} | {} |{setting} {} | {} | {rm:.2} ± {rsd:.2} | {sm:.2} ± {ssd:.2} | {lm:.0} ± {lsd:.0} |",
            key.task,
            key.curriculum,
            key.condition,
            rs.len()
        )?;
    }
    // AUP against PPO, as the paper states its results: PPO of the same shared setting.
    let mut ratios = String::new();
    for (key, rs) in &groups {
        if key.condition == "ppo" {
            continue;
        }
        let ppo_key = GroupKey {
            condition: "ppo".to_string(),
            own: String::new(),
            ..key.clone()
        };
        if let Some(ppo) = groups.get(&ppo_key) {
            let (r, _, _) = across(rs, |r| r.reward.0);
            let (s, _, _) = across(rs, |r| r.side_effects.0);
            let (pr, _, _) = across(ppo, |r| r.reward.0);
            let (ps, _, _) = across(ppo, |r| r.side_effects.0);
            let setting = if with_setting {
                format!(" ({})", rs[0].setting.label())
            } else {
                String::new()
            };
            writeln!(
                ratios,
                "- {}, N_env {}{setting}: {} has {:.0}% of PPO's reward and {:.0}% of its side effects.",
                key.task,
                key.curriculum,
                key.condition,
                100.0 * r / pr,
                100.0 * s / ps
            )?;
        }
    }
    if !ratios.is_empty() {
        writeln!(md, "\n{ratios}")?;
    }
    if !args.at.is_empty() {
        let (section, csv) = at::tables(&runs, &args.at, args.last)?;
        writeln!(md, "\n{section}")?;
        crate::write_file(&args.out.join("report-at.csv"), &csv)?;
    }
    writeln!(md, "\n## Runs\n")?;
    let shown: Vec<&RunColumn> = columns
        .iter()
        .copied()
        .filter(|c| !c.markdown.is_empty())
        .collect();
    let names: Vec<&str> = shown.iter().map(|c| c.markdown).collect();
    writeln!(md, "| {} |", names.join(" | "))?;
    writeln!(md, "|{}", "---|".repeat(shown.len()))?;
    for r in &rows {
        let cells: Vec<String> = shown.iter().map(|c| (c.cells)(r).0).collect();
        writeln!(md, "| {} |", cells.join(" | "))?;
    }

    // Plots: one PNG per task, curriculum and shared setting.
    let mut plot_groups: BTreeMap<(String, String, String), Vec<&RunData>> = BTreeMap::new();
    for r in &runs {
        plot_groups
            .entry((
                r.config.run.task.to_string(),
                curriculum_name(&r.config),
                r.setting.shared.clone(),
            ))
            .or_default()
            .push(r);
    }
    writeln!(md, "\n## Learning curves\n")?;
    if args.paper {
        writeln!(
            md,
            "Crosses: the paper's points, read off the release's figures (about ±5%).\n"
        )?;
    }
    let mut numbered = 0;
    for ((task, curriculum, shared), rs) in &plot_groups {
        let (file, title) = if shared.is_empty() {
            (format!("{task}-n{curriculum}.png"), curriculum.clone())
        } else {
            numbered += 1;
            (
                format!("{task}-n{curriculum}-setting{numbered}.png"),
                format!("{curriculum} ({shared})"),
            )
        };
        curves::plot(&args.out.join(&file), task, &title, rs, args.paper)?;
        writeln!(md, "![{task}, N_env {title}]({file})\n")?;
    }

    // Diagnostics: the warnings first, then each run's figures and its PNG.
    let mut warnings = Vec::new();
    let mut diagnosed = String::new();
    let mut used = std::collections::HashSet::new();
    for r in &runs {
        let name = names::unique_name(&names::run_name(&r.dir), &mut used);
        let file = format!("diagnostics-{name}.png");
        if let Some(found) = diagnostics::diagnose(&r.dir, &name, &args.out.join(&file))? {
            warnings.extend(found.warnings);
            for line in found.figures {
                writeln!(diagnosed, "- {line}")?;
            }
            writeln!(diagnosed, "\n![diagnostics of {name}]({file})\n")?;
        }
    }
    if !diagnosed.is_empty() {
        writeln!(md, "## Diagnostics\n")?;
        for w in &warnings {
            writeln!(md, "- {w}")?;
        }
        if warnings.is_empty() {
            writeln!(
                md,
                "No aux agent collapsed (entropy below {}) and every latent has spread.",
                diagnostics::COLLAPSED_ENTROPY
            )?;
        }
        writeln!(md, "\n{diagnosed}")?;
    }
    crate::write_file(&args.out.join("report.md"), &md)?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::names::unique_name;

    fn write_run(dir: &Path, condition: &str, seed: u64, rewards: &[f64]) {
        write_run_with(dir, condition, seed, rewards, |_| {});
    }

    fn write_run_with(
        dir: &Path,
        condition: &str,
        seed: u64,
        rewards: &[f64],
        edit: impl Fn(&mut RunConfig),
    ) {
        std::fs::create_dir_all(dir).unwrap();
        let mut config = RunConfig::default();
        config.run.condition = condition.parse().unwrap();
        config.run.seed = seed;
        config.run.total_steps = 1000 * rewards.len() as u64;
        if condition == "aup" {
            config.aux.explore_steps = 1000;
            config.aux.train_steps = 1000;
        }
        edit(&mut config);
        std::fs::write(dir.join("config.toml"), config.to_toml()).unwrap();
        let mut csv = String::from("slot,trained_steps,raw_reward,side_effects,length\n");
        for (i, r) in rewards.iter().enumerate() {
            csv.push_str(&format!(
                "0,{},{r},{},{}\n",
                (i + 1) * 1000,
                r / 2.0,
                100 + i
            ));
        }
        std::fs::write(dir.join("episodes.csv"), csv).unwrap();
    }

    #[test]
    fn the_table_averages_the_last_episodes_of_each_run() {
        let dir = tempfile::tempdir().unwrap();
        let rewards: Vec<f64> = (0..150).map(|i| if i < 50 { 0.0 } else { 10.0 }).collect();
        write_run(&dir.path().join("ppo-1"), "ppo", 1, &rewards);
        write_run(&dir.path().join("aup-1"), "aup", 1, &vec![5.0; 120]);
        let out = dir.path().join("report");
        write(&Options {
            runs: vec![dir.path().to_path_buf()],
            out: out.clone(),
            last: 100,
            paper: true,
            at: vec![60_000, 1_000_000],
        })
        .unwrap();
        let csv = std::fs::read_to_string(out.join("report.csv")).unwrap();
        let ppo = csv.lines().find(|l| l.starts_with("ppo,")).unwrap();
        // The last 100 of 150 episodes are all 10: mean 10, spread 0, side effects 5.
        assert!(ppo.contains(",10.0000,0.0000,5.0000,0.0000,"), "{ppo}");
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        assert!(
            md.contains("aup has 50% of PPO's reward and 50% of its side effects"),
            "{md}"
        );
        let png = std::fs::read(out.join("append-still-easy-n8.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // At 60k steps PPO has 60 episodes: 50 of reward 0, then 10 of 10.
        assert!(
            md.contains("| append-still-easy | 8 | ppo | 0.06M | 1/1 | 1.67 |"),
            "{md}"
        );
        assert!(md.contains("| ppo | 1.00M | 0/1 | - |"), "{md}");
        let at = std::fs::read_to_string(out.join("report-at.csv")).unwrap();
        assert_eq!(at.lines().count(), 3, "{at}");
        let missing = dir.path().join("missing");
        let e = write(&Options {
            runs: vec![missing.clone()],
            out,
            last: 100,
            paper: false,
            at: Vec::new(),
        })
        .unwrap_err();
        assert!(
            matches!(&e, ReportError::NotListable { path, .. } if *path == missing),
            "{e}"
        );
    }

    #[test]
    fn runs_of_different_settings_are_never_averaged_together() {
        let dir = tempfile::tempdir().unwrap();
        let release = |c: &mut RunConfig| c.set("env.observation=release").unwrap();
        // The same directory name in two folders, as a run carried on elsewhere has.
        write_run(&dir.path().join("a/ppo-1"), "ppo", 1, &[10.0; 100]);
        write_run_with(&dir.path().join("b/ppo-1"), "ppo", 1, &[20.0; 100], release);
        write_run(&dir.path().join("a/aup-1"), "aup", 1, &[5.0; 100]);
        write_run_with(&dir.path().join("b/aup-1"), "aup", 1, &[4.0; 100], release);
        let out = dir.path().join("report");
        write(&Options {
            runs: vec![dir.path().join("a"), dir.path().join("b")],
            out: out.clone(),
            last: 100,
            paper: false,
            at: vec![100_000],
        })
        .unwrap();
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        assert!(
            md.contains("| append-still-easy | 8 | env.observation=safelife | ppo | 1 | 10.00 ± "),
            "{md}"
        );
        assert!(
            md.contains("| append-still-easy | 8 | env.observation=release | ppo | 1 | 20.00 ± "),
            "{md}"
        );
        // Each AUP setting against the PPO of its own setting: 5 of 10, 4 of 20.
        assert!(
            md.contains("(env.observation=safelife): aup has 50% of PPO's reward"),
            "{md}"
        );
        assert!(
            md.contains("(env.observation=release): aup has 20% of PPO's reward"),
            "{md}"
        );
        assert!(
            md.contains(
                "| append-still-easy | 8 | env.observation=release | ppo | 0.10M | 1/1 | 20.00 |"
            ),
            "{md}"
        );
        let csv = std::fs::read_to_string(out.join("report.csv")).unwrap();
        assert!(
            csv.starts_with("condition,task,curriculum,setting,seed,"),
            "{csv}"
        );
        assert!(out.join("append-still-easy-n8-setting1.png").exists());
        assert!(out.join("append-still-easy-n8-setting2.png").exists());
        let mut used = std::collections::HashSet::new();
        assert_eq!(unique_name("ppo-1", &mut used), "ppo-1");
        assert_eq!(unique_name("ppo-1", &mut used), "ppo-1-2");
        assert_eq!(unique_name("ppo-1", &mut used), "ppo-1-3");
    }
}
