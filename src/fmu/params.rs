//! Parameters as a table of names, units, sources and struct fields: the model's `Default`
//! is the single source of the start values, the table the single source of the names.
use super::variables::{Store, Value, VarTable};

/// Where a parameter lives in the model's parameter struct `P`.
pub enum Field<P> {
    Real(fn(&mut P) -> &mut f64),
    Integer(fn(&mut P) -> &mut i32),
    Boolean(fn(&mut P) -> &mut bool),
}

/// One parameter.
pub struct Param<P> {
    /// Variable name.
    pub name: &'static str,
    /// Unit (Reals).
    pub unit: &'static str,
    /// Meaning and source of the default.
    pub description: &'static str,
    /// The field.
    pub field: Field<P>,
}

/// Shorthand for a Real parameter.
pub const fn real<P>(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    f: fn(&mut P) -> &mut f64,
) -> Param<P> {
    Param {
        name,
        unit,
        description,
        field: Field::Real(f),
    }
}

/// Shorthand for an Integer parameter.
pub const fn integer<P>(
    name: &'static str,
    description: &'static str,
    f: fn(&mut P) -> &mut i32,
) -> Param<P> {
    Param {
        name,
        unit: "",
        description,
        field: Field::Integer(f),
    }
}

/// Shorthand for a Boolean parameter.
pub const fn boolean<P>(
    name: &'static str,
    description: &'static str,
    f: fn(&mut P) -> &mut bool,
) -> Param<P> {
    Param {
        name,
        unit: "",
        description,
        field: Field::Boolean(f),
    }
}

/// One Real parameter as a plain row: name, unit, description, field (the form in which a pure
/// module lists its parameters without FMI types).
pub type Row<P> = (
    &'static str,
    &'static str,
    &'static str,
    fn(&mut P) -> &mut f64,
);

/// Real parameters from [`Row`]s.
pub fn reals<P>(rows: &[Row<P>]) -> Vec<Param<P>> {
    rows.iter().map(|&(n, u, d, f)| real(n, u, d, f)).collect()
}

/// Appends the parameters to `table` with `P::default()` as start; returns the first value reference.
pub fn declare<P: Default>(table: &mut VarTable, params: &[Param<P>]) -> u32 {
    let mut defaults = P::default();
    let mut first = None;
    for p in params {
        let start = match &p.field {
            Field::Real(f) => Value::Real(*f(&mut defaults)),
            Field::Integer(f) => Value::Integer(*f(&mut defaults)),
            Field::Boolean(f) => Value::Boolean(*f(&mut defaults)),
        };
        let vr = table.parameter(p.name, start, Some(p.unit), p.description);
        first.get_or_insert(vr);
    }
    first.unwrap_or(0)
}

/// Reads the parameters from the store into a `P` (starting from its default).
pub fn read<P: Default>(store: &Store, first: u32, params: &[Param<P>]) -> P {
    let mut out = P::default();
    for (i, p) in params.iter().enumerate() {
        let vr = first + i as u32;
        match &p.field {
            Field::Real(f) => *f(&mut out) = store.real(vr),
            Field::Integer(f) => *f(&mut out) = store.integer(vr),
            Field::Boolean(f) => *f(&mut out) = store.boolean(vr),
        }
    }
    out
}
