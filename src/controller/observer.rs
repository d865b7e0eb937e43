//! The disturbance observers (`docs/controller.md`: the observer; substitutes for the paper's
//! ref. 48, which was not found). Each estimates `theta = M^-1 d` per axis from the nominal
//! model `M nu_dot = tau - F + d`, with `u = M^-1 (tau - F)` the model rate and `nu` the
//! measured velocity (never differentiated), in the states `s0` (a velocity estimate) and `s1`
//! (the estimate of `theta`; `d_hat = M s1`). The form is the parameter `observer_form`:
//!
//! - **0, Levant's differentiator** on the velocity dynamics (A. Levant, 1998, "Robust exact
//!   differentiation via sliding mode technique", Automatica 34(3); the super-twisting
//!   observer), the default:
//!
//!   ```text
//!   s0_dot = u - k_a |s0 - nu|^(1/2) sign(s0 - nu) + s1,   s1_dot = -k_b sign(s0 - nu)
//!   k_a = 1.5 L^(1/2),  k_b = 1.1 L
//!   ```
//!
//!   Finite time: `s0 -> nu` and `s1 -> theta` in finite time when `|theta_dot| <= L`.
//!
//! - **1, the residual filter**: the nonlinear disturbance observer of W.-H. Chen,
//!   D. J. Ballance, P. J. Gawthrop and J. O'Reilly (2000), "A nonlinear disturbance observer
//!   for robotic manipulators", IEEE Trans. Industrial Electronics 47(4), `d_hat = z + p(nu)`,
//!   `z_dot = -l z - l (u_F + p)` with `p = K M nu` (so `d_hat_dot = K (d - d_hat)`), written
//!   with `s0 = nu - s1 / K` in place of `z` (the same dynamics, no derivative of `nu`):
//!
//!   ```text
//!   s0_dot = u + s1,   s1 = K (nu - s0)        =>   s1_dot = K (theta - s1)
//!   ```
//!
//!   A first-order filter of the model residual `theta = nu_dot - u` at bandwidth `K`. Not
//!   finite-time: exponential, `|theta - s1| <= exp(-K t) |theta - s1|(0) + sup|theta_dot| / K`.
//!
//! - **2, the fixed-time form**: the uniform robust exact differentiator of E. Cruz-Zavala,
//!   J. A. Moreno and L. M. Fridman (2011), "Uniform robust exact differentiator", IEEE Trans.
//!   Automatic Control 56(11), on the same velocity dynamics; Levant's form plus terms of
//!   degree 3/2 that dominate far from convergence:
//!
//!   ```text
//!   e = s0 - nu,   phi1(e) = |e|^(1/2) sign(e) + mu |e|^(3/2) sign(e)
//!   phi2(e) = phi1'(e) phi1(e) = 1/2 sign(e) + 2 mu e + 3/2 mu^2 |e| e
//!   s0_dot = u - k_1 phi1(e) + s1,   s1_dot = -k_2 phi2(e),   k_1 = 1.5 L^(1/2),  k_2 = 2.2 L
//!   ```
//!
//!   (`mu = 0` is form 0 exactly in continuous time.) Fixed time: for `mu > 0` and gains in
//!   the super-twisting region (Levant's tuning is used) the estimate converges when
//!   `|theta_dot| <= L`, within a time bounded independently of the initial error.
//!
//! - **3, the sliding-mode observer** with a filtered equivalent injection (V. I. Utkin,
//!   J. Guldner and J. Shi, 1999, "Sliding Mode Control in Electro-Mechanical Systems",
//!   the equivalent-control observer; the form of many AUV and ship disturbance observers):
//!
//!   ```text
//!   s0_dot = u + v,   v = -k_s sign(s0 - nu),   s1_dot = K (v - s1)
//!   ```
//!
//!   Finite time: `s0` reaches `nu` within `|s0 - nu|(0) / (k_s - sup|theta|)` when
//!   `k_s > sup|theta|`; on the surface the mean of `v` is `theta`, which `s1` follows at
//!   bandwidth `K` (then `|theta - s1|` as in form 1).
//!
//! Discretised as the command filter ([`super::command_filter`]): over an inner step `h` with
//! `nu` and `u` held, the continuous terms in `s0 - nu` are taken at the new state (form 0 by
//! [`super_twisting`]; form 2 by a Newton solve of its cubic in `|e|^(1/2)`; forms 1 and 3
//! linear-implicit), the discontinuous `sign` terms explicitly.
use super::command_filter::{sign, super_twisting};
use crate::marine::{MassMatrix, Vector6};
use serde::{Deserialize, Serialize};

/// The observer's form, the parameter `observer_form`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObserverForm {
    /// 0: Levant's differentiator (the default).
    Levant,
    /// 1: the first-order residual filter (Chen et al. 2000).
    Residual,
    /// 2: the uniform robust exact differentiator (Cruz-Zavala et al. 2011).
    FixedTime,
    /// 3: the sliding-mode observer with a filtered equivalent injection (Utkin et al. 1999).
    SlidingMode,
}

impl TryFrom<i32> for ObserverForm {
    type Error = String;

    /// The FMU's Integer; anything but 0..3 is the parameter error the host sees.
    fn try_from(v: i32) -> Result<Self, String> {
        Ok(match v {
            0 => Self::Levant,
            1 => Self::Residual,
            2 => Self::FixedTime,
            3 => Self::SlidingMode,
            _ => {
                return Err(format!(
                    "observer_form = {v} must be 0 (Levant's differentiator), 1 (the residual \
                     filter), 2 (the fixed-time differentiator) or 3 (the sliding-mode observer)"
                ));
            }
        })
    }
}

/// The gains of every form (each form reads its own).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverGains {
    pub form: ObserverForm,
    /// Forms 0, 2: `1.5 L^(1/2)`.
    pub k_a: f64,
    /// Form 0: `1.1 L`; form 2: `k_2 = 2.2 L`.
    pub k_b: f64,
    /// Form 2: `mu` of the degree-3/2 terms, s/m.
    pub mu: f64,
    /// Forms 1, 3: the bandwidth `K`, 1/s.
    pub k: f64,
    /// Form 3: the sign gain `k_s`, m/s2.
    pub k_s: f64,
}

impl ObserverGains {
    /// Levant's form from the Lipschitz constant `L > 0`.
    pub fn new(l: f64) -> Self {
        Self {
            form: ObserverForm::Levant,
            k_a: 1.5 * l.sqrt(),
            k_b: 1.1 * l,
            mu: 0.0,
            k: 0.0,
            k_s: 0.0,
        }
    }

    /// The gains of `form` from `L` (forms 0, 2), `K` (forms 1, 3), `mu` (form 2) and `k_s`
    /// (form 3).
    pub fn of(form: ObserverForm, l: f64, k: f64, mu: f64, k_s: f64) -> Self {
        let levant = Self::new(l);
        Self {
            form,
            k_b: if form == ObserverForm::FixedTime {
                2.2 * l
            } else {
                levant.k_b
            },
            mu,
            k,
            k_s,
            ..levant
        }
    }
}

/// Observer state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Observer {
    /// `s0`, the velocity estimate, m/s and rad/s.
    pub s0: [f64; 6],
    /// `s1`, the estimate of `M^-1 d`.
    pub s1: [f64; 6],
}

/// One step of form 2 on one axis: `(s0_dot, s1_dot)` as [`super_twisting`] returns them.
/// `e_new = s0_new - nu` solves `e = e0 - h k_1 phi1(e)`, `e0 = s0 - nu + h (u + s1)`: with
/// `r = |e|^(1/2)`, `a = h k_1`, the cubic `a mu r^3 + r^2 + a r = |e0|` (increasing and
/// convex in `r >= 0`), solved by Newton from Levant's root (`mu = 0`), which lies above it.
#[inline]
pub fn fixed_time_step(s0: f64, s1: f64, nu: f64, u: f64, g: &ObserverGains, h: f64) -> (f64, f64) {
    let e0 = s0 - nu + h * (u + s1);
    let a = h * g.k_a;
    let y = e0.abs();
    let mut r = 2.0 * y / (a + (a * a + 4.0 * y).sqrt());
    let am = a * g.mu;
    if am > 0.0 {
        for _ in 0..30 {
            let f = am * r * r * r + r * r + a * r - y;
            let step = f / (3.0 * am * r * r + 2.0 * r + a);
            r -= step;
            // Stops also on a NaN step (a non-finite input), which the caller then reports.
            if step.abs() <= 1e-15 * r || step.is_nan() {
                break;
            }
        }
        r = r.max(0.0);
    }
    let s = sign(e0);
    let e = s * r * r;
    let x_dot = u + s1 - g.k_a * (r + g.mu * r * r * r) * s;
    let w_dot = -g.k_b * (0.5 * s + 2.0 * g.mu * e + 1.5 * g.mu * g.mu * e.abs() * e);
    (x_dot, w_dot)
}

impl Observer {
    /// Seeded on the measured velocity with no disturbance estimate.
    pub fn new(nu: &Vector6) -> Self {
        Self {
            s0: (*nu).into(),
            s1: [0.0; 6],
        }
    }

    /// `d_hat = M s1`.
    pub fn d_hat(&self, m: &MassMatrix) -> Vector6 {
        m.mul(&Vector6::from(self.s1))
    }

    /// One step of size `h`: `model_rate = M^-1 (tau - F)`, `nu` the measured velocity.
    pub fn advance(&mut self, g: &ObserverGains, model_rate: &Vector6, nu: &Vector6, h: f64) {
        for i in 0..6 {
            let (s0, s1, nu, u) = (self.s0[i], self.s1[i], nu[i], model_rate[i]);
            (self.s0[i], self.s1[i]) = match g.form {
                ObserverForm::Levant => {
                    let (x_dot, w_dot) = super_twisting(s0, s1, nu, u, g.k_a, g.k_b, h);
                    (s0 + h * x_dot, s1 + h * w_dot)
                }
                ObserverForm::Residual => {
                    // e_dot = u + s1 = u - K e over the step, implicit: e+ = (e + h u)/(1 + h K).
                    let e = (s0 - nu + h * u) / (1.0 + h * g.k);
                    (nu + e, -g.k * e)
                }
                ObserverForm::FixedTime => {
                    let (x_dot, w_dot) = fixed_time_step(s0, s1, nu, u, g, h);
                    (s0 + h * x_dot, s1 + h * w_dot)
                }
                ObserverForm::SlidingMode => {
                    let v = -g.k_s * sign(s0 - nu);
                    (s0 + h * (u + v), (s1 + h * g.k * v) / (1.0 + h * g.k))
                }
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::marine::odin::{OdinModel, OdinParams};
    use approx::assert_relative_eq;

    #[test]
    fn estimates_a_slowly_varying_disturbance() {
        // Integrate the ODIN model with tau = 0 and d(t) = [20 sin(0.5 t), -10, 5, 1, -1, 2 cos t] and
        // let the observer see the exact velocity.
        let md = OdinModel::new(&OdinParams::default());
        let g = ObserverGains::new(2.0);
        let h = 1e-3;
        let eta = Vector6::zeros();
        let d = |t: f64| Vector6::new(20.0 * (0.5 * t).sin(), -10.0, 5.0, 1.0, -1.0, 2.0 * t.cos());
        let mut nu = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.05, 0.0);
        let mut obs = Observer::new(&nu);
        let mut worst = Vector6::zeros();
        for k in 0..20_000 {
            let t = k as f64 * h;
            let f = md.forces(&eta, &nu, &nu);
            obs.advance(&g, &(md.m_inv * -f), &nu, h);
            nu += h * md.m_inv * (d(t) - f);
            if t > 10.0 {
                let err = obs.d_hat(&md.m_mul) - d(t);
                worst = worst.zip_map(&err, |w, e| w.max(e.abs()));
            }
        }
        // The observer reconstructs M^-1 d; errors are O(M k_b h) in force units.
        for i in 0..6 {
            assert!(worst[i] < 2.0, "axis {i}: {worst}");
        }
        assert_relative_eq!(obs.d_hat(&md.m_mul)[1], -10.0, epsilon = 1.0);
    }

    /// The gains of every form at the defaults (`L = 2`, `K = 2`, `mu = 1`, `k_s = 5`).
    fn gains(form: ObserverForm) -> ObserverGains {
        ObserverGains::of(form, 2.0, 2.0, 1.0, 5.0)
    }

    const FORMS: [ObserverForm; 4] = [
        ObserverForm::Levant,
        ObserverForm::Residual,
        ObserverForm::FixedTime,
        ObserverForm::SlidingMode,
    ];

    /// The ODIN model with `tau = 0` under the disturbance `d(t)` from `nu(0)`, the observer
    /// `g` seeing the exact velocity from `s0(0) = nu(0) + e0`: the worst error of `d_hat`
    /// per axis after `t_settle`, and the last time the error exceeded `tol` on some axis.
    fn run(
        g: &ObserverGains,
        d: &dyn Fn(f64) -> Vector6,
        e0: f64,
        t_end: f64,
        t_settle: f64,
        tol: f64,
    ) -> (Vector6, f64) {
        let md = OdinModel::new(&OdinParams::default());
        let h = 1e-3;
        let eta = Vector6::zeros();
        let mut nu = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.05, 0.0);
        let mut obs = Observer::new(&(nu + Vector6::repeat(e0)));
        let (mut worst, mut last_out) = (Vector6::zeros(), 0.0);
        for k in 0..(t_end / h) as usize {
            let t = k as f64 * h;
            let f = md.forces(&eta, &nu, &nu);
            obs.advance(g, &(md.m_inv * -f), &nu, h);
            nu += h * md.m_inv * (d(t) - f);
            let err = obs.d_hat(&md.m_mul) - d(t + h);
            if err.amax() > tol {
                last_out = t + h;
            }
            if t > t_settle {
                worst = worst.zip_map(&err, |w, e| w.max(e.abs()));
            }
        }
        (worst, last_out)
    }

    #[test]
    fn every_form_settles_on_a_constant_disturbance_in_finite_time() {
        let d = |_: f64| Vector6::new(30.0, -10.0, 5.0, 1.0, -1.0, 2.0);
        for form in FORMS {
            // The sliding-mode form's filtered injection keeps a ripple of about
            // M k_s h K (2 N in surge), the others settle to 0.5 N (N m).
            let (tol, after) = match form {
                ObserverForm::Residual => (0.5, 1e-3),
                ObserverForm::SlidingMode => (2.5, 2.5),
                _ => (0.5, 0.5),
            };
            let (worst, last_out) = run(&gains(form), &d, 0.0, 20.0, 10.0, tol);
            println!(
                "{form:?}: within {tol} after {last_out:.3} s, then {:.2e}",
                worst.amax()
            );
            // Some time on, well inside the run (the residual filter gets there exponentially:
            // 30 exp(-2 t) < 0.5 after 2 s).
            assert!(
                last_out > 0.05 && last_out < 8.0,
                "{form:?}: settled at {last_out}"
            );
            assert!(worst.amax() < after, "{form:?}: {:?}", worst.as_slice());
        }
    }

    #[test]
    fn every_form_follows_a_slowly_varying_disturbance() {
        // d_dot up to 10 N/s in surge, 2 N m/s in yaw.
        let d = |t: f64| Vector6::new(20.0 * (0.5 * t).sin(), -10.0, 5.0, 1.0, -1.0, 2.0 * t.cos());
        for form in FORMS {
            let (worst, _) = run(&gains(form), &d, 0.0, 30.0, 10.0, f64::INFINITY);
            println!("{form:?}: worst {:.3?}", worst.as_slice());
            // The exact (finite-time) forms to their chattering; the filtered ones to the lag
            // |d_dot| / K of a first-order filter at K = 2 (5 N in surge, 1 N m in yaw).
            let bound = match form {
                ObserverForm::Levant | ObserverForm::FixedTime => Vector6::repeat(2.0),
                ObserverForm::Residual => Vector6::new(5.5, 0.5, 0.5, 0.5, 0.5, 1.2),
                // The same lag and the ripple of the sign term through the filter.
                ObserverForm::SlidingMode => Vector6::new(7.5, 2.5, 2.5, 0.2, 0.2, 1.2),
            };
            for i in 0..6 {
                assert!(
                    worst[i] < bound[i],
                    "{form:?} axis {i}: {:?}",
                    worst.as_slice()
                );
            }
        }
    }

    #[test]
    fn the_fixed_time_form_settles_in_a_time_bounded_for_any_initial_error() {
        let d = |_: f64| Vector6::new(30.0, -10.0, 5.0, 1.0, -1.0, 2.0);
        let settle = |form, e0| run(&gains(form), &d, e0, 60.0, 50.0, 0.5).1;
        let t_fixed: Vec<f64> = [1.0, 1e2, 1e4]
            .iter()
            .map(|&e0| settle(ObserverForm::FixedTime, e0))
            .collect();
        // Levant's settling time grows with the initial error (about 2 e0^(1/2) / k_a).
        let t_levant = settle(ObserverForm::Levant, 1e4);
        println!("fixed-time: {t_fixed:?} s; Levant from 1e4: {t_levant} s");
        assert!(t_fixed.iter().all(|&t| t > 0.0 && t < 6.0), "{t_fixed:?}");
        assert!(t_levant > 20.0, "{t_levant}");
    }

    #[test]
    fn a_bad_form_is_refused() {
        for v in [-1, 4, i32::MAX] {
            let msg = ObserverForm::try_from(v).unwrap_err();
            assert!(
                msg.starts_with(&format!("observer_form = {v} must be 0")),
                "{msg}"
            );
        }
        assert_eq!(ObserverForm::try_from(2), Ok(ObserverForm::FixedTime));
    }

    #[test]
    fn the_fixed_time_step_solves_its_implicit_equation() {
        let g = gains(ObserverForm::FixedTime);
        for &(s0, s1, nu, u) in &[
            (1.0, 0.2, 0.5, -0.1),
            (-300.0, 1.0, 0.0, 0.0),
            (1e-9, 0.0, 0.0, 0.0),
        ] {
            let h = 1e-3;
            let (x_dot, _) = fixed_time_step(s0, s1, nu, u, &g, h);
            let e = s0 + h * x_dot - nu;
            let phi1 = e.abs().sqrt() * e.signum() * (1.0 + g.mu * e.abs());
            let e0 = s0 - nu + h * (u + s1);
            assert_relative_eq!(e, e0 - h * g.k_a * phi1, epsilon = 1e-12 * (1.0 + e0.abs()));
        }
        // mu = 0: Levant's step with k_b doubled (phi2 = sign / 2).
        let g0 = ObserverGains { mu: 0.0, ..g };
        let (a, b) = fixed_time_step(0.3, 0.1, 0.2, 0.05, &g0, 1e-3);
        let (la, lb) = super_twisting(0.3, 0.1, 0.2, 0.05, g.k_a, 1.1 * 2.0, 1e-3);
        assert_eq!((a, b), (la, lb));
    }
}
