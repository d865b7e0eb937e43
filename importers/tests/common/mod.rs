//! The plant-FMU checks that `fmi_crate.rs` and `fmi_rs.rs` both run, written once against
//! [`Importer`]: the [`Slave`] trait plus the few importer-specific calls (loading, reset,
//! FMU state, raw `fmi2DoStep`, version) that each test file supplies.
use importers::{
    H, LogEntry, STEPS, Setup, Slave, bitwise_eq6, checked, format_log, indexed, reference,
};
use odin_fmu::plant::PlantParams;

/// One importer's adapter, as the shared checks drive it.
pub trait Importer: Slave + Sized {
    /// An FMU state as the importer hands it out (`fmi2GetFMUstate` / `fmi2DeSerializeFMUstate`).
    type State;

    /// `dist/OdinAuv.fmu`, instantiated and initialized with `setup`; panics on failure.
    fn load(name: &str, setup: &Setup) -> Self;
    /// `dist/OdinAuv.fmu`, instantiated only; panics on failure.
    fn instantiate(name: &str, logging_on: bool) -> Self;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), String>;
    /// `fmi2Reset`.
    fn reset(&mut self) -> Result<(), String>;
    /// Start values, setup experiment, enter and exit initialization (after a reset).
    fn initialize(&mut self, setup: &Setup) -> Result<(), String>;
    /// `(fmi2GetVersion, fmi2GetTypesPlatform)`.
    fn version_and_types_platform(&self) -> (String, String);
    /// Asserts that a raw `fmi2DoStep(t = 1, h)` at `t = 0` is refused (with the importer's own
    /// notion of failure).
    fn assert_step_at_t1_refused(&self);
    /// Appended to the "no message arrived" failure (e.g. the instance name).
    fn log_context(&self) -> String {
        String::new()
    }
    /// Importer-specific checks of the messages of a logged run.
    fn check_log(&self, _msgs: &[LogEntry]) {}
    /// `fmi2GetFMUstate`; panics on failure.
    fn get_state(&mut self) -> Self::State;
    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`; panics on failure.
    fn serialize_state(&mut self, state: &Self::State) -> Vec<u8>;
    /// `fmi2DeSerializeFMUstate`; panics on failure.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Self::State;
    /// `fmi2SetFMUstate`; panics with `what` on failure.
    fn set_state(&mut self, state: &Self::State, what: &str);
    /// `fmi2FreeFMUstate` of both states, where the importer leaves that to the caller.
    fn free_states(&mut self, _saved: Self::State, _restored: Self::State) {}
}

/// The variables of the `docs/interface.md` contract.
pub fn contract_variables() -> Vec<String> {
    [
        indexed("u", 8),
        indexed("eta", 6),
        indexed("nu", 6),
        indexed("eta_meas", 6),
        indexed("nu_meas", 6),
        indexed("u_s", 8),
        [
            "noise_seed",
            "noise_enabled",
            "current_enabled",
            "fault_enabled",
        ]
        .map(String::from)
        .to_vec(),
    ]
    .concat()
}

pub fn assert_no_complaints(s: &dyn Slave) {
    let c: Vec<_> = s
        .messages()
        .into_iter()
        .filter(|m| m.is_complaint())
        .collect();
    assert!(
        c.is_empty(),
        "{}: the FMU complained:\n{}",
        s.importer(),
        format_log(&c)
    );
}

/// fmi2GetVersion is "2.0" and fmi2GetTypesPlatform "default".
pub fn version_and_types_platform<S: Importer>() {
    let s = S::instantiate("version", false);
    let (version, types_platform) = s.version_and_types_platform();
    assert_eq!(version, "2.0");
    assert_eq!(types_platform, "default");
}

/// 100 s of constant thrust through the importer equals the in-process simulation bit for bit.
pub fn open_loop_equals_in_process_simulation<S: Importer>() {
    let mut plant = S::load("open-loop", &Setup::default());
    let eta = checked(&mut plant, "open loop", |p| {
        importers::open_loop(p, &reference::OPEN_LOOP_U, H, STEPS)
    });
    println!("eta(100 s) = {eta:?}");
    assert!(eta.iter().all(|v| v.is_finite()), "eta(100) = {eta:?}");
    let want = reference::open_loop(&PlantParams::default(), &reference::OPEN_LOOP_U, H, STEPS);
    if let Err(d) = bitwise_eq6(&eta, &want) {
        panic!(
            "FMU via {} vs in-process Plant: {d}\nFMU:        {eta:?}\nin-process: {want:?}\n(if src/ changed since dist/ was built, rebuild: `cargo run -p fmu-build --release`)",
            plant.importer()
        );
    }
    assert_no_complaints(&plant);
    checked(&mut plant, "fmi2Terminate", |p| p.terminate());
}

/// Debug logging on: the FMU's messages reach the importer's logger, there is an fmi2DoStep
/// trace, the importer-specific checks pass, and none is a warning or an error.
pub fn debug_logging_reaches_the_importer<S: Importer>() {
    let mut plant = S::load(
        "logging",
        &Setup {
            logging_on: true,
            ..Setup::default()
        },
    );
    checked(&mut plant, "3 steps", |p| {
        importers::open_loop(p, &reference::OPEN_LOOP_U, H, 3)
    });
    let msgs = plant.messages();
    assert!(
        !msgs.is_empty(),
        "loggingOn = true, but no message arrived{}",
        plant.log_context()
    );
    assert!(
        msgs.iter().any(|m| m.message.contains("fmi2DoStep")),
        "no fmi2DoStep trace:\n{}",
        format_log(&msgs)
    );
    plant.check_log(&msgs);
    assert_no_complaints(&plant);
}

/// A doStep at the wrong communication point is refused with fmi2Error and a logged reason.
pub fn wrong_communication_point_is_refused_and_logged<S: Importer>() {
    let plant = S::load("wrong-time", &Setup::default());
    plant.assert_step_at_t1_refused();
    let c: Vec<_> = plant
        .messages()
        .into_iter()
        .filter(|m| m.is_complaint())
        .collect();
    assert!(!c.is_empty(), "fmi2DoStep failed without a log message");
    println!("FMU log for the refused step:\n{}", format_log(&c));
}

/// fmi2GetFMUstate / SetFMUstate and Serialize / DeSerialize through the importer give
/// bit-identical continuations.
pub fn fmu_state_round_trips_bitwise<S: Importer>() {
    let mut plant = S::load("state", &Setup::default());
    let vr_u = plant.value_references(&indexed("u", 8)).unwrap();
    let vr_eta = plant.value_references(&indexed("eta_meas", 6)).unwrap();
    checked(&mut plant, "set u", |p| {
        p.set_real(&vr_u, &reference::OPEN_LOOP_U)
    });
    let run = |p: &mut S, from: usize, to: usize| {
        for k in from..to {
            checked(p, "doStep", |p| p.do_step(k as f64 * H, H));
        }
        let mut e = [0.0; 6];
        checked(p, "get eta_meas", |p| p.get_real(&vr_eta, &mut e));
        e
    };
    run(&mut plant, 0, 100);
    let state = plant.get_state();
    let bytes = plant.serialize_state(&state);
    let first = run(&mut plant, 100, 300);

    plant.set_state(&state, "fmi2SetFMUstate");
    let again = run(&mut plant, 100, 300);
    bitwise_eq6(&first, &again).unwrap_or_else(|d| panic!("after fmi2SetFMUstate: {d}"));

    let restored = plant.deserialize_state(&bytes);
    plant.set_state(&restored, "fmi2SetFMUstate (deserialized)");
    let third = run(&mut plant, 100, 300);
    bitwise_eq6(&first, &third).unwrap_or_else(|d| panic!("after fmi2DeSerializeFMUstate: {d}"));

    plant.free_states(state, restored);
    assert_no_complaints(&plant);
}

/// fmi2Reset restores the start values (u = 0, the initial state, the RNG seed): a second run
/// after reset and re-initialization equals the first bit for bit.
pub fn reset_reproduces_the_first_run<S: Importer>() {
    let mut plant = S::load("reset", &Setup::default());
    let first = checked(&mut plant, "run 1", |p| {
        importers::open_loop(p, &reference::OPEN_LOOP_U, H, 300)
    });
    checked(&mut plant, "fmi2Reset", |p| p.reset());
    checked(&mut plant, "initialize again", |p| {
        p.initialize(&Setup::default())
    });
    let vr_u = plant.value_references(&indexed("u", 8)).unwrap();
    let mut u = [f64::NAN; 8];
    checked(&mut plant, "get u", |p| p.get_real(&vr_u, &mut u));
    assert_eq!(u, [0.0; 8], "u after fmi2Reset is not its start value");
    let second = checked(&mut plant, "run 2", |p| {
        importers::open_loop(p, &reference::OPEN_LOOP_U, H, 300)
    });
    bitwise_eq6(&first, &second).unwrap_or_else(|d| panic!("after fmi2Reset: {d}"));
    assert_no_complaints(&plant);
}
