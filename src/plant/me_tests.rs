//! Model Exchange against the CS plant: an RK4 at the CS solver step driven through the ME
//! methods, events handled where they fall due.
use super::*;
use crate::integrator::{self, inner_steps, rk4_step_stages};
use crate::plant::{CurrentParams, NoiseParams, PlantParams};

/// A thrust that changes every communication step and crosses the dead zone and saturation.
fn thrust(k: usize) -> Vector8 {
    Vector8::from_fn(|i, _| 120.0 * (0.013 * k as f64 + 0.7 * i as f64).sin())
}

/// The RK4 stages through the ME methods: time, states, derivatives.
struct MeStages<'a> {
    plant: &'a mut Plant,
    u: Vector8,
    times: [f64; 2],
}

impl integrator::Stages<12> for MeStages<'_> {
    fn stage(&mut self, i: usize, x: &State) -> State {
        self.plant
            .set_time(if i == 3 { self.times[1] } else { self.times[0] });
        self.plant.set_x(&x.as_slice().try_into().unwrap());
        State::from(self.plant.derivatives(&self.u))
    }
}

/// Event Mode if an event is due at the plant's time (or a hair ahead of it, as the CS
/// plant's sample index rounds); returns whether one was.
fn events(plant: &mut Plant, dt: f64) -> bool {
    let t = plant.time();
    let due = plant
        .next_event_time()
        .is_some_and(|te| te <= t + 1e-3 * dt);
    if due {
        plant.update_discrete().unwrap();
    }
    due
}

/// One communication step from `t` over `h` as an ME master would take it with RK4 at the
/// CS solver step: events at each step's start, `completedIntegratorStep` at its end.
fn me_step(plant: &mut Plant, t: f64, h: f64, u: &Vector8) {
    let (n, dt) = inner_steps(h, plant.params().solver_step);
    for k in 0..n {
        let tk = t + k as f64 * dt;
        plant.set_time(tk);
        events(plant, dt);
        let x = State::from_column_slice(plant.x());
        let k1 = State::from(plant.derivatives(u));
        let mut stages = MeStages {
            plant: &mut *plant,
            u: *u,
            times: [tk + 0.5 * dt, tk + dt],
        };
        let x1 = rk4_step_stages(&mut stages, &x, dt, k1);
        plant.set_x(&x1.as_slice().try_into().unwrap());
        plant.completed_integrator_step();
    }
}

/// Runs CS and ME side by side for `steps` communication steps of 10 ms; returns the largest
/// difference of the true states and of the measurements at the communication points.
fn compare(p: &PlantParams, steps: usize) -> (f64, f64) {
    let h = 0.01;
    let (mut cs, mut me) = (Plant::new(p), Plant::new(p));
    me.update_discrete().unwrap();
    let (mut dx, mut dm) = (0.0f64, 0.0f64);
    for k in 0..=steps {
        let t = k as f64 * h;
        me.set_time(t);
        events(&mut me, p.solver_step);
        let (eta_c, nu_c) = cs.measured();
        let (eta_m, nu_m) = me.measured_held();
        for (a, b) in cs.state().x.iter().zip(me.x()) {
            dx = dx.max((a - b).abs());
        }
        for (a, b) in eta_c.iter().chain(&nu_c).zip(eta_m.iter().chain(&nu_m)) {
            dm = dm.max((a - b).abs());
        }
        if k < steps {
            let u = thrust(k);
            cs.do_step(t, h, &u);
            me_step(&mut me, t, h, &u);
        }
    }
    (dx, dm)
}

#[test]
fn rk4_through_me_is_the_cs_plant_bitwise_with_the_fault_off() {
    for (current, noise) in [(true, true), (false, false), (true, false)] {
        let p = PlantParams {
            fault_enabled: false,
            current_enabled: current,
            noise_enabled: noise,
            ..Default::default()
        };
        assert_eq!(
            compare(&p, 3000),
            (0.0, 0.0),
            "current {current}, noise {noise}"
        );
    }
}

#[test]
fn with_the_fault_on_me_and_cs_differ_in_the_last_bits_only() {
    // 60 s: across the onset (20 s) and the end of the ramp (50 s). Measured: 3.6e-15 in
    // both (a few ulp of the positions).
    let (dx, dm) = compare(&PlantParams::default(), 6000);
    assert!(
        dx > 0.0,
        "the fault's table and k_f should differ somewhere"
    );
    assert!(
        dx < 1e-13 && dm < 1e-13,
        "state {dx:e}, measurements {dm:e}"
    );
}

#[test]
fn time_events_are_the_samples_and_the_fault_kinks() {
    let p = PlantParams::default();
    let mut me = Plant::new(&p);
    assert_eq!(me.update_discrete().unwrap(), Some(0.01));
    let quiet = PlantParams {
        current_enabled: false,
        noise_enabled: false,
        ..p.clone()
    };
    let mut q = Plant::new(&quiet);
    assert_eq!(q.update_discrete().unwrap(), Some(20.0));
    q.set_time(20.0);
    assert_eq!(q.update_discrete().unwrap(), Some(50.0));
    q.set_time(50.0);
    assert_eq!(q.update_discrete().unwrap(), None);
    let slow = PlantParams {
        noise: NoiseParams {
            sample_time: 0.03,
            ..p.noise.clone()
        },
        current: CurrentParams {
            sample_time: 0.02,
            ..p.current.clone()
        },
        ..quiet.clone()
    };
    let mut s = Plant::new(&PlantParams {
        current_enabled: true,
        noise_enabled: true,
        ..slow
    });
    let mut times = vec![];
    let mut t = s.update_discrete().unwrap();
    while let Some(te) = t.filter(|&te| te < 0.1) {
        times.push(te);
        s.set_time(te);
        t = s.update_discrete().unwrap();
    }
    let want = [0.02, 0.03, 0.04, 0.06, 0.08, 0.09];
    assert_eq!(times.len(), want.len(), "{times:?}");
    for (a, b) in times.iter().zip(want) {
        assert!((a - b).abs() < 1e-15, "{times:?}");
    }
}

#[test]
fn a_jump_of_more_samples_than_one_call_takes_is_refused_unchanged() {
    let mut me = Plant::new(&PlantParams::default());
    me.set_time(1e6);
    let before = me.state().clone();
    let err = me.update_discrete().unwrap_err();
    assert!(err.contains("current_sample_time"), "{err}");
    assert_eq!(me.state(), &before);
}

#[test]
fn the_held_processes_do_not_advance_between_events() {
    let mut me = Plant::new(&PlantParams::default());
    me.update_discrete().unwrap();
    let (eta0, _) = me.measured_held();
    let u = thrust(0);
    let xd = me.derivatives(&u);
    me.set_time(0.5);
    // Measurements: x plus the held noise; the derivative moves only with k_f (off at 0.5 s).
    assert_eq!(me.measured_held().0, eta0);
    assert_eq!(me.derivatives(&u), xd);
    me.update_discrete().unwrap();
    assert_ne!(me.measured_held().0, eta0);
}

#[test]
fn the_derivative_is_f_at_the_exact_attitude_away_from_the_anchor() {
    // Far from the anchor the stage attitude is within 2 eps of the exact one; with the
    // current off (no held rotation) the derivative is f's to rounding.
    let p = PlantParams {
        current_enabled: false,
        ..Default::default()
    };
    let mut me = Plant::new(&p);
    let mut x = *me.x();
    for (i, d) in [(3, 1e-3), (4, -2e-3), (5, 0.3)] {
        x[i] += d;
    }
    me.set_x(&x);
    let u = thrust(5);
    let got = State::from(me.derivatives(&u));
    let tau = me.model.e * me.u_s(&u);
    let want = dynamics::derivative(&me.model, &State::from(x), &tau, &Vector3::zeros());
    let err = (got - want).abs().max() / want.abs().max();
    assert!(err < 1e-14, "relative {err:e}");
}
