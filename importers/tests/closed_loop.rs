//! The closed loop of `docs/interface.md` (plant.eta_meas/nu_meas -> ctrl, ctrl.u -> plant) through
//! both importers, with the plant's eta recorded at every communication point and compared
//! bitwise across importers.
use importers::fmi_crate::FmiCrateSlave;
use importers::fmi_rs::FmiRsSlave;
use importers::reference::{self, StandInController};
use importers::{
    H, LogEntry, LoopFailure, STEPS, Setup, Slave, Trajectory, closed_loop, controller_fmu_or_note,
    first_difference, format_log, plant_fmu,
};
use odin_fmu::plant::PlantParams;
use std::path::Path;

fn log_of(s: &dyn Slave, keep: fn(&LogEntry) -> bool) -> String {
    format_log(&s.messages().into_iter().filter(keep).collect::<Vec<_>>())
}

/// Runs the loop. Fails on a logged error that did not stop the loop and on a non-finite eta;
/// reports warnings on stdout. An FMI error that stopped the loop comes back as `Err` (with the
/// record up to it and both FMUs' complaints) so that importers can be compared up to it.
fn run(
    label: &str,
    plant: &mut dyn Slave,
    ctrl: &mut dyn Slave,
) -> Result<Trajectory, LoopFailure> {
    let r = closed_loop(plant, ctrl, H, STEPS);
    for (who, s) in [("plant", &*plant), ("controller", &*ctrl)] {
        let w = s.warning_calls();
        if !w.is_empty() {
            println!(
                "{label}: {who} returned fmi2Warning from {} call(s), first {}; its warnings:\n{}",
                w.len(),
                w[0],
                log_of(s, |m| m.status == "Warning")
            );
        }
    }
    let traj = match &r {
        Ok(t) => t,
        Err(f) => {
            let message = format!(
                "{label}: {f}\nplant log:\n{}controller log:\n{}",
                log_of(plant, LogEntry::is_complaint),
                log_of(ctrl, LogEntry::is_complaint)
            );
            f.partial.write_if_requested(label);
            return Err(LoopFailure {
                message,
                ..f.clone()
            });
        }
    };
    let (pe, ce) = (
        log_of(plant, LogEntry::is_error),
        log_of(ctrl, LogEntry::is_error),
    );
    assert!(
        pe.is_empty() && ce.is_empty(),
        "{label}: the FMUs logged errors:\nplant:\n{pe}controller:\n{ce}"
    );
    if let Some((k, eta)) = traj
        .eta
        .iter()
        .enumerate()
        .find(|(_, e)| e.iter().any(|v| !v.is_finite()))
    {
        panic!("{label}: eta(t_{k}) = {eta:?} is not finite");
    }
    traj.write_if_requested(label);
    r
}

fn assert_same(a_label: &str, a: &Trajectory, b_label: &str, b: &Trajectory) {
    if let Some(d) = first_difference(a, b) {
        panic!("{a_label} vs {b_label}: {d}");
    }
}

fn plant_fmi(name: &str) -> FmiCrateSlave {
    FmiCrateSlave::load(&plant_fmu(), name, &Setup::default())
        .unwrap_or_else(|e| panic!("fmi crate, plant: {e}"))
}

fn plant_fmi_rs(name: &str) -> FmiRsSlave {
    FmiRsSlave::load(&plant_fmu(), name, &Setup::default())
        .unwrap_or_else(|e| panic!("fmi-rs, plant: {e}"))
}

/// The master and both importers with an in-process stand-in for the controller (so the loop
/// is tested without the controller FMU): both equal the in-process closed loop bit for bit,
/// at every step.
#[test]
fn closed_loop_with_stand_in_controller_equals_in_process() {
    let want = reference::closed_loop(&PlantParams::default(), H, STEPS);
    let via_fmi = run(
        "stand_in_fmi",
        &mut plant_fmi("plant"),
        &mut StandInController::default(),
    )
    .unwrap_or_else(|f| panic!("{}", f.message));
    let via_fmi_rs = run(
        "stand_in_fmi_rs",
        &mut plant_fmi_rs("plant"),
        &mut StandInController::default(),
    )
    .unwrap_or_else(|f| panic!("{}", f.message));
    assert_same("fmi crate", &via_fmi, "in-process", &want);
    assert_same("fmi-rs", &via_fmi_rs, "in-process", &want);
    assert_eq!((via_fmi.eta.len(), via_fmi.u.len()), (STEPS + 1, STEPS));
}

/// Plant and RegionTrackingController FMUs with the controller's `setup`, all four importer
/// combinations, 100 s at h = 0.01: the plant's eta (and u) agree bitwise at every step, and the
/// loop runs to the end. With ODIN_TRAJECTORY_DIR set, each run is written as
/// `<tag>_<plant importer>_<controller importer>.csv` for comparison with other masters.
fn agree_across_importers(test: &str, tag: &str, ctrl_setup: &Setup) {
    let Some(ctrl_fmu) = controller_fmu_or_note(test) else {
        return;
    };
    let ctrl_fmi = |p: &Path| {
        FmiCrateSlave::load(p, "ctrl", ctrl_setup)
            .unwrap_or_else(|e| panic!("fmi crate, controller: {e}"))
    };
    let ctrl_fmi_rs = |p: &Path| {
        FmiRsSlave::load(p, "ctrl", ctrl_setup)
            .unwrap_or_else(|e| panic!("fmi-rs, controller: {e}"))
    };
    let runs = [
        (
            "fmi crate",
            run(
                &format!("{tag}_fmi_fmi"),
                &mut plant_fmi("plant"),
                &mut ctrl_fmi(&ctrl_fmu),
            ),
        ),
        (
            "fmi-rs",
            run(
                &format!("{tag}_fmi_rs_fmi_rs"),
                &mut plant_fmi_rs("plant"),
                &mut ctrl_fmi_rs(&ctrl_fmu),
            ),
        ),
        (
            "plant fmi crate + controller fmi-rs",
            run(
                &format!("{tag}_fmi_fmi_rs"),
                &mut plant_fmi("plant"),
                &mut ctrl_fmi_rs(&ctrl_fmu),
            ),
        ),
        (
            "plant fmi-rs + controller fmi crate",
            run(
                &format!("{tag}_fmi_rs_fmi"),
                &mut plant_fmi_rs("plant"),
                &mut ctrl_fmi(&ctrl_fmu),
            ),
        ),
    ];
    // The record (complete, or up to a failure) and the failing step agree across importers.
    let record = |r: &Result<Trajectory, LoopFailure>| match r {
        Ok(t) => (t.clone(), None),
        Err(f) => (f.partial.clone(), Some(f.k)),
    };
    let (first, first_fail) = record(&runs[0].1);
    for (label, r) in &runs[1..] {
        let (traj, fail) = record(r);
        assert_eq!(
            fail, first_fail,
            "{label} stopped at step {fail:?}, the fmi crate at {first_fail:?}"
        );
        assert_same(runs[0].0, &first, label, &traj);
    }
    if let Err(f) = &runs[0].1 {
        panic!(
            "the closed loop failed, identically (bit for bit up to step {}) through all four importer \
             combinations:\n{}",
            f.k, f.message
        );
    }
    println!("{tag}: eta(100 s) = {:?}", first.eta.last().unwrap());
}

/// The controller's defaults: Case 1, method 1 (proposed).
#[test]
fn closed_loop_case1_proposed_agrees_across_importers() {
    agree_across_importers(
        "closed_loop_case1_proposed_agrees_across_importers",
        "closed_loop",
        &Setup::default(),
    );
}

/// Case 1, method 4 (proposed without command filters).
#[test]
fn closed_loop_case1_unfiltered_agrees_across_importers() {
    let setup = Setup {
        integers: vec![("method".into(), 4)],
        ..Setup::default()
    };
    agree_across_importers(
        "closed_loop_case1_unfiltered_agrees_across_importers",
        "closed_loop_m4",
        &setup,
    );
}
