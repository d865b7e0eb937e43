//! The `fmi3*` C entry points of Co-Simulation: thin shims over the core's instance
//! ([`crate::fmu::ffi`] for the guard, pointer checks and FMU states) with this standard's magic
//! and state table ([`super::states`]). `fmi3InstantiateCoSimulation` is defined by
//! [`crate::export_models!`] over its registry and calls [`instantiate`].
//!
//! Arrays: a variable of FMI 3.0 is a [`crate::fmu::variables::Block`] of the shared table; its
//! value reference is that of its first element, and a get or set of it moves all its
//! elements (`nValues` counts them). The elements' own value references are not FMI 3.0
//! variables and are refused.
//!
//! The contract of every export that takes an instance (its `# Safety`): `instance` is NULL or
//! a pointer the host got from `fmi3InstantiateCoSimulation` (a freed one, another standard's
//! instance or garbage whose first word is not this standard's magic is refused, not used; a
//! freed one whose memory was reused with the same first word is the one misuse the FMU cannot
//! detect), and no other call uses it at the same time. Every array argument is NULL only with
//! a length of 0, and otherwise points to as many valid elements as its length says (for
//! values: `nValues`); every string is NULL or NUL-terminated. The functions check what they
//! can (NULL, the magic, implausible lengths, `nValues` against the variables) and fail with
//! `fmi3Error` and a logged reason.
#![allow(non_snake_case, reason = "the C names of the FMI 3.0 standard")]
#![allow(
    clippy::too_many_arguments,
    reason = "the C signatures of the FMI 3.0 standard"
)]

use super::states::{Call, State};
use super::types::*;
use crate::fmu::ffi::{self, put, slice, slice_mut, text};
use crate::fmu::variables::Value;
use crate::fmu::{CallResult, Dialect, Failure, Instance, LogRules, Logger, ModelInfo, Status};
use std::ffi::{CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The magic of a live FMI 3.0 instance ("ODINFMU3"): an FMI 2.0 instance passed to an `fmi3*`
/// function (or the reverse) is refused.
pub const INSTANCE_MAGIC: u64 = 0x4F44_494E_464D_5533;

/// FMI 3.0's type names of the shared values.
pub fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Real(_) => "Float64",
        Value::Integer(_) => "Int32",
        Value::Boolean(_) => "Boolean",
        Value::String(_) => "String",
    }
}

/// FMI 3.0's names for the instance.
pub(super) static DIALECT: Dialect = Dialect {
    magic: INSTANCE_MAGIC,
    state_name: super::states::name_of,
    type_name,
    logging: LogRules::OnlyWhenOn,
};

/// The one guard of FMI 3.0: [`ffi::guarded`] with this standard's magic and state table,
/// its status as `fmi3Status`.
pub(super) fn guarded(
    c: Fmi3Instance,
    call: Call,
    function: &str,
    f: impl FnOnce(&mut Instance) -> CallResult,
) -> Fmi3Status {
    let s = ffi::guarded(
        c,
        INSTANCE_MAGIC,
        |p| call.legal_in(State::of(p)),
        function,
        f,
    );
    status(s)
}

/// The host's `fmi3LogMessageCallback` as the instance's [`Logger`].
pub(super) fn logger(env: *mut c_void, log: LogMessageCallback) -> Option<Logger> {
    let log = log?;
    Some(Box::new(move |_name, level, category, message| {
        // SAFETY: the host gave this callback and environment for this instance.
        unsafe { log(env, status(level), category.as_ptr(), message.as_ptr()) }
    }))
}

/// Logs an instantiation failure through the host's callback (there is no instance yet), if
/// the host asked for logging (`loggingOn`).
pub(super) fn refuse(
    env: *mut c_void,
    log: LogMessageCallback,
    on: bool,
    message: &str,
) -> Fmi3Instance {
    if let Some(logger) = logger(env, log).filter(|_| on) {
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        logger(c"", Status::Error, c"logStatusError", &msg);
    }
    std::ptr::null_mut()
}

/// The body of `fmi3InstantiateCoSimulation` over the models a library serves: the model with
/// the host's `instantiationToken` (the GUID of its FMI 2.0 description: one table, one token),
/// without Event Mode. The export is defined by [`crate::export_models!`].
///
/// # Safety
/// The arguments of `fmi3InstantiateCoSimulation` as a host passes them.
pub unsafe fn instantiate(
    models: &'static [ModelInfo],
    instance_name: Fmi3String,
    token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    required_intermediate: *const u32,
    n_required_intermediate: usize,
    env: *mut c_void,
    log: LogMessageCallback,
    _intermediate_update: *const c_void,
) -> Fmi3Instance {
    let accept = |info: &ModelInfo| {
        if event_mode_used != FMI3_FALSE {
            return Err(format!(
                "{} has no Event Mode (hasEventMode=\"false\"): eventModeUsed must be false",
                info.identifier
            ));
        }
        // No intermediate update is ever made, so the requested variables are only checked.
        // SAFETY: `required_intermediate` NULL or `n_required_intermediate` readable value
        // references (the contract of `instantiate`).
        unsafe {
            slice(
                required_intermediate,
                n_required_intermediate,
                "requiredIntermediateVariables",
            )
        }
        .map(|_| ())
        .map_err(|f| f.message)
    };
    // SAFETY: the contract of `instantiate`, passed on.
    unsafe {
        instantiate_as(
            "fmi3InstantiateCoSimulation",
            models,
            instance_name,
            token,
            logging_on,
            env,
            log,
            accept,
            |_| {},
        )
    }
}

/// What `fmi3InstantiateCoSimulation` and `fmi3InstantiateModelExchange` share: the model with
/// the host's `instantiationToken`, refused (logged under `function`'s name, NULL returned) when
/// the name or token is bad or `accept` says why this interface cannot serve it; else a new
/// instance, which `enter` sets up for its interface. The models need no resources, so
/// `resourcePath` is not read.
///
/// # Safety
/// `instance_name` and `token` NULL or NUL-terminated; `log` NULL or the host's callback, to
/// be called with `env`.
#[allow(
    clippy::too_many_arguments,
    reason = "the arguments both FMI 3.0 instantiate functions share, and the two hooks"
)]
pub(crate) unsafe fn instantiate_as(
    function: &str,
    models: &'static [ModelInfo],
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: Fmi3Boolean,
    env: *mut c_void,
    log: LogMessageCallback,
    accept: impl FnOnce(&ModelInfo) -> Result<(), String>,
    enter: impl FnOnce(&mut Instance),
) -> Fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let on = logging_on != FMI3_FALSE;
        let fail = |msg: String| refuse(env, log, on, &format!("{function}: {msg}"));
        // SAFETY: NULL or NUL-terminated (this function's contract).
        let named = unsafe { ffi::instance_name(instance_name) };
        let name = named.clone().unwrap_or_default();
        // SAFETY: NULL or NUL-terminated (this function's contract).
        let info = match ffi::identify(models, named, unsafe { text(token) }, "instantiationToken")
        {
            Ok(info) => info,
            Err(why) => return fail(why),
        };
        if let Err(why) = accept(info) {
            return fail(why);
        }
        let mut inst = Instance::new(info, &DIALECT, &name, logger(env, log), on);
        enter(&mut inst);
        Box::into_raw(Box::new(inst)) as Fmi3Instance
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// Scheduled Execution is not provided: NULL, and the log says why.
///
/// # Safety
/// `log` is NULL or the host's callback, to be called with `env`.
unsafe fn not_provided(
    function: &str,
    env: *mut c_void,
    log: LogMessageCallback,
    on: bool,
) -> Fmi3Instance {
    let why = format!("{function}: these FMUs provide Co-Simulation and Model Exchange only");
    catch_unwind(|| refuse(env, log, on, &why)).unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateScheduledExecution`: the common arguments, then its own (unused).
macro_rules! instantiate_not_provided {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {$(
        /// Not provided: NULL, and the log says why (if logging is on).
        ///
        /// # Safety
        /// `log` is NULL or the host's callback, to be called with `env`; no other argument
        /// is read.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            _instance_name: Fmi3String,
            _token: Fmi3String,
            _resource_path: Fmi3String,
            _visible: Fmi3Boolean,
            logging_on: Fmi3Boolean,
            env: *mut c_void,
            log: LogMessageCallback,
            $($arg: $ty),*
        ) -> Fmi3Instance {
            $(let _ = $arg;)*
            // SAFETY: `log` and `env` the host's (this function's contract).
            unsafe { not_provided(stringify!($name), env, log, logging_on != FMI3_FALSE) }
        }
    )*};
}

instantiate_not_provided! {
    fmi3InstantiateScheduledExecution(clock_update: *const c_void, lock: *const c_void,
        unlock: *const c_void);
}

/// `fmi3GetVersion`: "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// `categories` is NULL or points to `n` strings, each NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: Fmi3Instance,
    on: Fmi3Boolean,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    guarded(
        c,
        Call::SetDebugLogging,
        "fmi3SetDebugLogging",
        // SAFETY: `categories` as this function's contract says.
        |inst| unsafe { ffi::set_debug_logging(inst, on != FMI3_FALSE, n, categories) },
    )
}

/// `fmi3FreeInstance`: the instance and every FMU state it made are freed.
///
/// # Safety
/// `c` is not used again by the host.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: Fmi3Instance) {
    let legal = |p| Call::FreeInstance.legal_in(State::of(p));
    // SAFETY: `c` as this function's contract says; the guard checks it before it is freed.
    unsafe { ffi::free_instance(c, INSTANCE_MAGIC, legal, "fmi3FreeInstance") }
}

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's `fmi2SetupExperiment`) and the
/// change of state in one call.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: f64,
    start: f64,
    stop_defined: Fmi3Boolean,
    stop: f64,
) -> Fmi3Status {
    let stop = (stop_defined != FMI3_FALSE).then_some(stop);
    guarded(
        c,
        Call::EnterInitializationMode,
        "fmi3EnterInitializationMode",
        |i| {
            i.setup_experiment(start, stop)?;
            i.enter_initialization_mode()
        },
    )
}

/// `fmi3ExitInitializationMode`: the parameters are validated and the model built.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status {
    guarded(
        c,
        Call::ExitInitializationMode,
        "fmi3ExitInitializationMode",
        |i| i.exit_initialization_mode(),
    )
}

/// `fmi3Terminate`.
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(c: Fmi3Instance) -> Fmi3Status {
    guarded(c, Call::Terminate, "fmi3Terminate", |i| i.terminate())
}

/// `fmi3Reset`: the instance as after instantiation (the host's logging kept).
///
/// # Safety
/// Nothing beyond the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(c: Fmi3Instance) -> Fmi3Status {
    guarded(c, Call::Reset, "fmi3Reset", |i| i.reset())
}

/// The value reference of `time`, the independent variable that FMI 3.0 asks every model
/// description for: beyond any table's value references (which count from 0).
pub const TIME_VR: u32 = 1_000_000;

/// [`elements`]' stand-in for `time`, which is no variable of the table.
const TIME: u32 = u32::MAX;

/// The shared table's value references of the FMI 3.0 variables `vrs`, every array's elements
/// in order (`time` as [`TIME`]); their count must be the host's `nValues`.
fn elements(inst: &Instance, vrs: &[u32], n_values: usize) -> Result<Vec<u32>, Failure> {
    let blocks = &inst.info().blocks;
    let mut out = Vec::with_capacity(n_values);
    for &vr in vrs {
        if vr == TIME_VR {
            out.push(TIME);
            continue;
        }
        let b = blocks
            .starting_at(vr)
            .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
        out.extend(b.elements());
    }
    if out.len() != n_values {
        return Err(Failure::error(format!(
            "nValues = {n_values}, but the {} value references have {} values",
            vrs.len(),
            out.len()
        )));
    }
    Ok(out)
}

/// A host array of values: (value references, their count, values, their count).
type Values<T> = (*const u32, usize, T, usize);

/// The body of the getters: `read` writes the values of the elements into the host's array.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `out` NULL or to `n_values`
/// writable values (NULL only when the length is 0).
unsafe fn get<T>(
    c: Fmi3Instance,
    function: &str,
    (vr, n, out, n_values): Values<*mut T>,
    read: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> CallResult,
) -> Fmi3Status {
    guarded(c, Call::Get, function, |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (the contract of `get`).
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        // SAFETY: `out` NULL or `n_values` writable values (the contract of `get`).
        let out = unsafe { slice_mut(out, n_values, "values") }?;
        let targets = elements(inst, vrs, n_values)?;
        read(inst, &targets, out)
    })
}

/// A `read` of [`get`] through the store's values of type `ty` (`time` included, where it
/// stands); `convert` writes them.
fn through_values<T>(
    inst: &mut Instance,
    targets: &[u32],
    ty: &str,
    out: &mut [T],
    convert: impl FnOnce(&mut Instance, Vec<Value>, &mut [T]),
) -> CallResult {
    let (status, values) = if targets.contains(&TIME) {
        with_time(inst, targets, ty)?
    } else {
        inst.get(targets, ty)?
    };
    convert(inst, values, out);
    Ok(status)
}

/// The `read` of `fmi3GetFloat64`: straight into the host's array ([`Instance::get_reals`]),
/// unless `time` is among the elements.
fn reals(inst: &mut Instance, targets: &[u32], out: &mut [f64]) -> CallResult {
    if targets.contains(&TIME) {
        through_values(inst, targets, "Float64", out, |_, v, out| {
            numbers(out, &v, Value::as_real)
        })
    } else {
        inst.get_reals(targets, out)
    }
}

/// A get that includes `time`: the instance's time where [`TIME`] stands.
fn with_time(
    inst: &mut Instance,
    targets: &[u32],
    ty: &str,
) -> Result<(Status, Vec<Value>), Failure> {
    if ty != "Float64" {
        return Err(Failure::error(format!(
            "value reference {TIME_VR} (time) is a Float64, not a {ty}"
        )));
    }
    let rest: Vec<u32> = targets.iter().copied().filter(|&e| e != TIME).collect();
    let (status, values) = inst.get(&rest, ty)?;
    let mut values = values.into_iter();
    let now = Value::Real(inst.time());
    let all = targets
        .iter()
        .map(|&e| match e {
            TIME => now.clone(),
            _ => values.next().unwrap_or(Value::Real(0.0)),
        })
        .collect();
    Ok((status, all))
}

/// The body of the setters: `write` stores the host's values in the elements. A rejected
/// call changes nothing.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `value` NULL or to `n_values`
/// readable values (NULL only when the length is 0).
unsafe fn set<T: Copy>(
    c: Fmi3Instance,
    function: &str,
    (vr, n, value, n_values): Values<*const T>,
    write: impl FnOnce(&mut Instance, &[u32], &[T]) -> CallResult,
) -> Fmi3Status {
    guarded(c, Call::Set, function, |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (the contract of `set`).
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        // SAFETY: `value` NULL or `n_values` readable values (the contract of `set`).
        let vals = unsafe { slice(value, n_values, "values") }?;
        let targets = elements(inst, vrs, n_values)?;
        if targets.contains(&TIME) {
            return Err(Failure::error(format!(
                "time (value reference {TIME_VR}) is the independent variable: it cannot be set"
            )));
        }
        write(inst, &targets, vals)
    })
}

/// A `write` of [`set`] through the store's values: `convert` reads one host value.
fn from_values<T: Copy>(
    inst: &mut Instance,
    targets: &[u32],
    vals: &[T],
    convert: impl Fn(T) -> Result<Value, Failure>,
) -> CallResult {
    let values = vals.iter().map(|&v| convert(v)).collect::<Result<_, _>>()?;
    inst.set(targets, values)
}

/// Writes values of a numeric type (the core checked every value's type before).
fn numbers<T>(out: &mut [T], values: &[Value], convert: fn(&Value) -> Option<T>) {
    for (o, v) in out.iter_mut().zip(values) {
        if let Some(x) = convert(v) {
            *o = x;
        }
    }
}

/// `fmi3GetString`: the pointers stay valid until the next call with this instance.
///
/// # Safety
/// `vr` points to `n` readable value references, `values` to `n_values` writable string pointers (either NULL only when its length is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    c: Fmi3Instance,
    vr: *const u32,
    n: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let io = (vr, n, values, n_values);
    // SAFETY: this function's contract is `get`'s.
    unsafe {
        get(c, "fmi3GetString", io, |inst, targets, out| {
            through_values(inst, targets, "String", out, |inst, v, out| {
                for (o, s) in out.iter_mut().zip(inst.hold_strings(&v)) {
                    *o = s.as_ptr();
                }
            })
        })
    }
}

/// `fmi3SetString`.
///
/// # Safety
/// `vr` points to `n` readable value references, `values` to `n_values` readable string pointers, each NULL or NUL-terminated (either array NULL only when its length is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    c: Fmi3Instance,
    vr: *const u32,
    n: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    let io = (vr, n, values, n_values);
    // SAFETY: this function's contract is `set`'s; `text` reads each string NULL or
    // NUL-terminated.
    unsafe {
        set(c, "fmi3SetString", io, |inst, targets, vals| {
            from_values(inst, targets, vals, |s| {
                text(s)
                    .map(Value::String)
                    .ok_or_else(|| Failure::error("a string value is NULL or not UTF-8"))
            })
        })
    }
}

/// A get or set of a type that no variable has: legal for no value reference, so it succeeds
/// only for none (after the pointer checks), and otherwise names the variable's real type.
fn none_of_type(inst: &Instance, vrs: &[u32], ty: &str) -> CallResult {
    for &vr in vrs {
        if vr == TIME_VR {
            return Err(Failure::error(format!(
                "value reference {vr} (time) is a Float64, not a {ty}"
            )));
        }
        if inst.info().blocks.starting_at(vr).is_none() {
            return Err(Failure::error(format!("unknown value reference {vr}")));
        }
        inst.variable(vr, ty)?;
    }
    Ok(Status::Ok)
}

/// A get or set of type `ty`, which no variable has ([`none_of_type`]); `values` checks the
/// host's value array.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references; `values` checks the host's value
/// array within its own contract.
unsafe fn untyped(
    c: Fmi3Instance,
    call: Call,
    function: &str,
    (vr, n): (*const u32, usize),
    ty: &str,
    values: impl FnOnce() -> Result<(), Failure>,
) -> Fmi3Status {
    guarded(c, call, function, |inst| {
        // SAFETY: `vr` NULL or `n` readable value references (the contract of `untyped`).
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        values()?;
        none_of_type(inst, vrs, ty)
    })
}

/// The getter and setter of each numeric type. For a type the FMUs have variables of,
/// `(read, make)`: `read` takes a value of the type (the core checked every value
/// reference's type before), `make` builds one, or `reals` (Float64: the host's array
/// directly); for the others, `none` ([`untyped`]).
macro_rules! value_exports {
    ($($get:ident, $set:ident, $t:ty, $ty:literal, $kind:tt;)*) => {$(
        /// The getter of the type: `n` value references, `n_values` values (arrays whole).
        ///
        /// # Safety
        /// `vr` points to `n` readable value references, `values` to `n_values` writable
        /// values (either NULL only when its length is 0).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: Fmi3Instance,
            vr: *const u32,
            n: usize,
            values: *mut $t,
            n_values: usize,
        ) -> Fmi3Status {
            let io = (vr, n, values, n_values);
            // SAFETY: this function's contract is that of `get` (`set` in the setter) and `untyped`.
            unsafe { value_exports!(@get $kind, c, stringify!($get), $ty, io) }
        }

        /// The setter of the type: all values are checked before any is set.
        ///
        /// # Safety
        /// `vr` points to `n` readable value references, `values` to `n_values` readable
        /// values (either NULL only when its length is 0).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: Fmi3Instance,
            vr: *const u32,
            n: usize,
            values: *const $t,
            n_values: usize,
        ) -> Fmi3Status {
            let io = (vr, n, values, n_values);
            // SAFETY: this function's contract is that of `set` and `untyped`.
            unsafe { value_exports!(@set $kind, c, stringify!($set), $ty, io) }
        }
    )*};
    (@get reals, $c:ident, $f:expr, $ty:literal, $io:ident) => {
        get($c, $f, $io, reals)
    };
    (@set reals, $c:ident, $f:expr, $ty:literal, $io:ident) => {
        set($c, $f, $io, |inst, targets, vals| inst.set_reals(targets, vals))
    };
    (@get ($read:expr, $make:expr), $c:ident, $f:expr, $ty:literal, $io:ident) => {
        get($c, $f, $io, |inst, targets, out| {
            through_values(inst, targets, $ty, out, |_, v, out| numbers(out, &v, $read))
        })
    };
    (@set ($read:expr, $make:expr), $c:ident, $f:expr, $ty:literal, $io:ident) => {
        set($c, $f, $io, |inst, targets, vals| {
            from_values(inst, targets, vals, |x| Ok($make(x)))
        })
    };
    (@get none, $c:ident, $f:expr, $ty:literal, $io:ident) => {{
        let (vr, n, values, n_values) = $io;
        let values = || slice_mut(values, n_values, "values").map(drop);
        untyped($c, Call::Get, $f, (vr, n), $ty, values)
    }};
    (@set none, $c:ident, $f:expr, $ty:literal, $io:ident) => {{
        let (vr, n, values, n_values) = $io;
        let values = || slice(values, n_values, "values").map(drop);
        untyped($c, Call::Set, $f, (vr, n), $ty, values)
    }};
}

value_exports! {
    fmi3GetFloat64, fmi3SetFloat64, f64, "Float64", reals;
    fmi3GetInt32, fmi3SetInt32, i32, "Int32", (Value::as_integer, Value::Integer);
    fmi3GetBoolean, fmi3SetBoolean, Fmi3Boolean, "Boolean", (
        |v: &Value| v.as_boolean().map(Fmi3Boolean::from),
        |x: Fmi3Boolean| Value::Boolean(x != FMI3_FALSE)
    );
    fmi3GetFloat32, fmi3SetFloat32, f32, "Float32", none;
    fmi3GetInt8, fmi3SetInt8, i8, "Int8", none;
    fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8", none;
    fmi3GetInt16, fmi3SetInt16, i16, "Int16", none;
    fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16", none;
    fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32", none;
    fmi3GetInt64, fmi3SetInt64, i64, "Int64", none;
    fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64", none;
}

/// `fmi3GetBinary`: no variable is a Binary; an error for any value reference.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `values` NULL or to `n_values` writable pointers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: Fmi3Instance,
    vr: *const u32,
    n: usize,
    _value_sizes: *mut usize,
    values: *mut *const u8,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: `values` NULL or `n_values` writable pointers (this function's contract).
    let values = || unsafe { slice_mut(values, n_values, "values") }.map(drop);
    // SAFETY: `vr` NULL or `n` readable value references (this function's contract).
    unsafe { untyped(c, Call::Get, "fmi3GetBinary", (vr, n), "Binary", values) }
}

/// `fmi3SetBinary`: no variable is a Binary; an error for any value reference.
///
/// # Safety
/// `vr` is NULL or points to `n` readable value references, `values` NULL or to `n_values` readable pointers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: Fmi3Instance,
    vr: *const u32,
    n: usize,
    _value_sizes: *const usize,
    values: *const *const u8,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: `values` NULL or `n_values` readable pointers (this function's contract).
    let values = || unsafe { slice(values, n_values, "values") }.map(drop);
    // SAFETY: `vr` NULL or `n` readable value references (this function's contract).
    unsafe { untyped(c, Call::Set, "fmi3SetBinary", (vr, n), "Binary", values) }
}

ffi::fmu_state_exports! {
    guarded, Call::FmuState, u8,
    fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState,
    fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState
}

/// `fmi3DoStep`: one communication step; no event, no early return, never a request to terminate.
///
/// # Safety
/// Each of the four output pointers is NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: Fmi3Instance,
    t: f64,
    h: f64,
    _no_set_fmu_state_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    // SAFETY: each output pointer is NULL or writable (this function's contract); none is
    // written before all were found not NULL.
    guarded(c, Call::DoStep, "fmi3DoStep", |inst| unsafe {
        // Every output pointer is checked before any is written: a NULL one leaves the others
        // as they were.
        let outputs = [
            (event_handling_needed.is_null(), "eventHandlingNeeded"),
            (terminate_simulation.is_null(), "terminateSimulation"),
            (early_return.is_null(), "earlyReturn"),
            (last_successful_time.is_null(), "lastSuccessfulTime"),
        ];
        if let Some((_, name)) = outputs.iter().find(|(null, _)| *null) {
            return Err(Failure::error(format!("{name} is NULL; nothing was done")));
        }
        put(event_handling_needed, FMI3_FALSE, "eventHandlingNeeded")?;
        put(terminate_simulation, FMI3_FALSE, "terminateSimulation")?;
        put(early_return, FMI3_FALSE, "earlyReturn")?;
        let status = inst.do_step(t, h);
        *last_successful_time = inst.time();
        status
    })
}

/// The functions of what the FMUs do not provide: each fails, with its reason, in the states
/// its group is legal in (and as an illegal call in every other).
macro_rules! not_provided {
    (@why $why:literal) => { $why };
    ($($name:ident($($arg:ident: $ty:ty),*) => $call:ident, $why:tt;)*) => {$(
        /// Not provided: an error with the reason, in the states its group is legal in.
        ///
        /// # Safety
        /// Nothing beyond the module's contract: no other argument is read.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: Fmi3Instance, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            guarded(c, Call::$call, stringify!($name), |_| {
                Err(Failure::error(not_provided!(@why $why)))
            })
        }
    )*};
}

type Vrs = *const u32;

not_provided! {
    fmi3EnterStepMode() => EventMode, "no Event Mode: Step Mode follows Initialization Mode";
    fmi3EvaluateDiscreteStates() => EventMode, "no Event Mode";
    fmi3EnterConfigurationMode() => ConfigurationMode, "no structural parameters";
    fmi3ExitConfigurationMode() => ConfigurationMode, "no structural parameters";
    fmi3GetClock(vr: Vrs, n: usize, v: *mut u8) => Clocks, "no clocks";
    fmi3SetClock(vr: Vrs, n: usize, v: *const u8) => Clocks, "no clocks";
    fmi3GetIntervalDecimal(vr: Vrs, n: usize, i: *mut f64, q: *mut i32) => Clocks, "no clocks";
    fmi3GetIntervalFraction(vr: Vrs, n: usize, k: *mut u64, r: *mut u64, q: *mut i32)
        => Clocks, "no clocks";
    fmi3GetShiftDecimal(vr: Vrs, n: usize, s: *mut f64) => Clocks, "no clocks";
    fmi3GetShiftFraction(vr: Vrs, n: usize, k: *mut u64, r: *mut u64) => Clocks, "no clocks";
    fmi3SetIntervalDecimal(vr: Vrs, n: usize, i: *const f64) => Clocks, "no clocks";
    fmi3SetIntervalFraction(vr: Vrs, n: usize, k: *const u64, r: *const u64)
        => Clocks, "no clocks";
    fmi3SetShiftDecimal(vr: Vrs, n: usize, s: *const f64) => Clocks, "no clocks";
    fmi3SetShiftFraction(vr: Vrs, n: usize, k: *const u64, r: *const u64)
        => Clocks, "no clocks";
    fmi3GetNumberOfVariableDependencies(vr: u32, n: *mut usize) => VariableDependencies,
        "not provided (providesPerElementDependencies=\"false\"): see ModelStructure";
    fmi3GetVariableDependencies(vr: u32, ed: *mut usize, i: *mut u32, ei: *mut usize,
        k: *mut i32, n: usize) => VariableDependencies,
        "not provided (providesPerElementDependencies=\"false\"): see ModelStructure";
    fmi3GetDirectionalDerivative(u: Vrs, nu: usize, k: Vrs, nk: usize, s: *const f64,
        ns: usize, d: *mut f64, nd: usize) => Derivatives,
        "not provided (providesDirectionalDerivatives=\"false\")";
    fmi3GetAdjointDerivative(u: Vrs, nu: usize, k: Vrs, nk: usize, s: *const f64,
        ns: usize, d: *mut f64, nd: usize) => Derivatives,
        "not provided (providesAdjointDerivatives=\"false\")";
    fmi3GetOutputDerivatives(vr: Vrs, n: usize, o: *const i32, v: *mut f64, nv: usize)
        => GetOutputDerivatives, "no output derivatives (maxOutputDerivativeOrder=\"0\")";
    fmi3ActivateModelPartition(clock: u32, t: f64) => OtherInterfaces,
        "a Scheduled Execution function: these FMUs provide Co-Simulation only";
}
