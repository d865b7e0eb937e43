//! Benchmarks (criterion) of the closed loop as a host sees it: both FMUs instantiated through
//! the exported `fmi2*` functions with their GUIDs, Case 1 and Case 2 of the controller set by
//! name through `fmi2SetReal` in initialization mode, and 100 s at `h = 0.01` wired as
//! `tests/native/host.c` wires it: the controller reads the plant's `eta_meas`, `nu_meas`, the
//! plant reads the controller's `u[1..8]`, then each does its `fmi2DoStep`. All disturbances on
//! (the plant's defaults). Also one plant and one controller `fmi2DoStep` inside that loop.
use criterion::{Criterion, criterion_group, criterion_main};
use odin_fmu::controller::ControllerParams;
use odin_fmu::controller::fmu::PARAMETERS;
use odin_fmu::fmi::ModelInfo;
use odin_fmu::fmi::exports::*;
use odin_fmu::fmi::params::Field;
use odin_fmu::fmi::types::{CallbackFunctions, Fmi2Component};
use odin_fmu::fmi::variables::find;
use odin_fmu::{fmi2Instantiate, model};
use std::ffi::CString;
use std::hint::black_box;

const H: f64 = 0.01;
const STEPS: usize = 10_000;

/// One instance of `identifier`, in initialization mode; `Drop` frees it.
struct Fmu {
    c: Fmi2Component,
    info: &'static ModelInfo,
    _functions: Box<CallbackFunctions>,
}

impl Fmu {
    fn new(identifier: &str) -> Self {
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

    fn vr(&self, name: &str) -> u32 {
        find(&self.info.variables, name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    fn vrs(&self, base: &str, n: usize) -> Vec<u32> {
        (1..=n).map(|i| self.vr(&format!("{base}[{i}]"))).collect()
    }

    fn set_real(&self, vrs: &[u32], v: &[f64]) {
        assert_eq!(
            unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) },
            0
        );
    }

    fn get_real(&self, vrs: &[u32], v: &mut [f64]) {
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            0
        );
    }

    fn do_step(&self, t: f64) {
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

/// The Real parameters in which `params` differs from the FMU's defaults (Case 1), by name.
fn parameter_edits(params: &ControllerParams) -> Vec<(&'static str, f64)> {
    let (mut base, mut want) = (ControllerParams::default(), params.clone());
    PARAMETERS
        .iter()
        .filter_map(|p| match &p.field {
            Field::Real(f) => (*f(&mut base) != *f(&mut want)).then(|| (p.name, *f(&mut want))),
            Field::Integer(f) => {
                assert_eq!(*f(&mut base), *f(&mut want), "{}", p.name);
                None
            }
            Field::Boolean(f) => {
                assert_eq!(*f(&mut base), *f(&mut want), "{}", p.name);
                None
            }
        })
        .collect()
}

/// Both FMUs initialized for `params`, wired: `(plant, controller, wiring)`.
struct Loop {
    plant: Fmu,
    ctrl: Fmu,
    p_meas: Vec<u32>,
    p_u: Vec<u32>,
    c_meas: Vec<u32>,
    c_u: Vec<u32>,
    meas: [f64; 12],
    u: [f64; 8],
}

impl Loop {
    fn new(edits: &[(&str, f64)]) -> Self {
        let plant = Fmu::new("OdinAuv");
        let ctrl = Fmu::new("RegionTrackingController");
        for &(name, v) in edits {
            ctrl.set_real(&[ctrl.vr(name)], &[v]);
        }
        unsafe {
            assert_eq!(fmi2ExitInitializationMode(plant.c), 0);
            assert_eq!(fmi2ExitInitializationMode(ctrl.c), 0);
        }
        let mut p_meas = plant.vrs("eta_meas", 6);
        p_meas.extend(plant.vrs("nu_meas", 6));
        let mut c_meas = ctrl.vrs("eta_meas", 6);
        c_meas.extend(ctrl.vrs("nu_meas", 6));
        Self {
            p_u: plant.vrs("u", 8),
            c_u: ctrl.vrs("u", 8),
            plant,
            ctrl,
            p_meas,
            c_meas,
            meas: [0.0; 12],
            u: [0.0; 8],
        }
    }

    /// Exchange at `t_k` (host.c's order), without the steps.
    fn exchange(&mut self) {
        self.plant.get_real(&self.p_meas, &mut self.meas);
        self.ctrl.set_real(&self.c_meas, &self.meas);
        self.ctrl.get_real(&self.c_u, &mut self.u);
        self.plant.set_real(&self.p_u, &self.u);
    }

    /// One communication step from `t_k = k h`.
    fn step(&mut self, k: usize) {
        let t = k as f64 * H;
        self.exchange();
        self.plant.do_step(t);
        self.ctrl.do_step(t);
    }
}

fn closed_loop(c: &mut Criterion) {
    for (name, params) in [
        ("Case 1", ControllerParams::case1()),
        ("Case 2", ControllerParams::case2()),
    ] {
        let edits = parameter_edits(&params);
        c.bench_function(
            &format!("C ABI closed loop 100 s, {name} (instantiate, 10,000 steps, free)"),
            |b| {
                b.iter(|| {
                    let mut l = Loop::new(&edits);
                    for k in 0..STEPS {
                        l.step(k);
                    }
                    black_box(l.u)
                })
            },
        );
    }

    // Each FMU's fmi2DoStep alone, timed one call at a time inside a running Case 1 loop
    // (the rest of the loop runs untimed; a new loop after 100 s).
    for (name, plant) in [("plant", true), ("controller", false)] {
        c.bench_function(
            &format!("C ABI {name} fmi2DoStep in the Case 1 loop"),
            |b| {
                let mut l = Loop::new(&[]);
                let mut k = 0;
                b.iter_custom(|iters| {
                    let mut total = std::time::Duration::ZERO;
                    for _ in 0..iters {
                        if k == STEPS {
                            l = Loop::new(&[]);
                            k = 0;
                        }
                        let t = k as f64 * H;
                        l.exchange();
                        let (timed, other) = if plant {
                            (&l.plant, &l.ctrl)
                        } else {
                            (&l.ctrl, &l.plant)
                        };
                        let start = std::time::Instant::now();
                        timed.do_step(t);
                        total += start.elapsed();
                        other.do_step(t);
                        k += 1;
                    }
                    total
                })
            },
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = closed_loop
}
criterion_main!(benches);
