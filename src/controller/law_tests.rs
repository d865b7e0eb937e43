//! Tests of [`super::Controller`]: seeding, consistency, the funnel flag, snapshots, switches.
use super::super::reference::eta_d;
use super::super::snapshot::ControllerSnapshot;
use super::*;
use crate::marine::jacobian;
use approx::assert_relative_eq;

/// The paper's initial state (`docs/model.md`): `eta(0)`, `nu(0) = J^-1 eta_dot(0)`.
fn initial() -> (Vector6, Vector6) {
    use std::f64::consts::PI;
    let eta = Vector6::new(1.0, 1.0, -1.0, PI / 18.0, PI / 18.0, PI / 9.0);
    let nu = jacobian_inverse(&eta) * Vector6::new(0.04, 0.04, 0.04, 0.02, 0.02, 0.02);
    (eta, nu)
}

fn finite_outputs(o: &Outputs) -> bool {
    let v = [&o.eta_d, &o.e, &o.sigma_r, &o.tau_c, &o.tau_ac, &o.d_hat];
    o.u.iter().all(|x| x.is_finite())
        && o.rho.is_finite()
        && v.iter().all(|x| x.iter().all(|y| y.is_finite()))
}

#[test]
fn allocation_is_a_right_inverse() {
    let c = Controller::new(&ControllerParams::case1()).unwrap();
    assert_relative_eq!(
        c.model.e * c.model.e_pinv,
        Matrix6::identity(),
        epsilon = 1e-12
    );
    let o = Controller::new(&ControllerParams::case1())
        .unwrap()
        .outputs(0.0, &initial().0, &initial().1);
    assert_relative_eq!(c.model.e * o.u, o.tau_ac, epsilon = 1e-9);
}

#[test]
fn seeding_before_the_first_step() {
    let (eta, nu) = initial();
    let mut c = Controller::new(&ControllerParams::case1()).unwrap();
    let o1 = c.outputs(0.0, &eta, &nu);
    assert!(finite_outputs(&o1) && !o1.constraint_violated);
    // Seeded: tau_ac = tau_c, alpha_f = alpha, w = 0, s0 = nu, A = B = 0.
    assert_eq!(o1.tau_ac, o1.tau_c);
    assert_eq!(c.state.observer.s0, <[f64; 6]>::from(nu));
    assert_eq!(c.state.filter1.w, [0.0; 6]);
    // Other inputs re-seed; the first ones again give the same outputs.
    let o2 = c.outputs(0.0, &(eta * 1.1), &nu);
    assert_ne!(o2.u, o1.u);
    assert_eq!(c.outputs(0.0, &eta, &nu), o1);
    assert_eq!(c.outputs(0.0, &eta, &nu), o1);
    // do_step from the unseeded state seeds from its own inputs.
    let mut fresh = Controller::new(&ControllerParams::case1()).unwrap();
    let mut used = c.clone();
    assert_eq!(fresh.do_step(0.0, 0.01, &eta, &nu), Ok(None));
    assert_eq!(used.do_step(0.0, 0.01, &eta, &nu), Ok(None));
    assert_eq!(fresh.state, used.state);
    // After a step the states move and are no longer re-seeded.
    let o3 = used.outputs(0.01, &eta, &nu);
    assert_eq!(used.outputs(0.01, &eta, &nu), o3);
    assert_ne!(o3.tau_ac, o3.tau_c);
    assert!(used.state.seeded);
}

#[test]
fn first_step_is_smooth() {
    // No start-up jump: u(0.01) is close to u(0) for the same inputs.
    // Bounds: the printed filter (r6 = 10) moves tau_ac by < 0.5 N in 10 ms; the working one
    // (r5 = 58.09) follows tau_c, which moves with t: bound 2.5 N (1 % of a thruster's
    // range; a seeding jump would be hundreds of N).
    let (eta, nu) = initial();
    for (p, bound) in [
        (ControllerParams::printed_case1(), 0.5),
        (ControllerParams::case1(), 2.5),
    ] {
        let mut c = Controller::new(&p).unwrap();
        let u0 = c.outputs(0.0, &eta, &nu).u;
        c.do_step(0.0, 0.01, &eta, &nu).unwrap();
        let u1 = c.outputs(0.01, &eta, &nu).u;
        assert!((u1 - u0).amax() < bound, "{u0} -> {u1}");
    }
}

#[test]
fn outside_the_funnel_is_finite_and_latched() {
    let (eta, nu) = initial();
    let mut c = Controller::new(&ControllerParams::case2()).unwrap();
    c.outputs(0.0, &eta, &nu);
    assert_eq!(c.do_step(0.0, 0.01, &eta, &nu), Ok(None));
    // x error 5 m > rho = 1.2: out.
    let far = eta + Vector6::new(5.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let o = c.outputs(0.01, &far, &nu);
    assert!(finite_outputs(&o) && o.constraint_violated, "{o:?}");
    let w = c.do_step(0.01, 0.01, &far, &nu).unwrap();
    assert!(w.as_deref().unwrap().contains("axis 1"), "{w:?}");
    // Back inside: still flagged, and no second warning.
    for k in 2..50 {
        let r = c.do_step(k as f64 * 0.01, 0.01, &eta, &nu);
        assert_eq!(r, Ok(None), "step {k}");
        let o = c.outputs((k + 1) as f64 * 0.01, &eta, &nu);
        assert!(finite_outputs(&o) && o.constraint_violated);
    }
    // Far outside in every axis for a while: the controller keeps running with finite outputs
    // (the stiff compensator coupling is integrated implicitly).
    let worse = eta + Vector6::new(50.0, -50.0, 50.0, 3.0, -1.5, 3.0);
    for k in 50..550 {
        assert_eq!(
            c.do_step(k as f64 * 0.01, 0.01, &worse, &nu),
            Ok(None),
            "step {k}"
        );
        assert!(finite_outputs(&c.outputs(
            (k + 1) as f64 * 0.01,
            &worse,
            &nu
        )));
    }
    assert!(c.state.is_finite());
}

#[test]
fn errors_leave_the_state_unchanged() {
    let (eta, nu) = initial();
    let mut c = Controller::new(&ControllerParams::case1()).unwrap();
    c.do_step(0.0, 0.01, &eta, &nu).unwrap();
    let before = c.state;
    assert!(c.do_step(0.01, 0.0, &eta, &nu).is_err());
    assert!(c.do_step(0.01, f64::NAN, &eta, &nu).is_err());
    assert!(
        c.do_step(0.01, 0.01, &Vector6::repeat(f64::NAN), &nu)
            .is_err()
    );
    // Forces overflow: the states would become non-finite.
    assert!(
        c.do_step(0.01, 0.01, &eta, &Vector6::repeat(1e200))
            .is_err()
    );
    assert_eq!(c.state, before);
}

#[test]
fn shortened_last_inner_step() {
    let (eta, nu) = initial();
    let mut a = Controller::new(&ControllerParams::case1()).unwrap();
    let mut b = a.clone();
    a.do_step(0.0, 0.0025, &eta, &nu).unwrap();
    b.do_step(0.0, 0.001, &eta, &nu).unwrap();
    b.do_step(0.001, 0.001, &eta, &nu).unwrap();
    b.do_step(0.002, 0.0005, &eta, &nu).unwrap();
    let (sa, sb) = (a.state, b.state);
    for (x, y) in [
        (sa.filter1.x, sb.filter1.x),
        (sa.filter2.x, sb.filter2.x),
        (sa.comp_a, sb.comp_a),
        (sa.comp_b, sb.comp_b),
        (sa.observer.s1, sb.observer.s1),
    ] {
        assert_relative_eq!(
            Vector6::from(x),
            Vector6::from(y),
            epsilon = 1e-9,
            max_relative = 1e-9
        );
    }
}

/// `do_step` takes its first inner step from the evaluation `outputs` made at the same instant
/// for the same inputs and state: every method's states are bit for bit those of `do_step`
/// alone, also when `outputs` saw other inputs, another instant, or the step is shorter than
/// the inner step (then the rates' step differs and nothing is taken).
#[test]
fn do_step_after_outputs_is_bitwise_do_step_alone() {
    let bits = |c: &Controller| bincode::serialize(&c.state).unwrap();
    let (eta0, nu) = initial();
    for method in 1..=4 {
        let p = ControllerParams {
            method,
            ..ControllerParams::case1()
        };
        let (mut a, mut b) = (Controller::new(&p).unwrap(), Controller::new(&p).unwrap());
        let mut t = 0.0;
        for k in 0..40 {
            let eta = eta0 + Vector6::repeat(2e-3 * k as f64);
            let seen = if k % 4 == 3 { eta * 1.001 } else { eta };
            let t_seen = if k % 5 == 4 { t + 0.001 } else { t };
            let h = if k % 7 == 6 { 0.0005 } else { 0.01 };
            a.outputs(t_seen, &seen, &nu);
            a.do_step(t, h, &eta, &nu).unwrap();
            b.do_step(t, h, &eta, &nu).unwrap();
            assert_eq!(bits(&a), bits(&b), "method {method}, step {k}");
            t += h;
        }
        assert_eq!(a.outputs(t, &eta0, &nu), b.outputs(t, &eta0, &nu));
        // A reset forgets the evaluation.
        a.outputs(t, &eta0, &nu);
        a.reset();
        b.reset();
        a.do_step(t, 0.01, &eta0, &nu).unwrap();
        b.do_step(t, 0.01, &eta0, &nu).unwrap();
        assert_eq!(bits(&a), bits(&b), "method {method} after reset");
    }
}

#[test]
fn snapshot_round_trip_is_bitwise() {
    let (eta, nu) = initial();
    let mut c = Controller::new(&ControllerParams::case2()).unwrap();
    for k in 0..30 {
        c.do_step(k as f64 * 0.01, 0.01, &eta, &nu).unwrap();
    }
    let bytes = bincode::serialize(&c).unwrap();
    let mut d: Controller = bincode::deserialize(&bytes).unwrap();
    assert_eq!(d.state, c.state);
    assert_eq!(d.params, c.params);
    c.do_step(0.3, 0.01, &eta, &nu).unwrap();
    d.do_step(0.3, 0.01, &eta, &nu).unwrap();
    assert_eq!(c.outputs(0.31, &eta, &nu), d.outputs(0.31, &eta, &nu));
    // A snapshot with invalid parameters is refused.
    let mut snap = ControllerSnapshot::from(c.clone());
    snap.params.theta_t = 2.0;
    assert!(Controller::try_from(snap).unwrap_err().contains("theta_t"));
}

#[test]
fn switches() {
    let (eta, nu) = initial();
    assert!(
        Controller::new(&ControllerParams {
            method: 0,
            ..Default::default()
        })
        .is_err()
    );
    for p in [
        ControllerParams {
            method: 4,
            ..Default::default()
        },
        ControllerParams {
            filter2_enabled: false,
            ..Default::default()
        },
        ControllerParams {
            filter1_enabled: false,
            compensators_enabled: false,
            observer_enabled: false,
            ..Default::default()
        },
    ] {
        let mut c = Controller::new(&p).unwrap();
        for k in 0..20 {
            let t = k as f64 * 0.01;
            let o = c.outputs(t, &eta, &nu);
            assert!(finite_outputs(&o));
            if !c.filter2_active() {
                assert_eq!(o.tau_ac, o.tau_c);
            }
            if !p.observer_enabled {
                assert_eq!(o.d_hat, Vector6::zeros());
            }
            c.do_step(t, 0.01, &(eta + Vector6::repeat(0.01 * k as f64)), &nu)
                .unwrap();
        }
        if !p.compensators_enabled {
            assert_eq!((c.state.comp_a, c.state.comp_b), ([0.0; 6], [0.0; 6]));
        }
    }
}

/// Methods 2 and 3 (the reconstructed comparison methods): no filter or compensator moves, only
/// R28 adapts (and its `d_hat` is `M theta_hat`), only R31 runs the observer; `tau_ac = tau_c`;
/// R28's `alpha_dot` is the secant over the sample time; snapshots round-trip bitwise.
#[test]
fn comparison_methods_states_and_snapshots() {
    let (eta, nu) = initial();
    for method in [2, 3] {
        let p = ControllerParams {
            method,
            ..ControllerParams::case1()
        };
        let mut c = Controller::new(&p).unwrap();
        let s0 = c.outputs(0.0, &eta, &nu);
        assert!(finite_outputs(&s0));
        for k in 0..50 {
            let t = k as f64 * 0.01;
            let o = c.outputs(t, &eta, &nu);
            assert_eq!(o.tau_ac, o.tau_c);
            assert_relative_eq!(o.u, c.model.e_pinv * o.tau_c, epsilon = 1e-9);
            c.do_step(t, 0.01, &eta, &nu).unwrap();
        }
        let st = c.state;
        assert_eq!((st.comp_a, st.comp_b), ([0.0; 6], [0.0; 6]));
        let init = ControllerState::initial(&p);
        assert_eq!(
            (st.filter1.w, st.filter2.w),
            (init.filter1.w, init.filter2.w)
        );
        if method == 2 {
            assert!(st.adapt.iter().any(|&x| x != 0.0));
            assert_eq!(st.observer.s1, [0.0; 6]);
            assert_relative_eq!(
                c.outputs(0.5, &eta, &nu).d_hat,
                c.model.m * Vector6::from(st.adapt),
                epsilon = 1e-9
            );
            // alpha_dot = (alpha(t) - alpha(t_prev)) / (t - t_prev) from the kept alpha.
            let held = c.held(0.5, &eta, &nu);
            let ev = c.eval(&st, 0.5, &held, 0.001);
            let alpha_prev = Vector6::from(st.alpha_prev);
            assert_eq!(st.t_prev, 0.49);
            let expect_dot = (ev.alpha - alpha_prev) / (0.5 - 0.49);
            let z2 = nu - ev.alpha;
            let gs = {
                let e = ev.e;
                let (rho, _) = c.ppf.eval(0.5);
                Vector6::from_fn(|i, _| {
                    let x = c.dead_band.apply(e[i], rho);
                    x.g * x.s
                })
            };
            let tau = c.model.m
                * (-(held.j_tr_mul(&gs)) - p.k2 * z2 + expect_dot - Vector6::from(st.adapt))
                + held.f;
            assert_relative_eq!(ev.tau_c, tau, epsilon = 1e-9, max_relative = 1e-12);
        } else {
            assert_eq!(st.adapt, [0.0; 6]);
            assert!(st.observer.s1.iter().any(|&x| x != 0.0));
        }
        let bytes = bincode::serialize(&c).unwrap();
        let mut d: Controller = bincode::deserialize(&bytes).unwrap();
        assert_eq!(d.state, c.state);
        c.do_step(0.5, 0.01, &eta, &nu).unwrap();
        d.do_step(0.5, 0.01, &eta, &nu).unwrap();
        assert_eq!(c.outputs(0.51, &eta, &nu), d.outputs(0.51, &eta, &nu));
    }
}

/// R31's analytic `alpha_dot` (R31.7) equals the time derivative of its `alpha` along a smooth
/// path `eta(t)` with `nu = J^-1 eta_dot` (central differences of `alpha` in `t`).
#[test]
fn r31_alpha_dot_is_the_derivative_of_alpha() {
    let c = Controller::new(&ControllerParams {
        method: 3,
        ..ControllerParams::case1()
    })
    .unwrap();
    let path = |t: f64| {
        let (d, d_dot) = eta_d(t);
        let off = Vector6::new(0.4, -0.35, 0.3, 0.1, -0.12, 0.2);
        let eta = d + off * (1.0 + 0.2 * (0.7 * t).sin());
        let eta_dot = d_dot + off * 0.14 * (0.7 * t).cos();
        (eta, jacobian_inverse(&eta) * eta_dot)
    };
    let st = c.state;
    for &t in &[1.0, 7.3, 22.0, 38.0] {
        let alpha = |t: f64| {
            let (eta, nu) = path(t);
            c.eval(&st, t, &c.held(t, &eta, &nu), 0.001).alpha
        };
        let h = 1e-5;
        let fd = (alpha(t + h) - alpha(t - h)) / (2.0 * h);
        // alpha_dot from tau_c: M^-1 (tau_c - F) = -J^T beta - k2 z2 + alpha_dot - d_hat(= 0 here).
        let (eta, nu) = path(t);
        let held = c.held(t, &eta, &nu);
        let ev = c.eval(&st, t, &held, 0.001);
        let (rho, rho_dot) = c.ppf.eval(t);
        let beta = Vector6::from_fn(|i, _| {
            c.shrink
                .apply(ev.e[i], rho, rho_dot, c.ppf.second_derivative(t))
                .beta
        });
        let alpha_dot = c.model.m_inv * (ev.tau_c - held.f)
            + held.j_tr_mul(&beta)
            + c.params.k2 * (nu - ev.alpha);
        assert!(
            ev.sigma_r.iter().filter(|&&z| z != 0.0).count() >= 3,
            "{}",
            ev.sigma_r
        );
        assert_relative_eq!(alpha_dot, fd, epsilon = 1e-6, max_relative = 1e-5);
    }
}

#[test]
fn holds_the_funnel_on_the_nominal_model() {
    // The exact nominal model, no current, noise, limits or fault; filters bypassed (method 4),
    // so the law's algebra is tested alone: the error must stay inside the funnel. The same for
    // the comparison methods R28 (2) and R31 (3).
    for method in [4, 2, 3] {
        let md = OdinModel::new(&OdinParams::default());
        let (mut eta, mut nu) = initial();
        let mut c = Controller::new(&ControllerParams {
            method,
            ..ControllerParams::case2()
        })
        .unwrap();
        let (h, dt) = (0.01, 0.001);
        let mut worst = 0.0f64;
        for k in 0..6000 {
            let t = k as f64 * h;
            let o = c.outputs(t, &eta, &nu);
            worst = worst.max(o.e.amax() / o.rho);
            let tau = md.e * o.u;
            c.do_step(t, h, &eta, &nu).unwrap();
            for _ in 0..10 {
                let nu_dot = md.nu_dot(&eta, &nu, &nu, &tau);
                eta += dt * jacobian(&eta) * nu;
                nu += dt * nu_dot;
            }
        }
        assert!(
            worst < 1.0 && !c.state.constraint_violated,
            "method {method}: max |e|/rho = {worst}"
        );
    }
}

/// Release-mode cost of one `do_step` (h = 10 ms, 10 inner steps):
/// `cargo test --release --lib controller::law::tests::cost_of_do_step -- --ignored --nocapture`.
#[test]
#[ignore]
fn cost_of_do_step() {
    // Inputs on a path inside the funnel and outside the band (every term active), time moving on.
    let input = |t: f64| {
        let (eta_d, eta_d_dot) = eta_d(t);
        let eta =
            eta_d + Vector6::new(0.3, -0.3, 0.2, 0.1, -0.1, 0.1) * (1.0 + 0.1 * (3.0 * t).sin());
        (eta, jacobian_inverse(&eta) * eta_d_dot)
    };
    let n = 100_000;
    let inputs: Vec<_> = (0..n).map(|k| input(k as f64 * 0.01)).collect();
    for method in [1, 2, 3] {
        let mut c = Controller::new(&ControllerParams {
            method,
            ..ControllerParams::case1()
        })
        .unwrap();
        let start = std::time::Instant::now();
        for (k, (eta, nu)) in inputs.iter().enumerate() {
            let t = k as f64 * 0.01;
            assert_eq!(std::hint::black_box(c.do_step(t, 0.01, eta, nu)), Ok(None));
        }
        let per = start.elapsed().as_secs_f64() / n as f64;
        let start = std::time::Instant::now();
        for (k, (eta, nu)) in inputs.iter().enumerate() {
            std::hint::black_box(c.outputs(k as f64 * 0.01, std::hint::black_box(eta), nu));
        }
        let out = start.elapsed().as_secs_f64() / n as f64;
        println!(
            "method {method}: do_step: {:.2} us, outputs: {:.2} us",
            per * 1e6,
            out * 1e6
        );
    }
}
