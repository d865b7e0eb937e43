//! The FMI 3.0 C API in-process, as a host calls it: the state table (every illegal call is
//! `fmi3Error`), NaN refused with nothing lost, reset equal to a fresh instance, FMU states
//! round-tripping bit for bit, arrays, a hostile host of random call sequences (NaN, NULL,
//! garbage states, random value references; `HOSTILE_SEQUENCES` per FMU, default 10,000),
//! threads, and an FMI 2.0 instance refused by the FMI 3.0 functions.
mod common;
use odin_fmu::fmi3::exports::*;
use odin_fmu::fmi3::states::{ALL_STATES, Call, State};
use odin_fmu::fmu::variables::find;
use odin_fmu::rng::Rng;
use odin_fmu::{fmi3InstantiateCoSimulation, model};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

const OK: c_int = 0;
const ERROR: c_int = 3;

type Log = Mutex<Vec<(c_int, String)>>;

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: c_int,
    _cat: *const c_char,
    msg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let msg = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, msg));
}

struct Fmu {
    c: *mut c_void,
    log: Box<Log>,
    id: &'static str,
}

unsafe impl Send for Fmu {}

impl Fmu {
    fn new(id: &'static str) -> Self {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let token = CString::new(model(id).unwrap().guid).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"test".as_ptr(),
                token.as_ptr(),
                null(),
                0,
                // loggingOn: the tests read what the FMU logs (with it off, nothing is).
                1,
                0,
                0,
                null(),
                0,
                env,
                Some(log_message),
                null(),
            )
        };
        assert!(!c.is_null());
        Self { c, log, id }
    }
    fn vr(&self, name: &str) -> u32 {
        find(&model(self.id).unwrap().variables, name).unwrap().vr
    }
    fn init(&self) {
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0) },
            OK
        );
        assert_eq!(unsafe { fmi3ExitInitializationMode(self.c) }, OK);
    }
    fn get(&self, vrs: &[u32], n: usize) -> (c_int, Vec<f64>) {
        let mut out = vec![0.0; n];
        let s = unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        (s, out)
    }
    fn set(&self, vrs: &[u32], x: &[f64]) -> c_int {
        unsafe { fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()) }
    }
    fn step(&self, t: f64) -> c_int {
        let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
        unsafe { fmi3DoStep(self.c, t, 0.01, 1, &mut a, &mut b, &mut e, &mut last) }
    }
    fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        let mut n = 0;
        assert_eq!(
            unsafe { fmi3SerializedFMUStateSize(self.c, state, &mut n) },
            OK
        );
        let mut bytes = vec![0u8; n];
        assert_eq!(
            unsafe { fmi3SerializeFMUState(self.c, state, bytes.as_mut_ptr(), n) },
            OK
        );
        bytes
    }
    fn snapshot(&self) -> Vec<u8> {
        let mut s = null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(self.c, &mut s) }, OK);
        let bytes = self.serialize(s);
        assert_eq!(unsafe { fmi3FreeFMUState(self.c, &mut s) }, OK);
        bytes
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// A fresh instance driven into `state`; `None` where no call sequence reaches it.
fn in_state(state: State) -> Option<Fmu> {
    let f = Fmu::new("OdinAuv");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(
                unsafe { fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 0, 0.0) },
                OK
            )
        }
        State::StepMode => f.init(),
        State::Terminated => {
            f.init();
            assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
        }
        State::Error => assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, ERROR),
        // A Co-Simulation instance never enters Model Exchange's modes (tests/me_c_api.rs).
        State::StepDiscarded | State::Fatal | State::EventMode | State::ContinuousTimeMode => {
            return None;
        }
    }
    Some(f)
}

/// One call of the group `call`.
fn call(f: &Fmu, call: Call) -> c_int {
    let vr = [f.vr("m")];
    let mut x = [125.0];
    unsafe {
        match call {
            Call::EnterInitializationMode => fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 0, 0.0),
            Call::ExitInitializationMode => fmi3ExitInitializationMode(f.c),
            Call::DoStep => f.step(0.0),
            Call::Get => fmi3GetFloat64(f.c, vr.as_ptr(), 1, x.as_mut_ptr(), 1),
            Call::Set => f.set(&[f.vr("u[1]")], &[1.0; 8]),
            Call::Terminate => fmi3Terminate(f.c),
            Call::FmuState => {
                let mut s = null_mut();
                let r = fmi3GetFMUState(f.c, &mut s);
                fmi3FreeFMUState(f.c, &mut s).max(r)
            }
            Call::Reset => fmi3Reset(f.c),
            Call::FreeInstance => OK,
            Call::SetDebugLogging => fmi3SetDebugLogging(f.c, 1, 0, null()),
            Call::VariableDependencies => {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies(f.c, vr[0], &mut n)
            }
            Call::Derivatives => {
                fmi3GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), 0, null_mut(), 0)
            }
            Call::GetOutputDerivatives => {
                fmi3GetOutputDerivatives(f.c, null(), 0, null(), null_mut(), 0)
            }
            Call::EventMode => fmi3EnterStepMode(f.c),
            Call::ConfigurationMode => fmi3EnterConfigurationMode(f.c),
            Call::Clocks => fmi3GetShiftDecimal(f.c, null(), 0, null_mut()),
            Call::OtherInterfaces => fmi3ActivateModelPartition(f.c, 0, 0.0),
            _ => unreachable!("the Model Exchange calls are tests/me_c_api.rs's"),
        }
    }
}

const CALLS: [Call; 17] = [
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::DoStep,
    Call::Get,
    Call::Set,
    Call::Terminate,
    Call::FmuState,
    Call::Reset,
    Call::FreeInstance,
    Call::SetDebugLogging,
    Call::VariableDependencies,
    Call::Derivatives,
    Call::GetOutputDerivatives,
    Call::EventMode,
    Call::ConfigurationMode,
    Call::Clocks,
    Call::OtherInterfaces,
];

#[test]
fn every_illegal_call_of_the_state_table_is_an_error() {
    let mut checked = 0;
    for state in ALL_STATES {
        for c in CALLS {
            let Some(f) = in_state(state) else { continue };
            let status = call(&f, c);
            if !c.legal_in(state) {
                assert_eq!(status, ERROR, "{c:?} in {state:?}");
                assert!(
                    f.log
                        .lock()
                        .unwrap()
                        .iter()
                        .any(|(_, m)| m.contains("illegal call sequence"))
                );
                checked += 1;
            } else if matches!(
                c,
                Call::Get | Call::Set | Call::FmuState | Call::Reset | Call::SetDebugLogging
            ) {
                assert!(status <= 1, "{c:?} in {state:?}: {status}");
            }
        }
    }
    assert!(checked > 40, "{checked}");
}

#[test]
fn arrays_move_whole_and_element_references_are_refused() {
    let f = Fmu::new("OdinAuv");
    f.init();
    let u = f.vr("u[1]");
    let x: Vec<f64> = (1..=8).map(f64::from).collect();
    assert_eq!(f.set(&[u], &x), OK);
    assert_eq!(f.get(&[u], 8), (OK, x));
    assert_eq!(f.get(&[u], 7).0, ERROR, "nValues must count the elements");
    let f = Fmu::new("OdinAuv");
    f.init();
    assert_eq!(
        f.get(&[f.vr("u[2]")], 1).0,
        ERROR,
        "an element is no FMI 3.0 variable"
    );
    let f = Fmu::new("OdinAuv");
    f.init();
    let (s, t) = f.get(&[TIME_VR], 1);
    assert_eq!((s, t[0]), (OK, 0.0));
}

#[test]
fn nan_is_refused_and_nothing_is_lost() {
    let f = Fmu::new("OdinAuv");
    f.init();
    let u = f.vr("u[1]");
    let good = [10.0; 8];
    assert_eq!(f.set(&[u], &good), OK);
    let mut s = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, OK);
    let mut bad = good;
    bad[3] = f64::NAN;
    assert_eq!(f.set(&[u], &bad), ERROR);
    assert!(
        f.log
            .lock()
            .unwrap()
            .iter()
            .any(|(_, m)| m.contains("not finite; nothing was set"))
    );
    assert_eq!(f.get(&[u], 8), (OK, good.to_vec()), "nothing was set");
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
    assert_eq!(f.step(0.0), OK);
    unsafe { fmi3FreeFMUState(f.c, &mut s) };
}

fn run(f: &Fmu, steps: std::ops::Range<usize>) -> Vec<u64> {
    let eta: Vec<u32> = (1..=6).map(|i| f.vr(&format!("eta[{i}]"))).collect();
    let u = f.vr("u[1]");
    steps
        .flat_map(|k| {
            assert_eq!(
                f.set(&[u], &[30.0, -30.0, 30.0, -30.0, 5.0, 5.0, -5.0, -5.0]),
                OK
            );
            assert_eq!(f.step(k as f64 * 0.01), OK);
            f.get(&eta, 6).1.into_iter().map(f64::to_bits)
        })
        .collect()
}

#[test]
fn reset_is_bitwise_a_fresh_instance() {
    let fresh = Fmu::new("OdinAuv");
    let before = fresh.snapshot();
    fresh.init();
    let a = run(&fresh, 0..200);
    let f = Fmu::new("OdinAuv");
    f.init();
    run(&f, 0..77);
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(
        f.snapshot(),
        before,
        "the serialized state after reset is a fresh one's"
    );
    f.init();
    assert_eq!(run(&f, 0..200), a);
}

#[test]
fn fmu_states_round_trip_bit_for_bit() {
    let f = Fmu::new("OdinAuv");
    f.init();
    run(&f, 0..50);
    let bytes = f.snapshot();
    let later = run(&f, 50..100);
    let g = Fmu::new("OdinAuv");
    let mut s = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), bytes.len(), &mut s) },
        OK
    );
    assert_eq!(g.serialize(s), bytes, "serialize(deserialize(x)) = x");
    assert_eq!(unsafe { fmi3SetFMUState(g.c, s) }, OK);
    // continue from t = 0.5 s
    let e: Vec<u32> = (1..=6).map(|i| g.vr(&format!("eta[{i}]"))).collect();
    let u = g.vr("u[1]");
    let again: Vec<u64> = (50..100)
        .flat_map(|k| {
            assert_eq!(
                g.set(&[u], &[30.0, -30.0, 30.0, -30.0, 5.0, 5.0, -5.0, -5.0]),
                OK
            );
            assert_eq!(g.step(k as f64 * 0.01), OK);
            g.get(&e, 6).1.into_iter().map(f64::to_bits)
        })
        .collect();
    assert_eq!(again, later);
    let mut garbage = bytes.clone();
    garbage[30] ^= 1;
    let mut t = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, garbage.as_ptr(), garbage.len(), &mut t) },
        ERROR
    );
    unsafe { fmi3FreeFMUState(g.c, &mut s) };
}

#[test]
fn an_fmi2_instance_is_refused_by_the_fmi3_functions() {
    use odin_fmu::fmi2::exports::{fmi2EnterInitializationMode, fmi2FreeInstance};
    let info = model("OdinAuv").unwrap();
    let guid = CString::new(info.guid).unwrap();
    let functions = odin_fmu::fmi2::types::CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    let c2 = unsafe {
        odin_fmu::fmi2Instantiate(c"x".as_ptr(), 1, guid.as_ptr(), null(), &functions, 0, 0)
    };
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c2, 0, 0.0, 0.0, 0, 0.0) },
        ERROR
    );
    assert_eq!(
        unsafe { fmi2EnterInitializationMode(c2) },
        OK,
        "and left as it was"
    );
    let f = Fmu::new("OdinAuv");
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, ERROR);
    unsafe { fmi2FreeInstance(c2) };
}

#[test]
fn eight_threads_equal_eight_sequential_runs() {
    let go = |_: usize| {
        let f = Fmu::new("OdinAuv");
        f.init();
        run(&f, 0..300)
    };
    let seq: Vec<_> = (0..8).map(go).collect();
    let par: Vec<_> = std::thread::scope(|s| {
        let h: Vec<_> = (0..8).map(|i| s.spawn(move || go(i))).collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(par, seq);
}

/// Random FMI 3.0 call sequences with hostile arguments: no crash, every status valid, every
/// error explained in the log.
#[test]
fn hostile_host() {
    let n = common::hostile_sequences();
    let mut rng = Rng::new(3, 3);
    let nasty = common::NASTY;
    for id in ["OdinAuv", "RegionTrackingController"] {
        let n_vars = model(id).unwrap().variables.len() as u64;
        for _ in 0..n {
            let f = Fmu::new(id);
            if rng.uniform() < 0.7 {
                f.init();
            }
            let mut states: Vec<*mut c_void> = Vec::new();
            let mut t = 0.0;
            for _ in 0..(5 + rng.next_u64() % 20) {
                let before = f.log.lock().unwrap().len();
                let x = if rng.uniform() < 0.5 {
                    nasty[(rng.next_u64() % 9) as usize]
                } else {
                    rng.normal()
                };
                let vrs: Vec<u32> = (0..rng.next_u64() % 4)
                    .map(|_| {
                        if rng.uniform() < 0.9 {
                            (rng.next_u64() % n_vars) as u32
                        } else {
                            rng.next_u64() as u32
                        }
                    })
                    .collect();
                let nv = (rng.next_u64() % 10) as usize;
                let mut buf = vec![x; nv];
                let status = unsafe {
                    match rng.next_u64() % 12 {
                        0 => fmi3GetFloat64(f.c, vrs.as_ptr(), vrs.len(), buf.as_mut_ptr(), nv),
                        1 => fmi3SetFloat64(f.c, vrs.as_ptr(), vrs.len(), buf.as_ptr(), nv),
                        2 => {
                            let s = f.step(t);
                            t += 0.01;
                            s
                        }
                        3 => {
                            let (mut a, mut b, mut e) = (0u8, 0u8, 0u8);
                            fmi3DoStep(f.c, x, x, 0, &mut a, &mut b, &mut e, null_mut())
                        }
                        4 => {
                            let mut s = null_mut();
                            let r = fmi3GetFMUState(f.c, &mut s);
                            if r == OK {
                                states.push(s);
                            }
                            r
                        }
                        5 if !states.is_empty() => fmi3SetFMUState(f.c, states[0]),
                        6 => {
                            let junk: Vec<u8> = (0..rng.next_u64() % 64)
                                .map(|_| rng.next_u64() as u8)
                                .collect();
                            let mut s = null_mut();
                            fmi3DeserializeFMUState(f.c, junk.as_ptr(), junk.len(), &mut s)
                        }
                        7 => fmi3Reset(f.c),
                        8 => fmi3Terminate(f.c),
                        9 => fmi3EnterInitializationMode(f.c, 1, x, x, 1, x),
                        10 => fmi3GetFloat64(f.c, null(), vrs.len(), null_mut(), nv),
                        _ => {
                            let mut i = vec![0i32; nv];
                            fmi3GetInt32(f.c, vrs.as_ptr(), vrs.len(), i.as_mut_ptr(), nv)
                        }
                    }
                };
                assert!((0..=4).contains(&status), "status {status}");
                if status >= ERROR {
                    let log = f.log.lock().unwrap();
                    assert!(
                        log.len() > before && !log.last().unwrap().1.is_empty(),
                        "an error says why"
                    );
                }
            }
            for mut s in states {
                unsafe { fmi3FreeFMUState(f.c, &mut s) };
            }
        }
    }
}

/// Each FMI 3.0 instantiate function refuses what its interface cannot serve, with NULL and
/// the reason logged under its own name: Co-Simulation with `eventModeUsed`, or with a NULL
/// `requiredIntermediateVariables` of nonzero length; Model Exchange of the controller.
#[test]
fn instantiate_refusals_name_the_function_and_the_reason() {
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let env = &*log as *const Log as *mut c_void;
    let token = |id| CString::new(model(id).unwrap().guid).unwrap();
    let plant = token("OdinAuv");
    let cs = |event_mode_used, n_required| unsafe {
        fmi3InstantiateCoSimulation(
            c"x".as_ptr(),
            plant.as_ptr(),
            null(),
            0,
            1,
            event_mode_used,
            0,
            null(),
            n_required,
            env,
            Some(log_message),
            null(),
        )
    };
    assert!(cs(1, 0).is_null());
    assert!(cs(0, 3).is_null());
    let ctrl = token("RegionTrackingController");
    let me = unsafe {
        odin_fmu::fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            ctrl.as_ptr(),
            null(),
            0,
            1,
            env,
            Some(log_message),
        )
    };
    assert!(me.is_null());
    let got: Vec<String> = log.lock().unwrap().iter().map(|(_, m)| m.clone()).collect();
    assert_eq!(got.len(), 3, "{got:?}");
    assert!(
        got[0].starts_with("fmi3InstantiateCoSimulation: OdinAuv has no Event Mode")
            && got[0].ends_with("eventModeUsed must be false"),
        "{got:?}"
    );
    assert!(
        got[1].starts_with("fmi3InstantiateCoSimulation: ")
            && got[1].contains("requiredIntermediateVariables"),
        "{got:?}"
    );
    assert_eq!(
        got[2],
        "fmi3InstantiateModelExchange: RegionTrackingController provides Co-Simulation only"
    );
}
