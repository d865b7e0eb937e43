//! The proposed law (doi 10.3390/jmse11112119, Section 3.2, Eqs. 9-22; `docs/controller.md`):
//! the error transformation and its funnel, the first command filter on the virtual control
//! `alpha` (Eq. 12), the control law `tau_c` (Eq. 21), the second command filter (Eq. 20), the
//! compensators A, B (Eqs. 15, 22) and the observer's model rate. `method` 1 with the filters
//! on, `method` 4 with both bypassed (`alpha_f_dot` then the secant over the sample time).
//! Stepped by the engine of [`super::law`]; Eq. 21 is [`eq21`], the one place it is formed.
use super::command_filter::FilterRates;
use super::compensators;
use super::law_api::{Context, Eval, Held, Law};
use super::reference::tracking_error;
use super::state::ControllerState;
use super::transform::regularised_reciprocal;
use crate::marine::Vector6;

/// The proposed law: its constants (transformation, `zeta`) are the engine's.
#[derive(Clone, Copy, Debug)]
pub struct Proposed;

/// The bracket of Eq. 21, `tau_c = M (coupling - damping + feedforward - robust - s1) + F`
/// (`d_hat = M s1` folded in), term by term:
///
/// ```text
/// coupling = -J^T (r2 z1),  damping = k2 sigma2,  feedforward = alpha_f_dot,
/// robust = k_tau zeta(sigma2 - B),  s1 = M^-1 d_hat (the observer's, 0 when it is off)
/// ```
#[derive(Clone, Debug)]
pub(super) struct Eq21 {
    pub(super) coupling: Vector6,
    pub(super) damping: Vector6,
    pub(super) feedforward: Vector6,
    pub(super) robust: Vector6,
    /// `None` with the observer out of the loop.
    pub(super) s1: Option<Vector6>,
}

impl Eq21 {
    /// `coupling - damping + feedforward - robust - s1`, summed in this order.
    pub(super) fn inner(&self) -> Vector6 {
        let mut inner = self.coupling - self.damping + self.feedforward - self.robust;
        if let Some(s1) = &self.s1 {
            inner -= s1;
        }
        inner
    }
}

/// What Eq. 21 is formed from besides the gains and the held inputs.
#[derive(Clone, Copy, Debug)]
pub(super) struct Eq21Inputs<'a> {
    /// `r2` of Eq. 11.
    pub(super) r2: &'a Vector6,
    /// `z1 = sigma_r - A`.
    pub(super) z1: &'a Vector6,
    /// `sigma2 = nu - alpha_f`.
    pub(super) sigma2: &'a Vector6,
    /// Compensator `B`.
    pub(super) b: &'a Vector6,
    /// `alpha_f_dot` (the first filter's rate, or the secant when it is bypassed).
    pub(super) alpha_f_dot: &'a Vector6,
    /// The observer's `s1`.
    pub(super) s1: &'a [f64; 6],
}

/// Eq. 21 term by term ([`Eq21`]).
pub(super) fn eq21(cx: &Context, held: &Held, x: &Eq21Inputs) -> Eq21 {
    let p = cx.params;
    Eq21 {
        coupling: -(held.j_tr_mul(&x.r2.component_mul(x.z1))),
        damping: p.k2 * x.sigma2,
        feedforward: *x.alpha_f_dot,
        robust: p.k_tau * cx.zeta.eval6(&(x.sigma2 - x.b)),
        s1: cx.observer.then(|| Vector6::from(*x.s1)),
    }
}

impl Proposed {
    /// The evaluation and its Eq. 21 terms.
    pub(super) fn eval_with_terms(
        &self,
        c: &Context,
        st: &ControllerState,
        t: f64,
        held: &Held,
        h: f64,
    ) -> (Eval, Eq21) {
        let p = c.params;
        let (eta_d, eta_d_dot) = held.reference.at(t);
        let e = tracking_error(&held.eta, &eta_d);
        let (rho, rho_dot) = c.ppf.eval(t);
        let comp = c.compensators;
        let a = Vector6::from(st.comp_a);
        let b = Vector6::from(st.comp_b);
        let (mut sigma_r, mut r2, mut k_terms) =
            (Vector6::zeros(), Vector6::zeros(), Vector6::zeros());
        let mut recip = Vector6::zeros();
        let mut outside = None;
        let tr = c.tr.apply6(&e.into(), &st.c, rho, rho_dot);
        for (i, x) in tr.iter().enumerate() {
            if x.outside && outside.is_none() {
                outside = Some(i);
            }
            sigma_r[i] = x.sigma_r;
            r2[i] = x.r2;
            k_terms[i] = eta_d_dot[i] - p.k1 * x.sigma_r_over_r2 - x.r1_over_r2;
        }
        // Inside the band (r2 = 0) the reciprocal is 0 / eps_r^2 = 0: no division when all six
        // are inside; else on all six (paired), selected.
        if r2.iter().any(|&v| v > 0.0) {
            for i in 0..6 {
                let v = regularised_reciprocal(r2[i], p.epsilon_r);
                recip[i] = if r2[i] > 0.0 { v } else { 0.0 };
            }
        }
        let z1 = sigma_r - a;
        let zeta_a = comp.then(|| c.zeta.eval6(&a));
        let zeta_z1 = match zeta_a {
            // Inside the band on every axis (sigma_r = 0, where region tracking spends most of
            // its time) z1 = 0 - A, and zeta is odd bit for bit: zeta(z1) = -zeta(A), and
            // zeta(+0) = +0 where A = 0.
            Some(za) if sigma_r.iter().all(|&x| x == 0.0) => {
                Vector6::from_fn(|i, _| if a[i] == 0.0 { 0.0 } else { -za[i] })
            }
            _ => c.zeta.eval6(&z1),
        };
        // v = eta_d_dot - k1 sigma_r/r2 - k_v zeta(z1)/r2 - r1/r2 (Eq. 14 before J^-1).
        let v = k_terms - p.k_v * zeta_z1.component_mul(&recip);
        let alpha = held.j_inv_mul(&v);
        let (alpha_f, f1) = if c.filter1 {
            (st.filter1.output(), st.filter1.rates(&alpha, h))
        } else {
            let x_dot = c.secant(st, t, &alpha);
            (
                alpha,
                FilterRates {
                    x_dot,
                    w_dot: Vector6::zeros(),
                },
            )
        };
        let sigma2 = held.nu - alpha_f;
        let terms = eq21(
            c,
            held,
            &Eq21Inputs {
                r2: &r2,
                z1: &z1,
                sigma2: &sigma2,
                b: &b,
                alpha_f_dot: &f1.x_dot,
                s1: &st.observer.s1,
            },
        );
        let inner = terms.inner();
        // tau_c = M inner + F, with d_hat = M s1 folded into inner.
        let tau_c = c.model.m_mul.mul(&inner) + held.f;
        let tau_in = c.filter2_input(&tau_c);
        let (tau_ac, f2) = if c.filter2 {
            (st.filter2.output(), st.filter2.rates(&tau_in, h))
        } else {
            (tau_in, FilterRates::zero())
        };
        // What the plant is taken to receive: tau_ac, or what dead zone and saturation let through.
        let tau_s = c.delivered(&tau_ac);
        let m_inv_tau_ac = c.model.m_inv_mul.mul(&tau_s);
        let (mut a_dot, mut b_dot) = (Vector6::zeros(), Vector6::zeros());
        if let Some(zeta_a) = zeta_a {
            // M^-1 q_tau = M^-1 tau_ac - inner - M^-1 F.
            let m_inv_q_tau = m_inv_tau_ac - inner - held.m_inv_f;
            let f_a = -p.k1 * a - p.a1 * zeta_a;
            let f_b = -p.k2 * b - p.b1 * c.zeta.eval6(&b) + m_inv_q_tau;
            let q_ac = alpha_f - alpha;
            let skew = c.q_tau_formed();
            (a_dot, b_dot) = compensators::rates(&compensators::Step {
                r: &held.r,
                t: &held.t,
                t_tt: &held.t_tt,
                r2: &r2,
                a: &a,
                b: &b,
                q_ac: &q_ac,
                f_a: &f_a,
                f_b: &f_b,
                skew,
                h,
            });
        }
        let obs_rate = m_inv_tau_ac - held.m_inv_f;
        let adapt_rate = Vector6::zeros();
        let ev = Eval {
            eta_d,
            e,
            rho,
            sigma_r,
            outside,
            alpha,
            tau_c,
            tau_ac,
            f1,
            f2,
            a_dot,
            b_dot,
            obs_rate,
            adapt_rate,
        };
        (ev, terms)
    }
}

impl Law for Proposed {
    fn eval(&self, cx: &Context, st: &ControllerState, t: f64, held: &Held, h: f64) -> Eval {
        self.eval_with_terms(cx, st, t, held, h).0
    }
}
