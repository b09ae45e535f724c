//! `dist/manifest.json`: what was packed, one entry per registered model, for the tests and
//! tools that must cover every FMU without a hand-kept list (`py-tests/test_every_fmu.py`).
//!
//! Each entry comes from the same [`ModelInfo`] and the same XML text that are packed into the
//! `.fmu` files: the interfaces are read from the generated modelDescription.xml itself, so the
//! manifest cannot claim an interface an FMU does not declare.

use quadfmu::model::{Causality, ModelInfo};
use serde_json::{Value, json};

/// The interfaces an FMU can declare, in the order the XML writes them.
const INTERFACES: [&str; 2] = ["ModelExchange", "CoSimulation"];

/// The interfaces `xml` (a generated modelDescription.xml) declares.
pub fn interfaces(xml: &str) -> Vec<&'static str> {
    INTERFACES
        .into_iter()
        .filter(|tag| xml.contains(&format!("\n  <{tag} ")))
        .collect()
}

fn names(info: &ModelInfo, causality: Causality) -> Vec<&str> {
    info.variables
        .iter()
        .filter(|v| v.causality == causality)
        .map(|v| v.name.as_ref())
        .collect()
}

/// The manifest entry of one model; `xml` holds (version, its modelDescription.xml).
pub fn entry(info: &ModelInfo, xml: &[(&str, &str)]) -> Value {
    let versions: serde_json::Map<String, Value> = xml
        .iter()
        .map(|(version, text)| {
            let value = json!({
                "path": format!("dist/{version}/{}.fmu", info.identifier),
                "interfaces": interfaces(text),
            });
            ((*version).to_owned(), value)
        })
        .collect();
    json!({
        "identifier": info.identifier,
        "description": info.description,
        "token": info.token,
        "differentiable": info.differentiable,
        "serializable": info.serializable,
        "continuous_states": info.states.len(),
        "states": info.states.iter().map(|&(state, _)| info.variables[state].name.as_ref()).collect::<Vec<_>>(),
        "event_indicators": info.event_indicators.len(),
        "inputs": names(info, Causality::Input),
        "outputs": names(info, Causality::Output),
        "parameters": names(info, Causality::Parameter),
        "versions": versions,
    })
}

/// The whole manifest, from the entries in registry order.
pub fn manifest(entries: Vec<Value>) -> serde_json::Result<String> {
    let document = json!({
        "generator": "fmu-build (cargo run --release -p fmu-build)",
        "models": entries,
    });
    serde_json::to_string_pretty(&document).map(|text| text + "\n")
}

#[cfg(test)]
mod tests {
    use super::*;
    use quadfmu::description::{fmi2_model_description, fmi3_model_description};
    use quadfmu::fmus::registry;

    /// The FMI versions `main.rs` packs.
    const VERSIONS: [&str; 2] = ["fmi2", "fmi3"];

    fn entries() -> Vec<Value> {
        registry()
            .iter()
            .map(|info| {
                let (xml2, xml3) = (fmi2_model_description(info), fmi3_model_description(info));
                entry(info, &[("fmi2", &xml2), ("fmi3", &xml3)])
            })
            .collect()
    }

    #[test]
    fn every_registered_model_has_one_entry_with_both_versions() {
        let text = manifest(entries()).unwrap_or_default();
        let parsed: Value = serde_json::from_str(&text).unwrap_or_default();
        let models = parsed["models"].as_array().cloned().unwrap_or_default();
        let listed: Vec<&str> = models.iter().filter_map(|m| m["identifier"].as_str()).collect();
        let registered: Vec<&str> = registry().iter().map(|info| info.identifier).collect();
        assert_eq!(listed, registered);
        for (model, info) in models.iter().zip(registry()) {
            for version in VERSIONS {
                let path = format!("dist/{version}/{}.fmu", info.identifier);
                assert_eq!(model["versions"][version]["path"], json!(path), "{}", info.identifier);
            }
            assert_eq!(model["token"], json!(info.token));
        }
    }

    #[test]
    fn the_entries_say_what_the_model_info_and_the_xml_say() {
        for (model, info) in entries().iter().zip(registry()) {
            let id = info.identifier;
            let expected: Vec<&str> = if info.model_exchange {
                vec!["ModelExchange", "CoSimulation"]
            } else {
                vec!["CoSimulation"]
            };
            for version in VERSIONS {
                assert_eq!(
                    model["versions"][version]["interfaces"],
                    json!(expected),
                    "{id} {version}"
                );
            }
            assert_eq!(model["differentiable"], json!(info.differentiable), "{id}");
            assert_eq!(model["continuous_states"], json!(info.states.len()), "{id}");
            assert_eq!(model["event_indicators"], json!(info.event_indicators.len()), "{id}");
            assert_eq!(
                model["inputs"].as_array().map(Vec::len),
                Some(info.inputs.len()),
                "{id}"
            );
            let xml2 = fmi2_model_description(info);
            let flag = format!("providesDirectionalDerivative=\"{}\"", info.differentiable);
            assert!(xml2.contains(&flag), "{id}: {flag}");
            let indicators = format!("numberOfEventIndicators=\"{}\"", info.event_indicators.len());
            assert!(xml2.contains(&indicators), "{id}: {indicators}");
        }
    }

    #[test]
    fn interfaces_are_read_from_the_xml_elements() {
        let both = "<fmiModelDescription>\n  <ModelExchange modelIdentifier=\"A\"/>\n  <CoSimulation modelIdentifier=\"A\"/>\n";
        assert_eq!(interfaces(both), ["ModelExchange", "CoSimulation"]);
        let cs =
            "<fmiModelDescription description=\"no <ModelExchange here\">\n  <CoSimulation modelIdentifier=\"A\"/>\n";
        assert_eq!(interfaces(cs), ["CoSimulation"]);
        assert!(interfaces("<fmiModelDescription/>").is_empty());
    }
}
