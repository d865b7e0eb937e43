//! Model Exchange through the C API in-process, FMI 2.0 and 3.0: an importer's RK4 at the CS
//! solver step (events where they fall due, `completedIntegratorStep` after each step) gives
//! the CS plant bit for bit and, against the CS controller, the CS closed loop bit for bit
//! with the fault off; with it on, within the measured tolerance. The ME calling sequence,
//! bad arguments (NULL, a wrong `nx`, a non-finite state) and FMU states.
mod common;
use common::*;
use odin_fmu::fmi2::exports::*;
use odin_fmu::fmi2::me::*;
use odin_fmu::fmi2::states::{Call, ME_STATES, State};
use odin_fmu::fmi2Instantiate;
use odin_fmu::integrator::{Stages, inner_steps, rk4_step_stages};
use odin_fmu::model;
use std::ffi::{CString, c_int};

type X = nalgebra::SVector<f64, 12>;

/// An FMI 2.0 instance of `identifier` for Model Exchange (fmuType 0).
fn me_host(identifier: &str) -> Host {
    Host::new_me(identifier)
}

/// What an ME importer calls, in either standard.
trait Me {
    fn set_time(&self, t: f64) -> c_int;
    fn set_x(&self, x: &[f64]) -> c_int;
    fn dx(&self) -> (c_int, Vec<f64>);
    fn x(&self) -> Vec<f64>;
    fn completed(&self) -> c_int;
    /// Event Mode, the discrete update, Continuous-Time Mode: the next event time.
    fn event(&self) -> Option<f64>;
    fn set_u(&self, u: &[f64]);
    /// `eta_meas`, `nu_meas`.
    fn measured(&self) -> Vec<f64>;
}

impl Me for Host {
    fn set_time(&self, t: f64) -> c_int {
        unsafe { fmi2SetTime(self.c, t) }
    }
    fn set_x(&self, x: &[f64]) -> c_int {
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }
    fn dx(&self) -> (c_int, Vec<f64>) {
        let mut dx = vec![0.0; 12];
        (
            unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), 12) },
            dx,
        )
    }
    fn x(&self) -> Vec<f64> {
        let mut x = vec![0.0; 12];
        assert_eq!(
            unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), 12) },
            OK
        );
        x
    }
    fn completed(&self) -> c_int {
        let (mut e, mut t) = (1, 1);
        let s = unsafe { fmi2CompletedIntegratorStep(self.c, 1, &mut e, &mut t) };
        assert_eq!((e, t), (0, 0));
        s
    }
    fn event(&self) -> Option<f64> {
        let mut info = EventInfo::default();
        assert_eq!(unsafe { fmi2EnterEventMode(self.c) }, OK);
        assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, OK);
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, OK);
        (info.next_event_time_defined != 0).then_some(info.next_event_time)
    }
    fn set_u(&self, u: &[f64]) {
        assert_eq!(self.set_real(&self.vrs("u", 8), u), OK);
    }
    fn measured(&self) -> Vec<f64> {
        let vrs: Vec<u32> = [self.vrs("eta_meas", 6), self.vrs("nu_meas", 6)].concat();
        let (s, m) = self.get_real(&vrs);
        assert_eq!(s, OK, "{}", self.last_message());
        m
    }
}

/// The RK4 stages through the ME API (time, states, derivatives), as the CS plant forms them.
struct Through<'a, F: Me> {
    fmu: &'a F,
    times: [f64; 2],
}

impl<F: Me> Stages<12> for Through<'_, F> {
    fn stage(&mut self, i: usize, x: &X) -> X {
        assert_eq!(self.fmu.set_time(self.times[(i == 3) as usize]), OK);
        assert_eq!(self.fmu.set_x(x.as_slice()), OK);
        let (s, dx) = self.fmu.dx();
        assert_eq!(s, OK);
        X::from_column_slice(&dx)
    }
}

/// An ME plant integrated by RK4 at the CS solver step, events handled at each step's start.
struct Rk4<'a, F: Me> {
    fmu: &'a F,
    next_event: Option<f64>,
}

impl<'a, F: Me> Rk4<'a, F> {
    /// After initialization (Event Mode): the first event iteration.
    fn new(fmu: &'a F) -> Self {
        let next_event = fmu.event();
        Self { fmu, next_event }
    }

    /// At time `t`: the event if one is due (or a hair ahead, as the CS plant's sample index
    /// rounds).
    fn at(&mut self, t: f64, dt: f64) {
        assert_eq!(self.fmu.set_time(t), OK);
        if self.next_event.is_some_and(|te| te <= t + 1e-3 * dt) {
            self.next_event = self.fmu.event();
        }
    }

    /// One communication step from `t` over `h` (the inputs set before).
    fn step(&mut self, t: f64, h: f64) {
        let (n, dt) = inner_steps(h, 0.001);
        for k in 0..n {
            let tk = t + k as f64 * dt;
            self.at(tk, dt);
            let x = X::from_column_slice(&self.fmu.x());
            let (s, k1) = self.fmu.dx();
            assert_eq!(s, OK);
            let mut stages = Through {
                fmu: self.fmu,
                times: [tk + 0.5 * dt, tk + dt],
            };
            let x1 = rk4_step_stages(&mut stages, &x, dt, X::from_column_slice(&k1));
            assert_eq!(self.fmu.set_x(x1.as_slice()), OK);
            assert_eq!(self.fmu.completed(), OK);
        }
    }
}

/// The plant's parameters for a run: the fault on or off.
fn params(h: &Host, fault: bool) {
    assert_eq!(h.set_boolean("fault_enabled", fault), OK);
}

/// The closed loop with the controller (CS) and the plant as CS or as ME (RK4 through the ME
/// API) from 0 to `t_end` at 10 ms: `u` and the controller's `e` at every `t_k`.
fn closed_loop(me: bool, fault: bool, t_end: f64) -> Vec<Vec<f64>> {
    let h = 0.01;
    let ctrl = Host::new("RegionTrackingController");
    assert_eq!(ctrl.init(|_| {}), OK);
    let plant = if me {
        me_host("OdinAuv")
    } else {
        Host::new("OdinAuv")
    };
    assert_eq!(plant.init(|p| params(p, fault)), OK);
    let mut rk4 = me.then(|| Rk4::new(&plant));
    let (meas_in, u_out, e) = (
        [ctrl.vrs("eta_meas", 6), ctrl.vrs("nu_meas", 6)].concat(),
        ctrl.vrs("u", 8),
        ctrl.vrs("e", 6),
    );
    let n = (t_end / h + 1e-9).floor() as usize;
    let mut records = Vec::new();
    for k in 0..=n {
        let t = k as f64 * h;
        if let Some(r) = &mut rk4 {
            r.at(t, 0.001);
        }
        let m = plant.measured();
        assert_eq!(ctrl.set_real(&meas_in, &m), OK);
        let (s, u) = ctrl.get_real(&u_out);
        assert!(s <= WARNING);
        plant.set_u(&u);
        records.push([u.clone(), ctrl.get_real(&e).1].concat());
        if k == n {
            break;
        }
        match &mut rk4 {
            Some(r) => r.step(t, h),
            None => assert!(plant.step(t, h) <= WARNING, "{}", plant.last_message()),
        }
        assert!(ctrl.step(t, h) <= WARNING, "{}", ctrl.last_message());
    }
    records
}

#[test]
fn the_me_plant_under_rk4_closes_the_cs_loop_bitwise_with_the_fault_off() {
    let (cs, me) = (
        closed_loop(false, false, 100.0),
        closed_loop(true, false, 100.0),
    );
    assert_eq!(cs.len(), me.len());
    for (k, (a, b)) in cs.iter().zip(&me).enumerate() {
        assert_eq!(a, b, "t_k = {}", k as f64 * 0.01);
    }
}

#[test]
fn with_the_fault_on_the_me_loop_stays_within_the_measured_tolerance() {
    // The fault's k_f: CS from its angle-sum table, ME from k_f(t), a few ulp apart; the loop
    // carries that through the controller. Measured over 100 s: 5.7e-11 N in u, 5.3e-13 in e.
    let (cs, me) = (
        closed_loop(false, true, 100.0),
        closed_loop(true, true, 100.0),
    );
    let (mut du, mut de) = (0.0f64, 0.0f64);
    for (a, b) in cs.iter().zip(&me) {
        for i in 0..8 {
            du = du.max((a[i] - b[i]).abs());
        }
        for i in 8..14 {
            de = de.max((a[i] - b[i]).abs());
        }
    }
    eprintln!("fault on: |du| {du:e} N, |de| {de:e}");
    assert!(du < 1e-8 && de < 1e-11, "u {du:e} N, e {de:e}");
}

/// A fresh ME instance of the plant driven into `state`; `None` where no sequence reaches it.
fn in_state(state: State) -> Option<Host> {
    let h = me_host("OdinAuv");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(h.setup(), OK);
            assert_eq!(h.enter(), OK);
        }
        State::EventMode => assert_eq!(h.init(|_| {}), OK),
        State::ContinuousTimeMode => {
            assert_eq!(h.init(|_| {}), OK);
            h.event();
        }
        State::Terminated => {
            assert_eq!(h.init(|_| {}), OK);
            assert_eq!(unsafe { fmi2Terminate(h.c) }, OK);
        }
        State::Error => {
            assert_eq!(h.init(|_| {}), OK);
            assert_eq!(h.set_time(f64::NAN), ERROR);
        }
        _ => return None,
    }
    Some(h)
}

/// One call of `which` with harmless arguments.
fn call(h: &Host, which: Call) -> c_int {
    let mut x = [0.0; 12];
    let mut info = EventInfo::default();
    let (mut e, mut t) = (0, 0);
    unsafe {
        match which {
            Call::EnterEventMode => fmi2EnterEventMode(h.c),
            Call::NewDiscreteStates => fmi2NewDiscreteStates(h.c, &mut info),
            Call::EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(h.c),
            Call::CompletedIntegratorStep => fmi2CompletedIntegratorStep(h.c, 1, &mut e, &mut t),
            Call::SetTime => fmi2SetTime(h.c, 0.0),
            Call::SetContinuousStates => fmi2SetContinuousStates(h.c, x.as_ptr(), 12),
            Call::GetStates => fmi2GetContinuousStates(h.c, x.as_mut_ptr(), 12),
            Call::GetDerivatives => fmi2GetDerivatives(h.c, x.as_mut_ptr(), 12),
            Call::GetNominalsOfContinuousStates => {
                fmi2GetNominalsOfContinuousStates(h.c, x.as_mut_ptr(), 12)
            }
            Call::DoStep => fmi2DoStep(h.c, 0.0, 0.01, 1),
            Call::SetupExperiment => fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0),
            _ => unreachable!(),
        }
    }
}

const ME_CALLS: [Call; 11] = [
    Call::EnterEventMode,
    Call::NewDiscreteStates,
    Call::EnterContinuousTimeMode,
    Call::CompletedIntegratorStep,
    Call::SetTime,
    Call::SetContinuousStates,
    Call::GetStates,
    Call::GetDerivatives,
    Call::GetNominalsOfContinuousStates,
    Call::DoStep,
    Call::SetupExperiment,
];

#[test]
fn every_illegal_me_call_is_an_error_that_says_why() {
    let states = [
        State::Instantiated,
        State::InitializationMode,
        State::Terminated,
        State::Error,
    ];
    let mut checked = 0;
    for state in states.into_iter().chain(ME_STATES) {
        for which in ME_CALLS {
            let Some(h) = in_state(state) else { continue };
            let status = call(&h, which);
            if which.legal_in(state) {
                continue;
            }
            assert_eq!(status, ERROR, "{which:?} in {state:?}");
            assert!(
                h.logged(&format!("illegal call sequence in state {}", state.name())),
                "{which:?} in {state:?}: {}",
                h.last_message()
            );
            checked += 1;
        }
    }
    assert!(checked >= 40, "only {checked} illegal calls checked");
}

#[test]
fn bad_arguments_are_errors_in_the_log_and_change_nothing() {
    let x0 = in_state(State::ContinuousTimeMode).unwrap().x();
    let mut out = [0.0; 12];
    let needles = [
        "nx = 11",
        "x is NULL",
        "derivatives is NULL",
        "nx = 13",
        "no event indicators",
        "is not finite",
        "enterEventMode is NULL",
    ];
    for needle in needles {
        // A fresh instance for each: an error leaves the instance in the Error state.
        let g = in_state(State::ContinuousTimeMode).unwrap();
        let status = match needle {
            "nx = 11" => unsafe { fmi2SetContinuousStates(g.c, x0.as_ptr(), 11) },
            "x is NULL" => unsafe { fmi2SetContinuousStates(g.c, std::ptr::null(), 12) },
            "derivatives is NULL" => unsafe { fmi2GetDerivatives(g.c, std::ptr::null_mut(), 12) },
            "nx = 13" => unsafe { fmi2GetContinuousStates(g.c, out.as_mut_ptr(), 13) },
            "no event indicators" => unsafe { fmi2GetEventIndicators(g.c, out.as_mut_ptr(), 1) },
            "is not finite" => {
                let mut bad = x0.clone();
                bad[4] = f64::NAN;
                unsafe { fmi2SetContinuousStates(g.c, bad.as_ptr(), 12) }
            }
            _ => {
                let mut t = 0;
                unsafe { fmi2CompletedIntegratorStep(g.c, 1, std::ptr::null_mut(), &mut t) }
            }
        };
        assert_eq!(status, ERROR, "{needle}");
        assert!(g.logged(needle), "{needle}: {}", g.last_message());
        // In the Error state the states can still be read: unchanged.
        assert_eq!(g.x(), x0, "{needle}");
    }
}

#[test]
fn a_co_simulation_instance_refuses_the_me_functions() {
    let h = Host::new("OdinAuv");
    assert_eq!(h.setup(), OK);
    assert_eq!(h.enter(), OK);
    let mut x = [0.0; 12];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(h.c, x.as_mut_ptr(), 12) },
        ERROR
    );
    assert!(
        h.logged("instantiated for Co-Simulation"),
        "{}",
        h.last_message()
    );
    let h = Host::new("OdinAuv");
    assert_eq!(h.init(|_| {}), OK);
    assert_eq!(unsafe { fmi2SetTime(h.c, 0.0) }, ERROR);
    assert!(h.logged("illegal call sequence in state stepComplete"));
    // And the controller has no Model Exchange at all.
    let guid = CString::new(model("RegionTrackingController").unwrap().guid).unwrap();
    let log: Log = std::sync::Mutex::new(Vec::new());
    let f = callbacks(&log);
    let c = unsafe { fmi2Instantiate(c"x".as_ptr(), 0, guid.as_ptr(), c"".as_ptr(), &f, 0, 0) };
    assert!(c.is_null());
}

#[test]
fn an_fmu_state_taken_in_continuous_time_mode_replays_bitwise() {
    let h = me_host("OdinAuv");
    assert_eq!(h.init(|_| {}), OK);
    let mut rk4 = Rk4::new(&h);
    let u = [60.0, -65.0, 40.0, -30.0, 20.0, -20.0, 25.0, -25.0];
    h.set_u(&u);
    for k in 0..150 {
        rk4.step(k as f64 * 0.01, 0.01);
    }
    rk4.at(1.5, 0.001);
    let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, OK);
    let next = rk4.next_event;
    let run = |rk4: &mut Rk4<Host>| {
        let mut out = Vec::new();
        for k in 150..300 {
            rk4.step(k as f64 * 0.01, 0.01);
            rk4.at((k + 1) as f64 * 0.01, 0.001);
            out.push([h.x(), h.measured()].concat());
        }
        out
    };
    let first = run(&mut rk4);
    // In memory, and through the serialized bytes.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, OK);
    rk4.next_event = next;
    assert_eq!(run(&mut rk4), first);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, state, &mut size) },
        OK
    );
    let mut bytes = vec![0; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, state, bytes.as_mut_ptr(), size) },
        OK
    );
    let g = me_host("OdinAuv");
    assert_eq!(g.init(|_| {}), OK);
    let mut restored: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut restored) },
        OK,
        "{}",
        g.last_message()
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, restored) },
        OK,
        "{}",
        g.last_message()
    );
    let mut rk4 = Rk4 {
        fmu: &g,
        next_event: next,
    };
    let mut again = Vec::new();
    for k in 150..300 {
        rk4.step(k as f64 * 0.01, 0.01);
        rk4.at((k + 1) as f64 * 0.01, 0.001);
        again.push([g.x(), g.measured()].concat());
    }
    assert_eq!(again, first);
    // A Co-Simulation instance refuses the Model Exchange state.
    let cs = Host::new("OdinAuv");
    assert_eq!(cs.init(|_| {}), OK);
    let mut into: *mut std::ffi::c_void = std::ptr::null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(cs.c, bytes.as_ptr(), size, &mut into) };
    assert_eq!(s, ERROR);
    assert!(cs.logged("cannot be restored"), "{}", cs.last_message());
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
    unsafe { fmi2FreeFMUstate(g.c, &mut restored) };
}

#[test]
fn the_guidance_as_me_is_the_cs_guidance_at_each_time() {
    let me = me_host("OdinGuidance");
    let cs = Host::new("OdinGuidance");
    assert_eq!(me.init(|_| {}), OK);
    assert_eq!(cs.init(|_| {}), OK);
    assert_eq!(me.event(), None, "no time events");
    let mut none = [0.0; 0];
    assert_eq!(
        unsafe { fmi2GetDerivatives(me.c, none.as_mut_ptr(), 0) },
        OK
    );
    let vrs: Vec<u32> = ["eta_d", "eta_d_dot", "eta_d_ddot"]
        .iter()
        .flat_map(|b| me.vrs(b, 6))
        .collect();
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        assert_eq!(me.set_time(t), OK);
        assert_eq!(me.get_real(&vrs), cs.get_real(&vrs), "t = {t}");
        assert_eq!(cs.step(t, 0.01), OK);
    }
}

/// An FMI 3.0 Model Exchange instance (logging on, messages kept).
struct Fmi3 {
    c: *mut std::ffi::c_void,
    log: Box<std::sync::Mutex<Vec<String>>>,
    /// In Event Mode (after initialization): FMI 3.0 enters it from Continuous-Time Mode only.
    in_event_mode: std::cell::Cell<bool>,
}

unsafe extern "C" fn log3(
    env: *mut std::ffi::c_void,
    _status: c_int,
    _cat: *const std::ffi::c_char,
    msg: *const std::ffi::c_char,
) {
    let log = unsafe { &*(env as *const std::sync::Mutex<Vec<String>>) };
    let msg = unsafe { std::ffi::CStr::from_ptr(msg) };
    log.lock().unwrap().push(msg.to_string_lossy().into_owned());
}

impl Fmi3 {
    fn new(identifier: &str) -> Self {
        let log: Box<std::sync::Mutex<Vec<String>>> = Box::default();
        let token = CString::new(model(identifier).unwrap().guid).unwrap();
        let env = &*log as *const _ as *mut std::ffi::c_void;
        let c = unsafe {
            odin_fmu::fmi3InstantiateModelExchange(
                c"me3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                1,
                env,
                Some(log3),
            )
        };
        assert!(!c.is_null());
        Self {
            c,
            log,
            in_event_mode: std::cell::Cell::new(true),
        }
    }
    fn init(&self) {
        use odin_fmu::fmi3::exports::*;
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi3ExitInitializationMode(self.c), OK);
        }
    }
    fn logged(&self, needle: &str) -> bool {
        self.log.lock().unwrap().iter().any(|m| m.contains(needle))
    }
}

impl Drop for Fmi3 {
    fn drop(&mut self) {
        unsafe { odin_fmu::fmi3::exports::fmi3FreeInstance(self.c) };
    }
}

impl Me for Fmi3 {
    fn set_time(&self, t: f64) -> c_int {
        unsafe { odin_fmu::fmi3::me::fmi3SetTime(self.c, t) }
    }
    fn set_x(&self, x: &[f64]) -> c_int {
        unsafe { odin_fmu::fmi3::me::fmi3SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }
    fn dx(&self) -> (c_int, Vec<f64>) {
        let mut dx = vec![0.0; 12];
        let f = odin_fmu::fmi3::me::fmi3GetContinuousStateDerivatives;
        (unsafe { f(self.c, dx.as_mut_ptr(), 12) }, dx)
    }
    fn x(&self) -> Vec<f64> {
        let mut x = vec![0.0; 12];
        let f = odin_fmu::fmi3::me::fmi3GetContinuousStates;
        assert_eq!(unsafe { f(self.c, x.as_mut_ptr(), 12) }, OK);
        x
    }
    fn completed(&self) -> c_int {
        let (mut e, mut t) = (1u8, 1u8);
        let f = odin_fmu::fmi3::me::fmi3CompletedIntegratorStep;
        let s = unsafe { f(self.c, 1, &mut e, &mut t) };
        assert_eq!((e, t), (0, 0));
        s
    }
    fn event(&self) -> Option<f64> {
        use odin_fmu::fmi3::me::*;
        let (mut a, mut b, mut c, mut d, mut defined, mut next) = (1u8, 1u8, 1u8, 1u8, 0u8, 0.0);
        unsafe {
            if !self.in_event_mode.replace(false) {
                assert_eq!(fmi3EnterEventMode(self.c), OK);
            }
            let s = fmi3UpdateDiscreteStates(
                self.c,
                &mut a,
                &mut b,
                &mut c,
                &mut d,
                &mut defined,
                &mut next,
            );
            assert_eq!(s, OK);
            assert_eq!((a, b, c, d), (0, 0, 0, 0));
            assert_eq!(fmi3EnterContinuousTimeMode(self.c), OK);
        }
        (defined != 0).then_some(next)
    }
    fn set_u(&self, u: &[f64]) {
        let vr = [model("OdinAuv").unwrap().vr("u[1]").unwrap()];
        let f = odin_fmu::fmi3::exports::fmi3SetFloat64;
        assert_eq!(unsafe { f(self.c, vr.as_ptr(), 1, u.as_ptr(), 8) }, OK);
    }
    fn measured(&self) -> Vec<f64> {
        let info = model("OdinAuv").unwrap();
        let vrs = [
            info.vrs("eta_meas", 6).unwrap(),
            info.vrs("nu_meas", 6).unwrap(),
        ]
        .concat();
        let mut m = vec![0.0; 12];
        let f = odin_fmu::fmi3::exports::fmi3GetFloat64;
        assert_eq!(
            unsafe { f(self.c, vrs.as_ptr(), 12, m.as_mut_ptr(), 12) },
            OK
        );
        m
    }
}

/// 20 s of the plant under a changing thrust through the ME API of `fmu` (initialized).
fn open_loop(fmu: &impl Me) -> Vec<Vec<f64>> {
    let mut rk4 = Rk4::new(fmu);
    let mut out = Vec::new();
    for k in 0..2000 {
        let t = k as f64 * 0.01;
        rk4.at(t, 0.001);
        out.push([fmu.x(), fmu.measured()].concat());
        let u: Vec<f64> = (0..8)
            .map(|i| 120.0 * (0.013 * k as f64 + 0.7 * i as f64).sin())
            .collect();
        fmu.set_u(&u);
        rk4.step(t, 0.01);
    }
    out
}

#[test]
fn fmi3_model_exchange_is_fmi2_model_exchange_bitwise() {
    let (f2, f3) = (me_host("OdinAuv"), Fmi3::new("OdinAuv"));
    assert_eq!(f2.init(|_| {}), OK);
    f3.init();
    let mut n = 0usize;
    let count = odin_fmu::fmi3::me::fmi3GetNumberOfContinuousStates;
    assert_eq!(unsafe { count(f3.c, &mut n) }, OK);
    assert_eq!(n, 12);
    let count = odin_fmu::fmi3::me::fmi3GetNumberOfEventIndicators;
    assert_eq!(unsafe { count(f3.c, &mut n) }, OK);
    assert_eq!(n, 0);
    assert_eq!(open_loop(&f2), open_loop(&f3));
    // A wrong nx is an error that says why.
    let mut x = [0.0; 11];
    let get = odin_fmu::fmi3::me::fmi3GetContinuousStates;
    assert_eq!(unsafe { get(f3.c, x.as_mut_ptr(), 11) }, ERROR);
    assert!(f3.logged("nx = 11, but OdinAuv has 12 continuous states"));
}

#[test]
fn the_fmi3_controller_has_no_model_exchange() {
    let token = CString::new(model("RegionTrackingController").unwrap().guid).unwrap();
    let c = unsafe {
        odin_fmu::fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null_mut(),
            None,
        )
    };
    assert!(c.is_null());
}

/// Random FMI 3.0 Model Exchange call sequences with hostile arguments on the plant and the
/// guidance (`HOSTILE_SEQUENCES` per FMU, default 10,000): no crash, every status valid, every
/// error explained in the log.
#[test]
fn hostile_host_fmi3_model_exchange() {
    use odin_fmu::fmi3::exports::*;
    use odin_fmu::fmi3::me::*;
    use odin_fmu::rng::Rng;
    use std::ptr::null_mut;
    let n = hostile_sequences();
    let mut rng = Rng::new(27, 6);
    let nasty = NASTY;
    let mut derivatives_ok = 0;
    for id in ["OdinAuv", "OdinGuidance"] {
        let nx = model(id).unwrap().continuous_states();
        for _ in 0..n {
            let f = Fmi3::new(id);
            if rng.uniform() < 0.7 {
                f.init();
                if rng.uniform() < 0.8 {
                    f.event();
                }
            }
            let mut t = 0.0;
            for _ in 0..(5 + rng.next_u64() % 25) {
                let before = f.log.lock().unwrap().len();
                let x = if rng.uniform() < 0.5 {
                    nasty[(rng.next_u64() % 9) as usize]
                } else {
                    rng.normal()
                };
                let len = if rng.uniform() < 0.85 {
                    nx
                } else {
                    [0, 1, 11, 13][(rng.next_u64() % 4) as usize]
                };
                let mut buf = vec![0.1 * x; len];
                let p = if rng.uniform() < 0.1 {
                    null_mut()
                } else {
                    buf.as_mut_ptr()
                };
                let (mut a, mut b, mut c, mut d, mut e, mut next) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
                let kind = rng.next_u64() % 14;
                let status = unsafe {
                    match kind {
                        0 => fmi3EnterEventMode(f.c),
                        1 => fmi3UpdateDiscreteStates(
                            f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut next,
                        ),
                        2 => fmi3UpdateDiscreteStates(
                            f.c,
                            &mut a,
                            null_mut(),
                            &mut c,
                            &mut d,
                            &mut e,
                            &mut next,
                        ),
                        3 => fmi3EnterContinuousTimeMode(f.c),
                        4 => fmi3CompletedIntegratorStep(f.c, 1, &mut a, &mut b),
                        5 => {
                            let at = if rng.uniform() < 0.8 { t + 0.001 } else { x };
                            let s = fmi3SetTime(f.c, at);
                            if s == OK {
                                t = at;
                            }
                            s
                        }
                        6 => fmi3SetContinuousStates(f.c, p, len),
                        7 => {
                            let s = fmi3GetContinuousStateDerivatives(f.c, p, len);
                            derivatives_ok += (s == OK) as usize;
                            s
                        }
                        8 => fmi3GetContinuousStates(f.c, p, len),
                        9 => fmi3GetNominalsOfContinuousStates(f.c, p, len),
                        10 => fmi3GetEventIndicators(f.c, p, len.min(1)),
                        11 => {
                            let mut k = 0usize;
                            fmi3GetNumberOfContinuousStates(f.c, &mut k)
                        }
                        12 => fmi3Reset(f.c),
                        _ => fmi3Terminate(f.c),
                    }
                };
                assert!((0..=4).contains(&status), "status {status} of call {kind}");
                if status >= ERROR {
                    assert!(
                        f.log.lock().unwrap().len() > before,
                        "call {kind}: an error says why"
                    );
                }
                if kind == 12 {
                    f.in_event_mode.set(false);
                }
            }
        }
    }
    // One kind in 14, legal after a proper start only: about a tenth of the sequences.
    assert!(
        n < 100 || derivatives_ok > n / 10,
        "{derivatives_ok} derivatives"
    );
}
