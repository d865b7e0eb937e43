//! The controller's parameters: the gains of paper Section 4.2 (Case 1 and Case 2), the
//! substitutes of `docs/controller.md`: gains, the working second-filter gain `r5` (the printed one
//! cannot follow `tau_c`), with checks.
//!
//! [`ControllerParams::case1`] / [`ControllerParams::case2`] are the working defaults: the
//! paper's structure and gains except one number, the square-root gain `r5` of Eq. 20, raised
//! from 1 to 58.09 so that the second filter's output can follow `tau_c` (the gain study in
//! the README: `r5 <= 30` leaves the funnel whatever `r6`, `r5 >= 40` holds at the printed
//! `r6 = 10`). [`ControllerParams::printed_case1`] / [`ControllerParams::printed_case2`] are the
//! paper as printed (`r5 = 1`, `r6 = 10`), which leaves the funnel within 2 s.
use super::method::Method;
use super::observer::ObserverForm;
use crate::num::Num;
use serde::{Deserialize, Serialize};

/// Every gain and switch of the controller. `Default` is Case 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerParams {
    /// `rho(0)` of Eq. 3 (m or rad; one funnel for all axes).
    pub rho_init: f64,
    /// `rho_T`, the final funnel width.
    pub rho_final: f64,
    /// `T`, the convergence time of the funnel, s.
    pub t_converge: f64,
    /// `q1` of `kappa = q1/q2` (the paper's `tau`), odd.
    pub q1: f64,
    /// `q2`, even.
    pub q2: f64,
    /// Overshoot parameter `delta` of Eq. 5, in (0, 1] (substitute: the paper's printed r1, r2
    /// imply 1).
    pub delta: f64,
    /// Allowed error `theta_t` of Eq. 7, in (0, 1).
    pub theta_t: f64,
    /// `eps` of Eq. 8.
    pub epsilon: f64,
    /// `k1` of Eqs. 14, 15.
    pub k1: f64,
    /// `k2` of Eqs. 21, 22.
    pub k2: f64,
    /// `k_v` of Eq. 14.
    pub k_v: f64,
    /// `k_tau` of Eq. 21.
    pub k_tau: f64,
    /// First command filter, square-root gain (Eq. 12).
    pub r3: f64,
    /// First command filter, sign gain.
    pub r4: f64,
    /// Second command filter, square-root gain (Eq. 20).
    pub r5: f64,
    /// Second command filter, sign gain.
    pub r6: f64,
    /// `a1` of compensator A, Eq. 15 (substitute).
    pub a1: f64,
    /// `b1` of compensator B, Eq. 22 (substitute).
    pub b1: f64,
    /// `P` of `zeta^P`, in (0, 1).
    pub p_exp: f64,
    /// `omega` of `zeta^P`.
    pub omega: f64,
    /// `L` of the disturbance observer (substitute, `docs/controller.md`: the observer).
    pub observer_l: f64,
    /// `eps_r` of the regularised reciprocal `r2 / (r2^2 + eps_r^2)` (not in the paper).
    pub epsilon_r: f64,
    /// Fixed inner integration step, s.
    pub inner_step: f64,
    /// First command filter on (off: `alpha_f = alpha`).
    pub filter1_enabled: bool,
    /// Second command filter on (off: `tau_ac = tau_c`).
    pub filter2_enabled: bool,
    /// Compensators A and B on (off: held at 0).
    pub compensators_enabled: bool,
    /// Disturbance observer on (off: `d_hat = 0`).
    pub observer_enabled: bool,
    /// Farrell's magnitude limit: the second filter tracks the achievable part of `tau_c`
    /// (each thruster group scaled, direction kept; see [`super::thrust`]); compensator B
    /// absorbs the rest. Not in the paper.
    pub filter2_magnitude_limit: bool,
    /// The observer and compensator B are fed the thrust that dead zone and saturation let
    /// through, `E DZS(E+ tau_ac)` (the paper's numbers, no fault knowledge), not `tau_ac`.
    /// Not in the paper.
    pub thrust_feedback: bool,
    /// With `thrust_feedback`: the thrust model includes the dead zone (else saturation only,
    /// and the dead zone's loss is left in the estimated disturbance).
    pub feedback_dead_zone: bool,
    /// 1 proposed, 2 R28, 3 R31 (reconstructed comparison methods, [`super::r28`],
    /// [`super::r31`]), 4 proposed with both filters off. Methods 2 and 3 have no command
    /// filters and no compensators (the switches for them are ignored); method 2 estimates the
    /// disturbance by its adaptive law instead of the observer.
    pub method: i32,
    /// R28 only: natural frequency `omega_a` of the adaptation loop, 1/s; the adaptation gain of
    /// (R28.8) is `gamma = omega_a^2`. Default `k2/2`: the loop `z2_dot = -k2 z2 + theta_tilde`,
    /// `theta_tilde_dot = -gamma z2` critically damped (1.5 in Case 1, 2.5 in Case 2).
    pub adapt_omega: f64,
    /// R28 only: sigma-modification `sigma_a` of (R28.8), s (leakage rate `gamma sigma_a`,
    /// two orders below the loop's `omega_a`). Default 0.01.
    pub adapt_sigma: f64,
    /// Where the reference comes from: 1 the paper's trajectory (Section 4.1 (6)), evaluated at
    /// every inner step; 2 the inputs `eta_d_in`, `eta_d_dot_in`, `eta_d_ddot_in` given by
    /// [`super::Controller::set_reference`], held over the communication step with a
    /// first-order hold ([`super::reference::Reference::Held`]).
    pub reference: i32,
    /// The disturbance observer's form ([`super::observer`]): 0 Levant's differentiator (the
    /// default), 1 the first-order residual filter, 2 the fixed-time (uniform robust exact)
    /// differentiator, 3 the sliding-mode observer with a filtered equivalent injection.
    pub observer_form: i32,
    /// Forms 1 and 3: the bandwidth `K` of the residual's (equivalent injection's) filter, 1/s.
    /// Default 2.
    pub observer_k: f64,
    /// Form 2: `mu` of the degree-3/2 terms, s/m. Default 1.
    pub observer_mu: f64,
    /// Form 3: the sign gain `k_s`, m/s2 (above the largest `|M^-1 d|`; the Levant estimate in
    /// the default closed loop reaches about 4). Default 5.
    pub observer_ks: f64,
}

impl Default for ControllerParams {
    fn default() -> Self {
        Self::case1()
    }
}

impl ControllerParams {
    /// `r5` of the working defaults. The square-root term moves `tau_ac` at `r5 sqrt(|tau_ac -
    /// tau_c|)`; `tau_c` swings about 1500 N in its first 1.3 s (about 1150 N/s), so following
    /// it within the thrust one axis can deliver (about 400 N) needs `r5 >= 1150/sqrt(400) = 58`.
    /// (First found as Levant's `1.5 sqrt(1500)`; the gain study showed `r6` does not matter.)
    pub const R5_WORKING: f64 = 58.09;

    /// Case 1, working default: paper Section 4.2 except `r5 = 58.09` (printed: 1).
    pub fn case1() -> Self {
        Self {
            r5: Self::R5_WORKING,
            ..Self::printed_case1()
        }
    }

    /// Case 1 exactly as printed in paper Section 4.2 (`r5 = 1`, `r6 = 10`, no extras).
    pub fn printed_case1() -> Self {
        Self {
            rho_init: 1.5,
            rho_final: 0.5,
            t_converge: 40.0,
            q1: 1.0,
            q2: 2.0,
            delta: 1.0,
            theta_t: 0.2,
            epsilon: 0.2,
            k1: 1.2,
            k2: 3.0,
            k_v: 1.0,
            k_tau: 1.0,
            r3: 5.0,
            r4: 10.0,
            r5: 1.0,
            r6: 10.0,
            a1: 1.0,
            b1: 1.0,
            p_exp: 1.0 / 3.0,
            omega: 0.1,
            observer_l: 2.0,
            epsilon_r: 0.01,
            inner_step: 0.001,
            filter1_enabled: true,
            filter2_enabled: true,
            compensators_enabled: true,
            observer_enabled: true,
            filter2_magnitude_limit: false,
            thrust_feedback: false,
            feedback_dead_zone: false,
            method: 1,
            adapt_omega: 1.5,
            adapt_sigma: 0.01,
            reference: 1,
            observer_form: 0,
            observer_k: 2.0,
            observer_mu: 1.0,
            observer_ks: 5.0,
        }
    }

    /// Case 2, working default: [`Self::case1`] with a narrower funnel and higher gains
    /// (`docs/interface.md`).
    pub fn case2() -> Self {
        Self::case2_of(Self::case1())
    }

    /// Case 2 exactly as printed.
    pub fn printed_case2() -> Self {
        Self::case2_of(Self::printed_case1())
    }

    fn case2_of(c1: Self) -> Self {
        Self {
            rho_final: 0.2,
            rho_init: 1.2,
            theta_t: 0.1,
            epsilon: 0.4,
            k1: 1.5,
            k2: 5.0,
            adapt_omega: 2.5,
            ..c1
        }
    }

    /// Checks every parameter; the message names the first bad one and its value.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [
            ("rho_init", self.rho_init),
            ("rho_final", self.rho_final),
            ("t_converge", self.t_converge),
            ("q1", self.q1),
            ("q2", self.q2),
            ("delta", self.delta),
            ("theta_t", self.theta_t),
            ("epsilon", self.epsilon),
            ("k1", self.k1),
            ("k2", self.k2),
            ("k_v", self.k_v),
            ("k_tau", self.k_tau),
            ("r3", self.r3),
            ("r4", self.r4),
            ("r5", self.r5),
            ("r6", self.r6),
            ("a1", self.a1),
            ("b1", self.b1),
            ("p_exp", self.p_exp),
            ("omega", self.omega),
            ("observer_l", self.observer_l),
            ("epsilon_r", self.epsilon_r),
            ("inner_step", self.inner_step),
            ("adapt_omega", self.adapt_omega),
            ("adapt_sigma", self.adapt_sigma),
            ("observer_k", self.observer_k),
            ("observer_mu", self.observer_mu),
            ("observer_ks", self.observer_ks),
        ];
        for (name, v) in finite {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!(
                    "{name} = {} must be a positive finite number",
                    Num(v)
                ));
            }
        }
        let open_unit = |name: &str, v: f64| {
            if v < 1.0 {
                Ok(())
            } else {
                Err(format!("{name} = {} must lie in (0, 1)", Num(v)))
            }
        };
        open_unit("theta_t", self.theta_t)?;
        open_unit("p_exp", self.p_exp)?;
        if self.rho_init <= self.rho_final {
            return Err(format!(
                "rho_init = {} must exceed rho_final = {}",
                Num(self.rho_init),
                Num(self.rho_final)
            ));
        }
        let kappa = self.q1 / self.q2;
        if kappa >= 1.0 {
            return Err(format!(
                "q1/q2 = {}/{} = {} must lie in (0, 1)",
                Num(self.q1),
                Num(self.q2),
                Num(kappa)
            ));
        }
        if self.delta > 1.0 {
            return Err(format!("delta = {} must lie in (0, 1]", Num(self.delta)));
        }
        Method::try_from(self.method)?;
        ObserverForm::try_from(self.observer_form)?;
        if !(1..=2).contains(&self.reference) {
            return Err(format!(
                "reference = {} must be 1 (the paper's trajectory) or 2 (the inputs eta_d_in, eta_d_dot_in, eta_d_ddot_in)",
                self.reference
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_case2_differs_as_documented() {
        assert_eq!(ControllerParams::default(), ControllerParams::case1());
        ControllerParams::case1().validate().unwrap();
        let (c1, c2) = (ControllerParams::case1(), ControllerParams::case2());
        c2.validate().unwrap();
        ControllerParams::printed_case1().validate().unwrap();
        ControllerParams::printed_case2().validate().unwrap();
        // The printed presets differ from the working ones in r5 only.
        for (w, pr) in [
            (c1.clone(), ControllerParams::printed_case1()),
            (c2.clone(), ControllerParams::printed_case2()),
        ] {
            assert_eq!((pr.r5, pr.r6), (1.0, 10.0));
            assert_eq!((w.r6, w.r5), (10.0, ControllerParams::R5_WORKING));
            assert_eq!(
                ControllerParams {
                    r5: 1.0,
                    r6: 10.0,
                    ..w
                },
                pr
            );
            assert!(!(pr.filter2_magnitude_limit || pr.thrust_feedback || pr.feedback_dead_zone));
        }
        assert_eq!(
            (
                c2.rho_final,
                c2.rho_init,
                c2.theta_t,
                c2.epsilon,
                c2.k1,
                c2.k2
            ),
            (0.2, 1.2, 0.1, 0.4, 1.5, 5.0)
        );
        // R28's adaptation loop is critically damped against k2.
        assert_eq!((c1.adapt_omega, c2.adapt_omega), (c1.k2 / 2.0, c2.k2 / 2.0));
        assert_eq!(
            ControllerParams {
                rho_final: 0.5,
                rho_init: 1.5,
                theta_t: 0.2,
                epsilon: 0.2,
                k1: 1.2,
                k2: 3.0,
                adapt_omega: 1.5,
                ..c2
            },
            c1
        );
    }

    #[test]
    fn validate_names_each_bad_parameter() {
        type Edit = fn(&mut ControllerParams);
        let cases: &[(&str, Edit)] = &[
            ("theta_t = 1", |p| p.theta_t = 1.0),
            ("theta_t = 0", |p| p.theta_t = 0.0),
            ("theta_t = -0.1", |p| p.theta_t = -0.1),
            ("rho_final = 0", |p| p.rho_final = 0.0),
            ("rho_final = -0.5", |p| p.rho_final = -0.5),
            ("rho_init = 0.5", |p| p.rho_init = 0.5),
            ("q1/q2 = 3/2", |p| p.q1 = 3.0),
            ("q1/q2 = 2/2", |p| p.q1 = 2.0),
            ("q1 = 0", |p| p.q1 = 0.0),
            ("q2 = -2", |p| p.q2 = -2.0),
            ("delta = 0", |p| p.delta = 0.0),
            ("delta = 1.5", |p| p.delta = 1.5),
            ("t_converge = 0", |p| p.t_converge = 0.0),
            ("epsilon = 0", |p| p.epsilon = 0.0),
            ("k1 = -1", |p| p.k1 = -1.0),
            ("k2 = 0", |p| p.k2 = 0.0),
            ("k_v = 0", |p| p.k_v = 0.0),
            ("k_tau = 0", |p| p.k_tau = 0.0),
            ("r3 = 0", |p| p.r3 = 0.0),
            ("r4 = 0", |p| p.r4 = 0.0),
            ("r5 = -1", |p| p.r5 = -1.0),
            ("r6 = NaN", |p| p.r6 = f64::NAN),
            ("a1 = 0", |p| p.a1 = 0.0),
            ("b1 = 0", |p| p.b1 = 0.0),
            ("p_exp = 1", |p| p.p_exp = 1.0),
            ("p_exp = 0", |p| p.p_exp = 0.0),
            ("omega = 0", |p| p.omega = 0.0),
            ("observer_l = 0", |p| p.observer_l = 0.0),
            ("epsilon_r = 0", |p| p.epsilon_r = 0.0),
            ("inner_step = 0", |p| p.inner_step = 0.0),
            ("inner_step = inf", |p| p.inner_step = f64::INFINITY),
            ("adapt_omega = 0", |p| p.adapt_omega = 0.0),
            ("adapt_sigma = -1", |p| p.adapt_sigma = -1.0),
            ("method = 0", |p| p.method = 0),
            ("method = 5", |p| p.method = 5),
            ("reference = 0", |p| p.reference = 0),
            ("reference = 3", |p| p.reference = 3),
            ("observer_form = -1", |p| p.observer_form = -1),
            ("observer_form = 4", |p| p.observer_form = 4),
            ("observer_k = 0", |p| p.observer_k = 0.0),
            ("observer_mu = NaN", |p| p.observer_mu = f64::NAN),
            ("observer_ks = -2", |p| p.observer_ks = -2.0),
        ];
        for (expect, edit) in cases {
            let mut p = ControllerParams::case1();
            edit(&mut p);
            let msg = p.validate().expect_err(expect);
            assert!(msg.starts_with(expect), "expected {expect:?}, got {msg:?}");
        }
        for method in 1..=4 {
            ControllerParams {
                method,
                ..ControllerParams::case1()
            }
            .validate()
            .unwrap();
        }
        for observer_form in 0..=3 {
            ControllerParams {
                observer_form,
                ..ControllerParams::case1()
            }
            .validate()
            .unwrap();
        }
    }
}
