//! Model Exchange on the shared instance: the safe methods behind the ME exports of both
//! standards (`fmi2` in `crate::fmi2::me`, `fmi3` in `crate::fmi3::me`). The calling
//! sequence is checked by each layer's guard; here the arguments (the number of states, NULL
//! arrays, non-finite values) and the interface (a Co-Simulation instance takes none of these
//! calls). Statuses only worsen.
use super::clock::{self, Clock};
use super::{CallResult, Failure, Instance};
use crate::fmu::{Phase, Status};

/// What Event Mode tells the importer (`fmi2EventInfo`, the outputs of
/// `fmi3UpdateDiscreteStates`): only the next time event varies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

impl Instance {
    /// Makes this a Model Exchange instance (right after instantiation).
    pub fn enter_model_exchange(&mut self) {
        self.model_exchange = true;
        self.model.enter_model_exchange();
    }

    /// Whether this is a Model Exchange instance.
    pub fn is_model_exchange(&self) -> bool {
        self.model_exchange
    }

    /// Whether an FMU state in `state` can be restored into this instance: the phases both
    /// interfaces have, and those of this instance's interface.
    pub(super) fn restorable(&self, state: Phase) -> bool {
        match state {
            Phase::Instantiated | Phase::Initialization | Phase::Terminated | Phase::Error => true,
            Phase::EventMode | Phase::ContinuousTimeMode => self.model_exchange,
            Phase::Stepping => !self.model_exchange,
            _ => false,
        }
    }

    /// Refuses a Model Exchange call on a Co-Simulation instance.
    fn model_exchange_only(&self) -> Result<(), Failure> {
        if self.model_exchange {
            Ok(())
        } else {
            Err(Failure::error(
                "a Model Exchange function, but the instance was instantiated for Co-Simulation",
            ))
        }
    }

    /// Checks the length `n` of the host's array of continuous states (or of their
    /// derivatives or nominals) against the model's.
    fn states_len(&self, n: usize, what: &str) -> Result<(), Failure> {
        self.model_exchange_only()?;
        let nx = self.info.continuous_states();
        if n == nx {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "{what} = {n}, but {} has {nx} continuous states",
                self.info.identifier
            )))
        }
    }

    /// `fmi2EnterEventMode` / `fmi3EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.model_exchange_only()?;
        self.core.state = Phase::EventMode;
        Ok(Status::Ok)
    }

    /// `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`: the model's discrete states at
    /// the current time; one pass is enough (nothing triggers another event at once).
    pub fn new_discrete_states(&mut self) -> Result<(Status, EventInfo), Failure> {
        self.model_exchange_only()?;
        self.ensure_initialized()?;
        let next = self.model.update_discrete().map_err(Failure::error)?;
        self.core.outputs_dirty = true;
        Ok((
            Status::Ok,
            EventInfo {
                next_event_time: next,
            },
        ))
    }

    /// `fmi2EnterContinuousTimeMode` / `fmi3EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.model_exchange_only()?;
        self.core.state = Phase::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// `fmi2CompletedIntegratorStep` / `fmi3CompletedIntegratorStep`: never asks for an
    /// event (no state events) nor to terminate.
    pub fn completed_integrator_step(&mut self) -> CallResult {
        self.model_exchange_only()?;
        self.model.completed_integrator_step();
        Ok(Status::Ok)
    }

    /// `fmi2SetTime` / `fmi3SetTime`: a finite time, not before the start time.
    pub fn set_time(&mut self, t: f64) -> CallResult {
        self.model_exchange_only()?;
        let start = self.core.start_time;
        if !(t.is_finite() && t >= start - clock::tolerance(start)) {
            return Err(Failure::error(format!(
                "time = {t:e} s is not finite or before startTime = {start:e} s; the time stays {:e} s",
                self.time()
            )));
        }
        // No check against stopTime: a variable-step integrator evaluates the derivatives
        // beyond the end of its interval and interpolates back (CVODE does).
        self.ensure_initialized()?;
        self.core.clock = Clock::at(t);
        self.model.set_time(t);
        self.core.outputs_dirty = true;
        Ok(Status::Ok)
    }

    /// `fmi2SetContinuousStates` / `fmi3SetContinuousStates`: all finite, or nothing is set.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        self.states_len(x.len(), "nx")?;
        if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Failure::error(format!(
                "x[{i}] = {v:e} is not finite; nothing was set"
            )));
        }
        self.ensure_initialized()?;
        self.model.set_continuous_states(x);
        self.core.outputs_dirty = true;
        Ok(Status::Ok)
    }

    /// `fmi2GetContinuousStates` / `fmi3GetContinuousStates`.
    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        self.states_len(out.len(), "nx")?;
        self.ensure_initialized()?;
        self.model.continuous_states(out);
        Ok(Status::Ok)
    }

    /// `fmi2GetDerivatives` / `fmi3GetContinuousStateDerivatives`: an error, with the host's
    /// array untouched, if a derivative is not finite.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        self.states_len(out.len(), "nx")?;
        self.ensure_initialized()?;
        let mut dx = vec![0.0; out.len()];
        self.model
            .derivatives(&self.core.store, &mut dx)
            .map_err(Failure::error)?;
        if let Some((i, v)) = dx.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Failure::error(format!(
                "the derivative {i} is {v:e} at t = {:e} s: the states or inputs are out of the \
                 model's range",
                self.time()
            )));
        }
        out.copy_from_slice(&dx);
        Ok(Status::Ok)
    }

    /// `fmi2GetNominalsOfContinuousStates` / `fmi3GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        self.states_len(out.len(), "nx")?;
        self.model.nominals(out);
        Ok(Status::Ok)
    }

    /// `fmi2GetEventIndicators` / `fmi3GetEventIndicators`: the models have none.
    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> CallResult {
        self.model_exchange_only()?;
        if out.is_empty() {
            Ok(Status::Ok)
        } else {
            Err(Failure::error(format!(
                "ni = {}, but {} has no event indicators",
                out.len(),
                self.info.identifier
            )))
        }
    }
}
