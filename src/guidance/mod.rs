//! The guidance block: a third FMU, `OdinGuidance`, that publishes the desired trajectory of
//! paper Section 4.1 (6) ([`crate::trajectory`], the controller's own `reference = 1` formula)
//! as outputs `eta_d`, `eta_d_dot`, `eta_d_ddot`, so that a system model can wire the
//! reference into a controller with `reference = 2` from outside (the SSP package's
//! `Guidance.ssd`). No state and no inputs: its outputs are the formula at the FMU's own time
//! (the instance clock, `docs/fmi.md`), so any master's way of forming times gives the same
//! values.
pub mod fmu;
