//! The harness closed loops of every method, both cases and a set of switch and disturbance
//! variants, written as raw bits: one file per run in the given directory, for a digest of
//! each (`sha256sum DIR/*`) taken before and after a change that must leave the controller's
//! trajectories bitwise unchanged.
//!
//! ```sh
//! cargo run --release --example closed_loop_digest -- before/
//! sha256sum before/* > before.sha256
//! ```
//!
//! Each file holds, per communication point, `t`, the true and the measured error, `rho`, `u`
//! and `u_s` (little-endian f64), then the metrics and the reason a run stopped, if it did.
use odin_fmu::controller::ControllerParams;
use odin_fmu::harness::closed_loop::run;
use odin_fmu::plant::PlantParams;
use std::io::Write;

/// A named edit of the case's controller parameters and of the default plant.
type Variant = (&'static str, fn(&mut ControllerParams, &mut PlantParams));

const VARIANTS: &[Variant] = &[
    ("defaults-seed1", |_, _| {}),
    ("defaults-seed2", |_, pp| pp.seed = 2),
    ("quiet", |_, pp| {
        (pp.noise_enabled, pp.current_enabled, pp.fault_enabled) = (false, false, false)
    }),
    ("feedback", |p, _| {
        (
            p.thrust_feedback,
            p.feedback_dead_zone,
            p.filter2_magnitude_limit,
        ) = (true, true, true)
    }),
    ("switches-off", |p, _| {
        (p.observer_enabled, p.compensators_enabled) = (false, false)
    }),
    ("filters-off", |p, _| {
        (p.filter1_enabled, p.filter2_enabled) = (false, false)
    }),
];

fn main() {
    let dir = std::env::args().nth(1).expect("an output directory");
    std::fs::create_dir_all(&dir).unwrap();
    for (case, base) in [
        (1, ControllerParams::case1()),
        (2, ControllerParams::case2()),
    ] {
        for method in 1..=4 {
            for (name, edit) in VARIANTS {
                let mut p = ControllerParams {
                    method,
                    ..base.clone()
                };
                let mut pp = PlantParams::default();
                edit(&mut p, &mut pp);
                let tr = run(&pp, &p, 100.0, 0.01).unwrap();
                let mut bytes = Vec::new();
                let mut put = |x: f64| bytes.extend_from_slice(&x.to_le_bytes());
                for k in 0..tr.t.len() {
                    put(tr.t[k]);
                    tr.e[k].iter().for_each(|&x| put(x));
                    tr.e_meas[k].iter().for_each(|&x| put(x));
                    put(tr.rho[k]);
                    tr.u[k].iter().for_each(|&x| put(x));
                    tr.u_s[k].iter().for_each(|&x| put(x));
                }
                let m = &tr.metrics;
                m.scis.iter().for_each(|&x| put(x));
                put(m.sscs);
                put(m.max_ratio);
                let tail = format!("{:?} {:?}", m.first_exit, tr.stopped);
                bytes.extend_from_slice(tail.as_bytes());
                let file = format!("{dir}/case{case}-method{method}-{name}.bin");
                std::fs::File::create(&file)
                    .and_then(|mut f| f.write_all(&bytes))
                    .unwrap();
                println!(
                    "case {case} method {method} {name:15} SCIS {:9.0} SSCS {:7.3}e7 max|e|/rho {:.3}",
                    m.scis.iter().sum::<f64>(),
                    m.sscs / 1e7,
                    m.max_ratio
                );
            }
        }
    }
}
