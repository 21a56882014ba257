//! Adam's update, elementwise and vectorised, exactly as burn's `Adam` computes it: the one
//! optimiser step of every fused CPU path (the CB-VAE fit, PPO).

/// Adam's constants and the step's bias corrections, as burn's Adam computes them.
#[derive(Clone, Copy, Debug)]
pub struct AdamStep {
    /// Step size.
    pub lr: f32,
    /// First-moment decay.
    pub beta_1: f32,
    /// Second-moment decay.
    pub beta_2: f32,
    /// sqrt(1 - beta_2^t) / (1 - beta_1^t).
    pub combined: f32,
    /// epsilon * sqrt(1 - beta_2^t).
    pub eps_scaled: f32,
}

impl AdamStep {
    /// The constants of step `time` (1 for the first).
    pub fn new(lr: f64, beta_1: f32, beta_2: f32, epsilon: f32, time: i32) -> Self {
        let bc2_sqrt = (1.0 - beta_2.powi(time)).sqrt();
        AdamStep {
            lr: lr as f32,
            beta_1,
            beta_2,
            combined: bc2_sqrt / (1.0 - beta_1.powi(time)),
            eps_scaled: epsilon * bc2_sqrt,
        }
    }

    /// One Adam update of `w` with moments `m`, `v` and gradient `g`, elementwise.
    pub fn apply(&self, w: &mut [f32], m: &mut [f32], v: &mut [f32], g: &[f32]) {
        let step = *self;
        crate::vectorised::vectorised!(apply(step: AdamStep, w: &mut [f32], m: &mut [f32], v: &mut [f32], g: &[f32]) -> () {
            let (b1, b2) = (step.beta_1, step.beta_2);
            let (f1, f2) = (1.0 - b1, 1.0 - b2);
            for (((w, m), v), &g) in w.iter_mut().zip(m.iter_mut()).zip(v.iter_mut()).zip(g) {
                *m = *m * b1 + g * f1;
                *v = *v * b2 + g * g * f2;
                let delta = *m * step.combined / (v.sqrt() + step.eps_scaled);
                *w -= delta * step.lr;
            }
        })
    }
}
