//! The command filter of paper Eqs. 12 and 20: Levant's second-order sliding-mode
//! (super-twisting) differentiator, per axis,
//!
//! ```text
//! x_dot = -r_a |x - f|^(1/2) sign(x - f) + w,   w_dot = -r_b sign(w - x_dot) = -r_b sign(x - f)
//! ```
//!
//! (`r_a, r_b` = `r3, r4` for the first filter, `r5, r6` for the second; `sign(w - x_dot)` equals
//! `sign(x - f)` identically and is computed as the latter, which rounding cannot flip).
//!
//! Discretisation, **semi-implicit Euler** with the input held over the step: the continuous
//! term is taken at the new state, `y = x_new - f` solves `y = y0 - h r_a |y|^(1/2) sign(y)`
//! with `y0 = x - f + h w` (a quadratic in `|y|^(1/2)`, solved in closed form with the same
//! sign as `y0`); then `w_new = w - h r_b sign(y)`. Why not explicit Euler: the
//! square root has an infinite slope at `x = f`, so the explicit step overshoots `f` whenever
//! `|x - f| < (h r_a / 2)^2` and chatters there; the implicit step lands on `f` instead, is
//! stable for any `h`, and costs one square root more. The reported derivative is
//! `(x_new - x)/h`, so the output is exactly the sum of its derivative over the steps (what the
//! compensators of Eqs. 15 and 22 assume). The discontinuous term stays explicit: its
//! chattering, `h r_b` in `w`, is the method's own `O(h)` accuracy of the derivative.
use crate::marine::Vector6;
use serde::{Deserialize, Serialize};

/// `sign(x)` with `sign(0) = 0` (`f64::signum` gives 1 at 0).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// One semi-implicit step of `x_dot = u - k_a |x - f|^(1/2) sign(x - f) + w`,
/// `w_dot = -k_b sign(x - f)` over `h` with `f`, `u` held: returns `(x_dot, w_dot)` such that
/// `x_new = x + h x_dot`, `w_new = w + h w_dot`. `u` is a known rate (0 for the filter; the
/// model term for the observer).
#[inline]
pub fn super_twisting(x: f64, w: f64, f: f64, u: f64, k_a: f64, k_b: f64, h: f64) -> (f64, f64) {
    let y0 = x - f + h * (u + w);
    let a = h * k_a;
    // sqrt|y| = (-a + sqrt(a^2 + 4|y0|)) / 2, written without cancellation.
    let root = 2.0 * y0.abs() / (a + (a * a + 4.0 * y0.abs()).sqrt());
    let s = sign(y0);
    let x_dot = u + w - k_a * root * s;
    (x_dot, -k_b * s)
}

/// The rates of a filter's two states over one step (what [`CommandFilter::apply`] applies).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilterRates {
    /// `x_dot`: the derivative of the output (`alpha_f_dot` or `tau_ac_dot`).
    pub x_dot: Vector6,
    /// `w_dot`: the derivative of the second state.
    pub w_dot: Vector6,
}

impl FilterRates {
    /// Both rates zero (a filter that does not move).
    pub fn zero() -> Self {
        Self {
            x_dot: Vector6::zeros(),
            w_dot: Vector6::zeros(),
        }
    }
}

/// A six-axis command filter (state `x` = filtered signal, `w` = derivative estimate).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CommandFilter {
    /// Gain of the square-root term (`r3` or `r5`).
    pub r_a: f64,
    /// Gain of the sign term (`r4` or `r6`).
    pub r_b: f64,
    /// Fixed inner step, s.
    pub inner_step: f64,
    /// Output `x` (`alpha_f` or `tau_ac`).
    pub x: [f64; 6],
    /// Second state `w` (`w1` or `tau2`).
    pub w: [f64; 6],
}

impl CommandFilter {
    /// A filter at rest on `x0` (`w = 0`): no start-up jump.
    pub fn new(r_a: f64, r_b: f64, inner_step: f64, x0: &Vector6) -> Self {
        Self {
            r_a,
            r_b,
            inner_step,
            x: (*x0).into(),
            w: [0.0; 6],
        }
    }

    /// The output `x`.
    pub fn output(&self) -> Vector6 {
        Vector6::from(self.x)
    }

    /// The rates of one step of size `h` towards `input` (state unchanged).
    pub fn rates(&self, input: &Vector6, h: f64) -> FilterRates {
        let mut r = FilterRates::zero();
        for i in 0..6 {
            (r.x_dot[i], r.w_dot[i]) =
                super_twisting(self.x[i], self.w[i], input[i], 0.0, self.r_a, self.r_b, h);
        }
        r
    }

    /// Applies rates from [`Self::rates`] over `h`.
    pub fn apply(&mut self, rates: &FilterRates, h: f64) {
        for i in 0..6 {
            self.x[i] += h * rates.x_dot[i];
            self.w[i] += h * rates.w_dot[i];
        }
    }

    /// Integrates over `dt` with the fixed inner step (the last one shortened), `input` held;
    /// returns the output and its derivative over the last inner step.
    pub fn step(&mut self, input: &Vector6, dt: f64) -> (Vector6, Vector6) {
        let mut x_dot = Vector6::zeros();
        let mut done = 0.0;
        while done < dt {
            let h = self.inner_step.min(dt - done);
            let r = self.rates(input, h);
            self.apply(&r, h);
            x_dot = r.x_dot;
            done = if dt - done - h < 1e-12 * dt {
                dt
            } else {
                done + h
            };
        }
        (self.output(), x_dot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn tracks_a_sine_and_its_derivative() {
        // f = sin 2t + 0.1 sin 6t (|f'| <= 2.6, |f''| <= 7.6 < r4) through the first filter with
        // Case 1's gains, sampled every 1 ms and held (the controller's inner step).
        let (h, r3, r4) = (1e-3, 5.0, 10.0);
        let f = |t: f64| {
            (
                1.0 * (2.0 * t).sin() + 0.1 * (6.0 * t).sin(),
                2.0 * (2.0 * t).cos() + 0.6 * (6.0 * t).cos(),
            )
        };
        let mut filt = CommandFilter::new(r3, r4, h, &Vector6::repeat(f(0.0).0));
        let (mut err_held, mut err_x, mut err_d) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..20_000 {
            let t = k as f64 * h;
            let (x, xd) = filt.step(&Vector6::repeat(f(t).0), h);
            if t >= 3.0 {
                // Against the sample it was given, against the signal at the step's end, and the
                // step's derivative against f' at the step's midpoint.
                err_held = err_held.max((x[0] - f(t).0).abs());
                err_x = err_x.max((x[0] - f(t + h).0).abs());
                err_d = err_d.max((xd[0] - f(t + 0.5 * h).1).abs());
            }
            assert_eq!(x[0], x[5]);
        }
        println!("sine: vs sample {err_held:.3e}, vs signal {err_x:.3e}, derivative {err_d:.3e}");
        // Stated bounds (measured 4.4e-6, 2.60e-3, 1.01e-2): the output is within O(r4 h^2) = 1e-5
        // of the sample it holds, hence within h max|f'| + 1e-5 = 2.61e-3 of the moving signal;
        // the derivative is within O(r4 h) = 1e-2 of f' (the chattering of w), bound 1.5e-2.
        assert!(err_held < 1e-5, "error against the sample {err_held}");
        assert!(err_x < 2.7e-3, "output error {err_x}");
        assert!(err_d < 1.5e-2, "derivative error {err_d}");
    }

    #[test]
    fn converges_in_finite_time_to_a_constant_and_rests_there() {
        let mut filt = CommandFilter::new(5.0, 10.0, 1e-3, &Vector6::zeros());
        let target = Vector6::new(1.0, -2.0, 0.5, 0.0, 3.0, -0.1);
        let (x, xd) = filt.step(&target, 6.0);
        // Within O(r4 h^2) of the target.
        assert_relative_eq!(x, target, epsilon = 1e-5);
        assert!(xd.amax() < 2e-2, "{xd}");
        assert!(filt.w.iter().all(|w| w.abs() <= 2e-2));
    }

    #[test]
    fn shortened_last_step_and_exact_sum() {
        let mut a = CommandFilter::new(5.0, 10.0, 1e-3, &Vector6::zeros());
        let x0 = a.output();
        let input = Vector6::repeat(0.3);
        let (x, xd) = a.step(&input, 2.5e-3);
        // Steps 1 ms, 1 ms, 0.5 ms: the same as doing them by hand.
        let mut b = CommandFilter::new(5.0, 10.0, 1e-3, &x0);
        for h in [1e-3, 1e-3, 0.5e-3] {
            let r = b.rates(&input, h);
            b.apply(&r, h);
        }
        assert_eq!(a, b);
        assert!(x[0] > 0.0 && xd[0] > 0.0);
    }

    #[test]
    fn sign_of_zero_is_zero() {
        assert_eq!(
            (sign(0.0), sign(-0.0), sign(2.0), sign(-1e-300)),
            (0.0, 0.0, 1.0, -1.0)
        );
        assert_eq!(
            super_twisting(1.0, 0.0, 1.0, 0.0, 5.0, 10.0, 1e-3),
            (0.0, 0.0)
        );
    }
}
