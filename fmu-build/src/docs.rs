//! `documentation/index.html`: the model's equations and its variable table with the source of
//! every number, generated from the same table as the XML.
use odin_fmu::fmi2::xml::escape;
use odin_fmu::fmi3::exports::TIME_VR;
use odin_fmu::fmu::ModelInfo;
use odin_fmu::fmu::variables::{Causality, Value, Variable};

/// The page for one model in one standard (`fmi3`: FMI 3.0, whose variables are the table's
/// blocks, arrays whole, beside the independent variable `time`).
pub fn index_html(info: &ModelInfo, fmi3: bool) -> String {
    let mut rows = String::new();
    if fmi3 {
        rows.push_str(&row(
            "time",
            TIME_VR,
            "independent",
            "",
            "s",
            "Simulation time",
        ));
    }
    for b in info.blocks.iter() {
        let vars = &info.variables[b.first as usize..(b.first + b.len) as usize];
        // FMI 2.0: one row per element; FMI 3.0: one per block, its starts in order.
        let groups: Vec<(String, u32, &[Variable])> = if fmi3 {
            let name = if b.array {
                format!("{}[{}]", b.name, b.len)
            } else {
                b.name.clone()
            };
            vec![(name, b.first, vars)]
        } else {
            vars.iter()
                .map(|v| (v.name.clone(), v.vr, std::slice::from_ref(v)))
                .collect()
        };
        for (name, vr, group) in groups {
            let v = &group[0];
            let causality = match v.causality {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Local => "local",
            };
            let start = if v.causality == Causality::Output {
                String::new()
            } else {
                group
                    .iter()
                    .map(|x| start(&x.start))
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            let unit = v.unit.unwrap_or("");
            rows.push_str(&row(&name, vr, causality, &start, unit, &v.description));
        }
    }
    let interfaces = if info.model_exchange {
        "Model Exchange and Co-Simulation"
    } else {
        "Co-Simulation"
    };
    let standard = if fmi3 {
        format!(
            "FMI 3.0 {interfaces}, instantiation token <code>{}</code>",
            info.guid
        )
    } else {
        format!("FMI 2.0 {interfaces}, GUID <code>{}</code>", info.guid)
    };
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}pre{{background:#f6f6f6;padding:1em;overflow-x:auto}}</style></head>\n\
<body>\n<h1>{id}</h1>\n<p>{desc}</p>\n<p>{standard}. Built by odin-fmu's fmu-build.</p>\n{eq}\n\
<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>causality</th><th>start</th><th>unit</th><th>meaning and source</th></tr>\n{rows}</table>\n</body>\n</html>\n",
        id = info.identifier,
        desc = escape(info.description),
        eq = info.equations,
    )
}

/// A start value as the XML writes it.
fn start(value: &Value) -> String {
    match value {
        Value::Real(x) => format!("{x:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => escape(s),
    }
}

/// One row of the variable table (`start` already escaped).
fn row(name: &str, vr: u32, causality: &str, start: &str, unit: &str, description: &str) -> String {
    format!(
        "<tr><td><code>{}</code></td><td>{vr}</td><td>{causality}</td><td>{start}</td><td>{unit}</td><td>{}</td></tr>\n",
        escape(name),
        escape(description)
    )
}
