//! The `fmi3*` entry points of Model Exchange (standard section 3): thin shims over the shared
//! instance's Model Exchange methods (the ones FMI 2.0's Model Exchange exports call too),
//! behind this layer's guard and state table. `fmi3InstantiateModelExchange` is defined by
//! [`crate::export_models!`] over its registry and calls [`instantiate`].
//!
//! The contract of every export here (its `# Safety`) is that of the Co-Simulation exports:
//! `c` is NULL or a pointer the host got from an `fmi3Instantiate*`, used by no other call at
//! the same time; every array is NULL only with a length of 0 and otherwise holds as many
//! elements as its length says; every output pointer is NULL or writable. NULL and wrong
//! lengths are refused with `fmi3Error` and a logged reason.
#![allow(non_snake_case, reason = "the C names of the FMI 3.0 standard")]

use super::exports::{guarded, instantiate_as};
use super::states::Call;
use super::types::*;
use crate::fmu::ffi::{self, put, slice, slice_mut};
use crate::fmu::{CallResult, Failure, Instance, ModelInfo, Status};

/// `fmi3True`.
const FMI3_TRUE: Fmi3Boolean = 1;

/// The body of `fmi3InstantiateModelExchange` over the models a library serves: the model
/// with the host's `instantiationToken`, if it provides Model Exchange.
///
/// # Safety
/// The arguments of `fmi3InstantiateModelExchange` as a host passes them: NULL or
/// NUL-terminated strings, `log` NULL or the host's callback to be called with `env`.
#[allow(
    clippy::too_many_arguments,
    reason = "the arguments of the FMI 3.0 function"
)]
pub unsafe fn instantiate(
    models: &'static [ModelInfo],
    instance_name: Fmi3String,
    token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    env: *mut std::ffi::c_void,
    log: LogMessageCallback,
) -> Fmi3Instance {
    // SAFETY: the contract of `instantiate`, passed on.
    unsafe {
        instantiate_as(
            "fmi3InstantiateModelExchange",
            models,
            instance_name,
            token,
            logging_on,
            env,
            log,
            |info| match info.model_exchange {
                true => Ok(()),
                false => Err(format!("{} provides Co-Simulation only", info.identifier)),
            },
            Instance::enter_model_exchange,
        )
    }
}

/// `fmi3EnterEventMode` (from Continuous-Time Mode).
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(c: Fmi3Instance) -> Fmi3Status {
    guarded(c, Call::EnterEventMode, "fmi3EnterEventMode", |i| {
        i.enter_event_mode()
    })
}

/// `fmi3UpdateDiscreteStates`: the event iteration at the current time, one pass.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_changed: *mut Fmi3Boolean,
    values_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut f64,
) -> Fmi3Status {
    guarded(
        c,
        Call::UpdateDiscreteStates,
        "fmi3UpdateDiscreteStates",
        |i| {
            let flags = [
                (discrete_states_need_update, "discreteStatesNeedUpdate"),
                (terminate_simulation, "terminateSimulation"),
                (nominals_changed, "nominalsOfContinuousStatesChanged"),
                (values_changed, "valuesOfContinuousStatesChanged"),
                (next_event_time_defined, "nextEventTimeDefined"),
            ];
            // Every output pointer is checked before anything is done or written.
            if let Some((_, name)) = flags.iter().find(|(p, _)| p.is_null()) {
                return Err(Failure::error(format!("{name} is NULL; nothing was done")));
            }
            if next_event_time.is_null() {
                return Err(Failure::error("nextEventTime is NULL; nothing was done"));
            }
            let (status, info) = i.new_discrete_states()?;
            let defined = info.next_event_time.is_some();
            for (p, name) in &flags[..4] {
                // SAFETY: not NULL (refused above), so writable (this function's contract).
                unsafe { put(*p, FMI3_FALSE, name) }?;
            }
            let flag = if defined { FMI3_TRUE } else { FMI3_FALSE };
            // SAFETY: not NULL (refused above), so writable (this function's contract).
            unsafe { put(next_event_time_defined, flag, "nextEventTimeDefined") }?;
            let t = info.next_event_time.unwrap_or(0.0);
            // SAFETY: not NULL (refused above), so writable (this function's contract).
            unsafe { put(next_event_time, t, "nextEventTime") }?;
            Ok(status)
        },
    )
}

/// `fmi3EnterContinuousTimeMode`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi3Status {
    guarded(
        c,
        Call::EnterContinuousTimeMode,
        "fmi3EnterContinuousTimeMode",
        |i| i.enter_continuous_time_mode(),
    )
}

/// `fmi3CompletedIntegratorStep`: never asks for an event nor to terminate.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: Fmi3Instance,
    _no_set_fmu_state_prior: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    guarded(
        c,
        Call::CompletedIntegratorStep,
        "fmi3CompletedIntegratorStep",
        |i| {
            // SAFETY: the flags as this function's contract gives them.
            unsafe {
                ffi::completed_integrator_step(
                    i,
                    enter_event_mode,
                    terminate_simulation,
                    FMI3_FALSE,
                )
            }
        },
    )
}

/// `fmi3SetTime`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(c: Fmi3Instance, time: f64) -> Fmi3Status {
    guarded(c, Call::SetTime, "fmi3SetTime", |i| i.set_time(time))
}

/// `fmi3SetContinuousStates`: `nx` states from `x`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: Fmi3Instance,
    x: *const f64,
    nx: usize,
) -> Fmi3Status {
    guarded(
        c,
        Call::SetContinuousStates,
        "fmi3SetContinuousStates",
        |i| {
            // SAFETY: NULL or of the given length (this function's contract).
            let x = unsafe { slice(x, nx, "continuousStates") }?;
            i.set_continuous_states(x)
        },
    )
}

/// The four getters of arrays of the continuous states' length (or of the event
/// indicators'): `f` fills the host's array.
///
/// # Safety
/// The module's contract: the array or output NULL or of the given length, writable.
unsafe fn get_states(
    c: Fmi3Instance,
    function: &str,
    (p, n, what): (*mut f64, usize, &str),
    f: fn(&mut Instance, &mut [f64]) -> CallResult,
) -> Fmi3Status {
    guarded(c, Call::GetStates, function, |i| {
        // SAFETY: NULL or of the given length (this function's contract).
        let out = unsafe { slice_mut(p, n, what) }?;
        f(i, out)
    })
}

/// `fmi3GetContinuousStateDerivatives`: `nx` derivatives into `dx`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: Fmi3Instance,
    dx: *mut f64,
    nx: usize,
) -> Fmi3Status {
    let what = (dx, nx, "derivatives");
    let f = Instance::get_derivatives;
    // SAFETY: this function's contract is the helper's.
    unsafe { get_states(c, "fmi3GetContinuousStateDerivatives", what, f) }
}

/// `fmi3GetEventIndicators`: the models have none (`ni` must be 0).
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: Fmi3Instance,
    z: *mut f64,
    ni: usize,
) -> Fmi3Status {
    let what = (z, ni, "eventIndicators");
    // SAFETY: this function's contract.
    unsafe {
        get_states(
            c,
            "fmi3GetEventIndicators",
            what,
            Instance::get_event_indicators,
        )
    }
}

/// `fmi3GetContinuousStates`: `nx` states into `x`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: Fmi3Instance,
    x: *mut f64,
    nx: usize,
) -> Fmi3Status {
    let what = (x, nx, "continuousStates");
    // SAFETY: this function's contract.
    unsafe {
        get_states(
            c,
            "fmi3GetContinuousStates",
            what,
            Instance::get_continuous_states,
        )
    }
}

/// `fmi3GetNominalsOfContinuousStates`: `nx` nominals.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: Fmi3Instance,
    nominals: *mut f64,
    nx: usize,
) -> Fmi3Status {
    let what = (nominals, nx, "nominals");
    // SAFETY: this function's contract.
    unsafe {
        get_states(
            c,
            "fmi3GetNominalsOfContinuousStates",
            what,
            Instance::get_nominals,
        )
    }
}

/// The two counts: `count` of the instance's model, Model Exchange instances only.
///
/// # Safety
/// The module's contract: the array or output NULL or of the given length, writable.
unsafe fn count(
    c: Fmi3Instance,
    function: &str,
    out: *mut usize,
    count: fn(&ModelInfo) -> usize,
) -> Fmi3Status {
    guarded(c, Call::Counts, function, |i| {
        if !i.is_model_exchange() {
            return Err(Failure::error(
                "a Model Exchange function, but the instance was instantiated for Co-Simulation",
            ));
        }
        // SAFETY: not NULL (refused above), so writable (this function's contract).
        unsafe { put(out, count(i.info()), "the count") }?;
        Ok(Status::Ok)
    })
}

/// `fmi3GetNumberOfContinuousStates`: into `n`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: Fmi3Instance,
    n: *mut usize,
) -> Fmi3Status {
    let f = ModelInfo::continuous_states;
    // SAFETY: this function's contract is the helper's.
    unsafe { count(c, "fmi3GetNumberOfContinuousStates", n, f) }
}

/// `fmi3GetNumberOfEventIndicators`: 0, into `n`.
///
/// # Safety
/// The module's contract: arrays and outputs NULL or of the given length, writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: Fmi3Instance,
    n: *mut usize,
) -> Fmi3Status {
    // SAFETY: this function's contract is the helper's.
    unsafe { count(c, "fmi3GetNumberOfEventIndicators", n, |_| 0) }
}
