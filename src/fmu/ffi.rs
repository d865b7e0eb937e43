//! The C side every standard's exports share: the guard that every call with an instance runs
//! through, the checks of the host's pointers and arrays, and the FMU-state functions, whose C
//! signatures are the same in FMI 2.0 and 3.0. Each standard passes its own instance magic and
//! its own table of legal calls, and turns the [`Status`] into its C enum.
use super::ModelInfo;
use super::instance::{CallResult, Failure, Instance, Snapshot};
use super::phase::Phase;
use super::status::Status;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The guard: a live instance of the standard (`magic`), a legal phase for the call (`legal`,
/// the standard's table), no panic escaping, not even one from the logging around the call.
/// Returns the status, which the standard converts to its C enum.
pub fn guarded(
    c: *mut c_void,
    magic: u64,
    legal: impl FnOnce(Phase) -> bool,
    function: &str,
    f: impl FnOnce(&mut Instance) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: the host passes an instance from its standard's instantiate. The magic is read
    // through the raw pointer, before any reference to the instance exists, and rejects most
    // misuse (a freed instance, the other standard's instance, garbage).
    let found = unsafe { std::ptr::addr_of!((*(c as *const Instance)).magic).read() };
    if found != magic {
        return Status::Error;
    }
    // SAFETY: a live instance of this standard (the magic), used by one call at a time.
    let inst = unsafe { &mut *(c as *mut Instance) };
    let call = catch_unwind(AssertUnwindSafe(|| {
        if !legal(inst.phase()) {
            let f = Failure::error(format!(
                "illegal call sequence in state {}",
                inst.state_name()
            ));
            inst.log_failure(function, &f);
            inst.fail_to(Status::Error);
            return Status::Error;
        }
        if inst.tracing() {
            inst.log(Status::Ok, "logCalls", function);
        }
        match f(&mut *inst) {
            Ok(status) => status,
            Err(failure) => {
                inst.log_failure(function, &failure);
                inst.fail_to(failure.status);
                failure.status
            }
        }
    }));
    match call {
        Ok(status) => status,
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
            // Should the logging itself panic again, the instance is still Fatal.
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log_failure(function, &failure)));
            inst.fail_to(Status::Fatal);
            Status::Fatal
        }
    }
}

/// Frees an instance after the guard found it live and `FreeInstance` legal.
///
/// # Safety
/// `c` is NULL or came from `Box::into_raw` in the standard's instantiate (the guard rejects
/// anything else whose first word is not `magic`).
pub unsafe fn free_instance(
    c: *mut c_void,
    magic: u64,
    legal: impl FnOnce(Phase) -> bool,
    function: &str,
) {
    let mut ok = false;
    guarded(c, magic, legal, function, |_| {
        ok = true;
        Ok(Status::Ok)
    });
    if ok {
        // SAFETY: made by Box::into_raw in instantiate and checked by the guard.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance) }));
    }
}

/// The common checks of both standards' instantiate: a name, and the model among `models`
/// whose GUID is the host's `token` (FMI 2.0's `GUID`, FMI 3.0's `instantiationToken`, called
/// `what` in the message).
pub fn identify(
    models: &'static [ModelInfo],
    name: Result<String, String>,
    token: Option<String>,
    what: &str,
) -> Result<&'static ModelInfo, String> {
    name?;
    let token = token.ok_or_else(|| format!("{what} is NULL"))?;
    models.iter().find(|m| m.guid == token).ok_or_else(|| {
        let served: Vec<String> = models
            .iter()
            .map(|m| format!("{} {}", m.identifier, m.guid))
            .collect();
        format!(
            "unknown {what} {token}: this library serves {}",
            served.join(", ")
        )
    })
}

/// The `instanceName` argument of instantiate: an error says whether it is NULL, empty or
/// not UTF-8 (with the position of the first bad byte).
///
/// # Safety
/// `s` is NULL or NUL-terminated.
pub unsafe fn instance_name(s: *const c_char) -> Result<String, String> {
    if s.is_null() {
        return Err("instanceName is NULL".into());
    }
    // SAFETY: a NUL-terminated string from the host.
    let bytes = unsafe { CStr::from_ptr(s) }.to_bytes();
    if bytes.is_empty() {
        return Err("instanceName is empty".into());
    }
    std::str::from_utf8(bytes).map(str::to_owned).map_err(|e| {
        format!(
            "instanceName is not valid UTF-8: byte {} of {} (0x{:02x}) begins no UTF-8 character",
            e.valid_up_to() + 1,
            bytes.len(),
            bytes[e.valid_up_to()]
        )
    })
}

/// A C string argument, `None` if NULL or not UTF-8.
///
/// # Safety
/// `s` is NULL or NUL-terminated.
pub unsafe fn text(s: *const c_char) -> Option<String> {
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

/// The host's array as a slice (`check_array`'s rules: NULL only when empty, a plausible length).
///
/// # Safety
/// `p` points to `n` valid elements when it is not NULL.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if !check_array(p, n, what)? {
        return Ok(&[]);
    }
    // SAFETY: the host promises n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// The host's output array as a mutable slice (`check_array`'s rules).
///
/// # Safety
/// `p` points to `n` writable elements when it is not NULL.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if !check_array(p, n, what)? {
        return Ok(&mut []);
    }
    // SAFETY: the host promises n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Writes one value to a host output pointer; NULL is an error naming it.
///
/// # Safety
/// `p` is NULL or writable.
pub unsafe fn put<T>(p: *mut T, value: T, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(Failure::error(format!("{what} is NULL")));
    }
    // SAFETY: a writable pointer from the host (checked for NULL).
    unsafe { *p = value };
    Ok(())
}

/// `fmi2CompletedIntegratorStep` / `fmi3CompletedIntegratorStep` inside the guard: both flags
/// refused when NULL before anything is done, then the step, then both flags set to `no` (a
/// step never asks for Event Mode, the time events do, nor for the end).
///
/// # Safety
/// `enter_event_mode` and `terminate_simulation` are NULL or writable.
pub unsafe fn completed_integrator_step<B: Copy>(
    i: &mut Instance,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
    no: B,
) -> CallResult {
    for (p, name) in [
        (enter_event_mode, "enterEventMode"),
        (terminate_simulation, "terminateSimulation"),
    ] {
        if p.is_null() {
            return Err(Failure::error(format!("{name} is NULL; nothing was done")));
        }
    }
    let status = i.completed_integrator_step()?;
    // SAFETY: not NULL (refused above), so writable (this function's contract).
    unsafe { put(enter_event_mode, no, "enterEventMode") }?;
    // SAFETY: as above.
    unsafe { put(terminate_simulation, no, "terminateSimulation") }?;
    Ok(status)
}

/// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: `n` category names at `categories`.
///
/// # Safety
/// `categories` is NULL or points to `n` strings that are NULL or NUL-terminated.
pub unsafe fn set_debug_logging(
    inst: &mut Instance,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> CallResult {
    // SAFETY: the caller's contract: NULL or `n` readable string pointers.
    let cats = unsafe { slice(categories, n, "categories") }?;
    // SAFETY: each of them NULL or NUL-terminated (the caller's contract).
    let names: Option<Vec<String>> = cats.iter().map(|&s| unsafe { text(s) }).collect();
    let names = names.ok_or_else(|| Failure::error("a category is NULL or not UTF-8"))?;
    inst.set_debug_logging(on, &names)
}

/// Reads the FMU-state pointer the host passes by address; NULL is an error.
///
/// # Safety
/// `state` is NULL or readable.
unsafe fn state_in(state: *mut *mut c_void) -> Result<*mut Snapshot, Failure> {
    if state.is_null() {
        return Err(Failure::error("FMUstate is NULL"));
    }
    // SAFETY: a readable pointer from the host (checked for NULL).
    Ok(unsafe { *state } as *mut Snapshot)
}

/// `fmi2GetFMUstate` / `fmi3GetFMUState`.
///
/// # Safety
/// `state` is NULL or points to a state pointer the host owns.
pub unsafe fn get_fmu_state(inst: &mut Instance, state: *mut *mut c_void) -> CallResult {
    // SAFETY: `state` is NULL or readable (the caller's contract).
    let ptr = inst.get_fmu_state(unsafe { state_in(state) }?)?;
    // SAFETY: `state_in` found it not NULL, and the host owns it: writable.
    unsafe { *state = ptr as *mut c_void };
    Ok(Status::Ok)
}

/// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
///
/// # Safety
/// As [`get_fmu_state`].
pub unsafe fn free_fmu_state(inst: &mut Instance, state: *mut *mut c_void) -> CallResult {
    // SAFETY: `state` is NULL or readable (the caller's contract).
    inst.free_fmu_state(unsafe { state_in(state) }?)?;
    // SAFETY: `state_in` found it not NULL, and the host owns it: writable.
    unsafe { *state = std::ptr::null_mut() };
    Ok(Status::Ok)
}

/// `fmi2SerializedFMUstateSize` / `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `size` is NULL or writable.
pub unsafe fn serialized_size(inst: &Instance, state: *mut c_void, size: *mut usize) -> CallResult {
    let bytes = inst.serialize(state as *mut Snapshot)?;
    // SAFETY: `size` is NULL or writable (the caller's contract); `put` checks NULL.
    unsafe { put(size, bytes.len(), "size") }?;
    Ok(Status::Ok)
}

/// `fmi2SerializeFMUstate` / `fmi3SerializeFMUState`.
///
/// # Safety
/// `out` is NULL or points to `size` writable bytes.
pub unsafe fn serialize(
    inst: &Instance,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> CallResult {
    let bytes = inst.serialize(state as *mut Snapshot)?;
    if size < bytes.len() {
        return Err(Failure::error(format!(
            "buffer of {size} bytes is smaller than the state's {}",
            bytes.len()
        )));
    }
    // SAFETY: `out` has `size` writable bytes (the caller's contract), and `size` is at least
    // `bytes.len()` (checked above).
    let out = unsafe { slice_mut(out, bytes.len(), "serializedState") }?;
    out.copy_from_slice(&bytes);
    Ok(Status::Ok)
}

/// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState`.
///
/// # Safety
/// `bytes` is NULL or points to `size` readable bytes; `state` as in [`get_fmu_state`].
pub unsafe fn deserialize(
    inst: &mut Instance,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> CallResult {
    // SAFETY: `state` is NULL or readable (the caller's contract).
    let existing = unsafe { state_in(state) }?;
    // SAFETY: `bytes` is NULL or has `size` readable bytes (the caller's contract).
    let data = unsafe { slice(bytes, size, "serializedState") }?;
    let ptr = inst.deserialize(data, existing)?;
    // SAFETY: `state_in` found it not NULL, and the host owns it: writable.
    unsafe { *state = ptr as *mut c_void };
    Ok(Status::Ok)
}

/// The six FMU-state exports of a standard, whose C signatures are the same in FMI 2.0 and 3.0:
/// `guard` is the standard's guard (returning its C status), `call` its table's row for them,
/// `byte` its byte type.
macro_rules! fmu_state_exports {
    (
        $guard:ident, $call:expr, $byte:ty,
        $get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident, $deserialize:ident
    ) => {
        /// Saves the instance's state (`GetFMUstate`): a new one, or `*state` overwritten.
        ///
        /// # Safety
        /// `c` is NULL or an instance of this standard; `state` is NULL or points to NULL or
        /// to a state of this instance.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: *mut ::std::ffi::c_void,
            state: *mut *mut ::std::ffi::c_void,
        ) -> ::std::ffi::c_int {
            // SAFETY: the host's `state`, as this function's contract says.
            $guard(c, $call, stringify!($get), |inst| unsafe {
                $crate::fmu::ffi::get_fmu_state(inst, state)
            })
        }

        /// Restores a saved state (`SetFMUstate`).
        ///
        /// # Safety
        /// `c` is NULL or an instance of this standard; `state` is any pointer (only a live
        /// state of this instance is used).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: *mut ::std::ffi::c_void,
            state: *mut ::std::ffi::c_void,
        ) -> ::std::ffi::c_int {
            $guard(c, $call, stringify!($set), |inst| {
                inst.set_fmu_state(state as *mut $crate::fmu::instance::Snapshot)
            })
        }

        /// Frees a saved state (`FreeFMUstate`) and sets `*state` to NULL.
        ///
        /// # Safety
        /// As the getter's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $free(
            c: *mut ::std::ffi::c_void,
            state: *mut *mut ::std::ffi::c_void,
        ) -> ::std::ffi::c_int {
            // SAFETY: the host's `state`, as this function's contract says.
            $guard(c, $call, stringify!($free), |inst| unsafe {
                $crate::fmu::ffi::free_fmu_state(inst, state)
            })
        }

        /// The size of a saved state's bytes (`SerializedFMUstateSize`).
        ///
        /// # Safety
        /// `c` is NULL or an instance of this standard; `size` is NULL or writable.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $size(
            c: *mut ::std::ffi::c_void,
            state: *mut ::std::ffi::c_void,
            size: *mut usize,
        ) -> ::std::ffi::c_int {
            // SAFETY: the host's `size`, as this function's contract says.
            $guard(c, $call, stringify!($size), |inst| unsafe {
                $crate::fmu::ffi::serialized_size(inst, state, size)
            })
        }

        /// A saved state's bytes (`SerializeFMUstate`).
        ///
        /// # Safety
        /// `c` is NULL or an instance of this standard; `out` is NULL or has `size` writable
        /// bytes.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $serialize(
            c: *mut ::std::ffi::c_void,
            state: *mut ::std::ffi::c_void,
            out: *mut $byte,
            size: usize,
        ) -> ::std::ffi::c_int {
            // SAFETY: the host's `out` and `size`, as this function's contract says.
            $guard(c, $call, stringify!($serialize), |inst| unsafe {
                $crate::fmu::ffi::serialize(inst, state, out as *mut u8, size)
            })
        }

        /// A state from its bytes (`DeSerializeFMUstate`): a new one, or `*state` overwritten.
        ///
        /// # Safety
        /// `c` is NULL or an instance of this standard; `bytes` is NULL or has `size` readable
        /// bytes; `state` as the getter's.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $deserialize(
            c: *mut ::std::ffi::c_void,
            bytes: *const $byte,
            size: usize,
            state: *mut *mut ::std::ffi::c_void,
        ) -> ::std::ffi::c_int {
            // SAFETY: the host's `bytes`, `size` and `state`, as this function's contract says.
            $guard(c, $call, stringify!($deserialize), |inst| unsafe {
                $crate::fmu::ffi::deserialize(inst, bytes as *const u8, size, state)
            })
        }
    };
}
pub(crate) use fmu_state_exports;
