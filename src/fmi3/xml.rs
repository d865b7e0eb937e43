//! The FMI 3.0 `modelDescription.xml`, generated from the same variable tables as FMI 2.0's
//! and written through rust-fmi's typed model description
//! (`fmi-schema`): no XML is assembled by hand here, the only text work is the indentation.
//!
//! Each [`Block`] of the table is one variable: an array (`u`, with `<Dimension start="8"/>`)
//! or a scalar; its value reference is its first element's. `time` is the independent
//! variable ([`TIME_VR`]). `fmi-schema` 0.8 has no `unit` attribute on `Float64` variables, so
//! the unit comes through a declared type: one `Float64Type` per unit, named after it
//! ([`type_name`]).
use super::exports::TIME_VR;
use crate::fmu::variables::{Block, Causality as C, UNITS, Value, Variability as V, Variable};
use crate::fmu::{LOG_CATEGORIES, ModelInfo};
use fmi_schema::fmi3::{
    BaseUnit, Category, Causality, DefaultExperiment, DependenciesKind, Dimension, Float64Type,
    Fmi3CoSimulation, Fmi3ModelDescription, Fmi3ModelExchange, Fmi3Unit, Fmi3Unknown, FmiBoolean,
    FmiFloat64, FmiInt32, FmiString, Initial, LogCategories, ModelStructure, ModelVariables,
    StringStart, TypeDefinition, TypeDefinitions, UnitDefinitions, Variability, Variable as Var,
    VariableDependency,
};
use fmi_schema::traits::FmiModelDescription;
use fmi_schema::utils::AttrList;

fn causality(c: C) -> Causality {
    match c {
        C::Parameter => Causality::Parameter,
        C::Input => Causality::Input,
        C::Output => Causality::Output,
        C::Local => Causality::Local,
    }
}

fn variability(v: V) -> Variability {
    match v {
        V::Fixed => Variability::Fixed,
        V::Tunable => Variability::Tunable,
        V::Discrete => Variability::Discrete,
        V::Continuous => Variability::Continuous,
    }
}

/// The start values of a block's elements (`None` without start).
fn starts<T>(vars: &[Variable], with: bool, f: fn(&Value) -> Option<T>) -> Option<Vec<T>> {
    with.then(|| vars.iter().filter_map(|x| f(&x.start)).collect())
}

/// The variable of one block: its first element's attributes, every element's start.
fn variable(info: &ModelInfo, b: &Block) -> Var {
    let vars = &info.variables[b.first as usize..(b.first + b.len) as usize];
    let v: &Variable = &vars[0];
    // FMI 3.0 section 2.4.7.4: a parameter is `exact`; an input has a start and no `initial`;
    // an output is `calculated` and has no start.
    // A state derivative is a local that is calculated: no start either.
    let with_start = !matches!(v.causality, C::Output | C::Local);
    // The attributes every type has, then the type's own.
    macro_rules! var {
        ($kind:ident, $t:ident { $($field:ident: $value:expr),* $(,)? }) => {
            Var::$kind($t {
                name: b.name.clone(),
                value_reference: b.first,
                description: Some(v.description.clone()),
                causality: Some(causality(v.causality)),
                variability: Some(variability(v.variability)),
                dimensions: if b.array { vec![Dimension::Fixed(b.len as u64)] } else { Vec::new() },
                initial: (v.causality == C::Parameter).then_some(Initial::Exact),
                $($field: $value,)*
                ..Default::default()
            })
        };
    }
    match &v.start {
        Value::Real(_) => var!(
            Float64,
            FmiFloat64 {
                declared_type: v.unit.map(type_name),
                // The state's value reference: a scalar state is a block of its own.
                derivative: v.derivative,
                start: starts(vars, with_start, Value::as_real).map(AttrList),
                min: v.min,
                max: v.max,
            }
        ),
        Value::Integer(_) => var!(
            Int32,
            FmiInt32 {
                start: starts(vars, with_start, Value::as_integer).map(AttrList),
                min: v.min.map(|m| m as i32),
                max: v.max.map(|m| m as i32),
            }
        ),
        Value::Boolean(_) => var!(
            Boolean,
            FmiBoolean {
                start: starts(vars, with_start, Value::as_boolean).map(AttrList),
            }
        ),
        Value::String(_) => var!(
            String,
            FmiString {
                start: starts(vars, with_start, Value::as_text)
                    .unwrap_or_default()
                    .into_iter()
                    .map(|value| StringStart { value })
                    .collect(),
            }
        ),
    }
}

/// The `Output` of a block: the inputs its elements depend on, as FMI 3.0 variables, and
/// `time` where they depend on it (`None`: every known). FMI 3.0 section 2.4.8 counts the
/// independent variable among an output's knowns, so an output of the time that listed only
/// inputs would claim a zero partial derivative in the time.
fn output(info: &ModelInfo, b: &Block) -> Fmi3Unknown {
    let mut deps: Option<Vec<u32>> = Some(Vec::new());
    let on_time = b
        .elements()
        .any(|vr| info.variables[vr as usize].time_dependent);
    for vr in b.elements() {
        match (&info.variables[vr as usize].dependencies, &mut deps) {
            (Some(d), Some(all)) => {
                for dep in d {
                    let first = info.blocks.holding(*dep).map_or(*dep, |h| h.first);
                    if !all.contains(&first) {
                        all.push(first);
                    }
                }
            }
            _ => deps = None,
        }
    }
    if let (true, Some(all)) = (on_time, &mut deps) {
        all.push(TIME_VR);
    }
    Fmi3Unknown {
        value_reference: b.first,
        dependencies_kind: deps
            .as_ref()
            .map(|d| AttrList(d.iter().map(|_| DependenciesKind::Dependent).collect())),
        dependencies: deps.map(AttrList),
        ..Default::default()
    }
}

/// The name of the `Float64Type` of `unit`: `Float64_` and the unit with `.` as `_` and `/` as
/// `_per_` (`m/s2` is `Float64_m_per_s2`). The description declares the structured naming
/// convention, which covers the names of `TypeDefinitions` too (FMI 3.0 section 2.4.1) and
/// allows neither a leading digit nor a `/` there (section 2.4.7.5); and a type's name must
/// differ from every variable's (section 2.4.4), which a bare `m` (metres against the mass `m`)
/// would not.
pub fn type_name(unit: &str) -> String {
    format!("Float64_{}", unit.replace('.', "_").replace('/', "_per_"))
}

/// The unit of `time`, the independent variable: its declared type is this unit's.
const TIME_UNIT: &str = "s";

/// The units the description uses, in the order of [`UNITS`]: those of the table and `time`'s.
/// `time` is not in the table, and a model whose table has no duration (the guidance) still
/// needs `s`: a `declaredType` must name a type of `TypeDefinitions` (FMI 3.0 section 2.4.7.4),
/// and fmpy, FMI Library and fmusim refuse or drop one that is not there.
fn units(info: &ModelInfo) -> Vec<&'static (&'static str, [i32; 4], f64)> {
    UNITS
        .iter()
        .filter(|(u, _, _)| *u == TIME_UNIT || info.variables.iter().any(|v| v.unit == Some(u)))
        .collect()
}

/// The typed model description of `info`.
pub fn description(info: &ModelInfo) -> Fmi3ModelDescription {
    let nonzero = |e: i32| (e != 0).then_some(e);
    let unit_definitions = units(info)
        .into_iter()
        .map(|(name, [kg, m, s, rad], factor)| Fmi3Unit {
            name: name.to_string(),
            base_unit: Some(BaseUnit {
                kg: nonzero(*kg),
                m: nonzero(*m),
                s: nonzero(*s),
                rad: nonzero(*rad),
                factor: (*factor != 1.0).then_some(*factor),
                ..Default::default()
            }),
            ..Default::default()
        })
        .collect();
    let type_definitions = units(info)
        .into_iter()
        .map(|(name, _, _)| {
            TypeDefinition::Float64(Float64Type {
                name: type_name(name),
                unit: Some(name.to_string()),
                ..Default::default()
            })
        })
        .collect();
    let time = Var::Float64(FmiFloat64 {
        name: "time".into(),
        value_reference: TIME_VR,
        description: Some("Simulation time".into()),
        causality: Some(Causality::Independent),
        variability: Some(Variability::Continuous),
        declared_type: Some(type_name(TIME_UNIT)),
        ..Default::default()
    });
    let mut variables = vec![time];
    variables.extend(info.blocks.iter().map(|b| variable(info, b)));
    let outputs: Vec<&Block> = info
        .blocks
        .iter()
        .filter(|b| info.variables[b.first as usize].causality == C::Output)
        .collect();
    let mut unknowns: Vec<VariableDependency> = outputs
        .iter()
        .map(|b| VariableDependency::Output(output(info, b)))
        .collect();
    // The state derivatives (scalars: their units differ), in the order of the states, with
    // their states and inputs (and the time, where a time event's kink enters) as `Output`s
    // list theirs.
    let derivatives: Vec<&Block> = info
        .blocks
        .iter()
        .filter(|b| info.variables[b.first as usize].derivative.is_some())
        .collect();
    unknowns.extend(
        derivatives
            .iter()
            .map(|b| VariableDependency::ContinuousStateDerivative(output(info, b))),
    );
    unknowns.extend(outputs.iter().chain(&derivatives).map(|b| {
        VariableDependency::InitialUnknown(Fmi3Unknown {
            value_reference: b.first,
            ..Default::default()
        })
    }));
    let (start, stop, step) = info.default_experiment;
    Fmi3ModelDescription {
        fmi_version: "3.0".into(),
        model_name: info.name.into(),
        instantiation_token: info.guid.into(),
        description: Some(info.description.into()),
        author: Some("odin-fmu".into()),
        version: Some(env!("CARGO_PKG_VERSION").into()),
        copyright: Some(crate::fmu::COPYRIGHT.into()),
        license: Some(crate::fmu::LICENSE.into()),
        generation_tool: Some("odin-fmu fmu-build".into()),
        variable_naming_convention: Some("structured".into()),
        model_exchange: info.model_exchange.then(|| Fmi3ModelExchange {
            model_identifier: info.identifier.into(),
            needs_execution_tool: Some(false),
            can_be_instantiated_only_once_per_process: Some(false),
            can_get_and_set_fmu_state: Some(true),
            can_serialize_fmu_state: Some(true),
            provides_directional_derivatives: Some(false),
            provides_adjoint_derivatives: Some(false),
            provides_per_element_dependencies: Some(false),
            // The anchor of the held current moves at each completed step.
            needs_completed_integrator_step: Some(true),
            provides_evaluate_discrete_states: Some(false),
            ..Default::default()
        }),
        co_simulation: Some(Fmi3CoSimulation {
            model_identifier: info.identifier.into(),
            needs_execution_tool: Some(false),
            can_be_instantiated_only_once_per_process: Some(false),
            can_get_and_set_fmu_state: Some(true),
            can_serialize_fmu_state: Some(true),
            provides_directional_derivatives: Some(false),
            provides_adjoint_derivatives: Some(false),
            provides_per_element_dependencies: Some(false),
            can_handle_variable_communication_step_size: Some(true),
            max_output_derivative_order: Some(0),
            provides_intermediate_update: Some(false),
            might_return_early_from_do_step: Some(false),
            can_return_early_after_intermediate_update: Some(false),
            has_event_mode: Some(false),
            provides_evaluate_discrete_states: Some(false),
            ..Default::default()
        }),
        unit_definitions: Some(UnitDefinitions {
            units: unit_definitions,
        }),
        type_definitions: Some(TypeDefinitions { type_definitions }),
        log_categories: Some(LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(name, desc)| Category {
                    name: name.to_string(),
                    description: Some(desc.to_string()),
                    ..Default::default()
                })
                .collect(),
        }),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(start),
            stop_time: Some(stop),
            step_size: Some(step),
            ..Default::default()
        }),
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure { unknowns },
        ..Default::default()
    }
}

/// Indents serialized XML one element a line. It has no text content (everything is in
/// attributes, where `<` is always escaped), so every `<` starts a tag.
fn indent(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len() * 2);
    let mut depth = 0usize;
    for tag in xml.split('<').filter(|t| !t.is_empty()) {
        if tag.starts_with('/') {
            depth = depth.saturating_sub(1);
        }
        out.push_str(&"  ".repeat(depth));
        out.push('<');
        out.push_str(tag.trim_end());
        out.push('\n');
        if !tag.starts_with('/') && !tag.starts_with('?') && !tag.trim_end().ends_with("/>") {
            depth += 1;
        }
    }
    out
}

/// The full FMI 3.0 model description of `info`, as `fmu-build` writes it.
pub fn model_description(info: &ModelInfo) -> String {
    let xml = description(info)
        .serialize()
        .unwrap_or_else(|e| format!("<!-- fmi-schema could not serialize: {e} -->"));
    indent(&format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>{xml}"))
}

/// Reads a model description back (the tests' check against the tables).
pub fn parse(xml: &str) -> Result<Fmi3ModelDescription, String> {
    Fmi3ModelDescription::deserialize(xml).map_err(|e| e.to_string())
}
