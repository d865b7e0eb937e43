//! FMI 3.0 logging by the standard (section 2.3.1): with `loggingOn = false` at
//! instantiation, or after `fmi3SetDebugLogging(false)`, the FMU never calls `logMessage`,
//! whatever fails; with logging on, only the categories the host enabled are sent. FMI 2.0 is
//! unchanged: its errors reach the logger whatever the categories say.
mod common;
use common::both::*;
use odin_fmu::{fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange, model};
use std::ffi::{CString, c_void};
use std::ptr::null;

/// Calls that fail (an illegal call, a NaN input, a garbage state, a wrong communication
/// point), a warning of the controller (its first measurement outside the funnel) and calls
/// that succeed.
fn provoke(i: &Inst) {
    assert_eq!(i.exit(), 3, "Exit before Enter is illegal");
    assert_eq!(i.reset(), 0);
    assert_eq!(i.enter(), 0);
    assert_eq!(i.set("eta_meas", &[f64::NAN; 6]), 3);
    assert_eq!(i.reset(), 0);
    assert_eq!(i.enter(), 0);
    // 50 m off: outside the funnel (a warning at the first step).
    assert_eq!(i.set("eta_meas", &[50.0, 1.0, -1.0, 0.1, 0.1, 0.3]), 0);
    assert!(i.exit() <= 1);
    assert_eq!(i.step(0.0, H), 1, "the warning of the first step");
    assert_eq!(i.deserialize(b"not a state").0, 3);
    assert_eq!(i.reset(), 0);
    assert_eq!(i.enter(), 0);
    assert!(i.exit() <= 1);
    assert_eq!(i.step(5.0, H), 3, "a wrong communication point");
}

fn statuses(i: &Inst) -> Vec<i32> {
    i.log.lock().unwrap().iter().map(|m| m.0).collect()
}

#[test]
fn logging_off_at_instantiation_never_calls_the_logger() {
    let i = Inst::new(Std::Fmi3, "RegionTrackingController", false);
    provoke(&i);
    assert_eq!(i.calls_of_logger(), 0, "{:?}", i.messages());
}

#[test]
fn set_debug_logging_false_stops_every_call() {
    let i = Inst::new(Std::Fmi3, "RegionTrackingController", true);
    assert_eq!(i.set_debug_logging(false, &[]), 0);
    // (The call that switched logging off was traced while it was still on.)
    i.log.lock().unwrap().clear();
    provoke(&i);
    assert_eq!(i.calls_of_logger(), 0, "{:?}", i.messages());
    // And the categories switched off one by one, the last of them too.
    let j = Inst::new(Std::Fmi3, "RegionTrackingController", false);
    assert_eq!(j.set_debug_logging(true, &[c"logStatusError"]), 0);
    assert_eq!(j.set_debug_logging(false, &[c"logStatusError"]), 0);
    assert_eq!(j.exit(), 3);
    assert_eq!(j.calls_of_logger(), 0, "{:?}", j.messages());
}

#[test]
fn logging_on_sends_errors_and_warnings_and_traces_calls() {
    let i = Inst::new(Std::Fmi3, "RegionTrackingController", true);
    provoke(&i);
    let s = statuses(&i);
    assert!(s.contains(&3) && s.contains(&1), "{s:?}");
    assert!(i.log.lock().unwrap().iter().any(|m| m.1 == "logCalls"));
}

#[test]
fn the_host_chooses_the_categories() {
    // Errors and warnings only: both arrive, no call is traced.
    let i = Inst::new(Std::Fmi3, "RegionTrackingController", false);
    assert_eq!(
        i.set_debug_logging(true, &[c"logStatusError", c"logStatusWarning"]),
        0
    );
    provoke(&i);
    let log = i.log.lock().unwrap().clone();
    assert!(
        log.iter().any(|m| m.0 == 3 && m.1 == "logStatusError"),
        "{log:?}"
    );
    assert!(
        log.iter().any(|m| m.0 == 1 && m.1 == "logStatusWarning"),
        "{log:?}"
    );
    assert!(log.iter().all(|m| m.1.starts_with("logStatus")), "{log:?}");
    // Warnings only: the errors are not sent.
    let j = Inst::new(Std::Fmi3, "RegionTrackingController", true);
    assert_eq!(j.set_debug_logging(true, &[c"logStatusWarning"]), 0);
    provoke(&j);
    let s = statuses(&j);
    assert!(s.contains(&1) && !s.contains(&3), "{s:?}");
    // An unknown category is an error, and said when errors are on.
    let k = Inst::new(Std::Fmi3, "OdinAuv", true);
    assert_eq!(k.set_debug_logging(true, &[c"logNothing"]), 3);
    assert!(k.last_message().contains("logNothing"));
}

#[test]
fn a_refused_instantiation_is_logged_only_with_logging_on() {
    for (on, calls) in [(0u8, 0), (1u8, 1)] {
        let log: Box<Log> = Box::default();
        let env = &*log as *const Log as *mut c_void;
        let token = CString::new("{not-a-token}").unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"x".as_ptr(),
                token.as_ptr(),
                null(),
                0,
                on,
                0,
                0,
                null(),
                0,
                env,
                Some(LOG3),
                null(),
            )
        };
        assert!(c.is_null());
        assert_eq!(log.lock().unwrap().len(), calls, "loggingOn = {on}");
        let me = unsafe {
            fmi3InstantiateModelExchange(
                c"x".as_ptr(),
                token.as_ptr(),
                null(),
                0,
                on,
                env,
                Some(LOG3),
            )
        };
        assert!(me.is_null());
        assert_eq!(log.lock().unwrap().len(), 2 * calls, "loggingOn = {on}");
    }
    let _ = model("OdinAuv");
}

#[test]
fn fmi2_errors_reach_the_logger_with_logging_off() {
    let i = Inst::new(Std::Fmi2, "RegionTrackingController", false);
    provoke(&i);
    let s = statuses(&i);
    assert!(s.contains(&3), "FMI 2.0 errors are always logged: {s:?}");
    assert!(s.contains(&1), "and warnings by default: {s:?}");
    assert!(i.log.lock().unwrap().iter().all(|m| m.1 != "logCalls"));
}
