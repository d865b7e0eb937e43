//! The desired trajectory of paper Section 4.1 (6): `eta_d(t) = [3(1 - cos 0.15t), 3 sin 0.15t,
//! -0.2t, 0, 0, 0]` and its derivative, and the tracking error `e = eta - eta_d` (angles as
//! smallest signed differences).
use crate::marine::trig::sin_cos;
use crate::marine::{Vector6, ssa};

/// Angular rate of the helix, rad/s.
const OMEGA_D: f64 = 0.15;
/// Radius, m.
const RADIUS_D: f64 = 3.0;
/// Heave rate of the reference, m/s (z points down: the reference rises).
const HEAVE_D: f64 = -0.2;

/// `(eta_d(t), eta_d_dot(t))`.
#[inline(always)]
pub fn eta_d(t: f64) -> (Vector6, Vector6) {
    let (s, c) = sin_cos(OMEGA_D * t);
    let pos = Vector6::new(
        RADIUS_D * (1.0 - c),
        RADIUS_D * s,
        HEAVE_D * t,
        0.0,
        0.0,
        0.0,
    );
    let vel = Vector6::new(
        RADIUS_D * OMEGA_D * s,
        RADIUS_D * OMEGA_D * c,
        HEAVE_D,
        0.0,
        0.0,
        0.0,
    );
    (pos, vel)
}

/// `eta_d_ddot(t)`, the second derivative (for the analytic `alpha_dot` of R31).
pub fn eta_d_ddot(t: f64) -> Vector6 {
    let (s, c) = sin_cos(OMEGA_D * t);
    let w2 = RADIUS_D * OMEGA_D * OMEGA_D;
    Vector6::new(w2 * c, -w2 * s, 0.0, 0.0, 0.0, 0.0)
}

/// `e = eta - eta_d` with `ssa` on the three angles.
pub fn tracking_error(eta: &Vector6, eta_d: &Vector6) -> Vector6 {
    let mut e = eta - eta_d;
    for i in 3..6 {
        e[i] = ssa(e[i]);
    }
    e
}

/// The reference the law tracks at the inner-step times of one communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reference {
    /// The paper's trajectory, [`eta_d`] and [`eta_d_ddot`] evaluated at each inner-step time
    /// (`reference = 1`).
    Paper,
    /// The inputs `eta_d_in`, `eta_d_dot_in`, `eta_d_ddot_in` given at the communication point
    /// `t0` (`reference = 2`), extended over the step by a first-order hold along their
    /// derivatives: `eta_d(t) = eta_d + (t - t0) eta_d_dot`, `eta_d_dot(t) = eta_d_dot +
    /// (t - t0) eta_d_ddot`, `eta_d_ddot` held (`docs/controller.md`: the reference).
    Held {
        /// The communication point the inputs belong to, s.
        t0: f64,
        /// `eta_d(t0)`.
        pos: Vector6,
        /// `eta_d_dot(t0)`.
        vel: Vector6,
        /// `eta_d_ddot(t0)`.
        acc: Vector6,
    },
}

impl Reference {
    /// `(eta_d(t), eta_d_dot(t))`.
    #[inline(always)]
    pub fn at(&self, t: f64) -> (Vector6, Vector6) {
        match self {
            Self::Paper => eta_d(t),
            Self::Held { t0, pos, vel, acc } => {
                let dt = t - t0;
                (pos + dt * vel, vel + dt * acc)
            }
        }
    }

    /// `eta_d_ddot(t)`.
    pub fn ddot_at(&self, t: f64) -> Vector6 {
        match self {
            Self::Paper => eta_d_ddot(t),
            Self::Held { acc, .. } => *acc,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn derivative_and_error() {
        let h = 1e-6;
        for &t in &[0.0, 3.0, 41.0] {
            let fd = (eta_d(t + h).0 - eta_d(t - h).0) / (2.0 * h);
            assert_relative_eq!(eta_d(t).1, fd, epsilon = 1e-8);
            let fd2 = (eta_d(t + h).1 - eta_d(t - h).1) / (2.0 * h);
            assert_relative_eq!(eta_d_ddot(t), fd2, epsilon = 1e-8);
        }
        let e = tracking_error(&Vector6::new(1.0, 1.0, -1.0, 0.1, 0.0, 6.2), &eta_d(0.0).0);
        assert_relative_eq!(
            e,
            Vector6::new(1.0, 1.0, -1.0, 0.1, 0.0, 6.2 - 2.0 * std::f64::consts::PI),
            epsilon = 1e-12
        );
    }
}
