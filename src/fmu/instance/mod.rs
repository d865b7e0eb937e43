//! One FMU instance: the safe methods behind the C exports of every standard. Arguments are
//! checked here, the calling sequence by each standard's guard ([`super::ffi::guarded`] with
//! its own table of legal calls); statuses only worsen.
//!
//! The instance is the same for every standard: what differs is a [`Dialect`] (the standard's
//! names of phases and types, its instance magic and its rules of logging) and the host's
//! logger, which each standard wraps in a [`Logger`]. The calling sequence is kept as a
//! neutral [`Phase`]; each standard maps it to its own states.
use super::phase::Phase;
use super::status::Status;
use super::variables::{Causality, Store, Value, Variability, Variable};
use super::{LOG_CATEGORIES, Model, ModelInfo};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::ffi::{CStr, CString};

/// Why a call failed: its status (`Discard`, `Error` or `Fatal`) and a message for the log.
#[derive(Debug)]
pub struct Failure {
    pub status: Status,
    pub message: String,
}

impl Failure {
    /// An error (`Status::Error`) with `message`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: Status::Error,
            message: message.into(),
        }
    }
}

/// A call's outcome: `Ok` or `Warning` (already logged), or a failure to log.
pub type CallResult = Result<Status, Failure>;

/// What one FMI standard calls things: the standard's own part of an [`Instance`].
pub struct Dialect {
    /// Identifies a live instance of this standard, so that a stale or foreign pointer (or an
    /// instance of another standard) is rejected, not used.
    pub magic: u64,
    /// The standard's name of the state an instance in a phase is in, for log messages.
    pub state_name: fn(Phase) -> &'static str,
    /// The standard's name of a value's type (`Real` / `Float64`, ...).
    pub type_name: fn(&Value) -> &'static str,
    /// The standard's rules of logging.
    pub logging: LogRules,
}

/// `stopTime`, if any, is not before `startTime` (the experiment's and a restored state's).
pub(super) fn stop_after_start(start: f64, stop: Option<f64>) -> Result<(), String> {
    match stop {
        Some(s) if s.is_nan() || s < start => {
            Err(format!("stopTime = {s:e} is before startTime = {start:e}"))
        }
        _ => Ok(()),
    }
}

/// How a standard's logging works.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogRules {
    /// Errors reach the logger whatever the host switched off (`loggingOn` and
    /// `SetDebugLogging` read as the switches of debug logging); the categories decide the rest
    /// (the status categories on by default); a reset restores the logging of the
    /// instantiation. FMI 2.0's, as the exports have behaved since their start and the
    /// project's masters rely on.
    ErrorsAlways,
    /// With logging off the logger is never called; with it on, only the enabled categories
    /// are sent; the host's settings survive a reset. FMI 3.0's (its section 2.3.1).
    OnlyWhenOn,
}

/// The host's logger as a standard wraps it: (instance name, status, category, message).
pub type Logger = Box<dyn Fn(&CStr, Status, &CStr, &CStr)>;

mod clock;
mod me;
mod snapshot;
use clock::Clock;
pub use snapshot::Snapshot;

/// Everything of an instance but the model that an FMU state restores.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Core {
    /// Serialized first, by position ([`Phase`]'s order is part of the state format).
    state: Phase,
    clock: Clock,
    start_time: f64,
    stop_time: Option<f64>,
    store: Store,
    params_dirty: bool,
    outputs_dirty: bool,
}

/// An FMU instance.
pub struct Instance {
    pub(crate) magic: u64,
    name: CString,
    info: &'static ModelInfo,
    dialect: &'static Dialect,
    logger: Option<Logger>,
    /// `loggingOn` of the instantiation.
    logging_at_start: bool,
    /// Whether the logger may be called at all (`loggingOn` under [`LogRules::OnlyWhenOn`];
    /// always true under [`LogRules::ErrorsAlways`],
    /// whose categories alone decide).
    logging_on: bool,
    categories: [bool; LOG_CATEGORIES.len()],
    core: Core,
    model: Box<dyn Model>,
    strings: Vec<CString>,
    snapshots: HashSet<usize>,
    /// A Model Exchange instance ([`me`]), else Co-Simulation.
    model_exchange: bool,
}

impl Instance {
    /// A new instance in state `instantiated`.
    pub fn new(
        info: &'static ModelInfo,
        dialect: &'static Dialect,
        name: &str,
        logger: Option<Logger>,
        logging_on: bool,
    ) -> Self {
        let mut inst = Self {
            magic: dialect.magic,
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            info,
            dialect,
            logger,
            logging_at_start: logging_on,
            logging_on,
            categories: [false; LOG_CATEGORIES.len()],
            core: Self::fresh_core(info),
            model: (info.new)(),
            strings: Vec::new(),
            snapshots: HashSet::new(),
            model_exchange: false,
        };
        inst.reset_logging();
        inst
    }

    fn fresh_core(info: &ModelInfo) -> Core {
        Core {
            state: Phase::Instantiated,
            clock: Clock::at(0.0),
            start_time: 0.0,
            stop_time: None,
            store: Store::new(&info.variables),
            params_dirty: true,
            outputs_dirty: true,
        }
    }

    /// The logging of instantiation (again after a reset). [`LogRules::ErrorsAlways`]: the
    /// status categories on whatever `loggingOn` says, every category with it.
    /// [`LogRules::OnlyWhenOn`]: every category with
    /// `loggingOn`, nothing without it.
    fn reset_logging(&mut self) {
        let on = self.logging_at_start;
        self.logging_on = on || self.errors_always();
        for (i, (cat, _)) in LOG_CATEGORIES.iter().enumerate() {
            self.categories[i] = on || (self.errors_always() && cat.starts_with("logStatus"));
        }
    }

    /// Whether errors are logged whatever the host switched off ([`LogRules::ErrorsAlways`]).
    fn errors_always(&self) -> bool {
        self.dialect.logging == LogRules::ErrorsAlways
    }

    /// The current phase of the calling sequence.
    pub fn phase(&self) -> Phase {
        self.core.state
    }

    /// The model this instance runs.
    pub fn info(&self) -> &'static ModelInfo {
        self.info
    }

    /// The standard's name of the state of the current phase.
    pub fn state_name(&self) -> &'static str {
        (self.dialect.state_name)(self.core.state)
    }

    /// Moves to a worse phase after a failure (statuses only worsen).
    pub fn fail_to(&mut self, status: Status) {
        match status {
            Status::Fatal => self.core.state = Phase::Fatal,
            Status::Error if self.core.state != Phase::Fatal => self.core.state = Phase::Error,
            _ => {}
        }
    }

    /// The instance's time.
    pub fn time(&self) -> f64 {
        self.core.clock.now()
    }

    /// Sends a message to the host's logger if its category is on (errors always).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = &self.logger else {
            return;
        };
        let always = self.errors_always() && matches!(status, Status::Error | Status::Fatal);
        let on = always
            || (self.logging_on
                && LOG_CATEGORIES
                    .iter()
                    .zip(&self.categories)
                    .any(|((c, _), on)| *on && (*c == category || *c == "logAll")));
        if !on {
            return;
        }
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        logger(&self.name, status, &cat, &msg);
    }

    /// Logs a failure of `function` under its status category.
    pub fn log_failure(&self, function: &str, f: &Failure) {
        let cat = match f.status {
            Status::Fatal => "logStatusFatal",
            Status::Warning | Status::Discard => "logStatusWarning",
            _ => "logStatusError",
        };
        self.log(f.status, cat, &format!("{function}: {}", f.message));
    }

    /// Whether any debug category is on (so call tracing is worth formatting).
    pub fn tracing(&self) -> bool {
        self.logging_on
            && (self.categories[LOG_CATEGORIES.len() - 2]
                || self.categories[LOG_CATEGORIES.len() - 1])
    }

    /// `SetDebugLogging`: `categories` empty means all. [`LogRules::ErrorsAlways`]: the listed
    /// categories switched on or off. [`LogRules::OnlyWhenOn`]: on with categories enables exactly
    /// those (the others off); off with categories switches those off, and logging with the
    /// last of them; off without categories stops every call of the logger.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        if categories.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
            self.logging_on = on || self.errors_always();
            return Ok(Status::Ok);
        }
        let mut idx = Vec::new();
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => return Err(Failure::error(format!("unknown log category \"{c}\""))),
            }
        }
        if !self.errors_always() && on {
            self.categories = [false; LOG_CATEGORIES.len()];
        }
        for i in idx {
            self.categories[i] = on;
        }
        if !self.errors_always() {
            self.logging_on = self.categories.iter().any(|&c| c);
        }
        Ok(Status::Ok)
    }

    /// The experiment's times (FMI 2.0's `fmi2SetupExperiment`, part of FMI 3.0's
    /// `fmi3EnterInitializationMode`).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        if !start.is_finite() {
            return Err(Failure::error(format!(
                "startTime = {start:e} is not finite"
            )));
        }
        stop_after_start(start, stop).map_err(Failure::error)?;
        self.core.start_time = start;
        self.core.clock = Clock::at(start);
        self.core.stop_time = stop;
        Ok(Status::Ok)
    }

    /// Enters initialization.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.core.state = Phase::Initialization;
        Ok(Status::Ok)
    }

    /// Builds the model from the current parameters if they changed.
    fn ensure_initialized(&mut self) -> Result<(), Failure> {
        if self.core.params_dirty {
            self.model
                .initialize(&self.core.store, self.core.start_time)
                .map_err(Failure::error)?;
            self.core.params_dirty = false;
            self.core.outputs_dirty = true;
        }
        Ok(())
    }

    /// Recomputes the outputs if an input, a parameter or the state changed: in every state
    /// in which they can be read (after a step, terminate, a rejected call that left the
    /// instance in the Error state, a restored FMU state), so that a getter always reports the
    /// values at the instance's own time.
    fn refresh_outputs(&mut self) -> CallResult {
        if self.core.state == Phase::Fatal {
            return Ok(Status::Ok);
        }
        self.ensure_initialized()?;
        if !self.core.outputs_dirty {
            return Ok(Status::Ok);
        }
        let warning = self
            .model
            .calculate(&mut self.core.store, self.core.clock.now())
            .map_err(Failure::error)?;
        self.core.outputs_dirty = false;
        Ok(self.warn(warning))
    }

    fn warn(&self, warning: Option<String>) -> Status {
        match warning {
            Some(w) => {
                self.log(Status::Warning, "logStatusWarning", &w);
                Status::Warning
            }
            None => Status::Ok,
        }
    }

    /// Leaves initialization: parameters are validated here.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.ensure_initialized()?;
        let status = self.refresh_outputs()?;
        self.core.state = if self.model_exchange {
            Phase::EventMode
        } else {
            Phase::Stepping
        };
        Ok(status)
    }

    /// Terminates the run.
    pub fn terminate(&mut self) -> CallResult {
        self.core.state = Phase::Terminated;
        Ok(Status::Ok)
    }

    /// Reset: exactly the instance after instantiation.
    pub fn reset(&mut self) -> CallResult {
        self.core = Self::fresh_core(self.info);
        self.model = (self.info.new)();
        if self.model_exchange {
            self.model.enter_model_exchange();
        }
        self.strings.clear();
        if self.errors_always() {
            self.reset_logging();
        }
        Ok(Status::Ok)
    }

    /// Checks that `vr` is a variable of type `ty` (the standard's name of it).
    pub fn variable(&self, vr: u32, ty: &str) -> Result<&'static Variable, Failure> {
        let v = self
            .info
            .variables
            .get(vr as usize)
            .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
        let is = (self.dialect.type_name)(&v.start);
        if is != ty {
            return Err(Failure::error(format!(
                "value reference {vr} ({}) is a {is}, not a {ty}",
                v.name
            )));
        }
        Ok(v)
    }

    /// Reads values of type `ty` (the standard's name of it) for the getters.
    pub fn get(&mut self, vrs: &[u32], ty: &str) -> Result<(Status, Vec<Value>), Failure> {
        for &vr in vrs {
            self.variable(vr, ty)?;
        }
        let status = self.refresh_outputs()?;
        let values = vrs
            .iter()
            .map(|&vr| {
                self.core
                    .store
                    .value(vr)
                    .cloned()
                    .unwrap_or(Value::Real(0.0))
            })
            .collect();
        Ok((status, values))
    }

    /// Keeps C copies of strings for a string getter until the next call.
    pub fn hold_strings(&mut self, values: &[Value]) -> &[CString] {
        self.strings = values
            .iter()
            .map(|v| match v {
                Value::String(s) => CString::new(s.replace('\0', " ")).unwrap_or_default(),
                _ => CString::default(),
            })
            .collect();
        &self.strings
    }

    /// The variable at `vr` if it is a Real (the checks of [`Self::variable`] without comparing
    /// type names: the exchange's hot path).
    fn real_variable(&self, vr: u32) -> Result<&'static Variable, Failure> {
        match self.info.variables.get(vr as usize) {
            Some(v) if matches!(v.start, Value::Real(_)) => Ok(v),
            _ => self.variable(vr, (self.dialect.type_name)(&Value::Real(0.0))),
        }
    }

    /// [`Self::get`] for Reals, written straight into the host's array.
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        for &vr in vrs {
            self.real_variable(vr)?;
        }
        let status = self.refresh_outputs()?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.core.store.real(vr);
        }
        Ok(status)
    }

    /// Whether `v` can be set in `state` (inputs always, tunable parameters always, fixed
    /// parameters before initialization ends).
    fn settable(&self, v: &Variable, vr: u32, state: Phase) -> Result<(), Failure> {
        let settable = match (v.causality, v.variability) {
            (Causality::Input, _) => true,
            // Continuous-Time Mode takes the continuous inputs alone.
            _ if state == Phase::ContinuousTimeMode => false,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(state, Phase::Instantiated | Phase::Initialization)
            }
            _ => false,
        };
        if settable {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{} (value reference {vr}) cannot be set in state {}",
                v.name,
                (self.dialect.state_name)(state)
            )))
        }
    }

    /// A Real to be set must be finite.
    fn finite(v: &Variable, x: f64) -> Result<(), Failure> {
        if x.is_finite() {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{} = {x:e} is not finite; nothing was set",
                v.name
            )))
        }
    }

    /// Writes values for the setters. All are checked before any is written, so
    /// a rejected call changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: Vec<Value>) -> CallResult {
        let state = self.core.state;
        for (&vr, val) in vrs.iter().zip(&values) {
            let v = self.variable(vr, (self.dialect.type_name)(val))?;
            self.settable(v, vr, state)?;
            if let Value::Real(x) = val {
                Self::finite(v, *x)?;
            }
        }
        for (&vr, val) in vrs.iter().zip(values) {
            self.mark_set(vr);
            self.core.store.set_value(vr, val);
        }
        self.core.outputs_dirty = true;
        Ok(Status::Ok)
    }

    /// [`Self::set`] for Reals, read straight from the host's array.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let state = self.core.state;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.real_variable(vr)?;
            self.settable(v, vr, state)?;
            Self::finite(v, x)?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            self.mark_set(vr);
            self.core.store.set_real(vr, x);
        }
        self.core.outputs_dirty = true;
        Ok(Status::Ok)
    }

    /// A parameter at `vr` is about to change: the model is rebuilt before its next use.
    fn mark_set(&mut self, vr: u32) {
        if self.info.variables[vr as usize].causality == Causality::Parameter {
            self.core.params_dirty = true;
        }
    }

    /// One communication step from `t` to `t + h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !t.is_finite() || !h.is_finite() {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t:e}, communicationStepSize = {h:e}: not finite"
            )));
        }
        if h <= 0.0 {
            return Err(Failure::error(format!(
                "communicationStepSize = {h:e} must be > 0"
            )));
        }
        // The master's time is checked against the instance's own, and the model is stepped
        // from the instance's own time: however the master forms its times, within the
        // tolerance, the model sees the same ones.
        let now = self.core.clock.now();
        let h = self.core.clock.step(h);
        if !self.core.clock.matches(t) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t:e} but the FMU is at t = {now:e} (tolerance {:e} s)",
                clock::tolerance(now)
            )));
        }
        if let Some(stop) = self.core.stop_time {
            let end = self.core.clock.after(h);
            if end > stop + clock::tolerance(stop) {
                return Err(Failure::error(format!(
                    "step to {end:e} goes past stopTime = {stop:e}"
                )));
            }
        }
        let warning = self
            .model
            .do_step(&mut self.core.store, now, h)
            .map_err(Failure::error)?;
        self.core.clock.advance(h);
        self.core.outputs_dirty = true;
        Ok(self.warn(warning))
    }
}
