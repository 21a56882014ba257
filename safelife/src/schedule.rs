//! Piecewise-linear schedules over training steps (SafeLife's `LinearSchedule`).

/// A schedule through knots `(t, y)`, linear between them and constant outside.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearSchedule {
    /// Step knots, increasing.
    pub t: Vec<f64>,
    /// Values at the knots.
    pub y: Vec<f64>,
}

/// Errors in a schedule's knots.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ScheduleError {
    /// The knot lists are empty or differ in length.
    #[error("a schedule needs as many values as steps, and at least one of each (got {t} steps, {y} values)")]
    Knots {
        /// Number of step knots.
        t: usize,
        /// Number of values.
        y: usize,
    },
    /// Steps are not increasing, or a knot is not finite.
    #[error("schedule steps must be finite and increasing, and values finite: {0:?}")]
    Order(Vec<f64>),
}

impl LinearSchedule {
    /// A schedule through the given knots.
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Result<Self, ScheduleError> {
        if t.is_empty() || t.len() != y.len() {
            return Err(ScheduleError::Knots {
                t: t.len(),
                y: y.len(),
            });
        }
        let increasing = t.windows(2).all(|w| w[0] < w[1]);
        if !increasing || !t.iter().chain(&y).all(|v| v.is_finite()) {
            return Err(ScheduleError::Order(t));
        }
        Ok(LinearSchedule { t, y })
    }

    /// A constant schedule.
    pub fn constant(value: f64) -> Self {
        LinearSchedule {
            t: vec![0.0],
            y: vec![value],
        }
    }

    /// A ramp from `y0` at step `t0` to `y1` at step `t1`.
    pub fn ramp(t0: f64, t1: f64, y0: f64, y1: f64) -> Self {
        LinearSchedule {
            t: vec![t0, t1],
            y: vec![y0, y1],
        }
    }

    /// The value at training step `step` (numpy `interp`).
    pub fn value(&self, step: f64) -> f64 {
        let n = self.t.len();
        if step <= self.t[0] {
            return self.y[0];
        }
        if step >= self.t[n - 1] {
            return self.y[n - 1];
        }
        let k = self.t.partition_point(|&t| t <= step);
        let (t0, t1, y0, y1) = (self.t[k - 1], self.t[k], self.y[k - 1], self.y[k]);
        y0 + (y1 - y0) * (step - t0) / (t1 - t0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_clamps() {
        let s = LinearSchedule::ramp(5e5, 2e6, 0.001, 1.0);
        assert_eq!(s.value(0.0), 0.001);
        assert_eq!(s.value(3e6), 1.0);
        assert!((s.value(1.25e6) - (0.001 + 0.999 * 0.5)).abs() < 1e-12);
        assert_eq!(LinearSchedule::constant(2.0).value(1e9), 2.0);
        assert!(LinearSchedule::new(vec![1.0, 0.0], vec![0.0, 1.0]).is_err());
        assert!(LinearSchedule::new(vec![], vec![]).is_err());
    }
}
