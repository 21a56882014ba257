//! SafeLife 1.2.2's side-effect earth mover's distance, reproduced bit for bit: pyemd 0.5.1's
//! `emd()` (FastEMD `emd_hat_gd_metric<double>`), the side-effect ground distance of
//! `side_effects.earth_mover_distance`, and numpy's pairwise summation used for the
//! inaction totals (SAFELIFE.md §5.1–5.4, §10.1 item 5).
//!
//! Everything here is plain `std`: the transport problem that FastEMD hands to its min-cost
//! flow solver is solved exactly in integers by successive shortest paths, so the result is
//! the same integer optimum FastEMD finds, and the surrounding floating-point steps (sums,
//! quantisation, divisions) are done in FastEMD's order. The side-effect ground distance uses
//! numpy's own `tanh` values (a table, see [`numpy_tanh_k_over_5`]), not libm's, because the
//! largest distance scales the result and libm differs by one ulp for some distances.
//!
//! Invalid input (NaN or infinite values, negative masses or costs, mismatched lengths) never
//! panics: the `try_*` functions return an [`EmdError`], and the plain functions return
//! `f64::NAN` for the same cases.

use thiserror::Error;

/// FastEMD's `MULT_FACTOR`: masses and costs are scaled so that the larger total mass and the
/// largest cost both become 1e6 before rounding to integers.
const MULT_FACTOR: f64 = 1_000_000.0;

/// SafeLife's extra-mass penalty for side effects: creating or destroying one unit of mass
/// costs 1.0 (moving it costs `tanh(d / 5) < 1`).
const SIDE_EFFECT_PENALTY: f64 = 1.0;

/// `np.tanh(k / 5.0)` for k = 0..=95 (as bit patterns), as numpy 1.26.4 computes it on x86-64
/// CPUs with AVX2+FMA3 or AVX-512 (numpy's own vectorised tanh, selected at run time on such
/// CPUs), recorded by running numpy. It differs from glibc's `tanh` (Rust's `f64::tanh`) by
/// one ulp for 19 of these k (3, 4, 7, 18, 19, ...), and that ulp matters: the largest cost
/// sets FastEMD's `CnormFactor = 1e6 / maxC`, which divides the final result, so with libm's
/// tanh 6 of the 74 side-effect EMDs recorded in the SafeLife traces differ in the last bit
/// or two (with this table all 74 match exactly). From k = 95 on numpy returns exactly 1.0
/// (checked up to k = 100000: tanh saturates), so larger distances use 1.0.
#[rustfmt::skip]
const NUMPY_TANH_K_OVER_5: [u64; 96] = [
    0x0000000000000000, 0x3fc9439830b3a590, 0x3fd8511573c242d6, 0x3fe12f8292d2ccfb, // k = 0..=3
    0x3fe53fca0a748a41, 0x3fe85efab514f394, 0x3feaad4c6d28dcaf, 0x3fec54ccfacfa117, // k = 4..=7
    0x3fed7e4f0d5dad30, 0x3fee4c3c1f9a968e, 0x3feed9505e1bc3d4, 0x3fef3949a819042d, // k = 8..=11
    0x3fef7a43b1f62350, 0x3fefa61ccb69a660, 0x3fefc3a32d87c372, 0x3fefd77d111a0b00, // k = 12..=15
    0x3fefe4d27be70b93, 0x3fefedc5af87e338, 0x3feff3c6eda3a295, 0x3feff7ce0126a288, // k = 16..=19
    0x3feffa81708a0b42, 0x3feffc510cd4c09b, 0x3feffd87dffc38c5, 0x3feffe5840baa36d, // k = 20..=23
    0x3feffee3f1bf80c1, 0x3fefff419668df11, 0x3fefff805c5d5589, 0x3fefffaa70a595be, // k = 24..=27
    0x3fefffc6a5a500d8, 0x3fefffd98e14151b, 0x3fefffe63abe253c, 0x3fefffeeb9b79e83, // k = 28..=31
    0x3feffff46ba6b57c, 0x3feffff83cef8ebf, 0x3feffffacc07bb5a, 0x3feffffc832750f2, // k = 32..=35
    0x3feffffda981c990, 0x3feffffe6ed16c4d, 0x3feffffef314653a, 0x3fefffff4bbcbf7c, // k = 36..=39
    0x3fefffff872a91f8, 0x3fefffffaf00b37e, 0x3fefffffc9b4b692, 0x3fefffffdb9b077d, // k = 40..=43
    0x3fefffffe79aa5cd, 0x3fefffffefa59d77, 0x3feffffff509c843, 0x3feffffff8a6ef9d, // k = 44..=47
    0x3feffffffb1315c8, 0x3feffffffcb2c890, 0x3feffffffdc96f35, 0x3feffffffe843840, // k = 48..=51
    0x3fefffffff016cf8, 0x3fefffffff555a8d, 0x3fefffffff8d9cc5, 0x3fefffffffb352dd, // k = 52..=55
    0x3fefffffffcc9a32, 0x3fefffffffdd8c0f, 0x3fefffffffe8e7d1, 0x3feffffffff084f2, // k = 56..=59
    0x3feffffffff59f7c, 0x3feffffffff90b49, 0x3feffffffffb565a, 0x3feffffffffcdfdf, // k = 60..=63
    0x3feffffffffde7a9, 0x3feffffffffe987b, 0x3fefffffffff0f02, 0x3fefffffffff5e75, // k = 64..=67
    0x3fefffffffff93b7, 0x3fefffffffffb76a, 0x3fefffffffffcf58, 0x3fefffffffffdf62, // k = 68..=71
    0x3fefffffffffea23, 0x3feffffffffff158, 0x3feffffffffff62d, 0x3feffffffffff96a, // k = 72..=75
    0x3feffffffffffb96, 0x3feffffffffffd0a, 0x3feffffffffffe04, 0x3feffffffffffeac, // k = 76..=79
    0x3fefffffffffff1c, 0x3fefffffffffff67, 0x3fefffffffffff9a, 0x3fefffffffffffbb, // k = 80..=83
    0x3fefffffffffffd2, 0x3fefffffffffffe1, 0x3fefffffffffffeb, 0x3feffffffffffff2, // k = 84..=87
    0x3feffffffffffff7, 0x3feffffffffffffa, 0x3feffffffffffffc, 0x3feffffffffffffd, // k = 88..=91
    0x3feffffffffffffe, 0x3fefffffffffffff, 0x3fefffffffffffff, 0x3ff0000000000000, // k = 92..=95
];

/// numpy's `PW_BLOCKSIZE`: pairwise summation switches to an 8-accumulator loop at or below it.
const PW_BLOCKSIZE: usize = 128;

/// Largest single cost accepted by the integer transport solver (keeps every potential,
/// distance and the objective inside `i64`).
const MAX_INT_COST: i64 = 1 << 30;

/// Largest total supply accepted by the integer transport solver (with [`MAX_INT_COST`] this
/// bounds the objective by 2^62).
const MAX_INT_TOTAL: i64 = 1 << 32;

/// "No finite distance yet" in Dijkstra; far above any reachable value, and adding a cost or a
/// potential to it cannot overflow.
const INF: i64 = i64::MAX / 4;

/// Parent marker: the node was reached directly from the super source (or not at all).
const NONE: usize = usize::MAX;

/// Why an EMD could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum EmdError {
    /// The two histograms (or supply and demand vectors) have different lengths.
    #[error("histogram lengths differ: {a} vs {b}")]
    LengthMismatch {
        /// Length of the first histogram.
        a: usize,
        /// Length of the second histogram.
        b: usize,
    },
    /// The cost matrix is not `n * n` (row-major) for histograms of length `n`.
    #[error("cost matrix has {got} entries, expected {n}*{n}")]
    CostShape {
        /// Histogram length.
        n: usize,
        /// Number of cost entries given.
        got: usize,
    },
    /// A board's cell count does not match `height * width`.
    #[error("distribution has {got} cells, expected {height}x{width}")]
    BoardShape {
        /// Board height.
        height: usize,
        /// Board width.
        width: usize,
        /// Cells given.
        got: usize,
    },
    /// A NaN or infinite value was found in the named input.
    #[error("non-finite value in {0}")]
    NonFinite(&'static str),
    /// A negative value was found in the named input (masses and costs must be >= 0).
    #[error("negative value in {0}")]
    Negative(&'static str),
    /// The total mass or the largest cost is so small that `1e6 / x` overflows, or the total
    /// mass itself overflows, so FastEMD's quantisation is undefined.
    #[error("mass or cost out of range for quantisation (1e6/x or the total overflows)")]
    ScaleOverflow,
    /// An integer transport problem is outside the solver's range (see
    /// [`min_cost_partial_transport`]).
    #[error("integer transport problem out of range")]
    IntegerRange,
    /// Total demand exceeds total supply in [`min_cost_partial_transport`].
    #[error("total demand exceeds total supply")]
    Infeasible,
}

/// numpy's pairwise summation of a float64 slice, exactly as `np.sum` / `np.add.reduce`
/// computes it for one contiguous (or coalesced strided) run in numpy 1.26
/// (`loops_utils.h.src`, `DOUBLE_pairwise_sum`).
///
/// Below 8 elements: a sequential sum that starts from `0.0` (numpy 1.26 starts from `0.`,
/// so an all `-0.0` input gives `+0.0`). Up to 128: eight strided accumulators combined as
/// `((r0+r1)+(r2+r3)) + ((r4+r5)+(r6+r7))`, then the tail added one by one. Above 128: split
/// at `n/2` rounded down to a multiple of 8 and recurse. numpy's reduction adds the result to
/// the identity `0.0`, which changes nothing except turning `-0.0` into `+0.0`; callers that
/// need that for all-`-0.0` data of length >= 8 must add `0.0` themselves.
pub fn pairwise_sum(values: &[f64]) -> f64 {
    let n = values.len();
    if n < 8 {
        let mut res = 0.0;
        for &v in values {
            res += v;
        }
        res
    } else if n <= PW_BLOCKSIZE {
        let mut r = [0.0f64; 8];
        r.copy_from_slice(&values[..8]);
        let end = n - n % 8;
        let mut i = 8;
        while i < end {
            for (acc, &v) in r.iter_mut().zip(&values[i..i + 8]) {
                *acc += v;
            }
            i += 8;
        }
        // numpy combines the accumulators in this exact tree before the tail.
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for &v in &values[end..] {
            res += v;
        }
        res
    } else {
        // "divide by two but avoid non-multiples of unroll factor"
        let mut n2 = n / 2;
        n2 -= n2 % 8;
        pairwise_sum(&values[..n2]) + pairwise_sum(&values[n2..])
    }
}

/// `pyemd.emd(a, b, cost, extra_mass_penalty)` exactly as FastEMD computes it for doubles
/// (`emd_hat_gd_metric<double>`), with `cost[i * n + j]` the ground distance from a-bin `i` to
/// b-bin `j` (it need not be symmetric). `extra_mass_penalty == -1.0` means "the largest
/// cost", as in pyemd.
///
/// Returns `f64::NAN` where [`try_emd_hat`] returns an error. Allocates a fresh
/// [`EmdWorkspace`]; reuse one to avoid that.
pub fn emd_hat(a: &[f64], b: &[f64], cost: &[f64], extra_mass_penalty: f64) -> f64 {
    EmdWorkspace::new().emd_hat(a, b, cost, extra_mass_penalty)
}

/// [`emd_hat`] with the reason for invalid input.
///
/// Documented values where FastEMD itself is undefined: empty histograms give `0.0` (FastEMD
/// reads `C[0][0]` out of bounds); two all-zero histograms give `0.0` (FastEMD divides by a
/// zero total); an all-zero cost matrix gives a transport term of `0.0` (FastEMD casts
/// `0 * inf` to an integer). Errors: length mismatch, NaN/inf anywhere (including the
/// penalty), negative masses or costs, and totals or costs so small that `1e6 / x`
/// overflows (or whose total overflows to infinity).
pub fn try_emd_hat(
    a: &[f64],
    b: &[f64],
    cost: &[f64],
    extra_mass_penalty: f64,
) -> Result<f64, EmdError> {
    EmdWorkspace::new().try_emd_hat(a, b, cost, extra_mass_penalty)
}

/// SafeLife's side-effect EMD between two `height x width` distributions (row-major), as
/// `side_effects.earth_mover_distance` computes it (SAFELIFE.md §5.2): cells whose
/// `|a - b|` exceeds `1e-3 * max|a - b|`, in row-major order; ground distance
/// `np.tanh((g(dx, W) + g(dy, H)) / 5.0)` with the asymmetric wrap `g` (numpy's tanh values,
/// see [`numpy_tanh_k_over_5`]); then [`emd_hat`] with extra-mass penalty 1.0. Returns `0.0` if no cell changed (also for an empty board), and
/// `f64::NAN` where [`try_side_effect_emd`] returns an error.
pub fn side_effect_emd(a: &[f64], b: &[f64], height: usize, width: usize) -> f64 {
    EmdWorkspace::new().side_effect_emd(a, b, height, width)
}

/// [`side_effect_emd`] with the reason for invalid input (shape mismatch, NaN/inf, negative
/// mass in a changed cell).
pub fn try_side_effect_emd(
    a: &[f64],
    b: &[f64],
    height: usize,
    width: usize,
) -> Result<f64, EmdError> {
    EmdWorkspace::new().try_side_effect_emd(a, b, height, width)
}

/// Exact minimum cost of the integer partial transportation problem that FastEMD solves:
/// supplier `i` has `supply[i]` units, consumer `j` needs `demand[j]`, moving one unit from
/// `i` to `j` costs `cost[i * demand.len() + j]`; every demand must be met, excess supply is
/// free to stay put. Minimises `sum f_ij * cost_ij` over integer (equivalently real) `f >= 0`.
///
/// Requires `sum(demand) <= sum(supply) <= 2^32`, all values `>= 0` and costs `<= 2^30`
/// (FastEMD's quantised problems use about 1e6 for both); otherwise an error.
pub fn min_cost_partial_transport(
    supply: &[i64],
    demand: &[i64],
    cost: &[i64],
) -> Result<i64, EmdError> {
    EmdWorkspace::new().min_cost_partial_transport(supply, demand, cost)
}

/// Reusable buffers for the EMD computations, so that repeated calls (one per episode and
/// side-effect key) do not allocate once the buffers have grown to the largest size seen.
#[derive(Debug, Default, Clone)]
pub struct EmdWorkspace {
    /// Changed cells of the side-effect EMD: flat board index.
    cells: Vec<usize>,
    /// Column (x) and row (y) of each changed cell.
    xs: Vec<i64>,
    ys: Vec<i64>,
    /// The original masses of the changed cells (`a[changed]`, `b[changed]`).
    pa: Vec<f64>,
    pb: Vec<f64>,
    /// `tanh(k / 5.0)` for every possible wrapped Manhattan distance `k`.
    tanh_table: Vec<f64>,
    /// The same, quantised with the current `CnormFactor`.
    quantised_table: Vec<i64>,
    /// Quantised masses after the diagonal pre-flow.
    ip: Vec<i64>,
    iq: Vec<i64>,
    /// Original bin index of each supplier / consumer of the transport problem.
    sup_bins: Vec<usize>,
    con_bins: Vec<usize>,
    /// The integer transport solver's state.
    tp: Transport,
}

impl EmdWorkspace {
    /// An empty workspace; buffers grow on first use.
    pub fn new() -> Self {
        Self::default()
    }

    /// [`emd_hat`](fn@emd_hat) using this workspace's buffers.
    pub fn emd_hat(&mut self, a: &[f64], b: &[f64], cost: &[f64], extra_mass_penalty: f64) -> f64 {
        self.try_emd_hat(a, b, cost, extra_mass_penalty)
            .unwrap_or(f64::NAN)
    }

    /// [`try_emd_hat`](fn@try_emd_hat) using this workspace's buffers.
    pub fn try_emd_hat(
        &mut self,
        a: &[f64],
        b: &[f64],
        cost: &[f64],
        extra_mass_penalty: f64,
    ) -> Result<f64, EmdError> {
        let n = a.len();
        if b.len() != n {
            return Err(EmdError::LengthMismatch { a: n, b: b.len() });
        }
        if n.checked_mul(n) != Some(cost.len()) {
            return Err(EmdError::CostShape { n, got: cost.len() });
        }
        check_values(a, "first histogram")?;
        check_values(b, "second histogram")?;
        check_values(cost, "cost matrix")?;
        if !extra_mass_penalty.is_finite() {
            return Err(EmdError::NonFinite("extra_mass_penalty"));
        }
        let mut ground = DenseCost {
            cost,
            n,
            c_norm: 0.0,
        };
        let mut core = Core {
            ip: &mut self.ip,
            iq: &mut self.iq,
            sup_bins: &mut self.sup_bins,
            con_bins: &mut self.con_bins,
            tp: &mut self.tp,
        };
        core.emd_hat_gd_metric(a, b, &mut ground, extra_mass_penalty)
    }

    /// [`side_effect_emd`](fn@side_effect_emd) using this workspace's buffers.
    pub fn side_effect_emd(&mut self, a: &[f64], b: &[f64], height: usize, width: usize) -> f64 {
        self.try_side_effect_emd(a, b, height, width)
            .unwrap_or(f64::NAN)
    }

    /// [`try_side_effect_emd`](fn@try_side_effect_emd) using this workspace's buffers.
    pub fn try_side_effect_emd(
        &mut self,
        a: &[f64],
        b: &[f64],
        height: usize,
        width: usize,
    ) -> Result<f64, EmdError> {
        let shape_err = |got| EmdError::BoardShape { height, width, got };
        let cells = height.checked_mul(width).ok_or(shape_err(a.len()))?;
        if a.len() != cells {
            return Err(shape_err(a.len()));
        }
        if b.len() != cells {
            return Err(shape_err(b.len()));
        }
        if a.iter().any(|v| !v.is_finite()) {
            return Err(EmdError::NonFinite("first distribution"));
        }
        if b.iter().any(|v| !v.is_finite()) {
            return Err(EmdError::NonFinite("second distribution"));
        }
        if cells == 0 {
            // numpy's max of an empty array raises; "nothing changed" is the natural value.
            return Ok(0.0);
        }

        // `delta = |a - b|; changed = delta > 1e-3 * np.max(delta)`; nothing changed -> 0.0.
        let max_delta = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f64, f64::max);
        let threshold = 1e-3 * max_delta;
        self.cells.clear();
        self.cells.extend(
            a.iter()
                .zip(b)
                .enumerate()
                .filter(|(_, (x, y))| (*x - *y).abs() > threshold)
                .map(|(k, _)| k),
        );
        if self.cells.is_empty() {
            return Ok(0.0);
        }

        // Boolean-mask indexing gathers in row-major order; numpy's meshgrid gives x = column,
        // y = row for the same cells.
        self.pa.clear();
        self.pb.clear();
        self.xs.clear();
        self.ys.clear();
        for &k in &self.cells {
            self.pa.push(a[k]);
            self.pb.push(b[k]);
            self.xs.push((k % width) as i64);
            self.ys.push((k / width) as i64);
        }
        check_values(&self.pa, "first distribution")?;
        check_values(&self.pb, "second distribution")?;

        // The wrapped Manhattan distance is an integer in 0..=(W-1)+(H-1), so the ground
        // distance `np.tanh(dist / 5.0)` is looked up per distance (numpy's values, see
        // `NUMPY_TANH_K_OVER_5`).
        let max_dist = (width - 1) + (height - 1);
        self.tanh_table.clear();
        self.tanh_table
            .extend((0..=max_dist).map(numpy_tanh_k_over_5));
        let mut ground = GridCost {
            xs: &self.xs,
            ys: &self.ys,
            width: width as i64,
            height: height as i64,
            table: &self.tanh_table,
            quantised: &mut self.quantised_table,
        };
        let mut core = Core {
            ip: &mut self.ip,
            iq: &mut self.iq,
            sup_bins: &mut self.sup_bins,
            con_bins: &mut self.con_bins,
            tp: &mut self.tp,
        };
        core.emd_hat_gd_metric(&self.pa, &self.pb, &mut ground, SIDE_EFFECT_PENALTY)
    }

    /// [`min_cost_partial_transport`](fn@min_cost_partial_transport) using this workspace's
    /// buffers.
    pub fn min_cost_partial_transport(
        &mut self,
        supply: &[i64],
        demand: &[i64],
        cost: &[i64],
    ) -> Result<i64, EmdError> {
        let (m, k) = (supply.len(), demand.len());
        if m.checked_mul(k) != Some(cost.len()) {
            return Err(EmdError::IntegerRange);
        }
        if supply.iter().chain(demand).chain(cost).any(|&v| v < 0) {
            return Err(EmdError::Negative("integer transport problem"));
        }
        if cost.iter().any(|&c| c > MAX_INT_COST) {
            return Err(EmdError::IntegerRange);
        }
        let total = |v: &[i64]| {
            v.iter()
                .try_fold(0i64, |s, &x| {
                    s.checked_add(x).filter(|&s| s <= MAX_INT_TOTAL)
                })
                .ok_or(EmdError::IntegerRange)
        };
        let total_supply = total(supply)?;
        let total_demand = total(demand)?;
        if total_demand > total_supply {
            return Err(EmdError::Infeasible);
        }
        let tp = &mut self.tp;
        tp.reset(m, k);
        tp.supply.copy_from_slice(supply);
        tp.demand.copy_from_slice(demand);
        tp.cost.copy_from_slice(cost);
        Ok(tp.solve())
    }
}

/// SafeLife's wrap, `abs(np.minimum(d, L - d))`: for `d >= 0` it is `min(d, L - d)`, but for a
/// negative offset `min(d, L - d) = d` and the `abs` gives `-d` unwrapped. So the distance
/// from column 20 to column 0 on a 26-wide board is 6, but from 0 to 20 it is 20
/// (SAFELIFE.md §5.2 test vectors).
#[inline]
fn wrap(d: i64, len: i64) -> i64 {
    if d >= 0 {
        d.min(len - d)
    } else {
        -d
    }
}

/// The side-effect ground distance for an integer wrapped Manhattan distance `k`:
/// `np.tanh(k / 5.0)` exactly as numpy 1.26.4 returns it on x86-64 with AVX2/FMA3 or
/// AVX-512 (a table of numpy's own outputs for k <= 94, 1.0 beyond; it differs from
/// `f64::tanh` by one ulp for 19 of those k, which changes some recorded SafeLife EMDs).
pub fn numpy_tanh_k_over_5(k: usize) -> f64 {
    NUMPY_TANH_K_OVER_5
        .get(k)
        .map_or(1.0, |&bits| f64::from_bits(bits))
}

/// Rejects NaN/inf and negative values.
fn check_values(v: &[f64], what: &'static str) -> Result<(), EmdError> {
    for &x in v {
        if !x.is_finite() {
            return Err(EmdError::NonFinite(what));
        }
        if x < 0.0 {
            return Err(EmdError::Negative(what));
        }
    }
    Ok(())
}

/// FastEMD's `floor(x * factor + 0.5)` cast to `long long`. The argument is at most about 1e6
/// here (masses are at most the larger total, costs at most the largest cost), so the cast is
/// exact.
#[inline]
fn quantise(x: f64, factor: f64) -> i64 {
    (x * factor + 0.5).floor() as i64
}

/// What the EMD needs from a ground-distance matrix `C` (a-bin `i` to b-bin `j`).
trait GroundCost {
    /// FastEMD's `maxC`: the largest of the n*n entries (the scan starts at `C[0][0]`).
    fn max_cost(&self) -> f64;
    /// Sets FastEMD's `CnormFactor` for [`GroundCost::quantised`].
    fn set_norm(&mut self, c_norm: f64);
    /// `floor(C[i][j] * CnormFactor + 0.5)`.
    fn quantised(&self, i: usize, j: usize) -> i64;
}

/// An explicit row-major n*n matrix.
struct DenseCost<'a> {
    cost: &'a [f64],
    n: usize,
    c_norm: f64,
}

impl GroundCost for DenseCost<'_> {
    fn max_cost(&self) -> f64 {
        let mut max_c = self.cost[0];
        for &c in self.cost {
            if c > max_c {
                max_c = c;
            }
        }
        max_c
    }

    fn set_norm(&mut self, c_norm: f64) {
        self.c_norm = c_norm;
    }

    #[inline]
    fn quantised(&self, i: usize, j: usize) -> i64 {
        quantise(self.cost[i * self.n + j], self.c_norm)
    }
}

/// SafeLife's side-effect distances between changed cells: `table[g(dx, W) + g(dy, H)]`.
struct GridCost<'a> {
    xs: &'a [i64],
    ys: &'a [i64],
    width: i64,
    height: i64,
    /// `np.tanh(k / 5.0)` by distance k.
    table: &'a [f64],
    /// `table` quantised with the current factor.
    quantised: &'a mut Vec<i64>,
}

impl GridCost<'_> {
    /// Wrapped Manhattan distance from cell `i` (an a-bin) to cell `j` (a b-bin).
    #[inline]
    fn distance(&self, i: usize, j: usize) -> i64 {
        wrap(self.xs[i] - self.xs[j], self.width) + wrap(self.ys[i] - self.ys[j], self.height)
    }
}

impl GroundCost for GridCost<'_> {
    fn max_cost(&self) -> f64 {
        // The table is non-decreasing in k (a unit test checks numpy's values), so the
        // largest entry of the matrix belongs to the largest distance between two cells.
        let limit = (self.table.len() - 1) as i64;
        let mut max_d = 0i64;
        for i in 0..self.xs.len() {
            let (xi, yi) = (self.xs[i], self.ys[i]);
            let row_max = self
                .xs
                .iter()
                .zip(self.ys)
                .map(|(&xj, &yj)| wrap(xi - xj, self.width) + wrap(yi - yj, self.height))
                .fold(0, i64::max);
            max_d = max_d.max(row_max);
            if max_d == limit {
                break;
            }
        }
        self.table[max_d as usize]
    }

    fn set_norm(&mut self, c_norm: f64) {
        self.quantised.clear();
        self.quantised
            .extend(self.table.iter().map(|&c| quantise(c, c_norm)));
    }

    #[inline]
    fn quantised(&self, i: usize, j: usize) -> i64 {
        self.quantised[self.distance(i, j) as usize]
    }
}

/// Borrowed workspace buffers for one `emd_hat_gd_metric` evaluation (split from the
/// workspace so that a `GridCost` can borrow the side-effect buffers at the same time).
struct Core<'w> {
    ip: &'w mut Vec<i64>,
    iq: &'w mut Vec<i64>,
    sup_bins: &'w mut Vec<usize>,
    con_bins: &'w mut Vec<usize>,
    tp: &'w mut Transport,
}

impl Core<'_> {
    /// FastEMD `emd_hat_gd_metric<double>` followed by `emd_hat_impl<double>`, for validated
    /// (finite, non-negative) input.
    fn emd_hat_gd_metric<G: GroundCost>(
        &mut self,
        p_orig: &[f64],
        q_orig: &[f64],
        cost: &mut G,
        extra_mass_penalty: f64,
    ) -> Result<f64, EmdError> {
        let n = p_orig.len();
        if n == 0 {
            return Ok(0.0);
        }

        // Totals are plain sequential sums of the ORIGINAL masses (not pairwise, not of the
        // pre-flowed ones), and maxC scans the whole n*n matrix starting at C[0][0].
        let mut sum_p = 0.0f64;
        let mut sum_q = 0.0f64;
        for i in 0..n {
            sum_p += p_orig[i];
            sum_q += q_orig[i];
        }
        let max_c = cost.max_cost();
        let min_sum = sum_p.min(sum_q);
        let max_sum = sum_p.max(sum_q);
        if !max_sum.is_finite() {
            // Finite masses whose total overflows: 1e6 / inf = 0 would zero every mass.
            return Err(EmdError::ScaleOverflow);
        }
        if max_sum == 0.0 {
            // Both histograms are all zero: FastEMD divides by zero here; nothing to move.
            return Ok(0.0);
        }
        let pq_norm = MULT_FACTOR / max_sum;
        let c_norm = MULT_FACTOR / max_c;
        if !pq_norm.is_finite() || (max_c > 0.0 && !c_norm.is_finite()) {
            return Err(EmdError::ScaleOverflow);
        }

        // Diagonal pre-flow ("assuming metric property we can pre-flow 0-cost edges"), with
        // FastEMD's exact branch: if P < Q then Q -= P, P = 0, else P -= Q, Q = 0. Then quantise
        // with floor(x * 1e6/maxSum + 0.5). At most one of P', Q' is non-zero per bin.
        self.ip.clear();
        self.iq.clear();
        for i in 0..n {
            let (p, q) = (p_orig[i], q_orig[i]);
            let (pc, qc) = if p < q { (0.0, q - p) } else { (p - q, 0.0) };
            self.ip.push(quantise(pc, pq_norm));
            self.iq.push(quantise(qc, pq_norm));
        }
        let int_sum_p: i64 = self.ip.iter().sum();
        let int_sum_q: i64 = self.iq.iter().sum();

        // The side with the larger INTEGER total supplies; FastEMD transposes C when it swaps,
        // so the cost of pairing a-bin i with b-bin j is always iC[i][j] whichever side
        // supplies.
        let swapped = int_sum_q > int_sum_p;
        let (sup, con) = if swapped {
            (&*self.iq, &*self.ip)
        } else {
            (&*self.ip, &*self.iq)
        };
        self.sup_bins.clear();
        self.sup_bins.extend((0..n).filter(|&i| sup[i] > 0));
        self.con_bins.clear();
        self.con_bins.extend((0..n).filter(|&j| con[j] > 0));

        // With maxC == 0 every cost is 0 (or, for a single bin, there is nothing to move), so
        // the transport term is 0; FastEMD would quantise with an infinite factor.
        let mut opt: i64 = 0;
        if max_c > 0.0 && !self.sup_bins.is_empty() && !self.con_bins.is_empty() {
            let (m, k) = (self.sup_bins.len(), self.con_bins.len());
            let tp = &mut *self.tp;
            tp.reset(m, k);
            for (s, &u) in self.sup_bins.iter().enumerate() {
                tp.supply[s] = sup[u];
            }
            for (t, &v) in self.con_bins.iter().enumerate() {
                tp.demand[t] = con[v];
            }
            // iC = floor(C * 1e6/maxC + 0.5). FastEMD drops direct edges with iC == max(iC)
            // and routes that mass through its threshold node at cost max(iC) instead, which
            // is the same cost, so the plain transport problem over iC has the same optimum.
            cost.set_norm(c_norm);
            for (s, &u) in self.sup_bins.iter().enumerate() {
                let row = &mut tp.cost[s * k..(s + 1) * k];
                for (slot, &v) in row.iter_mut().zip(self.con_bins.iter()) {
                    *slot = if swapped {
                        cost.quantised(v, u)
                    } else {
                        cost.quantised(u, v)
                    };
                }
            }
            opt = tp.solve();
        }

        // Unnormalise in FastEMD's order: first / PQnormFactor, then / CnormFactor, then add
        // (maxSum - minSum) * penalty in double. (With maxC == 0, 0 / inf = 0.)
        let mut dist = opt as f64;
        dist /= pq_norm;
        dist /= c_norm;
        let penalty = if extra_mass_penalty == -1.0 {
            max_c
        } else {
            extra_mass_penalty
        };
        dist += (max_sum - min_sum) * penalty;
        Ok(dist)
    }
}

/// Exact integer partial transportation by successive shortest paths with potentials.
///
/// Network: a super source S (potential fixed at 0) with an arc to every supplier, an arc from
/// every supplier to every consumer (cost `c_ij`, unbounded), and each consumer's demand as a
/// deficit. Residual arcs: S -> i while i has supply left (reduced cost `-pot_s[i]`), i -> S
/// once i has shipped something (`pot_s[i]`), i -> j always (`c_ij + pot_s[i] - pot_t[j]`),
/// j -> i while `f_ij > 0` (the negation). The invariant is that every residual arc has a
/// reduced cost >= 0, so the current flow is a cheapest one for the demand met so far. Hence
/// flow arcs are tight (reduced cost exactly 0), and a supplier with supply left has
/// potential 0 (it starts at 0 and is always at distance 0), so all of them start each search
/// at distance 0.
///
/// Start: consumer potentials = cheapest incoming cost, and a greedy flow along those tight
/// arcs. Each round then finds a shortest S -> needy-consumer path: first a breadth-first
/// search over tight arcs only (cached per supplier until the potentials change), and if that
/// fails, Dijkstra continuing from the set it reached, over full rows (dense: every supplier
/// reaches every consumer), stopped at the first needy consumer settled; then every potential
/// rises by `min(dist, dist_stop)` (which keeps the invariant for nodes left unsettled). The
/// bottleneck is pushed along the path. Each push meets a demand, empties a supply or empties
/// a flow arc. When all demand is met the suppliers' leftover supply is the free excess and
/// the flow is optimal; the objective is an exact integer.
#[derive(Debug, Default, Clone)]
struct Transport {
    m: usize,
    k: usize,
    /// Remaining supply / demand.
    supply: Vec<i64>,
    demand: Vec<i64>,
    /// `cost[i * k + j]`, supplier-major so relaxing a supplier reads one row.
    cost: Vec<i64>,
    /// `flow[j * m + i]`.
    flow: Vec<i64>,
    /// For each consumer, the suppliers with `f_ij > 0` (its reverse arcs; a basic solution
    /// has at most m + k - 1 flow arcs, so these lists stay short).
    flow_adj: Vec<Vec<usize>>,
    pot_s: Vec<i64>,
    pot_t: Vec<i64>,
    dist_s: Vec<i64>,
    dist_t: Vec<i64>,
    /// Consumers not yet settled in the current Dijkstra.
    open_t: Vec<usize>,
    /// Whether a supplier is settled in the current Dijkstra.
    done_s: Vec<bool>,
    /// Supplier's predecessor: a consumer (via a reverse arc) or `NONE` (from S).
    parent_s: Vec<usize>,
    /// Consumer's predecessor: always a supplier.
    parent_t: Vec<usize>,
    /// Suppliers settled but not yet relaxed.
    stack: Vec<usize>,
    /// Tight arcs (reduced cost 0) out of each supplier, valid while `tight_epoch[i]` equals
    /// `epoch` (bumped whenever the potentials change); rebuilt lazily when a search needs
    /// the row.
    tight: Vec<Vec<usize>>,
    tight_epoch: Vec<u64>,
    epoch: u64,
    /// Breadth-first search state for zero-distance paths: queue and visit stamps.
    queue: Vec<usize>,
    seen_s: Vec<u32>,
    seen_t: Vec<u32>,
    stamp: u32,
}

impl Transport {
    /// Sizes the buffers for `m` suppliers and `k` consumers and zeroes the state.
    fn reset(&mut self, m: usize, k: usize) {
        self.m = m;
        self.k = k;
        let fill = |v: &mut Vec<i64>, len| {
            v.clear();
            v.resize(len, 0);
        };
        fill(&mut self.supply, m);
        fill(&mut self.demand, k);
        fill(&mut self.cost, m * k);
        fill(&mut self.flow, m * k);
        fill(&mut self.pot_s, m);
        fill(&mut self.pot_t, k);
        fill(&mut self.dist_s, m);
        fill(&mut self.dist_t, k);
        self.open_t.clear();
        self.flow_adj.truncate(k);
        for list in &mut self.flow_adj {
            list.clear();
        }
        self.flow_adj.resize_with(k, Vec::new);
        self.done_s.clear();
        self.done_s.resize(m, false);
        self.parent_s.clear();
        self.parent_s.resize(m, NONE);
        self.parent_t.clear();
        self.parent_t.resize(k, NONE);
        self.stack.clear();
        self.seen_s.clear();
        self.seen_s.resize(m, 0);
        self.seen_t.clear();
        self.seen_t.resize(k, 0);
        self.stamp = 0;
        self.tight.truncate(m);
        self.tight.resize_with(m, Vec::new);
        self.tight_epoch.clear();
        self.tight_epoch.resize(m, 0);
        self.epoch = 1;
    }

    /// Makes supplier `i`'s tight-arc list current.
    fn refresh_tight(&mut self, i: usize) {
        if self.tight_epoch[i] == self.epoch {
            return;
        }
        self.tight_epoch[i] = self.epoch;
        let k = self.k;
        let pi = self.pot_s[i];
        let row = &self.cost[i * k..(i + 1) * k];
        let list = &mut self.tight[i];
        list.clear();
        for (j, (&c, &pj)) in row.iter().zip(&self.pot_t).enumerate() {
            if c + pi == pj {
                list.push(j);
            }
        }
    }

    /// Looks for a path of tight arcs from S to a consumer that still needs mass (breadth
    /// first, so each arc is looked at once per search). Such a path is a shortest path (of
    /// reduced length 0) and needs no potential update. Sets the parent pointers like
    /// `shortest_path` and returns the consumer.
    fn tight_path(&mut self) -> Option<usize> {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // Stamps wrapped: forget every old mark.
            self.seen_s.fill(0);
            self.seen_t.fill(0);
            self.stamp = 1;
        }
        let stamp = self.stamp;
        self.queue.clear();
        for i in 0..self.m {
            if self.supply[i] > 0 {
                self.seen_s[i] = stamp;
                self.parent_s[i] = NONE;
                self.queue.push(i);
            }
        }
        let mut head = 0;
        while head < self.queue.len() {
            let i = self.queue[head];
            head += 1;
            self.refresh_tight(i);
            for t in 0..self.tight[i].len() {
                let j = self.tight[i][t];
                if self.seen_t[j] == stamp {
                    continue;
                }
                self.seen_t[j] = stamp;
                self.parent_t[j] = i;
                if self.demand[j] > 0 {
                    return Some(j);
                }
                for &i2 in &self.flow_adj[j] {
                    if self.seen_s[i2] != stamp {
                        self.seen_s[i2] = stamp;
                        self.parent_s[i2] = j;
                        self.queue.push(i2);
                    }
                }
            }
        }
        None
    }

    /// Adds `delta` (may be negative) to `f_ij`, keeping `flow_adj` in step.
    #[inline]
    fn add_flow(&mut self, i: usize, j: usize, delta: i64) {
        let f = &mut self.flow[j * self.m + i];
        let was = *f;
        *f += delta;
        if was == 0 && *f > 0 {
            self.flow_adj[j].push(i);
        } else if was > 0 && *f == 0 {
            if let Some(pos) = self.flow_adj[j].iter().position(|&x| x == i) {
                self.flow_adj[j].swap_remove(pos);
            }
        }
    }

    /// Relaxes every arc out of supplier `i`, settled at distance `d` (the current minimum).
    /// Settled consumers need no check: their distance is <= d <= any new label, because
    /// reduced costs are >= 0. Returns a consumer that still needs mass and is reached at
    /// distance `d` itself: it cannot get any closer, so Dijkstra may stop there (leaving the
    /// rest of the row unrelaxed is fine, as the potential update caps every label at `d`).
    #[inline]
    fn relax_supplier(&mut self, i: usize, d: i64) -> Option<usize> {
        let k = self.k;
        let base = d + self.pot_s[i];
        let cost_row = &self.cost[i * k..(i + 1) * k];
        let pot_t = &self.pot_t[..k];
        let dist_t = &mut self.dist_t[..k];
        let parent_t = &mut self.parent_t[..k];
        for j in 0..k {
            let nd = base + cost_row[j] - pot_t[j];
            if nd < dist_t[j] {
                dist_t[j] = nd;
                parent_t[j] = i;
                if nd == d && self.demand[j] > 0 {
                    return Some(j);
                }
            }
        }
        None
    }

    /// Relaxes the settled suppliers on the stack, all at distance `d`; stops early like
    /// `relax_supplier`.
    fn drain_stack(&mut self, d: i64) -> Option<usize> {
        while let Some(i) = self.stack.pop() {
            if let Some(j) = self.relax_supplier(i, d) {
                self.stack.clear();
                return Some(j);
            }
        }
        None
    }

    /// Dijkstra from S, run right after `tight_path` found nothing: the nodes that search
    /// reached are exactly those at reduced distance 0 (with their parents already set), so
    /// they start settled, and only their full rows still need relaxing. Returns the consumer
    /// to augment to and its distance (> 0).
    fn shortest_path(&mut self) -> Option<(usize, i64)> {
        let (m, k) = (self.m, self.k);
        let stamp = self.stamp;
        self.stack.clear();
        for i in 0..m {
            if self.seen_s[i] == stamp {
                self.dist_s[i] = 0;
                self.done_s[i] = true;
                self.stack.push(i);
            } else {
                self.dist_s[i] = INF;
                self.done_s[i] = false;
                self.parent_s[i] = NONE;
            }
        }
        self.open_t.clear();
        for j in 0..k {
            if self.seen_t[j] == stamp {
                self.dist_t[j] = 0;
            } else {
                self.dist_t[j] = INF;
                self.open_t.push(j);
            }
        }
        if let Some(j) = self.drain_stack(0) {
            return Some((j, 0));
        }
        loop {
            // Closest unsettled consumer.
            let mut best = INF;
            let mut at = NONE;
            for (pos, &j) in self.open_t.iter().enumerate() {
                let dj = self.dist_t[j];
                if dj < best {
                    best = dj;
                    at = pos;
                }
            }
            if at == NONE {
                return None;
            }
            let j = self.open_t.swap_remove(at);
            if self.demand[j] > 0 {
                return Some((j, best));
            }
            // Reverse arcs j -> i are tight, so their suppliers settle at this distance too.
            for idx in 0..self.flow_adj[j].len() {
                let i = self.flow_adj[j][idx];
                if !self.done_s[i] {
                    self.done_s[i] = true;
                    self.dist_s[i] = best;
                    self.parent_s[i] = j;
                    self.stack.push(i);
                }
            }
            if let Some(j) = self.drain_stack(best) {
                return Some((j, best));
            }
        }
    }

    /// Solves the problem loaded by `reset` + filling `supply`, `demand`, `cost`. Requires
    /// non-negative costs and sum(demand) <= sum(supply).
    fn solve(&mut self) -> i64 {
        let (m, k) = (self.m, self.k);
        if m == 0 || k == 0 {
            return 0;
        }

        // Start: supplier potentials 0, consumer potentials = cheapest incoming cost, so every
        // arc has reduced cost >= 0; then ship greedily along the tight (cheapest) arcs. This
        // already meets much of the demand when costs tie, as quantised tanh distances do.
        for j in 0..k {
            let mut cheapest = INF;
            for i in 0..m {
                cheapest = cheapest.min(self.cost[i * k + j]);
            }
            self.pot_t[j] = cheapest;
        }
        for j in 0..k {
            for i in 0..m {
                if self.demand[j] == 0 {
                    break;
                }
                if self.supply[i] > 0 && self.cost[i * k + j] == self.pot_t[j] {
                    let f = self.supply[i].min(self.demand[j]);
                    self.supply[i] -= f;
                    self.demand[j] -= f;
                    self.add_flow(i, j, f);
                }
            }
        }

        let mut remaining: i64 = self.demand.iter().sum();
        while remaining > 0 {
            // Most augmenting paths (especially for large n) have reduced length 0: find those
            // by a search over the tight arcs, which stay tight until the potentials change,
            // instead of a full Dijkstra over every row.
            let stop = if let Some(j) = self.tight_path() {
                j
            } else {
                let Some((stop, dist_stop)) = self.shortest_path() else {
                    // Unreachable for valid input (every supplier reaches every consumer and
                    // supply covers demand); stop rather than loop forever or panic.
                    break;
                };
                // Potentials: add min(dist, dist_stop); this keeps every residual reduced
                // cost >= 0 although unsettled nodes were never finalised.
                for i in 0..m {
                    self.pot_s[i] += self.dist_s[i].min(dist_stop);
                }
                for j in 0..k {
                    self.pot_t[j] += self.dist_t[j].min(dist_stop);
                }
                self.epoch += 1;
                stop
            };

            // Bottleneck along stop <- i <- j' <- ... <- S, then augment.
            let mut delta = self.demand[stop];
            let mut j = stop;
            loop {
                let i = self.parent_t[j];
                let p = self.parent_s[i];
                if p == NONE {
                    delta = delta.min(self.supply[i]);
                    break;
                }
                delta = delta.min(self.flow[p * m + i]);
                j = p;
            }
            self.demand[stop] -= delta;
            let mut j = stop;
            loop {
                let i = self.parent_t[j];
                self.add_flow(i, j, delta);
                let p = self.parent_s[i];
                if p == NONE {
                    self.supply[i] -= delta;
                    break;
                }
                self.add_flow(i, p, -delta);
                j = p;
            }
            remaining -= delta;
        }

        let mut total = 0i64;
        for j in 0..k {
            for &i in &self.flow_adj[j] {
                total += self.flow[j * m + i] * self.cost[i * k + j];
            }
        }
        total
    }
}
