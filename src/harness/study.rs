//! Diagnostic sweeps of the closed loop behind the working `r5` (the printed second filter cannot
//! follow `tau_c`): the gain table, the noise budget of `tau_c` and time traces. Ignored tests only; release mode.
use super::closed_loop::run;
use crate::controller::Controller;
use crate::controller::ControllerParams;
use crate::controller::reference::{eta_d, tracking_error};
use crate::plant::{Plant, PlantParams};

/// The default plant with noise seed `seed`, and a controller with `p`.
fn start(p: &ControllerParams, seed: i32) -> (Plant, Controller) {
    let pp = PlantParams {
        seed,
        ..PlantParams::default()
    };
    (Plant::new(&pp), Controller::new(p).unwrap())
}

fn trace(p: &ControllerParams, seed: i32, t_end: f64, every: usize) {
    let (mut plant, mut c) = start(p, seed);
    let h = 0.01;
    let n = (t_end / h) as usize;
    for k in 0..=n {
        let t = k as f64 * h;
        let (em, nm) = plant.measured();
        let o = c.outputs(t, &em, &nm);
        let e = tracking_error(&plant.eta(), &eta_d(t).0);
        let us = plant.u_s(&o.u);
        if k % every == 0 {
            let s = c.state();
            println!(
                "t {t:5.2} e/rho {:6.2} {:6.2} {:6.2} {:6.2} {:6.2} {:6.2} | tc {:7.0} {:7.0} {:7.0} {:6.0} | tac {:7.0} {:7.0} {:7.0} {:6.0} | dh {:6.0} {:6.0} {:6.0} {:6.0} | B {:6.2} {:6.2} {:6.2} A {:6.3} {:6.3} {:6.3} | us {:4.0} {:4.0} {:4.0} {:4.0} {:4.0} {:4.0} {:4.0} {:4.0}| nu {:5.2} {:5.2} {:5.2} {:5.2} af {:5.2} {:5.2} {:5.2} {:5.2}",
                e[0] / o.rho,
                e[1] / o.rho,
                e[2] / o.rho,
                e[3] / o.rho,
                e[4] / o.rho,
                e[5] / o.rho,
                o.tau_c[0],
                o.tau_c[1],
                o.tau_c[2],
                o.tau_c[5],
                o.tau_ac[0],
                o.tau_ac[1],
                o.tau_ac[2],
                o.tau_ac[5],
                o.d_hat[0],
                o.d_hat[1],
                o.d_hat[2],
                o.d_hat[5],
                s.comp_b[0],
                s.comp_b[1],
                s.comp_b[2],
                s.comp_a[0],
                s.comp_a[1],
                s.comp_a[2],
                us[0],
                us[1],
                us[2],
                us[3],
                us[4],
                us[5],
                us[6],
                us[7],
                plant.nu()[0],
                plant.nu()[1],
                plant.nu()[2],
                plant.nu()[5],
                s.filter1.x[0],
                s.filter1.x[1],
                s.filter1.x[2],
                s.filter1.x[5],
            );
        }
        if k == n {
            break;
        }
        plant.do_step(t, h, &o.u);
        c.do_step(t, h, &em, &nm).unwrap();
    }
}

/// One line per configuration: margin mean/worst over seeds, exits, SCIS, SSCS (means).
pub fn sweep_line(name: &str, p: &ControllerParams, seeds: std::ops::RangeInclusive<i32>) {
    let (mut sum_r, mut worst, mut exits, mut scis, mut sscs, mut n) =
        (0.0, 0.0f64, 0, 0.0, 0.0, 0.0);
    let mut first: Option<f64> = None;
    let mut worst_axis = 0;
    for seed in seeds {
        let pp = PlantParams {
            seed,
            ..PlantParams::default()
        };
        let tr = run(&pp, p, 100.0, 0.01).unwrap();
        let m = &tr.metrics;
        sum_r += m.max_ratio;
        if m.max_ratio > worst {
            worst = m.max_ratio;
            worst_axis = m
                .max_ratio_axis
                .iter()
                .enumerate()
                .fold((0, 0.0), |a, (i, &r)| if r > a.1 { (i + 1, r) } else { a })
                .0;
        }
        if let Some(t) = m.first_exit {
            exits += 1;
            first = Some(first.map_or(t, |f: f64| f.min(t)));
        }
        scis += m.scis.iter().sum::<f64>();
        sscs += m.sscs;
        n += 1.0;
    }
    println!(
        "{name:44} max|e|/rho mean {:7.3} worst {:7.3} (axis {worst_axis}) exits {exits:2}/{n} first {:>7} SCIS {:9.0} SSCS {:6.2}e7",
        sum_r / n,
        worst,
        first.map_or("-".into(), |t| format!("{t:.2}")),
        scis / n,
        sscs / n / 1e7
    );
}

/// The first 3 s of the printed configuration: `CASE=2` for Case 2.
#[test]
#[ignore]
fn trace_printed() {
    let which = std::env::var("CASE").unwrap_or("1".into());
    let p = if which == "1" {
        ControllerParams::printed_case1()
    } else {
        ControllerParams::printed_case2()
    };
    trace(&p, 1, 3.0, 10);
}

/// Total variation (sum of |delta| every 10 ms) of each part of tau_c, summed over axes.
fn noise_budget(p: &ControllerParams, seed: i32) {
    let (mut plant, mut c) = start(p, seed);
    let h = 0.01;
    let mut prev: Option<[crate::marine::Vector6; 6]> = None;
    let mut tv = [[0.0f64; 6]; 6];
    let (mut tv_c, mut tv_ac) = ([0.0f64; 6], [0.0f64; 6]);
    let mut prev_o: Option<(crate::marine::Vector6, crate::marine::Vector6)> = None;
    for k in 0..10_000 {
        let t = k as f64 * h;
        let (em, nm) = plant.measured();
        let o = c.outputs(t, &em, &nm);
        let terms = c.tau_terms(t, &em, &nm);
        if let (Some(pr), true) = (prev, t > 5.0) {
            for j in 0..6 {
                for i in 0..6 {
                    tv[j][i] += (terms[j][i] - pr[j][i]).abs();
                }
            }
            let (pc, pa) = prev_o.unwrap();
            for i in 0..6 {
                tv_c[i] += (o.tau_c[i] - pc[i]).abs();
                tv_ac[i] += (o.tau_ac[i] - pa[i]).abs();
            }
        }
        prev = Some(terms);
        prev_o = Some((o.tau_c, o.tau_ac));
        plant.do_step(t, h, &o.u);
        c.do_step(t, h, &em, &nm).unwrap();
    }
    let names = [
        "-M J^T r2 z1",
        "-M k_tau zeta(z2)",
        "-M k2 sigma2",
        "M alpha_f_dot",
        "F",
        "-d_hat",
    ];
    for j in 0..6 {
        println!("{:20} {:?}", names[j], tv[j].map(|x| x.round()));
    }
    println!("{:20} {:?}", "tau_c", tv_c.map(|x| x.round()));
    println!("{:20} {:?}", "tau_ac", tv_ac.map(|x| x.round()));
}

fn cases() -> [(&'static str, ControllerParams); 2] {
    [
        ("C1", ControllerParams::case1()),
        ("C2", ControllerParams::case2()),
    ]
}

/// The report's table: `cargo test --release --lib harness::study::table -- --ignored --nocapture`
/// (`CASE=1` or `2` for one case; `SEEDS=n`, default 20).
#[test]
#[ignore]
fn table() {
    let n: i32 = std::env::var("SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let only = std::env::var("CASE").ok();
    let lim_fb = |p: ControllerParams, dz: bool| ControllerParams {
        filter2_magnitude_limit: true,
        thrust_feedback: true,
        feedback_dead_zone: dz,
        ..p
    };
    for (cn, work) in cases() {
        if only.as_deref().is_some_and(|c| !cn.ends_with(c)) {
            continue;
        }
        let printed = ControllerParams {
            r5: 1.0,
            r6: 10.0,
            ..work.clone()
        };
        let g = |r5: f64, r6: f64| ControllerParams {
            r5,
            r6,
            ..work.clone()
        };
        let lev = |r6: f64| g(1.5 * r6.sqrt(), r6);
        let rows: Vec<(&str, ControllerParams)> = vec![
            ("printed r5=1 r6=10", printed.clone()),
            ("printed +lim +fb(sat)", lim_fb(printed.clone(), false)),
            (
                "method 4 (both filters off)",
                ControllerParams {
                    method: 4,
                    ..work.clone()
                },
            ),
            (
                "filter 2 off",
                ControllerParams {
                    filter2_enabled: false,
                    ..work.clone()
                },
            ),
            ("r5=10 r6=100", g(10.0, 100.0)),
            (
                "r5=10 r6=100 +fb(dz+sat)",
                ControllerParams {
                    thrust_feedback: true,
                    feedback_dead_zone: true,
                    ..g(10.0, 100.0)
                },
            ),
            ("r5=14 r6=1900 (accel.-scaled)", g(14.0, 1900.0)),
            (
                "r5=14 r6=1900 +lim +fb(sat)",
                lim_fb(g(14.0, 1900.0), false),
            ),
            ("r5=10 r6=1000", g(10.0, 1000.0)),
            ("Levant r6=300", lev(300.0)),
            ("Levant r6=300 +lim +fb(dz+sat)", lim_fb(lev(300.0), true)),
            ("Levant r6=500 +lim +fb(dz+sat)", lim_fb(lev(500.0), true)),
            ("Levant r6=700", lev(700.0)),
            ("Levant r6=1000", lev(1000.0)),
            ("Levant r6=1000 +lim +fb(sat)", lim_fb(lev(1000.0), false)),
            ("DEFAULT (Levant r6=1500)", work.clone()),
            (
                "DEFAULT +lim",
                ControllerParams {
                    filter2_magnitude_limit: true,
                    ..work.clone()
                },
            ),
            (
                "DEFAULT +fb(sat)",
                ControllerParams {
                    thrust_feedback: true,
                    ..work.clone()
                },
            ),
            ("DEFAULT +lim +fb(sat)", lim_fb(work.clone(), false)),
            ("Levant r6=2000", lev(2000.0)),
        ];
        for (name, p) in rows {
            sweep_line(&format!("{cn} {name}"), &p, 1..=n);
        }
        sweep_line(&format!("{cn} DEFAULT seeds 21..=60"), &work, 21..=60);
    }
}

/// Where the noise in `tau_c` comes from: `cargo test --release --lib harness::study::budget -- --ignored --nocapture`.
#[test]
#[ignore]
fn budget() {
    for p in [
        ControllerParams {
            filter2_enabled: false,
            ..ControllerParams::case1()
        },
        ControllerParams::case1(),
    ] {
        let c = Controller::new(&p).unwrap();
        println!(
            "--- filter1 {} filter2 {} r6 {}",
            c.filter1_active(),
            c.filter2_active(),
            p.r6
        );
        noise_budget(&p, 1);
    }
}

#[test]
#[ignore]
/// A trace of the working configuration (`CASE`, `R6` with `r5 = 1.5 sqrt(R6)`, `TEND`).
fn trace_cfg() {
    let base = if std::env::var("CASE").as_deref() == Ok("1") {
        ControllerParams::case1()
    } else {
        ControllerParams::case2()
    };
    let r6: f64 = std::env::var("R6")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(base.r6);
    let p = ControllerParams {
        r5: 1.5 * r6.sqrt(),
        r6,
        ..base
    };
    let t_end: f64 = std::env::var("TEND")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(35.0);
    trace(&p, 1, t_end, 50);
}

/// Robustness of candidate defaults on seeds 21..=60 (`CASE` as in [`table`]).
#[test]
#[ignore]
fn robustness() {
    let only = std::env::var("CASE").ok();
    for (cn, work) in cases() {
        if only.as_deref().is_some_and(|c| !cn.ends_with(c)) {
            continue;
        }
        let lev = |r6: f64| ControllerParams {
            r5: 1.5 * r6.sqrt(),
            r6,
            ..work.clone()
        };
        for (name, p) in [
            ("Levant r6=1500", lev(1500.0)),
            ("Levant r6=2000", lev(2000.0)),
            (
                "Levant r6=1000 +lim +fb(sat)",
                ControllerParams {
                    filter2_magnitude_limit: true,
                    thrust_feedback: true,
                    ..work.clone()
                },
            ),
            (
                "Levant r6=1500 +lim +fb(sat)",
                ControllerParams {
                    filter2_magnitude_limit: true,
                    thrust_feedback: true,
                    ..lev(1500.0)
                },
            ),
        ] {
            sweep_line(&format!("{cn} {name} seeds 21..=60"), &p, 21..=60);
        }
    }
}

/// The comparison of Tables 1 and 2: SCIS (per thruster and total), SSCS and margin of methods 1..=4, both cases, means
/// over seeds 1..=SEEDS (default 20):
/// `cargo test --release --lib harness::study::methods -- --ignored --nocapture` (`NOISE=0`: measurement
/// noise off, to see how much of each method's SCIS the noise makes; `OBSERVER=0`: observer off).
#[test]
#[ignore]
fn methods() {
    let n: i32 = std::env::var("SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let noise = std::env::var("NOISE").as_deref() != Ok("0");
    let observer = std::env::var("OBSERVER").as_deref() != Ok("0");
    let names = ["proposed", "R28", "R31", "unfiltered"];
    for (cn, work) in cases() {
        let mut totals = [0.0f64; 4];
        let mut sscs_all = [0.0f64; 4];
        for method in 1..=4 {
            let p = ControllerParams {
                method,
                observer_enabled: observer,
                ..work.clone()
            };
            let (mut scis, mut sscs, mut sum_r, mut worst, mut exits) =
                ([0.0f64; 8], 0.0, 0.0, 0.0f64, 0);
            for seed in 1..=n {
                let tr = run(
                    &PlantParams {
                        seed,
                        noise_enabled: noise,
                        ..PlantParams::default()
                    },
                    &p,
                    100.0,
                    0.01,
                )
                .unwrap();
                let m = &tr.metrics;
                assert!(
                    tr.stopped.is_none(),
                    "{cn} method {method} seed {seed}: {:?}",
                    tr.stopped
                );
                for (s, x) in scis.iter_mut().zip(&m.scis) {
                    *s += x / n as f64;
                }
                sscs += m.sscs / n as f64;
                sum_r += m.max_ratio / n as f64;
                worst = worst.max(m.max_ratio);
                exits += m.first_exit.is_some() as i32;
            }
            let total: f64 = scis.iter().sum();
            totals[method as usize - 1] = total;
            sscs_all[method as usize - 1] = sscs;
            println!(
                "{cn} {:10} SCIS {:?} total {total:8.0} SSCS {:6.2}e7 max|e|/rho mean {sum_r:.3} worst {worst:.3} exits {exits}/{n}",
                names[method as usize - 1],
                scis.map(|x| x.round()),
                sscs / 1e7
            );
        }
        println!(
            "{cn} ratios to proposed: SCIS R28 {:.2} R31 {:.2} unfiltered {:.2}; SSCS R28 {:.2} R31 {:.2} unfiltered {:.2}",
            totals[1] / totals[0],
            totals[2] / totals[0],
            totals[3] / totals[0],
            sscs_all[1] / sscs_all[0],
            sscs_all[2] / sscs_all[0],
            sscs_all[3] / sscs_all[0]
        );
    }
}
