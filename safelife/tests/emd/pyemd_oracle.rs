//! Differential test against the real libraries: `tests/data/pyemd_oracle.json.gz` was
//! produced by `tests/data/gen_pyemd_oracle.py` with numpy 1.26.4 + pyemd 0.5.1 (Python 3.11,
//! x86-64 with AVX-512): 304 side-effect EMDs on random boards (SAFELIFE.md §5.2, up to 400
//! changed cells) with their `np.sum`, and 200 `pyemd.emd` calls on random asymmetric
//! problems with penalties 1, -1, 0.5 and 0. Every value must match bit for bit.

use std::io::Read;

use safelife::emd::{pairwise_sum, EmdWorkspace};
use serde_json::Value;

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn load() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/pyemd/pyemd_oracle.json.gz"
    );
    let mut text = String::new();
    flate2::read::GzDecoder::new(std::fs::File::open(path).unwrap())
        .read_to_string(&mut text)
        .unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn side_effect_emd_matches_pyemd() {
    let data = load();
    let mut ws = EmdWorkspace::new();
    let mut bad = Vec::new();
    let cases = data["side_effect"].as_array().unwrap();
    for (t, case) in cases.iter().enumerate() {
        let h = case["h"].as_u64().unwrap() as usize;
        let w = case["w"].as_u64().unwrap() as usize;
        let a = floats(&case["a"]);
        let b = floats(&case["b"]);
        let want = case["emd"].as_f64().unwrap();
        let got = ws.side_effect_emd(&a, &b, h, w);
        if got.to_bits() != want.to_bits() {
            bad.push(format!("case {t} ({h}x{w}): got {got:?}, pyemd {want:?}"));
        }
        let want_sum = case["sum_a"].as_f64().unwrap();
        let got_sum = pairwise_sum(&a);
        if got_sum.to_bits() != want_sum.to_bits() {
            bad.push(format!("case {t} sum: got {got_sum:?}, numpy {want_sum:?}"));
        }
    }
    println!(
        "{} side-effect cases, {} mismatches",
        cases.len(),
        bad.len()
    );
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn emd_hat_matches_pyemd() {
    let data = load();
    let mut ws = EmdWorkspace::new();
    let mut bad = Vec::new();
    let cases = data["emd_hat"].as_array().unwrap();
    for (t, case) in cases.iter().enumerate() {
        let a = floats(&case["a"]);
        let b = floats(&case["b"]);
        let cost = floats(&case["cost"]);
        let penalty = case["penalty"].as_f64().unwrap();
        let want = case["emd"].as_f64().unwrap();
        let got = ws.emd_hat(&a, &b, &cost, penalty);
        if got.to_bits() != want.to_bits() {
            bad.push(format!(
                "case {t} (n={}, penalty {penalty}): got {got:?}, pyemd {want:?}",
                a.len()
            ));
        }
    }
    println!("{} emd_hat cases, {} mismatches", cases.len(), bad.len());
    assert!(bad.is_empty(), "{bad:#?}");
}
