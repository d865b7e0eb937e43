//! The C API of the OdinAuv FMU in-process: calling sequence, argument checks, state
//! snapshots, reset and threads.
mod common;
use common::*;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::states::{ALL_STATES, Call, State};
use odin_fmu::fmi2Instantiate;
use std::ffi::c_int;

/// Runs `steps` communication steps of 0.01 s from `k0` with thrust `u` and returns the outputs.
fn run(h: &Host, k0: usize, steps: usize) -> Vec<Vec<f64>> {
    let u = h.vrs("u", 8);
    let thrust = [60.0, -65.0, 40.0, -30.0, 20.0, -20.0, 25.0, -25.0];
    (k0..k0 + steps)
        .map(|k| {
            assert_eq!(h.set_real(&u, &thrust), OK);
            assert_eq!(h.step(k as f64 * 0.01, 0.01), OK, "{}", h.last_message());
            h.all_reals()
        })
        .collect()
}

fn ready() -> Host {
    let h = Host::new("OdinAuv");
    assert_eq!(h.init(|_| {}), OK);
    h
}

/// Drives a fresh instance into `state` where the normal calling sequence reaches it.
fn in_state(state: State) -> Option<Host> {
    let h = Host::new("OdinAuv");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            h.enter();
        }
        State::StepComplete => {
            h.init(|_| {});
        }
        State::Terminated => {
            h.init(|_| {});
            unsafe { fmi2Terminate(h.c) };
        }
        State::Error => {
            h.init(|_| {});
            assert_eq!(h.step(5.0, 0.01), ERROR);
        }
        // Model Exchange's modes: a Co-Simulation instance never enters them (tests/me_c_api.rs).
        State::StepFailed
        | State::StepCanceled
        | State::Fatal
        | State::EventMode
        | State::ContinuousTimeMode => return None,
    }
    Some(h)
}

/// Makes one call of each kind with harmless arguments.
fn call(h: &Host, which: Call) -> c_int {
    let vr = [h.vr("u[1]")];
    let mut x = [0.0f64];
    let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        match which {
            Call::SetDebugLogging => fmi2SetDebugLogging(h.c, 1, 0, std::ptr::null()),
            Call::FreeInstance => OK, // exercised by Drop in every test
            Call::SetupExperiment => fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0),
            Call::EnterInitializationMode => fmi2EnterInitializationMode(h.c),
            Call::ExitInitializationMode => fmi2ExitInitializationMode(h.c),
            Call::Terminate => fmi2Terminate(h.c),
            Call::Reset => fmi2Reset(h.c),
            Call::Get => fmi2GetReal(h.c, vr.as_ptr(), 1, x.as_mut_ptr()),
            Call::Set => fmi2SetReal(h.c, vr.as_ptr(), 1, x.as_ptr()),
            Call::FmuState => {
                let s = fmi2GetFMUstate(h.c, &mut state);
                if s == OK {
                    fmi2SerializedFMUstateSize(h.c, state, &mut size);
                    fmi2FreeFMUstate(h.c, &mut state);
                }
                s
            }
            Call::GetDirectionalDerivative => fmi2GetDirectionalDerivative(
                h.c,
                vr.as_ptr(),
                1,
                vr.as_ptr(),
                1,
                x.as_ptr(),
                x.as_mut_ptr(),
            ),
            Call::SetRealInputDerivatives => {
                fmi2SetRealInputDerivatives(h.c, vr.as_ptr(), 1, &1, x.as_ptr())
            }
            Call::GetRealOutputDerivatives => {
                fmi2GetRealOutputDerivatives(h.c, vr.as_ptr(), 1, &1, x.as_mut_ptr())
            }
            Call::DoStep => fmi2DoStep(h.c, h_time(h), 0.01, 1),
            Call::CancelStep => fmi2CancelStep(h.c),
            Call::GetStatus => fmi2GetRealStatus(h.c, 2, x.as_mut_ptr()),
            Call::SetReal => fmi2SetReal(h.c, vr.as_ptr(), 1, x.as_ptr()),
            _ => unreachable!("the Model Exchange calls are tests/me_c_api.rs's"),
        }
    }
}

fn h_time(h: &Host) -> f64 {
    let mut t = 0.0;
    unsafe { fmi2GetRealStatus(h.c, 2, &mut t) };
    t
}

const CALLS: [Call; 16] = [
    Call::SetDebugLogging,
    Call::FreeInstance,
    Call::SetupExperiment,
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::Terminate,
    Call::Reset,
    Call::Get,
    Call::Set,
    Call::FmuState,
    Call::GetDirectionalDerivative,
    Call::SetRealInputDerivatives,
    Call::GetRealOutputDerivatives,
    Call::DoStep,
    Call::CancelStep,
    Call::GetStatus,
];

#[test]
fn every_illegal_call_returns_error_and_says_why() {
    let mut checked = 0;
    for state in ALL_STATES {
        for which in CALLS {
            if which.legal_in(state) || which == Call::FreeInstance {
                continue;
            }
            let Some(h) = in_state(state) else { continue };
            assert_eq!(call(&h, which), ERROR, "{which:?} in {state:?}");
            assert!(
                h.logged(&format!("illegal call sequence in state {}", state.name())),
                "{which:?} in {state:?}: {}",
                h.last_message()
            );
            checked += 1;
        }
    }
    assert!(checked >= 36, "only {checked} illegal calls checked");
}

#[test]
fn wrong_guid_or_type_gives_null_and_a_message() {
    let log: Log = std::sync::Mutex::new(Vec::new());
    let f = callbacks(&log);
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            1,
            c"{not-a-guid}".as_ptr(),
            std::ptr::null(),
            &f,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(
        log.lock()
            .unwrap()
            .iter()
            .any(|m| m.2.contains("unknown GUID {not-a-guid}"))
    );
    // The controller is Co-Simulation only (the plant and the guidance also Model Exchange).
    let ctrl = odin_fmu::model("RegionTrackingController").unwrap().guid;
    let ctrl = std::ffi::CString::new(ctrl).unwrap();
    let c = unsafe { fmi2Instantiate(c"x".as_ptr(), 0, ctrl.as_ptr(), std::ptr::null(), &f, 0, 0) };
    assert!(c.is_null());
    let guid = std::ffi::CString::new(odin_fmu::model("OdinAuv").unwrap().guid).unwrap();
    assert!(
        log.lock()
            .unwrap()
            .iter()
            .any(|m| m.2.contains("Co-Simulation only"))
    );
    let c = unsafe {
        fmi2Instantiate(
            std::ptr::null(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &f,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}

#[test]
fn non_finite_input_is_rejected_and_nothing_is_lost() {
    let h = ready();
    run(&h, 0, 10);
    let mut snap: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut snap) }, OK);
    let before = h.all_reals();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let u = h.vrs("u", 8);
        let mut vals = [1.0; 8];
        vals[3] = bad;
        assert_eq!(h.set_real(&u, &vals), ERROR);
        assert!(
            h.last_message().contains("u[4]") && h.last_message().contains("not finite"),
            "{}",
            h.last_message()
        );
        // The outputs computed before are still there, untouched (u[1..3] were not written).
        assert_eq!(h.all_reals(), before);
        assert_eq!(h.step(0.1, 0.01), ERROR, "no stepping after an error");
        assert_eq!(
            unsafe { fmi2SetFMUstate(h.c, snap) },
            OK,
            "recover from the saved state"
        );
    }
    assert_eq!(run(&h, 10, 1).len(), 1);
    unsafe { fmi2FreeFMUstate(h.c, &mut snap) };
    assert!(snap.is_null());
}

#[test]
fn do_step_checks_its_arguments() {
    for (t, dt, needle) in [
        (0.5, 0.01, "but the FMU is at t = 0"),
        (0.0, 0.0, "must be > 0"),
        (0.0, -0.01, "must be > 0"),
        (f64::NAN, 0.01, "not finite"),
        (0.0, f64::INFINITY, "not finite"),
    ] {
        let h = ready();
        assert_eq!(h.step(t, dt), ERROR);
        assert!(h.logged(needle), "{t} {dt}: {}", h.last_message());
    }
    let h = Host::new("OdinAuv");
    assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 1, 1.0) }, OK);
    h.enter();
    h.exit();
    assert_eq!(h.step(0.0, 0.5), OK);
    assert_eq!(h.step(0.5, 0.6), ERROR);
    assert!(h.logged("past stopTime"));
}

#[test]
fn invalid_parameters_fail_at_exit_initialization_naming_them() {
    for (name, value, needle) in [
        ("m", -1.0, "m = -1"),
        ("noise_eta_variance", -0.5, "noise_eta_variance = -0.5"),
        ("solver_step", 0.0, "solver_step = 0"),
        ("noise_nu_cutoff", 0.0, "noise_nu_cutoff = 0"),
    ] {
        let h = Host::new("OdinAuv");
        let status = h.init(|h| assert_eq!(h.set(name, value), OK));
        assert_eq!(status, ERROR, "{name}");
        assert!(h.logged(needle), "{name}: {}", h.last_message());
    }
    let h = Host::new("OdinAuv");
    h.setup();
    h.enter();
    assert_eq!(
        h.set("m", f64::NAN),
        ERROR,
        "a NaN parameter is refused when set"
    );
    assert!(h.logged("m = NaN is not finite"), "{}", h.last_message());
}

#[test]
fn parameters_are_fixed_after_initialization() {
    let h = ready();
    assert_eq!(h.set("m", 100.0), ERROR);
    assert!(
        h.last_message()
            .contains("cannot be set in state stepComplete")
    );
    let h = ready();
    assert_eq!(h.set("eta[1]", 1.0), ERROR, "outputs are never set");
}

#[test]
fn reset_equals_a_fresh_instance_bitwise() {
    let fresh = ready();
    let a = run(&fresh, 0, 200);
    let h = ready();
    run(&h, 0, 77);
    assert_eq!(unsafe { fmi2Reset(h.c) }, OK);
    assert_eq!(h.init(|_| {}), OK);
    assert_eq!(run(&h, 0, 200), a);
}

#[test]
fn fmu_state_get_set_and_serialize_give_identical_continuations() {
    let h = ready();
    run(&h, 0, 50);
    let mut snap: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut snap) }, OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, snap, &mut size) },
        OK
    );
    let mut bytes = vec![0 as std::ffi::c_char; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, snap, bytes.as_mut_ptr(), size) },
        OK
    );
    let first = run(&h, 50, 150);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, snap) }, OK);
    assert_eq!(run(&h, 50, 150), first, "get/set");
    // A second instance, restored from the bytes.
    let other = Host::new("OdinAuv");
    let mut restored: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored) },
        OK,
        "{}",
        other.last_message()
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    assert_eq!(run(&other, 50, 150), first, "serialize/deserialize");
    unsafe {
        fmi2FreeFMUstate(h.c, &mut snap);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

#[test]
fn garbage_states_are_rejected() {
    let h = ready();
    let mut st: *mut std::ffi::c_void = std::ptr::null_mut();
    let junk: Vec<std::ffi::c_char> = (0..300)
        .map(|i| (i * 7 % 256) as u8 as std::ffi::c_char)
        .collect();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(h.c, junk.as_ptr(), junk.len(), &mut st) },
        ERROR
    );
    assert!(h.logged("not a serialized state"));
    let h = ready();
    let mut fake = 12345usize as *mut std::ffi::c_void;
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, fake) }, ERROR);
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut fake) }, ERROR);
}

#[test]
fn two_seeds_in_two_threads_equal_two_sequential_runs() {
    let job = |seed: i32| {
        let h = Host::new("OdinAuv");
        assert_eq!(
            h.init(|h| assert_eq!(h.set_integer("noise_seed", seed), OK)),
            OK
        );
        run(&h, 0, 300)
    };
    let sequential = (job(1), job(2));
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| job(1));
        let b = s.spawn(|| job(2));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!((a, b), sequential);
    assert_ne!(sequential.0, sequential.1, "the seed matters");
}

#[test]
fn debug_logging_categories() {
    let h = Host::new("OdinAuv");
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, cats.as_ptr()) }, OK);
    h.setup();
    assert!(h.logged("fmi2SetupExperiment"));
    let bad = [c"logNonsense".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, bad.as_ptr()) },
        ERROR
    );
    assert!(h.logged("unknown log category"));
}

#[test]
fn null_arrays_are_errors_not_crashes() {
    let h = ready();
    assert_eq!(
        unsafe { fmi2GetReal(h.c, std::ptr::null(), 3, std::ptr::null_mut()) },
        ERROR
    );
    let h = ready();
    assert_eq!(
        unsafe { fmi2SetReal(h.c, std::ptr::null(), 0, std::ptr::null()) },
        OK
    );
    assert_eq!(
        unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 0.01, 1) },
        ERROR
    );
    let vr = [100_000u32];
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(h.c, vr.as_ptr(), 1, &mut x) }, ERROR);
    assert!(h.logged("unknown value reference 100000"));
    // The status getters: a NULL `value` is the host's error, said so, not a silent Discard.
    for real in [true, false] {
        let h = ready();
        let status = unsafe {
            if real {
                fmi2GetRealStatus(h.c, 2, std::ptr::null_mut())
            } else {
                fmi2GetBooleanStatus(h.c, 3, std::ptr::null_mut())
            }
        };
        assert_eq!(status, ERROR);
        assert!(h.logged("value is NULL"), "{}", h.last_message());
    }
}

/// No setting makes a call hang or abort the host: a communication step that would take more
/// than a million RK4 steps (a huge step, a tiny `solver_step`) or ten million samples of the
/// current or the noise is an error naming the setting, with the state kept; so is a start
/// time the processes would have to catch up with from 0. Before, `fmi2DoStep(0, 1e6)` aborted
/// the process on a 32 GB allocation, `solver_step = 1e-300` gave a Fatal "capacity overflow",
/// and `noise_sample_time = 1e-300` hung the next `fmi2GetReal`.
#[test]
fn no_setting_makes_a_call_hang_or_abort() {
    for (name, value, h_step, needle) in [
        (
            "solver_step",
            0.001,
            1e6,
            "more than the 1e6 one call takes",
        ),
        (
            "solver_step",
            1e-300,
            0.01,
            "steps of solver_step = 1e-300 s",
        ),
        (
            "noise_sample_time",
            1e-300,
            0.01,
            "noise_sample_time = 1e-300 s",
        ),
        (
            "current_sample_time",
            1e-300,
            0.01,
            "current_sample_time = 1e-300 s",
        ),
    ] {
        let h = Host::new("OdinAuv");
        assert_eq!(h.init(|h| assert_eq!(h.set(name, value), OK)), OK, "{name}");
        let before = h.all_reals();
        assert_eq!(h.step(0.0, h_step), ERROR, "{name} = {value}, h = {h_step}");
        assert!(h.logged(needle), "{name}: {}", h.last_message());
        assert_eq!(h.all_reals(), before, "{name}: nothing is lost");
    }
    let h = Host::new("OdinAuv");
    assert_eq!(
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 1e17, 0, 0.0) },
        OK
    );
    assert_eq!(h.enter(), OK);
    assert_eq!(h.exit(), ERROR, "a start time of 1e17 s");
    assert!(h.logged("a start time of 1e17 s"), "{}", h.last_message());
}
