//! Comparison method R28 (ref. 28 of the paper, doi 10.3390/jmse11112119), **reconstructed from the
//! paper's description** (Section 2.1, Section 3.1.2 and Fig. 2a; `docs/controller.md`: comparison
//! methods): prescribed performance in the error transformation, region tracking through a
//! piecewise (dead-band) Lyapunov function, adaptive backstepping, the control law sent to the
//! thrusters unfiltered. Per axis, with the symmetric funnel (`delta = 1`, the cases' setting):
//!
//! ```text
//! xi = e / rho,   eps = artanh(xi),   b = artanh(theta_t)                                  (R28.1)
//! s = sign(eps) (|eps| - b)  for |eps| > b,   s = 0  inside the band                        (R28.2)
//! s_dot = g (e_dot - e rho_dot / rho) outside the band,   g = 1 / (rho (1 - xi^2))          (R28.3)
//! V1 = 1/2 sum s_i^2            (piecewise: zero inside the band)                             (R28.4)
//! alpha = J^-1 [eta_d_dot + e rho_dot / rho - k1 s / g]   =>  s_dot = -k1 s + g (J z2)      (R28.5)
//! z2 = nu - alpha,   alpha_dot = (alpha(t) - alpha(t_prev)) / (t - t_prev)                  (R28.6)
//! tau = M (-J^T (g s) - k2 z2 + alpha_dot - theta_hat) + F                                  (R28.7)
//! theta_hat_dot = gamma (z2 - sigma_a theta_hat),  gamma = omega_a^2                        (R28.8)
//!   (adaptive estimate of M^-1 d with sigma-modification)
//! V2 = V1 + 1/2 z2^T z2 + 1/(2 gamma) theta_tilde^T theta_tilde,  theta_tilde = M^-1 d - theta_hat
//! V2_dot = -k1 |s|^2 - k2 |z2|^2 + sigma_a theta_tilde^T theta_hat  (d constant, alpha_dot exact)
//! u = E+ tau                                                                                (R28.9)
//! ```
//!
//! `k1`, `k2` have the meaning they have in the proposed method (the rates of the transformed
//! error and of the velocity error), and are the case's values. The virtual control's
//! derivative (R28.6) is the difference over the sample time (the communication step) of the
//! values computed from the noisy measurements: there is no filter to supply it. `F` is the
//! nominal model's (shared with the proposed method), and `M^-1 d` is estimated by the adaptive
//! law (R28.8) instead of the proposed method's observer; `omega_a = adapt_omega` (default
//! `k2/2`, the loop `z2_dot = -k2 z2 + theta_tilde`, `theta_tilde_dot = -gamma z2` critically
//! damped) and `sigma_a = adapt_sigma` (default 0.01 s) are its only new gains.
use super::law_api::{Comparison, Context, Eval, Held, Law};
use super::reference::tracking_error;
use super::state::ControllerState;
use super::transform::THETA_MAX;
use crate::marine::Vector6;

/// The dead-band error of one axis at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeadBandError {
    /// `xi = e / rho`, clamped to `|xi| <= THETA_MAX`.
    pub xi: f64,
    /// `s` of (R28.2).
    pub s: f64,
    /// `g = d eps / d e = 1 / (rho (1 - xi^2))`.
    pub g: f64,
    /// `d s / d e`: `g` outside the band, 0 inside.
    pub ds_de: f64,
    /// `s / g = s rho (1 - xi^2)`, finite everywhere.
    pub s_over_g: f64,
    /// `|e| >= rho`: the funnel boundary is reached.
    pub outside: bool,
}

/// The transformation (R28.1, R28.2) with `b = artanh(theta_t)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeadBand {
    /// `b = artanh(theta_t)`.
    pub b: f64,
}

impl DeadBand {
    /// From the allowed error `theta_t` in (0, 1).
    pub fn new(theta_t: f64) -> Self {
        Self { b: theta_t.atanh() }
    }

    /// `s` and its derivatives for the error `e` against the funnel `rho`.
    pub fn apply(&self, e: f64, rho: f64) -> DeadBandError {
        let raw = e / rho;
        let outside = raw.is_nan() || raw.abs() >= 1.0;
        let xi = raw.clamp(-THETA_MAX, THETA_MAX);
        let one_minus = 1.0 - xi * xi;
        let g = 1.0 / (rho * one_minus);
        // artanh as in transform.rs: exactly odd and finite for |xi| <= THETA_MAX.
        let a = xi.abs();
        let eps_abs = 0.5 * (2.0 * a / (1.0 - a)).ln_1p();
        let excess = eps_abs - self.b;
        if excess.is_nan() || excess <= 0.0 {
            return DeadBandError {
                xi,
                g,
                outside,
                ..Default::default()
            };
        }
        let s = excess.copysign(xi);
        DeadBandError {
            xi,
            s,
            g,
            ds_de: g,
            s_over_g: s * rho * one_minus,
            outside,
        }
    }
}

/// The law of R28 on the engine's pieces (nominal model, secant, unfiltered tail).
impl Law for DeadBand {
    /// R28's law (Eqs. R28.1-R28.9): dead-band error of `artanh(e/rho)`,
    /// adaptive backstepping, `alpha_dot` by the secant over the sample time, unfiltered.
    fn eval(&self, c: &Context, st: &ControllerState, t: f64, held: &Held, _h: f64) -> Eval {
        let p = c.params;
        let (eta_d, eta_d_dot) = held.reference.at(t);
        let e = tracking_error(&held.eta, &eta_d);
        let (rho, rho_dot) = c.ppf.eval(t);
        let (mut s, mut gs, mut v) = (Vector6::zeros(), Vector6::zeros(), Vector6::zeros());
        let mut outside = None;
        for i in 0..6 {
            let x = self.apply(e[i], rho);
            if x.outside && outside.is_none() {
                outside = Some(i);
            }
            s[i] = x.s;
            gs[i] = x.g * x.s;
            // (R28.5) before J^-1.
            v[i] = eta_d_dot[i] + e[i] * rho_dot / rho - p.k1 * x.s_over_g;
        }
        let alpha = held.j_inv_mul(&v);
        let alpha_dot = c.secant(st, t, &alpha);
        let theta = Vector6::from(st.adapt);
        let z2 = held.nu - alpha;
        // (R28.7), (R28.8).
        let tau_c = c
            .model
            .m_mul
            .mul(&(-(held.j_tr_mul(&gs)) - p.k2 * z2 + alpha_dot - theta))
            + held.f;
        let adapt_rate = (p.adapt_omega * p.adapt_omega) * (z2 - p.adapt_sigma * theta);
        c.comparison(
            t,
            held,
            Comparison {
                e,
                rho,
                transformed: s,
                outside,
                alpha,
                tau_c,
                adapt_rate,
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
    fn s_derivatives_by_finite_differences() {
        let ppf = PerformanceFunction::new(1.2, 0.2, 40.0, 1.0, 2.0);
        let db = DeadBand::new(0.1);
        let (mut n_in, mut n_out) = (0, 0);
        for k in 0..400 {
            let t = 0.5 + 0.0973 * k as f64;
            let (rho, rho_dot) = ppf.eval(t);
            let xi = -0.97 + 1.94 * ((k * 37 % 400) as f64 + 0.5) / 400.0;
            let e = xi * rho;
            let x = db.apply(e, rho);
            let s = |e: f64, t: f64| db.apply(e, ppf.eval(t).0).s;
            let (he, ht) = (1e-7, 1e-6);
            let d_e = (s(e + he, t) - s(e - he, t)) / (2.0 * he);
            let d_t = (s(e, t + ht) - s(e, t - ht)) / (2.0 * ht);
            assert_relative_eq!(x.ds_de, d_e, epsilon = 1e-6, max_relative = 1e-5);
            // (R28.3): d s / d t = -ds_de e rho_dot / rho.
            assert_relative_eq!(
                -x.ds_de * e * rho_dot / rho,
                d_t,
                epsilon = 1e-6,
                max_relative = 1e-4
            );
            if x.s != 0.0 {
                n_out += 1;
                assert_relative_eq!(x.s_over_g, x.s / x.g, max_relative = 1e-12);
                // With e_dot of (R28.5) and z2 = 0: s_dot = -k1 s.
                let k1 = 1.5;
                let e_dot = e * rho_dot / rho - k1 * x.s_over_g;
                assert_relative_eq!(
                    x.ds_de * (e_dot - e * rho_dot / rho),
                    -k1 * x.s,
                    max_relative = 1e-12
                );
            } else {
                n_in += 1;
            }
            assert!(!x.outside);
        }
        assert!(n_in > 10 && n_out > 200, "{n_in} {n_out}");
        let b = db.apply(0.3, 0.2);
        assert!(b.outside && b.s.is_finite() && b.g.is_finite() && b.s > 0.0);
        assert_eq!(db.apply(-0.05, 0.5).s, -db.apply(0.05, 0.5).s);
    }
}
