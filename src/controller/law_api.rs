//! What a control law is given and what it gives back, a leaf of the controller's module tree:
//! the inputs held over a communication step ([`Held`]), the engine's shared pieces a law works
//! on ([`Context`]: the gains, the nominal model, the funnel, the transformation, `zeta`, the
//! thrust model and which parts are in the loop), one evaluation ([`Eval`]) and the [`Law`]
//! trait. The laws ([`super::proposed`], [`super::r28`], [`super::r31`]) depend on this module
//! and on pure modules only; the engine ([`super::law`]) builds the context and runs them.
use super::command_filter::FilterRates;
use super::params::ControllerParams;
use super::ppf::PerformanceFunction;
use super::reference::Reference;
use super::state::ControllerState;
use super::thrust::ThrusterModel;
use super::transform::Transformation;
use super::zeta::Zeta;
use crate::marine::odin::OdinModel;
use crate::marine::{Matrix3, Matrix6, Vector3, Vector6};

/// The inputs held over a communication step and what depends only on them.
#[derive(Clone, Debug)]
pub(super) struct Held {
    pub(super) eta: Vector6,
    pub(super) nu: Vector6,
    /// The blocks `R_zyx`, `T_zyx` of `J(eta) = blockdiag(R_zyx, T_zyx)` (Fossen Eq. 2.53) and
    /// `T_zyx^-1` (`J^-1 = blockdiag(R_zyx^T, T_zyx^-1)`), from one set of the attitude's sines
    /// and cosines, for the products with `J`.
    pub(super) r: Matrix3,
    pub(super) t: Matrix3,
    pub(super) t_inv: Matrix3,
    /// `T_zyx T_zyx^T`, for the compensators' implicit step ([`super::compensators`]).
    pub(super) t_tt: Matrix3,
    /// The nominal model's `F(eta, nu)` and `M^-1 F`.
    pub(super) f: Vector6,
    pub(super) m_inv_f: Vector6,
    /// R31 only (else zero): `eta_dot = J nu` and `d/dt J^-1` along it.
    pub(super) eta_dot: Vector6,
    pub(super) j_inv_dot: Matrix6,
    /// The reference over the step: the paper's, or the held inputs (`reference` 2).
    pub(super) reference: Reference,
}

impl Held {
    /// `J^-1 v = [R_zyx^T v1; T_zyx^-1 v2]`: the 6x6 product's sums without its zero blocks.
    #[inline]
    pub(super) fn j_inv_mul(&self, v: &Vector6) -> Vector6 {
        let (v1, v2) = (v.fixed_rows::<3>(0), v.fixed_rows::<3>(3));
        join(&self.r.tr_mul(&v1), &(self.t_inv * v2))
    }

    /// `J^T v = [R_zyx^T v1; T_zyx^T v2]`, likewise.
    #[inline]
    pub(super) fn j_tr_mul(&self, v: &Vector6) -> Vector6 {
        let (v1, v2) = (v.fixed_rows::<3>(0), v.fixed_rows::<3>(3));
        join(&self.r.tr_mul(&v1), &self.t.tr_mul(&v2))
    }
}

/// `[a; b]`.
#[inline]
fn join(a: &Vector3, b: &Vector3) -> Vector6 {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// One evaluation of the law at one instant, with the states' rates over a step `h`.
#[derive(Clone, Debug)]
pub(super) struct Eval {
    pub(super) eta_d: Vector6,
    pub(super) e: Vector6,
    pub(super) rho: f64,
    /// The transformed error the law drives (`sigma_r`, R28's `s`, R31's `z`).
    pub(super) sigma_r: Vector6,
    /// The first axis outside the funnel.
    pub(super) outside: Option<usize>,
    pub(super) alpha: Vector6,
    pub(super) tau_c: Vector6,
    pub(super) tau_ac: Vector6,
    /// The first filter's rates; bypassed, `x_dot` is the secant `alpha_f_dot`.
    pub(super) f1: FilterRates,
    /// The second filter's rates.
    pub(super) f2: FilterRates,
    pub(super) a_dot: Vector6,
    pub(super) b_dot: Vector6,
    /// The observer's model rate `M^-1 (tau_s - F)`.
    pub(super) obs_rate: Vector6,
    /// R28's `theta_hat_dot` (zero for the other methods).
    pub(super) adapt_rate: Vector6,
}

/// What a comparison method (R28, R31) computes itself; [`Context::comparison`] adds the
/// unfiltered tail (no filters, no compensators) to make the [`Eval`].
#[derive(Clone, Debug)]
pub(super) struct Comparison {
    pub(super) e: Vector6,
    pub(super) rho: f64,
    /// The method's transformed error (R28's `s`, R31's `z`).
    pub(super) transformed: Vector6,
    pub(super) outside: Option<usize>,
    pub(super) alpha: Vector6,
    pub(super) tau_c: Vector6,
    /// R28's `theta_hat_dot`; zero for R31.
    pub(super) adapt_rate: Vector6,
}

/// The engine's shared pieces a law works on, borrowed from the controller for one
/// evaluation, and which parts are in the loop.
#[derive(Clone, Copy, Debug)]
pub(super) struct Context<'a> {
    pub(super) params: &'a ControllerParams,
    /// The nominal model: `M`, `M^-1`, `E+`.
    pub(super) model: &'a OdinModel,
    /// The funnel `rho(t)` (Eq. 3).
    pub(super) ppf: &'a PerformanceFunction,
    /// The error transformation (Eqs. 5, 8, 11).
    pub(super) tr: &'a Transformation,
    /// `zeta^P` (Eq. 14).
    pub(super) zeta: &'a Zeta,
    /// The controller's thrust model (dead zone and saturation of the paper's numbers).
    pub(super) thrusters: &'a ThrusterModel,
    /// The first command filter is in the loop.
    pub(super) filter1: bool,
    /// The second command filter is in the loop.
    pub(super) filter2: bool,
    /// The disturbance observer is in the loop.
    pub(super) observer: bool,
    /// The compensators A, B are in the loop.
    pub(super) compensators: bool,
}

impl Context<'_> {
    /// `(alpha(t) - alpha(t_prev)) / (t - t_prev)`, the difference over the sample time from the
    /// value kept at the previous communication point (0 at the first point).
    pub(super) fn secant(&self, st: &ControllerState, t: f64, alpha: &Vector6) -> Vector6 {
        let dt = t - st.t_prev;
        if dt > 0.5 * self.params.inner_step {
            (alpha - Vector6::from(st.alpha_prev)) / dt
        } else {
            Vector6::zeros()
        }
    }

    /// The second filter's input: `tau_c`, or its achievable part (Farrell's magnitude limit).
    pub(super) fn filter2_input(&self, tau_c: &Vector6) -> Vector6 {
        if self.params.filter2_magnitude_limit {
            self.thrusters.achievable(tau_c)
        } else {
            *tau_c
        }
    }

    /// What the plant is taken to receive of `tau`: `tau`, or with `thrust_feedback` what dead
    /// zone and saturation let through.
    pub(super) fn delivered(&self, tau: &Vector6) -> Vector6 {
        let p = self.params;
        if p.thrust_feedback {
            self.thrusters.delivered(tau, p.feedback_dead_zone)
        } else {
            *tau
        }
    }

    /// `q_tau` is formed from `tau_c` (not identically zero): it then holds `-J^T (r2 A)`.
    pub(super) fn q_tau_formed(&self) -> bool {
        let p = self.params;
        self.filter2 || p.filter2_magnitude_limit || p.thrust_feedback
    }

    /// The comparison methods' [`Eval`] from their law's pieces: `tau_ac = tau_c` (no filters,
    /// no compensators) and the observer's model rate `M^-1 (tau_s - F)`, `tau_s` what the
    /// plant is taken to receive.
    pub(super) fn comparison(&self, t: f64, held: &Held, c: Comparison) -> Eval {
        let tau_s = self.delivered(&c.tau_c);
        let obs_rate = self.model.m_inv_mul.mul(&tau_s) - held.m_inv_f;
        let zero = Vector6::zeros();
        Eval {
            eta_d: held.reference.at(t).0,
            e: c.e,
            rho: c.rho,
            sigma_r: c.transformed,
            outside: c.outside,
            alpha: c.alpha,
            tau_c: c.tau_c,
            tau_ac: c.tau_c,
            f1: FilterRates::zero(),
            f2: FilterRates::zero(),
            a_dot: zero,
            b_dot: zero,
            obs_rate,
            adapt_rate: c.adapt_rate,
        }
    }
}

/// One control law: its evaluation at one instant on the engine's shared pieces, with the
/// states' rates over a step `h`.
pub(super) trait Law {
    fn eval(&self, cx: &Context, st: &ControllerState, t: f64, held: &Held, h: f64) -> Eval;
}
