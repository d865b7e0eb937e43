//! The region-tracking controller of the paper (Section 3.2) and the comparison methods.
//!
//! Pure math, no FMI: [`ppf`] (Eq. 3), [`transform`] (Eqs. 5, 8, 11), [`zeta`] (Eq. 14),
//! [`command_filter`] (Eqs. 12, 20), [`observer`] (controller.md s.5), [`mod@reference`] (`eta_d`),
//! [`params`] (the gains of Section 4.2), [`compensators`] (Eqs. 15, 22), [`state`] and [`law`]
//! (Eqs. 9-22 assembled into a stepped controller; with the reconstructed comparison methods
//! [`r28`] and [`r31`] on the same nominal model, observer and allocation).
//! The in-process closed loop against the plant is [`crate::harness`], outside the controller.
pub mod command_filter;
pub mod compensators;
pub mod fmu;
pub mod law;
pub mod method;
pub mod observer;
pub mod params;
pub mod ppf;
pub mod proposed;
pub mod r28;
pub mod r31;
pub mod reference;
pub mod state;
pub mod thrust;
pub mod transform;
pub mod zeta;

pub use law::Controller;
pub use method::Method;
pub use params::ControllerParams;
pub use state::{ControllerState, Outputs};
