//! dist/OdinAuv.fmu through the `fmi` crate (jondo2010/rust-fmi).
mod common;

use common::Importer;
use fmi::fmi2::instance::{CoSimulation, Common, FmuState};
use fmi::traits::FmiStatus;
use importers::fmi_crate::FmiCrateSlave;
use importers::{Setup, Slave, plant_fmu};

impl Importer for FmiCrateSlave {
    type State = FmuState;

    fn load(name: &str, setup: &Setup) -> Self {
        FmiCrateSlave::load(&plant_fmu(), name, setup).unwrap_or_else(|e| panic!("fmi crate: {e}"))
    }

    fn instantiate(name: &str, logging_on: bool) -> Self {
        FmiCrateSlave::instantiate(&plant_fmu(), name, logging_on).unwrap_or_else(|e| panic!("{e}"))
    }

    fn terminate(&mut self) -> Result<(), String> {
        FmiCrateSlave::terminate(self)
    }

    fn reset(&mut self) -> Result<(), String> {
        FmiCrateSlave::reset(self)
    }

    fn initialize(&mut self, setup: &Setup) -> Result<(), String> {
        importers::apply_setup(self, setup)
    }

    fn version_and_types_platform(&self) -> (String, String) {
        let inst = self.instance();
        (
            Common::get_version(inst).to_owned(),
            Common::get_types_platform(inst).to_owned(),
        )
    }

    fn assert_step_at_t1_refused(&self) {
        let r = self.instance().do_step(1.0, importers::H, true);
        assert!(r.is_err(), "fmi2DoStep(t = 1) at t = 0 returned {r:?}");
    }

    /// The messages reach the crate's C-variadic logger under this instance's name.
    fn log_context(&self) -> String {
        format!(" for instance {}", self.name())
    }

    fn get_state(&mut self) -> FmuState {
        self.instance_mut()
            .get_fmu_state()
            .expect("fmi2GetFMUstate")
    }

    fn serialize_state(&mut self, state: &FmuState) -> Vec<u8> {
        self.instance_mut()
            .serialize_fmu_state(state)
            .expect("fmi2SerializeFMUstate")
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> FmuState {
        self.instance_mut()
            .deserialize_fmu_state(bytes)
            .expect("fmi2DeSerializeFMUstate")
    }

    fn set_state(&mut self, state: &FmuState, what: &str) {
        self.instance_mut().set_fmu_state(state).ok().expect(what);
    }
}

/// The interface of `docs/interface.md` parses with the crate's strict schema (unknown
/// attributes and elements are errors there) and every contract variable is found.
#[test]
fn model_description_is_accepted() {
    let s = <FmiCrateSlave as Importer>::instantiate("md", false);
    let md = s.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "OdinAuv");
    let cs = md.co_simulation.as_ref().expect("<CoSimulation>");
    assert_eq!(cs.model_identifier, "OdinAuv");
    let vrs = s
        .value_references(&common::contract_variables())
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sorted = vrs.clone();
    sorted.sort_unstable();
    sorted.dedup();
    assert_eq!(sorted.len(), vrs.len(), "value references are not unique");
}

#[test]
fn version_and_types_platform() {
    common::version_and_types_platform::<FmiCrateSlave>();
}

#[test]
fn open_loop_equals_in_process_simulation() {
    common::open_loop_equals_in_process_simulation::<FmiCrateSlave>();
}

#[test]
fn debug_logging_reaches_the_importer() {
    common::debug_logging_reaches_the_importer::<FmiCrateSlave>();
}

#[test]
fn wrong_communication_point_is_refused_and_logged() {
    common::wrong_communication_point_is_refused_and_logged::<FmiCrateSlave>();
}

#[test]
fn fmu_state_round_trips_bitwise() {
    common::fmu_state_round_trips_bitwise::<FmiCrateSlave>();
}

#[test]
fn reset_reproduces_the_first_run() {
    common::reset_reproduces_the_first_run::<FmiCrateSlave>();
}
