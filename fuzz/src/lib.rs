//! The fuzz harness: what each fuzz target does with its input, written once for the fuzz
//! crate (libFuzzer, nightly) and for the regression tests of the main crate, which include
//! this file as a module (`tests/fuzz_regressions.rs`) and replay the saved inputs of
//! `fuzz/regressions/<target>/` through it on stable Rust.
//!
//! Each target drives one instance of one of the three models through the C API of one
//! standard, chosen by the input, and checks what every host may rely on. A broken check is a
//! panic, which libFuzzer reports as a crash; a call that does not return is a hang, reported
//! through libFuzzer's `-timeout`. The checks:
//! - every status is a valid status, and never Fatal (no input warrants giving up the
//!   instance for good);
//! - every Error comes with a message through the logger (errors are logged in every
//!   category set the harness asks for);
//! - a getter that answers OK or Warning answers no NaN;
//! - a state the FMU accepted and restored serializes again, and the FMU accepts those bytes.
//!
//! The targets (see `docs/fuzzing.md`):
//! - [`state`]: bytes as a serialized FMU state, then a few steps and gets;
//! - [`calls`]: a list of calls with arguments decoded from the input ([`Op`]);
//! - [`params`]: parameter and input values set in Initialization Mode, then
//!   `ExitInitializationMode`, one step and the gets.
#![allow(
    dead_code,
    reason = "shared by the fuzz targets, a regression test and an example, each using a part"
)]

use arbitrary::{Arbitrary, Unstructured};
use odin_fmu::fmi2::types::{CallbackFunctions, Logger};
use odin_fmu::fmi3::exports::TIME_VR;
use odin_fmu::fmu::ModelInfo;
use odin_fmu::fmu::variables::{Causality, Value};
use odin_fmu::{fmi2Instantiate, fmi3InstantiateCoSimulation, models};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use odin_fmu::fmi2::exports as f2;
use odin_fmu::fmi3::exports as f3;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

/// The two standards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The log categories the harness switches on: the warnings and errors, not the per-call
/// tracing (which would make every call format its arguments).
const CATEGORIES: [&CStr; 3] = [c"logStatusWarning", c"logStatusError", c"logStatusFatal"];

/// What the FMU logged since the last [`Fmu::take_log`]: count and last message of each status.
#[derive(Default)]
pub struct Log {
    errors: usize,
    last: String,
}

type Shared = Mutex<Log>;

fn record(env: *mut c_void, status: c_int, msg: *const c_char) {
    // SAFETY: `env` is the `Box<Shared>` of the instance, alive as long as it.
    let log = unsafe { &*(env as *const Shared) };
    let msg = if msg.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes a NUL-terminated string.
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned()
    };
    let mut log = log.lock().unwrap_or_else(|e| e.into_inner());
    if status >= ERROR && !msg.trim().is_empty() {
        log.errors += 1;
    }
    log.last = msg;
}

/// `fmi2CallbackLogger` with its fixed arguments: the FMU always calls it with format "%s" and
/// one string, passed where a sixth non-variadic argument goes on x86-64 and AArch64.
extern "C" fn logger2(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _category: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    record(env, status, msg);
}

unsafe extern "C" fn logger3(
    env: *mut c_void,
    status: c_int,
    _category: *const c_char,
    msg: *const c_char,
) {
    record(env, status, msg);
}

/// One instance of one model, through one standard's C API.
pub struct Fmu {
    pub std: Standard,
    pub info: &'static ModelInfo,
    c: *mut c_void,
    log: Box<Shared>,
    _functions: Box<CallbackFunctions>,
    /// Whether the host asked for the error messages (the check of each Error needs them).
    logging: bool,
    /// FMU states made and not yet freed.
    states: Vec<*mut c_void>,
    /// Serialized states, for the deserializations.
    saved: Vec<Vec<u8>>,
}

impl Fmu {
    pub fn new(std: Standard, info: &'static ModelInfo) -> Self {
        let log: Box<Shared> = Box::default();
        let env = &*log as *const Shared as *mut c_void;
        type Fixed = extern "C" fn(
            *mut c_void,
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const c_char,
        );
        // SAFETY: see `logger2`.
        let l2: Logger = unsafe { std::mem::transmute::<Fixed, Logger>(logger2) };
        let functions = Box::new(CallbackFunctions {
            logger: Some(l2),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: env,
        });
        let guid = CString::new(info.guid).expect("GUID without NUL");
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            match std {
                Standard::Fmi2 => fmi2Instantiate(
                    c"fuzz".as_ptr(),
                    1,
                    guid.as_ptr(),
                    c"file:///".as_ptr(),
                    &*functions,
                    0,
                    1,
                ),
                Standard::Fmi3 => fmi3InstantiateCoSimulation(
                    c"fuzz".as_ptr(),
                    guid.as_ptr(),
                    null(),
                    0,
                    1,
                    0,
                    0,
                    null(),
                    0,
                    env,
                    Some(logger3),
                    null(),
                ),
            }
        };
        assert!(!c.is_null(), "instantiation of {} failed", info.identifier);
        let mut fmu = Self {
            std,
            info,
            c,
            log,
            _functions: functions,
            logging: true,
            states: Vec::new(),
            saved: Vec::new(),
        };
        let s = fmu.set_debug_logging(true);
        assert_eq!(s, OK, "SetDebugLogging: {}", fmu.last());
        fmu
    }

    fn last(&self) -> String {
        self.log
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .last
            .clone()
    }

    /// The checks of every call's status ([module docs](self)).
    fn check(&self, call: &str, status: c_int) -> c_int {
        let mut log = self.log.lock().unwrap_or_else(|e| e.into_inner());
        assert!(
            (OK..=FATAL).contains(&status),
            "{call}: status {status} is not a status"
        );
        assert_ne!(status, FATAL, "{call}: Fatal ({})", log.last);
        if status == ERROR && self.logging {
            assert!(log.errors > 0, "{call}: Error without a message");
        }
        log.errors = 0;
        status
    }

    pub fn set_debug_logging(&mut self, on: bool) -> c_int {
        let cats: Vec<*const c_char> = CATEGORIES.iter().map(|c| c.as_ptr()).collect();
        let (n, p) = if on {
            (cats.len(), cats.as_ptr())
        } else {
            (0, null())
        };
        // SAFETY: live instance, `n` valid strings.
        let s = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2SetDebugLogging(self.c, on as c_int, n, p),
                Standard::Fmi3 => f3::fmi3SetDebugLogging(self.c, on as u8, n, p),
            }
        };
        if s == OK {
            self.logging = on;
        }
        self.check("SetDebugLogging", s)
    }

    /// FMI 2.0 `fmi2SetupExperiment`; FMI 3.0 has no such call (the start and stop time go
    /// to `fmi3EnterInitializationMode`): OK.
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> c_int {
        if self.std == Standard::Fmi3 {
            return OK;
        }
        let (d, s) = (stop.is_some() as c_int, stop.unwrap_or(0.0));
        // SAFETY: live instance.
        let st = unsafe { f2::fmi2SetupExperiment(self.c, 0, 0.0, start, d, s) };
        self.check("SetupExperiment", st)
    }

    pub fn enter(&mut self, start: f64, stop: Option<f64>) -> c_int {
        let (d, s) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY: live instance.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2EnterInitializationMode(self.c),
                Standard::Fmi3 => {
                    f3::fmi3EnterInitializationMode(self.c, 0, 0.0, start, d as u8, s)
                }
            }
        };
        self.check("EnterInitializationMode", st)
    }

    /// A call that takes the instance alone, `f2` in FMI 2.0 and `f3` in FMI 3.0.
    fn call0(
        &mut self,
        name: &str,
        f2: unsafe extern "C" fn(*mut c_void) -> c_int,
        f3: unsafe extern "C" fn(*mut c_void) -> c_int,
    ) -> c_int {
        // SAFETY: live instance.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2(self.c),
                Standard::Fmi3 => f3(self.c),
            }
        };
        self.check(name, st)
    }

    pub fn exit(&mut self) -> c_int {
        self.call0(
            "ExitInitializationMode",
            f2::fmi2ExitInitializationMode,
            f3::fmi3ExitInitializationMode,
        )
    }

    pub fn terminate(&mut self) -> c_int {
        self.call0("Terminate", f2::fmi2Terminate, f3::fmi3Terminate)
    }

    pub fn reset(&mut self) -> c_int {
        self.call0("Reset", f2::fmi2Reset, f3::fmi3Reset)
    }

    /// The instance's time as the FMU reports it (FMI 2.0: `fmi2LastSuccessfulTime`; FMI 3.0:
    /// the `time` variable); `None` where the FMU does not answer.
    pub fn time(&mut self) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: live instance, one value.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2GetRealStatus(self.c, 2, &mut t),
                Standard::Fmi3 => f3::fmi3GetFloat64(self.c, &TIME_VR, 1, &mut t, 1),
            }
        };
        (self.check("time", st) <= WARNING).then_some(t)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> c_int {
        let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: live instance, valid output pointers.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2DoStep(self.c, t, h, 1),
                Standard::Fmi3 => {
                    f3::fmi3DoStep(self.c, t, h, 1, &mut a, &mut b, &mut e, &mut last)
                }
            }
        };
        self.check("DoStep", st)
    }

    /// A step from the instance's own time.
    pub fn step_from_now(&mut self, h: f64) -> c_int {
        match self.time() {
            Some(t) => self.do_step(t, h),
            None => ERROR,
        }
    }

    /// SetReal / SetFloat64 of `vals` (FMI 3.0: `nValues = vals.len()`; FMI 2.0: as many
    /// values as value references, the harness makes them equal).
    pub fn set_reals(&mut self, vrs: &[u32], vals: &[f64]) -> c_int {
        // SAFETY: live instance; the arrays are as long as the counts passed.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => {
                    let n = vrs.len().min(vals.len());
                    f2::fmi2SetReal(self.c, vrs.as_ptr(), n, vals.as_ptr())
                }
                Standard::Fmi3 => {
                    f3::fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
                }
            }
        };
        self.check("SetReal", st)
    }

    /// GetReal / GetFloat64 into `n_values` values (FMI 2.0: `vrs.len()`).
    pub fn get_reals(&mut self, vrs: &[u32], n_values: usize) -> c_int {
        let n = match self.std {
            Standard::Fmi2 => vrs.len(),
            Standard::Fmi3 => n_values,
        };
        let mut out = vec![0.0; n];
        // SAFETY: live instance; `out` holds as many values as passed.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2GetReal(self.c, vrs.as_ptr(), n, out.as_mut_ptr()),
                Standard::Fmi3 => {
                    f3::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
                }
            }
        };
        let st = self.check("GetReal", st);
        if st <= WARNING {
            for (i, x) in out.iter().enumerate() {
                if x.is_nan() {
                    let vr = vrs.get(i).copied().unwrap_or(u32::MAX);
                    let var = self.info.variables.iter().find(|v| v.vr == vr);
                    let name = var.map_or("?", |v| v.name.as_str());
                    panic!("GetReal answered {st} with NaN for {name} (value reference {vr})");
                }
            }
        }
        st
    }

    pub fn set_ints(&mut self, vrs: &[u32], vals: &[i32]) -> c_int {
        // SAFETY: as `set_reals`.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => {
                    let n = vrs.len().min(vals.len());
                    f2::fmi2SetInteger(self.c, vrs.as_ptr(), n, vals.as_ptr())
                }
                Standard::Fmi3 => {
                    f3::fmi3SetInt32(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
                }
            }
        };
        self.check("SetInteger", st)
    }

    pub fn get_ints(&mut self, vrs: &[u32], n_values: usize) -> c_int {
        let n = match self.std {
            Standard::Fmi2 => vrs.len(),
            Standard::Fmi3 => n_values,
        };
        let mut out = vec![0i32; n];
        // SAFETY: as `get_reals`.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2GetInteger(self.c, vrs.as_ptr(), n, out.as_mut_ptr()),
                Standard::Fmi3 => {
                    f3::fmi3GetInt32(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
                }
            }
        };
        self.check("GetInteger", st)
    }

    /// SetBoolean: `raw` as the C value (FMI 2.0 an int, FMI 3.0 a byte; any value is legal
    /// C, nonzero meaning true).
    pub fn set_bools(&mut self, vrs: &[u32], raw: &[i32]) -> c_int {
        let bytes: Vec<u8> = raw.iter().map(|&b| b as u8).collect();
        // SAFETY: as `set_reals`.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => {
                    let n = vrs.len().min(raw.len());
                    f2::fmi2SetBoolean(self.c, vrs.as_ptr(), n, raw.as_ptr())
                }
                Standard::Fmi3 => {
                    f3::fmi3SetBoolean(self.c, vrs.as_ptr(), vrs.len(), bytes.as_ptr(), bytes.len())
                }
            }
        };
        self.check("SetBoolean", st)
    }

    pub fn get_bools(&mut self, vrs: &[u32], n_values: usize) -> c_int {
        let n = match self.std {
            Standard::Fmi2 => vrs.len(),
            Standard::Fmi3 => n_values,
        };
        let mut o2 = vec![0 as c_int; n];
        let mut o3 = vec![0u8; n];
        // SAFETY: as `get_reals`.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2GetBoolean(self.c, vrs.as_ptr(), n, o2.as_mut_ptr()),
                Standard::Fmi3 => {
                    f3::fmi3GetBoolean(self.c, vrs.as_ptr(), vrs.len(), o3.as_mut_ptr(), n)
                }
            }
        };
        self.check("GetBoolean", st)
    }

    /// Gets every variable of the model, each type in one call.
    pub fn get_all(&mut self) {
        let of = |ty: &str| -> Vec<u32> {
            let vars = self.info.variables.iter();
            vars.filter(|v| v.start.type_name() == ty)
                .map(|v| v.vr)
                .collect()
        };
        let (r, i, b) = (of("Real"), of("Integer"), of("Boolean"));
        self.get_reals(&r, r.len());
        self.get_ints(&i, i.len());
        self.get_bools(&b, b.len());
    }

    /// GetFMUState into a new state (kept in `states`) or over `states[slot]`.
    pub fn get_state(&mut self, overwrite: Option<usize>) -> c_int {
        let mut s = match overwrite {
            Some(i) if !self.states.is_empty() => self.states[i % self.states.len()],
            _ => null_mut(),
        };
        let new = s.is_null();
        // SAFETY: live instance; `s` NULL or a state of this instance.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2GetFMUstate(self.c, &mut s),
                Standard::Fmi3 => f3::fmi3GetFMUState(self.c, &mut s),
            }
        };
        if st <= WARNING && new && !s.is_null() {
            self.states.push(s);
        }
        self.check("GetFMUState", st)
    }

    pub fn set_state(&mut self, slot: usize) -> c_int {
        let Some(&s) = self.states.get(slot % self.states.len().max(1)) else {
            return OK;
        };
        // SAFETY: live instance and state.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2SetFMUstate(self.c, s),
                Standard::Fmi3 => f3::fmi3SetFMUState(self.c, s),
            }
        };
        self.check("SetFMUState", st)
    }

    pub fn free_state(&mut self, slot: usize) -> c_int {
        if self.states.is_empty() {
            return OK;
        }
        let mut s = self.states.remove(slot % self.states.len());
        // SAFETY: live instance and state, freed once.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2FreeFMUstate(self.c, &mut s),
                Standard::Fmi3 => f3::fmi3FreeFMUState(self.c, &mut s),
            }
        };
        self.check("FreeFMUState", st)
    }

    /// SerializedFMUStateSize and SerializeFMUState of `states[slot]` into a buffer of the size
    /// asked plus `extra` (negative: smaller than asked, which the FMU must refuse).
    pub fn serialize(&mut self, slot: usize, extra: i8) -> (c_int, Option<Vec<u8>>) {
        let Some(&s) = self.states.get(slot % self.states.len().max(1)) else {
            return (OK, None);
        };
        let mut n = 0usize;
        // SAFETY: live instance and state.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2SerializedFMUstateSize(self.c, s, &mut n),
                Standard::Fmi3 => f3::fmi3SerializedFMUStateSize(self.c, s, &mut n),
            }
        };
        if self.check("SerializedFMUStateSize", st) > WARNING {
            return (st, None);
        }
        assert!(n < 1 << 26, "SerializedFMUStateSize answered {n} bytes");
        let size = (n as isize + extra as isize).max(0) as usize;
        let mut buf = vec![0u8; size];
        // SAFETY: `buf` holds `size` bytes.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => {
                    f2::fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr().cast(), size)
                }
                Standard::Fmi3 => f3::fmi3SerializeFMUState(self.c, s, buf.as_mut_ptr(), size),
            }
        };
        let st = self.check("SerializeFMUState", st);
        if st <= WARNING {
            buf.truncate(n);
            self.saved.push(buf.clone());
            (st, Some(buf))
        } else {
            (st, None)
        }
    }

    /// DeserializeFMUState of `bytes` into a new state (kept) or over `states[slot]`.
    pub fn deserialize(&mut self, bytes: &[u8], overwrite: Option<usize>) -> c_int {
        let mut s = match overwrite {
            Some(i) if !self.states.is_empty() => self.states[i % self.states.len()],
            _ => null_mut(),
        };
        let new = s.is_null();
        // SAFETY: live instance; `bytes` as long as passed; `s` NULL or ours.
        let st = unsafe {
            match self.std {
                Standard::Fmi2 => {
                    f2::fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
                }
                Standard::Fmi3 => {
                    f3::fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut s)
                }
            }
        };
        if st <= WARNING && new && !s.is_null() {
            self.states.push(s);
        }
        self.check("DeserializeFMUState", st)
    }
}

impl Fmu {
    /// `payload` framed as a serialized state of this FMU: the magic of a state that this
    /// instance serializes (so that a new format version needs no change here), the length,
    /// the payload and its checksum.
    pub fn frame(&mut self, payload: &[u8]) -> Vec<u8> {
        self.get_state(None);
        let slot = self.states.len().saturating_sub(1);
        let (_, real) = self.serialize(slot, 0);
        self.free_state(slot);
        let mut b = real.map(|r| r[..8].to_vec()).unwrap_or_else(|| vec![0; 8]);
        b.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        b.extend_from_slice(payload);
        b.extend_from_slice(&fnv1a(payload).to_le_bytes());
        b
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once (its states with it).
        unsafe {
            match self.std {
                Standard::Fmi2 => f2::fmi2FreeInstance(self.c),
                Standard::Fmi3 => f3::fmi3FreeInstance(self.c),
            }
        }
    }
}

/// The model `byte` selects.
pub fn model_of(byte: u8) -> &'static ModelInfo {
    let all = models();
    &all[byte as usize % all.len()]
}

// ---------------------------------------------------------------------------------------------
// Target 1: FMU states from bytes.

/// FNV-1a, the checksum of the serialized states (`src/fmu/instance/snapshot.rs`).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The framing of a serialized state: 8 bytes of magic, the payload's length (u64 LE), the
/// payload, its FNV-1a checksum (u64 LE).
const FRAME: usize = 24;

/// The serialized state of an instance of `info` after `steps` steps of 0.01 s, or `None`.
pub fn real_state(std: Standard, info: &'static ModelInfo, steps: usize) -> Option<Vec<u8>> {
    let mut f = Fmu::new(std, info);
    f.setup(0.0, None);
    f.enter(0.0, None);
    f.exit();
    for _ in 0..steps {
        f.step_from_now(0.01);
    }
    f.get_state(None);
    f.serialize(0, 0).1
}

/// The input of the `state` targets for a real serialized state: the model selector, then the
/// payload without its framing (which the target recomputes, as a forger does).
pub fn state_input(model: u8, bytes: &[u8]) -> Vec<u8> {
    let mut out = vec![model];
    out.extend_from_slice(&bytes[16..bytes.len() - 8]);
    out
}

/// Target 1: `data[0]` selects the model and the mode (bit 6: the rest passed as it is, to
/// exercise the framing checks; otherwise the rest is the payload, framed with the magic of
/// a real state of this FMU, its length and its checksum, so that the decoding behind the
/// checksum is what is fuzzed), then DeserializeFMUState, SetFMUState, the gets, three steps
/// from the instance's time, and the gets again. An accepted state serializes again, and its
/// bytes are accepted again.
pub fn state(std: Standard, data: &[u8]) {
    let Some((&sel, rest)) = data.split_first() else {
        return;
    };
    let info = model_of(sel & 0x3f);
    let mut f = Fmu::new(std, info);
    let bytes = if sel & 0x40 != 0 {
        rest.to_vec()
    } else {
        f.frame(rest)
    };
    if f.deserialize(&bytes, None) > WARNING {
        return;
    }
    if f.set_state(0) > WARNING {
        return;
    }
    f.get_all();
    for _ in 0..3 {
        if f.step_from_now(0.01) > WARNING {
            break;
        }
    }
    f.get_all();
    // What the FMU holds now, it can hand back and take again.
    if f.get_state(None) <= WARNING {
        let slot = f.states.len() - 1;
        if let (st, Some(again)) = f.serialize(slot, 0) {
            assert!(st <= WARNING);
            let st = f.deserialize(&again, None);
            assert!(
                st <= WARNING,
                "the FMU refused its own serialized state ({st}): {}",
                f.last()
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Values the fuzzer picks.

/// A value reference: a variable of the model (by index), the FMI 3.0 `time`, or any number.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Vr {
    Var(u8),
    Time,
    Raw(u32),
}

impl Vr {
    fn resolve(self, info: &ModelInfo) -> u32 {
        match self {
            Vr::Var(i) => info.variables[i as usize % info.variables.len()].vr,
            Vr::Time => TIME_VR,
            Vr::Raw(x) => x,
        }
    }
}

/// A real value: any bits, one of the awkward ones, or one derived from the variable's own
/// start value and bounds (so that many values are legal and the model gets past its checks).
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Real {
    Raw(f64),
    Special(u8),
    Start,
    /// start * (1 + k / 32)
    Scaled(i8),
    /// start + k / 16
    Offset(i8),
    Min,
    Max,
}

const SPECIAL: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    0.0,
    -0.0,
    1e-300,
    1e154,
    1.0,
    -1.0,
    1e6,
];

impl Real {
    fn resolve(self, info: &ModelInfo, vr: u32) -> f64 {
        let var = info.variables.iter().find(|v| v.vr == vr);
        let start = match var.map(|v| &v.start) {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(i)) => *i as f64,
            _ => 0.0,
        };
        match self {
            Real::Raw(x) => x,
            Real::Special(i) => SPECIAL[i as usize % SPECIAL.len()],
            Real::Start => start,
            Real::Scaled(k) => start * (1.0 + k as f64 / 32.0),
            Real::Offset(k) => start + k as f64 / 16.0,
            Real::Min => var.and_then(|v| v.min).unwrap_or(start),
            Real::Max => var.and_then(|v| v.max).unwrap_or(start),
        }
    }
}

/// An integer value: any, or near the variable's start and bounds.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Int {
    Raw(i32),
    Offset(i8),
    Min,
    Max,
}

impl Int {
    fn resolve(self, info: &ModelInfo, vr: u32) -> i32 {
        let var = info.variables.iter().find(|v| v.vr == vr);
        let start = match var.map(|v| &v.start) {
            Some(Value::Integer(i)) => *i,
            _ => 0,
        };
        match self {
            Int::Raw(x) => x,
            Int::Offset(k) => start.saturating_add(k as i32),
            Int::Min => var.and_then(|v| v.min).map_or(start, |m| m as i32),
            Int::Max => var.and_then(|v| v.max).map_or(start, |m| m as i32),
        }
    }
}

/// A communication step size: mostly small and positive; any bits otherwise, except that
/// finite sizes between 1 s and 1e9 s become 1 s, so that an FMU that does its work in time
/// answers fast (it refuses more than 1e6 inner steps per call; above 1e9 s it refuses at
/// once).
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Step {
    /// (k + 1) ms
    Small(u8),
    Raw(f64),
}

impl Step {
    fn resolve(self) -> f64 {
        match self {
            Step::Small(k) => (k as f64 + 1.0) * 1e-3,
            Step::Raw(h) if h.is_finite() && h.abs() > 1.0 && h.abs() < 1e9 => h.signum(),
            Step::Raw(h) => h,
        }
    }
}

/// Values for a get or set: value references, values (for a set) and, for FMI 3.0, how many
/// values the array holds (`Some(k)`: `k`, else as many as the value references).
#[derive(Arbitrary, Debug, Clone)]
pub struct Access<T> {
    pub vrs: Vec<Vr>,
    pub vals: Vec<T>,
    pub n_values: Option<u8>,
}

// ---------------------------------------------------------------------------------------------
// Target 2: call sequences.

/// One call of the C API.
#[derive(Arbitrary, Debug, Clone)]
pub enum Op {
    Setup {
        start: Option<Real>,
        stop: Option<Real>,
    },
    Enter {
        start: Option<Real>,
        stop: Option<Real>,
    },
    Exit,
    /// From the instance's own time, or (`at: Some`) from any time.
    DoStep {
        h: Step,
        at: Option<Real>,
    },
    Terminate,
    Reset,
    SetReal(Access<Real>),
    GetReal(Access<()>),
    SetInteger(Access<Int>),
    GetInteger(Access<()>),
    SetBoolean(Access<i32>),
    GetBoolean(Access<()>),
    GetAll,
    GetState {
        overwrite: Option<u8>,
    },
    SetState(u8),
    FreeState(u8),
    Serialize {
        slot: u8,
        extra: i8,
    },
    /// One of the states serialized before, with some bytes changed (the checksum then
    /// refuses it, unless `reframe`), or the bytes given.
    Deserialize {
        slot: u8,
        edits: Vec<(u16, u8)>,
        reframe: bool,
        overwrite: Option<u8>,
    },
    DebugLogging(bool),
}

/// An input of target 2: the model and the calls (at most 64; at most 16 steps).
#[derive(Arbitrary, Debug)]
pub struct Calls {
    pub model: u8,
    /// Start with SetupExperiment, Enter and Exit.
    pub initialized: bool,
    pub ops: Vec<Op>,
}

fn reals(info: &ModelInfo, a: &Access<Real>) -> (Vec<u32>, Vec<f64>) {
    let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
    let n = a.n_values.map_or(vrs.len(), usize::from);
    let vals = (0..n)
        .map(|i| {
            let vr = vrs.get(i).copied().unwrap_or(0);
            a.vals
                .get(i)
                .copied()
                .unwrap_or(Real::Start)
                .resolve(info, vr)
        })
        .collect();
    (vrs, vals)
}

fn ints(info: &ModelInfo, a: &Access<Int>) -> (Vec<u32>, Vec<i32>) {
    let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
    let n = a.n_values.map_or(vrs.len(), usize::from);
    let vals = (0..n)
        .map(|i| {
            let vr = vrs.get(i).copied().unwrap_or(0);
            a.vals
                .get(i)
                .copied()
                .unwrap_or(Int::Offset(0))
                .resolve(info, vr)
        })
        .collect();
    (vrs, vals)
}

fn refresh(bytes: &mut [u8]) {
    if bytes.len() >= FRAME {
        let end = bytes.len() - 8;
        let sum = fnv1a(&bytes[16..end]);
        bytes[end..].copy_from_slice(&sum.to_le_bytes());
    }
}

/// Target 2: the calls of `data` ([`Calls`]) on one instance.
pub fn calls(std: Standard, data: &[u8]) {
    let Ok(input) = Calls::arbitrary_take_rest(Unstructured::new(data)) else {
        return;
    };
    let info = model_of(input.model);
    let mut f = Fmu::new(std, info);
    if input.initialized {
        f.setup(0.0, None);
        f.enter(0.0, None);
        f.exit();
    }
    let r = |x: Option<Real>| x.map(|x| Real::resolve(x, info, u32::MAX));
    let mut steps = 0;
    for op in input.ops.iter().take(64) {
        match op {
            Op::Setup { start, stop } => {
                f.setup(r(*start).unwrap_or(0.0), r(*stop));
            }
            Op::Enter { start, stop } => {
                f.enter(r(*start).unwrap_or(0.0), r(*stop));
            }
            Op::Exit => {
                f.exit();
            }
            Op::DoStep { h, at } => {
                steps += 1;
                if steps > 16 {
                    continue;
                }
                match r(*at) {
                    Some(t) => f.do_step(t, h.resolve()),
                    None => f.step_from_now(h.resolve()),
                };
            }
            Op::Terminate => {
                f.terminate();
            }
            Op::Reset => {
                f.reset();
            }
            Op::SetReal(a) => {
                let (vrs, vals) = reals(info, a);
                f.set_reals(&vrs, &vals);
            }
            Op::GetReal(a) => {
                let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
                f.get_reals(&vrs, a.n_values.map_or(vrs.len(), usize::from));
            }
            Op::SetInteger(a) => {
                let (vrs, vals) = ints(info, a);
                f.set_ints(&vrs, &vals);
            }
            Op::GetInteger(a) => {
                let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
                f.get_ints(&vrs, a.n_values.map_or(vrs.len(), usize::from));
            }
            Op::SetBoolean(a) => {
                let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
                let n = a.n_values.map_or(vrs.len(), usize::from);
                let vals: Vec<i32> = (0..n)
                    .map(|i| a.vals.get(i).copied().unwrap_or(1))
                    .collect();
                f.set_bools(&vrs, &vals);
            }
            Op::GetBoolean(a) => {
                let vrs: Vec<u32> = a.vrs.iter().map(|v| v.resolve(info)).collect();
                f.get_bools(&vrs, a.n_values.map_or(vrs.len(), usize::from));
            }
            Op::GetAll => f.get_all(),
            Op::GetState { overwrite } => {
                f.get_state(overwrite.map(usize::from));
            }
            Op::SetState(i) => {
                f.set_state(*i as usize);
            }
            Op::FreeState(i) => {
                f.free_state(*i as usize);
            }
            Op::Serialize { slot, extra } => {
                f.serialize(*slot as usize, *extra);
            }
            Op::Deserialize {
                slot,
                edits,
                reframe,
                overwrite,
            } => {
                let mut bytes = match f.saved.len() {
                    0 => Vec::new(),
                    n => f.saved[*slot as usize % n].clone(),
                };
                for &(at, b) in edits.iter().take(16) {
                    if !bytes.is_empty() {
                        let i = at as usize % bytes.len();
                        bytes[i] = b;
                    }
                }
                if *reframe {
                    refresh(&mut bytes);
                }
                f.deserialize(&bytes, overwrite.map(usize::from));
            }
            Op::DebugLogging(on) => {
                f.set_debug_logging(*on);
            }
        }
    }
    f.get_all();
}

// ---------------------------------------------------------------------------------------------
// Target 3: parameter sets.

/// An input of target 3: the model, the experiment, the values set in Initialization Mode
/// (each to a parameter or input of the model, by index), and the step.
#[derive(Arbitrary, Debug)]
pub struct Params {
    pub model: u8,
    pub start: Option<Real>,
    pub stop: Option<Real>,
    pub values: Vec<(u8, Setting)>,
    pub h: Step,
}

/// A value for a parameter or input, of any type (a wrong type must be refused).
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Setting {
    Real(Real),
    Int(Int),
    Bool(i32),
}

/// Target 3: SetupExperiment, EnterInitializationMode, the values of `data` ([`Params`]), each
/// in its own call, ExitInitializationMode, one step and every get; also after a Reset, the
/// same again (what a reset instance takes, it must take as a fresh one does).
pub fn params(std: Standard, data: &[u8]) {
    let Ok(input) = Params::arbitrary_take_rest(Unstructured::new(data)) else {
        return;
    };
    let info = model_of(input.model);
    let settable: Vec<u32> = info
        .variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .map(|v| v.vr)
        .collect();
    if settable.is_empty() {
        return;
    }
    let mut f = Fmu::new(std, info);
    let start = input.start.map_or(0.0, |x| x.resolve(info, u32::MAX));
    let stop = input.stop.map(|x| x.resolve(info, u32::MAX));
    f.setup(start, stop);
    f.enter(start, stop);
    for &(i, setting) in input.values.iter().take(128) {
        let vr = settable[i as usize % settable.len()];
        match setting {
            Setting::Real(x) => f.set_reals(&[vr], &[x.resolve(info, vr)]),
            Setting::Int(x) => f.set_ints(&[vr], &[x.resolve(info, vr)]),
            Setting::Bool(b) => f.set_bools(&[vr], &[b]),
        };
    }
    if f.exit() > WARNING {
        f.get_all();
        return;
    }
    f.get_all();
    f.step_from_now(input.h.resolve());
    f.get_all();
    f.terminate();
    f.get_all();
}

// ---------------------------------------------------------------------------------------------
// Seeds.

/// The seed inputs of the `state` target of `std`: real states of each model, named, in
/// Instantiated, Initialization Mode, at the start of Step Mode, after 1 and 20 steps of 0.01 s,
/// and after Terminate.
pub fn state_seeds(std: Standard) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for (m, info) in models().iter().enumerate() {
        let phases: [(&str, usize); 6] = [
            ("instantiated", 0),
            ("initialization", 0),
            ("step0", 0),
            ("step1", 1),
            ("step20", 20),
            ("terminated", 3),
        ];
        for (name, steps) in phases {
            let mut f = Fmu::new(std, info);
            if name != "instantiated" {
                f.setup(0.0, None);
                f.enter(0.0, None);
                if name != "initialization" {
                    f.exit();
                    for _ in 0..steps {
                        f.step_from_now(0.01);
                    }
                    if name == "terminated" {
                        f.terminate();
                    }
                }
            }
            if f.get_state(None) > WARNING {
                continue;
            }
            if let (_, Some(bytes)) = f.serialize(0, 0) {
                let id = info.identifier;
                out.push((format!("{id}-{name}"), state_input(m as u8, &bytes)));
            }
        }
    }
    out
}
