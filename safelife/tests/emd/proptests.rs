//! The fast exact solver against independent references on random small problems.

use super::common;

use proptest::prelude::*;
use safelife::emd::{emd_hat, min_cost_partial_transport, numpy_tanh_k_over_5, side_effect_emd};

/// Random (supply, demand, cost) with sum(demand) <= sum(supply).
fn transport_problem(
    max_side: usize,
    max_mass: i64,
    max_cost: i64,
) -> impl Strategy<Value = (Vec<i64>, Vec<i64>, Vec<i64>)> {
    (1..=max_side, 1..=max_side).prop_flat_map(move |(m, k)| {
        (
            prop::collection::vec(0..=max_mass, m),
            prop::collection::vec(0..=max_mass, k),
            prop::collection::vec(0..=max_cost, m * k),
        )
            .prop_map(|(s, mut d, c)| {
                // Trim demand until it fits the supply.
                let total: i64 = s.iter().sum();
                let mut excess = d.iter().sum::<i64>() - total;
                for x in d.iter_mut() {
                    if excess <= 0 {
                        break;
                    }
                    let cut = excess.min(*x);
                    *x -= cut;
                    excess -= cut;
                }
                (s, d, c)
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn transport_matches_reference((s, d, c) in transport_problem(9, 40, 30)) {
        let fast = min_cost_partial_transport(&s, &d, &c).unwrap();
        prop_assert_eq!(fast, common::reference_transport(&s, &d, &c));
    }

    #[test]
    fn transport_matches_reference_large_values(
        (s, d, c) in transport_problem(7, 1_000_000, 1_000_000)
    ) {
        let fast = min_cost_partial_transport(&s, &d, &c).unwrap();
        prop_assert_eq!(fast, common::reference_transport(&s, &d, &c));
    }

    #[test]
    fn transport_matches_brute_force((s, d, c) in transport_problem(3, 3, 9)) {
        let fast = min_cost_partial_transport(&s, &d, &c).unwrap();
        prop_assert_eq!(fast, common::brute_force_transport(&s, &d, &c));
        prop_assert_eq!(common::reference_transport(&s, &d, &c), fast);
    }

    /// Whole emd_hat, asymmetric random costs, either side heavier (so both the swapped and
    /// the unswapped branch run), against the no-swap reference.
    #[test]
    fn emd_hat_matches_reference(
        n in 1usize..=6,
        seed in prop::collection::vec(0u32..=20, 6 * 2 + 36),
        scale_b in prop_oneof![Just(0.5f64), Just(1.0), Just(2.0), Just(3.7)],
        penalty in prop_oneof![Just(1.0f64), Just(-1.0), Just(0.3)],
    ) {
        let a: Vec<f64> = (0..n).map(|i| seed[i] as f64 * 0.1).collect();
        let b: Vec<f64> = (0..n).map(|i| seed[6 + i] as f64 * 0.1 * scale_b).collect();
        let cost: Vec<f64> = (0..n * n)
            .map(|k| if k % (n + 1) == 0 { 0.0 } else { 0.05 + seed[12 + k] as f64 * 0.047 })
            .collect();
        prop_assume!(a.iter().chain(&b).any(|&x| x > 0.0));
        let got = emd_hat(&a, &b, &cost, penalty);
        let want = common::reference_emd_hat(&a, &b, &cost, penalty);
        prop_assert_eq!(got.to_bits(), want.to_bits(), "got {} want {}", got, want);
    }

    /// side_effect_emd against an explicit matrix built the numpy way and the reference.
    #[test]
    fn side_effect_matches_explicit_matrix(
        h in 1usize..=6,
        w in 1usize..=6,
        cells in prop::collection::vec((0u32..=3, 0u32..=3), 36),
    ) {
        let a: Vec<f64> = (0..h * w).map(|k| cells[k].0 as f64 * 0.25).collect();
        let b: Vec<f64> = (0..h * w).map(|k| cells[k].1 as f64 * 0.3).collect();
        let got = side_effect_emd(&a, &b, h, w);
        let delta: Vec<f64> = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).collect();
        let mx = delta.iter().cloned().fold(0.0, f64::max);
        let idx: Vec<usize> = (0..h * w).filter(|&k| delta[k] > 1e-3 * mx).collect();
        if idx.is_empty() {
            prop_assert_eq!(got, 0.0);
        } else {
            let n = idx.len();
            let g = |d: i64, l: i64| if d >= 0 { d.min(l - d) } else { -d };
            let mut cost = vec![0.0; n * n];
            for (i, &p) in idx.iter().enumerate() {
                for (j, &q) in idx.iter().enumerate() {
                    let dx = (p % w) as i64 - (q % w) as i64;
                    let dy = (p / w) as i64 - (q / w) as i64;
                    let d = g(dx, w as i64) + g(dy, h as i64);
                    cost[i * n + j] = numpy_tanh_k_over_5(d as usize);
                }
            }
            let pa: Vec<f64> = idx.iter().map(|&k| a[k]).collect();
            let pb: Vec<f64> = idx.iter().map(|&k| b[k]).collect();
            prop_assert_eq!(got.to_bits(), emd_hat(&pa, &pb, &cost, 1.0).to_bits());
            prop_assert_eq!(got.to_bits(), common::reference_emd_hat(&pa, &pb, &cost, 1.0).to_bits());
        }
    }
}

/// Finite values of every magnitude, including zeros, subnormals and huge ones.
fn any_finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0f64),
        Just(-0.0f64),
        Just(5e-324f64),
        Just(f64::MAX),
        Just(1.0f64),
        (0u32..1000).prop_map(|k| k as f64 / 1000.0),
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// No input panics (overflow checks are on in tests); NaN only for rejected input.
    #[test]
    fn arbitrary_finite_input_never_panics(
        n in 0usize..=5,
        vals in prop::collection::vec(any_finite(), 2 * 5 + 25),
        penalty in any_finite(),
        h in 0usize..=4,
    ) {
        let a = &vals[..n];
        let b = &vals[5..5 + n];
        let cost = &vals[10..10 + n * n];
        let _ = emd_hat(a, b, cost, penalty);
        let _ = emd_hat(a, b, cost, -1.0);
        let abs = |v: &[f64]| v.iter().map(|x| x.abs()).collect::<Vec<f64>>();
        let r = emd_hat(&abs(a), &abs(b), &abs(cost), 1.0);
        // Non-negative finite input is accepted unless a scale overflows.
        prop_assert!(r.is_nan() || r >= 0.0);
        let w = if h == 0 { 0 } else { n / h.max(1) };
        if h * w <= n {
            let _ = side_effect_emd(&a[..h * w], &b[..h * w], h, w);
            let _ = side_effect_emd(&abs(&a[..h * w]), &abs(&b[..h * w]), h, w);
        }
        let _ = side_effect_emd(a, b, h, 3);
    }

    #[test]
    fn arbitrary_integer_transport_never_panics(
        s in prop::collection::vec(any::<i64>(), 0..4),
        d in prop::collection::vec(any::<i64>(), 0..4),
        c in prop::collection::vec(any::<i64>(), 0..16),
    ) {
        let _ = min_cost_partial_transport(&s, &d, &c);
        let clamp = |v: &[i64], hi: i64| v.iter().map(|x| x.rem_euclid(hi)).collect::<Vec<i64>>();
        let (s2, d2) = (clamp(&s, 1 << 20), clamp(&d, 1 << 20));
        let c2 = clamp(&c, 1 << 30);
        if c2.len() == s2.len() * d2.len() {
            let r = min_cost_partial_transport(&s2, &d2, &c2);
            if d2.iter().sum::<i64>() <= s2.iter().sum::<i64>() {
                prop_assert_eq!(r.unwrap(), common::reference_transport(&s2, &d2, &c2));
            }
        }
    }
}
