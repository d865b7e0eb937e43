//! FMI 2.0 Co-Simulation and Model Exchange over the core ([`crate::fmu`]): the `fmi2*` C
//! exports ([`exports`], Model Exchange's in [`me`]),
//! the C types and the status mapping ([`types`]), the calling-sequence table of section 4.2.4
//! over the core's phases ([`states`]) and the model description ([`xml`]). A sibling of FMI
//! 3.0 (`fmi3`), which it does not name: what both need is in the core.
pub mod exports;
pub mod me;
pub mod states;
pub mod types;
pub mod xml;
