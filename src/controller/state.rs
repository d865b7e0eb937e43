//! The controller's outputs at one instant and its time-varying state (what a snapshot holds
//! besides the parameters), all as plain arrays so that serde needs no nalgebra feature.
use super::command_filter::CommandFilter;
use super::observer::Observer;
use super::params::ControllerParams;
use crate::marine::{Vector6, Vector8};
use serde::{Deserialize, Serialize};

/// What the controller puts out at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    /// Thrust commands `E+ tau_ac`, N.
    pub u: Vector8,
    /// Desired pose.
    pub eta_d: Vector6,
    /// Tracking error `eta - eta_d`.
    pub e: Vector6,
    /// Funnel width `rho(t)`.
    pub rho: f64,
    /// Transformed error `sigma_r` (Eq. 8).
    pub sigma_r: Vector6,
    /// Control law `tau_c` (Eq. 21), before the second filter.
    pub tau_c: Vector6,
    /// Filtered control `tau_ac`.
    pub tau_ac: Vector6,
    /// Disturbance estimate.
    pub d_hat: Vector6,
    /// The error has left the funnel now or at some earlier step.
    pub constraint_violated: bool,
}

/// Everything that changes in time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// First command filter: `x = alpha_f`, `w = w1`.
    pub filter1: CommandFilter,
    /// Second command filter: `x = tau_ac`, `w = tau2`.
    pub filter2: CommandFilter,
    /// Compensator `A` (Eq. 15).
    pub comp_a: [f64; 6],
    /// Compensator `B` (Eq. 22).
    pub comp_b: [f64; 6],
    /// Disturbance observer (`s0`, `s1`).
    pub observer: Observer,
    /// Offsets `c_i` of Eq. 5, fixed by the sign of `e(0)` at seeding.
    pub c: [f64; 6],
    /// `alpha` at the last communication point and that time (for the bypassed filter 1).
    pub alpha_prev: [f64; 6],
    /// Time of `alpha_prev`, s.
    pub t_prev: f64,
    /// R28's adaptive estimate `theta_hat` of `M^-1 d` (R28.8); 0 for the other methods.
    #[serde(default)]
    pub adapt: [f64; 6],
    /// A step has been taken: the states are no longer re-seeded from the inputs.
    pub seeded: bool,
    /// Latched: the error has left the funnel.
    pub constraint_violated: bool,
}

impl ControllerState {
    /// The unseeded start: all zero, filters with the gains of `p`.
    pub fn initial(p: &ControllerParams) -> Self {
        let zero = Vector6::zeros();
        Self {
            filter1: CommandFilter::new(p.r3, p.r4, p.inner_step, &zero),
            filter2: CommandFilter::new(p.r5, p.r6, p.inner_step, &zero),
            comp_a: [0.0; 6],
            comp_b: [0.0; 6],
            observer: Observer::new(&zero),
            c: [0.0; 6],
            alpha_prev: [0.0; 6],
            t_prev: 0.0,
            adapt: [0.0; 6],
            seeded: false,
            constraint_violated: false,
        }
    }

    /// The first state element that is not finite, as (its name, its value): every
    /// integrated state (in the order of [`Self::is_finite`]), the offsets `c` and the last
    /// `alpha` with its time. Out of line: a step tests [`Self::is_finite`] and names the
    /// element only when that fails.
    #[cold]
    pub fn first_non_finite(&self) -> Option<(String, f64)> {
        let all: [(&str, &[f64]); 12] = [
            ("filter1.x", &self.filter1.x),
            ("filter1.w", &self.filter1.w),
            ("filter2.x", &self.filter2.x),
            ("filter2.w", &self.filter2.w),
            ("comp_a", &self.comp_a),
            ("comp_b", &self.comp_b),
            ("observer.s0", &self.observer.s0),
            ("observer.s1", &self.observer.s1),
            ("adapt", &self.adapt),
            ("c", &self.c),
            ("alpha_prev", &self.alpha_prev),
            ("t_prev", std::slice::from_ref(&self.t_prev)),
        ];
        crate::num::first_non_finite(&all)
    }

    /// Every integrated state is finite.
    pub fn is_finite(&self) -> bool {
        let all = [
            &self.filter1.x,
            &self.filter1.w,
            &self.filter2.x,
            &self.filter2.w,
            &self.comp_a,
            &self.comp_b,
            &self.observer.s0,
            &self.observer.s1,
            &self.adapt,
        ];
        all.iter().all(|a| a.iter().all(|x| x.is_finite()))
    }
}
