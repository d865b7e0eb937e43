//! The in-process simulation harness: plant and controller stepped together in one process by
//! the master algorithm of `docs/interface.md`, without FMI. It is a test and study tool, not a
//! part of either FMU: it sits beside the FMU rooms (`fmu`, `fmi2`, `fmi3`, the models), names
//! no standard, depends on both models, and is compiled only with the `harness` feature (on by
//! default for tests, benches and the importer crate; `fmu-build` builds the shipped library
//! without it).
pub mod closed_loop;
#[cfg(test)]
mod study;
