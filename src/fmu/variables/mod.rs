//! Model variables: one table per model, the single source of the value references, the
//! XML and the start values, and the store of their current values.
use serde::{Deserialize, Serialize};

/// FMI 2 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// FMI 2 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// A value (also the start value of a variable).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The FMI type name of the value.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }

    /// The number of a Real.
    pub fn as_real(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            _ => None,
        }
    }

    /// The number of an Integer.
    pub fn as_integer(&self) -> Option<i32> {
        match self {
            Value::Integer(x) => Some(*x),
            _ => None,
        }
    }

    /// The text of a String.
    pub fn as_text(&self) -> Option<String> {
        match self {
            Value::String(s) => Some(s.clone()),
            _ => None,
        }
    }

    /// The truth of a Boolean.
    pub fn as_boolean(&self) -> Option<bool> {
        match self {
            Value::Boolean(b) => Some(*b),
            _ => None,
        }
    }
}

/// One model variable.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Structured name, `u[1]`.
    pub name: String,
    /// Value reference: its index in the table (unique across types).
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// The start value; its type is the variable's type. Outputs start at this value too,
    /// but it is not written to the XML (their `initial` is `calculated`).
    pub start: Value,
    /// Unit (Real only), one of [`UNITS`].
    pub unit: Option<&'static str>,
    /// Description, with the source of the number for parameters.
    pub description: String,
    /// Lowest legal value (Real, Integer), checked by the model at initialization; in the XML.
    pub min: Option<f64>,
    /// Highest legal value (Real, Integer), likewise.
    pub max: Option<f64>,
    /// Value references of the inputs an output depends on directly; `None`: all inputs.
    pub dependencies: Option<Vec<u32>>,
    /// An output that is a function of the time itself, not only through the state (the
    /// controller's funnel and reference, the guidance's trajectory): FMI 3.0, which declares
    /// `time`, lists it among the output's dependencies.
    pub time_dependent: bool,
}

/// The SI units used, with their `BaseUnit` exponents (kg, m, s, rad) and factor.
pub const UNITS: &[(&str, [i32; 4], f64)] = &[
    ("1", [0, 0, 0, 0], 1.0),
    ("s", [0, 0, 1, 0], 1.0),
    ("1/s", [0, 0, -1, 0], 1.0),
    ("m", [0, 1, 0, 0], 1.0),
    ("rad", [0, 0, 0, 1], 1.0),
    ("m/s", [0, 1, -1, 0], 1.0),
    ("m/s2", [0, 1, -2, 0], 1.0),
    ("rad/s", [0, 0, -1, 1], 1.0),
    ("rad/s2", [0, 0, -2, 1], 1.0),
    ("kg", [1, 0, 0, 0], 1.0),
    ("kg.m2", [1, 2, 0, 0], 1.0),
    ("N", [1, 1, -2, 0], 1.0),
    ("N.m", [1, 2, -2, 0], 1.0),
    ("N.s/m", [1, 0, -1, 0], 1.0),
    ("N/s2", [1, 1, -4, 0], 1.0),
    ("N.s2/m2", [1, -1, 0, 0], 1.0),
    ("N.m.s", [1, 2, -1, 0], 1.0),
    ("N.m.s2", [1, 2, 0, 0], 1.0),
    ("m2/s2", [0, 2, -2, 0], 1.0),
    ("deg2/s2", [0, 0, -2, 2], 3.046_174_197_867_086e-4),
];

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
        });
        vr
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

/// A run of a table that a standard with arrays (FMI 3.0) shows as one variable: `name[1]` to
/// `name[n]` at consecutive value references, alike in all but the index and the start value
/// (causality, variability, type, unit, description, range). Every other variable is a block
/// of its own (`array == false`). A vector whose elements have different units (a pose in m
/// and rad) is not an array: an array has one unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// The array's name (`u` for `u[1]`..`u[8]`), or the variable's.
    pub name: String,
    /// The value reference of the first element.
    pub first: u32,
    /// The number of elements (1 for a scalar).
    pub len: u32,
    /// Whether the block is an array (even one of length 1 would be).
    pub array: bool,
}

impl Block {
    /// The value references of the elements, in order.
    pub fn elements(&self) -> std::ops::Range<u32> {
        self.first..self.first + self.len
    }
}

/// A table cut into [`Block`]s, with the block that starts at each value reference.
#[derive(Clone, Debug, Default)]
pub struct Blocks {
    list: Vec<Block>,
    starting_at: Vec<Option<u32>>,
}

/// `name[i]` split into `name` and `i`.
fn indexed(name: &str) -> Option<(&str, u32)> {
    let (base, rest) = name.split_once('[')?;
    let i = rest.strip_suffix(']')?.parse().ok()?;
    Some((base, i))
}

/// Whether `b` can follow `a` in one array (all but name and start alike).
fn alike(a: &Variable, b: &Variable) -> bool {
    a.causality == b.causality
        && a.variability == b.variability
        && a.start.type_name() == b.start.type_name()
        && a.unit == b.unit
        && a.description == b.description
        && a.min == b.min
        && a.max == b.max
}

impl Blocks {
    /// The blocks of a table, in table order.
    pub fn new(vars: &[Variable]) -> Self {
        let mut list: Vec<Block> = Vec::new();
        let mut i = 0;
        while i < vars.len() {
            // The whole run `name[1]`, `name[2]`, ...; an array only if all of it is alike.
            let mut len = 1;
            if let Some((base, 1)) = indexed(&vars[i].name) {
                while i + len < vars.len()
                    && indexed(&vars[i + len].name) == Some((base, len as u32 + 1))
                {
                    len += 1;
                }
            }
            if !vars[i..i + len].iter().all(|v| alike(&vars[i], v)) {
                len = 1;
            }
            let array = len > 1;
            let name = match indexed(&vars[i].name) {
                Some((base, _)) if array => base.to_string(),
                _ => vars[i].name.clone(),
            };
            list.push(Block {
                name,
                first: vars[i].vr,
                len: len as u32,
                array,
            });
            i += len;
        }
        let mut starting_at = vec![None; vars.len()];
        for (k, b) in list.iter().enumerate() {
            starting_at[b.first as usize] = Some(k as u32);
        }
        Self { list, starting_at }
    }

    /// Every block, in table order.
    pub fn iter(&self) -> impl Iterator<Item = &Block> {
        self.list.iter()
    }

    /// The block whose first element is `vr` (its value reference as an array variable).
    pub fn starting_at(&self, vr: u32) -> Option<&Block> {
        let k = (*self.starting_at.get(vr as usize)?)?;
        self.list.get(k as usize)
    }

    /// The block that holds element `vr`.
    pub fn holding(&self, vr: u32) -> Option<&Block> {
        self.list.iter().find(|b| b.elements().contains(&vr))
    }
}

/// The current values of a model's variables, indexed by value reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Store {
    values: Vec<Value>,
}

impl Store {
    /// Every variable at its start value.
    pub fn new(vars: &[Variable]) -> Self {
        Self {
            values: vars.iter().map(|v| v.start.clone()).collect(),
        }
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The value at `vr`.
    pub fn value(&self, vr: u32) -> Option<&Value> {
        self.values.get(vr as usize)
    }

    /// Replaces the value at `vr` (the caller checked the type).
    pub fn set_value(&mut self, vr: u32, v: Value) {
        self.values[vr as usize] = v;
    }

    /// A Real (0 if `vr` is not a Real: the model's own value references are trusted).
    pub fn real(&self, vr: u32) -> f64 {
        match self.values.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        }
    }

    /// `N` consecutive Reals from `vr`.
    pub fn reals<const N: usize>(&self, vr: u32) -> [f64; N] {
        std::array::from_fn(|i| self.real(vr + i as u32))
    }

    /// Writes a Real.
    pub fn set_real(&mut self, vr: u32, x: f64) {
        if let Some(Value::Real(v)) = self.values.get_mut(vr as usize) {
            *v = x;
        }
    }

    /// Writes consecutive Reals from `vr`.
    pub fn set_reals(&mut self, vr: u32, xs: &[f64]) {
        for (i, x) in xs.iter().enumerate() {
            self.set_real(vr + i as u32, *x);
        }
    }

    /// An Integer.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.values.get(vr as usize) {
            Some(Value::Integer(x)) => *x,
            _ => 0,
        }
    }

    /// A Boolean.
    pub fn boolean(&self, vr: u32) -> bool {
        matches!(self.values.get(vr as usize), Some(Value::Boolean(true)))
    }

    /// Writes a Boolean.
    pub fn set_boolean(&mut self, vr: u32, b: bool) {
        if let Some(Value::Boolean(v)) = self.values.get_mut(vr as usize) {
            *v = b;
        }
    }
}

/// Finds a variable by name (tests, tools).
pub fn find<'a>(vars: &'a [Variable], name: &str) -> Option<&'a Variable> {
    vars.iter().find(|v| v.name == name)
}

/// A GUID derived from everything the XML says of the variables (names, value references,
/// types, causality, variability, units, starts): a changed table gets a new GUID, and a host
/// holding an old `.fmu` is refused at `fmi2Instantiate`.
pub fn guid(identifier: &str, vars: &[Variable]) -> String {
    let mut text = identifier.to_string();
    for v in vars {
        text.push_str(&format!(
            "|{}:{}:{:?}:{:?}:{:?}:{:?}:{:?}:{:?}:{:?}:{}",
            v.name,
            v.vr,
            v.causality,
            v.variability,
            v.unit,
            v.start,
            v.dependencies,
            v.min,
            v.max,
            v.time_dependent
        ));
    }
    let h = |seed: u64| {
        text.bytes()
            .fold(seed, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
    };
    let (a, b) = (h(0xcbf2_9ce4_8422_2325), h(0x8422_2325_cbf2_9ce4));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}
