//! The cost of one plant `doStep` through FMI 3.0 beside FMI 2.0 (criterion): the same library,
//! the same instance state (after 1 s of constant thrust), `fmi2DoStep` against `fmi3DoStep`,
//! each followed by one read of `eta` and one write of `u` as a master's step has them.
use criterion::{Criterion, criterion_group, criterion_main};
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::types::CallbackFunctions;
use odin_fmu::fmi3::exports::*;
use odin_fmu::{fmi2Instantiate, fmi3InstantiateCoSimulation, model};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const U: [f64; 8] = [30.0, -30.0, 30.0, -30.0, 5.0, 5.0, -5.0, -5.0];

fn bench(c: &mut Criterion) {
    let info = model("OdinAuv").unwrap();
    let token = CString::new(info.guid).unwrap();
    let eta: Vec<u32> = (8..14).collect();
    let u: Vec<u32> = (0..8).collect();
    let mut out = [0.0; 6];
    let mut g = c.benchmark_group("plant doStep + get eta + set u");
    g.sample_size(30);

    let functions = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    let c2 = unsafe { fmi2Instantiate(c"p".as_ptr(), 1, token.as_ptr(), null(), &functions, 0, 0) };
    unsafe {
        fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c2);
        fmi2ExitInitializationMode(c2);
    }
    let mut t2 = 0.0;
    g.bench_function("FMI 2.0", |b| {
        b.iter(|| unsafe {
            fmi2SetReal(c2, u.as_ptr(), 8, U.as_ptr());
            fmi2DoStep(c2, t2, 0.01, 1);
            t2 += 0.01;
            fmi2GetReal(c2, eta.as_ptr(), 6, out.as_mut_ptr());
        })
    });
    unsafe { fmi2FreeInstance(c2) };

    let c3 = unsafe {
        fmi3InstantiateCoSimulation(
            c"p".as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            null(),
        )
    };
    unsafe {
        fmi3EnterInitializationMode(c3, 0, 0.0, 0.0, 0, 0.0);
        fmi3ExitInitializationMode(c3);
    }
    let (mut a, mut bb, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
    let mut t3 = 0.0;
    let u3 = [0u32]; // `u` is one array variable in FMI 3.0
    g.bench_function("FMI 3.0", |b| {
        b.iter(|| unsafe {
            fmi3SetFloat64(c3, u3.as_ptr(), 1, U.as_ptr(), 8);
            fmi3DoStep(c3, t3, 0.01, 1, &mut a, &mut bb, &mut e, &mut last);
            t3 += 0.01;
            fmi3GetFloat64(c3, eta.as_ptr(), 6, out.as_mut_ptr(), 6);
        })
    });
    unsafe { fmi3FreeInstance(c3) };
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
