//! One host for both standards: an instance of a model through the `fmi2*` or the `fmi3*` C
//! API, with the same calls (init, step, get every Real, FMU states), and a logger that keeps
//! what the FMU sent (and how often it called).
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::types::CallbackFunctions;
use odin_fmu::fmi3::exports::*;
use odin_fmu::fmu::ModelInfo;
use odin_fmu::{fmi2Instantiate, fmi3InstantiateCoSimulation, model};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

/// The two standards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Std {
    Fmi2,
    Fmi3,
}

pub const BOTH: [Std; 2] = [Std::Fmi2, Std::Fmi3];
pub const MODELS: [&str; 3] = ["OdinAuv", "RegionTrackingController", "OdinGuidance"];

/// What an instance logged: (status, category, message).
pub type Log = Mutex<Vec<(c_int, String, String)>>;

unsafe extern "C" fn log3(env: *mut c_void, status: c_int, cat: *const c_char, msg: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, s(cat), s(msg)));
}

/// The FMI 3.0 logger, for tests that instantiate themselves.
pub const LOG3: unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char) = log3;

pub struct Inst {
    pub std: Std,
    pub c: *mut c_void,
    pub info: &'static ModelInfo,
    pub log: Box<Log>,
    _functions: Box<CallbackFunctions>,
}

unsafe impl Send for Inst {}

impl Inst {
    pub fn new(std: Std, id: &str, logging_on: bool) -> Self {
        let info = model(id).expect("model");
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let functions = Box::new(super::callbacks(&log));
        let name = CString::new(format!("{id}-both")).unwrap();
        let token = CString::new(info.guid).unwrap();
        let on = logging_on as c_int;
        let c = unsafe {
            match std {
                Std::Fmi2 => {
                    fmi2Instantiate(name.as_ptr(), 1, token.as_ptr(), null(), &*functions, 0, on)
                }
                Std::Fmi3 => fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
                    null(),
                    0,
                    on as u8,
                    0,
                    0,
                    null(),
                    0,
                    &*log as *const Log as *mut c_void,
                    Some(log3),
                    null(),
                ),
            }
        };
        assert!(!c.is_null(), "instantiate {id} ({std:?})");
        Self {
            std,
            c,
            info,
            log,
            _functions: functions,
        }
    }

    pub fn id(&self) -> &'static str {
        self.info.identifier
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.2.clone())
            .collect()
    }

    pub fn calls_of_logger(&self) -> usize {
        self.log.lock().unwrap().len()
    }

    pub fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn enter(&self) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => match fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) {
                    0 => fmi2EnterInitializationMode(self.c),
                    s => s,
                },
                Std::Fmi3 => fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0),
            }
        }
    }

    pub fn exit(&self) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2ExitInitializationMode(self.c),
                Std::Fmi3 => fmi3ExitInitializationMode(self.c),
            }
        }
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2DoStep(self.c, t, h, 1),
                Std::Fmi3 => {
                    let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
                    fmi3DoStep(self.c, t, h, 1, &mut a, &mut b, &mut e, &mut last)
                }
            }
        }
    }

    pub fn terminate(&self) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2Terminate(self.c),
                Std::Fmi3 => fmi3Terminate(self.c),
            }
        }
    }

    pub fn reset(&self) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2Reset(self.c),
                Std::Fmi3 => fmi3Reset(self.c),
            }
        }
    }

    /// The value references of the variable or array `name` (FMI 2.0: its elements; FMI 3.0:
    /// the array's), with its number of values.
    fn target(&self, name: &str) -> (Vec<u32>, usize) {
        let blocks: Vec<_> = match self.info.blocks.iter().find(|b| b.name == name) {
            Some(b) => vec![b],
            // A vector with mixed units is no FMI 3.0 array: its elements are scalars.
            None => (1..)
                .map_while(|k| {
                    let e = format!("{name}[{k}]");
                    self.info.blocks.iter().find(|b| b.name == e)
                })
                .collect(),
        };
        assert!(!blocks.is_empty(), "no variable {name}");
        let n = blocks.iter().map(|b| b.len as usize).sum();
        match self.std {
            Std::Fmi2 => (blocks.iter().flat_map(|b| b.elements()).collect(), n),
            Std::Fmi3 => (blocks.iter().map(|b| b.first).collect(), n),
        }
    }

    /// Sets the Reals of `name` (a scalar or a whole array).
    pub fn set(&self, name: &str, x: &[f64]) -> c_int {
        let (vrs, n) = self.target(name);
        assert_eq!(n, x.len(), "{name}");
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr()),
                Std::Fmi3 => fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr(), n),
            }
        }
    }

    /// The Reals of `name`.
    pub fn get(&self, name: &str) -> (c_int, Vec<f64>) {
        let (vrs, n) = self.target(name);
        let mut out = vec![f64::NAN; n];
        let s = unsafe {
            match self.std {
                Std::Fmi2 => fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                Std::Fmi3 => fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n),
            }
        };
        (s, out)
    }

    /// Every Real of the model (outputs, inputs, parameters) as bits, and the status.
    pub fn reals(&self) -> (c_int, Vec<u64>) {
        let blocks: Vec<_> = self
            .info
            .blocks
            .iter()
            .filter(|b| {
                matches!(
                    self.info.variables[b.first as usize].start,
                    odin_fmu::fmu::variables::Value::Real(_)
                )
            })
            .collect();
        let n: usize = blocks.iter().map(|b| b.len as usize).sum();
        let mut out = vec![f64::NAN; n];
        let s = unsafe {
            match self.std {
                Std::Fmi2 => {
                    let vrs: Vec<u32> = blocks.iter().flat_map(|b| b.elements()).collect();
                    fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                }
                Std::Fmi3 => {
                    let vrs: Vec<u32> = blocks.iter().map(|b| b.first).collect();
                    fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
                }
            }
        };
        (s, out.iter().map(|x| x.to_bits()).collect())
    }

    /// [`Self::reals`], which must succeed.
    pub fn outputs(&self) -> Vec<u64> {
        let (s, v) = self.reals();
        assert!(
            s <= 1,
            "{} ({:?}) get: {s} {}",
            self.id(),
            self.std,
            self.last_message()
        );
        v
    }

    pub fn get_state(&self) -> *mut c_void {
        let mut s = null_mut();
        let r = unsafe {
            match self.std {
                Std::Fmi2 => fmi2GetFMUstate(self.c, &mut s),
                Std::Fmi3 => fmi3GetFMUState(self.c, &mut s),
            }
        };
        assert_eq!(r, 0, "{}", self.last_message());
        s
    }

    pub fn set_state(&self, s: *mut c_void) -> c_int {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2SetFMUstate(self.c, s),
                Std::Fmi3 => fmi3SetFMUState(self.c, s),
            }
        }
    }

    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut n = 0;
        unsafe {
            let r = match self.std {
                Std::Fmi2 => fmi2SerializedFMUstateSize(self.c, s, &mut n),
                Std::Fmi3 => fmi3SerializedFMUStateSize(self.c, s, &mut n),
            };
            assert_eq!(r, 0);
            let mut bytes = vec![0u8; n];
            let r = match self.std {
                Std::Fmi2 => fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut c_char, n),
                Std::Fmi3 => fmi3SerializeFMUState(self.c, s, bytes.as_mut_ptr(), n),
            };
            assert_eq!(r, 0);
            bytes
        }
    }

    /// The serialized bytes of the current state.
    pub fn state_bytes(&self) -> Vec<u8> {
        let s = self.get_state();
        let b = self.serialize(s);
        self.free_state(s);
        b
    }

    /// Deserializes `bytes` into a new FMU state: (status, state).
    pub fn deserialize(&self, bytes: &[u8]) -> (c_int, *mut c_void) {
        let mut s = null_mut();
        let r = unsafe {
            match self.std {
                Std::Fmi2 => fmi2DeSerializeFMUstate(
                    self.c,
                    bytes.as_ptr() as *const c_char,
                    bytes.len(),
                    &mut s,
                ),
                Std::Fmi3 => fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut s),
            }
        };
        (r, s)
    }

    pub fn free_state(&self, mut s: *mut c_void) {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2FreeFMUstate(self.c, &mut s),
                Std::Fmi3 => fmi3FreeFMUState(self.c, &mut s),
            };
        }
    }

    /// `fmi*SetDebugLogging(on, categories)`.
    pub fn set_debug_logging(&self, on: bool, categories: &[&CStr]) -> c_int {
        let ptrs: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2SetDebugLogging(self.c, on as c_int, ptrs.len(), ptrs.as_ptr()),
                Std::Fmi3 => fmi3SetDebugLogging(self.c, on as u8, ptrs.len(), ptrs.as_ptr()),
            }
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe {
            match self.std {
                Std::Fmi2 => fmi2FreeInstance(self.c),
                Std::Fmi3 => fmi3FreeInstance(self.c),
            }
        }
    }
}

/// The inputs a test gives each model in Initialization Mode (held for the run): thrust for
/// the plant, a measured pose and velocity near the paper's start for the controller.
pub fn set_inputs(i: &Inst) {
    match i.id() {
        "OdinAuv" => assert_eq!(
            i.set("u", &[12.0, -8.0, 5.0, 0.0, 30.0, -30.0, 1.0, 2.0]),
            0
        ),
        "RegionTrackingController" => {
            assert_eq!(i.set("eta_meas", &[1.0, 1.0, -1.0, 0.17, 0.17, 0.35]), 0);
            assert_eq!(i.set("nu_meas", &[0.05, 0.0, 0.04, 0.01, 0.02, 0.02]), 0);
        }
        _ => {}
    }
}

/// A fresh instance of `id`, initialized with [`set_inputs`].
pub fn ready(std: Std, id: &str) -> Inst {
    let i = Inst::new(std, id, true);
    prepare(&i);
    i
}

/// Initializes `i` (Instantiated) with [`set_inputs`].
pub fn prepare(i: &Inst) {
    assert_eq!(i.enter(), 0, "{}", i.last_message());
    set_inputs(i);
    assert!(i.exit() <= 1, "{}", i.last_message());
}

pub const H: f64 = 0.01;

/// `n` steps of [`H`] from step `k0`, no Get between them.
pub fn steps(i: &Inst, k0: usize, n: usize) {
    for k in k0..k0 + n {
        let s = i.step(k as f64 * H, H);
        assert!(s <= 1, "{} step {k}: {s} {}", i.id(), i.last_message());
    }
}

/// The reference: every Real after initialization and after each of `n` steps, read at every
/// step.
pub fn reference(std: Std, id: &str, n: usize) -> Vec<Vec<u64>> {
    let r = ready(std, id);
    let mut out = vec![r.outputs()];
    for k in 0..n {
        steps(&r, k, 1);
        out.push(r.outputs());
    }
    out
}
