//! modelDescription.xml for FMI 2.0 and 3.0, generated from a model's variable table and its
//! probed structure, so the XML cannot drift from the code.
#![forbid(unsafe_code)]

mod fmi2;
mod fmi3;
mod units;
mod xml;

pub use fmi2::fmi2_model_description;
pub use fmi3::fmi3_model_description;
pub use units::{UnitDefinition, unit_definitions};

use crate::model::{Kind, ModelInfo};

/// The generation tool written into every modelDescription.
pub fn generation_tool() -> String {
    format!("quadfmu {}", env!("CARGO_PKG_VERSION"))
}

/// UnitDefinitions, LogCategories and DefaultExperiment: the same elements, in the same
/// place, in both versions.
fn shared_elements(info: &ModelInfo) -> String {
    use xml::{attr, number};
    let mut x = units::unit_definitions_xml(&used_units(info));
    x.push_str("  <LogCategories>\n");
    for (_, name, description) in crate::fmi::logger::CATEGORIES {
        x.push_str(&format!(
            "    <Category{}{}/>\n",
            attr("name", name),
            attr("description", description)
        ));
    }
    x.push_str("  </LogCategories>\n");
    let e = info.default_experiment;
    x.push_str(&format!(
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>\n",
        number(e.start_time),
        number(e.stop_time),
        number(e.tolerance),
        number(e.step_size)
    ));
    x
}

/// The attributes of a Real / Float64 variable; `derivative` maps the state's table index to
/// the version's reference (FMI 2: 1-based index, FMI 3: value reference).
fn real_attributes(kind: &Kind, with_start: bool, derivative: fn(usize) -> usize) -> String {
    use xml::{number, opt_attr};
    let Kind::Real {
        start,
        unit,
        display_unit,
        min,
        max,
        nominal,
        derivative_of,
    } = kind
    else {
        return String::new();
    };
    [
        opt_attr("unit", (!unit.is_empty()).then(|| unit.to_string())),
        opt_attr("displayUnit", display_unit.map(str::to_owned)),
        opt_attr("min", min.map(number)),
        opt_attr("max", max.map(number)),
        opt_attr("nominal", nominal.map(number)),
        opt_attr("start", start.filter(|_| with_start).map(number)),
        opt_attr("derivative", derivative_of.map(|s| derivative(s).to_string())),
    ]
    .concat()
}

/// The units used by `info`'s variables, in first-use order.
fn used_units(info: &ModelInfo) -> Vec<&'static UnitDefinition> {
    let mut seen: Vec<&'static UnitDefinition> = Vec::new();
    for v in &info.variables {
        let unit = v.unit();
        if unit.is_empty() {
            continue;
        }
        if let Some(def) = unit_definitions().iter().find(|d| d.name == unit)
            && !seen.iter().any(|d| d.name == unit)
        {
            seen.push(def);
        }
    }
    seen
}
