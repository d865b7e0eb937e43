//! ODIN's thruster fault (paper Section 4.1 (5)); the dead zone and saturation, which the
//! controller's thrust model shares, live in [`crate::marine::thrusters`].
use crate::marine::trig::sin;
use serde::{Deserialize, Serialize};

pub use crate::marine::thrusters::ThrusterLimits;

/// Loss of effectiveness of one thruster, `k_f(t)` (interpretation of paper Section 4.1 (5)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fault {
    /// Which thruster, 1-based (2).
    pub thruster: i32,
    /// Onset time, s (20).
    pub t_start: f64,
    /// Time the ramp reaches its final loss, s (50).
    pub t_full: f64,
    /// Final loss (0.29).
    pub k_final: f64,
    /// Ripple amplitude (0.01).
    pub ripple: f64,
    /// Ripple angular frequency, rad/s (pi/5).
    pub ripple_omega: f64,
}

impl Default for Fault {
    fn default() -> Self {
        Self {
            thruster: 2,
            t_start: 20.0,
            t_full: 50.0,
            k_final: 0.29,
            ripple: 0.01,
            ripple_omega: std::f64::consts::PI / 5.0,
        }
    }
}

impl Fault {
    /// `k_f(t)`: 0 before `t_start`; a ramp to `k_final` with ripple until `t_full`; then
    /// `k_final` with ripple. As printed the ramp is `(t - 30)` (negative on [20, 30)) and the
    /// last ripple `sin(pi/(t - 50))` is singular: the continuous reading of `docs/model.md`.
    pub fn k_f(&self, t: f64) -> f64 {
        if t < self.t_start {
            0.0
        } else if t < self.t_full {
            let s = t - self.t_start;
            self.k_final / (self.t_full - self.t_start) * s
                + self.ripple * sin(self.ripple_omega * s)
        } else {
            self.k_final + self.ripple * sin(self.ripple_omega * (t - self.t_full))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fault_is_continuous_and_reaches_its_final_loss() {
        let f = Fault::default();
        assert_eq!(f.k_f(19.999), 0.0);
        assert!(f.k_f(20.0).abs() < 1e-12);
        let gap = (f.k_f(50.0 - 1e-9) - f.k_f(50.0)).abs();
        assert!(gap < 1e-6, "jump at 50 s: {gap}");
        assert!((f.k_f(50.0) - 0.29).abs() < 1e-12);
        assert!((0.0..=0.3).contains(&f.k_f(35.0)));
    }
}
