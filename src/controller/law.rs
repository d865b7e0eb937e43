//! The control law of paper Eqs. 9-22 in the reading of `docs/controller.md`, as a stepped
//! controller: `outputs(t, eta, nu)` and `do_step(t, h, eta, nu)`.
//!
//! ```text
//! z1 = sigma_r - A,  alpha = J^-1 [eta_d_dot - k1 sigma_r/r2 - k_v zeta(z1)/r2 - r1/r2]      (14)
//! A_dot = -k1 A - a1 zeta(A) + r2 (J B) + r2 (J q_ac),   q_ac = alpha_f - alpha           (15)
//! sigma2 = nu - alpha_f,  z2 = sigma2 - B
//! tau_c = M (-J^T (r2 z1) - k_tau zeta(z2) - k2 sigma2 + alpha_f_dot) + F - d_hat          (21)
//! B_dot = -k2 B - b1 zeta(B) + M^-1 q_tau,   q_tau = tau_ac - tau_c                        (22)
//! u = E+ tau_ac
//! ```
//!
//! `alpha_f`, `tau_ac` come from the command filters (Eqs. 12, 20), `d_hat` from the observer.
//! All states advance by one scheme per inner step: the filters and the observer semi-implicitly
//! (see [`super::command_filter`]), `A` and `B` by explicit Euler except for their skew coupling
//! through `r2`, which is stiff near the funnel boundary and taken by the trapezoidal rule
//! (see [`super::compensators`]).
//! The divisions by `r2` use the finite forms of [`super::transform`]; `zeta(z1)/r2`, which does
//! not vanish with `r2`, uses `r2/(r2^2 + eps_r^2)`.
//!
//! With the first filter bypassed (`filter1_enabled = false` or `method = 4`) `alpha_f = alpha`
//! and `alpha_f_dot` is the secant `(alpha(t) - alpha(t_prev)) / (t - t_prev)` from the value at
//! the previous communication point: the difference over the sample time that an unfiltered
//! discrete backstepping controller takes (`docs/controller.md`: comparison methods). A
//! difference over the inner step would divide each new measurement's noise by 1 ms instead of
//! the sample time and hold that spike in `u` for the whole communication step.
//!
//! The engine runs one [`Law`] per [`Method`], each in its own file and each seeing the engine
//! only through the leaf [`super::law_api`] (the held inputs, a [`Context`] of the shared pieces,
//! the evaluation): [`super::proposed`] (the equations above, Eq. 21 in
//! [`super::proposed::eq21`]; methods 1 and 4), and the reconstructed comparison methods [`super::r28`]
//! (2) and [`super::r31`] (3), which bring their own transformations and laws on the same
//! pieces as the proposed method: the inputs' [`Held`] quantities (nominal model `F`, `M`,
//! `J`), the observer (R31; R28 adapts instead), the thrust feedback switch and the allocation
//! `u = E+ tau_ac`, with `tau_ac = tau_c` (no filters, no compensators). R28's `alpha_dot` is
//! the same secant over the sample time as the bypassed first filter's.
use super::law_api::{Context, Eval, Held, Law};
use super::method::Method;
use super::observer::{Observer, ObserverForm, ObserverGains};
use super::params::ControllerParams;
use super::ppf::PerformanceFunction;
use super::proposed::Proposed;
use super::r28::DeadBand;
use super::r31::Shrink;
use super::reference::{Reference, tracking_error};
use super::snapshot::ControllerSnapshot;
pub use super::state::{ControllerState, Outputs};
use super::thrust::ThrusterModel;
use super::transform::{Transformation, offset};
use super::zeta::Zeta;
use crate::marine::kinematics::blockdiag;
use crate::marine::odin::{OdinModel, OdinParams};
use crate::marine::{Attitude, Matrix6, Vector6, jacobian_inverse};
use serde::{Deserialize, Serialize};

/// The region-tracking controller. Serialises (through [`ControllerSnapshot`]) bit for bit.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "ControllerSnapshot", into = "ControllerSnapshot")]
pub struct Controller {
    pub(super) params: ControllerParams,
    /// `params.method`, parsed once.
    pub(super) method: Method,
    pub(super) nominal: OdinParams,
    pub(super) model: OdinModel,
    pub(super) ppf: PerformanceFunction,
    pub(super) tr: Transformation,
    pub(super) zeta: Zeta,
    pub(super) dead_band: DeadBand,
    pub(super) shrink: Shrink,
    pub(super) obs: ObserverGains,
    pub(super) thrusters: ThrusterModel,
    pub(super) state: ControllerState,
    /// The reference inputs `[eta_d, eta_d_dot, eta_d_ddot]` last given by
    /// [`Self::set_reference`] (used with `reference` 2). Inputs, not state: not in the
    /// snapshot (the FMU sets them from its inputs before every call).
    pub(super) external: [Vector6; 3],
    /// The law as [`Self::outputs`] last evaluated it (a cache, not in the snapshot; boxed
    /// and reused, so that keeping it moves no more than the evaluation's own values).
    evaluated: Option<Box<Evaluated>>,
}

/// One evaluation of the law by [`Controller::outputs`]. A host reads the outputs at `t_k`
/// (`fmi2GetReal`) and then steps from `t_k` with the same inputs (`fmi2DoStep`): the first
/// inner step is this same evaluation, so [`Controller::do_step`] takes it instead of
/// evaluating the law a second time (identical, bit for bit).
#[derive(Clone, Debug)]
struct Evaluated {
    /// What the evaluation depends on besides the state ([`Controller::key`]); `None` once the
    /// state has changed.
    key: Option<Key>,
    held: Held,
    ev: Eval,
}

/// The bits of the time, the step of the rates, the measurements and the reference inputs.
type Key = [u64; 32];

impl TryFrom<ControllerSnapshot> for Controller {
    type Error = String;
    fn try_from(s: ControllerSnapshot) -> Result<Self, String> {
        let mut c = Controller::with_model(&s.params, &s.nominal)?;
        c.state = s.state;
        Ok(c)
    }
}

impl From<Controller> for ControllerSnapshot {
    fn from(c: Controller) -> Self {
        Self {
            params: c.params,
            nominal: c.nominal,
            state: c.state,
        }
    }
}

impl Controller {
    /// A controller with the S1 set as its nominal model (the plant's default).
    pub fn new(params: &ControllerParams) -> Result<Self, String> {
        Self::with_model(params, &OdinParams::default())
    }

    /// A controller with the given nominal model.
    pub fn with_model(params: &ControllerParams, nominal: &OdinParams) -> Result<Self, String> {
        params.validate()?;
        nominal.validate()?;
        let p = params;
        let model = OdinModel::new(nominal);
        Ok(Self {
            thrusters: ThrusterModel::new(&model.e, &model.e_pinv),
            params: p.clone(),
            method: Method::try_from(p.method)?,
            nominal: nominal.clone(),
            model,
            ppf: PerformanceFunction::new(p.rho_init, p.rho_final, p.t_converge, p.q1, p.q2),
            tr: Transformation::new(p.delta, p.theta_t, p.epsilon),
            zeta: Zeta::new(p.p_exp, p.omega),
            dead_band: DeadBand::new(p.theta_t),
            shrink: Shrink::new(p.theta_t, p.k1),
            obs: ObserverGains::of(
                ObserverForm::try_from(p.observer_form)?,
                p.observer_l,
                p.observer_k,
                p.observer_mu,
                p.observer_ks,
            ),
            state: ControllerState::initial(p),
            external: [Vector6::zeros(); 3],
            evaluated: None,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// The states.
    pub fn state(&self) -> &ControllerState {
        &self.state
    }

    /// The control law.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The first filter is in the loop (only the proposed method, `method` 1, has it).
    pub fn filter1_active(&self) -> bool {
        self.params.filter1_enabled && self.method.has_filters()
    }

    /// The second filter is in the loop (only `method` 1).
    pub fn filter2_active(&self) -> bool {
        self.params.filter2_enabled && self.method.has_filters()
    }

    /// The disturbance observer is in the loop (R28, `method` 2, adapts instead).
    pub fn observer_active(&self) -> bool {
        self.params.observer_enabled && self.method.has_observer()
    }

    /// The compensators A, B are in the loop (the proposed law, filtered or not).
    pub fn compensators_active(&self) -> bool {
        self.params.compensators_enabled && self.method.has_compensators()
    }

    /// Sets the reference inputs held over the next [`Self::outputs`] / [`Self::do_step`] calls:
    /// `eta_d`, `eta_d_dot`, `eta_d_ddot` at their `t`. Used with `reference` 2 only (with 1 the
    /// paper's trajectory is evaluated inside). Checked for finiteness by [`Self::do_step`].
    pub fn set_reference(&mut self, eta_d: &Vector6, eta_d_dot: &Vector6, eta_d_ddot: &Vector6) {
        self.external = [*eta_d, *eta_d_dot, *eta_d_ddot];
    }

    /// Replaces the time-varying state (an FMU state restored): the filters' gains and inner
    /// step are this controller's, from its parameters, whatever `st` carries.
    pub fn restore_state(&mut self, mut st: ControllerState) {
        let p = &self.params;
        for (f, (r_a, r_b)) in [
            (&mut st.filter1, (p.r3, p.r4)),
            (&mut st.filter2, (p.r5, p.r6)),
        ] {
            (f.r_a, f.r_b, f.inner_step) = (r_a, r_b, p.inner_step);
        }
        self.state = st;
        self.forget_evaluation();
    }

    /// Back to the unseeded start (FMI reset).
    pub fn reset(&mut self) {
        self.state = ControllerState::initial(&self.params);
        self.forget_evaluation();
    }

    /// The state changed: the evaluation [`Self::outputs`] kept no longer holds.
    fn forget_evaluation(&mut self) {
        if let Some(e) = &mut self.evaluated {
            e.key = None;
        }
    }

    /// The bit patterns of everything but the state that an evaluation of the law depends on:
    /// the instant `t`, the step `h` of its rates, the inputs and the reference inputs.
    fn key(&self, t: f64, h: f64, eta: &Vector6, nu: &Vector6) -> Key {
        let mut key = [0; 32];
        (key[0], key[1]) = (t.to_bits(), h.to_bits());
        for i in 0..6 {
            key[2 + i] = eta[i].to_bits();
            key[8 + i] = nu[i].to_bits();
            for (j, x) in self.external.iter().enumerate() {
                key[14 + 6 * j + i] = x[i].to_bits();
            }
        }
        key
    }

    /// The outputs at `t` for the inputs at `t`. Before the first [`Self::do_step`] the states
    /// are (re)seeded from these inputs (`docs/controller.md`: start-up).
    pub fn outputs(&mut self, t: f64, eta_meas: &Vector6, nu_meas: &Vector6) -> Outputs {
        let held = self.held(t, eta_meas, nu_meas);
        // Seeded from the first measurement, and kept only if finite: a restored state whose
        // values overflow must not leave a state the FMU could save but not take back.
        let seeded = (!self.state.seeded).then(|| self.seed(t, &held));
        let st = seeded.as_ref().unwrap_or(&self.state);
        let h = self.params.inner_step;
        let ev = self.eval(st, t, &held, h);
        let d_hat = if self.method == Method::R28 {
            self.model.m_mul.mul(&Vector6::from(st.adapt))
        } else if self.observer_active() {
            st.observer.d_hat(&self.model.m_mul)
        } else {
            Vector6::zeros()
        };
        let outputs = Outputs {
            u: self.model.e_pinv * ev.tau_ac,
            eta_d: ev.eta_d,
            e: ev.e,
            rho: ev.rho,
            sigma_r: ev.sigma_r,
            tau_c: ev.tau_c,
            tau_ac: ev.tau_ac,
            d_hat,
            constraint_violated: st.constraint_violated || ev.outside.is_some(),
        };
        match seeded {
            Some(s) if s.first_non_finite().is_none() => self.state = s,
            // Not kept; the command cannot be formed from it, and the caller refuses it.
            Some(_) => {
                self.evaluated = None;
                return Outputs {
                    u: outputs.u.map(|_| f64::NAN),
                    ..outputs
                };
            }
            None => {}
        }
        let e = Evaluated {
            key: Some(self.key(t, h, eta_meas, nu_meas)),
            held,
            ev,
        };
        match &mut self.evaluated {
            Some(b) => **b = e,
            None => self.evaluated = Some(Box::new(e)),
        }
        outputs
    }

    /// Integrates the states from `t` to `t + h` with the inputs held (inner step
    /// `inner_step`, the last one shortened). `Ok(Some(warning))` the first time the error
    /// leaves the funnel; `Err` (states unchanged) on bad arguments or non-finite results.
    pub fn do_step(
        &mut self,
        t: f64,
        h: f64,
        eta_meas: &Vector6,
        nu_meas: &Vector6,
    ) -> Result<Option<String>, String> {
        let reference = (self.params.reference == 2).then_some(&self.external);
        super::inputs::check(t, h, eta_meas, nu_meas, reference)?;
        let hi = self.params.inner_step;
        crate::integrator::check_span(
            "a communication step",
            h,
            "inner steps",
            "inner_step",
            hi,
            crate::integrator::MAX_STEPS_PER_CALL,
        )
        .map_err(|e| format!("do_step at t = {t:e}: {e}"))?;
        let n = ((h / hi) - 1e-9).ceil().max(1.0) as usize;
        // The first inner step's instant and step, as the loop below forms them.
        let (t0, dt0) = (t + 0.0 * hi, if n == 1 { t + h - t } else { hi });
        let key = self.key(t0, dt0, eta_meas, nu_meas);
        // What `outputs` evaluated at this instant for these inputs and the current state
        // (which it seeded, if it was not yet), or the same evaluated here.
        let evaluated = self.evaluated.as_deref().filter(|e| e.key == Some(key));
        let fresh;
        let (held, mut st) = match evaluated {
            Some(e) => (&e.held, self.state),
            None => {
                fresh = self.held(t, eta_meas, nu_meas);
                let st = if self.state.seeded {
                    self.state
                } else {
                    self.seed(t, &fresh)
                };
                (&fresh, st)
            }
        };
        let mut first = None;
        let mut alpha_t = Vector6::zeros();
        for k in 0..n {
            let tk = t + k as f64 * hi;
            let dt = if k + 1 == n { t + h - tk } else { hi };
            let ev = match (evaluated, k) {
                (Some(e), 0) => e.ev.clone(),
                _ => self.eval(&st, tk, held, dt),
            };
            if k == 0 {
                alpha_t = ev.alpha;
            }
            if let (Some(i), None, false) = (ev.outside, first, st.constraint_violated) {
                first = Some((tk, i, ev.e[i], ev.rho));
            }
            self.advance(&mut st, &ev, held, dt);
        }
        (st.alpha_prev, st.t_prev) = (alpha_t.into(), t);
        st.seeded = true;
        if !st.is_finite() {
            let (name, x) = st.first_non_finite().unwrap_or_default();
            return Err(format!(
                "do_step at t = {t:e}: the controller's state {name} became {x:e}; the state \
                 at t = {t:e} is kept"
            ));
        }
        let warning = first.map(|(tk, i, e, rho)| {
            st.constraint_violated = true;
            format!("the tracking error left the funnel at t = {tk:e} s: axis {} e = {e:e}, rho = {rho:e}", i + 1)
        });
        self.state = st;
        self.forget_evaluation();
        Ok(warning)
    }

    /// The reference over a step from `t`: `reference` 1 the paper's, 2 the held inputs.
    fn reference(&self, t: f64) -> Reference {
        if self.params.reference == 2 {
            let [pos, vel, acc] = self.external;
            Reference::Held {
                t0: t,
                pos,
                vel,
                acc,
            }
        } else {
            Reference::Paper
        }
    }

    pub(super) fn held(&self, t: f64, eta: &Vector6, nu: &Vector6) -> Held {
        // One set of sines and cosines serves R_zyx, T_zyx, T_zyx^-1 and g(eta) in F.
        let att = Attitude::of(eta);
        let f = self.model.forces_at(&att, nu, nu);
        let (r, t_zyx, t_inv) = (att.rzyx(), att.tzyx(), att.tzyx_inverse());
        let (mut eta_dot, mut j_inv_dot) = (Vector6::zeros(), Matrix6::zeros());
        if self.method == Method::R31 {
            let j = blockdiag(&r, &t_zyx);
            // The exact J^-1 differentiated along eta_dot by a central difference over 1e-4 s.
            const DT: f64 = 1e-4;
            eta_dot = j * nu;
            j_inv_dot = (jacobian_inverse(&(eta + DT * eta_dot))
                - jacobian_inverse(&(eta - DT * eta_dot)))
                / (2.0 * DT);
        }
        Held {
            eta: *eta,
            nu: *nu,
            r,
            t: t_zyx,
            t_inv,
            t_tt: t_zyx * t_zyx.transpose(),
            f,
            m_inv_f: self.model.m_inv_mul.mul(&f),
            eta_dot,
            j_inv_dot,
            reference: self.reference(t),
        }
    }

    /// The states seeded from the inputs at `t`: `alpha_f = alpha`, `tau_ac = tau_c`,
    /// `s0 = nu`, the rest zero, `c` from the sign of `e(t)`.
    fn seed(&self, t: f64, held: &Held) -> ControllerState {
        let mut st = ControllerState::initial(&self.params);
        let e = tracking_error(&held.eta, &held.reference.at(t).0);
        st.c = e.map(|ei| offset(self.params.delta, ei)).into();
        st.observer = Observer::new(&held.nu);
        st.t_prev = t;
        let alpha = self.eval(&st, t, held, self.params.inner_step).alpha;
        st.filter1.x = alpha.into();
        st.alpha_prev = alpha.into();
        let tau_c = self.eval(&st, t, held, self.params.inner_step).tau_c;
        st.filter2.x = self.context().filter2_input(&tau_c).into();
        st
    }

    /// The pieces the laws share, borrowed for one evaluation.
    #[inline]
    pub(super) fn context(&self) -> Context<'_> {
        Context {
            params: &self.params,
            model: &self.model,
            ppf: &self.ppf,
            tr: &self.tr,
            zeta: &self.zeta,
            thrusters: &self.thrusters,
            filter1: self.filter1_active(),
            filter2: self.filter2_active(),
            observer: self.observer_active(),
            compensators: self.compensators_active(),
        }
    }

    /// The law at `t` for state `st`, with the rates of one step of size `h`: the method's
    /// [`Law`] on the engine's pieces.
    pub(super) fn eval(&self, st: &ControllerState, t: f64, held: &Held, h: f64) -> Eval {
        let cx = self.context();
        match self.method {
            Method::Proposed | Method::Unfiltered => Proposed.eval(&cx, st, t, held, h),
            Method::R28 => self.dead_band.eval(&cx, st, t, held, h),
            Method::R31 => self.shrink.eval(&cx, st, t, held, h),
        }
    }

    /// Applies one step's rates to `st`.
    fn advance(&self, st: &mut ControllerState, ev: &Eval, held: &Held, h: f64) {
        if self.filter1_active() {
            st.filter1.apply(&ev.f1, h);
        }
        if self.filter2_active() {
            st.filter2.apply(&ev.f2, h);
        }
        for i in 0..6 {
            st.comp_a[i] += h * ev.a_dot[i];
            st.comp_b[i] += h * ev.b_dot[i];
        }
        if self.observer_active() {
            st.observer.advance(&self.obs, &ev.obs_rate, &held.nu, h);
        }
        if self.method == Method::R28 {
            for i in 0..6 {
                st.adapt[i] += h * ev.adapt_rate[i];
            }
        }
    }
}

#[cfg(test)]
impl Controller {
    /// The parts of the proposed law's `tau_c` at `t` (diagnostics; methods 1 and 4), from
    /// [`super::proposed::eq21`]: `M(-J^T r2 z1)`, `-M k_tau zeta(z2)`, `-M k2 sigma2`,
    /// `M alpha_f_dot`, `F`, `-d_hat`.
    pub fn tau_terms(&self, t: f64, eta: &Vector6, nu: &Vector6) -> [Vector6; 6] {
        let held = self.held(t, eta, nu);
        let (_, q) = Proposed.eval_with_terms(
            &self.context(),
            &self.state,
            t,
            &held,
            self.params.inner_step,
        );
        let m = &self.model.m;
        let d_hat = q.s1.map_or(Vector6::zeros(), |s1| -(m * s1));
        [
            m * q.coupling,
            m * -q.robust,
            m * -q.damping,
            m * q.feedforward,
            held.f,
            d_hat,
        ]
    }
}

#[cfg(test)]
#[path = "law_tests.rs"]
mod tests;
