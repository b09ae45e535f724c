//! The checked-in modelDescription.xml files equal what the variable tables generate now,
//! and the probed ModelStructure says what the physics says.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use std::path::Path;

use quadfmu::description::{fmi2_model_description, fmi3_model_description};
use quadfmu::fmus::{by_identifier, registry};

#[test]
fn checked_in_model_descriptions_match_the_tables() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for info in registry() {
        for (version, xml) in [
            ("fmi2", fmi2_model_description(info)),
            ("fmi3", fmi3_model_description(info)),
        ] {
            let path = root
                .join("modelDescription")
                .join(version)
                .join(format!("{}.xml", info.identifier));
            let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                checked_in == xml,
                "{} is stale: run `cargo run --release -p fmu-build` and commit modelDescription/",
                path.display()
            );
        }
    }
}

#[test]
fn generated_xml_is_deterministic() {
    let info = by_identifier("Quadrotor").unwrap();
    assert_eq!(fmi3_model_description(info), fmi3_model_description(info));
}

fn deps(name: &str) -> Vec<&'static str> {
    let info = by_identifier("Quadrotor").unwrap();
    let index = info.variables.iter().position(|v| v.name == name).unwrap();
    let s = info.structure();
    let d = s
        .outputs
        .iter()
        .chain(&s.derivatives)
        .find(|d| d.unknown == index)
        .unwrap();
    d.knowns.iter().map(|&k| info.variables[k].name.as_ref()).collect()
}

#[test]
fn structure_follows_the_physics() {
    assert_eq!(deps("x"), ["x"]);
    assert_eq!(deps("der(x)"), ["vx"]);
    assert_eq!(deps("der(rotor_speed_1)"), ["rotor_speed_cmd_1", "rotor_speed_1"]);
    assert_eq!(deps("roll"), ["qw", "qx", "qy", "qz"]);
    let dvx = deps("der(vx)");
    for k in [
        "force_ext_x",
        "wind_x",
        "wind_y",
        "wind_z",
        "z",
        "vx",
        "vy",
        "vz",
        "qw",
        "qx",
        "qy",
        "qz",
        "rotor_speed_1",
        "rotor_speed_4",
    ] {
        assert!(dvx.contains(&k), "der(vx) should depend on {k}: {dvx:?}");
    }
    for k in [
        "x",
        "y",
        "p",
        "q",
        "r",
        "force_ext_y",
        "torque_ext_x",
        "rotor_speed_cmd_1",
    ] {
        assert!(!dvx.contains(&k), "der(vx) must not depend on {k}");
    }
    let dp = deps("der(p)");
    assert!(dp.contains(&"torque_ext_x") && dp.contains(&"q") && dp.contains(&"r") && !dp.contains(&"torque_ext_y"));
    // thrust depends on height only through ground/ceiling effect: probed with both on
    assert_eq!(
        deps("thrust"),
        ["z", "rotor_speed_1", "rotor_speed_2", "rotor_speed_3", "rotor_speed_4"]
    );
}

#[test]
fn initial_unknowns_depend_on_parameters_and_flags() {
    let info = by_identifier("Quadrotor").unwrap();
    let index = info.variables.iter().position(|v| v.name == "der(vz)").unwrap();
    let d = info
        .structure()
        .initial_unknowns
        .iter()
        .find(|d| d.unknown == index)
        .unwrap();
    let names: Vec<&str> = d.knowns.iter().map(|&k| info.variables[k].name.as_ref()).collect();
    for k in [
        "mass",
        "k_f",
        "g",
        "ground_effect",
        "ceiling_effect",
        "drag_z",
        "rotor_speed_1",
        "qx",
    ] {
        assert!(
            names.contains(&k),
            "der(vz) initial unknown should depend on {k}: {names:?}"
        );
    }
    assert!(!names.contains(&"Ixx") && !names.contains(&"internal_step"));
}

/// Every count an FMI 3 function reports equals what the checked-in XML declares, for every
/// registered Model Exchange model, and the functions that take those counts accept them.
#[test]
fn counts_the_functions_report_equal_the_xml() {
    use quadfmu::fmi::fmi3::*;
    use quadfmu::fmi::types::Status;
    for info in quadfmu::fmus::registry().iter().filter(|m| m.model_exchange) {
        let xml = std::fs::read_to_string(format!(
            "{}/modelDescription/fmi3/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            info.identifier
        ))
        .unwrap();
        let declared_indicators = xml.matches("<EventIndicator ").count();
        let declared_states = xml.matches("<ContinuousStateDerivative ").count();
        let fmu = common::Fmu3::of(info.identifier, false);
        fmu.initialize();
        let (mut indicators, mut states) = (usize::MAX, usize::MAX);
        unsafe {
            assert_eq!(fmi3GetNumberOfEventIndicators(fmu.handle, &mut indicators), Status::OK);
            assert_eq!(fmi3GetNumberOfContinuousStates(fmu.handle, &mut states), Status::OK);
        }
        assert_eq!(indicators, declared_indicators, "{}: event indicators", info.identifier);
        assert_eq!(states, declared_states, "{}: continuous states", info.identifier);
        let mut values = vec![0.0; indicators.max(states)];
        unsafe {
            assert_eq!(
                fmi3GetEventIndicators(fmu.handle, values.as_mut_ptr(), indicators),
                Status::OK,
                "{}",
                info.identifier
            );
            assert_eq!(
                fmi3GetNominalsOfContinuousStates(fmu.handle, values.as_mut_ptr(), states),
                Status::OK
            );
            assert_eq!(
                fmi3GetContinuousStates(fmu.handle, values.as_mut_ptr(), states),
                Status::OK
            );
        }
    }
}

/// The rotor table of docs/conventions.md and every rotor variable's description come from
/// the one layout table (`src/physics/layout.rs`).
#[test]
fn rotor_docs_and_descriptions_follow_the_layout_table() {
    use quadfmu::physics::layout::RotorLayout;
    use quadfmu::physics::vehicle::{RotorCraft, Vehicle};
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/conventions.md")).unwrap();
    let table = <RotorCraft<f64> as Vehicle<f64>>::actuator_table();
    assert!(
        page.contains(&table),
        "docs/conventions.md's rotor table differs from:\n{table}"
    );
    for (model, prefixes) in [
        ("Quadrotor", &["rotor_speed_cmd_", "rotor_speed_"][..]),
        ("FollowController", &["rotor_speed_cmd_"][..]),
    ] {
        let info = quadfmu::fmus::by_identifier(model).unwrap();
        for prefix in prefixes {
            for i in 1..=4 {
                let name = format!("{prefix}{i}");
                let variable = info.variables.iter().find(|v| v.name == name).unwrap();
                assert!(
                    variable.description.contains(&RotorLayout::rotor_sentence(i)),
                    "{model}.{name}: {:?} does not state {:?}",
                    variable.description,
                    RotorLayout::rotor_sentence(i)
                );
            }
        }
    }
}
