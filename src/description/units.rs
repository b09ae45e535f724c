//! Unit definitions: SI base-unit exponents and display units.

/// One `<Unit>`: name, exponents of (kg, m, s, rad), and display units (name, factor).
pub struct UnitDefinition {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64)],
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Every unit the models may use.
pub fn unit_definitions() -> &'static [UnitDefinition] {
    const UNITS: &[UnitDefinition] = &[
        UnitDefinition {
            name: "s",
            kg: 0,
            m: 0,
            s: 1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/s",
            kg: 0,
            m: 0,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/s2",
            kg: 0,
            m: 0,
            s: -2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/s3",
            kg: 0,
            m: 0,
            s: -3,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m.s",
            kg: 0,
            m: 1,
            s: 1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m",
            kg: 0,
            m: 1,
            s: 0,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m/s",
            kg: 0,
            m: 1,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m2/s",
            kg: 0,
            m: 2,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m4/s",
            kg: 0,
            m: 4,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m/s2",
            kg: 0,
            m: 1,
            s: -2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "m/s3",
            kg: 0,
            m: 1,
            s: -3,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "kg",
            kg: 1,
            m: 0,
            s: 0,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "kg.m2",
            kg: 1,
            m: 2,
            s: 0,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N",
            kg: 1,
            m: 1,
            s: -2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.m",
            kg: 1,
            m: 2,
            s: -2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.s",
            kg: 1,
            m: 1,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N/s",
            kg: 1,
            m: 1,
            s: -3,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.m.s",
            kg: 1,
            m: 2,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.m/s",
            kg: 1,
            m: 2,
            s: -3,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.s/m",
            kg: 1,
            m: 0,
            s: -1,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "N.s2/rad2",
            kg: 1,
            m: 1,
            s: 0,
            rad: -2,
            display: &[],
        },
        UnitDefinition {
            name: "N.m.s2/rad2",
            kg: 1,
            m: 2,
            s: 0,
            rad: -2,
            display: &[],
        },
        UnitDefinition {
            name: "rad",
            kg: 0,
            m: 0,
            s: 0,
            rad: 1,
            display: &[("deg", DEG)],
        },
        UnitDefinition {
            name: "rad/s",
            kg: 0,
            m: 0,
            s: -1,
            rad: 1,
            display: &[("deg/s", DEG), ("rpm", 60.0 / (2.0 * std::f64::consts::PI))],
        },
        UnitDefinition {
            name: "rad/s2",
            kg: 0,
            m: 0,
            s: -2,
            rad: 1,
            display: &[("deg/s2", DEG)],
        },
        UnitDefinition {
            name: "rad/s3",
            kg: 0,
            m: 0,
            s: -3,
            rad: 1,
            display: &[("deg/s3", DEG)],
        },
        UnitDefinition {
            name: "1",
            kg: 0,
            m: 0,
            s: 0,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/m2",
            kg: 0,
            m: -2,
            s: 0,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "s2/m2",
            kg: 0,
            m: -2,
            s: 2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "s2",
            kg: 0,
            m: 0,
            s: 2,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/N2",
            kg: -2,
            m: -2,
            s: 4,
            rad: 0,
            display: &[],
        },
        UnitDefinition {
            name: "1/(N.m)2",
            kg: -2,
            m: -4,
            s: 4,
            rad: 0,
            display: &[],
        },
    ];
    UNITS
}

/// The `<UnitDefinitions>` element for `units` (FMI 2 and 3 share the format).
pub fn unit_definitions_xml(units: &[&UnitDefinition]) -> String {
    use super::xml::{attr, number};
    if units.is_empty() {
        return String::new();
    }
    let mut out = String::from("  <UnitDefinitions>\n");
    for u in units {
        out.push_str(&format!("    <Unit{}>\n", attr("name", u.name)));
        let mut base = String::new();
        for (name, exponent) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if exponent != 0 {
                base.push_str(&attr(name, &exponent.to_string()));
            }
        }
        out.push_str(&format!("      <BaseUnit{base}/>\n"));
        for (name, factor) in u.display {
            out.push_str(&format!(
                "      <DisplayUnit{}{}/>\n",
                attr("name", name),
                attr("factor", &number(*factor))
            ));
        }
        out.push_str("    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_and_display_unit_of_every_model_is_defined() {
        for info in crate::fmus::registry() {
            for v in &info.variables {
                if let crate::model::Kind::Real { unit, display_unit, .. } = &v.kind {
                    let def = unit_definitions().iter().find(|d| d.name == *unit);
                    assert!(
                        unit.is_empty() || def.is_some(),
                        "{}: {} has undefined unit {unit}",
                        info.identifier,
                        v.name
                    );
                    if let (Some(display), Some(def)) = (display_unit, def) {
                        assert!(
                            def.display.iter().any(|(n, _)| n == display),
                            "{}: {} display unit {display}",
                            info.identifier,
                            v.name
                        );
                    }
                }
            }
        }
    }
}
