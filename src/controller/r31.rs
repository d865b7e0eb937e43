//! Comparison method R31 (ref. 31 of the paper, doi 10.3390/jmse11112119), **reconstructed from the
//! paper's description** (Section 2.1, Section 3.1.2 and Fig. 2b; `docs/controller.md`: comparison
//! methods): region tracking in the error transformation (a nonlinear map that shrinks the error
//! and is zero inside the band), the performance constraint through a barrier Lyapunov function on
//! the transformed error, backstepping, no command filters. Per axis (`sigma = sign(e)`, `a = |e| -
//! theta_t rho`):
//!
//! ```text
//! z = sigma a^2 / (2 rho)  for a > 0,   z = 0  inside the band |e| <= theta_t rho           (R31.1)
//! z_e = dz/de = a / rho,   z_t = dz/dt = -sigma a rho_dot (2 theta_t rho + a) / (2 rho^2)    (R31.2)
//! k_b = (1 - theta_t)^2 rho / 2   (= |z| at |e| = rho: |z| < k_b  <=>  |e| < rho)           (R31.3)
//! V1 = 1/2 sum log(k_b^2 / (k_b^2 - z_i^2))   (time-varying barrier, Tee et al. 2009)       (R31.4)
//! V1_dot = sum z (z_dot - z k_b_dot / k_b) / (k_b^2 - z^2),   k_b_dot / k_b = rho_dot / rho
//! alpha = J^-1 [eta_d_dot + w],  w = (-k1 z + z rho_dot/rho - z_t) / z_e
//!                                  = e rho_dot / rho - (k1/2) sigma max(a, 0)               (R31.5)
//!   (finite and continuous through the band; inside it the limit e rho_dot / rho)
//!   =>  z_dot = -k1 z + z k_b_dot / k_b + z_e (J z2)
//! beta = z z_e / (k_b^2 - z^2)   (= dV1/dz dz/de),   z2 = nu - alpha                         (R31.6)
//! alpha_dot = J^-1 [eta_d_ddot + w_e (J nu - eta_d_dot) + w_t] + (d/dt J^-1) [eta_d_dot + w]  (R31.7)
//!   w_e = rho_dot/rho - (k1/2) [a > 0],   w_t = e (rho_ddot rho - rho_dot^2)/rho^2 + (k1/2) sigma theta_t rho_dot [a > 0]
//! tau = M (-J^T beta - k2 z2 + alpha_dot) + F - d_hat                                        (R31.8)
//! V2 = V1 + 1/2 z2^T z2,   V2_dot = -k1 sum z^2/(k_b^2 - z^2) - k2 |z2|^2 + z2^T M^-1 (d - d_hat)
//! u = E+ tau                                                                                 (R31.9)
//! ```
//!
//! `alpha_dot` (R31.7) is analytic: the partial derivatives of `w`, the reference's second
//! derivative, `rho_ddot`, and `e_dot` from the measured `nu`; `d/dt J^-1` is the derivative of
//! the analytic `J^-1` along `eta_dot = J nu` (a central difference of the exact function over
//! `1e-4 s`, not a difference of measurements). `F`, `d_hat` (the disturbance observer) and
//! `E+` are the proposed method's. `k1`, `k2` are the case's values.

use super::law_api::{Comparison, Context, Eval, Held, Law};
use super::reference::tracking_error;
use super::state::ControllerState;
use crate::marine::Vector6;

/// Largest `|z| / k_b` used: beyond the funnel boundary `z` is clamped here (finite barrier).
pub const Z_MAX: f64 = 1.0 - 1e-6;

/// The barrier (R31.4) of one axis: `(V, dV/dz, dV/dk_b)`, for `|z| < k_b`.
pub fn barrier(z: f64, kb: f64) -> (f64, f64, f64) {
    let d = kb * kb - z * z;
    (0.5 * (kb * kb / d).ln(), z / d, -z * z / (kb * d))
}

/// One axis transformed at one instant, with what the law needs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Shrunk {
    /// `z` of (R31.1) (not clamped).
    pub z: f64,
    /// `dz/de`.
    pub z_e: f64,
    /// `dz/dt` (through `rho`).
    pub z_t: f64,
    /// `k_b` of (R31.3).
    pub kb: f64,
    /// `beta` of (R31.6), with `|z|` clamped to `Z_MAX k_b`.
    pub beta: f64,
    /// `w` of (R31.5).
    pub w: f64,
    /// `dw/de`.
    pub w_e: f64,
    /// `dw/dt`.
    pub w_t: f64,
    /// `|e| >= rho`.
    pub outside: bool,
}

/// The transformation with its constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shrink {
    /// Allowed error `theta_t`.
    pub theta_t: f64,
    /// `k1` of (R31.5).
    pub k1: f64,
}

impl Shrink {
    /// From `theta_t` in (0, 1) and `k1 > 0`.
    pub fn new(theta_t: f64, k1: f64) -> Self {
        Self { theta_t, k1 }
    }

    /// `e` against `rho`, `rho_dot`, `rho_ddot`.
    pub fn apply(&self, e: f64, rho: f64, rho_dot: f64, rho_ddot: f64) -> Shrunk {
        let kb = 0.5 * (1.0 - self.theta_t).powi(2) * rho;
        let outside = e.is_nan() || e.abs() >= rho;
        let lr = rho_dot / rho;
        let w = e * lr;
        let w_e = lr;
        let w_t = e * (rho_ddot * rho - rho_dot * rho_dot) / (rho * rho);
        let a = e.abs() - self.theta_t * rho;
        if a.is_nan() || a <= 0.0 {
            return Shrunk {
                kb,
                w,
                w_e,
                w_t,
                outside,
                ..Default::default()
            };
        }
        let sigma = e.signum();
        let z = sigma * a * a / (2.0 * rho);
        let z_e = a / rho;
        let z_t = -sigma * a * rho_dot * (2.0 * self.theta_t * rho + a) / (2.0 * rho * rho);
        let zc = z.clamp(-Z_MAX * kb, Z_MAX * kb);
        let beta = barrier(zc, kb).1 * z_e;
        let hk = 0.5 * self.k1;
        Shrunk {
            z,
            z_e,
            z_t,
            kb,
            beta,
            w: w - hk * sigma * a,
            w_e: w_e - hk,
            w_t: w_t + hk * sigma * self.theta_t * rho_dot,
            outside,
        }
    }
}

/// The law of R31 on the engine's pieces (nominal model, observer, unfiltered tail).
impl Law for Shrink {
    /// R31's law (Eqs. R31.1-R31.9): shrinking transformation zero in
    /// the band, time-varying log barrier, backstepping with the analytic `alpha_dot`, observer.
    fn eval(&self, c: &Context, st: &ControllerState, t: f64, held: &Held, _h: f64) -> Eval {
        let p = c.params;
        let (eta_d, eta_d_dot) = held.reference.at(t);
        let e = tracking_error(&held.eta, &eta_d);
        let (rho, rho_dot) = c.ppf.eval(t);
        let rho_ddot = c.ppf.second_derivative(t);
        let (mut z, mut beta, mut w, mut w_e, mut w_t) = (
            Vector6::zeros(),
            Vector6::zeros(),
            Vector6::zeros(),
            Vector6::zeros(),
            Vector6::zeros(),
        );
        let mut outside = None;
        for i in 0..6 {
            let x = self.apply(e[i], rho, rho_dot, rho_ddot);
            if x.outside && outside.is_none() {
                outside = Some(i);
            }
            (z[i], beta[i], w[i], w_e[i], w_t[i]) = (x.z, x.beta, x.w, x.w_e, x.w_t);
        }
        // (R31.5), (R31.7).
        let v = eta_d_dot + w;
        let alpha = held.j_inv_mul(&v);
        let e_dot = held.eta_dot - eta_d_dot;
        let alpha_dot = held
            .j_inv_mul(&(held.reference.ddot_at(t) + w_e.component_mul(&e_dot) + w_t))
            + held.j_inv_dot * v;
        let z2 = held.nu - alpha;
        // (R31.8).
        let mut inner = -(held.j_tr_mul(&beta)) - p.k2 * z2 + alpha_dot;
        if c.observer {
            inner -= Vector6::from(st.observer.s1);
        }
        let tau_c = c.model.m_mul.mul(&inner) + held.f;
        c.comparison(
            t,
            held,
            Comparison {
                e,
                rho,
                transformed: z,
                outside,
                alpha,
                tau_c,
                adapt_rate: Vector6::zeros(),
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::ppf::PerformanceFunction;
    use approx::assert_relative_eq;

    #[test]
    fn barrier_derivatives_by_finite_differences() {
        for &(z, kb) in &[
            (0.0, 0.2),
            (0.05, 0.16),
            (-0.12, 0.16),
            (0.159, 0.16),
            (-0.3, 1.0),
        ] {
            let (v, v_z, v_k) = barrier(z, kb);
            let h = 1e-8;
            assert_relative_eq!(
                v_z,
                (barrier(z + h, kb).0 - barrier(z - h, kb).0) / (2.0 * h),
                max_relative = 1e-5,
                epsilon = 1e-7
            );
            assert_relative_eq!(
                v_k,
                (barrier(z, kb + h).0 - barrier(z, kb - h).0) / (2.0 * h),
                max_relative = 1e-5,
                epsilon = 1e-7
            );
            assert!(v >= 0.0);
        }
        assert_eq!(barrier(0.0, 0.3), (0.0, 0.0, -0.0));
    }

    #[test]
    fn transformation_derivatives_by_finite_differences() {
        let ppf = PerformanceFunction::new(1.5, 0.5, 40.0, 1.0, 2.0);
        let sh = Shrink::new(0.2, 1.2);
        let at = |e: f64, t: f64| {
            let (rho, rho_dot) = ppf.eval(t);
            sh.apply(e, rho, rho_dot, ppf.second_derivative(t))
        };
        let (mut n_in, mut n_out) = (0, 0);
        for k in 0..400 {
            let t = 0.5 + 0.0973 * k as f64;
            let rho = ppf.eval(t).0;
            let ratio = -0.97 + 1.94 * ((k * 37 % 400) as f64 + 0.5) / 400.0;
            let e = ratio * rho;
            let x = at(e, t);
            // Stay away from the kink at the band edge for the differences.
            if (e.abs() - 0.2 * rho).abs() < 1e-4 {
                continue;
            }
            let (he, ht) = (1e-7, 1e-6);
            let fd_e = |f: fn(&Shrunk) -> f64| (f(&at(e + he, t)) - f(&at(e - he, t))) / (2.0 * he);
            let fd_t = |f: fn(&Shrunk) -> f64| (f(&at(e, t + ht)) - f(&at(e, t - ht))) / (2.0 * ht);
            assert_relative_eq!(x.z_e, fd_e(|s| s.z), epsilon = 1e-7, max_relative = 1e-5);
            assert_relative_eq!(x.z_t, fd_t(|s| s.z), epsilon = 1e-7, max_relative = 1e-4);
            assert_relative_eq!(x.w_e, fd_e(|s| s.w), epsilon = 1e-7, max_relative = 1e-5);
            assert_relative_eq!(x.w_t, fd_t(|s| s.w), epsilon = 1e-7, max_relative = 1e-4);
            let (rho, rho_dot) = ppf.eval(t);
            if x.z != 0.0 {
                n_out += 1;
                // (R31.5): with e_dot = w, z_dot = -k1 z + z k_b_dot / k_b.
                assert_relative_eq!(
                    x.z_e * x.w + x.z_t,
                    -1.2 * x.z + x.z * rho_dot / rho,
                    max_relative = 1e-10,
                    epsilon = 1e-14
                );
                assert_relative_eq!(x.beta, barrier(x.z, x.kb).1 * x.z_e, max_relative = 1e-12);
                // The shrunk error is smaller than the error and below k_b inside the funnel.
                assert!(x.z.abs() < e.abs() && x.z.abs() < x.kb && x.z.signum() == e.signum());
            } else {
                n_in += 1;
                assert_eq!((x.z_e, x.beta), (0.0, 0.0));
            }
            assert!(!x.outside);
        }
        assert!(n_in > 50 && n_out > 200, "{n_in} {n_out}");
        // k_b is |z| on the boundary.
        let b = sh.apply(0.7, 0.7, -0.01, 0.0);
        assert!(b.outside && b.beta.is_finite() && b.beta > 0.0);
        assert_relative_eq!(b.z, b.kb, max_relative = 1e-12);
        // w is continuous at the band edge.
        let (lo, hi) = (
            sh.apply(0.1 - 1e-9, 0.5, -0.02, 0.001),
            sh.apply(0.1 + 1e-9, 0.5, -0.02, 0.001),
        );
        assert_relative_eq!(lo.w, hi.w, epsilon = 1e-8);
    }
}
