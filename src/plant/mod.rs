//! The ODIN AUV plant (`docs/model.md`): parameters, the [`Plant`] (RK4 at a fixed step inside
//! each communication step, inputs held) and its FMU [`OdinAuv`].
pub mod dynamics;
pub mod environment;
pub mod fmu;
pub mod me;
pub mod thrusters;

pub use fmu::OdinAuv;

use crate::integrator::{self, inner_steps, rk4_step_stages};
use crate::marine::odin::OdinParams;
use crate::marine::trig::sin_cos;
use crate::marine::{Attitude, OdinModel, Vector3, Vector6, Vector8, jacobian_inverse};
use crate::num::Num;
use dynamics::State;
use environment::{Current, CurrentParams, Noise, NoiseCoefficients, NoiseParams};
use serde::{Deserialize, Serialize};
use thrusters::{Fault, StageFault, ThrusterLimits};

/// Every number of the plant; `Default` is the set of `docs/model.md` (S1 and the paper's set-up).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    /// Vehicle physics (S1).
    pub odin: OdinParams,
    /// Dead zone and saturation.
    pub limits: ThrusterLimits,
    /// The T2 fault.
    pub fault: Fault,
    /// Ocean current.
    pub current: CurrentParams,
    /// Measurement noise.
    pub noise: NoiseParams,
    /// `eta(0)` (paper Section 4.1 (7)).
    pub eta0: [f64; 6],
    /// `eta_dot(0)`; `nu(0) = J(eta(0))^-1 eta_dot(0)`.
    pub eta_dot0: [f64; 6],
    /// RK4 step, s (0.001).
    pub solver_step: f64,
    /// Seed of noise and current.
    pub seed: i32,
    /// Switches.
    pub noise_enabled: bool,
    /// Ocean current on.
    pub current_enabled: bool,
    /// T2 fault on.
    pub fault_enabled: bool,
}

impl Default for PlantParams {
    fn default() -> Self {
        use std::f64::consts::PI;
        Self {
            odin: OdinParams::default(),
            limits: ThrusterLimits::default(),
            fault: Fault::default(),
            current: CurrentParams::default(),
            noise: NoiseParams::default(),
            eta0: [1.0, 1.0, -1.0, PI / 18.0, PI / 18.0, PI / 9.0],
            eta_dot0: [0.04, 0.04, 0.04, 0.02, 0.02, 0.02],
            solver_step: 0.001,
            seed: 1,
            noise_enabled: true,
            current_enabled: true,
            fault_enabled: true,
        }
    }
}

/// The most samples of the current or the noise one call draws to catch up with the time
/// (each is far cheaper than an RK4 step: 1e7 took 2.4 s). Both processes run on their grids
/// from `t = 0`, so a start time or a communication step of more than this many sample times
/// is refused.
pub const MAX_SAMPLES: f64 = 1e7;

impl PlantParams {
    /// Refuses a `span` of time (a communication step, or the catch-up from 0 to the start
    /// time when `integrate` is false) that would take one call more than
    /// [`integrator::MAX_STEPS_PER_CALL`] RK4 steps or [`MAX_SAMPLES`] samples of a process
    /// that is on, naming the setting.
    pub fn check_span(&self, what: &str, span: f64, integrate: bool) -> Result<(), String> {
        let loads = [
            (
                integrate,
                "solver_step",
                self.solver_step,
                integrator::MAX_STEPS_PER_CALL,
            ),
            (
                self.current_enabled,
                "current_sample_time",
                self.current.sample_time,
                MAX_SAMPLES,
            ),
            (
                self.noise_enabled,
                "noise_sample_time",
                self.noise.sample_time,
                MAX_SAMPLES,
            ),
        ];
        for (_, name, step, max) in loads.into_iter().filter(|l| l.0) {
            integrator::check_span(what, span, "steps", name, step, max)?;
        }
        Ok(())
    }

    /// Rejects values outside the physical range, naming the parameter and its value.
    pub fn validate(&self) -> Result<(), String> {
        let o = &self.odin;
        let positive = [
            ("m", o.m),
            ("g", o.g),
            ("I_x", o.inertia[0]),
            ("I_y", o.inertia[1]),
            ("I_z", o.inertia[2]),
            ("solver_step", self.solver_step),
            ("current_sample_time", self.current.sample_time),
            ("noise_sample_time", self.noise.sample_time),
            ("noise_eta_cutoff", self.noise.eta_cutoff),
            ("noise_nu_cutoff", self.noise.nu_cutoff),
            ("current_mu", self.current.mu),
            ("R", o.r_thruster),
            ("R_z", o.rz_thruster),
        ];
        let non_negative = [
            ("B", o.buoyancy),
            ("noise_eta_variance", self.noise.eta_variance),
            ("noise_nu_variance", self.noise.nu_variance),
            ("current_w_variance", self.current.w_variance),
            ("current_phase_variance", self.current.phase_variance_deg),
            ("current_v_max", self.current.v_max),
            ("deadzone_pos", self.limits.deadzone_pos),
            ("deadzone_neg", self.limits.deadzone_neg),
            ("saturation_pos", self.limits.saturation_pos),
            ("saturation_neg", self.limits.saturation_neg),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!(
                    "parameter {name} = {} must be finite and > 0",
                    Num(v)
                ));
            }
        }
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!(
                    "parameter {name} = {} must be finite and >= 0",
                    Num(v)
                ));
            }
        }
        let names = ["X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot"];
        for (name, &v) in names.iter().zip(&o.added_mass) {
            if !(v.is_finite() && v <= 0.0) {
                return Err(format!(
                    "parameter {name} = {} must be finite and <= 0 (Fossen's sign)",
                    Num(v)
                ));
            }
        }
        for (set, vals) in [
            ("linear", &o.linear_damping),
            ("quadratic", &o.quadratic_damping),
        ] {
            if let Some(v) = vals.iter().find(|v| !(v.is_finite() && **v <= 0.0)) {
                return Err(format!(
                    "{set} damping coefficient {} must be finite and <= 0 (Fossen's sign)",
                    Num(*v)
                ));
            }
        }
        if !(0.0..=self.current.v_max).contains(&self.current.v0) {
            return Err(format!(
                "parameter current_v0 = {} must lie in [0, current_v_max]",
                Num(self.current.v0)
            ));
        }
        if !(1..=8).contains(&self.fault.thruster) {
            return Err(format!(
                "parameter fault_thruster = {} must be 1..8",
                self.fault.thruster
            ));
        }
        #[allow(clippy::neg_cmp_op_on_partial_ord, reason = "also rejects NaN")]
        if !(self.fault.t_full > self.fault.t_start) {
            return Err(format!(
                "parameter fault_t_full = {} must exceed fault_t_start = {}",
                Num(self.fault.t_full),
                Num(self.fault.t_start)
            ));
        }
        self.noise.validate()?;
        if self.eta0[4].cos().abs() < 1e-6 {
            return Err(format!(
                "parameter eta0[5] = {} is at the Euler singularity",
                Num(self.eta0[4])
            ));
        }
        let all = self
            .eta0
            .iter()
            .chain(&self.eta_dot0)
            .chain(&o.r_g)
            .chain(&o.r_b);
        if let Some(v) = all.into_iter().find(|v| !v.is_finite()) {
            return Err(format!(
                "an initial state or centre coordinate is {}",
                Num(*v)
            ));
        }
        Ok(())
    }
}

/// The plant: the vehicle in its environment, stepped in time. No FMI here: the FMU
/// [`OdinAuv`], tests and the in-process closed loop ([`crate::harness`]) use it.
#[derive(Clone, Debug)]
pub struct Plant {
    params: PlantParams,
    model: OdinModel,
    /// The noise filters' coefficients of `params.noise`.
    noise_coefficients: NoiseCoefficients,
    /// `k_f` at the RK4 stages of a step (a scratch buffer and its table, not state).
    stage_fault: StageFault,
    state: PlantState,
    /// Where Model Exchange holds the body-frame current and expands the attitude from
    /// ([`me`]); CS does not read it.
    anchor: me::Anchor,
}

/// The part of a [`Plant`] that changes in time (what an FMU state snapshot holds).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantState {
    /// `[eta; nu]`.
    pub x: [f64; 12],
    /// Current process.
    pub current: Current,
    /// Noise process.
    pub noise: Noise,
    /// Simulated time, s.
    pub time: f64,
}

impl Plant {
    /// The vehicle at `t = 0` in the paper's initial state. `params` must be valid.
    pub fn new(params: &PlantParams) -> Self {
        let model = OdinModel::new(&params.odin);
        let eta0 = Vector6::from(params.eta0);
        let nu0 = jacobian_inverse(&eta0) * Vector6::from(params.eta_dot0);
        let mut x = [0.0; 12];
        x[..6].copy_from_slice(eta0.as_slice());
        x[6..].copy_from_slice(nu0.as_slice());
        let seed = params.seed as u32 as u64;
        let state = PlantState {
            x,
            current: Current::new(&params.current, seed),
            noise: Noise::new(seed),
            time: 0.0,
        };
        let mut plant = Self {
            params: params.clone(),
            model,
            noise_coefficients: params.noise.filter_coefficients(),
            stage_fault: StageFault::default(),
            state,
            anchor: me::Anchor::default(),
        };
        plant.anchor_here();
        plant
    }

    /// The parameters.
    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    /// The time-varying state.
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// Replaces the time-varying state (FMU state restore).
    pub fn set_state(&mut self, s: PlantState) {
        self.state = s;
        self.anchor_here();
    }

    /// Checks a state decoded from an FMU state for this plant at the instance's time `t`:
    /// finite `[eta; nu]`, the plant's time that of the instance, the current and the noise
    /// consistent with it. The error names the field and its value.
    pub fn check_state(&self, s: &PlantState, t: f64) -> Result<(), String> {
        const NAMES: [&str; 12] = [
            "eta[1]", "eta[2]", "eta[3]", "eta[4]", "eta[5]", "eta[6]", "nu[1]", "nu[2]", "nu[3]",
            "nu[4]", "nu[5]", "nu[6]",
        ];
        if let Some((i, x)) = s.x.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!("plant state {} = {x:e} is not finite", NAMES[i]));
        }
        if s.x[4].cos().abs() < 1e-6 {
            return Err(format!(
                "plant state eta[5] = {:e} is at the Euler singularity",
                s.x[4]
            ));
        }
        if !(s.time.is_finite() && (s.time - t).abs() <= 1e-9 * t.abs().max(1.0)) {
            return Err(format!(
                "plant time = {:e} s is not the instance's time {t:e} s",
                s.time
            ));
        }
        let p = &self.params;
        s.current
            .check(&p.current, s.time, p.current_enabled, MAX_SAMPLES)?;
        s.noise
            .check(&p.noise, s.time, p.noise_enabled, MAX_SAMPLES)
    }

    /// True pose.
    pub fn eta(&self) -> Vector6 {
        Vector6::from_column_slice(&self.state.x[..6])
    }

    /// True body velocity.
    pub fn nu(&self) -> Vector6 {
        Vector6::from_column_slice(&self.state.x[6..])
    }

    /// Thrust after dead zone and saturation, before the fault.
    pub fn u_s(&self, u: &Vector8) -> Vector8 {
        u.map(|ui| self.params.limits.apply(ui))
    }

    /// What the sensors report at the current time: `(eta + n_eta, nu + n_nu)`.
    pub fn measured(&mut self) -> (Vector6, Vector6) {
        let (mut eta, mut nu) = (self.eta(), self.nu());
        if self.params.noise_enabled {
            let (p, c) = (&self.params.noise, &self.noise_coefficients);
            let n = self.state.noise.at_with(p, c, self.state.time);
            for i in 0..6 {
                eta[i] += n[i];
                nu[i] += n[6 + i];
            }
        }
        (eta, nu)
    }

    /// The body-frame current's linear velocity at `t` for the attitude `att`:
    /// `v_c = R_zyx^T V_c (cos psi_c, sin psi_c, 0)`, `nu_c = [v_c; 0]`
    /// ([`dynamics::current_body_at`]). `ned` keeps the NED vector of the last `(V_c, psi_c)`:
    /// they change only at the current's samples, so its sine and cosine are taken once per
    /// sample, not once per solver step.
    fn v_c(&mut self, t: f64, att: &Attitude, ned: &mut Option<((f64, f64), [f64; 2])>) -> Vector3 {
        if !self.params.current_enabled {
            return Vector3::zeros();
        }
        let (v, psi) = self.state.current.at(&self.params.current, t);
        let n = match *ned {
            Some((key, n)) if key == (v, psi) => n,
            _ => {
                let n = current_ned(v, psi);
                *ned = Some(((v, psi), n));
                n
            }
        };
        current_to_body(att, n)
    }

    /// Integrates from `t` to `t + h` with RK4 at the solver step, `u` held. The current is
    /// held over each solver step at its sampled value; the fault is evaluated at each stage.
    pub fn do_step(&mut self, t: f64, h: f64, u: &Vector8) {
        let u_s = self.u_s(u);
        // tau = E diag(1, .., 1 - k_f(t), ..) u_s = tau_0 - k_f(t) E_f u_s,f: the 6x8 product
        // once per step, the fault's time dependence at every RK4 stage.
        let tau0 = self.model.e * u_s;
        let (n, dt) = inner_steps(h, self.params.solver_step);
        let f_col = if self.params.fault_enabled {
            let i = (self.params.fault.thruster - 1) as usize;
            self.stage_fault.fill(&self.params.fault, t, dt, n);
            self.model.e.column(i) * u_s[i]
        } else {
            Vector6::zeros()
        };
        let stage_fault = std::mem::take(&mut self.stage_fault);
        let mut x = State::from_column_slice(&self.state.x);
        let mut ned = None;
        // tau at the last stage of the previous solver step, with its time: the first stage
        // of the next step is at the same time when the grid lands on it.
        let mut last: Option<(f64, Vector6)> = None;
        for k in 0..n {
            let tk = t + k as f64 * dt;
            // One set of attitude sines and cosines serves the current's transform and the
            // first RK4 stage.
            let att = Attitude::of(&dynamics::eta(&x));
            let v_c = self.v_c(tk, &att, &mut ned);
            let (model, params) = (&self.model, &self.params);
            // tau at the stages t_k, t_k + dt/2 (twice), t_k + dt.
            let [tau_k, tau_mid, tau_end] = if params.fault_enabled {
                stage_fault.k_f[k].map(|k_f| tau0 - k_f * f_col)
            } else {
                [tau0; 3]
            };
            let tau_k = match last {
                Some((tl, tau)) if tl == tk => tau,
                _ => tau_k,
            };
            let k1 = dynamics::derivative_at(model, &att, &x, &tau_k, &v_c);
            let mut stages = Stages {
                model,
                att0: att,
                angles0: [x[3], x[4], x[5]],
                tau_mid,
                tau_end,
                v_c,
            };
            x = rk4_step_stages(&mut stages, &x, dt, k1);
            last = Some((tk + dt, tau_end));
        }
        self.stage_fault = stage_fault;
        self.state.x.copy_from_slice(x.as_slice());
        self.state.time = t + h;
    }

    /// Sets the clock (the FMU keeps `t_k = t_0 + k h` and tells the simulation).
    pub fn set_time(&mut self, t: f64) {
        self.state.time = t;
    }
}

/// The current's horizontal NED velocity `V_c (cos psi_c, sin psi_c)`.
#[inline(always)]
fn current_ned(v: f64, psi: f64) -> [f64; 2] {
    let (s, c) = sin_cos(psi);
    [v * c, v * s]
}

/// `R_zyx^T (n_x, n_y, 0)`: the first two rows of `R_zyx`, the zero's products left out.
#[inline(always)]
fn current_to_body(att: &Attitude, [n_x, n_y]: [f64; 2]) -> Vector3 {
    let r = att.rzyx();
    Vector3::new(
        r[(0, 0)] * n_x + r[(1, 0)] * n_y,
        r[(0, 1)] * n_x + r[(1, 1)] * n_y,
        r[(0, 2)] * n_x + r[(1, 2)] * n_y,
    )
}

/// The plant's right-hand side at the RK4 stages of one solver step from `t_k`: the thrust at
/// `t_k + dt/2` (stages 1 and 2) and at `t_k + dt` (stage 3), the current held over the step.
/// The attitude's sines and cosines at each stage come from those at `t_k` (`att0`, of the
/// angles `angles0`) by the angle sum ([`dynamics::attitude_near`]).
struct Stages<'a> {
    model: &'a OdinModel,
    att0: Attitude,
    angles0: [f64; 3],
    tau_mid: Vector6,
    tau_end: Vector6,
    v_c: Vector3,
}

impl integrator::Stages<12> for Stages<'_> {
    #[inline(always)]
    fn stage(&mut self, i: usize, x: &State) -> State {
        let tau = if i == 3 { &self.tau_end } else { &self.tau_mid };
        let att = dynamics::attitude_near(&self.att0, &self.angles0, x);
        dynamics::derivative_at(self.model, &att, x, tau, &self.v_c)
    }
}

#[cfg(test)]
mod tests;
