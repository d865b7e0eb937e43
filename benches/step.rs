//! Benchmarks (criterion): one plant `fmi2DoStep` through the C API, 100 s of the plant
//! in-process, and (when the controller exists) its `fmi2DoStep` and the in-process closed loop.
use criterion::{Criterion, criterion_group, criterion_main};
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::types::CallbackFunctions;
use odin_fmu::fmi2Instantiate;
use odin_fmu::marine::Vector8;
use odin_fmu::model;
use odin_fmu::plant::{Plant, PlantParams};
use std::ffi::CString;
use std::hint::black_box;

/// An initialized instance of `identifier` with no logger.
fn instance(identifier: &str) -> (*mut std::ffi::c_void, Box<CallbackFunctions>) {
    let info = model(identifier).expect("model");
    let f = Box::new(CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    });
    let guid = CString::new(info.guid).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            c"bench".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &*f,
            0,
            0,
        );
        assert!(!c.is_null());
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        (c, f)
    }
}

fn plant(c: &mut Criterion) {
    let (inst, _f) = instance("OdinAuv");
    let mut k = 0u64;
    c.bench_function("plant fmi2DoStep (h = 10 ms, 10 RK4 steps)", |b| {
        b.iter(|| {
            let t = k as f64 * 0.01;
            k += 1;
            black_box(unsafe { fmi2DoStep(inst, t, 0.01, 1) })
        })
    });
    unsafe { fmi2FreeInstance(inst) };

    let u = Vector8::from_column_slice(&[60.0, -65.0, 40.0, -30.0, 20.0, -20.0, 25.0, -25.0]);
    c.bench_function("plant 100 s in-process (10,000 steps of 10 ms)", |b| {
        b.iter(|| {
            let mut sim = Plant::new(&PlantParams::default());
            for k in 0..10_000 {
                sim.do_step(k as f64 * 0.01, 0.01, &u);
                black_box(sim.measured());
            }
            black_box(sim.eta())
        })
    });
}

fn controller(c: &mut Criterion) {
    let (inst, _f) = instance("RegionTrackingController");
    let info = model("RegionTrackingController").unwrap();
    let vr = |n: &str| {
        odin_fmu::fmu::variables::find(&info.variables, n)
            .unwrap()
            .vr
    };
    let meas: Vec<u32> = (1..=6)
        .map(|i| vr(&format!("eta_meas[{i}]")))
        .chain((1..=6).map(|i| vr(&format!("nu_meas[{i}]"))))
        .collect();
    let u: Vec<u32> = (1..=8).map(|i| vr(&format!("u[{i}]"))).collect();
    let m0 = [
        1.0, 1.0, -1.0, 0.17, 0.17, 0.35, 0.04, 0.04, 0.04, 0.02, 0.02, 0.02,
    ];
    let mut out = [0.0; 8];
    let mut k = 0u64;
    c.bench_function("controller fmi2DoStep (h = 10 ms, 10 inner steps)", |b| {
        b.iter(|| {
            let t = k as f64 * 0.01;
            k += 1;
            unsafe { fmi2DoStep(inst, t, 0.01, 1) }
        })
    });
    c.bench_function("controller set inputs + get u + fmi2DoStep", |b| {
        b.iter(|| {
            let t = k as f64 * 0.01;
            k += 1;
            unsafe {
                fmi2SetReal(inst, meas.as_ptr(), 12, m0.as_ptr());
                fmi2GetReal(inst, u.as_ptr(), 8, out.as_mut_ptr());
                black_box(fmi2DoStep(inst, t, 0.01, 1))
            }
        })
    });
    unsafe { fmi2FreeInstance(inst) };
}

fn closed_loop(c: &mut Criterion) {
    use odin_fmu::controller::ControllerParams;
    use odin_fmu::harness::closed_loop;
    for (name, params) in [
        ("Case 1", ControllerParams::case1()),
        ("Case 2", ControllerParams::case2()),
    ] {
        c.bench_function(
            &format!("closed loop 100 s in-process, {name} (no FMI)"),
            |b| {
                b.iter(|| {
                    black_box(
                        closed_loop::run(&PlantParams::default(), &params, 100.0, 0.01)
                            .map(|t| t.metrics.sscs),
                    )
                })
            },
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = plant, controller, closed_loop
}
criterion_main!(benches);
