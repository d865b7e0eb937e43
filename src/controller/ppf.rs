//! The prescribed performance function `rho(t)` of paper Eq. 3, in closed form
//! (`docs/controller.md`: the funnel).
//!
//! With `kappa = q1/q2` (the paper's `tau`) and `kappa lambda = rho0^kappa / T`, Eq. 3
//! `(rho0^kappa - kappa lambda t)^(1/kappa) + rho_T` reduces to
//! `rho(t) = rho0 (1 - t/T)^(1/kappa) + rho_T` for `t < T` and `rho_T` after, with
//! `rho0 = rho(0) - rho_T`. Its derivative is `rho_dot = -rho0/(kappa T) (1 - t/T)^(1/kappa - 1)`,
//! continuous at `T` because `1/kappa > 1`.

/// `rho(t)` of Eq. 3 with its constants precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerformanceFunction {
    /// `rho0 = rho(0) - rho_T`.
    rho0: f64,
    /// `rho_T`, the final width.
    rho_t: f64,
    /// `T`, s.
    t_converge: f64,
    /// `1/kappa - 1`, the exponent of `rho_dot`.
    exponent: f64,
    /// `rho0 / (kappa T)`, 1/s.
    rate: f64,
}

impl PerformanceFunction {
    /// From `rho(0)`, `rho_T`, `T` and `kappa = q1/q2` (validated by the caller:
    /// `rho(0) > rho_T > 0`, `T > 0`, `0 < kappa < 1`).
    pub fn new(rho_init: f64, rho_final: f64, t_converge: f64, q1: f64, q2: f64) -> Self {
        let kappa = q1 / q2;
        let rho0 = rho_init - rho_final;
        Self {
            rho0,
            rho_t: rho_final,
            t_converge,
            exponent: 1.0 / kappa - 1.0,
            rate: rho0 / (kappa * t_converge),
        }
    }

    /// `(rho(t), rho_dot(t))`. For `t < 0` the same formula continues (rho above `rho(0)`).
    pub fn eval(&self, t: f64) -> (f64, f64) {
        if t >= self.t_converge {
            return (self.rho_t, 0.0);
        }
        let s = 1.0 - t / self.t_converge;
        // s^(1/kappa - 1): one power gives both; the paper's kappa = 1/2 needs none.
        let p = if self.exponent == 1.0 {
            s
        } else {
            s.powf(self.exponent)
        };
        (self.rho0 * p * s + self.rho_t, -self.rate * p)
    }

    /// `rho_ddot(t)` (for the analytic `alpha_dot` of R31): `rho0/(kappa T^2) (1/kappa - 1)
    /// (1 - t/T)^(1/kappa - 2)` for `t < T`, 0 after (at `T` itself it jumps for `kappa = 1/2`).
    pub fn second_derivative(&self, t: f64) -> f64 {
        if t >= self.t_converge {
            return 0.0;
        }
        let s = 1.0 - t / self.t_converge;
        let p = if self.exponent == 1.0 {
            1.0
        } else {
            s.powf(self.exponent - 1.0)
        };
        self.rate * self.exponent * p / self.t_converge
    }
}

/// Eq. 3 as printed: `(rho0^kappa - kappa lambda t)^(1/kappa) + rho_T` for `t < T`, `rho_T`
/// after, with `T = rho0^kappa / (kappa lambda)`. Only for checking the closed form.
pub fn eq3(rho0: f64, rho_t: f64, kappa: f64, lambda: f64, t: f64) -> f64 {
    let base = rho0.powf(kappa) - kappa * lambda * t;
    if base <= 0.0 {
        rho_t
    } else {
        base.powf(1.0 / kappa) + rho_t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn closed_form_equals_eq3() {
        // Case 1, Case 2 and a generic kappa = 3/4 (q1 odd, q2 even) with other widths.
        for &(r0, rt, t_end, q1, q2) in &[
            (1.5, 0.5, 40.0, 1.0, 2.0),
            (1.2, 0.2, 40.0, 1.0, 2.0),
            (2.0, 0.3, 7.0, 3.0, 4.0),
            (0.9, 0.1, 3.0, 1.0, 4.0),
        ] {
            let f = PerformanceFunction::new(r0, rt, t_end, q1, q2);
            let (rho0, kappa) = (r0 - rt, q1 / q2);
            let lambda = rho0.powf(kappa) / (kappa * t_end);
            for k in 0..=120 {
                let t = k as f64 * t_end / 100.0;
                assert_relative_eq!(
                    f.eval(t).0,
                    eq3(rho0, rt, kappa, lambda, t),
                    epsilon = 1e-12
                );
            }
            assert_relative_eq!(f.eval(0.0).0, r0, epsilon = 1e-14);
            assert_eq!(f.eval(t_end), (rt, 0.0));
        }
    }

    #[test]
    fn rho_dot_is_the_derivative() {
        let f = PerformanceFunction::new(2.0, 0.3, 7.0, 3.0, 4.0);
        let h = 1e-6;
        for k in 0..70 {
            let t = 0.05 + k as f64 * 0.1;
            let fd = (f.eval(t + h).0 - f.eval(t - h).0) / (2.0 * h);
            assert_relative_eq!(f.eval(t).1, fd, epsilon = 1e-7);
        }
        for k in 0..70 {
            let t = 0.05 + k as f64 * 0.1;
            let fd = (f.eval(t + h).1 - f.eval(t - h).1) / (2.0 * h);
            assert_relative_eq!(
                f.second_derivative(t),
                fd,
                epsilon = 1e-6,
                max_relative = 1e-5
            );
        }
        let g = PerformanceFunction::new(1.5, 0.5, 40.0, 1.0, 2.0);
        for &t in &[0.3, 12.0, 39.0] {
            let fd = (g.eval(t + h).1 - g.eval(t - h).1) / (2.0 * h);
            assert_relative_eq!(g.second_derivative(t), fd, epsilon = 1e-8);
        }
        assert_eq!(g.second_derivative(40.0), 0.0);
        // Continuous at T (as (T - t)^(1/kappa - 1) = (T - t)^(1/3) here).
        assert!(f.eval(7.0 - 1e-9).1.abs() < 1e-3);
        assert!(f.eval(7.0 - 1e-12).1.abs() < f.eval(7.0 - 1e-9).1.abs());
    }
}
