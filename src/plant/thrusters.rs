//! ODIN's thrusters: dead zone and saturation (paper Section 4.1 (2)) and the T2 fault (Section 4.1 (5)).
use serde::{Deserialize, Serialize};

/// Dead zone and saturation of one thruster, N.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThrusterLimits {
    /// Forward dead band: commands in `[0, deadzone_pos)` give no thrust (10 N).
    pub deadzone_pos: f64,
    /// Reverse dead band magnitude: commands in `(-deadzone_neg, 0)` give none (15 N).
    pub deadzone_neg: f64,
    /// Largest forward thrust (150 N).
    pub saturation_pos: f64,
    /// Largest reverse thrust magnitude (100 N).
    pub saturation_neg: f64,
}

impl Default for ThrusterLimits {
    fn default() -> Self {
        Self {
            deadzone_pos: 10.0,
            deadzone_neg: 15.0,
            saturation_pos: 150.0,
            saturation_neg: 100.0,
        }
    }
}

impl ThrusterLimits {
    /// `u_s` from the commanded `u` (paper Section 4.1 (2)): 150 for u >= 160; u - 10 on [10, 160);
    /// 0 on [-15, 10); u + 15 on (-115, -15); -100 for u <= -115.
    pub fn apply(&self, u: f64) -> f64 {
        if u >= self.deadzone_pos {
            (u - self.deadzone_pos).min(self.saturation_pos)
        } else if u >= -self.deadzone_neg {
            0.0
        } else {
            (u + self.deadzone_neg).max(-self.saturation_neg)
        }
    }
}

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
    /// last ripple `sin(pi/(t - 50))` is singular: the continuous reading of odin-plant.md.
    pub fn k_f(&self, t: f64) -> f64 {
        if t < self.t_start {
            0.0
        } else if t < self.t_full {
            let s = t - self.t_start;
            self.k_final / (self.t_full - self.t_start) * s
                + self.ripple * (self.ripple_omega * s).sin()
        } else {
            self.k_final + self.ripple * (self.ripple_omega * (t - self.t_full)).sin()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_zone_and_saturation_match_the_paper() {
        let l = ThrusterLimits::default();
        for (u, us) in [
            (200.0, 150.0),
            (160.0, 150.0),
            (100.0, 90.0),
            (10.0, 0.0),
            (9.9, 0.0),
            (0.0, 0.0),
            (-15.0, 0.0),
            (-20.0, -5.0),
            (-115.0, -100.0),
            (-300.0, -100.0),
        ] {
            assert_eq!(l.apply(u), us, "u = {u}");
        }
    }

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
