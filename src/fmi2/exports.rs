//! The `fmi2*` C entry points: thin shims that check pointers, run the one state guard, catch
//! panics and convert results to `fmi2Status`. 33 are here; the 34th, `fmi2Instantiate`, is
//! defined by [`crate::export_models!`] over its registry and calls [`instantiate`]. Nothing
//! else is exported.
//!
//! The contract of every export that takes an instance (its `# Safety`): `c` is NULL or a
//! pointer the host got from `fmi2Instantiate` (a freed one, another standard's instance or
//! garbage whose first word is not this standard's magic is refused, not used; a freed one
//! whose memory was reused with the same first word is the one misuse the FMU cannot detect),
//! and no other call uses it at the same time. Every array argument is NULL only with a length
//! of 0, and otherwise points to as many valid elements as its length says; every string is
//! NULL or NUL-terminated. The functions check what they can (NULL, the magic, implausible
//! lengths) and fail with `fmi2Error` and a logged reason.
#![allow(non_snake_case, reason = "the C names of the FMI 2.0 standard")]

use super::states::{Call, State};
use super::types::*;
use crate::fmu::ffi::{self, slice, slice_mut, text};
use crate::fmu::variables::Value;
use crate::fmu::{CallResult, Dialect, Failure, Instance, LogRules, Logger, ModelInfo, Status};
use std::ffi::{c_char, c_int};
use std::panic::catch_unwind;

/// The magic of a live FMI 2.0 instance ("ODINFMU2").
pub const INSTANCE_MAGIC: u64 = 0x4F44_494E_464D_5532;

/// FMI 2.0's names for the instance: its state names and type names.
static DIALECT: Dialect = Dialect {
    magic: INSTANCE_MAGIC,
    state_name: super::states::name_of,
    type_name,
    logging: LogRules::ErrorsAlways,
};

/// The one guard of FMI 2.0: [`ffi::guarded`] with this standard's magic and state table, its
/// status as `fmi2Status`.
pub(super) fn guarded(
    c: Fmi2Component,
    call: Call,
    function: &str,
    f: impl FnOnce(&mut Instance) -> CallResult,
) -> Fmi2Status {
    let s = ffi::guarded(
        c,
        INSTANCE_MAGIC,
        |p| call.legal_in(State::of(p)),
        function,
        f,
    );
    status(s)
}

/// `fmi2GetTypesPlatform`: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: the log categories on or off (all of them when `n` is 0).
///
/// # Safety
/// `categories` is NULL or points to `n` strings, each NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    guarded(
        c,
        Call::SetDebugLogging,
        "fmi2SetDebugLogging",
        // SAFETY: `categories` as this function's contract says.
        |inst| unsafe { ffi::set_debug_logging(inst, on != FMI2_FALSE, n, categories) },
    )
}

/// The host's `fmi2CallbackLogger` as the instance's [`Logger`]: always format `"%s"`.
fn logger(functions: CallbackFunctions) -> Option<Logger> {
    let log = functions.logger?;
    let env = functions.component_environment;
    Some(Box::new(move |name, level, category, message| {
        // SAFETY: the host gave this logger for this instance; "%s" with one C string argument.
        unsafe {
            log(
                env,
                name.as_ptr(),
                status(level),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }))
}

/// Logs through the host's logger before an instance exists.
fn log_without_instance(functions: &CallbackFunctions, name: &str, message: &str) {
    if let Some(logger) = functions.logger {
        let name = std::ffi::CString::new(name.replace('\0', " ")).unwrap_or_default();
        let msg = std::ffi::CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the host's logger, called with "%s" and one string.
        unsafe {
            logger(
                functions.component_environment,
                name.as_ptr(),
                FMI2_ERROR,
                c"logStatusError".as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

/// The body of `fmi2Instantiate` over the models a library serves: the model with the host's
/// GUID, Co-Simulation only. The export itself is defined by [`crate::export_models!`] at the
/// composition root, which passes its registry here (so this standard names no model).
///
/// # Safety
/// The arguments of `fmi2Instantiate` as a host passes them: NULL or NUL-terminated strings,
/// `functions` NULL or a valid callback struct.
#[allow(
    clippy::too_many_arguments,
    reason = "the arguments of fmi2Instantiate and the registry"
)]
pub unsafe fn instantiate(
    models: &'static [ModelInfo],
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let made = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: the host's callback struct; copied, as the standard requires.
        let functions = unsafe { *functions };
        // SAFETY: `instance_name` NULL or NUL-terminated (the contract of `instantiate`).
        let named = unsafe { ffi::instance_name(instance_name) };
        let name = named.clone().unwrap_or_default();
        let fail = |msg: String| {
            log_without_instance(&functions, &name, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        // SAFETY: `guid` NULL or NUL-terminated (the contract of `instantiate`).
        let info = match ffi::identify(models, named, unsafe { text(guid) }, "GUID") {
            Ok(info) => info,
            Err(why) => return fail(why),
        };
        let me = fmu_type == FMI2_MODEL_EXCHANGE && info.model_exchange;
        if fmu_type != FMI2_CO_SIMULATION && !me {
            return fail(format!(
                "{} supports {} (fmuType = {fmu_type})",
                info.identifier,
                if info.model_exchange {
                    "Model Exchange (0) and Co-Simulation (1)"
                } else {
                    "Co-Simulation only"
                }
            ));
        }
        // The models need no resources: `fmuResourceLocation` is not read.
        let mut inst = Instance::new(
            info,
            &DIALECT,
            &name,
            logger(functions),
            logging_on != FMI2_FALSE,
        );
        if me {
            inst.enter_model_exchange();
        }
        Box::into_raw(Box::new(inst)) as Fmi2Component
    });
    made.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: the instance and every FMU state it made are freed.
///
/// # Safety
/// `c` is not used again by the host.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let legal = |p| Call::FreeInstance.legal_in(State::of(p));
    // SAFETY: `c` as this function's contract says; the guard checks it before it is freed.
    unsafe { ffi::free_instance(c, INSTANCE_MAGIC, legal, "fmi2FreeInstance") }
}

/// `fmi2SetupExperiment`: the start and, if defined, the stop time.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tol_defined: Fmi2Boolean,
    _tol: f64,
    start: f64,
    stop_defined: Fmi2Boolean,
    stop: f64,
) -> Fmi2Status {
    guarded(c, Call::SetupExperiment, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != FMI2_FALSE).then_some(stop))
    })
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    guarded(
        c,
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |i| i.enter_initialization_mode(),
    )
}

/// `fmi2ExitInitializationMode`: the parameters are validated and the model built.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    guarded(
        c,
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |i| i.exit_initialization_mode(),
    )
}

/// `fmi2Terminate`.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    guarded(c, Call::Terminate, "fmi2Terminate", |i| i.terminate())
}

/// `fmi2Reset`: the instance as after `fmi2Instantiate`.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    guarded(c, Call::Reset, "fmi2Reset", |i| i.reset())
}

/// The shared body of the four getters: `convert` writes one value.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `out` NULL or to `n` writable
/// values (NULL only when `n` is 0).
unsafe fn get<T>(
    c: Fmi2Component,
    function: &str,
    ty: &str,
    vr: *const u32,
    n: usize,
    out: *mut T,
    convert: impl Fn(&mut Instance, Vec<Value>, &mut [T]),
) -> Fmi2Status {
    guarded(c, Call::Get, function, |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (the contract of `get`).
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: `out` NULL or `n` writable values (the contract of `get`).
        let out = unsafe { slice_mut(out, n, "value") }?;
        let (status, values) = inst.get(vrs, ty)?;
        convert(inst, values, out);
        Ok(status)
    })
}

/// The shared body of the four setters: `convert` reads one value.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `value` NULL or to `n` readable
/// values (NULL only when `n` is 0).
unsafe fn set<T: Copy>(
    c: Fmi2Component,
    function: &str,
    vr: *const u32,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Result<Value, Failure>,
) -> Fmi2Status {
    guarded(c, Call::Set, function, |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (the contract of `set`).
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: `value` NULL or `n` readable values (the contract of `set`).
        let vals = unsafe { slice(value, n, "value") }?;
        let values = vals
            .iter()
            .map(|&v| convert(v))
            .collect::<Result<Vec<_>, _>>()?;
        inst.set(vrs, values)
    })
}

/// The body of the three scalar getters: `convert` takes a value of the getter's type (the
/// core checked the type of every value reference before).
///
/// # Safety
/// As [`get`].
unsafe fn get_scalars<T>(
    c: Fmi2Component,
    function: &str,
    ty: &str,
    (vr, n, out): (*const u32, usize, *mut T),
    convert: fn(&Value) -> Option<T>,
) -> Fmi2Status {
    // SAFETY: the contract of `get_scalars` is `get`'s.
    unsafe {
        get(c, function, ty, vr, n, out, |_, vals, out| {
            for (o, v) in out.iter_mut().zip(&vals) {
                if let Some(x) = convert(v) {
                    *o = x;
                }
            }
        })
    }
}

/// `fmi2GetReal`: `n` values of the Reals at `vr` into `value`.
///
/// # Safety
/// `vr` points to `n` readable value references, `value` to `n` writable doubles (either NULL only when `n` is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    guarded(c, Call::Get, "fmi2GetReal", |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (this function's contract).
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: `value` NULL or `n` writable values (this function's contract).
        let out = unsafe { slice_mut(value, n, "value") }?;
        inst.get_reals(vrs, out)
    })
}

/// `fmi2GetInteger`.
///
/// # Safety
/// As [`fmi2GetReal`], with `n` writable `fmi2Integer`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    let integer = |v: &Value| v.as_integer();
    // SAFETY: this function's contract is `get_scalars`'.
    unsafe { get_scalars(c, "fmi2GetInteger", "Integer", (vr, n, value), integer) }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// As [`fmi2GetReal`], with `n` writable `fmi2Boolean`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let boolean = |v: &Value| v.as_boolean().map(Fmi2Boolean::from);
    // SAFETY: this function's contract is `get_scalars`'.
    unsafe { get_scalars(c, "fmi2GetBoolean", "Boolean", (vr, n, value), boolean) }
}

/// `fmi2GetString`: the pointers stay valid until the next call with this instance.
///
/// # Safety
/// As [`fmi2GetReal`], with `n` writable string pointers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: this function's contract is `get`'s.
    unsafe {
        get(
            c,
            "fmi2GetString",
            "String",
            vr,
            n,
            value,
            |inst, vals, out| {
                let held = inst.hold_strings(&vals);
                for (o, s) in out.iter_mut().zip(held) {
                    *o = s.as_ptr();
                }
            },
        )
    }
}

/// `fmi2SetReal`: all values are checked before any is set.
///
/// # Safety
/// `vr` points to `n` readable value references, `value` to `n` readable doubles (either NULL only when `n` is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    guarded(c, Call::SetReal, "fmi2SetReal", |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (this function's contract).
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: `value` NULL or `n` readable values (this function's contract).
        let vals = unsafe { slice(value, n, "value") }?;
        inst.set_reals(vrs, vals)
    })
}

/// `fmi2SetInteger`.
///
/// # Safety
/// As [`fmi2SetReal`], with `n` readable `fmi2Integer`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: this function's contract is `set`'s.
    unsafe { set(c, "fmi2SetInteger", vr, n, value, |x| Ok(Value::Integer(x))) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// As [`fmi2SetReal`], with `n` readable `fmi2Boolean`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: this function's contract is `set`'s.
    unsafe {
        set(c, "fmi2SetBoolean", vr, n, value, |x| {
            Ok(Value::Boolean(x != FMI2_FALSE))
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// As [`fmi2SetReal`], with `n` readable string pointers, each NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: this function's contract is `set`'s; `text` reads each string NULL or NUL-terminated.
    unsafe {
        set(c, "fmi2SetString", vr, n, value, |s| {
            text(s)
                .map(Value::String)
                .ok_or_else(|| Failure::error("a string value is NULL or not UTF-8"))
        })
    }
}

ffi::fmu_state_exports! {
    guarded, Call::FmuState, Fmi2Byte,
    fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate
}

/// `fmi2GetDirectionalDerivative`: not provided, an error.
///
/// # Safety
/// Nothing beyond the module's contract: no array is read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _u: *const u32,
    _nu: usize,
    _z: *const u32,
    _nz: usize,
    _dv: *const f64,
    _dz: *mut f64,
) -> Fmi2Status {
    guarded(
        c,
        Call::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        |_| {
            Err(Failure::error(
                "not provided (providesDirectionalDerivative=\"false\")",
            ))
        },
    )
}

/// `fmi2SetRealInputDerivatives`: not provided, an error.
///
/// # Safety
/// Nothing beyond the module's contract: no array is read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *const f64,
) -> Fmi2Status {
    guarded(
        c,
        Call::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        |_| {
            Err(Failure::error(
                "inputs are not interpolated (canInterpolateInputs=\"false\")",
            ))
        },
    )
}

/// `fmi2GetRealOutputDerivatives`: not provided, an error.
///
/// # Safety
/// Nothing beyond the module's contract: no array is written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *mut f64,
) -> Fmi2Status {
    guarded(
        c,
        Call::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        |_| {
            Err(Failure::error(
                "no output derivatives (maxOutputDerivativeOrder=\"0\")",
            ))
        },
    )
}

/// `fmi2DoStep`: one communication step from `t` to `t + h`.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_prior: Fmi2Boolean,
) -> Fmi2Status {
    guarded(c, Call::DoStep, "fmi2DoStep", |inst| inst.do_step(t, h))
}

/// `fmi2CancelStep`: steps are synchronous, never legal.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    guarded(c, Call::CancelStep, "fmi2CancelStep", |_| {
        Err(Failure::error("steps are synchronous"))
    })
}

/// Status queries: only `fmi2LastSuccessfulTime` and `fmi2Terminated` have an answer; the
/// other kinds give `fmi2Discard`, logged with the reason. The value pointer is checked first.
fn no_status(function: &str, kind: c_int) -> CallResult {
    Err(Failure {
        status: Status::Discard,
        message: format!(
            "status kind {kind} is not provided: {function} answers {}",
            match function {
                "fmi2GetRealStatus" => "fmi2LastSuccessfulTime (2) only",
                "fmi2GetBooleanStatus" => "fmi2Terminated (4) only",
                _ =>
                    "no kind (only fmi2GetRealStatus(fmi2LastSuccessfulTime) and \
                       fmi2GetBooleanStatus(fmi2Terminated) are provided)",
            }
        ),
    })
}

/// The value pointer of a status query: NULL is an error.
fn status_value<T>(value: *mut T) -> Result<(), Failure> {
    if value.is_null() {
        Err(Failure::error("value is NULL"))
    } else {
        Ok(())
    }
}

/// `fmi2GetStatus`: no kind is provided.
///
/// # Safety
/// `value` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetStatus", |_| {
        status_value(value)?;
        no_status("fmi2GetStatus", kind)
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` only.
///
/// # Safety
/// `value` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetRealStatus", |inst| {
        status_value(value)?;
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return no_status("fmi2GetRealStatus", kind);
        }
        // SAFETY: `value` is writable (this function's contract) and not NULL (`status_value`).
        unsafe { *value = inst.time() };
        Ok(Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: no kind is provided.
///
/// # Safety
/// `value` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> Fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetIntegerStatus", |_| {
        status_value(value)?;
        no_status("fmi2GetIntegerStatus", kind)
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` only (always false).
///
/// # Safety
/// `value` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetBooleanStatus", |_| {
        status_value(value)?;
        if kind != FMI2_TERMINATED {
            return no_status("fmi2GetBooleanStatus", kind);
        }
        // SAFETY: `value` is writable (this function's contract) and not NULL (`status_value`).
        unsafe { *value = FMI2_FALSE };
        Ok(Status::Ok)
    })
}

/// `fmi2GetStringStatus`: no kind is provided.
///
/// # Safety
/// `value` is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2String,
) -> Fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetStringStatus", |_| {
        status_value(value)?;
        no_status("fmi2GetStringStatus", kind)
    })
}
