//! The desired trajectory of paper Section 4.1 (6), a helix:
//! `eta_d(t) = [r (1 - cos w t), r sin w t, v_z t, 0, 0, 0]` with `r = 3 m`, `w = 0.15 rad/s`,
//! `v_z = -0.2 m/s`, and its first two time derivatives.
//!
//! Pure math, shared by the two users of the one formula: the controller's internal reference
//! (`reference = 1`, [`crate::controller::reference`]) and the guidance FMU
//! ([`crate::guidance`]), which publishes it as outputs for a controller with `reference = 2`.
//! Both evaluate the same function with the same operations, so the guidance FMU's outputs at
//! `t` are the internal reference at `t` bit for bit.
use crate::marine::Vector6;
use crate::marine::trig::sin_cos;
use crate::num::Num;

/// The helix's three numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Helix {
    /// Radius `r`, m.
    pub radius: f64,
    /// Angular rate `w`, rad/s.
    pub omega: f64,
    /// Heave rate `v_z`, m/s (z points down: a negative rate rises).
    pub heave_rate: f64,
}

impl Helix {
    /// The paper's trajectory: `r = 3 m`, `w = 0.15 rad/s`, `v_z = -0.2 m/s`.
    pub const PAPER: Self = Self {
        radius: 3.0,
        omega: 0.15,
        heave_rate: -0.2,
    };

    /// `(eta_d(t), eta_d_dot(t))`.
    #[inline(always)]
    pub fn at(&self, t: f64) -> (Vector6, Vector6) {
        let (s, c) = sin_cos(self.omega * t);
        let pos = Vector6::new(
            self.radius * (1.0 - c),
            self.radius * s,
            self.heave_rate * t,
            0.0,
            0.0,
            0.0,
        );
        let vel = Vector6::new(
            self.radius * self.omega * s,
            self.radius * self.omega * c,
            self.heave_rate,
            0.0,
            0.0,
            0.0,
        );
        (pos, vel)
    }

    /// `eta_d_ddot(t)`.
    pub fn ddot_at(&self, t: f64) -> Vector6 {
        let (s, c) = sin_cos(self.omega * t);
        let w2 = self.radius * self.omega * self.omega;
        Vector6::new(w2 * c, -w2 * s, 0.0, 0.0, 0.0, 0.0)
    }

    /// Each number finite, else an error naming it.
    pub fn validate(&self) -> Result<(), String> {
        for (name, x) in [
            ("radius", self.radius),
            ("omega", self.omega),
            ("heave_rate", self.heave_rate),
        ] {
            if !x.is_finite() {
                return Err(format!("{name} = {} is not finite", Num(x)));
            }
        }
        Ok(())
    }
}

impl Default for Helix {
    fn default() -> Self {
        Self::PAPER
    }
}

/// The paper's `(eta_d(t), eta_d_dot(t))`.
#[inline(always)]
pub fn eta_d(t: f64) -> (Vector6, Vector6) {
    Helix::PAPER.at(t)
}

/// The paper's `eta_d_ddot(t)` (for the analytic `alpha_dot` of R31).
pub fn eta_d_ddot(t: f64) -> Vector6 {
    Helix::PAPER.ddot_at(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn derivatives_match_finite_differences() {
        let h = 1e-6;
        let other = Helix {
            radius: 2.0,
            omega: 0.4,
            heave_rate: 0.1,
        };
        for helix in [Helix::PAPER, other] {
            for &t in &[0.0, 3.0, 41.0] {
                let fd = (helix.at(t + h).0 - helix.at(t - h).0) / (2.0 * h);
                assert_relative_eq!(helix.at(t).1, fd, epsilon = 1e-8);
                let fd2 = (helix.at(t + h).1 - helix.at(t - h).1) / (2.0 * h);
                assert_relative_eq!(helix.ddot_at(t), fd2, epsilon = 1e-8);
            }
        }
    }

    #[test]
    fn the_paper_trajectory() {
        let (pos, vel) = eta_d(0.0);
        assert_eq!(pos, Vector6::zeros());
        assert_relative_eq!(
            vel,
            Vector6::new(0.0, 0.45, -0.2, 0.0, 0.0, 0.0),
            epsilon = 1e-15
        );
        let t = std::f64::consts::PI / 0.15; // half a turn
        assert_relative_eq!(eta_d(t).0[0], 6.0, epsilon = 1e-12);
        assert!(Helix::PAPER.validate().is_ok());
        let bad = Helix {
            omega: f64::NAN,
            ..Helix::PAPER
        };
        assert!(bad.validate().unwrap_err().starts_with("omega = NaN"));
    }
}
