//! Benchmarks (criterion) of the closed loop as a host sees it: both FMUs instantiated through
//! the exported `fmi2*` functions with their GUIDs, Case 1 and Case 2 of the controller set by
//! name through `fmi2SetReal` in initialization mode, and 100 s at `h = 0.01` wired as
//! `python/tests/native/host.c` wires it: the controller reads the plant's `eta_meas`, `nu_meas`, the
//! plant reads the controller's `u[1..8]`, then each does its `fmi2DoStep`. All disturbances on
//! (the plant's defaults). Also one plant and one controller `fmi2DoStep` inside that loop.
use criterion::{Criterion, criterion_group, criterion_main};
use odin_fmu::controller::ControllerParams;
use std::hint::black_box;

#[path = "host/mod.rs"]
mod host;
use host::{H, Loop, STEPS, parameter_edits};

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
