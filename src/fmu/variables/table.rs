//! How a model declares its variables: [`VarTable`], which numbers them in declaration order.
use super::{Causality, Value, Variability, Variable};

/// Builds a variable table in declaration order; the value reference of each variable is its
/// position, so the order is the ABI: append, never reorder.
#[derive(Default)]
pub struct VarTable {
    vars: Vec<Variable>,
}

impl VarTable {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    fn push(
        &mut self,
        name: String,
        causality: Causality,
        variability: Variability,
        start: Value,
        unit: Option<&'static str>,
        description: &str,
    ) -> u32 {
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            name,
            vr,
            causality,
            variability,
            start,
            unit,
            description: description.to_string(),
            min: None,
            max: None,
            dependencies: None,
            time_dependent: false,
            derivative: None,
        });
        vr
    }

    /// The derivatives `der(x)` of the states `x` at `states` (Real variables declared
    /// before), one local each, in that order: the order of the continuous states of Model
    /// Exchange. `unit(i)` is the unit of the `i`-th derivative, `deps(i)` the states and
    /// inputs it depends on directly. Returns the first value reference.
    pub fn derivatives(
        &mut self,
        states: &[u32],
        unit: impl Fn(usize) -> &'static str,
        deps: impl Fn(usize) -> Vec<u32>,
    ) -> u32 {
        let first = self.vars.len() as u32;
        for (i, &x) in states.iter().enumerate() {
            let name = format!("der({})", self.vars[x as usize].name);
            let description = format!("Time derivative of {}", self.vars[x as usize].name);
            let vr = self.push(
                name,
                Causality::Local,
                Variability::Continuous,
                Value::Real(0.0),
                Some(unit(i)),
                &description,
            );
            let v = &mut self.vars[vr as usize];
            v.derivative = Some(x);
            v.dependencies = Some(deps(i));
        }
        first
    }

    /// A Real input block `name[1..n]`, start 0; returns the first value reference.
    pub fn inputs(&mut self, name: &str, n: usize, unit: &'static str, description: &str) -> u32 {
        let first = self.vars.len() as u32;
        for i in 1..=n {
            self.push(
                format!("{name}[{i}]"),
                Causality::Input,
                Variability::Continuous,
                Value::Real(0.0),
                Some(unit),
                description,
            );
        }
        first
    }

    /// A Real output block `name[1..n]` (a scalar `name` when `n == 0`); `deps(i)` lists the
    /// inputs output `i` depends on directly (`None`: every input).
    pub fn outputs(
        &mut self,
        name: &str,
        n: usize,
        unit: &'static str,
        description: &str,
        deps: impl Fn(usize) -> Option<Vec<u32>>,
    ) -> u32 {
        let first = self.vars.len() as u32;
        let names: Vec<String> = if n == 0 {
            vec![name.to_string()]
        } else {
            (1..=n).map(|i| format!("{name}[{i}]")).collect()
        };
        for (i, nm) in names.into_iter().enumerate() {
            let vr = self.push(
                nm,
                Causality::Output,
                Variability::Continuous,
                Value::Real(0.0),
                Some(unit),
                description,
            );
            self.vars[vr as usize].dependencies = deps(i);
        }
        first
    }

    /// A Boolean output.
    pub fn boolean_output(
        &mut self,
        name: &str,
        description: &str,
        dependencies: Option<Vec<u32>>,
    ) -> u32 {
        let vr = self.push(
            name.to_string(),
            Causality::Output,
            Variability::Discrete,
            Value::Boolean(false),
            None,
            description,
        );
        self.vars[vr as usize].dependencies = dependencies;
        vr
    }

    /// Marks every output declared so far as a function of the time itself
    /// ([`Variable::time_dependent`]).
    pub fn outputs_depend_on_time(&mut self) {
        for v in self
            .vars
            .iter_mut()
            .filter(|v| v.causality == Causality::Output)
        {
            v.time_dependent = true;
        }
    }

    /// A fixed parameter.
    pub fn parameter(
        &mut self,
        name: &str,
        start: Value,
        unit: Option<&'static str>,
        description: &str,
    ) -> u32 {
        let unit = if matches!(start, Value::Real(_)) {
            unit
        } else {
            None
        };
        self.push(
            name.to_string(),
            Causality::Parameter,
            Variability::Fixed,
            start,
            unit,
            description,
        )
    }

    /// Declares the legal range of the variable `name` (for the XML's `min` and `max`).
    pub fn range(&mut self, name: &str, min: f64, max: f64) {
        if let Some(v) = self.vars.iter_mut().find(|v| v.name == name) {
            (v.min, v.max) = (Some(min), Some(max));
        }
    }

    /// The finished table.
    pub fn finish(self) -> Vec<Variable> {
        self.vars
    }
}
