//! A host of both FMUs through their exported `fmi2*` functions, wired as
//! `python/tests/native/host.c` wires them (shared by `benches/c_abi.rs` and `examples/c_abi_loop.rs`):
//! the controller reads the plant's `eta_meas`, `nu_meas`, the plant reads the controller's
//! `u[1..8]`, then each does its `fmi2DoStep`. All disturbances on (the plant's defaults).
#![allow(
    dead_code,
    reason = "a module of each bench binary, each using a part of it"
)]
use odin_fmu::controller::ControllerParams;
use odin_fmu::controller::fmu::PARAMETERS;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::types::{CallbackFunctions, Fmi2Component};
use odin_fmu::fmu::ModelInfo;
use odin_fmu::fmu::params::Field;
use odin_fmu::{fmi2Instantiate, model};
use std::ffi::CString;

pub const H: f64 = 0.01;
pub const STEPS: usize = 10_000;

/// One instance of `identifier`, in initialization mode; `Drop` frees it.
pub struct Fmu {
    pub c: Fmi2Component,
    info: &'static ModelInfo,
    _functions: Box<CallbackFunctions>,
}

impl Fmu {
    pub fn new(identifier: &str) -> Self {
        let info = model(identifier).expect("model");
        let functions = Box::new(CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        let name = CString::new(identifier).unwrap();
        let guid = CString::new(info.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*functions,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate {identifier}");
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode(c), 0);
        }
        Self {
            c,
            info,
            _functions: functions,
        }
    }

    /// The value references of `bases`' elements `[1..n]`, in order.
    pub fn block(&self, bases: &[&str], n: usize) -> Vec<u32> {
        let vrs = |b: &&str| self.info.vrs(b, n).expect("the variables of the wiring");
        bases.iter().flat_map(vrs).collect()
    }

    pub fn set_real(&self, vrs: &[u32], v: &[f64]) {
        assert_eq!(
            unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) },
            0
        );
    }

    pub fn get_real(&self, vrs: &[u32], v: &mut [f64]) {
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            0
        );
    }

    pub fn do_step(&self, t: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, t, H, 1) }, 0);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe {
            fmi2Terminate(self.c);
            fmi2FreeInstance(self.c);
        }
    }
}

/// A parameter value to set by name in initialization mode.
#[derive(Clone, Copy, Debug)]
pub enum Edit {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The parameters in which `params` differs from the FMU's defaults (Case 1), by name.
pub fn parameter_edits(params: &ControllerParams) -> Vec<(&'static str, Edit)> {
    let (mut base, mut want) = (ControllerParams::default(), params.clone());
    PARAMETERS
        .iter()
        .filter_map(|p| match &p.field {
            Field::Real(f) => {
                (*f(&mut base) != *f(&mut want)).then(|| (p.name, Edit::Real(*f(&mut want))))
            }
            Field::Integer(f) => {
                (*f(&mut base) != *f(&mut want)).then(|| (p.name, Edit::Integer(*f(&mut want))))
            }
            Field::Boolean(f) => {
                (*f(&mut base) != *f(&mut want)).then(|| (p.name, Edit::Boolean(*f(&mut want))))
            }
        })
        .collect()
}

/// Both FMUs initialized for `params`, wired: `(plant, controller, wiring)`.
pub struct Loop {
    pub plant: Fmu,
    pub ctrl: Fmu,
    pub p_meas: Vec<u32>,
    pub p_u: Vec<u32>,
    pub c_meas: Vec<u32>,
    pub c_u: Vec<u32>,
    pub meas: [f64; 12],
    pub u: [f64; 8],
}

impl Loop {
    pub fn new(edits: &[(&str, Edit)]) -> Self {
        let plant = Fmu::new("OdinAuv");
        let ctrl = Fmu::new("RegionTrackingController");
        for &(name, v) in edits {
            let vr = [ctrl.info.vr(name).expect("a controller parameter")];
            let status = unsafe {
                match v {
                    Edit::Real(x) => fmi2SetReal(ctrl.c, vr.as_ptr(), 1, &x),
                    Edit::Integer(i) => fmi2SetInteger(ctrl.c, vr.as_ptr(), 1, &i),
                    Edit::Boolean(b) => fmi2SetBoolean(ctrl.c, vr.as_ptr(), 1, &(b as i32)),
                }
            };
            assert_eq!(status, 0, "{name}");
        }
        unsafe {
            assert_eq!(fmi2ExitInitializationMode(plant.c), 0);
            assert_eq!(fmi2ExitInitializationMode(ctrl.c), 0);
        }
        let p_meas = plant.block(&["eta_meas", "nu_meas"], 6);
        let c_meas = ctrl.block(&["eta_meas", "nu_meas"], 6);
        Self {
            p_u: plant.block(&["u"], 8),
            c_u: ctrl.block(&["u"], 8),
            plant,
            ctrl,
            p_meas,
            c_meas,
            meas: [0.0; 12],
            u: [0.0; 8],
        }
    }

    /// Exchange at `t_k` (host.c's order), without the steps.
    pub fn exchange(&mut self) {
        self.plant.get_real(&self.p_meas, &mut self.meas);
        self.ctrl.set_real(&self.c_meas, &self.meas);
        self.ctrl.get_real(&self.c_u, &mut self.u);
        self.plant.set_real(&self.p_u, &self.u);
    }

    /// One communication step from `t_k = k h`.
    pub fn step(&mut self, k: usize) {
        let t = k as f64 * H;
        self.exchange();
        self.plant.do_step(t);
        self.ctrl.do_step(t);
    }
}
