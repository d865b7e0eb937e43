//! ODIN's thrusters as both sides know them: dead zone and saturation of each thruster, from
//! the paper's published numbers (doi 10.3390/jmse11112119, Section 4.1 (2)). The plant applies
//! them to the commands; the controller's thrust model uses the same numbers (no fault knowledge).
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
}
