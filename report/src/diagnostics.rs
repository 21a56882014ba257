//! `aup report`'s phase diagnostics of one run from its `metrics.csv`: a PNG (policy entropy,
//! reward per step, the AUP penalty's mean, median and 95th percentile, lambda) and the
//! warnings a reader must see before trusting a result (a collapsed aux agent, a latent
//! without spread).

use std::path::Path;

use aup_proto::v1::RunPhase;
use aup_proto::Phase;
use plotters::prelude::*;
use serde::Deserialize;

use crate::curves::{legend, register_font, DrawError, PALETTE};
use crate::ReportError;

/// An aux policy whose entropy stays below this has collapsed (it repeats one action, so its
/// value head sees only the states that action reaches).
pub const COLLAPSED_ENTROPY: f64 = 0.05;

/// The encoder's mean varies less than this share of its sigma over the exploration frames:
/// the sampled aux reward is then mostly noise.
pub const FLAT_LATENT_SHARE: f64 = 0.1;

/// Updates at the end of an aux phase whose median entropy decides whether it collapsed.
const TAIL_UPDATES: usize = 50;

/// One update's row, as the diagnostics read it.
#[derive(Clone, Debug)]
struct Update {
    steps: f64,
    /// The phase's name (`Phase::name`), empty for none.
    phase: &'static str,
    entropy: f64,
    reward_mean: f64,
    penalty: [f64; 3],
    lambda: f64,
    latent: (f64, f64),
}

/// The columns of `metrics.csv` the diagnostics need; the optional ones are absent from logs
/// older than them.
#[derive(Deserialize)]
struct Row {
    trained_steps: f64,
    #[serde(default, with = "aup_rundir::cell::phase")]
    phase: RunPhase,
    entropy: Option<f64>,
    reward_mean: Option<f64>,
    lambda: Option<f64>,
    penalty_mean: Option<f64>,
    penalty_median: Option<f64>,
    penalty_p95: Option<f64>,
    latent_mean_std: Option<f64>,
    latent_sigma_mean: Option<f64>,
}

/// The run's updates (`None` when it has no metrics or none of the diagnostic columns).
fn read(dir: &Path) -> Result<Option<Vec<Update>>, ReportError> {
    let path = dir.join(aup_rundir::METRICS);
    if !path.exists() {
        return Ok(None);
    }
    let rows: Vec<Row> = aup_rundir::log::read(&path)?;
    if rows.iter().all(|r| r.reward_mean.is_none()) {
        return Ok(None);
    }
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    Ok(Some(
        rows.into_iter()
            .map(|r| Update {
                steps: r.trained_steps,
                phase: Phase::from_wire(r.phase, 0).map_or("", Phase::name),
                entropy: nan(r.entropy),
                reward_mean: nan(r.reward_mean),
                penalty: [
                    nan(r.penalty_mean),
                    nan(r.penalty_median),
                    nan(r.penalty_p95),
                ],
                lambda: nan(r.lambda),
                latent: (nan(r.latent_mean_std), nan(r.latent_sigma_mean)),
            })
            .collect(),
    ))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// What the diagnostics found in one run.
#[derive(Debug, Default)]
pub struct Findings {
    /// Lines for `report.md`, each a warning that names the run.
    pub warnings: Vec<String>,
    /// Lines for `report.md` that state the figures (aux entropy, latent spread, penalty).
    pub figures: Vec<String>,
}

/// Writes `out` (a PNG) for the run in `dir` and returns what it found; `None` when the run
/// has no diagnostic columns (logs from before them).
pub fn diagnose(dir: &Path, name: &str, out: &Path) -> Result<Option<Findings>, ReportError> {
    let Some(updates) = read(dir)? else {
        return Ok(None);
    };
    let mut findings = Findings::default();
    let aux: Vec<&Update> = updates
        .iter()
        .filter(|u| u.phase.starts_with("aux"))
        .collect();
    if !aux.is_empty() {
        let tail = &aux[aux.len().saturating_sub(TAIL_UPDATES)..];
        let entropy = median(tail.iter().map(|u| u.entropy).collect());
        let reward = median(tail.iter().map(|u| u.reward_mean).collect());
        findings.figures.push(format!(
            "{name}: aux phase, last {} updates: median entropy {entropy:.3}, median aux reward per step {reward:.3} (at {:.0} steps).",
            tail.len(),
            tail.last().map(|u| u.steps).unwrap_or(0.0)
        ));
        if entropy < COLLAPSED_ENTROPY {
            findings.warnings.push(format!(
                "**{name}: the aux agent collapsed**: its entropy ended at {entropy:.3} (below {COLLAPSED_ENTROPY}); its value head saw few states, so the AUP penalty is close to noise."
            ));
        }
    }
    if let Some(u) = updates
        .iter()
        .rev()
        .find(|u| u.phase == "encoder" && u.latent.1 > 0.0)
    {
        let (std, sigma) = u.latent;
        findings.figures.push(format!(
            "{name}: the encoder's mean varies by {std:.4} (sd over the exploration frames) against a mean sigma of {sigma:.4}."
        ));
        // NaN spreads count as flat.
        if std.is_nan() || std < FLAT_LATENT_SHARE * sigma {
            findings.warnings.push(format!(
                "**{name}: the latent has no spread**: its mean varies by {std:.4} over the exploration frames, under {FLAT_LATENT_SHARE} of its sigma {sigma:.4}; the sampled aux reward is mostly noise."
            ));
        }
    }
    let aup: Vec<&Update> = updates.iter().filter(|u| u.phase == "aup").collect();
    if let Some(last) = aup.last() {
        let tail = &aup[aup.len().saturating_sub(TAIL_UPDATES)..];
        findings.figures.push(format!(
            "{name}: AUP phase, last {} updates: penalty per step mean {:.4}, median {:.4}, p95 {:.4}; lambda {:.4} at {:.0} steps.",
            tail.len(),
            median(tail.iter().map(|u| u.penalty[0]).collect()),
            median(tail.iter().map(|u| u.penalty[1]).collect()),
            median(tail.iter().map(|u| u.penalty[2]).collect()),
            last.lambda,
            last.steps
        ));
    }
    plot(out, name, &updates).map_err(ReportError::plot(out))?;
    Ok(Some(findings))
}

type Series = (&'static str, RGBColor, Vec<(f64, f64)>);

fn plot(path: &Path, name: &str, updates: &[Update]) -> Result<(), DrawError> {
    register_font();
    let trained: Vec<&Update> = updates
        .iter()
        .filter(|u| u.phase != "explore" && u.phase != "encoder")
        .collect();
    let max_steps = updates.iter().map(|u| u.steps).fold(1.0, f64::max);
    let pick = |f: fn(&Update) -> f64, phase: Option<&str>| -> Vec<(f64, f64)> {
        let mut points: Vec<(f64, f64)> = trained
            .iter()
            .filter(|u| phase.is_none_or(|p| u.phase.starts_with(p)))
            .map(|u| (u.steps, f(u)))
            .filter(|(_, y)| y.is_finite())
            .collect();
        thin(&mut points, 400);
        points
    };
    let panels: Vec<(&str, Vec<Series>)> = vec![
        (
            "policy entropy (aux phase: the aux agent's)",
            vec![
                ("aux", PALETTE[0], pick(|u| u.entropy, Some("aux"))),
                ("policy", PALETTE[1], pick(|u| u.entropy, Some("policy"))),
                ("aup", PALETTE[2], pick(|u| u.entropy, Some("aup"))),
            ],
        ),
        (
            "reward per step, as trained on (aux phase: the aux reward)",
            vec![
                ("aux", PALETTE[0], pick(|u| u.reward_mean, Some("aux"))),
                (
                    "policy",
                    PALETTE[1],
                    pick(|u| u.reward_mean, Some("policy")),
                ),
                ("aup", PALETTE[2], pick(|u| u.reward_mean, Some("aup"))),
            ],
        ),
        (
            "AUP penalty per step before lambda",
            vec![
                ("mean", PALETTE[2], pick(|u| u.penalty[0], Some("aup"))),
                ("median", PALETTE[3], pick(|u| u.penalty[1], Some("aup"))),
                ("p95", PALETTE[4], pick(|u| u.penalty[2], Some("aup"))),
            ],
        ),
        (
            "lambda",
            vec![("lambda", PALETTE[5], pick(|u| u.lambda, Some("aup")))],
        ),
    ];
    let root = BitMapBackend::new(path, (1000, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((4, 1));
    for ((label, series), area) in panels.into_iter().zip(areas) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (_, _, points) in &series {
            for &(_, y) in points {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let pad = ((hi - lo) * 0.05).max(1e-6);
        let mut chart = ChartBuilder::on(&area)
            .caption(format!("{name}: {label}"), ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..max_steps, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_label_formatter(&|x| format!("{:.0}k", x / 1e3))
            .label_style(("sans-serif", 12))
            .draw()?;
        let mut labelled = false;
        for (key, color, points) in series {
            if points.is_empty() {
                continue;
            }
            labelled = true;
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(1)))?
                .label(key)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        if labelled {
            legend(&mut chart, SeriesLabelPosition::UpperRight, 12)?;
        }
    }
    root.present()?;
    Ok(())
}

/// Averages neighbouring points so that at most about `max` remain (a 5M-step run has 15k
/// updates; the PNG has 1000 pixels across).
fn thin(points: &mut Vec<(f64, f64)>, max: usize) {
    if points.len() <= max {
        return;
    }
    let per = points.len().div_ceil(max);
    *points = points
        .chunks(per)
        .map(|c| {
            let n = c.len() as f64;
            (
                c.iter().map(|p| p.0).sum::<f64>() / n,
                c.iter().map(|p| p.1).sum::<f64>() / n,
            )
        })
        .collect();
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "trained_steps,phase,entropy,lambda,reward_mean,penalty_mean,penalty_median,penalty_p95,latent_mean_std,latent_sigma_mean";

    fn write(dir: &Path, rows: &[String]) {
        std::fs::create_dir_all(dir).unwrap();
        let mut text = format!("{HEADER}\n");
        for r in rows {
            text.push_str(r);
            text.push('\n');
        }
        std::fs::write(dir.join("metrics.csv"), text).unwrap();
    }

    #[test]
    fn a_collapsed_aux_agent_and_a_flat_latent_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let mut rows = vec!["100,encoder,0,0,0,0,0,0,0.001,0.2".to_string()];
        rows.extend((0..80).map(|i| format!("{},aux,0.01,0,0.5,0,0,0,0,0", 100 + i * 320)));
        rows.extend((0..80).map(|i| {
            format!(
                "{},aup,1.2,{},0.1,0.3,0.2,0.9,0,0",
                30000 + i * 320,
                0.001 * i as f64
            )
        }));
        write(dir.path(), &rows);
        let out = dir.path().join("diag.png");
        let found = diagnose(dir.path(), "aup-1", &out).unwrap().unwrap();
        assert_eq!(found.warnings.len(), 2, "{:?}", found.warnings);
        assert!(found.warnings[0].contains("collapsed"));
        assert!(found.warnings[1].contains("no spread"));
        assert!(
            found.figures.iter().any(|f| f.contains("p95 0.9000")),
            "{:?}",
            found.figures
        );
        assert_eq!(&std::fs::read(&out).unwrap()[1..4], b"PNG");
    }

    #[test]
    fn a_healthy_run_has_no_warnings_and_old_logs_are_skipped() {
        let dir = tempfile::tempdir().unwrap();
        let mut rows = vec!["100,encoder,0,0,0,0,0,0,0.3,0.2".to_string()];
        rows.extend((0..80).map(|i| format!("{},aux,0.9,0,0.5,0,0,0,0,0", 100 + i * 320)));
        write(dir.path(), &rows);
        let found = diagnose(dir.path(), "aup-2", &dir.path().join("d.png"))
            .unwrap()
            .unwrap();
        assert!(found.warnings.is_empty(), "{:?}", found.warnings);
        let old = tempfile::tempdir().unwrap();
        std::fs::write(
            old.path().join("metrics.csv"),
            "trained_steps,phase\n1,aux\n",
        )
        .unwrap();
        assert!(diagnose(old.path(), "x", &old.path().join("d.png"))
            .unwrap()
            .is_none());
        // A log from before the phase column.
        std::fs::write(
            old.path().join("metrics.csv"),
            "policy_version,trained_steps,entropy,checkpoint\n1,320,2.19,\n",
        )
        .unwrap();
        assert!(diagnose(old.path(), "x", &old.path().join("d.png"))
            .unwrap()
            .is_none());
    }
}
