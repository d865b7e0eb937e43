//! The ten `fmi2*` entry points of Model Exchange (standard section 3.2): thin shims over the
//! instance's Model Exchange methods, behind the same guard and state table as the
//! Co-Simulation exports ([`super::exports`]). A Co-Simulation instance takes none of them.
//!
//! The contract of every export here (its `# Safety`) is that of [`super::exports`]: `c` is NULL
//! or a pointer the host got from `fmi2Instantiate`, used by no other call at the same time;
//! every array is NULL only with a length of 0 and otherwise holds as many elements as its
//! length says; every output pointer is NULL or writable. NULL and wrong lengths are refused
//! with `fmi2Error` and a logged reason.
#![allow(non_snake_case, reason = "the C names of the FMI 2.0 standard")]

use super::exports::guarded;
use super::states::Call;
use super::types::*;
use crate::fmu::Failure;
use crate::fmu::ffi::{self, put, slice, slice_mut};

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: Fmi2Boolean,
    pub terminate_simulation: Fmi2Boolean,
    pub nominals_of_continuous_states_changed: Fmi2Boolean,
    pub values_of_continuous_states_changed: Fmi2Boolean,
    pub next_event_time_defined: Fmi2Boolean,
    pub next_event_time: Fmi2Real,
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// The module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    guarded(c, Call::EnterEventMode, "fmi2EnterEventMode", |i| {
        i.enter_event_mode()
    })
}

/// `fmi2NewDiscreteStates`: the event iteration at the current time, one pass.
///
/// # Safety
/// The module's contract; `event_info` NULL or a writable `fmi2EventInfo`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    event_info: *mut EventInfo,
) -> Fmi2Status {
    guarded(c, Call::NewDiscreteStates, "fmi2NewDiscreteStates", |i| {
        if event_info.is_null() {
            return Err(Failure::error("fmi2EventInfo is NULL; nothing was done"));
        }
        let (status, info) = i.new_discrete_states()?;
        let next = info.next_event_time;
        let out = EventInfo {
            next_event_time_defined: next.is_some().into(),
            next_event_time: next.unwrap_or(0.0),
            ..EventInfo::default()
        };
        // SAFETY: `event_info` is not NULL, so writable (this function's contract).
        unsafe { put(event_info, out, "fmi2EventInfo") }?;
        Ok(status)
    })
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// The module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    guarded(
        c,
        Call::EnterContinuousTimeMode,
        "fmi2EnterContinuousTimeMode",
        |i| i.enter_continuous_time_mode(),
    )
}

/// `fmi2CompletedIntegratorStep`: never asks for an event nor to terminate.
///
/// # Safety
/// The module's contract; each flag NULL or a writable `fmi2Boolean`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    guarded(
        c,
        Call::CompletedIntegratorStep,
        "fmi2CompletedIntegratorStep",
        |i| {
            // SAFETY: the flags as this function's contract gives them.
            unsafe {
                ffi::completed_integrator_step(
                    i,
                    enter_event_mode,
                    terminate_simulation,
                    FMI2_FALSE,
                )
            }
        },
    )
}

/// `fmi2SetTime`.
///
/// # Safety
/// The module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    guarded(c, Call::SetTime, "fmi2SetTime", |i| i.set_time(time))
}

/// `fmi2SetContinuousStates`: `nx` states from `x`.
///
/// # Safety
/// The module's contract: `x` NULL or `nx` readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    guarded(
        c,
        Call::SetContinuousStates,
        "fmi2SetContinuousStates",
        |i| {
            // SAFETY: `x` NULL or `nx` readable doubles (this function's contract).
            let x = unsafe { slice(x, nx, "x") }?;
            i.set_continuous_states(x)
        },
    )
}

/// `fmi2GetDerivatives`: `nx` derivatives into `dx`.
///
/// # Safety
/// The module's contract: `dx` NULL or `nx` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    dx: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guarded(c, Call::GetDerivatives, "fmi2GetDerivatives", |i| {
        // SAFETY: `dx` NULL or `nx` writable doubles (this function's contract).
        let dx = unsafe { slice_mut(dx, nx, "derivatives") }?;
        i.get_derivatives(dx)
    })
}

/// `fmi2GetEventIndicators`: the models have none (`ni` must be 0).
///
/// # Safety
/// The module's contract: `z` NULL or `ni` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    z: *mut f64,
    ni: usize,
) -> Fmi2Status {
    guarded(c, Call::GetStates, "fmi2GetEventIndicators", |i| {
        // SAFETY: `z` NULL or `ni` writable doubles (this function's contract).
        let z = unsafe { slice_mut(z, ni, "eventIndicators") }?;
        i.get_event_indicators(z)
    })
}

/// `fmi2GetContinuousStates`: `nx` states into `x`.
///
/// # Safety
/// The module's contract: `x` NULL or `nx` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guarded(c, Call::GetStates, "fmi2GetContinuousStates", |i| {
        // SAFETY: `x` NULL or `nx` writable doubles (this function's contract).
        let x = unsafe { slice_mut(x, nx, "x") }?;
        i.get_continuous_states(x)
    })
}

/// `fmi2GetNominalsOfContinuousStates`: `nx` nominals into `x_nominal`.
///
/// # Safety
/// The module's contract: `x_nominal` NULL or `nx` writable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guarded(
        c,
        Call::GetNominalsOfContinuousStates,
        "fmi2GetNominalsOfContinuousStates",
        |i| {
            // SAFETY: `x_nominal` NULL or `nx` writable doubles (this function's contract).
            let x = unsafe { slice_mut(x_nominal, nx, "x_nominal") }?;
            i.get_nominals(x)
        },
    )
}
