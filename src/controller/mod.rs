//! The region-tracking controller of the paper (doi 10.3390/jmse11112119, Section 3.2) and the
//! comparison methods. Depends on [`crate::marine`] only, never on the plant.
//!
//! Pure math, no FMI (but [`fmu`], the FMU's variable table and hooks): [`ppf`] (Eq. 3),
//! [`transform`] (Eqs. 5, 8, 11), [`zeta`] (Eq. 14), [`command_filter`] (Eqs. 12, 20),
//! [`observer`] (`docs/controller.md`: the observer), [`mod@reference`] (`eta_d`), [`params`]
//! (the gains of Section 4.2), [`compensators`] (Eqs. 15, 22), [`thrust`] (the controller's
//! thrust model), [`state`], [`snapshot`] (the serialised controller). [`law`] is the stepping
//! engine ([`Controller`]: seeding, inner steps, rates applied); it runs one `Law` per
//! [`Method`], each in its own file: [`proposed`] (Eqs. 9-22; methods 1 and 4) and the
//! reconstructed comparison methods [`r28`] and [`r31`] on the same nominal model, observer and
//! allocation. The laws see the engine only through the leaf [`law_api`] (`Held`, `Context`,
//! `Eval`, `Law`): the imports inside this module form a tree, which a test below checks.
//! The in-process closed loop against the plant is [`crate::harness`], outside the controller.
pub mod command_filter;
pub mod compensators;
pub mod fmu;
mod inputs;
pub mod law;
pub mod law_api;
pub mod method;
pub mod observer;
pub mod params;
pub mod ppf;
pub mod proposed;
pub mod r28;
pub mod r31;
pub mod reference;
pub mod snapshot;
pub mod state;
pub mod thrust;
pub mod transform;
pub mod zeta;

pub use law::Controller;
pub use method::Method;
pub use params::ControllerParams;
pub use state::{ControllerState, Outputs};

#[cfg(test)]
#[path = "tree_tests.rs"]
mod tree_tests;
