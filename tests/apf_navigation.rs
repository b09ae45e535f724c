//! Seed 001's APF navigation closed through the FMI 3 C functions in-process: ApfNavigator's
//! reference into GeometricTracker, its rotor commands into the Quadrotor, the plant's state
//! back into both (Co-Simulation, 2 ms exchange). On seed 001's scenes: the single-obstacle
//! local minimum stops plain APF (stalled, the goal not reached) and each escape (virtual,
//! tangential) reaches the goal; the city's ten waypoints are flown to the last. On every run
//! the vehicle's clearance to the scene's obstacles, exact from the plant's position (the
//! scene's parry World), stays above the vehicle radius with the safety filter on.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, REFERENCE, VEHICLE_STATE, Value};
use nalgebra::Vector3;
use quadfmu::fmi::types::Status;
use quadfmu::scene::{Scene, World};

const H: f64 = 0.002;
/// The navigator's default vehicle_radius [m] (the design note's drone radius).
const VEHICLE_RADIUS: f64 = 0.35;

/// What a flight saw.
#[derive(Debug)]
struct Flight {
    /// The first time `arrived` was set [s].
    arrived_at: Option<f64>,
    /// `stalled` at the end, and the first detection of a local minimum [s].
    stalled: bool,
    first_stall: Option<f64>,
    /// The smallest exact clearance of the plant's center to an obstacle, less the radius [m].
    min_clearance: f64,
    /// The plant's distance to the last waypoint at the end [m].
    final_distance: f64,
}

fn world(scene: &str) -> World {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenes/{scene}.json"));
    World::new(Scene::from_file(&path).unwrap())
}

/// Flies `scene` for `seconds` from its drone start with the navigator's `parameters` and the
/// plant's `push` (its external-wrench inputs by name).
fn fly(scene: &'static str, parameters: &[(&str, Value)], push: &[(&str, f64)], seconds: f64) -> Flight {
    let world = world(scene);
    let goal = Vector3::from(*world.scene.route.last().unwrap());
    let (plant, law, navigator) = (
        Fmu3::of("Quadrotor", true),
        Fmu3::of("GeometricTracker", true),
        Fmu3::of("ApfNavigator", true),
    );
    assert_eq!(navigator.set_value("scene", &Value::Text(scene)), Status::OK);
    for (name, value) in parameters {
        assert_eq!(navigator.set_value(name, value), Status::OK, "{name}");
    }
    for (name, value) in ["x", "y", "z"].iter().zip(world.scene.drone.start) {
        assert_eq!(plant.set(name, value), Status::OK);
        assert_eq!(navigator.set(name, value), Status::OK);
        assert_eq!(law.set(name, value), Status::OK);
    }
    assert_eq!(law.set("ref_z", world.scene.drone.start[2]), Status::OK);
    for (name, value) in push {
        assert_eq!(plant.set(name, *value), Status::OK, "{name}");
    }
    plant.initialize();
    navigator.initialize();
    law.initialize();
    let mut flight = Flight {
        arrived_at: None,
        stalled: false,
        first_stall: None,
        min_clearance: f64::INFINITY,
        final_distance: f64::NAN,
    };
    let steps = (seconds / H).round() as usize;
    for k in 0..steps {
        let t = k as f64 * H;
        for name in VEHICLE_STATE {
            let value = plant.get(name);
            assert_eq!(law.set(name, value), Status::OK);
            if k > 0 && ["x", "y", "z", "vx", "vy", "vz"].contains(&name) {
                assert_eq!(navigator.set(name, value), Status::OK);
            }
        }
        for name in REFERENCE {
            assert_eq!(law.set(name, navigator.get(name)), Status::OK);
        }
        for i in 1..=4 {
            let name = format!("rotor_speed_cmd_{i}");
            assert_eq!(plant.set(&name, law.get(&name)), Status::OK);
        }
        for fmu in [&navigator, &law, &plant] {
            assert_eq!(fmu.step(t, H), Status::OK, "{} at {t}: {:?}", fmu.model, fmu.errors());
        }
        let position = Vector3::new(plant.get("x"), plant.get("y"), plant.get("z"));
        flight.min_clearance = flight.min_clearance.min(world.clearance(&position) - VEHICLE_RADIUS);
        if flight.arrived_at.is_none() && navigator.get_flag("arrived") {
            flight.arrived_at = Some(t + H);
        }
        flight.final_distance = (position - goal).norm();
    }
    flight.stalled = navigator.get_flag("stalled");
    let first = navigator.get("first_stall");
    flight.first_stall = (first >= 0.0).then_some(first);
    flight
}

#[test]
fn plain_apf_stalls_in_the_local_minimum_and_both_escapes_leave_it() {
    let scene = "seed001-local-minimum";
    let plain = fly(scene, &[("escape", Value::Text("none"))], &[], 40.0);
    println!("{scene}, escape none: {plain:?}");
    // plain APF: stopped in front of the wall, 20 m to the goal at the start and the wall
    // 9.5 m out, so it is still ~11 m away, flagged; within the 16 s its 1.25 m/s takes to the
    // wall plus the 1 s stall_time plus the approach's slowing (measured: 10.56 s)
    assert!(plain.stalled && plain.arrived_at.is_none(), "{plain:?}");
    assert!(plain.final_distance > 10.0, "{plain:?}");
    assert!(plain.first_stall.is_some_and(|t| t < 25.0), "{plain:?}");
    assert!(plain.min_clearance > 0.0, "{plain:?}");
    for escape in ["virtual", "tangential"] {
        let flight = fly(scene, &[("escape", Value::Text(escape))], &[], 60.0);
        println!("{scene}, escape {escape}: {flight:?}");
        // the local minimum was met (detected), left, and the goal reached: arrived means the
        // reference and the vehicle both within arrival_radius = 0.3 m of it
        assert!(flight.first_stall.is_some(), "{escape}: {flight:?}");
        assert!(
            flight.arrived_at.is_some() && flight.final_distance < 0.3,
            "{escape}: {flight:?}"
        );
        // no collision: the plant's center stays farther than its radius from the wall
        assert!(flight.min_clearance > 0.0, "{escape}: {flight:?}");
    }
}

#[test]
fn a_steady_tracking_offset_widens_the_filters_margin_and_the_vehicle_stays_clear() {
    // controller-bench's constant wrench (2 N along world x, 0.1 N m of yaw) with no estimator:
    // the geometric law holds an offset F / (m K_x) = 0.59 m, more than the 0.25 m safety margin.
    // The filter widens its margin by the vehicle's lag behind the reference (filter_lag), so the
    // vehicle keeps clear (measured 0.22 m beyond its radius; without the widening -0.30 m, a
    // contact). Plain APF stalls as without the push; the virtual force still leads the
    // reference to the goal, the vehicle ending at its offset from it; the tangential escape
    // stays stalled here (measured, not asserted either way)
    let push = [("force_ext_x", 2.0), ("torque_ext_z", 0.1)];
    for escape in ["none", "tangential", "virtual"] {
        let flight = fly("seed001-local-minimum", &[("escape", Value::Text(escape))], &push, 60.0);
        println!("local minimum, 2 N, escape {escape}: {flight:?}");
        assert!(flight.min_clearance > 0.1, "{escape}: {flight:?}");
        if escape == "virtual" {
            assert!(flight.final_distance < 1.0, "{flight:?}");
        }
    }
}

#[test]
fn the_city_is_flown_to_its_last_waypoint() {
    // seed 001's city: K_att = 1.25, K_rep = 0.5, rho0 = 2 m (the defaults), plain APF
    let flight = fly("seed001-city", &[("escape", Value::Text("none"))], &[], 150.0);
    println!("seed001-city: {flight:?}");
    assert!(flight.arrived_at.is_some() && flight.final_distance < 0.3, "{flight:?}");
    assert!(flight.min_clearance > 0.0, "{flight:?}");
}

#[test]
fn bad_parameters_are_refused_with_a_message() {
    for (name, value, words) in [
        ("escape", "sideways", "escape"),
        ("waypoints", ";", "waypoints"),
        ("waypoints", "1,2,x", "waypoints[0]"),
    ] {
        let navigator = Fmu3::of("ApfNavigator", true);
        assert_eq!(navigator.set_value(name, &Value::Text(value)), Status::OK);
        assert_eq!(navigator.try_initialize(), Status::Error, "{name} = {value}");
        assert!(
            navigator.errors().iter().any(|e| e.contains(words)),
            "{:?}",
            navigator.errors()
        );
    }
}
