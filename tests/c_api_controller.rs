//! The C API of the RegionTrackingController FMU in-process: parameter checks, non-finite
//! inputs, the funnel flag, state round trips and reset.
mod common;
use common::*;
use odin_fmu::fmi2::exports::*;

const ETA0: [f64; 6] = [
    1.0,
    1.0,
    -1.0,
    0.17453292519943295,
    0.17453292519943295,
    0.3490658503988659,
];

fn ready() -> Host {
    let h = Host::new("RegionTrackingController");
    assert_eq!(h.init(|_| {}), OK, "{}", h.last_message());
    h
}

/// Steps the controller with a measurement that moves slowly towards the path; returns u.
fn run(h: &Host, k0: usize, steps: usize) -> Vec<Vec<f64>> {
    let meas: Vec<u32> = h
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(h.vrs("nu_meas", 6))
        .collect();
    let u = h.vrs("u", 8);
    (k0..k0 + steps)
        .map(|k| {
            let t = k as f64 * 0.01;
            let mut m = [0.0; 12];
            for i in 0..6 {
                m[i] = ETA0[i] * (1.0 - 0.2 * t / (1.0 + t)) + 0.01 * (7.0 * t + i as f64).sin();
                m[6 + i] = 0.02 * (3.0 * t + i as f64).cos();
            }
            assert_eq!(h.set_real(&meas, &m), OK);
            let (s, out) = h.get_real(&u);
            assert!(s <= WARNING);
            assert!(h.step(t, 0.01) <= WARNING, "{}", h.last_message());
            out
        })
        .collect()
}

/// Setting Real parameter `name` to `value` makes `fmi2ExitInitializationMode` fail with a
/// message that contains `needle`.
fn refused_at_exit_initialization(name: &str, value: f64, needle: &str) {
    let h = Host::new("RegionTrackingController");
    assert_eq!(
        h.init(|h| assert_eq!(h.set(name, value), OK)),
        ERROR,
        "{name} = {value}"
    );
    assert!(h.logged(needle), "{name}: {}", h.last_message());
}

#[test]
fn invalid_parameters_fail_at_exit_initialization_naming_them() {
    for (name, value, needle) in [
        ("theta_t", 1.0, "theta_t = 1"),
        ("theta_t", 0.0, "theta_t = 0"),
        ("rho_final", 0.0, "rho_final = 0"),
        ("rho_init", 0.4, "rho_init = 0.4"),
        ("q1", 3.0, "q1/q2"),
        ("delta", 1.5, "delta = 1.5"),
        ("k1", -1.0, "k1 = -1"),
        ("inner_step", 0.0, "inner_step = 0"),
    ] {
        refused_at_exit_initialization(name, value, needle);
    }
    let h = Host::new("RegionTrackingController");
    assert_eq!(
        h.init(|h| assert_eq!(h.set_integer("method", 9), OK)),
        ERROR
    );
    assert!(h.logged("method = 9"));
}

#[test]
fn non_finite_inputs_are_rejected_and_the_state_is_kept() {
    let h = ready();
    let before = run(&h, 0, 20);
    let mut snap: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut snap) }, OK);
    let outputs = h.all_reals();
    assert_eq!(h.set("nu_meas[3]", f64::NAN), ERROR);
    assert!(
        h.last_message().contains("nu_meas[3] = NaN"),
        "{}",
        h.last_message()
    );
    assert_eq!(h.all_reals(), outputs, "nothing already computed is lost");
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, snap) }, OK);
    let after = run(&h, 20, 20);
    let fresh = ready();
    assert_eq!(
        [before, after].concat(),
        run(&fresh, 0, 40),
        "the rejected call changed nothing"
    );
    unsafe { fmi2FreeFMUstate(h.c, &mut snap) };
}

#[test]
fn a_start_outside_the_funnel_is_reported_at_the_first_measurement() {
    let h = Host::new("RegionTrackingController");
    assert_eq!(h.init(|h| assert_eq!(h.set("rho_init", 0.8), OK)), OK);
    assert_eq!(h.set_real(&h.vrs("eta_meas", 6), &ETA0), OK);
    assert_eq!(h.step(0.0, 0.01), WARNING);
    assert!(
        h.logged("first measurement is outside the funnel"),
        "{}",
        h.last_message()
    );
    assert!(h.get_boolean("constraint_violated").1);
}

#[test]
fn far_outside_the_funnel_outputs_stay_finite_and_the_flag_latches() {
    let h = ready();
    let meas = h.vrs("eta_meas", 6);
    let mut warnings = 0;
    for k in 0..500 {
        let t = k as f64 * 0.01;
        let far = [50.0, -40.0, 30.0, 1.0, -1.0, 2.0];
        assert_eq!(h.set_real(&meas, if k < 10 { &ETA0 } else { &far }), OK);
        let s = h.step(t, 0.01);
        assert!(s <= WARNING, "t = {t}: {}", h.last_message());
        warnings += (s == WARNING) as usize;
        assert!(h.all_reals().iter().all(|x| x.is_finite()), "t = {t}");
    }
    assert_eq!(warnings, 1, "the funnel exit is logged once");
    assert!(h.get_boolean("constraint_violated").1);
    assert_eq!(h.set_real(&meas, &ETA0), OK);
    assert!(h.get_boolean("constraint_violated").1, "latched");
}

#[test]
fn state_round_trips_and_reset_are_bitwise() {
    let h = ready();
    run(&h, 0, 30);
    let mut snap: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut snap) }, OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, snap, &mut size) },
        OK
    );
    let mut bytes = vec![0 as std::ffi::c_char; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, snap, bytes.as_mut_ptr(), size) },
        OK
    );
    let first = run(&h, 30, 70);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, snap) }, OK);
    assert_eq!(run(&h, 30, 70), first);
    let other = Host::new("RegionTrackingController");
    let mut st: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut st) },
        OK,
        "{}",
        other.last_message()
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, st) }, OK);
    assert_eq!(run(&other, 30, 70), first);
    assert_eq!(unsafe { fmi2Reset(h.c) }, OK);
    assert_eq!(h.init(|_| {}), OK);
    let fresh = ready();
    assert_eq!(run(&h, 0, 50), run(&fresh, 0, 50));
    unsafe {
        fmi2FreeFMUstate(h.c, &mut snap);
        fmi2FreeFMUstate(other.c, &mut st);
    }
}

#[test]
fn outputs_depend_on_the_inputs_at_the_same_instant() {
    // Before the first step the filter states are seeded from the measurement just set, so u
    // follows it with no start-up jump (`docs/controller.md`: start-up).
    let h = ready();
    let meas = h.vrs("eta_meas", 6);
    let u = h.vrs("u", 8);
    assert_eq!(h.set_real(&meas, &ETA0), OK);
    let a = h.get_real(&u).1;
    let mut other = ETA0;
    other[2] = -0.5;
    assert_eq!(h.set_real(&meas, &other), OK);
    let b = h.get_real(&u).1;
    assert_ne!(a, b);
    assert_eq!(h.real("rho"), 1.5);
}

/// The Real outputs' value references.
fn output_vrs(h: &Host) -> Vec<u32> {
    h.info
        .variables
        .iter()
        .filter(|v| v.causality == odin_fmu::fmu::variables::Causality::Output)
        .filter(|v| v.start.type_name() == "Real")
        .map(|v| v.vr)
        .collect()
}

/// `reference = 2` fed the paper's trajectory through `eta_d_in`, `eta_d_dot_in`,
/// `eta_d_ddot_in` gives `reference = 1`'s outputs bitwise when the communication step is
/// the inner step (the internal reference is evaluated at each inner-step time, the inputs at
/// the communication points); with `reference = 1` the reference inputs are ignored.
#[test]
fn reference_inputs_carry_the_paper_trajectory_bitwise() {
    use odin_fmu::controller::reference::{eta_d, eta_d_ddot};
    let internal = ready();
    let external = Host::new("RegionTrackingController");
    assert_eq!(
        external.init(|h| assert_eq!(h.set_integer("reference", 2), OK)),
        OK
    );
    let meas: Vec<u32> = internal
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(internal.vrs("nu_meas", 6))
        .collect();
    let reference: Vec<u32> = ["eta_d_in", "eta_d_dot_in", "eta_d_ddot_in"]
        .iter()
        .flat_map(|b| internal.vrs(b, 6))
        .collect();
    let outputs = output_vrs(&internal);
    let h = 0.001;
    for k in 0..2000 {
        let t = k as f64 * h;
        let mut m = [0.0; 12];
        for i in 0..6 {
            m[i] = ETA0[i] * (1.0 - 0.2 * t / (1.0 + t)) + 0.01 * (7.0 * t + i as f64).sin();
            m[6 + i] = 0.02 * (3.0 * t + i as f64).cos();
        }
        let (pos, vel) = eta_d(t);
        let r: Vec<f64> = pos
            .iter()
            .chain(&vel)
            .chain(&eta_d_ddot(t))
            .copied()
            .collect();
        // reference = 1 ignores whatever is on the reference inputs.
        let junk: Vec<f64> = r.iter().map(|x| 3.0 * x + 1.0).collect();
        assert_eq!(internal.set_real(&reference, &junk), OK);
        assert_eq!(external.set_real(&reference, &r), OK);
        for host in [&internal, &external] {
            assert_eq!(host.set_real(&meas, &m), OK);
        }
        let (a, b) = (internal.get_real(&outputs), external.get_real(&outputs));
        assert!(a.0 <= WARNING && b.0 <= WARNING);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a.1), bits(&b.1), "t = {t}");
        for host in [&internal, &external] {
            assert!(host.step(t, h) <= WARNING, "{}", host.last_message());
        }
    }
    // With reference = 2 the eta_d output is the input.
    assert_eq!(external.set("eta_d_in[1]", 0.25), OK);
    assert_eq!(external.real("eta_d[1]"), 0.25);
    // Non-finite reference inputs are refused like the measurements.
    assert_eq!(external.set("eta_d_ddot_in[4]", f64::INFINITY), ERROR);
    assert!(
        external.last_message().contains("eta_d_ddot_in[4] = inf"),
        "{}",
        external.last_message()
    );
}

#[test]
fn reference_outside_its_range_fails_at_exit_initialization() {
    for bad in [0, 3] {
        let h = Host::new("RegionTrackingController");
        assert_eq!(
            h.init(|h| assert_eq!(h.set_integer("reference", bad), OK)),
            ERROR
        );
        assert!(
            h.logged(&format!("reference = {bad}")),
            "{}",
            h.last_message()
        );
    }
}

/// The controller's nominal-model parameters are the plant's vehicle parameters: the same
/// names, units, meanings, defaults (one list, `marine::odin::PARAMETERS`).
#[test]
fn nominal_model_parameters_are_the_plants_vehicle_parameters() {
    use odin_fmu::fmu::variables::{Causality, find};
    let plant = Host::new("OdinAuv");
    let ctrl = Host::new("RegionTrackingController");
    assert_eq!(odin_fmu::marine::odin::PARAMETERS.len(), 32);
    for (name, ..) in odin_fmu::marine::odin::PARAMETERS {
        let a = find(&plant.info.variables, name).unwrap();
        let b = find(&ctrl.info.variables, name).unwrap();
        assert_eq!(b.causality, Causality::Parameter);
        assert_eq!(
            (
                &a.unit,
                &a.start,
                &a.description,
                &a.causality,
                &a.variability
            ),
            (
                &b.unit,
                &b.start,
                &b.description,
                &b.causality,
                &b.variability
            ),
            "{name}"
        );
    }
}

#[test]
fn invalid_nominal_model_fails_at_exit_initialization_naming_it() {
    for (name, value, needle) in [
        ("m", -1.0, "m = -1"),
        ("I_y", 0.0, "I_y = 0"),
        ("X_udot", 1.0, "X_udot = 1"),
        ("N_rr", 2.0, "N_rr = 2"),
        ("B", -5.0, "B = -5"),
        ("R_z", 0.0, "R_z = 0"),
    ] {
        refused_at_exit_initialization(name, value, needle);
    }
}

/// A communication step of more than a million inner steps is an error naming `inner_step`,
/// the states kept: before, `fmi2DoStep(0, 1e6)` ran for most of an hour and
/// `inner_step = 1e-300` never returned.
#[test]
fn no_step_makes_a_call_hang() {
    for (inner, h_step) in [(0.001, 1e6), (1e-300, 0.01)] {
        let h = Host::new("RegionTrackingController");
        assert_eq!(h.init(|h| assert_eq!(h.set("inner_step", inner), OK)), OK);
        let before = h.all_reals();
        assert_eq!(
            h.step(0.0, h_step),
            ERROR,
            "inner_step {inner}, h = {h_step}"
        );
        assert!(
            h.logged("inner steps of inner_step") && h.logged("more than the 1e6 one call takes"),
            "{}",
            h.last_message()
        );
        assert_eq!(h.all_reals(), before, "nothing is lost");
    }
}

#[test]
fn observer_form_outside_its_range_fails_at_exit_initialization() {
    for bad in [-1, 4] {
        let h = Host::new("RegionTrackingController");
        assert_eq!(
            h.init(|h| assert_eq!(h.set_integer("observer_form", bad), OK)),
            ERROR
        );
        assert!(
            h.logged(&format!("observer_form = {bad} must be 0")),
            "{}",
            h.last_message()
        );
    }
    refused_at_exit_initialization("observer_K", 0.0, "observer_k = 0");
}

/// Every observer form runs through the FMU, changes the commands (the default is form 0)
/// and round-trips its state bitwise.
#[test]
fn every_observer_form_steps_and_round_trips() {
    let base = run(&ready(), 0, 300);
    for form in 1..=3 {
        let h = Host::new("RegionTrackingController");
        assert_eq!(
            h.init(|h| assert_eq!(h.set_integer("observer_form", form), OK)),
            OK,
            "{}",
            h.last_message()
        );
        let u = run(&h, 0, 300);
        assert!(u.iter().flatten().all(|x| x.is_finite()), "form {form}");
        assert_ne!(u, base, "form {form} gives the default's commands");
        let mut snap: *mut std::ffi::c_void = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut snap) }, OK);
        let ahead = run(&h, 300, 50);
        assert_eq!(unsafe { fmi2SetFMUstate(h.c, snap) }, OK);
        assert_eq!(run(&h, 300, 50), ahead, "form {form}");
        unsafe { fmi2FreeFMUstate(h.c, &mut snap) };
    }
}
