//! A serialized FMU state is untrusted input: every field is checked before the state is
//! taken. Each case forges a real state (decoded, one field changed, encoded again with a
//! recomputed checksum) for both standards and the models it applies to; the forged state is
//! refused with an Error whose message names the field and its value, the instance keeps
//! what it had (its outputs read the same), and after restoring an earlier state it steps on
//! exactly like an instance that was never attacked. Parameters are in the variables only,
//! so what `GetReal` reports is what the model uses.
mod common;
use common::both::*;
use common::forge::{self, Forged};
use std::ffi::c_int;

const N: usize = 10;
const ERROR: c_int = 3;

/// A model's state after [`N`] steps, read at the end (the plant's noise caught up).
fn taken(std: Std, id: &str) -> (Inst, Vec<u8>) {
    let i = ready(std, id);
    steps(&i, 0, N);
    i.outputs();
    let bytes = i.state_bytes();
    (i, bytes)
}

/// `forge` applied to a real state of `id` must be refused naming `needle`; nothing changes.
fn refused(std: Std, id: &str, what: &str, needle: &str, forge: impl Fn(&mut Forged)) {
    let (i, bytes) = taken(std, id);
    let before = i.outputs();
    let good = i.get_state();
    let mut f = Forged::decode(&bytes);
    forge(&mut f);
    let forged = f.encode();
    assert_ne!(forged, bytes, "{what}: the forgery changed something");
    let (s, st) = i.deserialize(&forged);
    let msg = i.last_message();
    assert_eq!(s, ERROR, "{id} ({std:?}) {what}: accepted; {msg}");
    assert!(st.is_null(), "{what}: no state is made");
    assert!(
        msg.contains(needle),
        "{id} ({std:?}) {what}: the message does not name {needle:?}: {msg}"
    );
    assert!(msg.len() < 300, "{what}: a long message: {msg}");
    assert!(!msg.contains('{'), "{what}: a Debug dump: {msg}");
    assert_eq!(
        i.outputs(),
        before,
        "{id} ({std:?}) {what}: the outputs changed"
    );
    // The way out of the Error state: the state taken before.
    assert_eq!(i.set_state(good), 0, "{}", i.last_message());
    steps(&i, N, 5);
    let r = reference(std, id, N + 5);
    assert_eq!(
        i.outputs(),
        r[N + 5],
        "{id} ({std:?}) {what}: the run went on differently"
    );
    i.free_state(good);
}

fn every(what: &str, needle: &str, forge: impl Fn(&mut Forged, &Inst) + Copy) {
    for std in BOTH {
        for id in MODELS {
            let probe = Inst::new(std, id, false);
            refused(std, id, what, needle, |f| forge(f, &probe));
        }
    }
}

fn vr(i: &Inst, name: &str) -> u32 {
    i.info.vr(name).unwrap()
}

#[test]
fn a_real_state_decodes_and_encodes_to_the_same_bytes_and_is_taken() {
    for std in BOTH {
        for id in MODELS {
            let (i, bytes) = taken(std, id);
            let f = Forged::decode(&bytes);
            assert_eq!(&f.magic, b"ODINST03");
            assert_eq!(f.encode(), bytes, "{id}: the forger's layout is the format");
            let j = ready(std, id);
            let (s, st) = j.deserialize(&bytes);
            assert_eq!(s, 0, "{}", j.last_message());
            assert_eq!(j.set_state(st), 0);
            assert_eq!(j.outputs(), i.outputs(), "{id} ({std:?})");
            j.free_state(st);
        }
    }
}

#[test]
fn serialization_is_deterministic() {
    for std in BOTH {
        for id in MODELS {
            let (i, a) = taken(std, id);
            let (_, b) = taken(std, id);
            assert_eq!(a, b, "{id} ({std:?}): two runs, two different states");
            assert_eq!(i.state_bytes(), a, "{id}: the same state twice");
        }
    }
}

#[test]
fn the_model_bytes_carry_no_parameters() {
    for std in BOTH {
        let len = |id| Forged::decode(&taken(std, id).1).model.len();
        assert_eq!(len("OdinAuv"), forge::plant::LEN);
        assert_eq!(len("RegionTrackingController"), forge::controller::LEN);
        assert_eq!(len("OdinGuidance"), 0);
    }
}

#[test]
fn a_clock_far_away_is_refused() {
    every("clock base 1e12", "1e12", |f, _| f.base = 1e12);
    every("clock count 2^62", "step count", |f, _| f.n = 1 << 62);
    every("clock step NaN", "step = NaN", |f, _| f.h = f64::NAN);
    every("clock step negative", "step = -1e-2", |f, _| f.h = -0.01);
    every("clock before the start", "before startTime", |f, _| {
        f.start = 0.05
    });
    every("start time NaN", "startTime = NaN", |f, _| {
        f.start = f64::NAN
    });
    every("past the stop time", "past stopTime", |f, _| {
        f.stop = Some(0.05)
    });
}

#[test]
fn phases_and_flags_must_be_legal() {
    every("phase fatal", "cannot be restored", |f, _| f.phase = 7);
    every("phase stepFailed", "cannot be restored", |f, _| f.phase = 3);
    every("phase 99", "99", |f, _| f.phase = 99);
    every(
        "parameters changed in Step Mode",
        "marked changed",
        |f, _| f.params_dirty = 1,
    );
    every("a flag of 2", "bool", |f, _| f.outputs_dirty = 2);
    every("truncated model bytes", "corrupt", |f, _| {
        if f.model.is_empty() {
            f.model.push(1)
        } else {
            f.model.pop();
        }
    });
}

#[test]
fn an_input_or_parameter_that_a_setter_refuses_is_refused() {
    every("a NaN input or parameter", "= NaN", |f, i| {
        let name = match i.id() {
            "OdinAuv" => "u[1]",
            "RegionTrackingController" => "eta_meas[1]",
            _ => "radius",
        };
        f.set_real(vr(i, name), f64::NAN);
    });
    for std in BOTH {
        refused(std, "OdinAuv", "a NaN input names it", "u[3] = NaN", |f| {
            f.set_real(vr(&Inst::new(std, "OdinAuv", false), "u[3]"), f64::NAN)
        });
        refused(
            std,
            "OdinAuv",
            "an invalid parameter",
            "saturation_neg",
            |f| {
                let i = Inst::new(std, "OdinAuv", false);
                f.set_real(vr(&i, "saturation_neg"), -5.0)
            },
        );
    }
}

#[test]
fn the_plant_state_is_checked() {
    use forge::plant::*;
    for std in BOTH {
        let p = |what, needle, forge: &dyn Fn(&mut Forged)| {
            refused(std, "OdinAuv", what, needle, forge)
        };
        p("plant time 1e15", "plant time = 1e15", &|f| {
            f.model_f64(TIME, 1e15)
        });
        p("clock and plant at 1e15", "beyond", &|f| {
            (f.base, f.h, f.n) = (1e15, 0.0, 0);
            f.model_f64(TIME, 1e15)
        });
        p("plant state NaN", "eta[1] = NaN", &|f| {
            f.model_f64(X, f64::NAN)
        });
        p("plant velocity inf", "nu[2] = inf", &|f| {
            f.model_f64(X + 56, f64::INFINITY)
        });
        p("noise filter NaN", "n[1] = NaN", &|f| {
            f.model_f64(NOISE_N, f64::NAN)
        });
        p("noise generator zero", "all zero", &|f| {
            (0..4).for_each(|k| f.model_u64(NOISE_RNG + 8 * k, 0))
        });
        p("current generator zero", "all zero", &|f| {
            (0..4).for_each(|k| f.model_u64(CURRENT_RNG + 8 * k, 0))
        });
        p("current sample ahead", "ahead", &|f| {
            f.model_u64(CURRENT_K, 1 << 60)
        });
        p("noise sample ahead", "ahead", &|f| {
            f.model_u64(NOISE_K, u64::MAX)
        });
        p("current speed", "current speed = 1e3", &|f| {
            f.model_f64(CURRENT_V, 1e3)
        });
        p(
            "a catch-up of more than the work limit",
            "samples behind",
            &|f| {
                (f.base, f.h, f.n) = (2e5, 0.0, 0);
                f.model_f64(TIME, 2e5)
            },
        );
    }
}

#[test]
fn the_controller_state_is_checked() {
    use forge::controller::*;
    for std in BOTH {
        let c = |what, needle, forge: &dyn Fn(&mut Forged)| {
            refused(std, "RegionTrackingController", what, needle, forge)
        };
        c("filter NaN", "filter1.x[1] = NaN", &|f| {
            f.model_f64(FILTER1_X, f64::NAN)
        });
        c("filter inf", "filter2.w[1] = inf", &|f| {
            f.model_f64(FILTER2_W, f64::INFINITY)
        });
        c("observer NaN", "observer.s1[2] = NaN", &|f| {
            f.model_f64(OBSERVER_S1 + 8, f64::NAN)
        });
        c("t_prev after the time", "t_prev = 5e1", &|f| {
            f.model_f64(T_PREV, 50.0)
        });
        c("a flag of 3", "bool", &|f| f.model[SEEDED] = 3);
    }
}

#[test]
fn the_guidance_has_no_model_bytes() {
    for std in BOTH {
        refused(std, "OdinGuidance", "model bytes", "no state", |f| {
            f.model = vec![0; 24]
        });
    }
}

/// A parameter forged in the variables is the parameter the model runs with: the funnel of
/// the controller and the helix of the guidance follow the value `GetReal` reports.
#[test]
fn a_parameter_is_stored_once_and_used_as_reported() {
    for std in BOTH {
        for (id, param, x, output) in [
            ("RegionTrackingController", "rho_init", 3.0, "rho"),
            ("OdinGuidance", "radius", 4.0, "eta_d"),
        ] {
            let (i, bytes) = taken(std, id);
            let mut f = Forged::decode(&bytes);
            f.set_real(vr(&i, param), x);
            let j = ready(std, id);
            let (s, st) = j.deserialize(&f.encode());
            assert_eq!(s, 0, "{}", j.last_message());
            assert_eq!(j.set_state(st), 0);
            assert_eq!(j.get(param).1, [x]);
            let fresh = Inst::new(std, id, false);
            assert_eq!(fresh.enter(), 0);
            set_inputs(&fresh);
            assert_eq!(fresh.set(param, &[x]), 0);
            assert!(fresh.exit() <= 1);
            steps(&fresh, 0, N);
            let want = fresh.get(output).1;
            assert_eq!(
                j.get(output).1,
                want,
                "{id} ({std:?}): {output} of {param} = {x}"
            );
            assert_ne!(
                i.get(output).1,
                want,
                "{id}: the forged value makes a difference"
            );
            j.free_state(st);
        }
    }
}
