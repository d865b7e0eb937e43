//! The committed `modelDescription/*.xml` equal the XML generated from the Rust variable tables,
//! and the tables themselves are sound.
use odin_fmu::fmi2::xml;
use odin_fmu::fmu::variables::{Causality, UNITS, Value, guid};
use odin_fmu::models;
use std::path::Path;

/// The committed model description of `info` under `modelDescription/` (`dir`: "" for FMI 2.0,
/// "fmi3" for FMI 3.0), and its path.
fn committed(dir: &str, info: &odin_fmu::fmu::ModelInfo) -> (String, std::path::PathBuf) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription")
        .join(dir)
        .join(format!("{}.xml", info.identifier));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (text, path)
}

#[test]
fn committed_xml_matches_the_variable_tables() {
    for info in models() {
        let (committed, path) = committed("", info);
        let generated = xml::model_description(info);
        assert!(
            committed == generated,
            "{} is stale: run `cargo run -p fmu-build -- --write-xml` and commit it",
            path.display()
        );
        assert!(committed.contains(&format!("guid=\"{}\"", info.guid)));
    }
}

#[test]
fn variable_tables_are_sound() {
    for info in models() {
        assert_eq!(
            info.guid,
            guid(info.identifier, &info.variables),
            "GUID is derived from the table"
        );
        let mut names = std::collections::HashSet::new();
        for (i, v) in info.variables.iter().enumerate() {
            assert_eq!(v.vr as usize, i, "{}: value reference is the index", v.name);
            assert!(
                names.insert(v.name.clone()),
                "{}: duplicate name {}",
                info.identifier,
                v.name
            );
            if let Value::Real(x) = v.start {
                let unit = v
                    .unit
                    .unwrap_or_else(|| panic!("{}: {} has no unit", info.identifier, v.name));
                assert!(
                    UNITS.iter().any(|(u, _, _)| *u == unit),
                    "{}: unknown unit {unit}",
                    v.name
                );
                assert!(x.is_finite());
            }
            assert!(!v.description.is_empty(), "{} has no description", v.name);
            if v.causality == Causality::Output {
                for d in v.dependencies.iter().flatten() {
                    assert_eq!(
                        info.variables[*d as usize].causality,
                        Causality::Input,
                        "{} depends on a non-input",
                        v.name
                    );
                }
            }
        }
    }
}

#[test]
fn guids_differ_between_models_and_change_with_the_table() {
    let all = models();
    assert!(all.windows(2).all(|w| w[0].guid != w[1].guid));
    let mut vars = all[0].variables.clone();
    vars[0].start = Value::Real(1.0);
    assert_ne!(guid(all[0].identifier, &vars), all[0].guid);
}

/// The committed FMI 3.0 descriptions equal the generated ones, and read back through
/// fmi-schema they say what the tables say: one variable per block, its value reference that of
/// its first element, its dimension the block's length, every output in ModelStructure.
#[test]
fn committed_fmi3_xml_matches_the_variable_tables() {
    use odin_fmu::fmi3::xml as xml3;
    for info in models() {
        let (committed, path) = committed("fmi3", info);
        assert!(
            committed == xml3::model_description(info),
            "{} is stale: run `cargo run -p fmu-build -- --write-xml` and commit it",
            path.display()
        );
        let md = xml3::parse(&committed).expect("fmi-schema reads it back");
        assert_eq!(md.instantiation_token, info.guid);
        let vars: Vec<_> = md.model_variables.iter_abstract().collect();
        assert_eq!(
            vars.len(),
            info.blocks.iter().count() + 1,
            "the blocks and time"
        );
        for b in info.blocks.iter() {
            let v = vars
                .iter()
                .find(|v| v.value_reference() == b.first)
                .unwrap_or_else(|| panic!("{}: no variable at {}", b.name, b.first));
            assert_eq!(v.name(), b.name);
        }
        let outputs = info
            .blocks
            .iter()
            .filter(|b| info.variables[b.first as usize].causality == Causality::Output)
            .count();
        assert_eq!(md.model_structure.outputs().count(), outputs);
        // Model Exchange: the state derivatives, also among the initial unknowns.
        let nx = info.continuous_states();
        assert_eq!(
            md.model_structure.continuous_state_derivatives().count(),
            nx
        );
        assert_eq!(md.model_structure.initial_unknowns().count(), outputs + nx);
        assert_eq!(md.model_exchange.is_some(), info.model_exchange);
        for f in md.model_variables.float64() {
            if f.name != "time" {
                let unit = info.variables[f.value_reference as usize].unit;
                assert_eq!(
                    f.declared_type,
                    unit.map(odin_fmu::fmi3::xml::type_name),
                    "{}: the unit",
                    f.name
                );
            }
        }
    }
}

/// Why the FMI 2.0 writer (`src/fmi2/xml.rs`) is ours and not fmi-schema's, as the FMI 3.0 one
/// is: fmi-schema 0.8's FMI 2.0 model has no `unit`, `min` or `max` on a variable, so our
/// XML read through it and written back has lost every unit and bound (the FMI 2.0 XSD allows
/// them all, and our tables use each). When this fails, a newer fmi-schema keeps them: move
/// the writer.
#[test]
fn fmi_schema_fmi2_would_drop_our_units_and_bounds() {
    use fmi_schema::fmi2::Fmi2ModelDescription;
    let attrs = [" unit=\"", " min=\"", " max=\""];
    let (mut ours_total, mut kept_total) = ([0; 3], [0; 3]);
    for info in models() {
        let ours = xml::model_description(info);
        let md: Fmi2ModelDescription = fmi_schema::deserialize(&ours)
            .unwrap_or_else(|e| panic!("{}: fmi-schema reads our XML: {e:?}", info.identifier));
        assert_eq!(md.model_variables.variables.len(), info.variables.len());
        let back = fmi_schema::serialize(&md, false).expect("fmi-schema writes it back");
        let variables = |x: &str| x[x.find("<ModelVariables").unwrap()..].to_string();
        for (i, attr) in attrs.iter().enumerate() {
            ours_total[i] += variables(&ours).matches(attr).count();
            kept_total[i] += variables(&back).matches(attr).count();
        }
    }
    for (i, attr) in attrs.iter().enumerate() {
        assert!(ours_total[i] > 0, "our variables carry{attr}");
        assert_eq!(kept_total[i], 0, "fmi-schema keeps{attr}");
    }
}

/// Every `declaredType` of the FMI 3.0 descriptions names a type of `TypeDefinitions` (FMI 3.0
/// section 2.4.7.4), and every type's `unit` a unit of `UnitDefinitions`; `time` included, whose
/// `s` the guidance's table never uses. An undefined one passed the XSD, `fmutool -check` and the
/// test above, but fmpy refuses the FMU, fmusim will not load it and FMI Library logs an error
/// and drops the type.
#[test]
fn every_fmi3_declared_type_and_unit_is_defined() {
    use fmi_schema::fmi3::TypeDefinition;
    use odin_fmu::fmi3::xml as xml3;
    for info in models() {
        let (committed, _) = committed("fmi3", info);
        for md in [
            xml3::description(info),
            xml3::parse(&committed).expect("it reads back"),
        ] {
            let units: Vec<&str> = md
                .unit_definitions
                .iter()
                .flat_map(|u| &u.units)
                .map(|u| u.name.as_str())
                .collect();
            let types: Vec<(&str, Option<&str>)> = md
                .type_definitions
                .iter()
                .flat_map(|t| &t.type_definitions)
                .map(|t| match t {
                    TypeDefinition::Float64(f) => (f.name.as_str(), f.unit.as_deref()),
                    other => panic!("{}: a type other than Float64: {other:?}", info.identifier),
                })
                .collect();
            for (name, unit) in &types {
                let unit =
                    unit.unwrap_or_else(|| panic!("{}: type {name} has no unit", info.identifier));
                assert!(
                    units.contains(&unit),
                    "{}: type {name}: unit {unit} is not defined",
                    info.identifier
                );
            }
            for f in md.model_variables.float64() {
                let t = f
                    .declared_type
                    .as_deref()
                    .unwrap_or_else(|| panic!("{}: no type", f.name));
                assert!(
                    types.iter().any(|(name, _)| *name == t),
                    "{}: {} has declaredType {t}, which TypeDefinitions does not define",
                    info.identifier,
                    f.name
                );
            }
        }
    }
}

/// `name` follows the structured naming convention's identifier form (FMI 3.0 section
/// 2.4.7.5): a letter or `_`, then letters, digits and `_` (array indices and quoted names
/// aside, which the type names do not use).
fn structured_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The FMI 3.0 type names obey the structured convention the description declares, which covers
/// `TypeDefinitions` (FMI 3.0 section 2.4.1), and differ from every variable's name (section
/// 2.4.4). Named after their units as such (`m/s`, `1`), they broke both: the plant's mass `m`
/// and the type of metres shared a name. The XSD, fmpy and `fmutool -check` pass either way.
#[test]
fn fmi3_type_names_are_structured_and_not_variable_names() {
    use fmi_schema::fmi3::TypeDefinition;
    use odin_fmu::fmi3::xml as xml3;
    for info in models() {
        let md = xml3::description(info);
        let names: Vec<String> = md
            .model_variables
            .iter_abstract()
            .map(|v| v.name().to_string())
            .collect();
        for t in md.type_definitions.iter().flat_map(|t| &t.type_definitions) {
            let TypeDefinition::Float64(f) = t else {
                panic!("{}: a type other than Float64", info.identifier)
            };
            assert!(
                structured_identifier(&f.name),
                "{}: type name {}",
                info.identifier,
                f.name
            );
            assert!(
                !names.contains(&f.name),
                "{}: type {} is also a variable's name",
                info.identifier,
                f.name
            );
        }
    }
    assert!(!structured_identifier("m/s") && !structured_identifier("1"));
}

/// An FMI 3.0 output that is a function of the time lists `time` among its dependencies (FMI 3.0
/// section 2.4.8 counts the independent variable among the knowns): the guidance's trajectory
/// did not, so its `dependencies=""` claimed outputs constant in time. Outputs that list their
/// dependencies and are not functions of the time (the plant's `u_s`) do not list it.
#[test]
fn fmi3_outputs_of_the_time_list_it() {
    use odin_fmu::fmi3::exports::TIME_VR;
    use odin_fmu::fmi3::xml as xml3;
    for info in models() {
        let md = xml3::description(info);
        for o in md.model_structure.outputs() {
            let v = &info.variables[o.value_reference as usize];
            let Some(deps) = &o.dependencies else {
                continue; // every known, time included
            };
            assert_eq!(
                deps.0.contains(&TIME_VR),
                v.time_dependent,
                "{}: output {}",
                info.identifier,
                v.name
            );
        }
    }
    let guidance = models()
        .iter()
        .find(|i| i.identifier == "OdinGuidance")
        .expect("the guidance");
    assert!(
        guidance
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .all(|v| v.time_dependent)
    );
}

#[test]
fn both_standards_carry_the_licence_of_the_license_file() {
    let license = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("LICENSE"))
        .expect("LICENSE");
    assert!(license.starts_with(&format!("{} License", odin_fmu::fmu::LICENSE)));
    assert!(license.contains(odin_fmu::fmu::COPYRIGHT));
    for dir in ["", "fmi3"] {
        for info in models() {
            let (text, path) = committed(dir, info);
            for attr in [
                format!("copyright=\"{}\"", odin_fmu::fmu::COPYRIGHT),
                format!("license=\"{}\"", odin_fmu::fmu::LICENSE),
            ] {
                assert!(text.contains(&attr), "{} lacks {attr}", path.display());
            }
        }
    }
}
