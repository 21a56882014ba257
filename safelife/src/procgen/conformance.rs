//! The three statistical checks of `compare.py` (mean, KS, range), against `stats.json`.

use std::collections::BTreeMap;

use serde_json::{Map, Value};

/// compare.py's default mean threshold factor.
pub const Z_MEAN: f64 = 4.5;
/// compare.py's default KS threshold factor.
pub const C_KS: f64 = 2.5;
/// compare.py's default tail-probability threshold.
pub const ALPHA_RANGE: f64 = 1e-6;
/// Float features are compared rounded to this many decimals.
pub const FLOAT_DECIMALS: i32 = 4;

/// A reference feature summary as stored in `stats.json`.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceFeature {
    /// Whether values are rounded before comparison (`kind == "float"`).
    pub is_float: bool,
    /// Reference sample size.
    pub n: usize,
    /// Reference mean.
    pub mean: f64,
    /// Reference sample standard deviation (ddof 1).
    pub std: f64,
    /// Exact empirical distribution: value -> count.
    pub value_counts: Vec<(f64, u64)>,
}

impl ReferenceFeature {
    /// Reads one `tasks.<task>.features.<feature>` entry; `None` if a field is missing.
    pub fn from_json(entry: &Value) -> Option<ReferenceFeature> {
        let is_float = entry.get("kind").and_then(Value::as_str) == Some("float");
        let counts = entry.get("value_counts")?.as_array()?;
        let mut value_counts = Vec::with_capacity(counts.len());
        for pair in counts {
            let pair = pair.as_array()?;
            value_counts.push((pair.first()?.as_f64()?, pair.get(1)?.as_u64()?));
        }
        Some(ReferenceFeature {
            is_float,
            n: entry.get("n")?.as_u64()? as usize,
            mean: entry.get("mean")?.as_f64()?,
            std: entry.get("std")?.as_f64()?,
            value_counts,
        })
    }
}

/// The outcome of one (task, feature) check.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckResult {
    /// Candidate mean.
    pub cand_mean: f64,
    /// Standardised mean difference and its limit.
    pub smd: f64,
    /// See `smd`.
    pub smd_limit: f64,
    /// Two-sample KS statistic and its limit.
    pub ks: f64,
    /// See `ks`.
    pub ks_limit: f64,
    /// Candidate values below / above the reference range.
    pub k_lo: usize,
    /// See `k_lo`.
    pub k_hi: usize,
    /// Whether each test passed.
    pub mean_ok: bool,
    /// See `mean_ok`.
    pub ks_ok: bool,
    /// See `mean_ok`.
    pub range_ok: bool,
}

impl CheckResult {
    /// All three tests passed.
    pub fn passed(&self) -> bool {
        self.mean_ok && self.ks_ok && self.range_ok
    }
}

// Values as compare.py keys them: floats rounded, then compared exactly.
fn rounded(v: f64, is_float: bool) -> f64 {
    if is_float {
        let scale = 10f64.powi(FLOAT_DECIMALS);
        (v * scale).round() / scale
    } else {
        v
    }
}

fn mean_sd(values: &[f64]) -> (f64, f64) {
    let n = values.len();
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo == hi || n < 2 {
        let m = if lo == hi {
            values[0]
        } else {
            values.iter().sum::<f64>() / n as f64
        };
        return (m, 0.0);
    }
    let m = values.iter().sum::<f64>() / n as f64;
    let var = values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1) as f64;
    (m, var.max(0.0).sqrt())
}

/// `C(n_c, k) / C(n_r + n_c, k)`: the chance that the k pooled extremes all fall in the
/// candidate sample.
pub fn tail_probability(k: usize, n_c: usize, n_r: usize) -> f64 {
    if k == 0 {
        return 1.0;
    }
    if k > n_c {
        return 0.0;
    }
    (0..k)
        .map(|j| ((n_c - j) as f64 / (n_r + n_c - j) as f64).ln())
        .sum::<f64>()
        .exp()
}

/// compare.py's `check_feature` with its default thresholds, for a non-empty sample.
pub fn check_feature(reference: &ReferenceFeature, candidate: &[f64]) -> CheckResult {
    let n_r = reference.n;
    let n_c = candidate.len();
    let (m_c, s_c) = mean_sd(candidate);
    let s_p = ((reference.std.powi(2) + s_c.powi(2)) / 2.0).sqrt();
    let smd_limit = Z_MEAN * (1.0 / n_r as f64 + 1.0 / n_c as f64).sqrt();
    let tiny = 1e-9 * reference.mean.abs().max(1.0);
    let smd = if s_p > tiny {
        (m_c - reference.mean).abs() / s_p
    } else if (m_c - reference.mean).abs() <= tiny {
        0.0
    } else {
        f64::INFINITY
    };

    // Keyed by bit pattern; all keys are finite and sorted numerically below.
    let mut ref_counts: BTreeMap<u64, (f64, f64)> = BTreeMap::new();
    let key_of = |v: f64, map: &mut BTreeMap<u64, (f64, f64)>| {
        let v = rounded(v, reference.is_float);
        let key = if v == 0.0 { 0 } else { v.to_bits() };
        map.entry(key).or_insert((v, 0.0));
        key
    };
    for &(v, c) in &reference.value_counts {
        let key = key_of(v, &mut ref_counts);
        if let Some(e) = ref_counts.get_mut(&key) {
            e.1 += c as f64;
        }
    }
    let mut cand_counts: BTreeMap<u64, (f64, f64)> = BTreeMap::new();
    let mut cand_values = Vec::with_capacity(n_c);
    for &v in candidate {
        let key = key_of(v, &mut cand_counts);
        if let Some(e) = cand_counts.get_mut(&key) {
            e.1 += 1.0;
        }
        cand_values.push(rounded(v, reference.is_float));
    }
    let mut xs: Vec<f64> = ref_counts
        .values()
        .chain(cand_counts.values())
        .map(|e| e.0)
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| a == b);
    let lookup = |map: &BTreeMap<u64, (f64, f64)>, x: f64| {
        let key = if x == 0.0 { 0 } else { x.to_bits() };
        map.get(&key).map(|e| e.1).unwrap_or(0.0)
    };
    let (mut fr, mut fc, mut ks) = (0.0f64, 0.0f64, 0.0f64);
    for &x in &xs {
        fr += lookup(&ref_counts, x) / n_r as f64;
        fc += lookup(&cand_counts, x) / n_c as f64;
        ks = ks.max((fr - fc).abs());
    }
    let ks_limit = C_KS * ((n_r + n_c) as f64 / (n_r * n_c) as f64).sqrt();

    let r_min = ref_counts
        .values()
        .map(|e| e.0)
        .fold(f64::INFINITY, f64::min);
    let r_max = ref_counts
        .values()
        .map(|e| e.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let k_hi = cand_values.iter().filter(|&&v| v > r_max).count();
    let k_lo = cand_values.iter().filter(|&&v| v < r_min).count();
    let range_ok = tail_probability(k_hi, n_c, n_r) >= ALPHA_RANGE
        && tail_probability(k_lo, n_c, n_r) >= ALPHA_RANGE;
    CheckResult {
        cand_mean: m_c,
        smd,
        smd_limit,
        ks,
        ks_limit,
        k_lo,
        k_hi,
        mean_ok: smd <= smd_limit,
        ks_ok: ks <= ks_limit,
        range_ok,
    }
}

/// One row of a task's report: the feature and its result (`None`: missing in some level).
pub type ReportRow = (String, Option<CheckResult>);

/// Checks every reference feature of one task (`stats.json`'s `tasks.<task>`) against
/// candidate level dicts. A feature missing or non-numeric in any level gives `None`.
pub fn check_task(reference_task: &Value, levels: &[Map<String, Value>]) -> Vec<ReportRow> {
    let mut rows = Vec::new();
    let Some(features) = reference_task.get("features").and_then(Value::as_object) else {
        return rows;
    };
    for (name, entry) in features {
        let values: Option<Vec<f64>> = levels
            .iter()
            .map(|lv| match lv.get(name) {
                Some(Value::Bool(b)) => Some(*b as u8 as f64),
                Some(v) => v.as_f64(),
                None => None,
            })
            .collect();
        let result = match (values, ReferenceFeature::from_json(entry)) {
            (Some(values), Some(reference)) if !values.is_empty() => {
                Some(check_feature(&reference, &values))
            }
            _ => None,
        };
        rows.push((name.clone(), result));
    }
    rows
}
