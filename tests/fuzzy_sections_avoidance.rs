//! Seed 004's frontal obstacle (section 2.5) flown through the FMI 3 C functions in-process:
//! PersonTarget's place is taken by a person walking east at 1 m/s (inputs set here), and
//! ProximitySensors, DepthSections (the seed's 10 fps) and FollowController with
//! avoidance = fuzzy-sections and the safety filter fly the Quadrotor (Co-Simulation, 2 ms
//! exchange, the wiring's order). The obstacle is a wide low block across the way, its top
//! 0.25 m below the flight altitude: level with the drone it leaves the rays' plane empty, so
//! the camera's bottom sections see it first, every bottom one occupied, and the seed's sequence
//! climbs (I and III free: climb and roll). The exact clearance of the plant's centre to the
//! block (the scene's parry World), less the body radius, must stay positive.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, VEHICLE_STATE, Value};
use nalgebra::Vector3;
use quadfmu::fmi::types::Status;
use quadfmu::scene::{Scene, World};

const H: f64 = 0.002;
/// FollowController's default body_radius [m].
const BODY_RADIUS: f64 = 0.35;
/// The person's walking speed [m/s] and where they stop [m].
const WALK: (f64, f64) = (1.0, 12.0);

/// The scene: an open field with one block, x 4 .. 5, y -3 .. 3, top at 1.25 m.
fn scene_file() -> std::path::PathBuf {
    let text = r#"{
  "name": "seed004-frontal",
  "bounds": {"min": [-5.0, -10.0, 0.0], "max": [20.0, 10.0, 6.0]},
  "obstacles": [{"type": "box", "center": [4.5, 0.0, 0.625], "half_extents": [0.5, 3.0, 0.625], "yaw": 0.0}],
  "person": {"start": [1.2, 0.0], "goal": [12.0, 0.0], "seed": 1, "speed": 1.0},
  "drone": {"start": [0.0, 0.0, 1.5], "yaw": 0.0}
}"#;
    let path = std::env::temp_dir().join(format!("quadfmu-seed004-frontal-{}.json", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

/// What a flight saw.
#[derive(Debug)]
struct Flight {
    min_clearance: f64,
    max_z: f64,
    final_x: f64,
    /// The manoeuvres (FollowController's fuzzy_manoeuvre codes) in the order first seen.
    manoeuvres: Vec<i32>,
}

fn fly(avoidance_enabled: bool, safety_filter: bool, seconds: f64) -> Flight {
    let path = scene_file();
    let scene_name: &'static str = Box::leak(path.to_string_lossy().into_owned().into_boxed_str());
    let world = World::new(Scene::from_file(&path).unwrap());
    let (plant, sensors, camera, controller) = (
        Fmu3::of("Quadrotor", true),
        Fmu3::of("ProximitySensors", true),
        Fmu3::of("DepthSections", true),
        Fmu3::of("FollowController", true),
    );
    for fmu in [&sensors, &camera] {
        assert_eq!(fmu.set_value("scene", &Value::Text(scene_name)), Status::OK);
    }
    assert_eq!(camera.set("update_period", 0.1), Status::OK);
    assert_eq!(controller.set_flag("avoidance_enabled", avoidance_enabled), Status::OK);
    assert_eq!(controller.set_flag("safety_filter", safety_filter), Status::OK);
    assert_eq!(
        controller.set_value("avoidance", &Value::Text("fuzzy-sections")),
        Status::OK
    );
    for (name, value) in [("x", 0.0), ("y", 0.0), ("z", 1.5)] {
        assert_eq!(plant.set(name, value), Status::OK);
    }
    for fmu in [&plant, &sensors, &camera, &controller] {
        fmu.initialize();
    }
    let mut flight = Flight {
        min_clearance: f64::INFINITY,
        max_z: f64::NEG_INFINITY,
        final_x: f64::NAN,
        manoeuvres: Vec::new(),
    };
    let sections: Vec<String> = ["min_depth", "occupied"]
        .iter()
        .flat_map(|q| ["I", "II", "III", "IV", "V", "VI"].map(|s| format!("{q}_{s}")))
        .chain(["camera_azimuth".to_owned()])
        .collect();
    let rays = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
    let steps = (seconds / H).round() as usize;
    for k in 0..steps {
        let t = k as f64 * H;
        let person_x = (1.2 + WALK.0 * t).min(WALK.1);
        let person_vx = if person_x < WALK.1 { WALK.0 } else { 0.0 };
        for (name, value) in [("person_x", person_x), ("person_vx", person_vx)] {
            assert_eq!(controller.set(name, value), Status::OK);
        }
        for name in ["x", "y", "z", "qw", "qx", "qy", "qz"] {
            assert_eq!(sensors.set(name, plant.get(name)), Status::OK);
        }
        for name in ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"] {
            assert_eq!(camera.set(name, plant.get(name)), Status::OK);
        }
        for name in VEHICLE_STATE {
            assert_eq!(controller.set(name, plant.get(name)), Status::OK);
        }
        for ray in rays {
            let flag = format!("hit_{ray}");
            assert_eq!(controller.set_flag(&flag, sensors.get_flag(&flag)), Status::OK);
            for axis in ["x", "y", "z"] {
                let name = format!("hit_{ray}_{axis}");
                assert_eq!(controller.set(&name, sensors.get(&name)), Status::OK);
            }
        }
        assert_eq!(controller.set("d_min", sensors.get("d_min")), Status::OK);
        for name in &sections {
            assert_eq!(controller.set(name, camera.get(name)), Status::OK);
        }
        for i in 1..=4 {
            let name = format!("rotor_speed_cmd_{i}");
            assert_eq!(plant.set(&name, controller.get(&name)), Status::OK);
        }
        let code = controller.get("fuzzy_manoeuvre") as i32;
        if !flight.manoeuvres.contains(&code) {
            flight.manoeuvres.push(code);
        }
        for fmu in [&sensors, &camera, &controller, &plant] {
            assert_eq!(fmu.step(t, H), Status::OK, "{} at {t}: {:?}", fmu.model, fmu.errors());
        }
        let position = Vector3::new(plant.get("x"), plant.get("y"), plant.get("z"));
        flight.min_clearance = flight.min_clearance.min(world.clearance(&position) - BODY_RADIUS);
        flight.max_z = flight.max_z.max(position.z);
        flight.final_x = position.x;
    }
    std::fs::remove_file(&path).ok();
    flight
}

/// With fuzzy-sections and the filter the drone sees the block in every bottom section, climbs
/// and rolls (the sequence's I / III stage), holds the climb over the block and flies on behind
/// the person (measured: clearance 0.204 m, highest 2.37 m, ending at x = 10.81). The filter
/// alone has no point to keep away from until the pitched rays clip the block's top edge, and
/// the drone at 1.5 m touches it (measured -0.059 m): the climb is what clears it.
#[test]
fn a_frontal_obstacle_with_fuzzy_sections_and_the_filter_climbs_without_a_collision() {
    let fuzzy = fly(true, true, 14.0);
    println!("fuzzy-sections + filter: {fuzzy:?}");
    // 0.1 m: half the measured clearance, far above the 2 ms step's 2.4 mm of travel
    assert!(fuzzy.min_clearance > 0.1, "{fuzzy:?}");
    // the climb: more than the 0.33 m the altitude loop alone would give the seed's k_T
    // (0.3 g / kp_z), well under the measured 0.87 m
    assert!(fuzzy.max_z - 1.5 > 0.4, "{fuzzy:?}");
    assert!(
        fuzzy.manoeuvres.contains(&2) || fuzzy.manoeuvres.contains(&-2),
        "{fuzzy:?}"
    );
    // past the block (its far face at x = 5) and following: 1.2 m behind the person at 12 m
    assert!((fuzzy.final_x - 10.8).abs() < 0.3, "{fuzzy:?}");
    let filter_alone = fly(false, true, 14.0);
    println!("filter alone: {filter_alone:?}");
    assert!(
        filter_alone.min_clearance < 0.0 && filter_alone.max_z < 1.6,
        "{filter_alone:?}"
    );
    // for the ablation: the fuzzy law without the filter (measured clearance 0.268 m)
    println!("fuzzy-sections, no filter: {:?}", fly(true, false, 14.0));
}
