//! modelDescription.xml for FMI 2.0 (dependencies and derivatives are 1-based indices).

use super::xml::{attr, escape, list, opt_attr};
use super::{generation_tool, real_attributes, shared_elements};
use crate::model::{Causality, Dependencies, Initial, Kind, ModelInfo, Variability};

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(super) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(super) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

pub(super) fn causality_name(c: Causality) -> &'static str {
    causality(c)
}

fn unknowns(tag: &str, items: &[Dependencies]) -> String {
    if items.is_empty() {
        return String::new();
    }
    let mut out = format!("    <{tag}>\n");
    for d in items {
        out.push_str(&format!(
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>\n",
            d.unknown + 1,
            list(d.knowns.iter().map(|k| k + 1))
        ));
    }
    out.push_str(&format!("    </{tag}>\n"));
    out
}

/// The FMI 2.0 modelDescription.xml of `info`.
pub fn fmi2_model_description(info: &ModelInfo) -> String {
    let id = info.identifier;
    let caps = format!(
        "canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"{}\" providesDirectionalDerivative=\"{}\"",
        info.serializable, info.differentiable
    );
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\"{}{}{}{} variableNamingConvention=\"flat\" numberOfEventIndicators=\"{}\">\n",
        attr("modelName", id),
        attr("guid", &info.token),
        attr("description", info.description),
        attr("generationTool", &generation_tool()),
        info.event_indicators.len()
    ));
    if info.model_exchange {
        x.push_str(&format!(
            "  <ModelExchange{} completedIntegratorStepNotNeeded=\"true\" {caps}/>\n",
            attr("modelIdentifier", id)
        ));
    }
    x.push_str(&format!(
        "  <CoSimulation{} canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" {caps}/>\n",
        attr("modelIdentifier", id)
    ));
    x.push_str(&shared_elements(info));
    x.push_str("  <ModelVariables>\n");
    for (index, v) in info.variables.iter().enumerate() {
        x.push_str(&format!("    <!-- index {} -->\n", index + 1));
        let initial_attr = opt_attr("initial", v.initial.map(|i| initial(i).to_owned()));
        x.push_str(&format!(
            "    <ScalarVariable{}{}{}{}{}{}>\n",
            attr("name", &v.name),
            attr("valueReference", &index.to_string()),
            attr("description", &v.description),
            attr("causality", causality(v.causality)),
            attr("variability", variability(v.variability)),
            initial_attr
        ));
        let has_start = v.initial != Some(Initial::Calculated) && v.causality != Causality::Independent;
        let element = match &v.kind {
            Kind::Real { .. } => format!(
                "      <Real{}/>\n",
                real_attributes(&v.kind, has_start, |state| state + 1)
            ),
            Kind::Integer { start, min, max } => format!(
                "      <Integer{}{}{}/>\n",
                opt_attr("min", min.map(|m| m.to_string())),
                opt_attr("max", max.map(|m| m.to_string())),
                opt_attr("start", start.map(|s| s.to_string()))
            ),
            Kind::Boolean { start } => format!("      <Boolean{}/>\n", opt_attr("start", start.map(|s| s.to_string()))),
            Kind::String { start } => format!("      <String{}/>\n", opt_attr("start", start.map(escape))),
        };
        x.push_str(&element);
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");
    let s = info.structure();
    x.push_str("  <ModelStructure>\n");
    x.push_str(&unknowns("Outputs", &s.outputs));
    x.push_str(&unknowns("Derivatives", &s.derivatives));
    x.push_str(&unknowns("InitialUnknowns", &s.initial_unknowns));
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}
