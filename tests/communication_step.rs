//! Communication steps of 5 ms and 20 ms against 10 ms: measurement noise
//! and current are the same whatever the step, and the closed loop agrees within measured bounds.
use odin_fmu::controller::ControllerParams;
use odin_fmu::harness::closed_loop;
use odin_fmu::marine::Vector8;
use odin_fmu::plant::environment::{Current, CurrentParams};
use odin_fmu::plant::{Plant, PlantParams};

/// `eta_meas - eta` at every 20 ms point of an open-loop run with communication step `h`.
fn noise_seen(h: f64) -> Vec<[f64; 6]> {
    let mut sim = Plant::new(&PlantParams::default());
    let n = (20.0 / h).round() as usize;
    let every = (0.02 / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..n {
        if k % every == 0 {
            let (eta_m, _) = sim.measured();
            let d = eta_m - sim.eta();
            out.push([d[0], d[1], d[2], d[3], d[4], d[5]]);
        }
        sim.do_step(k as f64 * h, h, &Vector8::zeros());
    }
    out
}

#[test]
fn measurement_noise_is_the_same_whatever_the_step() {
    let (a, b, c) = (noise_seen(0.005), noise_seen(0.01), noise_seen(0.02));
    // The noise sample is a function of time and seed only; what differs is the true state
    // it is added to, so compare to rounding of the sum.
    for (x, y) in a.iter().zip(&b).chain(c.iter().zip(&b)) {
        for i in 0..6 {
            assert!((x[i] - y[i]).abs() < 1e-12, "{x:?} vs {y:?}");
        }
    }
    assert_eq!(a.len(), b.len());
}

#[test]
fn current_is_the_same_whatever_the_step() {
    let p = CurrentParams::default();
    let visit = |h: f64| {
        let mut c = Current::new(&p, 7);
        (0..=(30.0 / h).round() as usize)
            .filter_map(|k| {
                let t = k as f64 * h;
                let v = c.at(&p, t);
                ((k as f64 * h / 0.02).fract().abs() < 1e-9
                    || (k as f64 * h / 0.02).fract() > 1.0 - 1e-9)
                    .then_some(v)
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(visit(0.005), visit(0.01));
    assert_eq!(visit(0.02), visit(0.01));
}

/// Worst difference of the true error between two runs at their common (20 ms) points.
fn worst_difference(a: &closed_loop::Trajectory, b: &closed_loop::Trajectory) -> [f64; 6] {
    let mut worst = [0.0f64; 6];
    for (i, ta) in a.t.iter().enumerate() {
        if let Some(j) = b.t.iter().position(|tb| (tb - ta).abs() < 1e-9) {
            for (ax, w) in worst.iter_mut().enumerate() {
                *w = w.max((a.e[i][ax] - b.e[j][ax]).abs());
            }
        }
    }
    worst
}

#[test]
fn closed_loop_agrees_across_communication_steps() {
    for (case, ctrl) in [
        (1, ControllerParams::case1()),
        (2, ControllerParams::case2()),
    ] {
        let plant = PlantParams::default();
        let run = |h| closed_loop::run(&plant, &ctrl, 100.0, h).expect("run");
        let (fine, base, coarse) = (run(0.005), run(0.01), run(0.02));
        for tr in [&fine, &base, &coarse] {
            assert!(
                tr.metrics.first_exit.is_none(),
                "case {case}: funnel held at every step size"
            );
        }
        let d_fine = worst_difference(&fine, &base);
        let d_coarse = worst_difference(&coarse, &base);
        eprintln!(
            "case {case}: max |e(5 ms) - e(10 ms)| = {d_fine:.4?}, max |e(20 ms) - e(10 ms)| = {d_coarse:.4?}"
        );
        // Stated bounds, from the measurement printed above (on the 2-core CI machine, seed 1:
        // at most 0.060 m and 0.099 rad over both cases). The path inside the band is driven
        // by noise, so the step changes it by a few centimetres, never the funnel.
        let bound = [0.08, 0.08, 0.08, 0.15, 0.15, 0.15];
        for ax in 0..6 {
            assert!(
                d_fine[ax] < bound[ax] && d_coarse[ax] < bound[ax],
                "case {case} axis {ax}: {d_fine:?} {d_coarse:?}"
            );
        }
    }
}
