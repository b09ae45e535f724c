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

use crate::model::ModelInfo;

/// The generation tool written into every modelDescription.
pub fn generation_tool() -> String {
    format!("quadfmu {}", env!("CARGO_PKG_VERSION"))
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
