//! Outputs are current whenever they can be read: after steps with no Get between them,
//! Terminate, a rejected call (the Error state), a failed step, Reset and a restored FMU
//! state, every Real reads the same bits as an instance that read everything after every
//! step. Both standards, all three models, through the C API.
mod common;
use common::both::*;
use std::ffi::c_int;

const N: usize = 10;
const ERROR: c_int = 3;

/// Runs `body` for every standard and model against the reference of [`N`] steps.
fn each(body: impl Fn(Std, &str, &[Vec<u64>])) {
    for std in BOTH {
        for id in MODELS {
            let r = reference(std, id, N);
            body(std, id, &r);
        }
    }
}

/// A set that is refused: a NaN input (the guidance has no input: a parameter that is fixed
/// after initialization).
fn rejected_set(i: &Inst) -> c_int {
    match i.id() {
        "OdinAuv" => i.set("u", &[f64::NAN; 8]),
        "RegionTrackingController" => i.set("eta_meas", &[f64::NAN; 6]),
        _ => i.set("radius", &[4.0]),
    }
}

fn same(i: &Inst, want: &[u64], what: &str) {
    let got = i.outputs();
    assert_eq!(got.len(), want.len());
    if let Some(k) = (0..got.len()).find(|&k| got[k] != want[k]) {
        panic!(
            "{} ({:?}) {what}: Real {k} is {:e}, the reference {:e}",
            i.id(),
            i.std,
            f64::from_bits(got[k]),
            f64::from_bits(want[k])
        );
    }
}

#[test]
fn the_reference_moves() {
    // The comparisons below would prove nothing if the outputs did not change in N steps.
    each(|_, id, r| assert_ne!(r[0], r[N], "{id}"));
}

#[test]
fn steps_without_a_get_then_a_get() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        same(&i, &r[N], "after steps");
    });
}

#[test]
fn initialization_mode_reads_the_start() {
    each(|std, id, r| {
        let i = Inst::new(std, id, true);
        assert_eq!(i.enter(), 0);
        set_inputs(&i);
        same(&i, &r[0], "in Initialization Mode");
        assert!(i.exit() <= 1);
        same(&i, &r[0], "after Exit");
    });
}

#[test]
fn terminate_reads_the_final_values() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        assert_eq!(i.terminate(), 0);
        same(&i, &r[N], "after Terminate");
    });
}

#[test]
fn the_reported_reproduction_ten_steps_terminate_eta1() {
    // Ten fmi2DoStep with no Get, fmi2Terminate, fmi2GetReal(eta[1]): the value at t = 0.1,
    // not the start value 1.0 (default inputs: no thrust).
    for std in BOTH {
        let i = Inst::new(std, "OdinAuv", false);
        assert_eq!(i.enter(), 0);
        assert_eq!(i.exit(), 0);
        steps(&i, 0, 10);
        assert_eq!(i.terminate(), 0);
        let (s, eta) = i.get("eta");
        assert_eq!(s, 0);
        let r = Inst::new(std, "OdinAuv", false);
        assert_eq!(r.enter(), 0);
        assert_eq!(r.exit(), 0);
        for k in 0..10 {
            assert_eq!(r.get("eta").0, 0);
            steps(&r, k, 1);
        }
        let want = r.get("eta").1;
        assert_ne!(eta[0], 1.0, "{std:?}: eta[1] is the start value");
        assert!(
            (eta[0] - 1.0055).abs() < 1e-3,
            "{std:?}: eta[1] = {}",
            eta[0]
        );
        assert_eq!(eta[0].to_bits(), want[0].to_bits(), "{std:?}");
    }
}

#[test]
fn a_rejected_set_leaves_current_outputs_in_the_error_state() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        assert_eq!(rejected_set(&i), ERROR, "{id}");
        same(&i, &r[N], "after a rejected set");
    });
}

#[test]
fn an_illegal_call_leaves_current_outputs_in_the_error_state() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        assert_eq!(i.enter(), ERROR, "{id}: Enter in Step Mode");
        same(&i, &r[N], "after an illegal call");
    });
}

#[test]
fn a_refused_step_leaves_current_outputs_in_the_error_state() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        // A communication point that is not the instance's time.
        assert_eq!(i.step(0.0, H), ERROR, "{id}");
        same(&i, &r[N], "after a refused step");
    });
}

#[test]
fn terminate_after_a_rejected_set_is_illegal_but_reads_stay_current() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N / 2);
        assert_eq!(rejected_set(&i), ERROR, "{id}");
        assert_eq!(i.terminate(), ERROR, "{id}: Terminate in the Error state");
        same(&i, &r[N / 2], "Error, then Terminate refused");
    });
}

#[test]
fn reset_then_a_new_run() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, 3);
        assert_eq!(i.reset(), 0);
        prepare(&i);
        same(&i, &r[0], "after Reset and initialization");
        steps(&i, 0, N);
        same(&i, &r[N], "after Reset and steps");
    });
}

#[test]
fn set_fmu_state_reads_the_restored_time() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N / 2);
        let s = i.get_state();
        steps(&i, N / 2, N / 2);
        same(&i, &r[N], "before the restore");
        assert_eq!(i.set_state(s), 0);
        same(&i, &r[N / 2], "after SetFMUstate");
        steps(&i, N / 2, N / 2);
        same(&i, &r[N], "stepped on from the restored state");
        // Restored from the Error state (a legal way out of it).
        assert_eq!(i.enter(), ERROR);
        assert_eq!(i.set_state(s), 0);
        same(&i, &r[N / 2], "restored from the Error state");
        i.free_state(s);
    });
}

#[test]
fn a_deserialized_state_reads_its_own_time() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N / 2);
        let bytes = i.state_bytes();
        let j = ready(std, id);
        steps(&j, 0, N);
        let (st, s) = j.deserialize(&bytes);
        assert_eq!(st, 0, "{}", j.last_message());
        same(&j, &r[N], "deserialized, not yet set");
        assert_eq!(j.set_state(s), 0);
        same(&j, &r[N / 2], "after DeSerialize and Set");
        steps(&j, N / 2, N / 2);
        same(&j, &r[N], "stepped on");
        j.free_state(s);
    });
}

#[test]
fn a_state_taken_after_terminate_restores_terminated_and_current() {
    each(|std, id, r| {
        let i = ready(std, id);
        steps(&i, 0, N);
        assert_eq!(i.terminate(), 0);
        let bytes = i.state_bytes();
        let j = ready(std, id);
        let (st, s) = j.deserialize(&bytes);
        assert_eq!(st, 0, "{}", j.last_message());
        assert_eq!(j.set_state(s), 0);
        same(&j, &r[N], "a Terminated state restored");
        assert_eq!(
            j.step(N as f64 * H, H),
            ERROR,
            "{id}: DoStep after Terminate"
        );
        j.free_state(s);
    });
}

#[test]
fn an_input_set_between_steps_is_read_back_with_the_outputs_it_drives() {
    for std in BOTH {
        for (id, input, x) in [
            ("OdinAuv", "u", vec![90.0; 8]),
            (
                "RegionTrackingController",
                "eta_meas",
                vec![1.2, 0.8, -1.1, 0.1, 0.2, 0.3],
            ),
        ] {
            let (a, b) = (ready(std, id), ready(std, id));
            steps(&a, 0, N);
            for k in 0..N {
                b.outputs();
                steps(&b, k, 1);
            }
            let before = b.outputs();
            assert_eq!(a.set(input, &x), 0);
            assert_eq!(b.set(input, &x), 0);
            let (oa, ob) = (a.outputs(), b.outputs());
            assert_eq!(oa, ob, "{id} ({std:?})");
            assert_ne!(
                oa, before,
                "{id} ({std:?}): the outputs follow the new input"
            );
        }
    }
}
