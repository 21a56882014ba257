//! `aup report RUN_DIR...`: for each run the last-100-episode mean and spread of reward, side
//! effects and length, as a Markdown table and a CSV; per condition and task the same across
//! runs; and PNG learning curves like the paper's Figure 3 (smoothed mean over runs with a
//! shaded band, reward and side effects against steps, a dotted line where AUP starts, and
//! with `--paper` the paper's own points); per run with phase columns, a diagnostics PNG and
//! its warnings. Runs whose configs differ beyond seed and budget (another view, other level
//! files) are tabled and drawn apart, under a `setting` column naming the keys.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use aup_proto::RunConfig;
use clap::Args;
use plotters::prelude::*;

use super::paper_points::{self, Metric};
use super::report_setting::{self, Setting};
use super::{report_at, report_diagnostics};

/// Options of `aup report`.
#[derive(Args, Debug, Clone)]
pub struct ReportArgs {
    /// Run directories, or directories holding run directories (a sweep's `out`).
    #[arg(required = true)]
    pub runs: Vec<PathBuf>,
    /// Where `report.md`, `report.csv` and the PNGs go.
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Episodes at the end of each run that the table averages (the paper: 100).
    #[arg(long, default_value_t = 100)]
    pub last: usize,
    /// Draw the paper's curve points (read off the release's figures, about ±5%) on the
    /// learning curves, as crosses in each condition's colour.
    #[arg(long)]
    pub paper: bool,
    /// Global steps at which to table each run too (comma-separated, e.g.
    /// 500000,1000000,2000000,3000000,5000000): the last `--last` episodes before each, beside
    /// the paper's value there; also written to `report-at.csv`.
    #[arg(long, value_delimiter = ',')]
    pub at: Vec<u64>,
}

/// One episode as the report needs it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Ep {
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
pub(super) struct RunData {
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
pub(super) fn mean_sd(values: impl Iterator<Item = f64>) -> (f64, f64, usize) {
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
fn find_runs(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut found = Vec::new();
    for path in paths {
        if path.join("config.toml").exists() {
            found.push(path.clone());
            continue;
        }
        let entries = std::fs::read_dir(path).with_context(|| {
            format!(
                "{}: not a run directory, and cannot be listed",
                path.display()
            )
        })?;
        let mut inner: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join("config.toml").exists() && p.join("episodes.csv").exists())
            .collect();
        if inner.is_empty() {
            bail!(
                "{}: neither a run directory (config.toml, episodes.csv) nor a folder of them",
                path.display()
            );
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

fn read_run(dir: &Path) -> Result<RunData> {
    // Read as a resume reads it, so that a run from before a field has the value it ran with.
    let config = super::run_config::read_run_config(dir)?;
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
pub(super) fn curriculum_name(config: &RunConfig) -> String {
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
pub(super) fn csv_quoted(cell: &str) -> String {
    if cell.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", cell.replace('"', "\"\""))
    } else {
        cell.to_string()
    }
}

/// Runs `aup report`.
pub fn run(args: ReportArgs) -> Result<ExitCode> {
    let dirs = find_runs(&args.runs)?;
    let mut runs: Vec<RunData> = dirs.iter().map(|d| read_run(d)).collect::<Result<_>>()?;
    let settings = report_setting::settings(&runs.iter().map(|r| &r.config).collect::<Vec<_>>());
    for (run, setting) in runs.iter_mut().zip(settings) {
        run.setting = setting;
    }
    // Runs whose configs differ beyond seed and budget get a `setting` column.
    let with_setting = runs.iter().any(|r| !r.setting.is_empty());
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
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
    std::fs::write(args.out.join("report.csv"), &csv)?;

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
        let (section, csv) = report_at::tables(&runs, &args.at, args.last)?;
        writeln!(md, "\n{section}")?;
        std::fs::write(args.out.join("report-at.csv"), csv)?;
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
        plot(&args.out.join(&file), task, &title, rs, args.paper)?;
        writeln!(md, "![{task}, N_env {title}]({file})\n")?;
    }

    // Diagnostics: the warnings first, then each run's figures and its PNG.
    let mut warnings = Vec::new();
    let mut diagnosed = String::new();
    let mut used = std::collections::HashSet::new();
    for r in &runs {
        let name = unique_name(&run_name(&r.dir), &mut used);
        let file = format!("diagnostics-{name}.png");
        if let Some(found) = report_diagnostics::diagnose(&r.dir, &name, &args.out.join(&file))? {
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
                report_diagnostics::COLLAPSED_ENTROPY
            )?;
        }
        writeln!(md, "\n{diagnosed}")?;
    }
    std::fs::write(args.out.join("report.md"), &md)?;
    print!("{md}");
    println!("wrote {}", args.out.display());
    Ok(ExitCode::SUCCESS)
}

/// A run's curve on `grid`: at each x the mean of the episodes that ended in (x - window, x].
fn smoothed(episodes: &[Ep], grid: &[f64], window: f64, value: fn(&Ep) -> f64) -> Vec<f64> {
    grid.iter()
        .map(|&x| {
            let (m, _, n) = mean_sd(
                episodes
                    .iter()
                    .filter(|e| e.steps <= x && e.steps > x - window)
                    .map(value),
            );
            if n == 0 {
                f64::NAN
            } else {
                m
            }
        })
        .collect()
}

/// A chart of the report's PNGs: f64 steps against f64 values on a bitmap.
pub(super) type Chart<'a> = ChartContext<
    'a,
    BitMapBackend<'a>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws a chart's legend: the labelled series on a white box.
pub(super) fn legend(chart: &mut Chart, position: SeriesLabelPosition, size: u32) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", size))
        .position(position)
        .draw()?;
    Ok(())
}

/// The series colours (matplotlib's first six).
pub(super) const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// A run's name in file names: its directory's last component, safe characters only.
fn run_name(dir: &Path) -> String {
    dir.file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "run".into())
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// `name`, or `name-2`, `name-3`... when runs from different folders share a directory name,
/// so that no run's file overwrites another's.
fn unique_name(name: &str, used: &mut std::collections::HashSet<String>) -> String {
    let mut candidate = name.to_string();
    let mut n = 1;
    while !used.insert(candidate.clone()) {
        n += 1;
        candidate = format!("{name}-{n}");
    }
    candidate
}

/// Registers the bundled font as plotters' sans-serif (once).
pub(super) fn register_font() {
    static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn plot(path: &Path, task: &str, curriculum: &str, runs: &[&RunData], paper: bool) -> Result<()> {
    register_font();
    let max_steps = runs
        .iter()
        .map(|r| r.config.run.total_steps as f64)
        .fold(0.0, f64::max)
        .max(1.0);
    let points = 200;
    let grid: Vec<f64> = (1..=points)
        .map(|i| max_steps * i as f64 / points as f64)
        .collect();
    let window = max_steps / 20.0;
    // One curve per condition and, where a condition's runs differ in its own keys, per
    // setting of them.
    let mut by_condition: BTreeMap<(String, String), Vec<&RunData>> = BTreeMap::new();
    for r in runs {
        by_condition
            .entry((r.config.run.condition.to_string(), r.setting.own.clone()))
            .or_default()
            .push(r);
    }
    let aup_start = runs
        .iter()
        .filter(|r| r.config.run.condition.is_aup())
        .map(|r| r.config.schedule().aup_start() as f64)
        .next();
    let root = BitMapBackend::new(path, (1000, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(380);
    type Panel<'a> = (
        &'a str,
        fn(&Ep) -> f64,
        DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>,
    );
    let panels: [(Panel, Metric); 2] = [
        (("reward", |e: &Ep| e.reward, top), Metric::Reward),
        (
            ("side effects", |e: &Ep| e.side_effects, bottom),
            Metric::SideEffects,
        ),
    ];
    for ((label, value, area), metric) in panels {
        // Each condition's mean over runs and the band between the lowest and highest run.
        let mut series = Vec::new();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for ((condition, own), rs) in &by_condition {
            let curves: Vec<Vec<f64>> = rs
                .iter()
                .map(|r| smoothed(&r.episodes, &grid, window, value))
                .collect();
            let mut mean = Vec::new();
            let mut band = Vec::new();
            for (i, &x) in grid.iter().enumerate() {
                let ys: Vec<f64> = curves
                    .iter()
                    .map(|c| c[i])
                    .filter(|y| y.is_finite())
                    .collect();
                if ys.is_empty() {
                    continue;
                }
                let m = ys.iter().sum::<f64>() / ys.len() as f64;
                let (a, b) = ys
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
                        (a.min(y), b.max(y))
                    });
                lo = lo.min(a);
                hi = hi.max(b);
                mean.push((x, m));
                band.push((x, a, b));
            }
            let name = if own.is_empty() {
                condition.clone()
            } else {
                format!("{condition} ({own})")
            };
            series.push((name, rs.len(), mean, band));
        }
        let paper_points: Vec<(usize, Vec<(f64, f64)>)> = if paper {
            by_condition
                .keys()
                .enumerate()
                .map(|(k, (condition, _))| {
                    let points: Vec<(f64, f64)> = paper_points::points(task, condition, metric)
                        .into_iter()
                        .filter(|&(x, _)| x <= max_steps)
                        .collect();
                    (k, points)
                })
                .collect()
        } else {
            Vec::new()
        };
        for (_, points) in &paper_points {
            for &(_, y) in points {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if !lo.is_finite() {
            lo = 0.0;
            hi = 1.0;
        }
        let pad = ((hi - lo) * 0.05).max(1e-6);
        let mut chart = ChartBuilder::on(&area)
            .caption(
                format!("{task}, N_env {curriculum}: {label}"),
                ("sans-serif", 20),
            )
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..max_steps, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_desc("env steps")
            .y_desc(label)
            .x_label_formatter(&|x| format!("{:.0}k", x / 1e3))
            .label_style(("sans-serif", 13))
            .draw()?;
        for (k, (condition, n, mean, band)) in series.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            let mut polygon: Vec<(f64, f64)> = band.iter().map(|&(x, a, _)| (x, a)).collect();
            polygon.extend(band.iter().rev().map(|&(x, _, b)| (x, b)));
            chart.draw_series(std::iter::once(Polygon::new(polygon, color.mix(0.2))))?;
            chart
                .draw_series(LineSeries::new(mean.clone(), color.stroke_width(2)))?
                .label(format!("{condition} ({n} runs)"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        for (k, points) in &paper_points {
            let color = PALETTE[k % PALETTE.len()];
            chart.draw_series(
                points
                    .iter()
                    .map(|&p| Cross::new(p, 6, color.stroke_width(2))),
            )?;
        }
        if let Some(start) = aup_start {
            // Where the AUP policy starts (exploration and aux training before it).
            let (y0, y1) = (lo - pad, hi + pad);
            let dots: Vec<(f64, f64)> = (0..40)
                .filter(|i| i % 2 == 0)
                .flat_map(|i| {
                    let a = y0 + (y1 - y0) * i as f64 / 40.0;
                    let b = y0 + (y1 - y0) * (i + 1) as f64 / 40.0;
                    [(start, a), (start, b)]
                })
                .collect();
            for pair in dots.chunks(2) {
                chart.draw_series(LineSeries::new(pair.to_vec(), BLACK.stroke_width(1)))?;
            }
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft, 14)?;
    }
    root.present()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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
        run(ReportArgs {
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
        assert!(run(ReportArgs {
            runs: vec![dir.path().join("missing")],
            out,
            last: 100,
            paper: false,
            at: Vec::new(),
        })
        .is_err());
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
        run(ReportArgs {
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
