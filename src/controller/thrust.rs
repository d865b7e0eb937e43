//! The controller's own model of the thrusters, from the paper's published numbers (Section
//! 4.1 (2)): dead zone and saturation per thruster, no fault knowledge. Two uses, each behind a
//! switch of [`super::params::ControllerParams`]:
//!
//! - `achievable(tau)`: the magnitude limit of Farrell et al. (2009), "Command filtered
//!   backstepping": the part of `tau` the thrusters can produce, keeping its direction. `E` is
//!   block-decoupled (T1..T4 give X, Y, N; T5..T8 give Z, K, M), so each group is scaled by the
//!   largest `lambda <= 1` that keeps its commands `E+ tau` inside `[-115, 160]` N (the
//!   commands at which the thrust saturates).
//! - `delivered(tau)`: `E DZS(E+ tau)`, the force and moment that dead zone and saturation let
//!   through; what the observer and compensator B are fed instead of the commanded `tau`.
use crate::marine::thrusters::ThrusterLimits;
use crate::marine::{Matrix6x8, Matrix8x6, Vector6, Vector8};

/// Thruster model: `E`, `E+` and the paper's limits.
#[derive(Clone, Debug)]
pub struct ThrusterModel {
    e: Matrix6x8,
    e_pinv: Matrix8x6,
    limits: ThrusterLimits,
    /// Command at which the forward thrust saturates (160 N).
    u_hi: f64,
    /// Command at which the reverse thrust saturates (-115 N).
    u_lo: f64,
}

impl ThrusterModel {
    /// From `E`, `E+` and the paper's dead zone and saturation.
    pub fn new(e: &Matrix6x8, e_pinv: &Matrix8x6) -> Self {
        let limits = ThrusterLimits::default();
        let u_hi = limits.saturation_pos + limits.deadzone_pos;
        let u_lo = -(limits.saturation_neg + limits.deadzone_neg);
        Self {
            e: *e,
            e_pinv: *e_pinv,
            limits,
            u_hi,
            u_lo,
        }
    }

    /// `tau` with its (X, Y, N) and (Z, K, M) parts each scaled down until `E+ tau` fits.
    pub fn achievable(&self, tau: &Vector6) -> Vector6 {
        let u: Vector8 = self.e_pinv * tau;
        let mut lambda = [1.0f64; 2];
        for i in 0..8 {
            let l = if u[i] > self.u_hi {
                self.u_hi / u[i]
            } else if u[i] < self.u_lo {
                self.u_lo / u[i]
            } else {
                1.0
            };
            lambda[i / 4] = lambda[i / 4].min(l);
        }
        let (h, v) = (lambda[0], lambda[1]);
        Vector6::new(
            h * tau[0],
            h * tau[1],
            v * tau[2],
            v * tau[3],
            v * tau[4],
            h * tau[5],
        )
    }

    /// `E DZS(E+ tau)` with `dead_zone`, else `E clip(E+ tau, -115, 160)` (saturation only:
    /// the dead zone's loss stays in the disturbance the observer estimates and compensates).
    pub fn delivered(&self, tau: &Vector6, dead_zone: bool) -> Vector6 {
        let u: Vector8 = self.e_pinv * tau;
        if dead_zone {
            self.e * u.map(|ui| self.limits.apply(ui))
        } else {
            self.e * u.map(|ui| ui.clamp(self.u_lo, self.u_hi))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::marine::odin::{OdinModel, OdinParams};
    use approx::assert_relative_eq;

    #[test]
    fn achievable_keeps_direction_and_fits() {
        let md = OdinModel::new(&OdinParams::default());
        let tm = ThrusterModel::new(&md.e, &md.e_pinv);
        let small = Vector6::new(20.0, -30.0, 40.0, 2.0, -3.0, 5.0);
        assert_eq!(tm.achievable(&small), small);
        let big = Vector6::new(-1022.0, -167.0, 534.0, 3.0, 1.0, -2.0);
        let a = tm.achievable(&big);
        let u = md.e_pinv * a;
        assert!(
            u.iter()
                .all(|&x| (-115.0 - 1e-9..=160.0 + 1e-9).contains(&x)),
            "{u}"
        );
        assert!(
            u.iter()
                .any(|&x| (x + 115.0).abs() < 1e-9 || (x - 160.0).abs() < 1e-9)
        );
        assert_relative_eq!(a[0] / big[0], a[1] / big[1], max_relative = 1e-12);
        assert_relative_eq!(a[0] / big[0], a[5] / big[5], max_relative = 1e-12);
        assert_relative_eq!(a[2] / big[2], a[3] / big[3], max_relative = 1e-12);
        // Delivered: dead zone and saturation of the plant (same numbers).
        let d = tm.delivered(&big, true);
        let lim = ThrusterLimits::default();
        assert_relative_eq!(
            d,
            md.e * (md.e_pinv * big).map(|x| lim.apply(x)),
            epsilon = 1e-12
        );
    }
}
