//! The report's learning curves, like the paper's Figure 3: per task and curriculum, each
//! condition's smoothed mean over runs with the band between its lowest and highest run,
//! reward and side effects against steps, a dotted line where AUP starts and, with `--paper`,
//! the paper's own points; and the chart pieces the diagnostics' PNG shares.

use std::collections::BTreeMap;
use std::path::Path;

use plotters::prelude::*;

use crate::paper_points::{self, Metric};
use crate::tables::{mean_sd, Ep, RunData};
use crate::ReportError;

/// What drawing a chart can fail with (plotters' errors, boxed).
pub(crate) type DrawError = Box<dyn std::error::Error + Send + Sync>;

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
pub(crate) type Chart<'a> = ChartContext<
    'a,
    BitMapBackend<'a>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws a chart's legend: the labelled series on a white box.
pub(crate) fn legend(
    chart: &mut Chart,
    position: SeriesLabelPosition,
    size: u32,
) -> Result<(), DrawError> {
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
pub(crate) const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Registers the bundled font as plotters' sans-serif (once).
pub(crate) fn register_font() {
    static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

pub(crate) fn plot(
    path: &Path,
    task: &str,
    curriculum: &str,
    runs: &[&RunData],
    paper: bool,
) -> Result<(), ReportError> {
    draw(path, task, curriculum, runs, paper).map_err(ReportError::plot(path))
}

fn draw(
    path: &Path,
    task: &str,
    curriculum: &str,
    runs: &[&RunData],
    paper: bool,
) -> Result<(), DrawError> {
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
    root.present()?;
    Ok(())
}
