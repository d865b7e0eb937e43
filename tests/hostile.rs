//! A hostile host: random call sequences with random arguments (NaN, infinities, 1e308,
//! negative and zero steps, random value references, NULL pointers, garbage serialized
//! states) against each FMU through the C API. No call may crash, every status must be a
//! valid `fmi2Status`, and every call rejected with an error must say why in the log
//! with a message. `HOSTILE_SEQUENCES` sets the count per FMU (default 10,000); CI also
//! runs this binary under valgrind memcheck (python/tests/native/test_hostile_valgrind.py).
mod common;
use common::*;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::me::*;
use odin_fmu::rng::Rng;
use std::ffi::{c_char, c_int, c_void};

const NASTY: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e308,
    -1e308,
    0.0,
    -0.0,
    1e-300,
    1.0,
    -1.0,
    150.0,
    0.01,
];

struct Fuzz {
    rng: Rng,
    /// Count of (call kind, status), to show what the campaign reached.
    seen: [[usize; 5]; KINDS],
}

impl Fuzz {
    fn pick<T: Clone>(&mut self, xs: &[T]) -> T {
        xs[(self.rng.next_u64() % xs.len() as u64) as usize].clone()
    }
    fn chance(&mut self, p: f64) -> bool {
        self.rng.uniform() < p
    }
    fn real(&mut self) -> f64 {
        if self.chance(0.5) {
            self.pick(&NASTY)
        } else {
            3.0 * self.rng.normal()
        }
    }
    fn vrs(&mut self, n_vars: usize) -> Vec<u32> {
        let n = (self.rng.next_u64() % 5) as usize;
        (0..n)
            .map(|_| {
                if self.chance(0.9) {
                    (self.rng.next_u64() % n_vars as u64) as u32
                } else {
                    self.rng.next_u64() as u32
                }
            })
            .collect()
    }
}

/// The kinds of call: 22 that both interfaces have, then the 10 of Model Exchange.
const KINDS: usize = 32;

/// One random sequence on a fresh instance (for Model Exchange if `me`); returns the number
/// of calls made. A Co-Simulation sequence draws among the first 22 kinds only, as it did
/// before Model Exchange.
fn sequence(fz: &mut Fuzz, model: &str, me: bool) -> usize {
    let h = if me {
        Host::new_me(model)
    } else {
        Host::new(model)
    };
    let nx = h.info.continuous_states();
    let n_vars = h.info.variables.len();
    let mut states: Vec<*mut c_void> = Vec::new();
    let mut saved: Vec<Vec<c_char>> = Vec::new();
    let mut t = 0.0;
    // Most sequences start from a properly initialized instance, so that stepping, state
    // snapshots and outputs are exercised, not only the calling-sequence guard.
    let init = |fz: &mut Fuzz| {
        h.setup();
        h.enter();
        h.exit();
        // Most ME sequences go on to Continuous-Time Mode, where the integration calls live.
        if me && fz.chance(0.8) {
            let mut info = EventInfo::default();
            unsafe {
                fmi2NewDiscreteStates(h.c, &mut info);
                fmi2EnterContinuousTimeMode(h.c);
            }
        }
    };
    if fz.chance(0.7) {
        init(fz);
    }
    let calls = 5 + (fz.rng.next_u64() % 25) as usize;
    for _ in 0..calls {
        let before = h.log.lock().unwrap().len();
        let which = fz.rng.next_u64() % if me { KINDS as u64 } else { 22 };
        let status: c_int = unsafe {
            match which {
                0 => fmi2SetupExperiment(
                    h.c,
                    0,
                    0.0,
                    fz.pick(&[0.0, 0.0, 1.0, -5.0, f64::NAN]),
                    fz.chance(0.3) as c_int,
                    fz.pick(&[100.0, 0.5, -1.0, f64::NAN]),
                ),
                1 => fmi2EnterInitializationMode(h.c),
                2 => fmi2ExitInitializationMode(h.c),
                3..=5 => {
                    let dt = fz.pick(&[
                        0.01,
                        0.01,
                        0.005,
                        0.02,
                        0.0,
                        -0.01,
                        f64::NAN,
                        f64::INFINITY,
                        1e-12,
                        0.3,
                    ]);
                    let mut now = t;
                    fmi2GetRealStatus(h.c, 2, &mut now);
                    let at = if fz.chance(0.9) { now } else { fz.real() };
                    let s = fmi2DoStep(h.c, at, dt, 1);
                    if s <= WARNING {
                        t = at + dt;
                    }
                    s
                }
                6 | 7 => {
                    let vrs = fz.vrs(n_vars);
                    let vals: Vec<f64> = (0..vrs.len()).map(|_| fz.real()).collect();
                    let (pv, pr) = if fz.chance(0.1) {
                        (std::ptr::null(), std::ptr::null())
                    } else {
                        (vrs.as_ptr(), vals.as_ptr())
                    };
                    fmi2SetReal(h.c, pv, vrs.len(), pr)
                }
                8 => {
                    let vrs = fz.vrs(n_vars);
                    let mut out = vec![0.0; vrs.len()];
                    let po = if fz.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), po)
                }
                9 => {
                    let vrs = fz.vrs(n_vars);
                    let vals: Vec<c_int> =
                        (0..vrs.len()).map(|_| fz.rng.next_u64() as c_int).collect();
                    fmi2SetInteger(h.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
                }
                10 => {
                    let vrs = fz.vrs(n_vars);
                    let vals: Vec<c_int> =
                        (0..vrs.len()).map(|_| fz.pick(&[0, 1, 2, -1])).collect();
                    fmi2SetBoolean(h.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
                }
                11 => {
                    let vrs = fz.vrs(n_vars);
                    let mut out = vec![0 as c_int; vrs.len()];
                    if fz.chance(0.5) {
                        fmi2GetBoolean(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                    } else {
                        fmi2GetInteger(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                    }
                }
                12 => {
                    let vrs = fz.vrs(n_vars);
                    let mut out = vec![std::ptr::null(); vrs.len()];
                    fmi2GetString(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                }
                13 => {
                    let mut s: *mut c_void = if !states.is_empty() && fz.chance(0.2) {
                        fz.pick(&states)
                    } else {
                        std::ptr::null_mut()
                    };
                    let r = fmi2GetFMUstate(h.c, &mut s);
                    if r <= WARNING && !states.contains(&s) {
                        states.push(s);
                    }
                    r
                }
                14 => {
                    let s = if fz.chance(0.8) && !states.is_empty() {
                        fz.pick(&states)
                    } else {
                        fz.rng.next_u64() as usize as *mut c_void
                    };
                    fmi2SetFMUstate(h.c, s)
                }
                15 => {
                    if states.is_empty() {
                        fmi2Reset(h.c)
                    } else {
                        let i = (fz.rng.next_u64() % states.len() as u64) as usize;
                        let mut s = states.swap_remove(i);
                        fmi2FreeFMUstate(h.c, &mut s)
                    }
                }
                16 => {
                    let Some(&s) = states.first() else { continue };
                    let mut size = 0usize;
                    let r = fmi2SerializedFMUstateSize(h.c, s, &mut size);
                    if r > WARNING {
                        r
                    } else {
                        let mut buf = vec![0 as c_char; size];
                        let short = if fz.chance(0.2) { size / 2 } else { size };
                        let r = fmi2SerializeFMUstate(h.c, s, buf.as_mut_ptr(), short);
                        if r <= WARNING {
                            saved.push(buf);
                        }
                        r
                    }
                }
                17 => {
                    let mut bytes = if !saved.is_empty() && fz.chance(0.6) {
                        fz.pick(&saved)
                    } else {
                        (0..(fz.rng.next_u64() % 200))
                            .map(|_| fz.rng.next_u64() as c_char)
                            .collect()
                    };
                    if !bytes.is_empty() && fz.chance(0.5) {
                        let i = (fz.rng.next_u64() % bytes.len() as u64) as usize;
                        bytes[i] ^= 1 << (fz.rng.next_u64() % 8);
                    }
                    if fz.chance(0.3) {
                        bytes.truncate(bytes.len() / 2);
                    }
                    let mut s: *mut c_void = std::ptr::null_mut();
                    let r = fmi2DeSerializeFMUstate(h.c, bytes.as_ptr(), bytes.len(), &mut s);
                    if r <= WARNING {
                        states.push(s);
                    }
                    r
                }
                18 => fmi2Terminate(h.c),
                19 => fmi2Reset(h.c),
                20 => {
                    let cats = [c"logAll".as_ptr(), c"nonsense".as_ptr()];
                    fmi2SetDebugLogging(
                        h.c,
                        fz.chance(0.5) as c_int,
                        (fz.rng.next_u64() % 3) as usize,
                        cats.as_ptr(),
                    )
                }
                21 => {
                    let mut x = 0.0;
                    fmi2GetRealStatus(h.c, fz.pick(&[0, 2, 3, 99]), &mut x)
                }
                22 => fmi2EnterEventMode(h.c),
                23 => {
                    let mut info = EventInfo::default();
                    let p = if fz.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut info as *mut EventInfo
                    };
                    fmi2NewDiscreteStates(h.c, p)
                }
                24 => fmi2EnterContinuousTimeMode(h.c),
                25 => {
                    let (mut e, mut stop) = (0, 0);
                    let p = if fz.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut e as *mut c_int
                    };
                    fmi2CompletedIntegratorStep(h.c, 1, p, &mut stop)
                }
                26 => {
                    // Mostly a plausible next time; sometimes a nasty one.
                    let at = if fz.chance(0.8) {
                        t + fz.pick(&[0.0, 0.0005, 0.001, 0.01, 0.3])
                    } else {
                        fz.real()
                    };
                    let s = fmi2SetTime(h.c, at);
                    if s <= WARNING {
                        t = at;
                    }
                    s
                }
                27..=31 => {
                    let n = if fz.chance(0.85) {
                        nx
                    } else {
                        fz.pick(&[0, 1, 11, 13, 1000])
                    };
                    let mut x: Vec<f64> = if which == 27 {
                        (0..n).map(|_| 0.1 * fz.real()).collect()
                    } else {
                        vec![0.0; n]
                    };
                    let p = if fz.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        x.as_mut_ptr()
                    };
                    match which {
                        27 => fmi2SetContinuousStates(h.c, p, n),
                        28 => fmi2GetDerivatives(h.c, p, n),
                        29 => fmi2GetEventIndicators(h.c, p, n.min(1)),
                        30 => fmi2GetContinuousStates(h.c, p, n),
                        _ => fmi2GetNominalsOfContinuousStates(h.c, p, n),
                    }
                }
                _ => unreachable!(),
            }
        };
        assert!(
            (0..=4).contains(&status),
            "status {status} from call {which}"
        );
        fz.seen[which as usize][status as usize] += 1;
        if status >= ERROR {
            let log = h.log.lock().unwrap();
            assert!(
                log.len() > before
                    && log[before..]
                        .iter()
                        .any(|m| m.0 >= ERROR && !m.2.is_empty()),
                "call {which} returned {status} without saying why"
            );
        }
        if status >= ERROR && fz.chance(0.7) {
            unsafe { fmi2Reset(h.c) };
            t = 0.0;
            if fz.chance(0.8) {
                init(fz);
            }
        }
    }
    for mut s in states {
        unsafe { fmi2FreeFMUstate(h.c, &mut s) };
    }
    calls
}

fn campaign(model: &str, stream: u64, me: bool) {
    let n = hostile_sequences();
    let mut fz = Fuzz {
        rng: Rng::new(20261213, stream),
        seen: [[0; 5]; KINDS],
    };
    let calls: usize = (0..n).map(|_| sequence(&mut fz, model, me)).sum();
    eprintln!(
        "{model}: {n} sequences, {calls} calls, no crash; (call kind: [ok, warning, discard, error, fatal])"
    );
    for (k, s) in fz.seen.iter().enumerate() {
        eprintln!("  {k:2}: {s:?}");
    }
    // Stepping: fmi2DoStep in Co-Simulation (three kinds of 22), fmi2GetDerivatives in Model
    // Exchange (one of 32).
    let (steps_ok, least) = if me {
        (fz.seen[28][0] + fz.seen[28][1], n / 4)
    } else {
        (fz.seen[3..6].iter().map(|s| s[0] + s[1]).sum(), n / 2)
    };
    assert!(
        n < 100 || steps_ok > least,
        "the campaign must reach stepping: {steps_ok} successful steps"
    );
    assert!(
        fz.seen.iter().all(|s| s[4] == 0),
        "no call may end in fmi2Fatal (a caught panic)"
    );
}

#[test]
fn hostile_host_plant() {
    campaign("OdinAuv", 1, false);
}

#[test]
fn hostile_host_plant_model_exchange() {
    campaign("OdinAuv", 4, true);
}

#[test]
fn hostile_host_guidance_model_exchange() {
    campaign("OdinGuidance", 5, true);
}

#[test]
fn hostile_host_controller() {
    campaign("RegionTrackingController", 2, false);
}

#[test]
fn hostile_host_guidance() {
    campaign("OdinGuidance", 3, false);
}
