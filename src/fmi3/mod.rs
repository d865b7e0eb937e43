//! FMI 3.0 Co-Simulation and Model Exchange over the core ([`crate::fmu`]), a sibling of FMI
//! 2.0 (`fmi2`), which it does not name: the `fmi3*` exports ([`exports`], Model Exchange's in
//! [`me`]), the FMI 3.0 state table over the core's phases ([`states`]), the C types and the
//! status mapping ([`types`]) and, with the feature `xml`, the model description written
//! through rust-fmi's `fmi-schema` ([`xml`]).
//!
//! What comes from the core and is not written again here: the variable table and store, the
//! parameter validation (the models' `initialize`), the instance with its argument checks,
//! logging categories, clock, FMU-state snapshots and their serialized format, and the C-side
//! guard and pointer checks ([`crate::fmu::ffi`]). What is FMI 3.0's own: the states and their
//! table, the type names (`Float64`, `Int32`), the non-variadic logger, the arrays
//! ([`crate::fmu::variables::Blocks`] shown as variables with `<Dimension>`), `fmi3DoStep`'s
//! outputs and the functions of the modes the FMUs do not have (Event, Configuration, clocks),
//! which are illegal in every state.
pub mod exports;
pub mod me;
pub mod states;
pub mod types;
#[cfg(feature = "xml")]
pub mod xml;
