//! The closed loop's wiring (`wiring/person_following.json`), resolved against the four
//! models' variable tables. The same file drives the Python master and the SSP package.

use serde::Deserialize;

use crate::model::{Kind, ModelInfo};

/// The wiring file, compiled in.
pub const WIRING_JSON: &str = include_str!("../../wiring/person_following.json");

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WiringFile {
    #[allow(dead_code)]
    description: String,
    order: Vec<String>,
    step: f64,
    connections: Vec<ConnectionFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConnectionFile {
    from: (String, String),
    to: (String, String),
}

/// One connection by unit and table index; `boolean` for Boolean variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Link {
    pub source: usize,
    pub output: usize,
    pub target: usize,
    pub input: usize,
    pub boolean: bool,
}

/// The resolved wiring: the units in exchange order, the step and the links.
#[derive(Clone)]
pub struct Wiring {
    pub units: Vec<&'static ModelInfo>,
    pub step: f64,
    /// Grouped by target in exchange order (each group in file order).
    pub links: Vec<Link>,
}

impl Wiring {
    /// The links into `target`.
    pub fn links_into(&self, target: usize) -> &[Link] {
        let start = self.links.partition_point(|link| link.target < target);
        let end = self.links.partition_point(|link| link.target <= target);
        &self.links[start..end]
    }

    /// True when the exchange reads `unit`'s outputs before it recomputes them (a link back
    /// to a unit earlier in the order, or to itself): then its outputs must be computed right
    /// after its step. Otherwise they are recomputed in the exchange, with its new inputs,
    /// before anything reads them.
    pub fn read_before_exchanged(&self, unit: usize) -> bool {
        self.links.iter().any(|link| link.source == unit && link.target <= unit)
    }
}

impl std::fmt::Debug for Wiring {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.units.iter().map(|u| u.identifier).collect();
        write!(f, "Wiring({names:?}, step {}, {} links)", self.step, self.links.len())
    }
}

/// Parses and resolves the wiring; every name must exist with matching types.
pub fn resolve(text: &str, lookup: impl Fn(&str) -> Option<&'static ModelInfo>) -> Result<Wiring, String> {
    let file: WiringFile =
        serde_json::from_str(text).map_err(|e| format!("wiring: line {}, column {}: {e}", e.line(), e.column()))?;
    let units: Vec<&'static ModelInfo> = file
        .order
        .iter()
        .map(|name| lookup(name).ok_or_else(|| format!("wiring: unknown FMU {name}")))
        .collect::<Result<_, _>>()?;
    let unit_of = |name: &str| {
        units
            .iter()
            .position(|u| u.identifier == name)
            .ok_or_else(|| format!("wiring: {name} is not in the order"))
    };
    let var_of = |unit: usize, name: &str| {
        units[unit]
            .variables
            .iter()
            .position(|v| v.name == name)
            .ok_or_else(|| format!("wiring: {} has no variable {name}", units[unit].identifier))
    };
    let mut links = Vec::with_capacity(file.connections.len());
    for c in &file.connections {
        let (source, target) = (unit_of(&c.from.0)?, unit_of(&c.to.0)?);
        let (output, input) = (var_of(source, &c.from.1)?, var_of(target, &c.to.1)?);
        let (a, b) = (
            &units[source].variables[output].kind,
            &units[target].variables[input].kind,
        );
        let boolean = matches!(a, Kind::Boolean { .. });
        if boolean != matches!(b, Kind::Boolean { .. })
            || !(boolean || matches!((a, b), (Kind::Real { .. }, Kind::Real { .. })))
        {
            return Err(format!(
                "wiring: {}.{} and {}.{} have different types",
                c.from.0, c.from.1, c.to.0, c.to.1
            ));
        }
        links.push(Link {
            source,
            output,
            target,
            input,
            boolean,
        });
    }
    links.sort_by_key(|link| link.target);
    if !(file.step.is_finite() && file.step > 0.0) {
        return Err(format!("wiring: step = {} must be positive", file.step));
    }
    Ok(Wiring {
        units,
        step: file.step,
        links,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::fmus::by_identifier;

    #[test]
    fn the_wiring_resolves_and_names_its_errors() {
        let w = resolve(WIRING_JSON, by_identifier).unwrap();
        assert_eq!(w.units.len(), 4);
        assert_eq!(w.links.len(), 64);
        assert_eq!(w.links.iter().filter(|l| l.boolean).count(), 8);
        let bad = WIRING_JSON.replacen("\"d_min\"", "\"d_max\"", 1);
        assert!(
            resolve(&bad, by_identifier)
                .unwrap_err()
                .contains("has no variable d_max")
        );
        let typed = WIRING_JSON.replacen("\"hit_N\"", "\"hit_N_x\"", 1);
        assert!(resolve(&typed, by_identifier).unwrap_err().contains("different types"));
    }

    #[test]
    fn only_the_plant_is_read_before_the_exchange_recomputes_it() {
        let w = resolve(WIRING_JSON, by_identifier).unwrap();
        let read_early: Vec<&str> = (0..w.units.len())
            .filter(|&u| w.read_before_exchanged(u))
            .map(|u| w.units[u].identifier)
            .collect();
        assert_eq!(read_early, ["Quadrotor"]);
        let mut grouped = 0;
        for target in 0..w.units.len() {
            let links = w.links_into(target);
            assert!(links.iter().all(|l| l.target == target));
            grouped += links.len();
        }
        assert_eq!(grouped, w.links.len());
    }
}
