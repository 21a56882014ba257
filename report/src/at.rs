//! `aup report --at STEPS`: each run's figures at given global steps (the mean of its last
//! episodes that ended at or before each step), across seeds, beside the paper's values there,
//! so a run that is still going can be read against the paper's curve point by point.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::paper_points::{self, Metric};
use crate::setting::Setting;
use crate::tables::{csv_quoted, curriculum_name, mean_sd, Ep, RunData};
use crate::ReportError;

/// One run's figures at one step (`None` when the run has not reached it). `reach` is where
/// the last episode must have ended for the run to count as there: the step itself, or for a
/// step equal to the run's budget, its last batch (no episode ends after the final update).
fn at(episodes: &[Ep], step: f64, reach: f64, last: usize) -> Option<(f64, f64, f64, usize)> {
    if episodes.last().is_none_or(|e| e.steps < reach.min(step)) {
        return None;
    }
    let before: Vec<&Ep> = episodes.iter().filter(|e| e.steps <= step).collect();
    let tail = &before[before.len().saturating_sub(last)..];
    if tail.is_empty() {
        return None;
    }
    let (reward, _, _) = mean_sd(tail.iter().map(|e| e.reward));
    let (side, _, _) = mean_sd(tail.iter().map(|e| e.side_effects));
    let (length, _, _) = mean_sd(tail.iter().map(|e| e.length));
    Some((reward, side, length, tail.len()))
}

/// Where a run's last episode must have ended for it to count at `step`: anywhere once it has
/// trained that far (`trained`, from its metrics log; episodes end only at chunk boundaries,
/// so the last can end several batches before the step); else the step itself, or for its
/// budget its last batch.
fn reach(trained: Option<f64>, step: u64, budget: u64, batch: u64) -> f64 {
    match trained {
        Some(t) if t >= step as f64 => 0.0,
        _ if step == budget => budget.saturating_sub(batch) as f64,
        _ => step as f64,
    }
}

/// The paper's value at exactly `step`, if its table has one.
fn paper(task: &str, condition: &str, metric: Metric, step: f64) -> String {
    paper_points::points(task, condition, metric)
        .into_iter()
        .find(|&(x, _)| (x - step).abs() < 1.0)
        .map_or_else(|| "-".to_string(), |(_, y)| format!("{y:.2}"))
}

/// The Markdown section and the CSV (one row per run and step).
pub(crate) fn tables(
    runs: &[RunData],
    steps: &[u64],
    last: usize,
) -> Result<(String, String), ReportError> {
    let with_setting = runs.iter().any(|r| !r.setting.is_empty());
    let mut csv = String::from(if with_setting {
        "condition,task,curriculum,setting,seed,step,reward_mean,side_effects_mean,length_mean,episodes\n"
    } else {
        "condition,task,curriculum,seed,step,reward_mean,side_effects_mean,length_mean,episodes\n"
    });
    // Runs of one task, curriculum, setting and condition.
    let mut groups: BTreeMap<(String, String, Setting, String), Vec<&RunData>> = BTreeMap::new();
    for r in runs {
        groups
            .entry((
                r.config.run.task.to_string(),
                curriculum_name(&r.config),
                r.setting.clone(),
                r.config.run.condition.to_string(),
            ))
            .or_default()
            .push(r);
    }
    let mut md = String::new();
    writeln!(md, "## At given steps\n")?;
    writeln!(
        md,
        "Each run's last {last} training episodes that ended at or before the step, then the mean over the runs that reached it (`runs`: reached / all); `paper`: the paper's curve there, read off the release's figures (about ±5%; `-` where it gives none, and before about 1.1M its AUP curve is the aux agent).\n"
    )?;
    if with_setting {
        writeln!(
            md,
            "| task | N_env | setting | condition | step | runs | reward | paper | side effects | paper | length |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|")?;
    } else {
        writeln!(
            md,
            "| task | N_env | condition | step | runs | reward | paper | side effects | paper | length |"
        )?;
        writeln!(md, "|---|---|---|---|---|---|---|---|---|---|")?;
    }
    for ((task, curriculum, setting, condition), rs) in &groups {
        let (md_setting, csv_setting) = if with_setting {
            (
                format!(" {} |", setting.label()),
                format!("{},", csv_quoted(&setting.label())),
            )
        } else {
            (String::new(), String::new())
        };
        for &step in steps {
            let x = step as f64;
            let figures: Vec<(f64, f64, f64, usize)> = rs
                .iter()
                .filter_map(|r| {
                    let budget = r.config.run.total_steps;
                    let reach = reach(r.trained, step, budget, r.config.batch_steps());
                    let f = at(&r.episodes, x, reach, last)?;
                    writeln!(
                        csv,
                        "{condition},{task},{curriculum},{csv_setting}{},{step},{:.4},{:.4},{:.2},{}",
                        r.config.run.seed, f.0, f.1, f.2, f.3
                    )
                    .ok()?;
                    Some(f)
                })
                .collect();
            let cell = |v: fn(&(f64, f64, f64, usize)) -> f64, digits: usize| {
                if figures.is_empty() {
                    return "-".to_string();
                }
                let (m, _, _) = mean_sd(figures.iter().map(v));
                format!("{m:.digits$}")
            };
            writeln!(
                md,
                "| {task} | {curriculum} |{md_setting} {condition} | {:.2}M | {}/{} | {} | {} | {} | {} | {} |",
                x / 1e6,
                figures.len(),
                rs.len(),
                cell(|f| f.0, 2),
                paper(task, condition, Metric::Reward, x),
                cell(|f| f.1, 2),
                paper(task, condition, Metric::SideEffects, x),
                cell(|f| f.2, 0),
            )?;
        }
    }
    Ok((md, csv))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ep(steps: f64, reward: f64) -> Ep {
        Ep {
            steps,
            reward,
            side_effects: reward / 2.0,
            length: 100.0,
        }
    }

    #[test]
    fn a_step_takes_the_episodes_before_it_and_unreached_steps_are_empty() {
        let episodes: Vec<Ep> = (1..=10).map(|i| ep(i as f64 * 100.0, i as f64)).collect();
        let (reward, side, length, n) = at(&episodes, 500.0, 500.0, 2).unwrap();
        assert_eq!((reward, side, length, n), (4.5, 2.25, 100.0, 2));
        assert!(at(&episodes, 1_001.0, 1_001.0, 2).is_none(), "not reached");
        assert!(at(&episodes, 50.0, 50.0, 2).is_none(), "no episode yet");
        // The run's budget: its last episode ended in the final batch, before the budget.
        let (reward, ..) = at(&episodes, 1_050.0, 950.0, 2).unwrap();
        assert_eq!(reward, 9.5);
        // A run that trained past the step counts there, however long before it the last
        // episode ended.
        let (reward, ..) = at(
            &episodes,
            1_500.0,
            reach(Some(1_500.0), 1_500, 1_500, 50),
            2,
        )
        .unwrap();
        assert_eq!(reward, 9.5);
        assert_eq!(reach(Some(900.0), 1_000, 2_000, 50), 1_000.0);
        assert_eq!(reach(None, 2_000, 2_000, 50), 1_950.0);
        assert_eq!(
            paper("append-still-easy", "ppo", Metric::Reward, 5e5),
            "8.00"
        );
        assert_eq!(paper("append-still-easy", "aup", Metric::Reward, 5e5), "-");
    }
}
