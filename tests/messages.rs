//! Messages a person can read: numbers in exponent form, shortest round trip (never the
//! hundreds of digits of a plain `1e300`), an error that names the state element and its
//! value (never a Debug dump of a state), a non-UTF-8 instance name told apart from NULL and
//! empty, `fmi2Discard` from the unsupported status queries logged with its reason, and every
//! output pointer of `fmi3DoStep` checked before any is written.
mod common;
use common::both::*;
use common::*;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi3::exports::*;
use odin_fmu::{fmi2Instantiate, fmi3InstantiateCoSimulation, model};
use std::ffi::{CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};

/// The longest run of digits in `s`.
fn longest_digits(s: &str) -> usize {
    s.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

fn readable(msg: &str) {
    assert!(longest_digits(msg) <= 20, "a long number: {msg}");
    assert!(!msg.contains('{'), "a Debug dump: {msg}");
    assert!(msg.len() < 400, "{} characters: {msg}", msg.len());
}

#[test]
fn a_measurement_of_1e154_names_the_state_element() {
    // 1e154 squared overflows: wherever it enters (a pose or a velocity, at the first step or
    // later, any method), every message is short and an error names the element.
    let mut errors = 0;
    for std in BOTH {
        for (input, at) in [
            ("eta_meas", 0),
            ("nu_meas", 0),
            ("eta_meas", 3),
            ("nu_meas", 3),
        ] {
            for method in 1..=4 {
                let i = Inst::new(std, "RegionTrackingController", true);
                assert_eq!(i.enter(), 0);
                set_inputs(&i);
                assert_eq!(unsafe { set_method(&i, method) }, 0, "{}", i.last_message());
                assert!(i.exit() <= 1);
                steps(&i, 0, at);
                let mut x = i.get(input).1;
                x[0] = 1e154;
                assert_eq!(i.set(input, &x), 0);
                for k in at..at + 5 {
                    if i.step(k as f64 * H, H) == 3 {
                        let msg = i.last_message();
                        assert!(
                            msg.contains("the controller's state ") && msg.contains(" became "),
                            "{msg}"
                        );
                        errors += 1;
                        break;
                    }
                }
                for m in i.messages() {
                    readable(&m);
                }
            }
        }
    }
    assert!(errors > 0, "no case overflowed");
}

unsafe fn set_method(i: &Inst, method: i32) -> c_int {
    let vr = [i.info.vr("method").unwrap()];
    unsafe {
        match i.std {
            Std::Fmi2 => fmi2SetInteger(i.c, vr.as_ptr(), 1, &method),
            Std::Fmi3 => fmi3SetInt32(i.c, vr.as_ptr(), 1, &method, 1),
        }
    }
}

#[test]
fn huge_and_tiny_numbers_are_printed_in_exponent_form() {
    for std in BOTH {
        let i = ready(std, "OdinAuv");
        assert_eq!(i.step(1e300, H), 3);
        let msg = i.last_message();
        readable(&msg);
        assert!(msg.contains("1e300"), "{msg}");
        let j = ready(std, "OdinAuv");
        assert_eq!(j.step(0.0, 1e300), 3);
        readable(&j.last_message());
        assert!(j.last_message().contains("1e300 s"), "{}", j.last_message());
        let k = ready(std, "OdinAuv");
        assert_eq!(
            k.set("u", &[1.0, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            3
        );
        assert!(
            k.last_message().contains("u[2] = NaN"),
            "{}",
            k.last_message()
        );
    }
}

#[test]
fn a_hostile_run_logs_only_readable_messages() {
    // Every message of a run of bad calls is short, without Debug dumps or long numbers.
    for std in BOTH {
        for id in MODELS {
            let i = ready(std, id);
            let _ = i.step(1e308, 1e-308);
            let _ = i.reset();
            prepare(&i);
            let _ = i.step(0.0, 1e300);
            let _ = i.reset();
            prepare(&i);
            let bytes = i.state_bytes();
            let mut f = common::forge::Forged::decode(&bytes);
            f.base = 1e300;
            let _ = i.deserialize(&f.encode());
            for m in i.messages() {
                readable(&m);
            }
        }
    }
}

unsafe fn instantiate2(name: *const c_char, log: &common::Log) -> *mut c_void {
    let functions = callbacks(log);
    let guid = CString::new(model("OdinAuv").unwrap().guid).unwrap();
    unsafe { fmi2Instantiate(name, 1, guid.as_ptr(), null(), &functions, 0, 0) }
}

unsafe fn instantiate3(name: *const c_char, log: &both::Log) -> *mut c_void {
    let token = CString::new(model("OdinAuv").unwrap().guid).unwrap();
    let env = log as *const both::Log as *mut c_void;
    unsafe {
        fmi3InstantiateCoSimulation(
            name,
            token.as_ptr(),
            null(),
            0,
            1,
            0,
            0,
            null(),
            0,
            env,
            Some(LOG3),
            null(),
        )
    }
}

#[test]
fn an_instance_name_that_is_not_utf8_is_told_apart() {
    let bad = b"auv-\xff\xfe\0";
    for (name, want) in [
        (
            bad.as_ptr() as *const c_char,
            "not valid UTF-8: byte 5 of 6 (0xff)",
        ),
        (c"".as_ptr(), "instanceName is empty"),
        (null(), "instanceName is NULL"),
    ] {
        let log = common::Log::default();
        assert!(unsafe { instantiate2(name, &log) }.is_null());
        let m = log.lock().unwrap().last().unwrap().2.clone();
        assert!(m.contains(want), "FMI 2.0: {m}");
        let log3 = both::Log::default();
        assert!(unsafe { instantiate3(name, &log3) }.is_null());
        let m = log3.lock().unwrap().last().unwrap().2.clone();
        assert!(m.contains(want), "FMI 3.0: {m}");
    }
}

/// One status query, made.
type StatusCall = Box<dyn Fn() -> c_int>;

#[test]
fn discard_from_an_unsupported_status_kind_says_why() {
    let h = Host::new("OdinAuv");
    assert_eq!(h.init(|_| {}), OK);
    // Pointers to places that outlive the calls.
    let (i, r, b, s) = (
        Box::into_raw(Box::new(0 as c_int)),
        Box::into_raw(Box::new(0.0f64)),
        Box::into_raw(Box::new(0 as c_int)),
        Box::into_raw(Box::new(null::<c_char>())),
    );
    let c = h.c;
    let calls: [(&str, StatusCall); 5] = [
        (
            "fmi2GetStatus",
            Box::new(move || unsafe { fmi2GetStatus(c, 0, i) }),
        ),
        (
            "fmi2GetRealStatus",
            Box::new(move || unsafe { fmi2GetRealStatus(c, 0, r) }),
        ),
        (
            "fmi2GetIntegerStatus",
            Box::new(move || unsafe { fmi2GetIntegerStatus(c, 1, i) }),
        ),
        (
            "fmi2GetBooleanStatus",
            Box::new(move || unsafe { fmi2GetBooleanStatus(c, 0, b) }),
        ),
        (
            "fmi2GetStringStatus",
            Box::new(move || unsafe { fmi2GetStringStatus(c, 3, s) }),
        ),
    ];
    for (name, call) in &calls {
        let before = h.log.lock().unwrap().len();
        assert_eq!(call(), DISCARD, "{name}");
        let log = h.log.lock().unwrap();
        assert_eq!(log.len(), before + 1, "{name}: one message");
        let (status, _, m) = log.last().unwrap();
        assert_eq!(*status, DISCARD);
        assert!(m.starts_with(name) && m.contains("not provided"), "{m}");
    }
    // Discard leaves the instance usable, and a NULL value is an error.
    assert_eq!(h.step(0.0, 0.01), OK);
    assert_eq!(unsafe { fmi2GetIntegerStatus(h.c, 1, null_mut()) }, ERROR);
    assert!(h.last_message().contains("value is NULL"));
    unsafe {
        drop(Box::from_raw(i));
        drop(Box::from_raw(r));
        drop(Box::from_raw(b));
        drop(Box::from_raw(s));
    }
}

#[test]
fn fmi3_do_step_checks_every_pointer_before_writing_any() {
    let i = ready(Std::Fmi3, "OdinAuv");
    for null_at in 0..4 {
        let j = ready(Std::Fmi3, "OdinAuv");
        let (mut a, mut b, mut e, mut last) = (7u8, 7u8, 7u8, -42.0);
        let (pa, pb, pe, pl) = (
            if null_at == 0 {
                null_mut()
            } else {
                &mut a as *mut u8
            },
            if null_at == 1 {
                null_mut()
            } else {
                &mut b as *mut u8
            },
            if null_at == 2 {
                null_mut()
            } else {
                &mut e as *mut u8
            },
            if null_at == 3 {
                null_mut()
            } else {
                &mut last as *mut f64
            },
        );
        let s = unsafe { fmi3DoStep(j.c, 0.0, H, 1, pa, pb, pe, pl) };
        assert_eq!(s, 3);
        assert_eq!(
            (a, b, e, last),
            (7, 7, 7, -42.0),
            "NULL at {null_at}: outputs written"
        );
        assert!(j.last_message().contains("is NULL"), "{}", j.last_message());
        // Nothing was stepped: the outputs are those of the start.
        assert_eq!(j.outputs(), i.outputs());
    }
}
