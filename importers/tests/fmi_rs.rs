//! dist/OdinAuv.fmu through the `fmi-rs` crate (CATIA-Systems).
mod common;

use common::Importer;
use fmi_rs::fmi2::types::{fmi2FMUstate, fmi2Status};
use importers::fmi_rs::FmiRsSlave;
use importers::{LogEntry, Setup, Slave, plant_fmu};

fn ok(s: fmi2Status, what: &str) {
    assert_eq!(s, fmi2Status::Ok, "{what}");
}

impl Importer for FmiRsSlave {
    type State = fmi2FMUstate;

    fn load(name: &str, setup: &Setup) -> Self {
        FmiRsSlave::load(&plant_fmu(), name, setup).unwrap_or_else(|e| panic!("fmi-rs: {e}"))
    }

    fn instantiate(name: &str, logging_on: bool) -> Self {
        FmiRsSlave::instantiate(&plant_fmu(), name, logging_on).unwrap_or_else(|e| panic!("{e}"))
    }

    fn terminate(&mut self) -> Result<(), String> {
        FmiRsSlave::terminate(self)
    }

    fn reset(&mut self) -> Result<(), String> {
        FmiRsSlave::reset(self)
    }

    fn initialize(&mut self, setup: &Setup) -> Result<(), String> {
        importers::apply_setup(self, setup)
    }

    fn version_and_types_platform(&self) -> (String, String) {
        (
            self.fmu().getVersion().to_owned(),
            self.fmu().getTypesPlatform().to_owned(),
        )
    }

    fn assert_step_at_t1_refused(&self) {
        let s = self.fmu().doStep(1.0, importers::H, 1);
        assert_eq!(s, fmi2Status::Error, "fmi2DoStep(t = 1) at t = 0");
    }

    /// The messages reach fmi-rs's logger proxy with their categories, all of them declared.
    fn check_log(&self, msgs: &[LogEntry]) {
        let known = self
            .model_description()
            .logCategories
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>();
        let unknown: Vec<_> = msgs
            .iter()
            .filter(|m| !known.contains(&m.category))
            .collect();
        assert!(
            unknown.is_empty(),
            "messages under categories not in <LogCategories> {known:?}: {unknown:?}"
        );
    }

    fn get_state(&mut self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(self.fmu().getFMUstate(&mut state), "fmi2GetFMUstate");
        state
    }

    fn serialize_state(&mut self, state: &fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        ok(
            self.fmu().serializedFMUstateSize(*state, &mut size),
            "fmi2SerializedFMUstateSize",
        );
        let mut bytes = vec![0; size];
        ok(
            self.fmu().serializeFMUstate(*state, &mut bytes),
            "fmi2SerializeFMUstate",
        );
        bytes
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> fmi2FMUstate {
        let mut restored: fmi2FMUstate = std::ptr::null_mut();
        ok(
            self.fmu().deSerializeFMUstate(bytes, &mut restored),
            "fmi2DeSerializeFMUstate",
        );
        restored
    }

    fn set_state(&mut self, state: &fmi2FMUstate, what: &str) {
        ok(self.fmu().setFMUstate(*state), what);
    }

    fn free_states(&mut self, mut saved: fmi2FMUstate, mut restored: fmi2FMUstate) {
        ok(self.fmu().freeFMUstate(&mut saved), "fmi2FreeFMUstate");
        ok(
            self.fmu().freeFMUstate(&mut restored),
            "fmi2FreeFMUstate (deserialized)",
        );
        assert!(
            saved.is_null() && restored.is_null(),
            "fmi2FreeFMUstate must set the pointer to NULL"
        );
    }
}

/// fmi-rs's own model-description checks (variables, causality/variability/initial, structured
/// names, model structure, units) find nothing, and every contract variable is there.
#[test]
fn model_description_passes_fmi_rs_validation() {
    let s = <FmiRsSlave as Importer>::instantiate("md", false);
    let problems = s.validation_problems();
    assert!(
        problems.is_empty(),
        "fmi-rs validation of OdinAuv's modelDescription.xml:\n{}",
        problems
            .iter()
            .map(|p| format!("  {} (at {:?})\n", p.message, p.range))
            .collect::<String>()
    );
    let md = s.model_description();
    assert_eq!(md.modelName, "OdinAuv");
    let cs = md.coSimulation.as_ref().expect("<CoSimulation>");
    assert_eq!(cs.modelIdentifier, "OdinAuv");
    assert!(
        cs.canGetAndSetFMUstate
            && cs.canSerializeFMUstate
            && cs.canHandleVariableCommunicationStepSize
    );
    s.value_references(&common::contract_variables())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn version_and_types_platform() {
    common::version_and_types_platform::<FmiRsSlave>();
}

#[test]
fn open_loop_equals_in_process_simulation() {
    common::open_loop_equals_in_process_simulation::<FmiRsSlave>();
}

#[test]
fn debug_logging_reaches_the_importer() {
    common::debug_logging_reaches_the_importer::<FmiRsSlave>();
}

#[test]
fn wrong_communication_point_is_refused_and_logged() {
    common::wrong_communication_point_is_refused_and_logged::<FmiRsSlave>();
}

#[test]
fn fmu_state_round_trips_bitwise() {
    common::fmu_state_round_trips_bitwise::<FmiRsSlave>();
}

#[test]
fn reset_reproduces_the_first_run() {
    common::reset_reproduces_the_first_run::<FmiRsSlave>();
}
