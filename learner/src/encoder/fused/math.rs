//! The fused fit's elementwise kernels in f32, written branch-free so that the compiler
//! vectorises them: exp and log (Cephes' polynomials), ELU, and the CB-VAE's per-pixel loss
//! and its gradient with respect to the decoder's logits.

use aup_nets::cbvae::EPS;

const LOG2E: f32 = std::f32::consts::LOG2_E;
const LN2_HI: f32 = 0.693_359_4;
const LN2_LO: f32 = -2.121_944_4e-4;
const SQRT_HALF: f32 = std::f32::consts::FRAC_1_SQRT_2;
/// 1.5 * 2^23: adding and subtracting it rounds an f32 of magnitude below 2^22 to an integer
/// with plain additions, which vectorise on every x86-64 (`round` needs SSE4.1).
const ROUNDER: f32 = 12_582_912.0;

/// e^x to about 2 ulp for x in [-87.3, 88]; smaller x give the least normal, larger saturate.
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    let x = x.clamp(-87.336_54, 88.0);
    let n = (x * LOG2E + ROUNDER) - ROUNDER;
    let r = x - n * LN2_HI - n * LN2_LO;
    let p = 1.987_569_1e-4;
    let p = p * r + 1.398_199_9e-3;
    let p = p * r + 8.333_452e-3;
    let p = p * r + 4.166_579_6e-2;
    let p = p * r + 1.666_666_5e-1;
    let p = p * r + 0.5;
    let y = p * r * r + r + 1.0;
    // Wrapping, so that no overflow check stands in the way of vectorising (n is in range).
    let scale = f32::from_bits(((n as i32).wrapping_add(127) << 23) as u32);
    y * scale
}

/// ln x to about 1 ulp for positive normal x (x is floored at the least normal).
#[inline(always)]
pub fn ln(x: f32) -> f32 {
    let bits = x.max(f32::MIN_POSITIVE).to_bits() as i32;
    let e = ((bits >> 23) & 0xff).wrapping_sub(126);
    let m = f32::from_bits(((bits & 0x007f_ffff) | 0x3f00_0000) as u32);
    let small = m < SQRT_HALF;
    let e = e.wrapping_sub(small as i32) as f32;
    let m = if small { m + m } else { m } - 1.0;
    let z = m * m;
    let p = 7.037_683_6e-2;
    let p = p * m - 1.151_461e-1;
    let p = p * m + 1.167_699_9e-1;
    let p = p * m - 1.242_014_1e-1;
    let p = p * m + 1.424_932_3e-1;
    let p = p * m - 1.666_805_8e-1;
    let p = p * m + 2.000_071_4e-1;
    let p = p * m - 2.499_999_4e-1;
    let p = p * m + 3.333_333e-1;
    let y = p * m * z + e * LN2_LO - 0.5 * z;
    m + y + e * LN2_HI
}

/// ln(1 + u) for u >= 0, exact to rounding also where 1 + u rounds (the usual correction).
#[inline(always)]
pub fn ln_1p(u: f32) -> f32 {
    let w = 1.0 + u;
    ln(w) - ((w - 1.0) - u) / w
}

/// ELU with alpha 1.
#[inline(always)]
pub fn elu(a: f32) -> f32 {
    if a > 0.0 {
        a
    } else {
        exp(a) - 1.0
    }
}

/// ELU's derivative from its output `h` (exp(a) = h + 1 where a <= 0).
#[inline(always)]
pub fn elu_grad_from_output(h: f32) -> f32 {
    if h > 0.0 {
        1.0
    } else {
        h + 1.0
    }
}

pub(crate) use crate::vectorised::vectorised;

/// Applies ELU in place.
pub fn elu_in_place(values: &mut [f32]) {
    vectorised!(elu_in_place(values: &mut [f32]) -> () {
        for v in values {
            *v = elu(*v);
        }
    })
}

/// `grad *= ELU'(a)`, with ELU'(a) read from the layer's output `h`.
pub fn elu_backward(grad: &mut [f32], h: &[f32]) {
    vectorised!(elu_backward(grad: &mut [f32], h: &[f32]) -> () {
        for (g, &h) in grad.iter_mut().zip(h) {
            *g *= elu_grad_from_output(h);
        }
    })
}

/// u / tanh(u / 2) for u >= 0 (2 at u = 0): the continuous Bernoulli's normaliser C(lambda) as
/// a function of |logit|.
#[inline(always)]
fn c_of_logit(u: f32, e: f32) -> f32 {
    // Below 0.5 the closed form loses digits in 1 - e: the even series of 2 (u/2) coth(u/2).
    let s = u * u;
    let series = 2.0 + s * (1.0 / 6.0 + s * (-1.0 / 360.0 + s * (1.0 / 15_120.0 - s / 604_800.0)));
    let closed = u * (1.0 + e) / (1.0 - e).max(f32::MIN_POSITIVE);
    if u < 0.5 {
        series
    } else {
        closed
    }
}

/// d ln C / d|logit| = 1/u - 1/sinh(u) for u >= 0.
#[inline(always)]
fn d_ln_c_of_logit(u: f32, e: f32) -> f32 {
    // 1/u - csch(u) by its odd series below 1 (it converges like (u / pi)^2n), else directly.
    let s = u * u;
    let series = u
        * (1.0 / 6.0
            + s * (-7.0 / 360.0
                + s * (31.0 / 15_120.0
                    + s * (-127.0 / 604_800.0
                        + s * (2.133_604e-5 + s * (-2.163_347_4e-6 + s * 2.192_327e-7))))));
    let closed = 1.0 / u.max(f32::MIN_POSITIVE) - 2.0 * e / (1.0 - e * e).max(f32::MIN_POSITIVE);
    if u < 1.0 {
        series
    } else {
        closed
    }
}

/// The per-pixel loss of the release's CB-VAE objective and its derivative with respect to
/// the decoder's logit: binary cross-entropy of the target under lambda = sigmoid(logit) (logs
/// floored at -100, as PyTorch's BCE) minus log C(lambda), where lambda is clamped to
/// [EPS, 1 - EPS] and the Taylor form is used within EPS of 1/2, as in `aup_nets::cbvae`.
///
/// log C is computed from the logit (log(1 - l) - log l is exactly -logit), not from lambda:
/// the same function without the f32 cancellation that the closed form in lambda suffers near
/// lambda = 1/2, where an untrained decoder puts every pixel.
#[inline(always)]
pub fn cb_pixel(logit: f32, target: f32) -> (f32, f32) {
    let u = logit.abs();
    let e = exp(-u);
    let softplus_neg = ln_1p(e);
    let log_l = logit.min(0.0) - softplus_neg;
    let log_1ml = (-logit).min(0.0) - softplus_neg;
    let big = 1.0 / (1.0 + e);
    let small = e / (1.0 + e);
    let positive = logit >= 0.0;
    let lambda = if positive { big } else { small };
    let one_minus = if positive { small } else { big };

    let keep_l = log_l > -100.0;
    let keep_1ml = log_1ml > -100.0;
    let bce = -(target * log_l.max(-100.0) + (1.0 - target) * log_1ml.max(-100.0));
    let d_bce = if keep_l { -target * one_minus } else { 0.0 }
        + if keep_1ml {
            (1.0 - target) * lambda
        } else {
            0.0
        };

    let eps = EPS as f32;
    let clamped = lambda < eps || lambda > 1.0 - eps;
    let centred = 1.0 - 2.0 * lambda;
    let taylor = (lambda - 0.5).abs() < eps;
    let t2 = centred * centred / 3.0;
    let taylor_value = std::f32::consts::LN_2 + ln_1p(t2);
    let taylor_grad = (-4.0 / 3.0) * centred / (1.0 + t2) * lambda * one_minus;
    let closed_value = ln(c_of_logit(u, e));
    let closed_grad = if positive { 1.0 } else { -1.0 } * d_ln_c_of_logit(u, e);
    let (log_c, d_log_c) = if clamped {
        (log_c_at_eps(), 0.0)
    } else if taylor {
        (taylor_value, taylor_grad)
    } else {
        (closed_value, closed_grad)
    };
    (bce - log_c, d_bce - d_log_c)
}

/// log C at the clamp, EPS or 1 - EPS (the normaliser is symmetric about 1/2).
#[inline(always)]
fn log_c_at_eps() -> f32 {
    // Folded to a constant: the f64 reference at the clamp.
    const VALUE: f32 = 2.443_489_5;
    VALUE
}

/// The per-pixel loss over `logits` against `targets`: writes d loss / d logit into `grad` and
/// returns the sum in f64.
pub fn cb_loss(logits: &[f32], targets: &[f32], grad: &mut [f32], losses: &mut [f32]) -> f64 {
    vectorised!(cb_loss(logits: &[f32], targets: &[f32], grad: &mut [f32], losses: &mut [f32]) -> f64 {
        for (((&z, &x), g), l) in logits.iter().zip(targets).zip(grad.iter_mut()).zip(losses.iter_mut()) {
            let (value, d) = cb_pixel(z, x);
            *l = value;
            *g = d;
        }
        sum_f64(losses)
    })
}

/// A sum in eight f64 lanes (vectorised, the same order every time).
#[inline(always)]
pub fn sum_f64(values: &[f32]) -> f64 {
    let mut lanes = [0f64; 8];
    let mut chunks = values.chunks_exact(8);
    for chunk in &mut chunks {
        for (lane, &v) in lanes.iter_mut().zip(chunk) {
            *lane += v as f64;
        }
    }
    let tail: f64 = chunks.remainder().iter().map(|&v| v as f64).sum();
    lanes.iter().sum::<f64>() + tail
}

#[cfg(test)]
mod tests {
    use super::*;
    use aup_nets::cbvae::log_normaliser_f64;

    /// The clamp's log C in f64, which [`log_c_at_eps`] folds.
    fn log_c_at_eps_f64() -> f64 {
        log_normaliser_f64(EPS)
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-30)
    }

    #[test]
    fn exp_and_ln_agree_with_the_standard_library() {
        let mut worst: (f64, f64) = (0.0, 0.0);
        for i in 0..200_001 {
            let x = -87.0 + i as f32 * (175.0 / 200_000.0);
            let x = x.min(88.0);
            worst.0 = worst.0.max(rel(exp(x) as f64, (x as f64).exp()));
            let y = (x / 4.0).exp2() * 1.000_1;
            worst.1 = worst
                .1
                .max((ln(y) as f64 - (y as f64).ln()).abs() / (y as f64).ln().abs().max(1.0));
        }
        assert!(worst.0 < 3e-7, "exp: {}", worst.0);
        assert!(worst.1 < 2e-7, "ln: {}", worst.1);
        for u in [0.0f32, 1e-9, 1e-6, 1e-3, 0.1, 0.5, 1.0] {
            assert!(
                rel(ln_1p(u) as f64, (u as f64).ln_1p()) < 3e-7 || u == 0.0,
                "ln_1p({u})"
            );
        }
        assert_eq!(ln_1p(0.0), 0.0);
    }

    #[test]
    fn the_clamp_constant_is_the_reference_value() {
        assert!((log_c_at_eps() as f64 - log_c_at_eps_f64()).abs() < 1e-6);
    }

    /// The pixel loss in f64, as the release writes it (the reference); the logs of lambda
    /// and 1 - lambda come from the logit, since 1 - lambda rounds even in f64 far out.
    fn reference(logit: f64, x: f64) -> f64 {
        let l = 1.0 / (1.0 + (-logit).exp());
        let log_sigmoid = |z: f64| z.min(0.0) - (-z.abs()).exp().ln_1p();
        let log_l = log_sigmoid(logit).max(-100.0);
        let log_1ml = log_sigmoid(-logit).max(-100.0);
        -(x * log_l + (1.0 - x) * log_1ml) - log_normaliser_f64(l)
    }

    #[test]
    fn the_pixel_loss_and_gradient_match_an_f64_reference() {
        for &x in &[0.0, 0.3, 1.0] {
            for i in -3000..=3000 {
                let z = i as f64 * 0.01 + 0.003;
                let (value, grad) = cb_pixel(z as f32, x as f32);
                let want = reference(z, x);
                assert!(
                    (value as f64 - want).abs() < 1e-5 + 2e-6 * want.abs(),
                    "loss at z={z} x={x}: {value} vs {want}"
                );
                // Central differences in f64 (away from the clamp's kinks).
                let lam = 1.0 / (1.0 + (-z).exp());
                if lam > 2e-5 && lam < 1.0 - 2e-5 {
                    let h = 1e-5;
                    let fd = (reference(z + h, x) - reference(z - h, x)) / (2.0 * h);
                    assert!(
                        (grad as f64 - fd).abs() < 2e-5 * fd.abs().max(1.0),
                        "grad at z={z} x={x}: {grad} vs {fd}"
                    );
                }
            }
        }
        // Far out, the logs are floored and the gradient of the floored term vanishes.
        let (value, grad) = cb_pixel(-150.0, 1.0);
        assert!(
            (value as f64 - (100.0 - log_c_at_eps_f64())).abs() < 1e-4,
            "{value}"
        );
        assert_eq!(grad, 0.0);
    }
}
