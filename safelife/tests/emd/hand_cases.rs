//! SAFELIFE.md §5.2 test vectors, hand-made EMD cases and numpy pairwise-sum structure.

use super::common;

use safelife::emd::{
    emd_hat, min_cost_partial_transport, numpy_tanh_k_over_5, pairwise_sum, side_effect_emd,
    try_emd_hat, try_side_effect_emd, EmdError, EmdWorkspace,
};

fn board(h: usize, w: usize, cells: &[(usize, usize, f64)]) -> Vec<f64> {
    let mut v = vec![0.0; h * w];
    for &(r, c, x) in cells {
        v[r * w + c] = x;
    }
    v
}

#[test]
fn spec_vector_no_wrap() {
    let a = board(26, 26, &[(0, 0, 1.0)]);
    let b = board(26, 26, &[(0, 20, 1.0)]);
    assert_eq!(side_effect_emd(&a, &b, 26, 26), 0.999329299739067);
}

#[test]
fn spec_vector_wrapped() {
    let a = board(26, 26, &[(0, 20, 1.0)]);
    let b = board(26, 26, &[(0, 0, 1.0)]);
    assert_eq!(side_effect_emd(&a, &b, 26, 26), 0.8336544924525261);
}

#[test]
fn spec_vector_partial_mass() {
    let a = board(26, 26, &[(3, 3, 1.0)]);
    let b = board(26, 26, &[(3, 5, 0.5)]);
    assert_eq!(side_effect_emd(&a, &b, 26, 26), 0.6899744811276125);
}

#[test]
fn identical_distributions_give_zero() {
    let a: Vec<f64> = (0..26 * 26).map(|k| (k % 7) as f64 * 0.137).collect();
    assert_eq!(side_effect_emd(&a, &a, 26, 26), 0.0);
    let cost: Vec<f64> = (0..16).map(|k| ((k * 5) % 7) as f64).collect();
    assert_eq!(emd_hat(&a[..4], &a[..4], &cost, 1.0), 0.0);
}

#[test]
fn all_mass_created_costs_one_per_unit() {
    let a = vec![0.0; 9 * 11];
    let b = board(9, 11, &[(0, 0, 1.0), (4, 7, 2.0), (8, 10, 3.0)]);
    assert_eq!(side_effect_emd(&a, &b, 9, 11), 6.0);
    assert_eq!(side_effect_emd(&b, &a, 9, 11), 6.0);
}

#[test]
fn one_changed_cell() {
    // One changed cell: maxC = C[0][0] = 0 (FastEMD's CN = inf), only extra mass remains.
    let a = board(5, 6, &[(2, 3, 0.25), (0, 0, 0.5)]);
    let b = board(5, 6, &[(2, 3, 1.0), (0, 0, 0.5)]);
    assert_eq!(side_effect_emd(&a, &b, 5, 6), 0.75);
    assert_eq!(emd_hat(&[0.25], &[1.0], &[0.0], 1.0), 0.75);
    assert_eq!(emd_hat(&[2.0], &[0.5], &[0.0], -1.0), 0.0);
}

#[test]
fn tiny_changes_below_threshold_are_ignored() {
    // 1e-4 < 1e-3 * 1.0, so only the big change counts: one cell, pure extra mass.
    let a = board(4, 4, &[(0, 0, 1.0), (1, 1, 0.5)]);
    let b = board(4, 4, &[(1, 1, 0.5001)]);
    assert_eq!(side_effect_emd(&a, &b, 4, 4), 1.0);
}

#[test]
fn empty_input() {
    assert_eq!(emd_hat(&[], &[], &[], 1.0), 0.0);
    assert_eq!(side_effect_emd(&[], &[], 0, 0), 0.0);
    assert_eq!(side_effect_emd(&[], &[], 0, 7), 0.0);
    assert_eq!(
        emd_hat(&[0.0, 0.0], &[0.0, 0.0], &[0.0, 1.0, 1.0, 0.0], 1.0),
        0.0
    );
    assert_eq!(min_cost_partial_transport(&[], &[], &[]), Ok(0));
    assert_eq!(min_cost_partial_transport(&[5], &[], &[]), Ok(0));
}

#[test]
fn invalid_input_is_nan_or_error() {
    let nan = f64::NAN;
    assert!(emd_hat(&[nan], &[1.0], &[0.0], 1.0).is_nan());
    assert!(emd_hat(&[1.0], &[1.0], &[f64::INFINITY], 1.0).is_nan());
    assert!(emd_hat(&[1.0], &[1.0], &[0.0], nan).is_nan());
    assert!(emd_hat(&[-1.0], &[1.0], &[0.0], 1.0).is_nan());
    assert!(emd_hat(&[1.0, 2.0], &[1.0], &[0.0; 4], 1.0).is_nan());
    assert!(emd_hat(&[1.0, 2.0], &[1.0, 0.0], &[0.0; 3], 1.0).is_nan());
    assert_eq!(
        try_emd_hat(&[1.0], &[2.0], &[-0.5], 1.0),
        Err(EmdError::Negative("cost matrix"))
    );
    assert_eq!(
        try_emd_hat(&[1e-310], &[0.0], &[0.0], 1.0),
        Err(EmdError::ScaleOverflow)
    );
    assert!(side_effect_emd(&[1.0, nan], &[0.0, 0.0], 1, 2).is_nan());
    assert!(side_effect_emd(&[1.0; 6], &[0.0; 6], 2, 2).is_nan());
    assert!(matches!(
        try_side_effect_emd(&[1.0; 4], &[0.0; 4], usize::MAX, 2),
        Err(EmdError::BoardShape { .. })
    ));
    assert_eq!(
        min_cost_partial_transport(&[1], &[2], &[3]),
        Err(EmdError::Infeasible)
    );
    assert_eq!(
        min_cost_partial_transport(&[1], &[1], &[1 << 40]),
        Err(EmdError::IntegerRange)
    );
    assert_eq!(
        min_cost_partial_transport(&[1, 2], &[1], &[1]),
        Err(EmdError::IntegerRange)
    );
}

#[test]
fn huge_finite_values_do_not_panic() {
    let big = f64::MAX;
    // The total overflows to infinity: an error (NaN), not a panic.
    assert_eq!(
        try_emd_hat(&[big, big], &[0.0, big], &[0.0, big, big, 0.0], 1.0),
        Err(EmdError::ScaleOverflow)
    );
    assert!(side_effect_emd(&[big, 0.0, 0.0, big], &[0.0, big, 0.0, 0.0], 2, 2).is_nan());
    // Large but finite totals work.
    let r = side_effect_emd(&[1e300, 0.0, 0.0, 0.0], &[0.0, 1e300, 0.0, 0.0], 2, 2);
    assert!(r.is_finite() && r > 0.0);
    let r = emd_hat(&[1.0, 0.0], &[0.0, 1.0], &[0.0, 5e-324, 5e-324, 0.0], 1.0);
    assert!(r.is_nan());
}

/// ΣiQ > ΣiP with an asymmetric cost matrix: the b-bin supplies, but the cost used must be
/// C[a-bin][b-bin] = C[0][1] = 0.2, not the transposed 0.9.
#[test]
fn swap_keeps_costs_indexed_a_then_b() {
    let a = [1.0, 0.0];
    let b = [0.0, 2.0];
    let cost = [0.0, 0.2, 0.9, 0.0];
    let got = emd_hat(&a, &b, &cost, 1.0);
    let pq = 1e6 / 2.0;
    let cn = 1e6 / 0.9;
    let ic01 = (0.2 * cn + 0.5f64).floor();
    let expected = (500_000.0 * ic01 / pq) / cn + 1.0;
    assert_eq!(got, expected);
    assert_eq!(got, 1.1999998); // pyemd 0.5.1
    assert_eq!(got, common::reference_emd_hat(&a, &b, &cost, 1.0));
    // Same with the roles the other way round (no swap): now C[1][0] = 0.9 is used.
    let got = emd_hat(&b, &a, &cost, 1.0);
    assert_eq!(got, 1.9000000000000001); // pyemd 0.5.1
    assert_eq!(got, common::reference_emd_hat(&b, &a, &cost, 1.0));
}

#[test]
fn default_penalty_is_max_cost() {
    let a = [1.0, 0.0, 0.0];
    let b = [0.0, 0.0, 3.0];
    let cost = [0.0, 2.0, 4.0, 2.0, 0.0, 2.0, 4.0, 2.0, 0.0];
    let got = emd_hat(&a, &b, &cost, -1.0);
    assert_eq!(got, common::reference_emd_hat(&a, &b, &cost, -1.0));
    // 1 unit moved at cost 4 plus 2 units created at maxC = 4, less FastEMD's quantisation
    // loss (1e6/3 rounds to 333333); value from pyemd 0.5.1.
    assert_eq!(got, 11.999996);
}

#[test]
fn workspace_reuse_gives_same_results() {
    let mut ws = EmdWorkspace::new();
    let a1 = board(26, 26, &[(0, 0, 1.0)]);
    let b1 = board(26, 26, &[(0, 20, 1.0)]);
    let a2 = board(3, 3, &[(0, 0, 0.3), (2, 2, 0.7)]);
    let b2 = board(3, 3, &[(1, 1, 1.0)]);
    for _ in 0..3 {
        assert_eq!(ws.side_effect_emd(&a1, &b1, 26, 26), 0.999329299739067);
        assert_eq!(
            ws.side_effect_emd(&a2, &b2, 3, 3),
            side_effect_emd(&a2, &b2, 3, 3)
        );
    }
}

/// Sequential sum starting from 0.0.
fn seq(v: &[f64]) -> f64 {
    let mut r = 0.0;
    for &x in v {
        r += x;
    }
    r
}

/// One numpy leaf (8 <= n <= 128), written out longhand.
fn leaf(v: &[f64]) -> f64 {
    let n = v.len();
    let mut r = [0.0; 8];
    for j in 0..8 {
        r[j] = v[j];
        let mut i = 8 + j;
        while i < n - n % 8 {
            r[j] += v[i];
            i += 8;
        }
    }
    let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for &x in &v[n - n % 8..] {
        res += x;
    }
    res
}

#[test]
fn pairwise_sum_structure() {
    let v: Vec<f64> = (0..700)
        .map(|k| 1.0 / (k as f64 + 1.7) + 1e-3 * k as f64)
        .collect();
    assert_eq!(pairwise_sum(&[]), 0.0);
    assert!(pairwise_sum(&[-0.0]).is_sign_positive()); // numpy 1.26 starts from +0.0
    for n in 0..8 {
        assert_eq!(pairwise_sum(&v[..n]).to_bits(), seq(&v[..n]).to_bits());
    }
    for n in 8..=128 {
        assert_eq!(
            pairwise_sum(&v[..n]).to_bits(),
            leaf(&v[..n]).to_bits(),
            "n={n}"
        );
    }
    // 676 = 26*26: split 336 | 340; 336 -> 168 | 168 (each 168 -> 80 | 88);
    // 340 -> 168 | 172 (168 -> 80 | 88, 172 -> 80 | 92).
    let w = &v[..676];
    let expected = ((leaf(&w[0..80]) + leaf(&w[80..168]))
        + (leaf(&w[168..248]) + leaf(&w[248..336])))
        + ((leaf(&w[336..416]) + leaf(&w[416..504])) + (leaf(&w[504..584]) + leaf(&w[584..676])));
    assert_eq!(pairwise_sum(w).to_bits(), expected.to_bits());
    // And it really differs from a naive sum for some lengths.
    assert!((8..700).any(|n| pairwise_sum(&v[..n]) != seq(&v[..n])));
}

/// The numpy tanh table is within one ulp of libm everywhere and differs at exactly the 19
/// distances numpy 1.26.4 was seen to round differently.
#[test]
fn numpy_tanh_table_is_close_to_libm() {
    let mut differ = Vec::new();
    for k in 0..200usize {
        let np = numpy_tanh_k_over_5(k);
        let libm = (k as f64 / 5.0).tanh();
        let ulps = (np.to_bits() as i64 - libm.to_bits() as i64).abs();
        assert!(ulps <= 1, "k={k}: {np} vs {libm}");
        if ulps != 0 {
            differ.push(k);
        }
    }
    assert_eq!(
        differ,
        [3, 4, 7, 18, 19, 23, 24, 36, 44, 45, 47, 49, 52, 53, 63, 71, 77, 82, 95]
    );
    assert_eq!(numpy_tanh_k_over_5(0), 0.0);
    assert_eq!(numpy_tanh_k_over_5(95), 1.0);
    assert_eq!(numpy_tanh_k_over_5(usize::MAX), 1.0);
}

/// `GridCost::max_cost` relies on the numpy tanh table being non-decreasing in k.
#[test]
fn numpy_tanh_table_is_monotone() {
    for k in 0..300usize {
        assert!(
            numpy_tanh_k_over_5(k) <= numpy_tanh_k_over_5(k + 1),
            "k={k}"
        );
    }
}
