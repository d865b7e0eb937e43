//! The `OdinAuv` FMU: the plant's variable table (names of `docs/interface.md`) and its model hooks.
use super::{Plant, PlantParams, PlantState};
use crate::fmu::encoding::{decode, encode};
use crate::fmu::params::{self, Param, boolean, integer, real};
use crate::fmu::variables::{Store, VarTable, Variable};
use crate::fmu::{HookResult, Model};
use crate::marine::{Vector8, odin};

/// First value references of the blocks (the table below is their only source).
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub u: u32,
    pub eta: u32,
    pub nu: u32,
    pub eta_meas: u32,
    pub nu_meas: u32,
    pub u_s: u32,
    pub params: u32,
}

/// Every number of `docs/model.md` but the vehicle's, with its source. The vehicle's
/// ([`odin::PARAMETERS`], shared with the controller's nominal model) come first.
#[rustfmt::skip]
pub const PARAMETERS: &[Param<PlantParams>] = &[
    real("deadzone_pos", "N", "Forward dead band (paper Section 4.1 (2))", |p| &mut p.limits.deadzone_pos),
    real("deadzone_neg", "N", "Reverse dead band magnitude (paper)", |p| &mut p.limits.deadzone_neg),
    real("saturation_pos", "N", "Largest forward thrust (paper)", |p| &mut p.limits.saturation_pos),
    real("saturation_neg", "N", "Largest reverse thrust magnitude (paper)", |p| &mut p.limits.saturation_neg),
    integer("fault_thruster", "Faulty thruster, 1-based (paper: T2)", |p| &mut p.fault.thruster),
    real("fault_t_start", "s", "Fault onset (paper)", |p| &mut p.fault.t_start),
    real("fault_t_full", "s", "End of the loss ramp (interpretation of the paper)", |p| &mut p.fault.t_full),
    real("fault_k_final", "1", "Final loss of effectiveness (paper)", |p| &mut p.fault.k_final),
    real("fault_ripple", "1", "Ripple amplitude of the loss (paper)", |p| &mut p.fault.ripple),
    real("fault_ripple_omega", "rad/s", "Ripple frequency (paper: pi/5)", |p| &mut p.fault.ripple_omega),
    real("current_mu", "1/s", "Gauss-Markov rate of the current speed (interpretation)", |p| &mut p.current.mu),
    real("current_w_mean", "m/s2", "Mean of the speed's driving noise (paper: 1)", |p| &mut p.current.w_mean),
    real("current_w_variance", "m2/s2", "Variance of the speed's driving noise (paper: 2)", |p| &mut p.current.w_variance),
    real("current_phase_variance", "deg2/s2", "Variance of the direction's driving noise (paper: 50)", |p| &mut p.current.phase_variance_deg),
    real("current_v_max", "m/s", "Speed limit of the current (interpretation)", |p| &mut p.current.v_max),
    real("current_v0", "m/s", "Initial current speed (interpretation: 1/mu)", |p| &mut p.current.v0),
    real("current_psi0", "rad", "Initial current direction (interpretation)", |p| &mut p.current.psi0),
    real("current_sample_time", "s", "Sample time of the current process (interpretation)", |p| &mut p.current.sample_time),
    real("noise_eta_variance", "1", "Variance of the white noise on eta, m2 or rad2 (paper: 0.05)", |p| &mut p.noise.eta_variance),
    real("noise_eta_cutoff", "rad/s", "Low-pass cut-off on eta (paper: 2)", |p| &mut p.noise.eta_cutoff),
    real("noise_nu_variance", "1", "Variance of the white noise on nu, m2/s2 or rad2/s2 (paper: 0.01)", |p| &mut p.noise.nu_variance),
    real("noise_nu_cutoff", "rad/s", "Low-pass cut-off on nu (paper: 1)", |p| &mut p.noise.nu_cutoff),
    real("noise_sample_time", "s", "Sample time of the noise (interpretation)", |p| &mut p.noise.sample_time),
    real("eta0[1]", "m", "Initial x (paper Section 4.1 (7))", |p| &mut p.eta0[0]),
    real("eta0[2]", "m", "Initial y (paper)", |p| &mut p.eta0[1]),
    real("eta0[3]", "m", "Initial z (paper)", |p| &mut p.eta0[2]),
    real("eta0[4]", "rad", "Initial roll (paper: pi/18)", |p| &mut p.eta0[3]),
    real("eta0[5]", "rad", "Initial pitch (paper: pi/18)", |p| &mut p.eta0[4]),
    real("eta0[6]", "rad", "Initial yaw (paper: pi/9)", |p| &mut p.eta0[5]),
    real("eta_dot0[1]", "m/s", "Initial x rate (paper)", |p| &mut p.eta_dot0[0]),
    real("eta_dot0[2]", "m/s", "Initial y rate (paper)", |p| &mut p.eta_dot0[1]),
    real("eta_dot0[3]", "m/s", "Initial z rate (paper)", |p| &mut p.eta_dot0[2]),
    real("eta_dot0[4]", "rad/s", "Initial roll rate (paper)", |p| &mut p.eta_dot0[3]),
    real("eta_dot0[5]", "rad/s", "Initial pitch rate (paper)", |p| &mut p.eta_dot0[4]),
    real("eta_dot0[6]", "rad/s", "Initial yaw rate (paper)", |p| &mut p.eta_dot0[5]),
    real("solver_step", "s", "RK4 step inside each communication step (interpretation)", |p| &mut p.solver_step),
    integer("noise_seed", "Seed of measurement noise and current", |p| &mut p.seed),
    boolean("noise_enabled", "Measurement noise on", |p| &mut p.noise_enabled),
    boolean("current_enabled", "Ocean current on", |p| &mut p.current_enabled),
    boolean("fault_enabled", "T2 fault on", |p| &mut p.fault_enabled),
    integer("noise_reading", "What the noise variances mean: 1 variance of each white sample, 2 spectral density, 3 variance of the filtered noise (interpretation)", |p| &mut p.noise.reading),
    integer("noise_channels", "Signals that carry noise, bit i-1 for eta[i] (i <= 6) and bit i+5 for nu[i] (4095: all)", |p| &mut p.noise.channels),
    integer("noise_filter", "Low-pass discretisation: 1 exact for a held input, 2 explicit Euler (interpretation)", |p| &mut p.noise.filter),
];

fn table() -> (Vec<Variable>, Layout) {
    let mut t = VarTable::new();
    let u = t.inputs("u", 8, "N", "Commanded thrust of T1..T8");
    let none = |_| Some(vec![]);
    let eta = t.outputs(
        "eta",
        6,
        "m",
        "True pose [x, y, z, phi, theta, psi] (m, rad)",
        none,
    );
    let nu = t.outputs(
        "nu",
        6,
        "m/s",
        "True body velocity [u, v, w, p, q, r] (m/s, rad/s)",
        none,
    );
    let eta_meas = t.outputs(
        "eta_meas",
        6,
        "m",
        "Measured pose: eta + filtered noise",
        none,
    );
    let nu_meas = t.outputs(
        "nu_meas",
        6,
        "m/s",
        "Measured velocity: nu + filtered noise",
        none,
    );
    let u_s = t.outputs(
        "u_s",
        8,
        "N",
        "Thrust after dead zone and saturation, before the fault",
        |i| Some(vec![u + i as u32]),
    );
    let params = params::declare(&mut t, &params::reals(odin::PARAMETERS));
    params::declare(&mut t, PARAMETERS);
    t.range("fault_thruster", 1.0, 8.0);
    t.range("noise_reading", 1.0, 3.0);
    t.range("noise_channels", 0.0, 4095.0);
    t.range("noise_filter", 1.0, 2.0);
    let mut vars = t.finish();
    // Angles and angular rates: the blocks above carry the unit of their first three entries.
    for base in [eta, eta_meas] {
        for i in 3..6 {
            vars[(base + i) as usize].unit = Some("rad");
        }
    }
    for base in [nu, nu_meas] {
        for i in 3..6 {
            vars[(base + i) as usize].unit = Some("rad/s");
        }
    }
    (
        vars,
        Layout {
            u,
            eta,
            nu,
            eta_meas,
            nu_meas,
            u_s,
            params,
        },
    )
}

crate::model_info! {
    identifier: "OdinAuv",
    description: "ODIN AUV, 6 DOF (Fossen), eight thrusters with dead zone, saturation and a T2 fault, ocean current and measurement noise",
    table: table,
    new: || Box::new(OdinAuv { sim: None, layout: layout() }),
    default_experiment: (0.0, 100.0, 0.01),
    equations: include_str!("equations.html"),
}

/// The plant FMU's model: a [`Plant`] once initialized.
#[derive(Clone)]
pub struct OdinAuv {
    sim: Option<Plant>,
    layout: Layout,
}

impl OdinAuv {
    fn sim(&mut self) -> Result<&mut Plant, String> {
        self.sim
            .as_mut()
            .ok_or_else(|| "the model is not initialized".to_string())
    }
}

impl Model for OdinAuv {
    fn initialize(&mut self, v: &Store, t0: f64) -> Result<(), String> {
        let vehicle = params::reals(odin::PARAMETERS);
        let rest = self.layout.params + vehicle.len() as u32;
        let p = PlantParams {
            odin: params::read(v, self.layout.params, &vehicle),
            ..params::read(v, rest, PARAMETERS)
        };
        p.validate()?;
        p.check_span("a start time", t0.abs(), false)?;
        let mut sim = Plant::new(&p);
        sim.set_time(t0);
        self.sim = Some(sim);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Store, _t: f64) -> HookResult {
        let l = self.layout;
        let u = Vector8::from(v.reals::<8>(l.u));
        let sim = self.sim()?;
        let (eta_m, nu_m) = sim.measured();
        let (eta, nu, u_s) = (sim.eta(), sim.nu(), sim.u_s(&u));
        v.set_reals(l.eta, eta.as_slice());
        v.set_reals(l.nu, nu.as_slice());
        v.set_reals(l.eta_meas, eta_m.as_slice());
        v.set_reals(l.nu_meas, nu_m.as_slice());
        v.set_reals(l.u_s, u_s.as_slice());
        Ok(None)
    }

    fn do_step(&mut self, v: &mut Store, t: f64, h: f64) -> HookResult {
        let u = Vector8::from(v.reals::<8>(self.layout.u));
        let sim = self.sim()?;
        sim.params().check_span("a communication step", h, true)?;
        let before = sim.state().clone();
        sim.do_step(t, h, &u);
        if sim.state().x.iter().any(|x| !x.is_finite()) {
            sim.set_state(before);
            return Err(format!(
                "the state became non-finite between t = {t:e} s and {:e} s; the state at t = {t:e} s is kept",
                t + h
            ));
        }
        sim.set_time(t + h);
        Ok(None)
    }

    fn save(&self) -> Vec<u8> {
        self.sim
            .as_ref()
            .map(|s| encode(s.state()))
            .unwrap_or_default()
    }

    fn restore(&mut self, bytes: &[u8], t: f64) -> Result<(), String> {
        let s: PlantState = decode(bytes)?;
        let sim = self.sim()?;
        sim.check_state(&s, t)?;
        sim.set_state(s);
        Ok(())
    }

    fn boxed_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
