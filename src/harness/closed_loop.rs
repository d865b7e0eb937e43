//! The controller and the plant in one process, with the master algorithm of `docs/interface.md`:
//! at `t_k = k h` read the plant's measurements, get the controller's `u` for them, set it on
//! the plant, step both. Records the tracking error, the funnel and the thrust.
use crate::controller::Controller;
use crate::controller::ControllerParams;
use crate::controller::reference::{eta_d, tracking_error};
use crate::marine::odin::OdinParams;
use crate::marine::{Vector6, Vector8};
use crate::plant::{Plant, PlantParams};

/// A closed-loop run: one sample per communication point `t_k`, `k = 0..=N`.
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// `t_k`, s.
    pub t: Vec<f64>,
    /// True tracking error `eta - eta_d` (what the funnel constrains).
    pub e: Vec<Vector6>,
    /// The error the controller saw (from the noisy measurements).
    pub e_meas: Vec<Vector6>,
    /// `rho(t_k)`.
    pub rho: Vec<f64>,
    /// Commanded thrust `u`, N.
    pub u: Vec<Vector8>,
    /// Thrust after dead zone and saturation `u_s`, N.
    pub u_s: Vec<Vector8>,
    /// Summary.
    pub metrics: Metrics,
    /// Why the run stopped early (a controller error), with the time.
    pub stopped: Option<(f64, String)>,
}

/// Summary figures of a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Metrics {
    /// `max_k max_i |e_i| / rho` over `t_k >= 1 s` (true error; < 1 inside the funnel).
    pub max_ratio: f64,
    /// The same per axis.
    pub max_ratio_axis: [f64; 6],
    /// First `t_k` at which the true error is outside the funnel in some axis.
    pub first_exit: Option<f64>,
    /// Axis (1-based) of that first exit.
    pub first_exit_axis: Option<usize>,
    /// First time the controller reported `constraint_violated` (from measured errors).
    pub first_violation_reported: Option<f64>,
    /// `SCIS_i = sum_k |u_s,i[k] - u_s,i[k-1]|` per thruster (`docs/controller.md`: comparison metrics), N.
    pub scis: [f64; 8],
    /// `sum_k sum_i u_s,i[k]^2`, N^2 (Tables 1, 2 report it in 1e7 N^2).
    pub sscs: f64,
}

/// A guidance block: `[eta_d, eta_d_dot, eta_d_ddot]` at `t_k`, fed to the controller's
/// reference inputs (used with `reference = 2`).
pub type Guidance<'a> = &'a dyn Fn(f64) -> [Vector6; 3];

/// What the harness gives the controller besides its gains.
#[derive(Clone, Copy, Default)]
pub struct Setup<'a> {
    /// Fed to the reference inputs at every `t_k`; `None`: they stay 0. The recorded true
    /// error is taken against it (else against the paper's trajectory).
    pub guidance: Option<Guidance<'a>>,
    /// The controller's nominal model; `None`: the S1 set (the plant's default).
    pub nominal: Option<&'a OdinParams>,
}

/// Runs plant and controller from 0 to `t_end` with communication step `h`.
pub fn run(
    plant_params: &PlantParams,
    ctrl_params: &ControllerParams,
    t_end: f64,
    h: f64,
) -> Result<Trajectory, String> {
    run_with(plant_params, ctrl_params, Setup::default(), t_end, h)
}

/// [`run`] with a guidance block feeding the controller's reference inputs and a nominal model.
pub fn run_with(
    plant_params: &PlantParams,
    ctrl_params: &ControllerParams,
    setup: Setup,
    t_end: f64,
    h: f64,
) -> Result<Trajectory, String> {
    plant_params.validate()?;
    if !(h > 0.0 && t_end >= 0.0 && t_end.is_finite()) {
        return Err(format!("closed loop: t_end = {t_end}, h = {h}"));
    }
    let mut plant = Plant::new(plant_params);
    let mut ctrl = match setup.nominal {
        Some(n) => Controller::with_model(ctrl_params, n)?,
        None => Controller::new(ctrl_params)?,
    };
    let n = (t_end / h + 1e-9).floor() as usize;
    let mut tr = Trajectory {
        t: Vec::with_capacity(n + 1),
        e: Vec::with_capacity(n + 1),
        e_meas: Vec::with_capacity(n + 1),
        rho: Vec::with_capacity(n + 1),
        u: Vec::with_capacity(n + 1),
        u_s: Vec::with_capacity(n + 1),
        ..Default::default()
    };
    for k in 0..=n {
        let t = k as f64 * h;
        let (eta_m, nu_m) = plant.measured();
        let desired = match setup.guidance {
            Some(g) => {
                let [pos, vel, acc] = g(t);
                ctrl.set_reference(&pos, &vel, &acc);
                pos
            }
            None => eta_d(t).0,
        };
        let o = ctrl.outputs(t, &eta_m, &nu_m);
        tr.t.push(t);
        tr.e.push(tracking_error(&plant.eta(), &desired));
        tr.e_meas.push(o.e);
        tr.rho.push(o.rho);
        tr.u.push(o.u);
        tr.u_s.push(plant.u_s(&o.u));
        if o.constraint_violated && tr.metrics.first_violation_reported.is_none() {
            tr.metrics.first_violation_reported = Some(t);
        }
        if k == n {
            break;
        }
        plant.do_step(t, h, &o.u);
        if let Err(msg) = ctrl.do_step(t, h, &eta_m, &nu_m) {
            tr.stopped = Some((t, msg));
            break;
        }
    }
    tr.metrics = Metrics {
        first_violation_reported: tr.metrics.first_violation_reported,
        ..metrics(&tr)
    };
    Ok(tr)
}

/// The summary of a recorded run (all but `first_violation_reported`).
pub fn metrics(tr: &Trajectory) -> Metrics {
    let mut m = Metrics::default();
    for (k, (&t, e)) in tr.t.iter().zip(&tr.e).enumerate() {
        let rho = tr.rho[k];
        for i in 0..6 {
            let r = e[i].abs() / rho;
            if t >= 1.0 {
                m.max_ratio_axis[i] = m.max_ratio_axis[i].max(r);
            }
            if r >= 1.0 && m.first_exit.is_none() {
                (m.first_exit, m.first_exit_axis) = (Some(t), Some(i + 1));
            }
        }
        if k > 0 {
            for i in 0..8 {
                m.scis[i] += (tr.u_s[k][i] - tr.u_s[k - 1][i]).abs();
            }
        }
        m.sscs += tr.u_s[k].norm_squared();
    }
    m.max_ratio = m.max_ratio_axis.iter().cloned().fold(0.0, f64::max);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_run_is_finite_and_starts_inside_the_funnel() {
        let tr = run(
            &PlantParams::default(),
            &ControllerParams::case1(),
            2.0,
            0.01,
        )
        .unwrap();
        assert_eq!(tr.t.len(), 201);
        assert!(tr.stopped.is_none(), "{:?}", tr.stopped);
        assert!(tr.u.iter().all(|u| u.iter().all(|x| x.is_finite())));
        assert!(tr.e[0].amax() < tr.rho[0]);
        assert_eq!(tr.t[200], 2.0);
    }

    #[test]
    fn unfiltered_ablation_holds_the_funnel() {
        // Both command filters bypassed (method 4): the funnel holds on the default plant (noise,
        // current, fault on), as in the independent prototype (`docs/controller.md`: reproduction).
        for p in [ControllerParams::case1(), ControllerParams::case2()] {
            let tr = run(
                &PlantParams::default(),
                &ControllerParams { method: 4, ..p },
                20.0,
                0.01,
            )
            .unwrap();
            assert!(
                tr.stopped.is_none() && tr.metrics.first_exit.is_none(),
                "{:?}",
                tr.metrics
            );
            assert!(tr.metrics.max_ratio < 0.8, "{:?}", tr.metrics);
        }
    }

    /// The working defaults hold the funnel with margin: `max |e|/rho <= 0.9` after 1 s, over
    /// 100 s with noise, current and fault on. Seeds 1..=3 here; 1..=20 in
    /// [`defaults_hold_the_funnel_20_seeds`].
    fn defaults_hold(seeds: std::ops::RangeInclusive<i32>) {
        holds(1, seeds, 0.9);
    }

    #[test]
    fn defaults_hold_the_funnel() {
        defaults_hold(1..=3);
    }

    /// `cargo test --release --lib defaults_hold_the_funnel_20_seeds -- --ignored` (about 4 s).
    #[test]
    #[ignore]
    fn defaults_hold_the_funnel_20_seeds() {
        defaults_hold(1..=20);
    }

    /// `method` (1 proposed; the reconstructed comparison methods 2 R28, 3 R31) with the case
    /// gains holds the funnel: `max |e|/rho <= bound` after 1 s over 100 s, noise, current and
    /// fault on, no funnel exit reported.
    fn holds(method: i32, seeds: std::ops::RangeInclusive<i32>, bound: f64) {
        for p in [ControllerParams::case1(), ControllerParams::case2()] {
            let p = ControllerParams { method, ..p };
            for seed in seeds.clone() {
                let tr = run(
                    &PlantParams {
                        seed,
                        ..PlantParams::default()
                    },
                    &p,
                    100.0,
                    0.01,
                )
                .unwrap();
                let m = &tr.metrics;
                assert!(
                    tr.stopped.is_none() && m.first_exit.is_none(),
                    "method {method} seed {seed}: {m:?}"
                );
                assert!(
                    m.max_ratio <= bound,
                    "method {method} seed {seed}, rho_final {}: {m:?}",
                    p.rho_final
                );
                assert!(
                    m.first_violation_reported.is_none(),
                    "method {method} seed {seed}: {m:?}"
                );
            }
        }
    }

    #[test]
    fn r28_holds_the_funnel() {
        holds(2, 1..=3, 0.9);
    }

    #[test]
    fn r31_holds_the_funnel() {
        holds(3, 1..=3, 0.9);
    }

    /// `cargo test --release --lib comparison_methods_hold_the_funnel_20_seeds -- --ignored`.
    /// Bound 1 (inside the funnel): R28 reaches 0.906 on one Case 2 seed of 20.
    #[test]
    #[ignore]
    fn comparison_methods_hold_the_funnel_20_seeds() {
        holds(2, 1..=20, 1.0);
        holds(3, 1..=20, 0.9);
    }

    #[test]
    fn printed_gains_leave_the_funnel_with_finite_outputs() {
        // The paper's r5 = 1, r6 = 10: tau_ac cannot follow tau_c, the heave overshoots out of
        // the funnel within 2 s. The controller keeps running: finite, flagged.
        for p in [
            ControllerParams::printed_case1(),
            ControllerParams::printed_case2(),
        ] {
            let tr = run(&PlantParams::default(), &p, 6.0, 0.01).unwrap();
            let m = &tr.metrics;
            assert!(tr.stopped.is_none(), "{:?}", tr.stopped);
            assert!(m.first_exit.is_some_and(|t| t < 3.0), "{m:?}");
            assert!(m.first_violation_reported.is_some_and(|t| t < 3.0), "{m:?}");
            assert!(tr.u.iter().all(|u| u.iter().all(|x| x.is_finite())));
        }
    }

    /// The paper's trajectory as a guidance block.
    fn paper(t: f64) -> [Vector6; 3] {
        let (pos, vel) = eta_d(t);
        [pos, vel, crate::controller::reference::eta_d_ddot(t)]
    }

    /// Largest difference between two runs in `e`, the measured `e`, `u` and `rho`.
    fn max_difference(a: &Trajectory, b: &Trajectory) -> f64 {
        assert_eq!(a.t.len(), b.t.len());
        let mut d = 0.0f64;
        for k in 0..a.t.len() {
            d = d
                .max((a.e[k] - b.e[k]).amax())
                .max((a.e_meas[k] - b.e_meas[k]).amax())
                .max((a.u[k] - b.u[k]).amax())
                .max((a.rho[k] - b.rho[k]).abs());
        }
        d
    }

    /// `reference = 2` fed the paper's trajectory against `reference = 1`, Case 1, 100 s,
    /// noise, current and fault on. The internal reference is evaluated at every inner-step
    /// time; the inputs are sampled at the communication points only, so the two are the same
    /// function of time when the communication step is the inner step (1 ms): then the runs
    /// agree bitwise (asserted to 1e-12). At the usual 10 ms the first-order hold leaves a
    /// difference of `O(h^2)` in the reference.
    fn external_matches_internal(method: i32) -> f64 {
        let internal = ControllerParams {
            method,
            ..ControllerParams::case1()
        };
        let external = ControllerParams {
            reference: 2,
            ..internal.clone()
        };
        let h = internal.inner_step;
        let plant = PlantParams::default();
        let a = run(&plant, &internal, 100.0, h).unwrap();
        let setup = Setup {
            guidance: Some(&paper),
            ..Setup::default()
        };
        let b = run_with(&plant, &external, setup, 100.0, h).unwrap();
        assert!(
            a.stopped.is_none() && a.metrics.first_exit.is_none(),
            "{:?}",
            a.metrics
        );
        assert_eq!(a.t.len(), 100_001);
        let d = max_difference(&a, &b);
        println!("method {method}: internal vs external reference at 1 ms: {d:e}");
        d
    }

    #[test]
    fn external_paper_reference_gives_the_internal_closed_loop() {
        let d = external_matches_internal(1);
        assert!(d <= 1e-12, "method 1: {d:e}");
    }

    /// Methods 2, 3, 4 (`cargo test --release --lib external_paper_reference_all_methods --
    /// --ignored`, about a minute).
    #[test]
    #[ignore]
    fn external_paper_reference_all_methods() {
        for method in 2..=4 {
            let d = external_matches_internal(method);
            assert!(d <= 1e-12, "method {method}: {d:e}");
        }
    }

    /// At the usual 10 ms communication step the inputs' first-order hold follows the
    /// internal reference to `O(h^2)` inside each step; the closed loops stay close (not
    /// equal: the loop amplifies the difference).
    #[test]
    fn external_paper_reference_at_10_ms_is_close() {
        let internal = ControllerParams::case1();
        let external = ControllerParams {
            reference: 2,
            ..internal.clone()
        };
        let plant = PlantParams::default();
        let a = run(&plant, &internal, 100.0, 0.01).unwrap();
        let setup = Setup {
            guidance: Some(&paper),
            ..Setup::default()
        };
        let b = run_with(&plant, &external, setup, 100.0, 0.01).unwrap();
        let d: f64 = (0..a.t.len())
            .map(|k| (a.e[k] - b.e[k]).amax())
            .fold(0.0, f64::max);
        let ratios = (a.metrics.max_ratio, b.metrics.max_ratio);
        println!(
            "10 ms, first-order hold: max |e_internal - e_external| = {d:e}, margins {ratios:?}"
        );
        assert!(
            b.stopped.is_none() && b.metrics.first_exit.is_none(),
            "{:?}",
            b.metrics
        );
        // A reference difference of at most h^2/2 |eta_d_ddot| = 3.4e-6 m per step, grown by the
        // noisy, sign-driven loop to 9.7e-3 (in attitude, rad; 1.4e-3 m in position) of
        // rho_final = 0.5.
        assert!(d < 0.02, "{d:e}");
        assert!((ratios.0 - ratios.1).abs() < 0.05, "{ratios:?}");
    }

    /// `reference = 2` with a constant set-point (the start position, level, facing north):
    /// station keeping under noise, current and the T2 fault, inside the funnel, converged.
    #[test]
    fn constant_set_point_holds_station() {
        let target = Vector6::new(1.0, 1.0, -1.0, 0.0, 0.0, 0.0);
        let hold = |_t: f64| [target, Vector6::zeros(), Vector6::zeros()];
        for base in [ControllerParams::case1(), ControllerParams::case2()] {
            let p = ControllerParams {
                reference: 2,
                ..base
            };
            let setup = Setup {
                guidance: Some(&hold),
                ..Setup::default()
            };
            let tr = run_with(&PlantParams::default(), &p, setup, 100.0, 0.01).unwrap();
            let m = &tr.metrics;
            assert!(tr.stopped.is_none() && m.first_exit.is_none(), "{m:?}");
            assert!(m.first_violation_reported.is_none(), "{m:?}");
            assert!(m.max_ratio <= 0.9, "{m:?}");
            let last = tr.t.len() - 1;
            for k in last - 2000..=last {
                assert!(
                    tr.e[k].amax() < p.rho_final,
                    "t = {}: e = {:?}",
                    tr.t[k],
                    tr.e[k]
                );
            }
        }
    }

    /// The controller's nominal model is its own: `m` +20 % in the controller only changes the
    /// closed loop (model mismatch); `m` +20 % in both holds the funnel (Case 1, 100 s, noise,
    /// current and fault on).
    #[test]
    fn nominal_model_is_a_parameter() {
        let s1 = OdinParams::default();
        let heavy = OdinParams {
            m: 1.2 * s1.m,
            ..s1.clone()
        };
        let p = ControllerParams::case1();
        let plant = PlantParams::default();
        let base = run(&plant, &p, 100.0, 0.01).unwrap();
        let same = Setup {
            nominal: Some(&s1),
            ..Setup::default()
        };
        let explicit = run_with(&plant, &p, same, 100.0, 0.01).unwrap();
        assert_eq!(max_difference(&base, &explicit), 0.0);
        let setup = Setup {
            nominal: Some(&heavy),
            ..Setup::default()
        };
        let mismatch = run_with(&plant, &p, setup, 100.0, 0.01).unwrap();
        let d = max_difference(&base, &mismatch);
        assert!(d > 1e-3, "{d:e}");
        let heavy_plant = PlantParams {
            odin: heavy.clone(),
            ..PlantParams::default()
        };
        let matched = run_with(&heavy_plant, &p, setup, 100.0, 0.01).unwrap();
        let m = &matched.metrics;
        println!("mismatch: {:?}\nmatched: {m:?}", mismatch.metrics);
        assert!(matched.stopped.is_none() && m.first_exit.is_none(), "{m:?}");
        assert!(m.first_violation_reported.is_none(), "{m:?}");
        assert!(m.max_ratio <= 0.9, "{m:?}");
    }

    /// The numbers of the report: `cargo test --release --lib closed_loop::tests::report --
    /// --ignored --nocapture`.
    #[test]
    #[ignore]
    fn report() {
        let variants: Vec<(&str, ControllerParams)> = vec![
            ("case 1 printed", ControllerParams::case1()),
            ("case 2 printed", ControllerParams::case2()),
            (
                "case 1 method 4",
                ControllerParams {
                    method: 4,
                    ..ControllerParams::case1()
                },
            ),
            (
                "case 2 method 4",
                ControllerParams {
                    method: 4,
                    ..ControllerParams::case2()
                },
            ),
            (
                "case 1 inner 1e-4",
                ControllerParams {
                    inner_step: 1e-4,
                    ..ControllerParams::case1()
                },
            ),
            (
                "case 1 filter2 off",
                ControllerParams {
                    filter2_enabled: false,
                    ..ControllerParams::case1()
                },
            ),
            (
                "case 2 filter2 off",
                ControllerParams {
                    filter2_enabled: false,
                    ..ControllerParams::case2()
                },
            ),
            (
                "case 1 filter1 off",
                ControllerParams {
                    filter1_enabled: false,
                    ..ControllerParams::case1()
                },
            ),
            (
                "case 1 r5=10 r6=100",
                ControllerParams {
                    r5: 10.0,
                    r6: 100.0,
                    ..ControllerParams::case1()
                },
            ),
        ];
        for (name, p) in variants {
            let tr = run(&PlantParams::default(), &p, 100.0, 0.01).unwrap();
            let m = &tr.metrics;
            let margin = if m.first_exit.is_none() {
                format!("margin {:.3}", 1.0 - m.max_ratio)
            } else {
                "exits".into()
            };
            println!(
                "{name}: {margin}, max|e|/rho (t>=1) {:.3} per axis {:?}, first exit {:?} (axis {:?}), reported {:?}, SCIS {:.0}, SSCS {:.2}e7, stopped {:?}",
                m.max_ratio,
                m.max_ratio_axis.map(|r| (r * 1000.0).round() / 1000.0),
                m.first_exit.map(|t| format!("{t:.2} s")),
                m.first_exit_axis,
                m.first_violation_reported.map(|t| format!("{t:.2} s")),
                m.scis.iter().sum::<f64>(),
                m.sscs / 1e7,
                tr.stopped.as_ref().map(|s| s.0)
            );
        }
    }
}
