//! The `RegionTrackingController` FMU: the controller's variable table (names of
//! `docs/interface.md`) and its model hooks.
use super::{Controller, ControllerParams, ControllerState, Outputs};
use crate::fmu::encoding::{decode, encode};
use crate::fmu::params::{self, Param, boolean, integer, real};
use crate::fmu::variables::{Store, VarTable, Variable};
use crate::fmu::{HookResult, Model};
use crate::marine::Vector6;
use crate::marine::odin::{self, OdinParams};
use crate::num::first_non_finite;
use serde::{Deserialize, Serialize};

/// First value references of the blocks.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub eta_meas: u32,
    pub nu_meas: u32,
    pub u: u32,
    pub eta_d: u32,
    pub e: u32,
    pub rho: u32,
    pub sigma_r: u32,
    pub tau_c: u32,
    pub tau_ac: u32,
    pub d_hat: u32,
    pub constraint_violated: u32,
    pub params: u32,
    pub eta_d_in: u32,
    pub eta_d_dot_in: u32,
    pub eta_d_ddot_in: u32,
    /// The nominal model's parameters ([`odin::PARAMETERS`], the plant's vehicle parameters).
    pub nominal: u32,
}

/// Every gain and switch, with its source (defaults: Case 1 of paper Section 4.2).
#[rustfmt::skip]
pub const PARAMETERS: &[Param<ControllerParams>] = &[
    real("rho_init", "m", "rho(0) of Eq. 3 (paper Case 1: 1 + rho_T); m for positions, rad for angles", |p| &mut p.rho_init),
    real("rho_final", "m", "rho_T of Eq. 3 (paper Case 1: 0.5)", |p| &mut p.rho_final),
    real("t_converge", "s", "T of Eq. 3 (paper: 40)", |p| &mut p.t_converge),
    real("q1", "1", "q1 of kappa = q1/q2, Eq. 3 (paper: 1)", |p| &mut p.q1),
    real("q2", "1", "q2 (paper: 2)", |p| &mut p.q2),
    real("delta", "1", "Overshoot parameter of Eq. 5 (substitute: 1, implied by the printed r1, r2)", |p| &mut p.delta),
    real("theta_t", "1", "Allowed error of Eq. 7 (paper Case 1: 0.2)", |p| &mut p.theta_t),
    real("epsilon", "1", "epsilon of Eq. 8 (paper Case 1: 0.2)", |p| &mut p.epsilon),
    real("k1", "1/s", "k1 of Eqs. 14, 15 (paper Case 1: 1.2)", |p| &mut p.k1),
    real("k2", "1/s", "k2 of Eqs. 21, 22 (paper Case 1: 3)", |p| &mut p.k2),
    real("k_v", "1/s", "k_v of Eq. 14 (paper: 1)", |p| &mut p.k_v),
    real("k_tau", "1/s", "k_tau of Eq. 21 (paper: 1)", |p| &mut p.k_tau),
    real("r3", "1", "First command filter, Eq. 12 (paper: 5)", |p| &mut p.r3),
    real("r4", "1", "First command filter, Eq. 12 (paper: 10)", |p| &mut p.r4),
    real("r5", "1", "Second command filter, Eq. 20: working default 58.09 so that tau_ac can follow tau_c (see the README's gain study); paper: 1", |p| &mut p.r5),
    real("r6", "N/s2", "Second command filter, Eq. 20 (paper: 10)", |p| &mut p.r6),
    real("a1", "1/s", "Compensator A gain, Eq. 15 (substitute: 1)", |p| &mut p.a1),
    real("b1", "1/s", "Compensator B gain, Eq. 22 (substitute: 1)", |p| &mut p.b1),
    real("P", "1", "Exponent P of zeta, Eq. 14 (paper: 1/3)", |p| &mut p.p_exp),
    real("omega", "1", "omega of zeta, Eq. 14 (paper: 0.1)", |p| &mut p.omega),
    real("observer_L", "1", "Gain L of the disturbance observer (substitute for ref. 48)", |p| &mut p.observer_l),
    real("epsilon_r", "1", "Regularisation of 1/r2 (not in the paper)", |p| &mut p.epsilon_r),
    real("inner_step", "s", "Fixed inner integration step (interpretation: 1 ms)", |p| &mut p.inner_step),
    boolean("filter1_enabled", "First command filter on (Eq. 12)", |p| &mut p.filter1_enabled),
    boolean("filter2_enabled", "Second command filter on (Eq. 20)", |p| &mut p.filter2_enabled),
    boolean("compensators_enabled", "Compensators A and B on (Eqs. 15, 22)", |p| &mut p.compensators_enabled),
    boolean("observer_enabled", "Disturbance observer on", |p| &mut p.observer_enabled),
    boolean("filter2_magnitude_limit", "Second filter tracks the achievable part of tau_c, direction kept per thruster group (Farrell et al. 2009; not in the paper; default off)", |p| &mut p.filter2_magnitude_limit),
    boolean("thrust_feedback", "Observer and compensator B fed the thrust saturation lets through, from the paper's limits (not in the paper; default off)", |p| &mut p.thrust_feedback),
    boolean("feedback_dead_zone", "With thrust_feedback: the thrust model includes the dead zone too (default off)", |p| &mut p.feedback_dead_zone),
    integer("method", "1 proposed; 2 R28, 3 R31 (comparison methods reconstructed from the paper's description: dead-band artanh error with adaptive backstepping, unfiltered; shrinking transformation with a barrier Lyapunov function, unfiltered); 4 proposed without command filters", |p| &mut p.method),
    real("adapt_omega", "1/s", "R28 only: natural frequency of the adaptation loop, adaptation gain gamma = adapt_omega^2 (default k2/2, critically damped: 1.5 in Case 1, 2.5 in Case 2)", |p| &mut p.adapt_omega),
    real("adapt_sigma", "s", "R28 only: sigma-modification of the adaptive law (default 0.01)", |p| &mut p.adapt_sigma),
    integer("reference", "1 the paper's trajectory (Section 4.1 (6)); 2 the inputs eta_d_in, eta_d_dot_in, eta_d_ddot_in, held over the communication step by a first-order hold", |p| &mut p.reference),
    integer("observer_form", "Disturbance observer (substitutes for ref. 48): 0 Levant's differentiator (default); 1 first-order filter of the model residual (Chen et al. 2000); 2 fixed-time uniform robust exact differentiator (Cruz-Zavala et al. 2011); 3 sliding-mode observer with a filtered equivalent injection (Utkin et al. 1999)", |p| &mut p.observer_form),
    real("observer_K", "1/s", "Observer forms 1 and 3: bandwidth of the residual's filter (default 2)", |p| &mut p.observer_k),
    real("observer_mu", "1", "Observer form 2: gain of the degree-3/2 terms, s/m on the translational axes and s/rad on the rotational (default 1)", |p| &mut p.observer_mu),
    real("observer_ks", "1", "Observer form 3: sign gain, m/s2 on the translational axes and rad/s2 on the rotational, above the largest |M^-1 d| (default 5)", |p| &mut p.observer_ks),
];

fn table() -> (Vec<Variable>, Layout) {
    let mut t = VarTable::new();
    let eta_meas = t.inputs(
        "eta_meas",
        6,
        "m",
        "Measured pose [x, y, z, phi, theta, psi] (m, rad)",
    );
    let nu_meas = t.inputs(
        "nu_meas",
        6,
        "m/s",
        "Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)",
    );
    let all = |_| None;
    let u = t.outputs("u", 8, "N", "Thrust commands E+ tau_ac of T1..T8", all);
    let eta_d = t.outputs("eta_d", 6, "m", "Desired pose (paper Section 4.1 (6))", all);
    let e = t.outputs(
        "e",
        6,
        "m",
        "Tracking error eta - eta_d (angles wrapped)",
        all,
    );
    let rho = t.outputs("rho", 0, "m", "Funnel width rho(t), Eq. 3", all);
    let sigma_r = t.outputs("sigma_r", 6, "1", "Transformed error, Eq. 8", all);
    let tau_c = t.outputs("tau_c", 6, "N", "Control law, Eq. 21 (N, N m)", all);
    let tau_ac = t.outputs("tau_ac", 6, "N", "Filtered control, Eq. 20 (N, N m)", all);
    let d_hat = t.outputs("d_hat", 6, "N", "Disturbance estimate (N, N m)", all);
    let constraint_violated = t.boolean_output(
        "constraint_violated",
        "Latched: an error has left the funnel",
        None,
    );
    // The funnel rho(t) and the paper's reference eta_d(t) are functions of the time.
    t.outputs_depend_on_time();
    let params = params::declare(&mut t, PARAMETERS);
    t.range("method", 1.0, 4.0);
    t.range("reference", 1.0, 2.0);
    t.range("observer_form", 0.0, 3.0);
    // Appended after the parameters: value references are positions.
    let eta_d_in = t.inputs(
        "eta_d_in",
        6,
        "m",
        "Reference pose from a guidance block, used with reference = 2 (m, rad)",
    );
    let eta_d_dot_in = t.inputs(
        "eta_d_dot_in",
        6,
        "m/s",
        "Its time derivative (m/s, rad/s), reference = 2",
    );
    let eta_d_ddot_in = t.inputs(
        "eta_d_ddot_in",
        6,
        "m/s2",
        "Its second time derivative (m/s2, rad/s2), reference = 2",
    );
    let nominal = params::declare(&mut t, &params::reals(odin::PARAMETERS));
    let mut vars = t.finish();
    for base in [eta_meas, eta_d, e, eta_d_in] {
        for i in 3..6 {
            vars[(base + i) as usize].unit = Some("rad");
        }
    }
    for i in 3..6 {
        vars[(nu_meas + i) as usize].unit = Some("rad/s");
        vars[(eta_d_dot_in + i) as usize].unit = Some("rad/s");
        vars[(eta_d_ddot_in + i) as usize].unit = Some("rad/s2");
    }
    for base in [tau_c, tau_ac, d_hat] {
        for i in 3..6 {
            vars[(base + i) as usize].unit = Some("N.m");
        }
    }
    (
        vars,
        Layout {
            eta_meas,
            nu_meas,
            u,
            eta_d,
            e,
            rho,
            sigma_r,
            tau_c,
            tau_ac,
            d_hat,
            constraint_violated,
            params,
            eta_d_in,
            eta_d_dot_in,
            eta_d_ddot_in,
            nominal,
        },
    )
}

crate::model_info! {
    identifier: "RegionTrackingController",
    description: "Command-filter-based region-tracking control for the ODIN AUV (J. Mar. Sci. Eng. 2023), with comparison methods",
    table: table,
    new: || Box::new(RegionTrackingController { ctrl: None, layout: layout() }),
    default_experiment: (0.0, 100.0, 0.01),
    equations: include_str!("equations.html"),
}

/// The warning for a first measurement outside the funnel, if it is.
fn initial_violation(o: &Outputs) -> Option<String> {
    let (i, e) =
        o.e.iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
    (e.abs() >= o.rho).then(|| {
        format!("the first measurement is outside the funnel: |e[{}](0)| = {:e} >= rho(0) = {:e}; choose rho_init > |e(0)|", i + 1, e.abs(), o.rho)
    })
}

/// The controller's time-varying state as an FMU state holds it: [`ControllerState`] without
/// the filters' gains and inner step, which are parameters (the variables carry them).
#[derive(Serialize, Deserialize)]
struct Saved {
    filter1: [[f64; 6]; 2],
    filter2: [[f64; 6]; 2],
    comp_a: [f64; 6],
    comp_b: [f64; 6],
    observer: [[f64; 6]; 2],
    c: [f64; 6],
    alpha_prev: [f64; 6],
    t_prev: f64,
    adapt: [f64; 6],
    seeded: bool,
    constraint_violated: bool,
}

impl Saved {
    fn of(s: &ControllerState) -> Self {
        Self {
            filter1: [s.filter1.x, s.filter1.w],
            filter2: [s.filter2.x, s.filter2.w],
            comp_a: s.comp_a,
            comp_b: s.comp_b,
            observer: [s.observer.s0, s.observer.s1],
            c: s.c,
            alpha_prev: s.alpha_prev,
            t_prev: s.t_prev,
            adapt: s.adapt,
            seeded: s.seeded,
            constraint_violated: s.constraint_violated,
        }
    }

    /// The state with the filters' gains of `fresh` (the controller's own, from its parameters).
    fn into_state(self, fresh: &ControllerState) -> ControllerState {
        let mut s = *fresh;
        [s.filter1.x, s.filter1.w] = self.filter1;
        [s.filter2.x, s.filter2.w] = self.filter2;
        [s.observer.s0, s.observer.s1] = self.observer;
        s.comp_a = self.comp_a;
        s.comp_b = self.comp_b;
        s.c = self.c;
        s.alpha_prev = self.alpha_prev;
        s.t_prev = self.t_prev;
        s.adapt = self.adapt;
        s.seeded = self.seeded;
        s.constraint_violated = self.constraint_violated;
        s
    }
}

/// The controller FMU's model.
#[derive(Clone)]
pub struct RegionTrackingController {
    ctrl: Option<Controller>,
    layout: Layout,
}

impl RegionTrackingController {
    /// The measurements; the reference inputs go to the controller on the way (its own
    /// parameter `reference` decides whether they are used).
    fn inputs(&mut self, v: &Store) -> Result<(Vector6, Vector6), String> {
        let l = self.layout;
        let r = |vr| Vector6::from(v.reals::<6>(vr));
        let (pos, vel, acc) = (r(l.eta_d_in), r(l.eta_d_dot_in), r(l.eta_d_ddot_in));
        self.ctrl()?.set_reference(&pos, &vel, &acc);
        Ok((r(l.eta_meas), r(l.nu_meas)))
    }

    fn ctrl(&mut self) -> Result<&mut Controller, String> {
        self.ctrl
            .as_mut()
            .ok_or_else(|| "the model is not initialized".to_string())
    }
}

impl Model for RegionTrackingController {
    fn initialize(&mut self, v: &Store, _t0: f64) -> Result<(), String> {
        let p: ControllerParams = params::read(v, self.layout.params, PARAMETERS);
        p.validate()?;
        let nominal: OdinParams =
            params::read(v, self.layout.nominal, &params::reals(odin::PARAMETERS));
        nominal.validate()?;
        self.ctrl = Some(Controller::with_model(&p, &nominal)?);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Store, t: f64) -> HookResult {
        let l = self.layout;
        let (eta, nu) = self.inputs(v)?;
        let o: Outputs = self.ctrl()?.outputs(t, &eta, &nu);
        let named: [(&str, &[f64]); 8] = [
            ("u", o.u.as_slice()),
            ("eta_d", o.eta_d.as_slice()),
            ("e", o.e.as_slice()),
            ("rho", &[o.rho]),
            ("sigma_r", o.sigma_r.as_slice()),
            ("tau_c", o.tau_c.as_slice()),
            ("tau_ac", o.tau_ac.as_slice()),
            ("d_hat", o.d_hat.as_slice()),
        ];
        // The fast test on every call; the element is named only when one fails.
        if !named.iter().all(|(_, s)| s.iter().all(|x| x.is_finite())) {
            let (name, x) = first_non_finite(&named).unwrap_or_default();
            return Err(format!(
                "the output {name} at t = {t:e} is {x:e}; the outputs at the last good instant \
                 are kept"
            ));
        }
        v.set_reals(l.u, o.u.as_slice());
        v.set_reals(l.eta_d, o.eta_d.as_slice());
        v.set_reals(l.e, o.e.as_slice());
        v.set_real(l.rho, o.rho);
        v.set_reals(l.sigma_r, o.sigma_r.as_slice());
        v.set_reals(l.tau_c, o.tau_c.as_slice());
        v.set_reals(l.tau_ac, o.tau_ac.as_slice());
        v.set_reals(l.d_hat, o.d_hat.as_slice());
        v.set_boolean(l.constraint_violated, o.constraint_violated);
        Ok(None)
    }

    fn do_step(&mut self, v: &mut Store, t: f64, h: f64) -> HookResult {
        let (eta, nu) = self.inputs(v)?;
        let ctrl = self.ctrl()?;
        // The first measurement: the paper requires rho(0) > |e(0)| (Section 3.2.1).
        let start = if ctrl.state().seeded {
            None
        } else {
            initial_violation(&ctrl.clone().outputs(t, &eta, &nu))
        };
        let warning = ctrl.do_step(t, h, &eta, &nu)?;
        Ok(match (start, warning) {
            (Some(a), Some(b)) => Some(format!("{a}; {b}")),
            (a, b) => a.or(b),
        })
    }

    fn save(&self) -> Vec<u8> {
        self.ctrl
            .as_ref()
            .map(|c| encode(&Saved::of(c.state())))
            .unwrap_or_default()
    }

    fn restore(&mut self, bytes: &[u8], t: f64) -> Result<(), String> {
        let saved: Saved = decode(bytes)?;
        let ctrl = self.ctrl()?;
        let st = saved.into_state(ctrl.state());
        if let Some((name, x)) = st.first_non_finite() {
            return Err(format!("controller state {name} = {x:e} is not finite"));
        }
        if st.seeded && st.t_prev > t + 1e-9 * t.abs().max(1.0) {
            return Err(format!(
                "controller state t_prev = {:e} s is after the instance's time {t:e} s",
                st.t_prev
            ));
        }
        ctrl.restore_state(st);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
