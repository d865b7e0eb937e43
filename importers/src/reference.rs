//! In-process references for the importer runs: the plant as [`Plant`] (no FMI), and a
//! small deterministic feedback law that stands in for the controller so that the closed-loop
//! master can be checked before `RegionTrackingController.fmu` exists.
use crate::{LogEntry, Slave, Trajectory, indexed};
use odin_fmu::marine::Vector8;
use odin_fmu::plant::{Plant, PlantParams};

/// A thrust vector with every regime of the thrusters: linear, forward and reverse dead zone,
/// forward and reverse saturation (T2, the faulty one, is linear).
pub const OPEN_LOOP_U: [f64; 8] = [30.0, 60.0, -40.0, 5.0, 170.0, -120.0, -10.0, 25.0];

/// `eta` after `n` open-loop steps of `h` with constant `u` (`do_step(k h, h)`).
pub fn open_loop(p: &PlantParams, u: &[f64; 8], h: f64, n: usize) -> [f64; 6] {
    let mut sim = Plant::new(p);
    let u = Vector8::from(*u);
    for k in 0..n {
        sim.do_step(k as f64 * h, h, &u);
    }
    let mut eta = [0.0; 6];
    eta.copy_from_slice(sim.eta().as_slice());
    eta
}

/// The stand-in controller law: a bounded PD-like map from the 12 measurements to 8 thrusts.
/// Not a good controller; it only has to be deterministic, depend on every input and keep the
/// vehicle's state finite for 100 s.
pub fn stand_in_law(meas: &[f64; 12]) -> [f64; 8] {
    let (eta, nu) = (&meas[..6], &meas[6..]);
    let mut u = [0.0; 8];
    for (j, uj) in u.iter_mut().enumerate() {
        let (a, b) = (j % 6, (j + 3) % 6);
        let v = 40.0 - 30.0 * eta[a] - 20.0 * nu[a] + 10.0 * eta[b] - 5.0 * nu[b];
        *uj = v.clamp(-150.0, 190.0);
    }
    u
}

/// The closed loop of [`crate::closed_loop`] run in-process: `Plant::measured` at `t_k`,
/// [`stand_in_law`], `Plant::do_step(t_k, h)`.
pub fn closed_loop(p: &PlantParams, h: f64, n: usize) -> Trajectory {
    let mut sim = Plant::new(p);
    let mut traj = Trajectory {
        h,
        eta: Vec::with_capacity(n + 1),
        u: Vec::with_capacity(n),
    };
    let eta_of = |sim: &Plant| {
        let mut e = [0.0; 6];
        e.copy_from_slice(sim.eta().as_slice());
        e
    };
    for k in 0..n {
        let (em, nm) = sim.measured();
        let mut meas = [0.0; 12];
        meas[..6].copy_from_slice(em.as_slice());
        meas[6..].copy_from_slice(nm.as_slice());
        let u = stand_in_law(&meas);
        traj.eta.push(eta_of(&sim));
        traj.u.push(u);
        sim.do_step(k as f64 * h, h, &Vector8::from(u));
    }
    traj.eta.push(eta_of(&sim));
    traj
}

/// [`stand_in_law`] as a [`Slave`] with the controller FMU's variable names
/// (`eta_meas[1..6]`, `nu_meas[1..6]` inputs, `u[1..8]` outputs; direct feedthrough).
#[derive(Default)]
pub struct StandInController {
    meas: [f64; 12],
    time: f64,
}

impl Slave for StandInController {
    fn importer(&self) -> &'static str {
        "in-process stand-in controller"
    }

    fn value_references(&self, names: &[String]) -> Result<Vec<u32>, String> {
        let all = [
            indexed("eta_meas", 6),
            indexed("nu_meas", 6),
            indexed("u", 8),
        ]
        .concat();
        names
            .iter()
            .map(|n| {
                all.iter()
                    .position(|a| a == n)
                    .map(|i| i as u32)
                    .ok_or_else(|| format!("no variable {n}"))
            })
            .collect()
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        for (&vr, &v) in vrs.iter().zip(values) {
            *self
                .meas
                .get_mut(vr as usize)
                .ok_or_else(|| format!("vr {vr} is not an input"))? = v;
        }
        Ok(())
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let u = stand_in_law(&self.meas);
        for (&vr, v) in vrs.iter().zip(values) {
            *v = match vr {
                0..=11 => self.meas[vr as usize],
                12..=19 => u[vr as usize - 12],
                _ => return Err(format!("no vr {vr}")),
            };
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        if (t - self.time).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(format!("doStep at t = {t}, expected {}", self.time));
        }
        self.time = t + h;
        Ok(())
    }

    fn messages(&self) -> Vec<LogEntry> {
        vec![]
    }
}
