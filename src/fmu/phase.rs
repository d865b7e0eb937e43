//! Where an instance is in its life, in the core's words: [`Phase`]. Each standard has its own
//! names and its own table of legal calls over it (`fmi2::states`, `fmi3::states`); the core
//! moves between phases and keeps them in FMU states.
use serde::{Deserialize, Serialize};

/// The phase of an instance. A serialized FMU state holds it by position: the order of the
/// variants is part of the state format, so a new phase (the modes of Model Exchange, say) is
/// appended, never inserted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// After instantiation or a reset.
    Instantiated,
    /// Between entering and leaving initialization.
    Initialization,
    /// Ready for the next step (FMI 2.0's stepComplete, FMI 3.0's Step Mode).
    Stepping,
    /// A step was discarded: outputs can be read, the run can only be terminated.
    Discarded,
    /// A step was canceled (FMI 2.0's stepCanceled; never entered: steps are synchronous).
    Canceled,
    /// After terminate.
    Terminated,
    /// After an error: only get, FMU state, reset and free.
    Error,
    /// After a fatal error: only free.
    Fatal,
    /// Model Exchange: Event Mode (after initialization, and entered from Continuous-Time Mode).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (the importer integrates).
    ContinuousTimeMode,
}

impl Phase {
    /// Every phase, in the order of the state format.
    pub const ALL: [Phase; 10] = [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::Stepping,
        Phase::Discarded,
        Phase::Canceled,
        Phase::Terminated,
        Phase::Error,
        Phase::Fatal,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_format_holds_each_phase_by_its_old_position() {
        // The positions FMU states written before the core was split out carry (FMI 2.0's
        // state enum: instantiated .. fatal); a restored state must read back the same phase.
        for (k, p) in Phase::ALL.iter().enumerate() {
            assert_eq!(*p as usize, k);
            let bytes = crate::fmu::encoding::encode(p);
            assert_eq!(bytes, (k as u32).to_le_bytes(), "{p:?}");
            assert_eq!(crate::fmu::encoding::decode::<Phase>(&bytes).unwrap(), *p);
        }
    }
}
