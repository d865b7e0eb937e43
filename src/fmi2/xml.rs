//! `modelDescription.xml` generated from a model's variable table (the single source), in the
//! element order of `fmi2ModelDescription.xsd`.
use crate::fmu::variables::{Causality, UNITS, Value, Variability, Variable};
use crate::fmu::{COPYRIGHT, LICENSE, LOG_CATEGORIES, ModelInfo};
use std::fmt::Write;

/// Escapes text for an XML attribute.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A real number as the XML writes it: the shortest text that reads back bit for bit.
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn variable(out: &mut String, v: &Variable) {
    let _ = write!(
        out,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(&v.name),
        v.vr,
        escape(&v.description),
        causality(v.causality),
        variability(v.variability)
    );
    // FMI 2.0 section 2.2.7: a parameter is `initial="exact"`; an input takes no `initial`
    // attribute but needs a start value; an output is `calculated` and has none.
    // A state derivative is a local that is calculated: no start either.
    let with_start = !matches!(v.causality, Causality::Output | Causality::Local);
    if v.causality == Causality::Parameter {
        out.push_str(" initial=\"exact\"");
    }
    out.push_str(">\n");
    let start = |s: String| {
        if with_start {
            format!(" start=\"{s}\"")
        } else {
            String::new()
        }
    };
    let element = match &v.start {
        Value::Real(x) => {
            let unit = v.unit.map(|u| format!(" unit=\"{u}\"")).unwrap_or_default();
            let min = v
                .min
                .map(|m| format!(" min=\"{}\"", real(m)))
                .unwrap_or_default();
            let max = v
                .max
                .map(|m| format!(" max=\"{}\"", real(m)))
                .unwrap_or_default();
            let der = v
                .derivative
                .map(|x| format!(" derivative=\"{}\"", x + 1))
                .unwrap_or_default();
            format!("<Real{der}{unit}{min}{max}{}/>", start(real(*x)))
        }
        Value::Integer(i) => {
            let min = v
                .min
                .map(|m| format!(" min=\"{}\"", m as i64))
                .unwrap_or_default();
            let max = v
                .max
                .map(|m| format!(" max=\"{}\"", m as i64))
                .unwrap_or_default();
            format!("<Integer{min}{max}{}/>", start(i.to_string()))
        }
        Value::Boolean(b) => format!("<Boolean{}/>", start(b.to_string())),
        Value::String(s) => format!("<String{}/>", start(escape(s))),
    };
    let _ = writeln!(out, "      {element}\n    </ScalarVariable>");
}

/// The `dependencies` attribute of an output: 1-based indices of the inputs it depends on.
fn dependencies(v: &Variable) -> String {
    match &v.dependencies {
        None => String::new(),
        Some(deps) => {
            let idx: Vec<String> = deps.iter().map(|vr| (vr + 1).to_string()).collect();
            let kinds = vec!["dependent"; deps.len()].join(" ");
            format!(
                " dependencies=\"{}\" dependenciesKind=\"{kinds}\"",
                idx.join(" ")
            )
        }
    }
}

/// The full model description of `info`.
pub fn model_description(info: &ModelInfo) -> String {
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" author=\"odin-fmu\" version=\"{}\" copyright=\"{}\" license=\"{}\" generationTool=\"odin-fmu fmu-build\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        info.name,
        info.guid,
        escape(info.description),
        env!("CARGO_PKG_VERSION"),
        COPYRIGHT,
        LICENSE
    );
    if info.model_exchange {
        // No state events, so no event indicators; the anchor of the held current moves at
        // each completed integrator step (docs/model-exchange.md).
        let _ = writeln!(
            out,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" completedIntegratorStepNotNeeded=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
            info.identifier
        );
    }
    let _ = writeln!(
        out,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        info.identifier
    );
    out.push_str("  <UnitDefinitions>\n");
    for (name, [kg, m, s, rad], factor) in UNITS
        .iter()
        .filter(|(u, _, _)| info.variables.iter().any(|v| v.unit == Some(u)))
    {
        let mut base = String::new();
        for (sym, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if *e != 0 {
                let _ = write!(base, " {sym}=\"{e}\"");
            }
        }
        if *factor != 1.0 {
            let _ = write!(base, " factor=\"{}\"", real(*factor));
        }
        let _ = writeln!(
            out,
            "    <Unit name=\"{name}\">\n      <BaseUnit{base}/>\n    </Unit>"
        );
    }
    out.push_str("  </UnitDefinitions>\n  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            out,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(desc)
        );
    }
    let (start, stop, step) = info.default_experiment;
    let _ = writeln!(
        out,
        "  </LogCategories>\n  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n  <ModelVariables>",
        real(start),
        real(stop),
        real(step)
    );
    for (i, v) in info.variables.iter().enumerate() {
        let _ = writeln!(out, "    <!-- index {} -->", i + 1);
        variable(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<&Variable> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    for v in &outputs {
        let _ = writeln!(
            out,
            "      <Unknown index=\"{}\"{}/>",
            v.vr + 1,
            dependencies(v)
        );
    }
    out.push_str("    </Outputs>\n");
    let derivatives: Vec<&Variable> = crate::fmu::variables::derivatives(&info.variables).collect();
    if !derivatives.is_empty() {
        out.push_str("    <Derivatives>\n");
        for v in &derivatives {
            let _ = writeln!(
                out,
                "      <Unknown index=\"{}\"{}/>",
                v.vr + 1,
                dependencies(v)
            );
        }
        out.push_str("    </Derivatives>\n");
    }
    // Outputs and state derivatives (appended to the table: the indices stay ascending),
    // each a function of the parameters and the start values.
    out.push_str("    <InitialUnknowns>\n");
    for v in outputs.iter().chain(&derivatives) {
        let _ = writeln!(out, "      <Unknown index=\"{}\"/>", v.vr + 1);
    }
    out.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    out
}
