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
    /// `der(eta[1])` .. `der(nu[6])`: the state derivatives, in the order of the continuous
    /// states `[eta; nu]` of Model Exchange.
    pub der: u32,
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
    // Appended: the value references above stay.
    let states: Vec<u32> = (eta..eta + 6).chain(nu..nu + 6).collect();
    let der = t.derivatives(
        &states,
        |i| DER_UNITS[i],
        |i| {
            let (angles, rates) = (eta + 3..eta + 6, nu..nu + 6);
            match i {
                // R_zyx(phi, theta, psi) times the linear velocity.
                0..3 => angles.chain(nu..nu + 3).collect(),
                // T_zyx(phi, theta) times the angular velocity.
                3..6 => [eta + 3, eta + 4]
                    .into_iter()
                    .chain(nu + 3..nu + 6)
                    .collect(),
                // The restoring forces (phi, theta), the current's rotation (all three angles),
                // every velocity, and the thrust.
                _ => angles.chain(rates).chain(u..u + 8).collect(),
            }
        },
    );
    let mut vars = t.finish();
    // The fault's k_f(t) makes der(nu) a function of the time itself.
    for v in &mut vars[(der + 6) as usize..(der + 12) as usize] {
        v.time_dependent = true;
    }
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
            der,
        },
    )
}

/// The names of the state derivatives, for messages.
const DER_NAMES: [&str; 12] = [
    "der(eta[1])",
    "der(eta[2])",
    "der(eta[3])",
    "der(eta[4])",
    "der(eta[5])",
    "der(eta[6])",
    "der(nu[1])",
    "der(nu[2])",
    "der(nu[3])",
    "der(nu[4])",
    "der(nu[5])",
    "der(nu[6])",
];

/// The units of `der(eta[1])` .. `der(nu[6])`.
const DER_UNITS: [&str; 12] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2",
    "rad/s2",
];

crate::model_info! {
    identifier: "OdinAuv",
    description: "ODIN AUV, 6 DOF (Fossen), eight thrusters with dead zone, saturation and a T2 fault, ocean current and measurement noise",
    table: table,
    new: || Box::new(OdinAuv { sim: None, layout: layout(), model_exchange: false }),
    default_experiment: (0.0, 100.0, 0.01),
    equations: include_str!("equations.html"),
    model_exchange: true,
}

/// The plant FMU's model: a [`Plant`] once initialized.
#[derive(Clone)]
pub struct OdinAuv {
    sim: Option<Plant>,
    layout: Layout,
    /// Runs as Model Exchange ([`crate::plant::me`]): the processes advance at events only,
    /// and an FMU state also keeps the anchor.
    model_exchange: bool,
}

/// What a Model Exchange FMU state keeps of the plant: its state and the anchor's angles.
type MeState = (PlantState, [f64; 3]);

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
        if self.model_exchange {
            // The samples that hold at the start time, as the first CS step draws them.
            sim.update_discrete()?;
        }
        self.sim = Some(sim);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Store, _t: f64) -> HookResult {
        let l = self.layout;
        let u = Vector8::from(v.reals::<8>(l.u));
        let me = self.model_exchange;
        let sim = self.sim()?;
        let (eta_m, nu_m) = if me {
            sim.measured_held()
        } else {
            // CS holds the body-frame current from the step's start: the derivative reported
            // is f at the current state.
            sim.completed_integrator_step();
            sim.measured()
        };
        let (eta, nu, u_s) = (sim.eta(), sim.nu(), sim.u_s(&u));
        let der = sim.derivatives(&u);
        if let Some(i) = der.iter().position(|d| !d.is_finite()) {
            // Nothing is written: the outputs keep their last values.
            return Err(format!(
                "{} = {:e} at t = {:e} s: the state is out of the model's range",
                DER_NAMES[i],
                der[i],
                sim.time()
            ));
        }
        v.set_reals(l.der, &der);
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
        match &self.sim {
            Some(s) if self.model_exchange => encode(&(s.state(), s.anchor_angles())),
            Some(s) => encode(s.state()),
            None => Vec::new(),
        }
    }

    fn restore(&mut self, bytes: &[u8], t: f64) -> Result<(), String> {
        let (s, anchor) = if self.model_exchange {
            let (s, anchor): MeState = decode(bytes)?;
            (s, Some(anchor))
        } else {
            (decode(bytes)?, None)
        };
        if let Some(a) = anchor.iter().flatten().find(|a| !a.is_finite()) {
            return Err(format!("the anchor's angle {a:e} rad is not finite"));
        }
        let sim = self.sim()?;
        sim.check_state(&s, t)?;
        sim.set_state(s);
        if let Some(a) = anchor {
            sim.set_anchor(a);
        }
        Ok(())
    }

    fn enter_model_exchange(&mut self) {
        self.model_exchange = true;
    }

    fn continuous_states(&self, x: &mut [f64]) {
        if let Some(s) = &self.sim {
            x.copy_from_slice(s.x());
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let (Some(s), Ok(x)) = (&mut self.sim, x.try_into()) {
            s.set_x(x);
        }
    }

    fn set_time(&mut self, t: f64) {
        if let Some(s) = &mut self.sim {
            s.set_time(t);
        }
    }

    fn derivatives(&mut self, v: &Store, dx: &mut [f64]) -> Result<(), String> {
        let u = Vector8::from(v.reals::<8>(self.layout.u));
        dx.copy_from_slice(&self.sim()?.derivatives(&u));
        Ok(())
    }

    fn completed_integrator_step(&mut self) {
        if let Some(s) = &mut self.sim {
            s.completed_integrator_step();
        }
    }

    fn update_discrete(&mut self) -> Result<Option<f64>, String> {
        self.sim()?.update_discrete()
    }

    fn boxed_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
