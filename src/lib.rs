//! odin-fmu: the ODIN AUV, its region-tracking controller (doi 10.3390/jmse11112119) and a
//! guidance block publishing the paper's reference trajectory, as FMI 2.0 and FMI 3.0
//! Co-Simulation FMUs (the plant and the guidance also Model Exchange, `docs/model-exchange.md`).
//! This file is the composition root: the one place that names the models and the standards
//! together, and registers the models with both ([`export_models!`]).
//!
//! **One cdylib serves all three FMUs and both standards**: `fmi2Instantiate` and
//! `fmi3InstantiateCoSimulation` pick the model by the GUID (instantiation token) the host
//! passes, and each `.fmu` carries the same library under its own `modelIdentifier`. One
//! standard-neutral core ([`fmu`]) holds the instance; FMI 2.0 ([`fmi2`]) and FMI 3.0
//! ([`fmi3`]) are equal siblings over it, as the Reference FMUs' `fmi2Functions.c` and
//! `fmi3Functions.c` are over their `cosimulation.c`. Other exporters choose otherwise on the
//! library: the Modelica Reference FMUs build one library per model from shared sources, and
//! rust-fmi has one crate per model (`export_fmu!` once in each). Ours: one binary, the core
//! compiled once, the physics ([`marine`]) shared by plant and controller, and one artefact to
//! audit and test; the per-model split would buy only smaller files. The cost is a few hundred
//! kilobytes of the other models' code in each `.fmu`.
//!
//! Rooms and call chain (`docs/architecture.md`):
//!
//! ```text
//! C host -> fmi2::exports       33 extern "C" fmi2* shims (fmi3::exports: 74 fmi3* shims):
//!                               the standard's state table (fmi2::states / fmi3::states),
//!                               its C types and status; the 34th (75th), fmi2Instantiate
//!                               (fmi3InstantiateCoSimulation), comes from export_models! below
//!                               and calls fmi2::exports::instantiate(models(), ..)
//!        -> fmu::ffi            the one guard of both: instance magic, the standard's table,
//!                               catch_unwind; host pointer and array checks; FMU-state calls
//!        -> fmu::instance       Instance: calling sequence in neutral Phases, argument checks,
//!                               logging, the variable Store, clock, FMU state snapshots and
//!                               serialization, reset; a Dialect carries a standard's names
//!        -> dyn fmu::Model      the registered model with the host's GUID
//!        -> plant::fmu::OdinAuv, controller::fmu::RegionTrackingController,
//!           guidance::fmu::OdinGuidance
//!                               variable tables and hooks, on the core's model-facing API only
//!                               (Model, ModelInfo, Store, variable tables, params, encoding)
//!        -> pure modules        plant::Plant (dynamics, environment, thrusters), controller
//!                               (Controller: law engine, laws proposed/R28/R31, filters,
//!                               observer, compensators), marine (Fossen's kinematics, ODIN's
//!                               M, C, D, g, E, thruster limits), trajectory (the paper's
//!                               reference, for the controller and the guidance), integrator
//!                               (RK4), rng
//! ```
//!
//! Dependencies point down only (`tests/layering.rs`): `fmu` names no standard and no model,
//! `fmi2` and `fmi3` name the core and not each other, a model names the core and never a
//! standard, `controller` and `plant` share only `marine`, `controller` and `guidance` share
//! `trajectory` (one formula, not a copy), and [`harness`] (the in-process closed loop, feature
//! `harness`, not in the shipped library) is the one module that uses plant and controller
//! together.
// The unsafe boundary written down: every unsafe block says why it holds, every public unsafe
// function states its contract, and every allowed lint says why.
#![deny(
    clippy::undocumented_unsafe_blocks,
    clippy::missing_safety_doc,
    clippy::allow_attributes_without_reason
)]
pub mod controller;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod guidance;
#[cfg(any(test, feature = "harness"))]
pub mod harness;
pub mod integrator;
pub mod marine;
pub mod num;
pub mod plant;
pub mod rng;
pub mod trajectory;

/// Registers the models this library serves, in the spirit of rust-fmi's `export_fmu!`: each
/// argument is a `fn() -> fmu::ModelInfo`. Defines, at the place of the call, `models()` (every
/// registered model, built once, in order), `model(identifier)`, and the C export
/// `fmi2Instantiate`, which picks among `models()` by GUID. Called once, here.
#[macro_export]
macro_rules! export_models {
    ($($info:path),+ $(,)?) => {
        /// Every model this library serves, in registration order (built once).
        pub fn models() -> &'static [$crate::fmu::ModelInfo] {
            static MODELS: ::std::sync::OnceLock<::std::vec::Vec<$crate::fmu::ModelInfo>> =
                ::std::sync::OnceLock::new();
            MODELS.get_or_init(|| ::std::vec![$($info()),+])
        }

        /// The registered model with this `modelIdentifier`.
        pub fn model(identifier: &str) -> ::std::option::Option<&'static $crate::fmu::ModelInfo> {
            models().iter().find(|m| m.identifier == identifier)
        }

        /// `fmi2Instantiate`: the registered model with the host's GUID
        /// ([`fmi2::exports::instantiate`]($crate::fmi2::exports::instantiate)).
        ///
        /// # Safety
        /// As FMI 2.0 says: NULL or NUL-terminated strings, `functions` NULL or valid.
        #[allow(non_snake_case, reason = "the C name of the FMI 2.0 standard")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::fmi2::types::Fmi2String,
            fmu_type: ::std::ffi::c_int,
            guid: $crate::fmi2::types::Fmi2String,
            resource_location: $crate::fmi2::types::Fmi2String,
            functions: *const $crate::fmi2::types::CallbackFunctions,
            visible: $crate::fmi2::types::Fmi2Boolean,
            logging_on: $crate::fmi2::types::Fmi2Boolean,
        ) -> $crate::fmi2::types::Fmi2Component {
            // SAFETY: the host's arguments, passed on unchanged: the contract of `instantiate`
            // is this function's.
            unsafe {
                $crate::fmi2::exports::instantiate(
                    models(),
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
        }

        /// `fmi3InstantiateCoSimulation`: the registered model with the host's
        /// `instantiationToken` ([`fmi3::exports::instantiate`]($crate::fmi3::exports::instantiate)).
        ///
        /// # Safety
        /// As FMI 3.0 says: NULL or NUL-terminated strings, arrays of the given lengths.
        #[allow(
            non_snake_case,
            clippy::too_many_arguments,
            reason = "the C name and signature of the FMI 3.0 standard"
        )]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: $crate::fmi3::types::Fmi3String,
            token: $crate::fmi3::types::Fmi3String,
            resource_path: $crate::fmi3::types::Fmi3String,
            visible: $crate::fmi3::types::Fmi3Boolean,
            logging_on: $crate::fmi3::types::Fmi3Boolean,
            event_mode_used: $crate::fmi3::types::Fmi3Boolean,
            early_return_allowed: $crate::fmi3::types::Fmi3Boolean,
            required_intermediate: *const u32,
            n_required_intermediate: usize,
            env: *mut ::std::ffi::c_void,
            log: $crate::fmi3::types::LogMessageCallback,
            intermediate_update: *const ::std::ffi::c_void,
        ) -> $crate::fmi3::types::Fmi3Instance {
            // SAFETY: the host's arguments, passed on unchanged: the contract of `instantiate`
            // is this function's.
            unsafe {
                $crate::fmi3::exports::instantiate(
                    models(),
                    instance_name,
                    token,
                    resource_path,
                    visible,
                    logging_on,
                    event_mode_used,
                    early_return_allowed,
                    required_intermediate,
                    n_required_intermediate,
                    env,
                    log,
                    intermediate_update,
                )
            }
        }

        /// `fmi3InstantiateModelExchange`: the registered model with the host's
        /// `instantiationToken`, if it provides Model Exchange
        /// ([`fmi3::me::instantiate`]($crate::fmi3::me::instantiate)).
        ///
        /// # Safety
        /// As FMI 3.0 says: NULL or NUL-terminated strings, `log` NULL or the host's callback
        /// to be called with `env`.
        #[allow(non_snake_case, reason = "the C name of the FMI 3.0 standard")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: $crate::fmi3::types::Fmi3String,
            token: $crate::fmi3::types::Fmi3String,
            resource_path: $crate::fmi3::types::Fmi3String,
            visible: $crate::fmi3::types::Fmi3Boolean,
            logging_on: $crate::fmi3::types::Fmi3Boolean,
            env: *mut ::std::ffi::c_void,
            log: $crate::fmi3::types::LogMessageCallback,
        ) -> $crate::fmi3::types::Fmi3Instance {
            // SAFETY: the host's arguments, passed on unchanged: the contract of `instantiate`
            // is this function's.
            unsafe {
                $crate::fmi3::me::instantiate(
                    models(),
                    instance_name,
                    token,
                    resource_path,
                    visible,
                    logging_on,
                    env,
                    log,
                )
            }
        }
    };
}

export_models!(plant::fmu::info, controller::fmu::info, guidance::fmu::info);
