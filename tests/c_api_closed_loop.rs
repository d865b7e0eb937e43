//! The two FMUs through the C API in-process, with the master algorithm of
//! `docs/interface.md`, against the in-process harness: the controller FMU's defaults (the
//! paper's reference, the S1 nominal model read from its parameters) give the harness's closed
//! loop bitwise.
mod common;
use common::*;
use odin_fmu::controller::ControllerParams;
use odin_fmu::harness::closed_loop;
use odin_fmu::plant::PlantParams;

/// `u` and the controller's `e` at every `t_k` of the FMU closed loop.
fn fmu_loop(method: i32, t_end: f64, h: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let plant = Host::new("OdinAuv");
    let ctrl = Host::new("RegionTrackingController");
    assert_eq!(plant.init(|_| {}), OK);
    assert_eq!(
        ctrl.init(|c| assert_eq!(c.set_integer("method", method), OK)),
        OK,
        "{}",
        ctrl.last_message()
    );
    let meas_out: Vec<u32> = plant
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(plant.vrs("nu_meas", 6))
        .collect();
    let meas_in: Vec<u32> = ctrl
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(ctrl.vrs("nu_meas", 6))
        .collect();
    let (u_out, u_in, e_out) = (ctrl.vrs("u", 8), plant.vrs("u", 8), ctrl.vrs("e", 6));
    let n = (t_end / h + 1e-9).floor() as usize;
    let (mut us, mut es) = (Vec::new(), Vec::new());
    for k in 0..=n {
        let t = k as f64 * h;
        let (s, m) = plant.get_real(&meas_out);
        assert!(s <= WARNING);
        assert_eq!(ctrl.set_real(&meas_in, &m), OK);
        let (s, u) = ctrl.get_real(&u_out);
        assert!(s <= WARNING);
        assert_eq!(plant.set_real(&u_in, &u), OK);
        es.push(ctrl.get_real(&e_out).1);
        us.push(u);
        if k == n {
            break;
        }
        assert!(plant.step(t, h) <= WARNING, "{}", plant.last_message());
        assert!(ctrl.step(t, h) <= WARNING, "{}", ctrl.last_message());
    }
    (us, es)
}

#[test]
fn fmu_defaults_give_the_harness_closed_loop_bitwise() {
    for method in [1, 3] {
        let p = ControllerParams {
            method,
            ..ControllerParams::case1()
        };
        let tr = closed_loop::run(&PlantParams::default(), &p, 100.0, 0.01).unwrap();
        let (us, es) = fmu_loop(method, 100.0, 0.01);
        assert_eq!(us.len(), tr.u.len());
        for k in 0..us.len() {
            assert_eq!(
                us[k].as_slice(),
                tr.u[k].as_slice(),
                "method {method}, k = {k}"
            );
            assert_eq!(
                es[k].as_slice(),
                tr.e_meas[k].as_slice(),
                "method {method}, k = {k}"
            );
        }
    }
}
