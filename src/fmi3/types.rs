//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) where
//! they differ from plain Rust types (`fmi3ValueReference` is `u32`, `fmi3Float64` is `f64`,
//! `fmi3Byte` is `u8`, `fmi3Int32` is `i32`, `fmi3FMUState` and `fmi3InstanceEnvironment`
//! are `*mut c_void`), and the status mapping.
use crate::fmu::Status;
use std::ffi::{c_char, c_int, c_void};

/// `fmi3Instance`: an opaque pointer to the core's instance.
pub type Fmi3Instance = *mut c_void;
/// `fmi3Boolean` is C `bool`; it is read as a byte (any non-zero byte is true), so that a host
/// passing another value than 0 or 1 is no undefined behaviour on our side.
pub type Fmi3Boolean = u8;
/// `fmi3False`.
pub const FMI3_FALSE: Fmi3Boolean = 0;
/// `fmi3String`.
pub type Fmi3String = *const c_char;
/// `fmi3Status` (a C enum): the core's [`Status`] has its values.
pub type Fmi3Status = c_int;
/// `fmi3OK`.
pub const FMI3_OK: Fmi3Status = 0;
/// `fmi3Warning`.
pub const FMI3_WARNING: Fmi3Status = 1;
/// `fmi3Discard`.
pub const FMI3_DISCARD: Fmi3Status = 2;
/// `fmi3Error`.
pub const FMI3_ERROR: Fmi3Status = 3;
/// `fmi3Fatal`.
pub const FMI3_FATAL: Fmi3Status = 4;

/// The `fmi3Status` of a core status.
pub const fn status(s: Status) -> Fmi3Status {
    match s {
        Status::Ok => FMI3_OK,
        Status::Warning => FMI3_WARNING,
        Status::Discard => FMI3_DISCARD,
        Status::Error => FMI3_ERROR,
        Status::Fatal => FMI3_FATAL,
    }
}
/// `fmi3LogMessageCallback`: (instanceEnvironment, status, category, message), not variadic.
pub type LogMessageCallback =
    Option<unsafe extern "C" fn(*mut c_void, Fmi3Status, Fmi3String, Fmi3String)>;
