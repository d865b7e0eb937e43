//! The `fmi2*` C entry points: thin shims that check pointers, run the one state guard, catch
//! panics and convert results to `fmi2Status`. 33 are here; the 34th, `fmi2Instantiate`, is
//! defined by [`crate::export_models!`] over its registry and calls [`instantiate`]. Nothing
//! else is exported.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::ModelInfo;
use super::instance::{CallResult, Failure, INSTANCE_MAGIC, Instance, Snapshot};
use super::states::Call;
use super::types::*;
use super::variables::Value;
use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The one guard: a live instance, a legal state for `call`, no panic escaping.
fn guarded(
    c: Fmi2Component,
    call: Call,
    function: &str,
    f: impl FnOnce(&mut Instance) -> CallResult,
) -> c_int {
    if c.is_null() {
        return Status::Error as c_int;
    }
    // SAFETY: the host passes a component from fmi2Instantiate; the magic rejects most misuse.
    let inst = unsafe { &mut *(c as *mut Instance) };
    if inst.magic != INSTANCE_MAGIC {
        return Status::Error as c_int;
    }
    if !call.legal_in(inst.state()) {
        let f = Failure::error(format!(
            "illegal call sequence in state {}",
            inst.state().name()
        ));
        inst.log_failure(function, &f);
        inst.fail_to(Status::Error);
        return Status::Error as c_int;
    }
    if inst.tracing() {
        inst.log(Status::Ok, "logCalls", function);
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| f(&mut *inst)));
    match outcome {
        Ok(Ok(status)) => status as c_int,
        Ok(Err(failure)) => {
            inst.log_failure(function, &failure);
            inst.fail_to(failure.status);
            failure.status as c_int
        }
        Err(panic) => {
            let why = panic
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| panic.downcast_ref::<&str>().copied())
                .unwrap_or("unknown panic");
            let failure = Failure {
                status: Status::Fatal,
                message: format!("internal error: {why}"),
            };
            inst.log_failure(function, &failure);
            inst.fail_to(Status::Fatal);
            Status::Fatal as c_int
        }
    }
}

/// A C string argument, `None` if NULL or not UTF-8.
unsafe fn text(s: Fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated string from the host.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .ok()
        .map(str::to_owned)
}

/// Checks a host array of `n` elements at `p`: NULL is an error unless `n` is 0, and so is an
/// implausible length. `Ok(false)` for an empty array (whose pointer is never read).
fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<bool, Failure> {
    if n == 0 {
        return Ok(false);
    }
    if p.is_null() {
        return Err(Failure::error(format!(
            "{what} is NULL but its length is {n}"
        )));
    }
    if n > (1 << 24) {
        return Err(Failure::error(format!(
            "{what} has an implausible length {n}"
        )));
    }
    Ok(true)
}

/// The host's array as a slice ([`check_array`]'s rules).
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if !check_array(p, n, what)? {
        return Ok(&[]);
    }
    // SAFETY: the host promises n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// The host's output array as a mutable slice ([`check_array`]'s rules).
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if !check_array(p, n, what)? {
        return Ok(&mut []);
    }
    // SAFETY: the host promises n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> c_int {
    guarded(c, Call::SetDebugLogging, "fmi2SetDebugLogging", |inst| {
        let cats = unsafe { slice(categories, n, "categories") }?;
        let names: Option<Vec<String>> = cats.iter().map(|&s| unsafe { text(s) }).collect();
        let names = names.ok_or_else(|| Failure::error("a category is NULL or not UTF-8"))?;
        inst.set_debug_logging(on != FMI2_FALSE, &names)
    })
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
                Status::Error as c_int,
                c"logStatusError".as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

/// The body of `fmi2Instantiate` over the models a library serves: the model with the host's
/// GUID, Co-Simulation only. The export itself is defined by [`crate::export_models!`] at the
/// composition root, which passes its registry here (so this layer names no model).
///
/// # Safety
/// The arguments of `fmi2Instantiate` as a host passes them: NULL or NUL-terminated strings,
/// `functions` NULL or a valid callback struct.
#[allow(clippy::too_many_arguments)]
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
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let fail = |msg: String| {
            log_without_instance(&functions, &name, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        let Some(guid) = (unsafe { text(guid) }) else {
            return fail("GUID is NULL".into());
        };
        let Some(info) = models.iter().find(|m| m.guid == guid) else {
            return fail(format!(
                "unknown GUID {guid}: this library serves {}",
                models
                    .iter()
                    .map(|m| format!("{} {}", m.identifier, m.guid))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(format!(
                "{} supports Co-Simulation only (fmuType = {fmu_type})",
                info.identifier
            ));
        }
        // The models need no resources: `fmuResourceLocation` is not read.
        let inst = Instance::new(info, &name, functions, logging_on != FMI2_FALSE);
        Box::into_raw(Box::new(inst)) as Fmi2Component
    });
    made.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let mut legal = false;
    guarded(c, Call::FreeInstance, "fmi2FreeInstance", |_| {
        legal = true;
        Ok(Status::Ok)
    });
    if legal {
        // SAFETY: made by Box::into_raw in fmi2Instantiate and checked by the guard.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tol_defined: Fmi2Boolean,
    _tol: f64,
    start: f64,
    stop_defined: Fmi2Boolean,
    stop: f64,
) -> c_int {
    guarded(c, Call::SetupExperiment, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != FMI2_FALSE).then_some(stop))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> c_int {
    guarded(
        c,
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |i| i.enter_initialization_mode(),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> c_int {
    guarded(
        c,
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |i| i.exit_initialization_mode(),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> c_int {
    guarded(c, Call::Terminate, "fmi2Terminate", |i| i.terminate())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> c_int {
    guarded(c, Call::Reset, "fmi2Reset", |i| i.reset())
}

/// The shared body of the four getters: `convert` writes one value.
unsafe fn get<T>(
    c: Fmi2Component,
    function: &str,
    ty: &str,
    vr: *const u32,
    n: usize,
    out: *mut T,
    convert: impl Fn(&mut Instance, Vec<Value>, &mut [T]),
) -> c_int {
    guarded(c, Call::Get, function, |inst| {
        let vrs = unsafe { slice(vr, n, "vr") }?;
        let out = unsafe { slice_mut(out, n, "value") }?;
        let (status, values) = inst.get(vrs, ty)?;
        convert(inst, values, out);
        Ok(status)
    })
}

/// The shared body of the four setters: `convert` reads one value.
unsafe fn set<T: Copy>(
    c: Fmi2Component,
    function: &str,
    vr: *const u32,
    n: usize,
    value: *const T,
    convert: impl Fn(T) -> Result<Value, Failure>,
) -> c_int {
    guarded(c, Call::Set, function, |inst| {
        let vrs = unsafe { slice(vr, n, "vr") }?;
        let vals = unsafe { slice(value, n, "value") }?;
        let values = vals
            .iter()
            .map(|&v| convert(v))
            .collect::<Result<Vec<_>, _>>()?;
        inst.set(vrs, values)
    })
}

/// The body of the three scalar getters: `convert` takes a value of the getter's type (the
/// layer checked the type of every value reference before).
unsafe fn get_scalars<T>(
    c: Fmi2Component,
    function: &str,
    ty: &str,
    (vr, n, out): (*const u32, usize, *mut T),
    convert: fn(&Value) -> Option<T>,
) -> c_int {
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut f64,
) -> c_int {
    guarded(c, Call::Get, "fmi2GetReal", |inst| {
        let vrs = unsafe { slice(vr, n, "vr") }?;
        let out = unsafe { slice_mut(value, n, "value") }?;
        inst.get_reals(vrs, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Integer,
) -> c_int {
    let integer = |v: &Value| v.as_integer();
    unsafe { get_scalars(c, "fmi2GetInteger", "Integer", (vr, n, value), integer) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2Boolean,
) -> c_int {
    let boolean = |v: &Value| v.as_boolean().map(Fmi2Boolean::from);
    unsafe { get_scalars(c, "fmi2GetBoolean", "Boolean", (vr, n, value), boolean) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut Fmi2String,
) -> c_int {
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const f64,
) -> c_int {
    guarded(c, Call::Set, "fmi2SetReal", |inst| {
        let vrs = unsafe { slice(vr, n, "vr") }?;
        let vals = unsafe { slice(value, n, "value") }?;
        inst.set_reals(vrs, vals)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Integer,
) -> c_int {
    unsafe { set(c, "fmi2SetInteger", vr, n, value, |x| Ok(Value::Integer(x))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2Boolean,
) -> c_int {
    unsafe {
        set(c, "fmi2SetBoolean", vr, n, value, |x| {
            Ok(Value::Boolean(x != FMI2_FALSE))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const Fmi2String,
) -> c_int {
    unsafe {
        set(c, "fmi2SetString", vr, n, value, |s| {
            text(s)
                .map(Value::String)
                .ok_or_else(|| Failure::error("a string value is NULL or not UTF-8"))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> c_int {
    guarded(c, Call::FmuState, "fmi2GetFMUstate", |inst| {
        if state.is_null() {
            return Err(Failure::error("FMUstate is NULL"));
        }
        let ptr = inst.get_fmu_state(unsafe { *state } as *mut Snapshot)?;
        unsafe { *state = ptr as Fmi2FmuState };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> c_int {
    guarded(c, Call::FmuState, "fmi2SetFMUstate", |inst| {
        inst.set_fmu_state(state as *mut Snapshot)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> c_int {
    guarded(c, Call::FmuState, "fmi2FreeFMUstate", |inst| {
        if state.is_null() {
            return Err(Failure::error("FMUstate is NULL"));
        }
        inst.free_fmu_state(unsafe { *state } as *mut Snapshot)?;
        unsafe { *state = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> c_int {
    guarded(c, Call::FmuState, "fmi2SerializedFMUstateSize", |inst| {
        if size.is_null() {
            return Err(Failure::error("size is NULL"));
        }
        let bytes = inst.serialize(state as *mut Snapshot)?;
        unsafe { *size = bytes.len() };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    out: *mut Fmi2Byte,
    size: usize,
) -> c_int {
    guarded(c, Call::FmuState, "fmi2SerializeFMUstate", |inst| {
        let bytes = inst.serialize(state as *mut Snapshot)?;
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "buffer of {size} bytes is smaller than the state's {}",
                bytes.len()
            )));
        }
        let out = unsafe { slice_mut(out as *mut u8, bytes.len(), "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> c_int {
    guarded(c, Call::FmuState, "fmi2DeSerializeFMUstate", |inst| {
        if state.is_null() {
            return Err(Failure::error("FMUstate is NULL"));
        }
        let data = unsafe { slice(bytes as *const u8, size, "serializedState") }?;
        let ptr = inst.deserialize(data, unsafe { *state } as *mut Snapshot)?;
        unsafe { *state = ptr as Fmi2FmuState };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _u: *const u32,
    _nu: usize,
    _z: *const u32,
    _nz: usize,
    _dv: *const f64,
    _dz: *mut f64,
) -> c_int {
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *const f64,
) -> c_int {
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *mut f64,
) -> c_int {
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

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_prior: Fmi2Boolean,
) -> c_int {
    guarded(c, Call::DoStep, "fmi2DoStep", |inst| inst.do_step(t, h))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> c_int {
    guarded(c, Call::CancelStep, "fmi2CancelStep", |_| {
        Err(Failure::error("steps are synchronous"))
    })
}

/// Status queries: only `fmi2LastSuccessfulTime` and `fmi2Terminated` have an answer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut c_int,
) -> c_int {
    guarded(c, Call::GetStatus, "fmi2GetStatus", |_| Ok(Status::Discard))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> c_int {
    guarded(c, Call::GetStatus, "fmi2GetRealStatus", |inst| {
        if kind != FMI2_LAST_SUCCESSFUL_TIME || value.is_null() {
            return Ok(Status::Discard);
        }
        unsafe { *value = inst.time() };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut c_int,
) -> c_int {
    guarded(c, Call::GetStatus, "fmi2GetIntegerStatus", |_| {
        Ok(Status::Discard)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> c_int {
    guarded(c, Call::GetStatus, "fmi2GetBooleanStatus", |_| {
        if kind != FMI2_TERMINATED || value.is_null() {
            return Ok(Status::Discard);
        }
        unsafe { *value = FMI2_FALSE };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2String,
) -> c_int {
    guarded(c, Call::GetStatus, "fmi2GetStringStatus", |_| {
        Ok(Status::Discard)
    })
}
