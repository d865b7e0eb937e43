//! Which control law runs: the FMU's Integer parameter `method` (1..4, unchanged in the model
//! description) parsed once, when the controller is built, into [`Method`].
use std::fmt;

/// The control law and the pieces of the loop it uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// 1: the paper's method (doi 10.3390/jmse11112119, Section 3.2), both command filters.
    Proposed,
    /// 2: the reconstructed comparison method R28 ([`super::r28`]): adaptive, unfiltered.
    R28,
    /// 3: the reconstructed comparison method R31 ([`super::r31`]): observer, unfiltered.
    R31,
    /// 4: the proposed law with both command filters bypassed.
    Unfiltered,
}

impl Method {
    /// The command filters (Eqs. 12, 20) can be in the loop: only the proposed method has them.
    pub fn has_filters(self) -> bool {
        self == Method::Proposed
    }

    /// Compensators A, B (Eqs. 15, 22) can be in the loop: the proposed law, filtered or not.
    pub fn has_compensators(self) -> bool {
        matches!(self, Method::Proposed | Method::Unfiltered)
    }

    /// The disturbance observer can be in the loop (R28 adapts instead).
    pub fn has_observer(self) -> bool {
        self != Method::R28
    }
}

impl TryFrom<i32> for Method {
    type Error = String;

    /// The FMU's Integer; anything but 1..4 is the parameter error the host sees.
    fn try_from(m: i32) -> Result<Self, String> {
        match m {
            1 => Ok(Method::Proposed),
            2 => Ok(Method::R28),
            3 => Ok(Method::R31),
            4 => Ok(Method::Unfiltered),
            m => Err(format!(
                "method = {m} must be 1 (proposed), 2 (R28), 3 (R31) or 4 (unfiltered)"
            )),
        }
    }
}

impl From<Method> for i32 {
    fn from(m: Method) -> i32 {
        match m {
            Method::Proposed => 1,
            Method::R28 => 2,
            Method::R31 => 3,
            Method::Unfiltered => 4,
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Method::Proposed => "proposed",
            Method::R28 => "R28",
            Method::R31 => "R31",
            Method::Unfiltered => "unfiltered",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integers_round_trip_and_others_are_refused() {
        for m in 1..=4 {
            assert_eq!(i32::from(Method::try_from(m).unwrap()), m);
        }
        for m in [0, 5, -1] {
            assert!(
                Method::try_from(m)
                    .unwrap_err()
                    .starts_with(&format!("method = {m} "))
            );
        }
    }
}
