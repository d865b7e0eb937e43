//! Model variables: one table per model, the single source of the value references, the
//! model descriptions and the start values. The rooms: what a variable is (here), its
//! [`value`], the [`table`] a model declares, the [`blocks`] of a table (arrays) and the
//! [`store`] of the current values.
pub mod blocks;
pub mod store;
pub mod table;
pub mod value;

pub use blocks::{Block, Blocks};
pub use store::Store;
pub use table::VarTable;
pub use value::Value;

/// A variable's causality (the four both standards have in common).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// A variable's variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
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
    /// A state derivative `der(x)`: the value reference of its state `x` (Model Exchange).
    pub derivative: Option<u32>,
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

/// The state derivatives of a table, in the order of the continuous states.
pub fn derivatives(vars: &[Variable]) -> impl Iterator<Item = &Variable> {
    vars.iter().filter(|v| v.derivative.is_some())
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
        // Only a state derivative says more (the tables without one keep their GUIDs).
        if let Some(x) = v.derivative {
            text.push_str(&format!(":der:{x}"));
        }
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
