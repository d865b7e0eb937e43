//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) where
//! they differ from plain Rust types (`fmi3ValueReference` is `u32`, `fmi3Float64` is `f64`,
//! `fmi3Byte` is `u8`, `fmi3Int32` is `i32`, `fmi3FMUState` and `fmi3InstanceEnvironment`
//! are `*mut c_void`). `fmi3Status` has the values of [`crate::fmi::types::Status`] without
//! `Pending`.
use std::ffi::{c_char, c_int, c_void};

/// `fmi3Instance`: an opaque pointer to the shared instance.
pub type Fmi3Instance = *mut c_void;
/// `fmi3Boolean` is C `bool`; it is read as a byte (any non-zero byte is true), so that a host
/// passing another value than 0 or 1 is no undefined behaviour on our side.
pub type Fmi3Boolean = u8;
/// `fmi3False`.
pub const FMI3_FALSE: Fmi3Boolean = 0;
/// `fmi3String`.
pub type Fmi3String = *const c_char;
/// `fmi3Status` (a C enum).
pub type Fmi3Status = c_int;
/// `fmi3LogMessageCallback`: (instanceEnvironment, status, category, message), not variadic.
pub type LogMessageCallback =
    Option<unsafe extern "C" fn(*mut c_void, Fmi3Status, Fmi3String, Fmi3String)>;
