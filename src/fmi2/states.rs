//! The calling-sequence table of FMI 2.0 Co-Simulation (standard section 4.2.4) over the
//! core's phases, for the one guard of [`super::exports`].
use crate::fmu::Phase;

/// The states of a co-simulation slave. `stepInProgress` never occurs: steps are synchronous.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// A step failed (`fmi2Discard`): outputs can be read, the run can only be terminated.
    StepFailed,
    /// A step was canceled (unreachable: no asynchronous steps).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// After `fmi2Error`: only get, state restore, reset and free.
    Error,
    /// After `fmi2Fatal`: only free.
    Fatal,
    /// Model Exchange: Event Mode (after initialization and `fmi2EnterEventMode`).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (the importer integrates).
    ContinuousTimeMode,
}

impl State {
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The FMI 2.0 state of an instance in `phase` (one state for each phase).
    pub const fn of(phase: Phase) -> State {
        match phase {
            Phase::Instantiated => State::Instantiated,
            Phase::Initialization => State::InitializationMode,
            Phase::Stepping => State::StepComplete,
            Phase::Discarded => State::StepFailed,
            Phase::Canceled => State::StepCanceled,
            Phase::Terminated => State::Terminated,
            Phase::Error => State::Error,
            Phase::Fatal => State::Fatal,
            Phase::EventMode => State::EventMode,
            Phase::ContinuousTimeMode => State::ContinuousTimeMode,
        }
    }

    /// The name the standard uses, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
        }
    }
}

const INST: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const COMPLETE: u16 = State::StepComplete.bit();
const FAILED: u16 = State::StepFailed.bit();
const CANCELED: u16 = State::StepCanceled.bit();
const TERM: u16 = State::Terminated.bit();
const ERROR: u16 = State::Error.bit();
const FATAL: u16 = State::Fatal.bit();
const EVENT: u16 = State::EventMode.bit();
const CONT: u16 = State::ContinuousTimeMode.bit();

/// Every function that takes an instance, with the states it may be called in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    /// `fmi2SetReal`: inputs also in Continuous-Time Mode (Model Exchange).
    SetReal,
    // Model Exchange (standard section 3.2.3).
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// `fmi2GetEventIndicators`, `fmi2GetContinuousStates`.
    GetStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
}

impl Call {
    /// The states in which the call is legal (the table of standard section 4.2.4).
    /// A Co-Simulation instance never enters Event or Continuous-Time Mode, a Model
    /// Exchange instance never a step state: the two tables share one set of bits.
    pub const fn allowed(self) -> u16 {
        let after_instantiate =
            INST | INIT | COMPLETE | FAILED | CANCELED | TERM | ERROR | EVENT | CONT;
        let readable = INIT | EVENT | CONT | TERM | ERROR;
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => after_instantiate,
            Call::FreeInstance => after_instantiate | FATAL,
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => COMPLETE | FAILED | CANCELED | EVENT | CONT,
            Call::Get | Call::GetDirectionalDerivative => {
                INIT | COMPLETE | FAILED | CANCELED | TERM | ERROR | EVENT | CONT
            }
            Call::Set => INST | INIT | COMPLETE | EVENT,
            Call::SetReal => INST | INIT | COMPLETE | EVENT | CONT,
            Call::SetRealInputDerivatives => INST | INIT | COMPLETE,
            Call::EnterEventMode => EVENT | CONT,
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => CONT,
            Call::SetTime => EVENT | CONT,
            Call::GetStates | Call::GetDerivatives => readable,
            Call::GetNominalsOfContinuousStates => INST | readable,
            Call::GetRealOutputDerivatives => COMPLETE | FAILED | CANCELED | TERM | ERROR,
            Call::DoStep => COMPLETE,
            Call::CancelStep => 0,
            Call::GetStatus => COMPLETE | FAILED | CANCELED | TERM,
        }
    }

    /// Whether the call is legal in `state`.
    pub fn legal_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

/// The states of a Model Exchange instance (beside those it shares with Co-Simulation:
/// instantiated, initializationMode, terminated, error, fatal), for exhaustive tests.
pub const ME_STATES: [State; 2] = [State::EventMode, State::ContinuousTimeMode];

/// Every Co-Simulation state, for exhaustive tests.
pub const ALL_STATES: [State; 8] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
];

/// The name of the FMI 2.0 state of an instance in `phase` (the standard's dialect).
pub fn name_of(phase: Phase) -> &'static str {
    State::of(phase).name()
}
