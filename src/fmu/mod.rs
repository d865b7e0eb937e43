//! The standard-neutral FMU core, shared by the FMI 2.0 (`fmi2`) and FMI 3.0 (`fmi3`) exports
//! as equal siblings: the [`Model`] a model fills and the
//! [`ModelInfo`] it describes itself with, the instance (calling sequence in [`Phase`]s,
//! argument checks, logging, clock, FMU-state snapshots and their serialized format), the
//! C-side guard and pointer checks ([`ffi`]), the [`variables`] and their store, [`params`],
//! [`encoding`] and the neutral [`Status`].
//!
//! The core names no standard and no model (`tests/layering.rs`). A model plugs in behind
//! [`Model`], describes itself with a [`ModelInfo`] (its [`variables`] table, parameters through
//! [`params`]) and encodes its state with [`encoding`]; with [`crate::model_info!`] for its
//! `layout()` and `info()`, that is the whole model-facing API. A standard wraps the instance in
//! its C exports with a [`Dialect`] (its names of phases and types, its instance magic, its
//! rules of logging), its own table of legal calls over [`Phase`], and its own C status.
//! Model Exchange, or another standard, would be one more sibling over the same instance.
pub mod encoding;
pub mod ffi;
pub(crate) mod instance;
pub mod params;
pub mod phase;
pub mod status;
pub mod variables;

pub(crate) use instance::{CallResult, Dialect, Failure, Instance, LogRules, Logger};
pub use phase::Phase;
pub use status::Status;
use variables::{Store, Variable};

/// What a model tells the core: the result of a hook, with at most one warning to log.
pub type HookResult = Result<Option<String>, String>;

/// The hooks a model fills. The core owns the variable [`Store`]; parameters and inputs are
/// read from it, outputs written to it. Every hook that fails must leave the model unchanged.
pub trait Model: Send {
    /// (Re)builds the model from the parameters in `v` at start time `t0`: validates them
    /// (an error names the parameter and its value) and sets the initial state.
    fn initialize(&mut self, v: &Store, t0: f64) -> Result<(), String>;
    /// Writes the outputs at time `t` for the current state and inputs.
    fn calculate(&mut self, v: &mut Store, t: f64) -> HookResult;
    /// Advances the state from `t` to `t + h`, inputs held.
    fn do_step(&mut self, v: &mut Store, t: f64, h: f64) -> HookResult;
    /// The time-varying state as bytes (FMU state serialization).
    fn save(&self) -> Vec<u8>;
    /// Restores [`Model::save`]'s bytes at the instance's time `t`; the model has been
    /// initialized from the same parameters. The bytes are untrusted (a state read from a
    /// file): every field is checked, an error names it and its value, and the model is left
    /// unchanged.
    fn restore(&mut self, bytes: &[u8], t: f64) -> Result<(), String>;
    /// A deep copy (in-memory FMU state).
    fn boxed_clone(&self) -> Box<dyn Model>;

    // Model Exchange ([`me`]): the defaults are those of a model without continuous states
    // or time events, so a Co-Simulation-only model fills none of these.

    /// The instance runs as Model Exchange: called once, before [`Model::initialize`].
    fn enter_model_exchange(&mut self) {}
    /// The continuous states (as many as the table has state derivatives).
    fn continuous_states(&self, _x: &mut [f64]) {}
    /// Sets the continuous states; the model has been initialized.
    fn set_continuous_states(&mut self, _x: &[f64]) {}
    /// Sets the time (Model Exchange's `SetTime`); the model has been initialized.
    fn set_time(&mut self, _t: f64) {}
    /// The state derivatives at the current time, states and inputs in `v`.
    fn derivatives(&mut self, _v: &Store, _dx: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    /// The nominal values of the continuous states.
    fn nominals(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }
    /// The importer's integrator completed a step at the current states.
    fn completed_integrator_step(&mut self) {}
    /// Event Mode at the current time: the discrete states are updated; returns the next
    /// time event, if any. A failure leaves the model unchanged.
    fn update_discrete(&mut self) -> Result<Option<f64>, String> {
        Ok(None)
    }
}

/// Static facts about a model (what both standards' model descriptions say of it).
pub struct ModelInfo {
    /// `modelIdentifier`, also the name of the binary in the `.fmu`.
    pub identifier: &'static str,
    /// `modelName`.
    pub name: &'static str,
    /// `guid`: changes whenever the variable table changes (checked by a test).
    pub guid: &'static str,
    /// `description`.
    pub description: &'static str,
    /// The variable table.
    pub variables: Vec<Variable>,
    /// The table's arrays and scalars (FMI 3.0 shows each block as one variable).
    pub blocks: variables::Blocks,
    /// A fresh model, before initialization.
    pub new: fn() -> Box<dyn Model>,
    /// `DefaultExperiment`: start, stop, step.
    pub default_experiment: (f64, f64, f64),
    /// An HTML fragment with the model's equations, for `documentation/index.html`.
    pub equations: &'static str,
    /// Whether the model also provides Model Exchange (its continuous states are the
    /// variables its state derivatives name).
    pub model_exchange: bool,
}

impl ModelInfo {
    /// A model whose `modelName` is its `modelIdentifier`, with the GUID hashed from its
    /// variable table ([`variables::guid`]).
    pub fn new(
        identifier: &'static str,
        description: &'static str,
        variables: Vec<Variable>,
        new: fn() -> Box<dyn Model>,
        default_experiment: (f64, f64, f64),
        equations: &'static str,
    ) -> Self {
        Self {
            identifier,
            name: identifier,
            guid: Box::leak(variables::guid(identifier, &variables).into_boxed_str()),
            description,
            blocks: variables::Blocks::new(&variables),
            variables,
            new,
            default_experiment,
            equations,
            model_exchange: false,
        }
    }

    /// The same model with Model Exchange as well as Co-Simulation if `on`.
    pub fn with_model_exchange_if(self, on: bool) -> Self {
        Self {
            model_exchange: on,
            ..self
        }
    }

    /// The number of continuous states (of state derivatives in the table).
    pub fn continuous_states(&self) -> usize {
        variables::derivatives(&self.variables).count()
    }

    /// The value reference of the variable `name` (hosts in tests, benches and tools).
    pub fn vr(&self, name: &str) -> Option<u32> {
        variables::find(&self.variables, name).map(|v| v.vr)
    }

    /// The value references of the array elements `base[1]` .. `base[n]`.
    pub fn vrs(&self, base: &str, n: usize) -> Option<Vec<u32>> {
        (1..=n).map(|i| self.vr(&format!("{base}[{i}]"))).collect()
    }
}

/// Defines a model module's `layout()` (the first value references of the blocks of its
/// `table()`, computed once) and `info()` (its [`ModelInfo`], the variables from the same
/// `table()`). `table` is a `fn() -> (Vec<Variable>, Layout)`; `new` makes a fresh model and
/// may call `layout()`.
#[macro_export]
macro_rules! model_info {
    (
        identifier: $identifier:expr,
        description: $description:expr,
        table: $table:path,
        new: $new:expr,
        default_experiment: $experiment:expr,
        equations: $equations:expr
        $(, model_exchange: $me:literal)? $(,)?
    ) => {
        /// The layout of the table (built once).
        pub fn layout() -> Layout {
            static L: ::std::sync::OnceLock<Layout> = ::std::sync::OnceLock::new();
            *L.get_or_init(|| $table().1)
        }

        /// The model's static facts.
        pub fn info() -> $crate::fmu::ModelInfo {
            $crate::fmu::ModelInfo::new(
                $identifier,
                $description,
                $table().0,
                $new,
                $experiment,
                $equations,
            )
            $(.with_model_exchange_if($me))?
        }
    };
}

/// The `copyright` and `license` attributes of both standards' model descriptions (LICENSE).
pub const COPYRIGHT: &str = "Copyright (c) 2026 the odin-fmu authors";
pub const LICENSE: &str = "MIT";

/// Log categories (`LogCategories` in the XML), in order.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Warnings (logged unless switched off)"),
    ("logStatusError", "Errors (always logged)"),
    ("logStatusFatal", "Fatal errors (always logged)"),
    (
        "logEvents",
        "Model events: fault onset (plant), funnel exit (controller)",
    ),
    ("logCalls", "Every FMI call with its arguments"),
    ("logAll", "Everything"),
];
