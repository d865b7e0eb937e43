//! The guidance FMU (`OdinGuidance`) through the C API in-process: its outputs are the paper's
//! trajectory at the FMU's own time, bit for bit, whether the master computes or sums its
//! times; its parameters move the helix; its state round-trips; and wired into the
//! controller's reference inputs (`reference = 2`) it gives the closed loop of the internal
//! reference bitwise at a 1 ms communication step, and the harness's guided closed loop bitwise
//! at 10 ms.
mod common;
use common::*;
use odin_fmu::controller::ControllerParams;
use odin_fmu::fmi2::exports::*;
use odin_fmu::harness::closed_loop::{self, Setup};
use odin_fmu::marine::Vector6;
use odin_fmu::plant::PlantParams;
use odin_fmu::trajectory::Helix;
use std::ffi::c_void;

const BLOCKS: [&str; 3] = ["eta_d", "eta_d_dot", "eta_d_ddot"];

fn outputs(g: &Host) -> Vec<u32> {
    BLOCKS.iter().flat_map(|b| g.vrs(b, 6)).collect()
}

/// `[eta_d, eta_d_dot, eta_d_ddot]` of a helix at `t`, as the FMU orders its outputs.
fn expected(helix: &Helix, t: f64) -> Vec<f64> {
    let (pos, vel) = helix.at(t);
    pos.iter()
        .chain(&vel)
        .chain(&helix.ddot_at(t))
        .copied()
        .collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn outputs_are_the_paper_trajectory_at_the_fmus_own_time_for_summed_times() {
    let g = Host::new("OdinGuidance");
    assert_eq!(g.init(|_| {}), OK);
    let vrs = outputs(&g);
    let mut summed = 0.0;
    for k in 0..=10_000u32 {
        let (s, v) = g.get_real(&vrs);
        assert_eq!(s, OK);
        // The master's time drifts from k h; the FMU's does not.
        assert_eq!(
            bits(&v),
            bits(&expected(&Helix::PAPER, k as f64 * 0.01)),
            "k = {k}"
        );
        assert_eq!(g.step(summed, 0.01), OK, "{}", g.last_message());
        summed += 0.01;
    }
    assert!((summed - 100.01).abs() > 1e-12, "the summed time did drift");
}

#[test]
fn parameters_move_the_helix() {
    let helix = Helix {
        radius: 2.0,
        omega: 0.4,
        heave_rate: 0.1,
    };
    let g = Host::new("OdinGuidance");
    assert_eq!(
        g.init(|g| {
            assert_eq!(g.set("radius", helix.radius), OK);
            assert_eq!(g.set("omega", helix.omega), OK);
            assert_eq!(g.set("heave_rate", helix.heave_rate), OK);
        }),
        OK
    );
    let vrs = outputs(&g);
    for k in 0..500 {
        let t = k as f64 * 0.02;
        assert_eq!(bits(&g.get_real(&vrs).1), bits(&expected(&helix, t)));
        assert_eq!(g.step(t, 0.02), OK);
    }
    // A non-finite value is refused when it is set, and nothing is set.
    let fresh = Host::new("OdinGuidance");
    assert_eq!(fresh.setup(), OK);
    assert_eq!(fresh.set("omega", f64::NAN), ERROR);
    assert!(
        fresh.last_message().contains("omega = NaN"),
        "{}",
        fresh.last_message()
    );
    // After initialization the parameters are fixed.
    assert_eq!(g.set("radius", 1.0), ERROR);
}

#[test]
fn the_fmu_state_round_trips_in_memory_and_serialized() {
    let g = Host::new("OdinGuidance");
    assert_eq!(g.init(|g| assert_eq!(g.set("radius", 4.0), OK)), OK);
    let vrs = outputs(&g);
    for k in 0..100 {
        assert_eq!(g.step(k as f64 * 0.01, 0.01), OK);
    }
    let at_1s = g.get_real(&vrs).1;
    let mut state: *mut c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(g.c, &mut state) }, OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(g.c, state, &mut size) },
        OK
    );
    let mut bytes = vec![0 as std::ffi::c_char; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(g.c, state, bytes.as_mut_ptr(), size) },
        OK
    );
    for k in 100..300 {
        assert_eq!(g.step(k as f64 * 0.01, 0.01), OK);
    }
    assert_ne!(g.get_real(&vrs).1, at_1s);
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, state) }, OK);
    assert_eq!(bits(&g.get_real(&vrs).1), bits(&at_1s));
    assert_eq!(g.step(1.0, 0.01), OK, "{}", g.last_message());
    // Into a fresh instance with default parameters: the saved helix (radius 4) comes back.
    let other = Host::new("OdinGuidance");
    assert_eq!(other.init(|_| {}), OK);
    let mut restored: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored) },
        OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    assert_eq!(bits(&other.get_real(&vrs).1), bits(&at_1s));
    let at_2s = {
        for k in 100..200 {
            assert_eq!(other.step(k as f64 * 0.01, 0.01), OK);
        }
        other.get_real(&vrs).1
    };
    let radius_4 = Helix {
        radius: 4.0,
        ..Helix::PAPER
    };
    assert_eq!(bits(&at_2s), bits(&expected(&radius_4, 2.0)));
    unsafe {
        fmi2FreeFMUstate(g.c, &mut state);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

/// `u` and `eta` of the closed loop at every `t_k`: the plant and the controller with the
/// master algorithm of `docs/interface.md`, and with `guided` the guidance FMU's outputs at
/// `t_k` on the controller's reference inputs (`reference = 2`).
fn fmu_loop(guided: bool, t_end: f64, h: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let plant = Host::new("OdinAuv");
    let ctrl = Host::new("RegionTrackingController");
    let guidance = Host::new("OdinGuidance");
    assert_eq!(plant.init(|_| {}), OK);
    let reference = if guided { 2 } else { 1 };
    assert_eq!(
        ctrl.init(|c| assert_eq!(c.set_integer("reference", reference), OK)),
        OK
    );
    assert_eq!(guidance.init(|_| {}), OK);
    let eta = plant.vrs("eta", 6);
    let record = || plant.get_real(&eta).1;
    closed_loop(
        &plant,
        &ctrl,
        guided.then_some(&guidance),
        (t_end, h),
        record,
    )
}

/// At a communication step equal to the controller's inner step (1 ms) the first-order hold
/// of the sampled reference is the formula at every inner step: the guided closed loop is the
/// internal reference's, bit for bit, over 100 s (noise, current and fault on).
#[test]
fn guided_by_the_fmu_at_1_ms_is_the_internal_reference_bitwise() {
    let h = ControllerParams::case1().inner_step;
    assert_eq!(h, 0.001);
    let (u_int, eta_int) = fmu_loop(false, 100.0, h);
    let (u_ext, eta_ext) = fmu_loop(true, 100.0, h);
    assert_eq!(u_int.len(), 100_001);
    for k in 0..u_int.len() {
        assert_eq!(bits(&u_int[k]), bits(&u_ext[k]), "u, k = {k}");
        assert_eq!(bits(&eta_int[k]), bits(&eta_ext[k]), "eta, k = {k}");
    }
}

/// At 10 ms the guided loop through the three FMUs is the harness's loop fed the same formula
/// at `t_k` (bitwise), and differs from the internal reference (the hold's `O(h^2)` error,
/// grown by the loop; the harness test `external_paper_reference_at_10_ms_is_close` bounds it).
#[test]
fn guided_by_the_fmu_at_10_ms_is_the_harness_guided_loop_bitwise() {
    let paper = |t: f64| -> [Vector6; 3] {
        let (pos, vel) = Helix::PAPER.at(t);
        [pos, vel, Helix::PAPER.ddot_at(t)]
    };
    let p = ControllerParams {
        reference: 2,
        ..ControllerParams::case1()
    };
    let setup = Setup {
        guidance: Some(&paper),
        ..Setup::default()
    };
    let tr = closed_loop::run_with(&PlantParams::default(), &p, setup, 100.0, 0.01).unwrap();
    let (u_ext, _) = fmu_loop(true, 100.0, 0.01);
    assert_eq!(u_ext.len(), tr.u.len());
    for (k, (u, want)) in u_ext.iter().zip(&tr.u).enumerate() {
        assert_eq!(bits(u), bits(want.as_slice()), "k = {k}");
    }
    let (u_int, _) = fmu_loop(false, 100.0, 0.01);
    assert_ne!(
        u_int, u_ext,
        "at 10 ms the held reference is not the formula"
    );
}

/// Parameters whose trajectory overflows are an error, not silent infinities and NaNs with an
/// OK status (`omega = 1e308` gave `eta_d_dot` = NaN at t = 0 and inf after a step).
#[test]
fn a_trajectory_that_overflows_is_an_error() {
    let h = Host::new("OdinGuidance");
    assert_eq!(h.init(|h| assert_eq!(h.set("omega", 1e308), OK)), ERROR);
    assert!(
        h.logged("the trajectory is not finite at t = 0"),
        "{}",
        h.last_message()
    );
}
