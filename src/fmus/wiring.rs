//! The wiring files (`wiring/*.json`, format in `docs/wiring-format.md`): named units (model
//! instances), their parameter bindings and the connections, with `{i}` templates for N
//! vehicles, parsed strictly and resolved against the models' variable tables into the
//! composite engine's [`Wiring`]. The same files drive the Python master, the SSP package and
//! the container FMU; `person_following.json` is compiled in for the PersonFollowing FMU.

use std::collections::HashSet;
use std::fmt;

use serde::Deserialize;
use serde::de::{MapAccess, Visitor};

pub use crate::model::composite::{Binding, Link, Source, Wiring};
use crate::model::composite::{bindable, fits, kind_name};
use crate::model::{Causality, Kind, ModelInfo, Value};

/// The PersonFollowing loop's wiring file, compiled in.
pub const WIRING_JSON: &str = include_str!("../../wiring/person_following.json");

/// The person-following loop with a tracking-family FMU flying the drone
/// (`wiring/person_following_tracked.json`; its [`TRACKER_UNIT`] is a CascadeTracker, and
/// [`resolve_choosing`] sets it to any member).
pub const TRACKED_WIRING_JSON: &str = include_str!("../../wiring/person_following_tracked.json");

/// The person-following loop with seed 004's depth camera feeding FollowController's
/// fuzzy-sections avoidance (`wiring/person_following_fuzzy.json`).
pub const FUZZY_WIRING_JSON: &str = include_str!("../../wiring/person_following_fuzzy.json");

/// The tracked loop with the depth camera (`wiring/person_following_tracked_fuzzy.json`).
pub const TRACKED_FUZZY_WIRING_JSON: &str = include_str!("../../wiring/person_following_tracked_fuzzy.json");

/// The unit of the tracked loop that flies the drone.
pub const TRACKER_UNIT: &str = "Tracker";

/// (unit, model): a unit resolved as an instance of `model` instead of the model its file
/// names (a template unit is named with its `{i}`).
pub type ModelChoice<'a> = (&'a str, &'a str);

/// The most vehicles a template may expand to (every expansion is bounded work).
pub const MAX_VEHICLES: u32 = 64;

/// The placeholder a template expands.
const PLACEHOLDER: &str = "{i}";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WiringFile {
    #[allow(dead_code)]
    description: String,
    step: f64,
    #[serde(default)]
    vehicles: Option<u32>,
    units: Vec<UnitFile>,
    connections: Vec<ConnectionFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UnitFile {
    name: String,
    model: String,
    #[serde(default)]
    parameters: Bindings,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConnectionFile {
    from: String,
    to: String,
    #[serde(default)]
    variables: Option<Vec<String>>,
}

/// A unit's `parameters` object in file order; a name given twice is an error (a plain map
/// would keep the last one silently).
#[derive(Default)]
struct Bindings(Vec<(String, serde_json::Value)>);

impl<'de> Deserialize<'de> for Bindings {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Pairs;
        impl<'de> Visitor<'de> for Pairs {
            type Value = Bindings;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object of parameter bindings")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Bindings, A::Error> {
                let mut pairs: Vec<(String, serde_json::Value)> = Vec::new();
                while let Some((key, value)) = map.next_entry::<String, serde_json::Value>()? {
                    if pairs.iter().any(|(k, _)| *k == key) {
                        return Err(serde::de::Error::custom(format!("parameter {key} is bound twice")));
                    }
                    pairs.push((key, value));
                }
                Ok(Bindings(pairs))
            }
        }
        deserializer.deserialize_map(Pairs)
    }
}

/// A unit after template expansion.
struct UnitEntry {
    name: String,
    model: String,
    /// The binding values for this instance (a template's lists picked at its index).
    parameters: Vec<(String, serde_json::Value)>,
}

/// One endpoint pair after template and bundle expansion: ((unit, variable), (unit, variable)).
type Pair = ((String, String), (String, String));

/// Replaces every `{i}` in `text` by `i`.
fn instance(text: &str, i: u32) -> String {
    text.replace(PLACEHOLDER, &i.to_string())
}

/// A unit or variable name: ASCII letters, digits and `_`, not empty.
fn check_name(what: &str, name: &str) -> Result<(), String> {
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(format!(
            "wiring: {what} {name:?} is not a name (letters, digits and _ only, and {PLACEHOLDER} in a template)"
        ));
    }
    Ok(())
}

/// The vehicle indices a template entry expands to (1..=N), or an error naming the entry.
fn indices(vehicles: Option<u32>, entry: &str) -> Result<std::ops::RangeInclusive<u32>, String> {
    match vehicles {
        Some(n) => Ok(1..=n),
        None => Err(format!(
            "wiring: {entry} is a {PLACEHOLDER} template, but the file gives no \"vehicles\" count"
        )),
    }
}

/// Expands the unit templates in place, in file order.
fn expand_units(file: &WiringFile) -> Result<Vec<UnitEntry>, String> {
    let mut out = Vec::new();
    for unit in &file.units {
        if !unit.name.contains(PLACEHOLDER) {
            for (key, value) in &unit.parameters.0 {
                if value.is_array() {
                    return Err(format!(
                        "wiring: unit {}: parameter {key} lists one value per vehicle, but the unit is not a {PLACEHOLDER} template",
                        unit.name
                    ));
                }
            }
            out.push(UnitEntry {
                name: unit.name.clone(),
                model: unit.model.clone(),
                parameters: unit.parameters.0.clone(),
            });
            continue;
        }
        for i in indices(file.vehicles, &format!("unit {}", unit.name))? {
            let mut parameters = Vec::with_capacity(unit.parameters.0.len());
            for (key, value) in &unit.parameters.0 {
                let value = match value {
                    serde_json::Value::Array(list) => {
                        let n = file.vehicles.unwrap_or(0) as usize;
                        if list.len() != n {
                            return Err(format!(
                                "wiring: unit {}: parameter {key} lists {} values for {n} vehicles",
                                unit.name,
                                list.len()
                            ));
                        }
                        list[(i - 1) as usize].clone()
                    }
                    other => other.clone(),
                };
                parameters.push((key.clone(), value));
            }
            out.push(UnitEntry {
                name: instance(&unit.name, i),
                model: unit.model.clone(),
                parameters,
            });
        }
    }
    Ok(out)
}

/// Splits `unit.variable`.
fn endpoint(text: &str) -> Result<(String, String), String> {
    match text.split_once('.') {
        Some((unit, variable)) => Ok((unit.to_owned(), variable.to_owned())),
        None => Err(format!(
            "wiring: {text:?} is not unit.variable (or give \"variables\" for a bundle between two units)"
        )),
    }
}

/// Expands the connection templates and bundles in place, in file order.
fn expand_connections(file: &WiringFile) -> Result<Vec<Pair>, String> {
    let mut out = Vec::new();
    for c in &file.connections {
        let copies: Vec<(String, String)> = if c.from.contains(PLACEHOLDER) || c.to.contains(PLACEHOLDER) {
            indices(file.vehicles, &format!("the connection {} -> {}", c.from, c.to))?
                .map(|i| (instance(&c.from, i), instance(&c.to, i)))
                .collect()
        } else {
            vec![(c.from.clone(), c.to.clone())]
        };
        for (from, to) in copies {
            match &c.variables {
                None => out.push((endpoint(&from)?, endpoint(&to)?)),
                Some(variables) => {
                    if from.contains('.') || to.contains('.') || variables.is_empty() {
                        return Err(format!(
                            "wiring: the bundle {from} -> {to} needs two unit names and at least one variable"
                        ));
                    }
                    for v in variables {
                        out.push(((from.clone(), v.clone()), (to.clone(), v.clone())));
                    }
                }
            }
        }
    }
    Ok(out)
}

/// A binding's value from the file, checked against the bound variable's kind.
fn binding_source(kind: &Kind, value: &serde_json::Value, at: &str) -> Result<Source, String> {
    use serde_json::Value as J;
    let literal = |value: Value| {
        if fits(kind, &value) {
            Ok(Source::Literal(value))
        } else {
            Err(format!("{at} is {}: {value:?} does not fit", kind_name(kind)))
        }
    };
    match value {
        J::String(name) => Ok(Source::Host(name.clone())),
        J::Bool(b) => literal(Value::Boolean(*b)),
        J::Number(n) => match (kind, n.as_i64()) {
            (Kind::Integer { .. }, Some(i)) => i32::try_from(i)
                .map(|i| Source::Literal(Value::Integer(i)))
                .map_err(|_| format!("{at}: {i} is out of the Integer range")),
            (Kind::Integer { .. }, None) => Err(format!("{at} is an Integer: {n} is not one")),
            _ => literal(Value::Real(n.as_f64().unwrap_or(f64::NAN))),
        },
        J::Object(fields) => {
            let keys: Vec<&str> = fields.keys().map(String::as_str).collect();
            match (
                keys.as_slice(),
                fields.get("value"),
                fields.get("from"),
                fields.get("add"),
            ) {
                (["value"], Some(J::String(s)), _, _) => literal(Value::String(s.clone())),
                (["value"], Some(other), _, _) => binding_source(kind, other, at),
                (["add", "from"] | ["from", "add"], _, Some(J::String(from)), Some(J::Number(add))) => {
                    if !matches!(kind, Kind::Real { .. }) {
                        return Err(format!("{at}: an offset needs a Real, and it is {}", kind_name(kind)));
                    }
                    Ok(Source::Offset {
                        from: from.clone(),
                        add: add.as_f64().unwrap_or(f64::NAN),
                    })
                }
                _ => Err(format!(
                    "{at}: an object binding is {{\"value\": literal}} or {{\"from\": \"host value\", \"add\": number}}"
                )),
            }
        }
        J::Null | J::Array(_) => Err(format!(
            "{at}: a binding is a host value's name, a literal, {{\"value\": ...}} or {{\"from\": ..., \"add\": ...}}"
        )),
    }
}

/// Parses and resolves a wiring file: unit names unique, models known, every endpoint an
/// existing output or input of matching type (Real or Boolean), no input driven twice,
/// bindings only on parameters or exact start values with literals of the right type. The
/// host references are checked when a loop is built ([`Wiring::check_host`]).
pub fn resolve(text: &str, lookup: impl Fn(&str) -> Option<&'static ModelInfo>) -> Result<Wiring, String> {
    resolve_choosing(text, &[], lookup)
}

/// Sets the model of each unit in `choices` on the parsed file; an error when a choice names
/// no unit, or a name two units share.
fn choose_models(file: &mut WiringFile, choices: &[ModelChoice]) -> Result<(), String> {
    for &(unit, model) in choices {
        let mut named = file.units.iter_mut().filter(|u| u.name == unit);
        match (named.next(), named.next()) {
            (Some(entry), None) => entry.model = model.to_owned(),
            (None, _) => return Err(format!("wiring: no unit is named {unit}, so it cannot be a {model}")),
            (Some(_), Some(_)) => return Err(format!("wiring: two units are named {unit}")),
        }
    }
    Ok(())
}

/// [`resolve`], with the units of `choices` instances of the models chosen there.
pub fn resolve_choosing(
    text: &str,
    choices: &[ModelChoice],
    lookup: impl Fn(&str) -> Option<&'static ModelInfo>,
) -> Result<Wiring, String> {
    let mut file: WiringFile =
        serde_json::from_str(text).map_err(|e| format!("wiring: line {}, column {}: {e}", e.line(), e.column()))?;
    choose_models(&mut file, choices)?;
    if !(file.step.is_finite() && file.step > 0.0) {
        return Err(format!("wiring: step = {} must be positive", file.step));
    }
    if let Some(n) = file.vehicles
        && !(1..=MAX_VEHICLES).contains(&n)
    {
        return Err(format!("wiring: vehicles = {n} must be from 1 to {MAX_VEHICLES}"));
    }
    let entries = expand_units(&file)?;
    let mut names: Vec<String> = Vec::with_capacity(entries.len());
    let mut units: Vec<&'static ModelInfo> = Vec::with_capacity(entries.len());
    let mut bindings = Vec::with_capacity(entries.len());
    for entry in &entries {
        check_name("unit name", &entry.name)?;
        if names.contains(&entry.name) {
            return Err(format!("wiring: two units are named {}", entry.name));
        }
        let info = lookup(&entry.model)
            .ok_or_else(|| format!("wiring: unit {}: unknown model {}", entry.name, entry.model))?;
        let mut resolved = Vec::with_capacity(entry.parameters.len());
        for (key, value) in &entry.parameters {
            let at = format!("wiring: unit {}: parameter {key}", entry.name);
            let variable = info
                .variables
                .iter()
                .position(|v| v.name == *key)
                .ok_or_else(|| format!("wiring: unit {} ({}) has no variable {key}", entry.name, entry.model))?;
            if !bindable(&info.variables[variable]) {
                return Err(format!(
                    "{at} cannot be bound (only parameters and exact start values; inputs come from connections)"
                ));
            }
            resolved.push(Binding {
                variable,
                source: binding_source(&info.variables[variable].kind, value, &at)?,
            });
        }
        names.push(entry.name.clone());
        units.push(info);
        bindings.push(resolved);
    }
    let unit_of = |name: &str| {
        names.iter().position(|n| n == name).ok_or_else(|| {
            format!(
                "wiring: a connection names the unit {name}, which is not in the units ({})",
                names.join(", ")
            )
        })
    };
    let var_of = |unit: usize, name: &str, causality: Causality, role: &str| {
        let info = units[unit];
        let index = info.variables.iter().position(|v| v.name == name).ok_or_else(|| {
            format!(
                "wiring: unit {} ({}) has no variable {name}",
                names[unit], info.identifier
            )
        })?;
        if info.variables[index].causality != causality {
            return Err(format!("wiring: {}.{name} is not an {role}", names[unit]));
        }
        Ok(index)
    };
    let pairs = expand_connections(&file)?;
    let mut links = Vec::with_capacity(pairs.len());
    let mut driven: HashSet<(usize, usize)> = HashSet::with_capacity(pairs.len());
    for ((from_unit, from_var), (to_unit, to_var)) in &pairs {
        let (source, target) = (unit_of(from_unit)?, unit_of(to_unit)?);
        let output = var_of(source, from_var, Causality::Output, "output")?;
        let input = var_of(target, to_var, Causality::Input, "input")?;
        let (a, b) = (
            &units[source].variables[output].kind,
            &units[target].variables[input].kind,
        );
        let boolean = matches!(a, Kind::Boolean { .. });
        if boolean != matches!(b, Kind::Boolean { .. })
            || !(boolean || matches!((a, b), (Kind::Real { .. }, Kind::Real { .. })))
        {
            return Err(format!(
                "wiring: {from_unit}.{from_var} and {to_unit}.{to_var} have different types (or one a connection cannot carry)"
            ));
        }
        if !driven.insert((target, input)) {
            return Err(format!(
                "wiring: {to_unit}.{to_var} is driven twice (again by {from_unit}.{from_var})"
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
    Ok(Wiring {
        names,
        units,
        bindings,
        step: file.step,
        links,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::fmus::by_identifier;

    const TWO_DRONES: &str = include_str!("../../wiring/two_drones.json");

    fn error(text: &str) -> String {
        resolve(text, by_identifier).unwrap_err()
    }

    #[test]
    fn the_wiring_resolves_and_names_its_errors() {
        let w = resolve(WIRING_JSON, by_identifier).unwrap();
        assert_eq!(w.units.len(), 4);
        assert_eq!(w.links.len(), 64);
        assert_eq!(w.links.iter().filter(|l| l.boolean).count(), 8);
        let bad = WIRING_JSON.replacen("\"d_min\"", "\"d_max\"", 1);
        assert!(error(&bad).contains("has no variable d_max"), "{}", error(&bad));
        let typed = WIRING_JSON.replacen("\"PersonTarget.x\"", "\"PersonTarget.arrived\"", 1);
        assert!(error(&typed).contains("different types"), "{}", error(&typed));
    }

    #[test]
    fn only_the_plant_is_read_before_the_exchange_recomputes_it() {
        let w = resolve(WIRING_JSON, by_identifier).unwrap();
        let read_early: Vec<&str> = (0..w.units.len())
            .filter(|&u| w.read_before_exchanged(u))
            .map(|u| w.names[u].as_str())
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

    #[test]
    fn templates_expand_per_vehicle_with_their_own_names_links_and_values() {
        let w = resolve(TWO_DRONES, by_identifier).unwrap();
        let names: Vec<&str> = w.names.iter().map(String::as_str).collect();
        assert_eq!(names.len(), 7, "{names:?}");
        assert_eq!(w.units.iter().filter(|u| u.identifier == "Quadrotor").count(), 2);
        assert!(names.contains(&"drone1") && names.contains(&"drone2"), "{names:?}");
        // every drone's loop is the single loop's 60 links plus the person's 7 into its controller
        assert_eq!(w.links.len(), 2 * 64);
        // the per-vehicle list picks each drone's own lateral offset
        let offsets: Vec<&Source> = ["controller1", "controller2"]
            .iter()
            .map(|n| {
                let u = w.unit(n).unwrap();
                let lateral = w.units[u]
                    .variables
                    .iter()
                    .position(|v| v.name == "lateral_offset")
                    .unwrap();
                &w.bindings[u].iter().find(|b| b.variable == lateral).unwrap().source
            })
            .collect();
        assert_eq!(offsets[0], &Source::Literal(Value::Real(0.0)));
        assert_eq!(offsets[1], &Source::Literal(Value::Real(1.0)));
    }

    /// A small valid file to break one way at a time.
    const SMALL: &str = r#"{"description": "d", "step": 0.002, "vehicles": 2,
      "units": [{"name": "person", "model": "PersonTarget"},
                {"name": "c{i}", "model": "FollowController", "parameters": {"follow_dist": [1.0, 2.0]}}],
      "connections": [{"from": "person.x", "to": "c{i}.person_x"}]}"#;

    #[test]
    fn every_kind_of_mistake_is_refused_with_its_reason() {
        assert_eq!(resolve(SMALL, by_identifier).unwrap().links.len(), 2);
        // (what to replace in SMALL, by what, a part of the error)
        let cases = [
            ("\"d\",", "\"d\", \"extra\": 1,", "unknown field `extra`"),
            ("\"person\", \"model\"", "\"person\", \"modl\"", "unknown field `modl`"),
            (
                "\"units\": [{",
                "\"units\": [{\"name\": \"person\", \"model\": \"PersonTarget\"}, {",
                "two units are named person",
            ),
            ("person.x", "persn.x", "names the unit persn"),
            ("person.x", "person.nope", "has no variable nope"),
            ("person.x", "person.arrived", "different types"),
            (
                "}]}",
                "}, {\"from\": \"person.y\", \"to\": \"c1.person_x\"}]}",
                "driven twice",
            ),
            ("person.x", "person.scene", "is not an output"),
            ("\"PersonTarget\"", "\"Nobody\"", "unknown model Nobody"),
            (", \"vehicles\": 2", "", "gives no \"vehicles\""),
            ("[1.0, 2.0]", "[1.0]", "lists 1 values for 2 vehicles"),
            ("[1.0, 2.0]", "true", "is a Real"),
            ("\"follow_dist\"", "\"x\"", "cannot be bound"),
            ("[1.0, 2.0]", "1.0, \"follow_dist\": 2.0", "follow_dist is bound twice"),
            ("\"step\": 0.002", "\"step\": 0", "must be positive"),
            ("\"vehicles\": 2", "\"vehicles\": 1000", "must be from 1"),
            ("\"c{i}\"", "\"c.{i}\"", "is not a name"),
        ];
        for (from, to, expected) in cases {
            let e = error(&SMALL.replace(from, to));
            assert!(e.contains(expected), "{expected:?} not in {e:?}");
        }
    }

    #[test]
    fn the_tracked_loop_flies_the_member_it_is_given() {
        let file = resolve(TRACKED_WIRING_JSON, by_identifier).unwrap();
        assert_eq!(
            file.units[file.unit(TRACKER_UNIT).unwrap()].identifier,
            "CascadeTracker"
        );
        for member in ["GeometricTracker", "PassivityTracker"] {
            let w = resolve_choosing(TRACKED_WIRING_JSON, &[(TRACKER_UNIT, member)], by_identifier).unwrap();
            let unit = w.unit(TRACKER_UNIT).unwrap();
            assert_eq!(w.units[unit].identifier, member);
            // the rest of the loop is the file's
            assert_eq!(w.links.len(), file.links.len());
        }
    }

    #[test]
    fn a_model_choice_names_one_unit_of_the_file() {
        let choose = |text: &str, unit| resolve_choosing(text, &[(unit, "GeometricTracker")], by_identifier);
        let e = choose(TRACKED_WIRING_JSON, "Pilot").unwrap_err();
        assert!(e.contains("no unit is named Pilot"), "{e}");
        let twice = TRACKED_WIRING_JSON.replace("\"name\": \"ProximitySensors\"", "\"name\": \"Tracker\"");
        assert_ne!(twice, TRACKED_WIRING_JSON, "the file names a ProximitySensors unit");
        let e = choose(&twice, TRACKER_UNIT).unwrap_err();
        assert!(e.contains("two units are named Tracker"), "{e}");
        // a choice of a model that is not known fails as a file's unknown model does
        let e = resolve_choosing(TRACKED_WIRING_JSON, &[(TRACKER_UNIT, "Nope")], by_identifier).unwrap_err();
        assert!(e.contains("unknown model Nope"), "{e}");
    }
}
