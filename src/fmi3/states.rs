//! The calling-sequence table of FMI 3.0 Co-Simulation without Event Mode (standard section
//! 4.3, `hasEventMode="false"`: Step Mode follows Initialization Mode directly) and of Model
//! Exchange (section 3.2: Event and Continuous-Time Mode), and its one guard's view of the
//! instance's phase.
//!
//! The core keeps an instance's [`Phase`]; FMI 3.0 names the phases as [`State`]s. A
//! Co-Simulation instance never enters Event Mode (its Event Mode functions are illegal in
//! every state it reaches), a Model Exchange instance never Step Mode. Configuration,
//! Reconfiguration, Clock Activation and Intermediate Update Mode are never entered: the FMUs
//! have no structural parameters, no clocks and no intermediate updates, so every function
//! that belongs to them is illegal in every state.
use crate::fmu::Phase;

/// The FMI 3.0 Co-Simulation states an instance can be in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After `fmi3InstantiateCoSimulation` or `fmi3Reset`.
    Instantiated,
    /// Between `fmi3EnterInitializationMode` and `fmi3ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi3DoStep`.
    StepMode,
    /// A step returned `fmi3Discard` (unreachable: no step discards).
    StepDiscarded,
    /// After `fmi3Terminate`.
    Terminated,
    /// After `fmi3Error`: only get, FMU state, reset and free.
    Error,
    /// After `fmi3Fatal`: only free.
    Fatal,
    /// Model Exchange: Event Mode.
    EventMode,
    /// Model Exchange: Continuous-Time Mode.
    ContinuousTimeMode,
}

impl State {
    /// The FMI 3.0 state of an instance in `phase`.
    pub fn of(phase: Phase) -> State {
        match phase {
            Phase::Instantiated => State::Instantiated,
            Phase::Initialization => State::InitializationMode,
            Phase::Stepping => State::StepMode,
            Phase::Discarded | Phase::Canceled => State::StepDiscarded,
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
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepMode => "Step Mode",
            State::StepDiscarded => "Step Discarded",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
            State::EventMode => "Event Mode",
            State::ContinuousTimeMode => "Continuous-Time Mode",
        }
    }
}

/// The name of the FMI 3.0 state of an instance in `phase` (the standard's dialect).
pub fn name_of(phase: Phase) -> &'static str {
    State::of(phase).name()
}

/// Every group of `fmi3*` functions that takes an instance, with the states it may be called in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// `fmi3EnterInitializationMode` (with the experiment's times).
    EnterInitializationMode,
    ExitInitializationMode,
    DoStep,
    /// `fmi3Get{Float64, Int32, Boolean, String, ...}`.
    Get,
    /// `fmi3Set{Float64, Int32, Boolean, String, ...}`.
    Set,
    Terminate,
    /// `fmi3Get/Set/FreeFMUState`, `fmi3SerializedFMUStateSize`, `fmi3(De)SerializeFMUState`.
    FmuState,
    Reset,
    FreeInstance,
    SetDebugLogging,
    /// `fmi3GetNumberOfVariableDependencies`, `fmi3GetVariableDependencies`.
    VariableDependencies,
    /// `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`.
    Derivatives,
    GetOutputDerivatives,
    /// `fmi3EnterEventMode`, `fmi3EnterStepMode`, `fmi3EvaluateDiscreteStates`,
    /// `fmi3UpdateDiscreteStates`: Event Mode (`hasEventMode="false"`).
    EventMode,
    /// `fmi3Enter/ExitConfigurationMode`: no structural parameters.
    ConfigurationMode,
    /// `fmi3Get/SetClock`, `fmi3Get/SetInterval*`, `fmi3Get/SetShift*`: no clocks.
    Clocks,
    /// The functions of Scheduled Execution (`fmi3ActivateModelPartition`): no instance
    /// takes them.
    OtherInterfaces,
    // Model Exchange (standard section 3.2): a Co-Simulation instance never enters Event or
    // Continuous-Time Mode, and the instance refuses the others on a Co-Simulation instance.
    /// `fmi3EnterEventMode` (Model Exchange).
    EnterEventMode,
    /// `fmi3UpdateDiscreteStates` (Model Exchange).
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// `fmi3GetContinuousStateDerivatives`, `fmi3GetEventIndicators`,
    /// `fmi3GetContinuousStates`, `fmi3GetNominalsOfContinuousStates`.
    GetStates,
    /// `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators`.
    Counts,
}

/// The states in which an instance is alive: all but Fatal (the Co-Simulation ones first).
const ALIVE: &[State] = &[
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::StepDiscarded,
    State::Terminated,
    State::Error,
    State::EventMode,
    State::ContinuousTimeMode,
];

/// Every state of either interface.
const ANY: &[State] = &[
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::StepDiscarded,
    State::Terminated,
    State::Error,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Fatal,
];

impl Call {
    /// The states in which the call is legal.
    pub fn allowed(self) -> &'static [State] {
        use State::*;
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => ALIVE,
            Call::FreeInstance => ANY,
            Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[InitializationMode],
            Call::Terminate => &[StepMode, StepDiscarded, EventMode, ContinuousTimeMode],
            Call::Get => &[
                InitializationMode,
                StepMode,
                StepDiscarded,
                Terminated,
                Error,
                EventMode,
                ContinuousTimeMode,
            ],
            Call::Set => &[
                Instantiated,
                InitializationMode,
                StepMode,
                EventMode,
                ContinuousTimeMode,
            ],
            Call::VariableDependencies => &ALIVE[..5],
            Call::Derivatives => &[
                InitializationMode,
                StepMode,
                StepDiscarded,
                Terminated,
                EventMode,
                ContinuousTimeMode,
            ],
            Call::EnterEventMode | Call::CompletedIntegratorStep | Call::SetContinuousStates => {
                &[ContinuousTimeMode]
            }
            Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode => &[EventMode],
            Call::SetTime => &[EventMode, ContinuousTimeMode],
            Call::GetStates => &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
            Call::Counts => ALIVE,
            Call::GetOutputDerivatives => &[StepMode, StepDiscarded, Terminated],
            Call::DoStep => &[StepMode],
            Call::EventMode | Call::ConfigurationMode | Call::Clocks | Call::OtherInterfaces => &[],
        }
    }

    /// Whether the call is legal in `state`.
    pub fn legal_in(self, state: State) -> bool {
        self.allowed().contains(&state)
    }
}

/// The states of Model Exchange alone, for exhaustive tests.
pub const ME_STATES: [State; 2] = [State::EventMode, State::ContinuousTimeMode];

/// Every Co-Simulation state, for exhaustive tests.
pub const ALL_STATES: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::StepDiscarded,
    State::Terminated,
    State::Error,
    State::Fatal,
];
