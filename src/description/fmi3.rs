//! modelDescription.xml for FMI 3.0 (dependencies and derivatives are value references).

use super::fmi2::{causality_name, initial, variability};
use super::xml::{attr, list, opt_attr};
use super::{generation_tool, real_attributes, shared_elements};
use crate::model::{Causality, Dependencies, Initial, Kind, ModelInfo};

fn unknowns(tag: &str, items: &[Dependencies]) -> String {
    items
        .iter()
        .map(|d| {
            format!(
                "    <{tag} valueReference=\"{}\" dependencies=\"{}\"/>\n",
                d.unknown,
                list(d.knowns.iter().copied())
            )
        })
        .collect()
}

/// The FMI 3.0 modelDescription.xml of `info`.
pub fn fmi3_model_description(info: &ModelInfo) -> String {
    let id = info.identifier;
    let caps = format!(
        "canGetAndSetFMUState=\"true\" canSerializeFMUState=\"{1}\" providesDirectionalDerivatives=\"{0}\" providesAdjointDerivatives=\"{0}\"",
        info.differentiable, info.serializable
    );
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"3.0\"{}{}{}{} variableNamingConvention=\"flat\">\n",
        attr("modelName", id),
        attr("instantiationToken", &info.token),
        attr("description", info.description),
        attr("generationTool", &generation_tool())
    ));
    if info.model_exchange {
        x.push_str(&format!(
            "  <ModelExchange{} needsCompletedIntegratorStep=\"false\" {caps}/>\n",
            attr("modelIdentifier", id)
        ));
    }
    x.push_str(&format!(
        "  <CoSimulation{} canHandleVariableCommunicationStepSize=\"true\" hasEventMode=\"false\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" {caps}/>\n",
        attr("modelIdentifier", id)
    ));
    x.push_str(&shared_elements(info));
    x.push_str("  <ModelVariables>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let (type_name, _) = v.type_names();
        let common = format!(
            "{}{}{}{}{}{}",
            attr("name", &v.name),
            attr("valueReference", &vr.to_string()),
            attr("description", &v.description),
            attr("causality", causality_name(v.causality)),
            attr("variability", variability(v.variability)),
            opt_attr(
                "initial",
                v.initial
                    .filter(|_| v.causality != Causality::Input)
                    .map(|i| initial(i).to_owned())
            )
        );
        let has_start = v.initial != Some(Initial::Calculated) && v.causality != Causality::Independent;
        let line = match &v.kind {
            Kind::Real { .. } => format!(
                "    <{type_name}{common}{}/>\n",
                real_attributes(&v.kind, has_start, |state| state)
            ),
            Kind::Integer { start, min, max } => format!(
                "    <{type_name}{common}{}{}{}/>\n",
                opt_attr("min", min.map(|m| m.to_string())),
                opt_attr("max", max.map(|m| m.to_string())),
                opt_attr("start", start.filter(|_| has_start).map(|s| s.to_string()))
            ),
            Kind::Boolean { start } => format!(
                "    <{type_name}{common}{}/>\n",
                opt_attr("start", start.filter(|_| has_start).map(|s| s.to_string()))
            ),
            Kind::String { start } => match start.filter(|_| has_start) {
                Some(s) => format!(
                    "    <{type_name}{common}>\n      <Start{}/>\n    </{type_name}>\n",
                    attr("value", s)
                ),
                None => format!("    <{type_name}{common}/>\n"),
            },
        };
        x.push_str(&line);
    }
    x.push_str("  </ModelVariables>\n");
    let s = info.structure();
    x.push_str("  <ModelStructure>\n");
    x.push_str(&unknowns("Output", &s.outputs));
    x.push_str(&unknowns("ContinuousStateDerivative", &s.derivatives));
    x.push_str(&unknowns("InitialUnknown", &s.initial_unknowns));
    x.push_str(&unknowns("EventIndicator", &s.event_indicators));
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}
