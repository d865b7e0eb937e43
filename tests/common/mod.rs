//! A small in-process FMI host for the tests: calls the exported `fmi2*` functions of the
//! library directly and collects what the FMU logs.
#![allow(
    dead_code,
    reason = "a module of every test binary, each using a part of it"
)]
pub mod both;
pub mod forge;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::types::{CallbackFunctions, Fmi2Component, Logger};
use odin_fmu::fmi2Instantiate;
use odin_fmu::fmu::ModelInfo;
use odin_fmu::model;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

/// How many random call sequences a hostile campaign runs per FMU: `HOSTILE_SEQUENCES`, else
/// 10,000.
pub fn hostile_sequences() -> usize {
    std::env::var("HOSTILE_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

/// The reals a hostile campaign passes: not finite, huge, both zeros, tiny, and plausible.
pub const NASTY: [f64; 9] = [
    f64::NAN,
    f64::INFINITY,
    -1e308,
    0.0,
    -0.0,
    1e-300,
    0.01,
    1.0,
    150.0,
];

/// The messages an instance logged: (status, category, message).
pub type Log = Mutex<Vec<(c_int, String, String)>>;

/// A logger with the fixed arguments of `fmi2CallbackLogger`. The FMU always calls it with
/// format "%s" and exactly one string, which the x86-64 and AArch64 C ABIs pass where a
/// non-variadic sixth argument goes; a C host would declare it variadic.
extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, s(category), s(msg)));
}

pub fn callbacks(log: &Log) -> CallbackFunctions {
    type Fixed = extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `logger`.
    let logger: Logger = unsafe { std::mem::transmute::<Fixed, Logger>(logger) };
    CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// One instance of one model.
pub struct Host {
    pub c: Fmi2Component,
    pub info: &'static ModelInfo,
    pub log: Box<Log>,
    pub functions: Box<CallbackFunctions>,
}

unsafe impl Send for Host {}

impl Host {
    pub fn new(identifier: &str) -> Self {
        Self::of_type(identifier, 1)
    }

    /// An instance for Model Exchange (fmuType 0).
    pub fn new_me(identifier: &str) -> Self {
        Self::of_type(identifier, 0)
    }

    fn of_type(identifier: &str, fmu_type: c_int) -> Self {
        let info = model(identifier).expect("model");
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let functions = Box::new(callbacks(&log));
        let name = CString::new(format!("{identifier}-test")).unwrap();
        let guid = CString::new(info.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*functions,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate {identifier}");
        Self {
            c,
            info,
            log,
            functions,
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        let vr = self.info.vr(name);
        vr.unwrap_or_else(|| panic!("no variable {name}"))
    }

    pub fn vrs(&self, base: &str, n: usize) -> Vec<u32> {
        let vrs = self.info.vrs(base, n);
        vrs.unwrap_or_else(|| panic!("no variables {base}[1..{n}]"))
    }

    pub fn logged(&self, needle: &str) -> bool {
        self.log
            .lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.contains(needle))
    }

    pub fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn setup(&self) -> c_int {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) }
    }

    pub fn enter(&self) -> c_int {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit(&self) -> c_int {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// setup, enter, `params`, exit.
    pub fn init(&self, params: impl FnOnce(&Host)) -> c_int {
        assert_eq!(self.setup(), OK);
        assert_eq!(self.enter(), OK);
        params(self);
        self.exit()
    }

    pub fn set_real(&self, vrs: &[u32], v: &[f64]) -> c_int {
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }

    pub fn get_real(&self, vrs: &[u32]) -> (c_int, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }

    pub fn set_integer(&self, name: &str, v: i32) -> c_int {
        let vr = [self.vr(name)];
        unsafe { fmi2SetInteger(self.c, vr.as_ptr(), 1, &v) }
    }

    pub fn set_boolean(&self, name: &str, v: bool) -> c_int {
        let vr = [self.vr(name)];
        let b = v as c_int;
        unsafe { fmi2SetBoolean(self.c, vr.as_ptr(), 1, &b) }
    }

    pub fn get_boolean(&self, name: &str) -> (c_int, bool) {
        let vr = [self.vr(name)];
        let mut b: c_int = 0;
        let s = unsafe { fmi2GetBoolean(self.c, vr.as_ptr(), 1, &mut b) };
        (s, b != 0)
    }

    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_real(&[self.vr(name)]);
        assert!(s <= WARNING, "get {name}: {s} {}", self.last_message());
        v[0]
    }

    pub fn set(&self, name: &str, v: f64) -> c_int {
        self.set_real(&[self.vr(name)], &[v])
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn all_reals(&self) -> Vec<f64> {
        let vrs: Vec<u32> = self
            .info
            .variables
            .iter()
            .filter(|v| v.start.type_name() == "Real")
            .map(|v| v.vr)
            .collect();
        let (s, v) = self.get_real(&vrs);
        assert!(s <= WARNING);
        v
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// The master algorithm of `docs/interface.md` on `plant` and `ctrl` (initialized) through the
/// C API, from 0 to `t_end` at step `h`: at each `t_k` the controller reads the plant's
/// `eta_meas`, `nu_meas` (after `guidance`'s `eta_d`, `eta_d_dot`, `eta_d_ddot` on its
/// `eta_d_in`, ... if a guidance FMU is given), the plant reads `u`, then `record` reads what
/// the test compares; then each FMU steps. Returns `u` and the records at every `t_k`.
pub fn closed_loop(
    plant: &Host,
    ctrl: &Host,
    guidance: Option<&Host>,
    (t_end, h): (f64, f64),
    record: impl Fn() -> Vec<f64>,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let block = |host: &Host, bases: &[&str]| -> Vec<u32> {
        bases.iter().flat_map(|b| host.vrs(b, 6)).collect()
    };
    let (meas_out, meas_in) = (
        block(plant, &["eta_meas", "nu_meas"]),
        block(ctrl, &["eta_meas", "nu_meas"]),
    );
    let reference = guidance.map(|g| {
        let out = block(g, &["eta_d", "eta_d_dot", "eta_d_ddot"]);
        (
            g,
            out,
            block(ctrl, &["eta_d_in", "eta_d_dot_in", "eta_d_ddot_in"]),
        )
    });
    let (u_out, u_in) = (ctrl.vrs("u", 8), plant.vrs("u", 8));
    let n = (t_end / h + 1e-9).floor() as usize;
    let (mut us, mut records) = (Vec::new(), Vec::new());
    for k in 0..=n {
        let t = k as f64 * h;
        if let Some((g, out, into)) = &reference {
            let (s, r) = g.get_real(out);
            assert_eq!(s, OK);
            assert_eq!(ctrl.set_real(into, &r), OK);
        }
        let (s, m) = plant.get_real(&meas_out);
        assert!(s <= WARNING);
        assert_eq!(ctrl.set_real(&meas_in, &m), OK);
        let (s, u) = ctrl.get_real(&u_out);
        assert!(s <= WARNING);
        assert_eq!(plant.set_real(&u_in, &u), OK);
        records.push(record());
        us.push(u);
        if k == n {
            break;
        }
        assert!(plant.step(t, h) <= WARNING, "{}", plant.last_message());
        assert!(ctrl.step(t, h) <= WARNING, "{}", ctrl.last_message());
        if let Some((g, ..)) = &reference {
            assert_eq!(g.step(t, h), OK);
        }
    }
    (us, records)
}
