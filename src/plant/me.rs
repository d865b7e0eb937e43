//! The plant as Model Exchange sees it (`docs/model-exchange.md`): the continuous state
//! `x = [eta; nu]`, its derivative from the same [`dynamics::derivative_at`] that the CS
//! plant's RK4 integrates, and the sampled processes and the fault's kinks as time events.
//!
//! Between two events the current `(V_c, psi_c)` and the noise hold the sample they advanced
//! to at the last event; only [`Plant::update_discrete`] (Event Mode) advances them, with the
//! same [`Current::at`](super::environment::Current::at) and
//! [`Noise::at_with`](super::environment::Noise::at_with) the CS plant calls. The CS plant holds
//! the body-frame current over each solver step, rotated by the attitude at the step's start
//! (`docs/model.md`); Model Exchange holds it over each of the importer's integrator steps,
//! rotated by the attitude of the [`Anchor`]: the state at the last completed integrator step
//! or event. The stage attitudes are expanded from the anchor's as the CS plant expands them
//! from the step's start ([`dynamics::attitude_near`]). An RK4 at the CS solver step through
//! these methods is therefore the CS plant bit for bit while the fault is off (with it on, CS
//! takes `k_f` from a table of angle sums at the communication point, Model Exchange from
//! [`Fault::k_f`](super::thrusters::Fault::k_f): they differ in the last bits).
use super::dynamics::{self, State};
use super::{MAX_SAMPLES, Plant, current_ned, current_to_body};
use crate::marine::{Attitude, Vector3, Vector6, Vector8};
use crate::plant::environment::sample_index;

/// The attitude Model Exchange holds the body-frame current at and expands the stage
/// attitudes from: its angles (what an FMU state keeps) and what follows from them.
#[derive(Clone, Copy, Debug)]
pub struct Anchor {
    /// `(phi, theta, psi)` of the anchoring state.
    angles: [f64; 3],
    /// Their sines and cosines.
    att: Attitude,
    /// The held current in the body frame at that attitude (zero with the current off).
    v_c: Vector3,
}

impl Default for Anchor {
    fn default() -> Self {
        Self {
            angles: [0.0; 3],
            att: Attitude::new(0.0, 0.0, 0.0),
            v_c: Vector3::zeros(),
        }
    }
}

impl Plant {
    /// The continuous states `[eta; nu]` (m, rad, m/s, rad/s).
    pub fn x(&self) -> &[f64; 12] {
        &self.state.x
    }

    /// Sets the continuous states (an integrator's stage or step); the anchor stays.
    pub fn set_x(&mut self, x: &[f64; 12]) {
        self.state.x = *x;
    }

    /// The plant's time, s.
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// `x_dot = f(x, u)` at the plant's time for the inputs `u`, the current and the noise
    /// held: the thrust `tau = E u_s - k_f(t) E_f u_s,f` formed as the CS step forms it.
    pub fn derivatives(&self, u: &Vector8) -> [f64; 12] {
        let p = &self.params;
        let u_s = self.u_s(u);
        let tau0 = self.model.e * u_s;
        let tau = if p.fault_enabled {
            let i = (p.fault.thruster - 1) as usize;
            let f_col = self.model.e.column(i) * u_s[i];
            tau0 - p.fault.k_f(self.state.time) * f_col
        } else {
            tau0
        };
        let x = State::from_column_slice(&self.state.x);
        let a = &self.anchor;
        let att = if [x[3], x[4], x[5]] == a.angles {
            a.att
        } else {
            dynamics::attitude_near(&a.att, &a.angles, &x)
        };
        let xd = dynamics::derivative_at(&self.model, &att, &x, &tau, &a.v_c);
        let mut out = [0.0; 12];
        out.copy_from_slice(xd.as_slice());
        out
    }

    /// The integrator completed a step at the current states: they become the anchor.
    pub fn completed_integrator_step(&mut self) {
        self.anchor_here();
    }

    /// Takes the anchor at the current states (and the held current).
    pub(super) fn anchor_here(&mut self) {
        let x = &self.state.x;
        self.set_anchor([x[3], x[4], x[5]]);
    }

    /// The anchor's angles (for an FMU state).
    pub fn anchor_angles(&self) -> [f64; 3] {
        self.anchor.angles
    }

    /// Sets the anchor from its angles (an FMU state restored in Model Exchange); the held
    /// current is the one of the plant's state.
    pub fn set_anchor(&mut self, angles: [f64; 3]) {
        let att = Attitude::new(angles[0], angles[1], angles[2]);
        let v_c = if self.params.current_enabled {
            let (v, psi) = self.state.current.held();
            current_to_body(&att, current_ned(v, psi))
        } else {
            Vector3::zeros()
        };
        self.anchor = Anchor { angles, att, v_c };
    }

    /// Event Mode at the plant's time: the current and the noise advance to the samples that
    /// hold now (as the CS plant advances them), the anchor is taken here. Returns the next
    /// time event. A time that needs more than [`MAX_SAMPLES`] samples of a process is
    /// refused, naming it, with nothing changed.
    pub fn update_discrete(&mut self) -> Result<Option<f64>, String> {
        let (p, t) = (&self.params, self.state.time);
        let processes = [
            (
                p.current_enabled,
                "current_sample_time",
                p.current.sample_time,
                self.state.current.sample(),
            ),
            (
                p.noise_enabled,
                "noise_sample_time",
                p.noise.sample_time,
                self.state.noise.sample(),
            ),
        ];
        for (_, name, h, k) in processes.into_iter().filter(|q| q.0) {
            let behind = sample_index(t, h).saturating_sub(k) as f64;
            if behind > MAX_SAMPLES {
                return Err(format!(
                    "an event at t = {t:e} s is {behind:.3e} samples of {name} = {h:e} s after \
                     the last one, more than the {MAX_SAMPLES:e} one call takes"
                ));
            }
        }
        if p.current_enabled {
            self.state.current.at(&p.current, t);
        }
        if p.noise_enabled {
            self.state
                .noise
                .at_with(&p.noise, &self.noise_coefficients, t);
        }
        self.anchor_here();
        Ok(self.next_event_time())
    }

    /// The next time event: the next sample of the current and of the noise (those on), the
    /// fault's onset and the end of its ramp (with the fault on, while ahead). `None`: none.
    pub fn next_event_time(&self) -> Option<f64> {
        let (p, s) = (&self.params, &self.state);
        let next_sample = |on: bool, k: u64, h: f64| on.then(|| (k + 1) as f64 * h);
        let samples = [
            next_sample(p.current_enabled, s.current.sample(), p.current.sample_time),
            next_sample(p.noise_enabled, s.noise.sample(), p.noise.sample_time),
        ];
        let kinks = [p.fault.t_start, p.fault.t_full]
            .into_iter()
            .filter(|&tk| p.fault_enabled && tk > s.time);
        samples.into_iter().flatten().chain(kinks).reduce(f64::min)
    }

    /// The measurements with the noise held (no sample drawn): `(eta + n_eta, nu + n_nu)`.
    pub fn measured_held(&self) -> (Vector6, Vector6) {
        let (mut eta, mut nu) = (self.eta(), self.nu());
        if self.params.noise_enabled {
            let n = self.state.noise.held(&self.params.noise);
            for i in 0..6 {
                eta[i] += n[i];
                nu[i] += n[6 + i];
            }
        }
        (eta, nu)
    }
}

#[cfg(test)]
#[path = "me_tests.rs"]
mod tests;
