//! The `OdinGuidance` FMU: the paper's trajectory ([`Helix`]) as outputs, its three numbers as
//! parameters (start values: the paper's).
use crate::fmu::params::{self, Param, real};
use crate::fmu::variables::{Store, VarTable, Variable};
use crate::fmu::{HookResult, Model};
use crate::trajectory::Helix;

/// First value references of the blocks.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub eta_d: u32,
    pub eta_d_dot: u32,
    pub eta_d_ddot: u32,
    pub params: u32,
}

/// The helix's numbers (defaults: the paper's).
#[rustfmt::skip]
pub const PARAMETERS: &[Param<Helix>] = &[
    real("radius", "m", "Radius r of the helix (paper Section 4.1 (6): 3)", |p| &mut p.radius),
    real("omega", "rad/s", "Angular rate w of the helix (paper: 0.15)", |p| &mut p.omega),
    real("heave_rate", "m/s", "Heave rate v_z, z down (paper: -0.2: the reference rises)", |p| &mut p.heave_rate),
];

fn table() -> (Vec<Variable>, Layout) {
    let mut t = VarTable::new();
    // No inputs: every output is a function of time alone.
    let none = |_| Some(vec![]);
    let eta_d = t.outputs(
        "eta_d",
        6,
        "m",
        "Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)",
        none,
    );
    let eta_d_dot = t.outputs(
        "eta_d_dot",
        6,
        "m/s",
        "Its time derivative (m/s, rad/s)",
        none,
    );
    let eta_d_ddot = t.outputs(
        "eta_d_ddot",
        6,
        "m/s2",
        "Its second time derivative (m/s2, rad/s2)",
        none,
    );
    t.outputs_depend_on_time();
    let params = params::declare(&mut t, PARAMETERS);
    let mut vars = t.finish();
    for i in 3..6 {
        vars[(eta_d + i) as usize].unit = Some("rad");
        vars[(eta_d_dot + i) as usize].unit = Some("rad/s");
        vars[(eta_d_ddot + i) as usize].unit = Some("rad/s2");
    }
    (
        vars,
        Layout {
            eta_d,
            eta_d_dot,
            eta_d_ddot,
            params,
        },
    )
}

crate::model_info! {
    identifier: "OdinGuidance",
    description: "Guidance block for the ODIN AUV: the desired trajectory of J. Mar. Sci. Eng. 2023 Section 4.1 (6), for a RegionTrackingController with reference = 2",
    table: table,
    new: || Box::new(OdinGuidance { helix: None, layout: layout() }),
    default_experiment: (0.0, 100.0, 0.01),
    equations: include_str!("equations.html"),
    model_exchange: true,
}

/// The guidance FMU's model: the helix, once initialized. No state of its own.
#[derive(Clone)]
pub struct OdinGuidance {
    helix: Option<Helix>,
    layout: Layout,
}

impl Model for OdinGuidance {
    fn initialize(&mut self, v: &Store, _t0: f64) -> Result<(), String> {
        let helix: Helix = params::read(v, self.layout.params, PARAMETERS);
        helix.validate()?;
        self.helix = Some(helix);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Store, t: f64) -> HookResult {
        let l = self.layout;
        let helix = self
            .helix
            .ok_or_else(|| "the model is not initialized".to_string())?;
        let (pos, vel) = helix.at(t);
        let acc = helix.ddot_at(t);
        if ![pos, vel, acc].iter().flatten().all(|x| x.is_finite()) {
            return Err(format!(
                "the trajectory is not finite at t = {t:e} with radius = {:e}, omega = {:e}, \
                 heave_rate = {:e}: the outputs are kept",
                helix.radius, helix.omega, helix.heave_rate
            ));
        }
        v.set_reals(l.eta_d, pos.as_slice());
        v.set_reals(l.eta_d_dot, vel.as_slice());
        v.set_reals(l.eta_d_ddot, acc.as_slice());
        Ok(None)
    }

    fn do_step(&mut self, _v: &mut Store, _t: f64, _h: f64) -> HookResult {
        // Nothing to integrate: the core advances the clock, and the outputs at the new time
        // are calculated when they are read.
        Ok(None)
    }

    fn save(&self) -> Vec<u8> {
        // No state: the helix comes from the parameters, which the variables carry.
        Vec::new()
    }

    fn restore(&mut self, bytes: &[u8], _t: f64) -> Result<(), String> {
        if bytes.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "corrupt model state: the guidance has no state, but the model part has {} bytes",
                bytes.len()
            ))
        }
    }

    fn boxed_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
