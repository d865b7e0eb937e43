//! The reference the law tracks: the paper's trajectory of Section 4.1 (6) (`reference = 1`,
//! evaluated from [`crate::trajectory`], the formula the guidance FMU publishes too) or the
//! reference inputs under a first-order hold (`reference = 2`), and the tracking error
//! `e = eta - eta_d` (angles as smallest signed differences).
use crate::marine::{Vector6, ssa};
pub use crate::trajectory::{eta_d, eta_d_ddot};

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
    fn error_wraps_the_angles() {
        let e = tracking_error(&Vector6::new(1.0, 1.0, -1.0, 0.1, 0.0, 6.2), &eta_d(0.0).0);
        assert_relative_eq!(
            e,
            Vector6::new(1.0, 1.0, -1.0, 0.1, 0.0, 6.2 - 2.0 * std::f64::consts::PI),
            epsilon = 1e-12
        );
    }
}
