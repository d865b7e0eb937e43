//! The serialised form of a [`super::Controller`] (an FMU state): its parameters, its nominal
//! model and its time-varying state; everything else is rebuilt from them on the way back
//! (the conversions are the engine's, [`super::law`]), through the same checks as a new
//! controller. Plain data: depends on the parameters and the state only.
use super::params::ControllerParams;
use super::state::ControllerState;
use crate::marine::odin::OdinParams;
use serde::{Deserialize, Serialize};

/// The serialised form of a controller: parameters and state; the rest is rebuilt.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ControllerSnapshot {
    /// Gains.
    pub params: ControllerParams,
    /// Nominal model parameters.
    pub nominal: OdinParams,
    /// States.
    pub state: ControllerState,
}
