//! Eight plant and eight controller instances stepped concurrently from eight threads (as dask's
//! thread scheduler does) equal eight sequential runs bitwise.
mod common;
use common::*;

/// A closed loop through the C API (the `docs/interface.md` master algorithm); returns eta and u per step.
fn closed_loop(seed: i32, steps: usize) -> Vec<Vec<f64>> {
    let plant = Host::new("OdinAuv");
    let ctrl = Host::new("RegionTrackingController");
    assert_eq!(
        plant.init(|h| assert_eq!(h.set_integer("noise_seed", seed), OK)),
        OK
    );
    assert_eq!(ctrl.init(|_| {}), OK);
    let p_meas: Vec<u32> = plant
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(plant.vrs("nu_meas", 6))
        .collect();
    let c_meas: Vec<u32> = ctrl
        .vrs("eta_meas", 6)
        .into_iter()
        .chain(ctrl.vrs("nu_meas", 6))
        .collect();
    let (p_u, c_u, p_eta) = (plant.vrs("u", 8), ctrl.vrs("u", 8), plant.vrs("eta", 6));
    (0..steps)
        .map(|k| {
            let t = k as f64 * 0.01;
            let meas = plant.get_real(&p_meas).1;
            assert_eq!(ctrl.set_real(&c_meas, &meas), OK);
            let u = ctrl.get_real(&c_u).1;
            assert_eq!(plant.set_real(&p_u, &u), OK);
            assert!(plant.step(t, 0.01) <= WARNING);
            assert!(ctrl.step(t, 0.01) <= WARNING);
            [plant.get_real(&p_eta).1, u].concat()
        })
        .collect()
}

#[test]
fn eight_threads_equal_eight_sequential_runs() {
    let steps = 1000;
    let sequential: Vec<_> = (1..=8).map(|s| closed_loop(s, steps)).collect();
    let threaded: Vec<_> = std::thread::scope(|sc| {
        let handles: Vec<_> = (1..=8)
            .map(|s| sc.spawn(move || closed_loop(s, steps)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(threaded, sequential);
    assert_ne!(sequential[0], sequential[1], "different seeds differ");
}
