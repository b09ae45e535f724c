//! The composite engine run from wiring files alone (no FMU around it): the two-drone loop of
//! `wiring/two_drones.json`, built by the same engine and host values as PersonFollowing.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;

use quadfmu::fmus::by_identifier;
use quadfmu::fmus::person_following::build_loop;
use quadfmu::model::composite::{Loop, Tap};
use quadfmu::model::stepper::{Rk4, cs_step};
use quadfmu::model::{Context, Store};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn context() -> Context {
    Context {
        resources: Some(root()),
        co_simulation: true,
    }
}

fn wiring(name: &str) -> String {
    std::fs::read_to_string(root().join("wiring").join(name)).unwrap()
}

/// PersonFollowing's default parameters on `scene`: the host values of every loop here.
fn host(scene: &str) -> Store {
    let info = by_identifier("PersonFollowing").unwrap();
    let mut store = info.defaults();
    let index = info.variables.iter().position(|v| v.name == "scene").unwrap();
    store.set_string(index, scene.to_owned());
    store
}

fn position(l: &Loop, unit: &str) -> [f64; 3] {
    Tap::resolve_all(l.wiring(), unit, ["x", "y", "z"])
        .unwrap()
        .map(|t| t.real(l))
}

fn value(l: &Loop, unit: &str, name: &str) -> f64 {
    Tap::resolve(l.wiring(), unit, name).unwrap().real(l)
}

#[test]
fn two_drones_follow_one_person_and_the_first_flies_exactly_as_person_following() {
    let store = host("open");
    let ctx = context();
    let mut two = build_loop(&wiring("two_drones.json"), &store, &ctx).unwrap();
    let mut one = build_loop(&wiring("person_following.json"), &store, &ctx).unwrap();
    let info = by_identifier("PersonFollowing").unwrap();
    let mut fmu = info.new_model();
    let mut fmu_store = store.clone();
    fmu.initialize(&mut fmu_store, &ctx).unwrap();
    let mut rk4 = Rk4::new(&info.states);
    let (h, steps) = (0.01, 1200);
    let (mut closest, mut worst_follow) = (f64::MAX, 0.0_f64);
    for k in 0..steps {
        let t = k as f64 * h;
        two.advance(t, h, &mut ()).unwrap();
        one.advance(t, h, &mut ()).unwrap();
        cs_step(fmu.as_mut(), info, &mut fmu_store, &mut rk4, t, h).unwrap();
        let d1 = position(&two, "drone1");
        let single = position(&one, "Quadrotor");
        let x = ["x", "y", "z"].map(|n| {
            let i = info.variables.iter().position(|v| v.name == n).unwrap();
            fmu_store.reals[i]
        });
        // drone 1 has its own units and the shared person: it is the single loop, bit for bit
        assert_eq!(d1.map(f64::to_bits), single.map(f64::to_bits), "t = {}", t + h);
        assert_eq!(d1.map(f64::to_bits), x.map(f64::to_bits), "t = {}", t + h);
        let d2 = position(&two, "drone2");
        closest = closest.min((d1[0] - d2[0]).hypot(d1[1] - d2[1]));
        if t > 5.0 {
            for i in [1, 2] {
                let (drone, controller) = (format!("drone{i}"), format!("controller{i}"));
                let p = position(&two, &drone);
                let setpoint = [
                    value(&two, &controller, "setpoint_x"),
                    value(&two, &controller, "setpoint_y"),
                ];
                worst_follow = worst_follow.max((p[0] - setpoint[0]).hypot(p[1] - setpoint[1]));
            }
        }
    }
    let (d1, d2) = (position(&two, "drone1"), position(&two, "drone2"));
    let person = [value(&two, "person", "x"), value(&two, "person", "y")];
    println!(
        "after 12 s: drone1 {d1:?}, drone2 {d2:?}, person {person:?}; closest approach {closest:.3} m, worst setpoint error after 5 s {worst_follow:.3} m"
    );
    // both follow (each within 0.5 m of its own setpoint), drone 2 about 1 m to drone 1's side
    assert!(worst_follow < 0.5, "{worst_follow}");
    assert!(closest > 0.6, "{closest}");
    assert!(person[0] > -14.0, "the person walked: {person:?}");
    for d in [d1, d2] {
        let distance = (d[0] - person[0]).hypot(d[1] - person[1]);
        assert!((0.6..2.5).contains(&distance), "{distance}");
    }
}

#[test]
fn a_wiring_naming_a_value_the_host_lacks_is_refused_before_anything_runs() {
    let text = wiring("two_drones.json").replacen("\"person_seed\"", "\"person_sed\"", 1);
    let e = build_loop(&text, &host("open"), &context()).unwrap_err().to_string();
    assert!(
        e.contains("unit person: parameter seed: the host has no value person_sed"),
        "{e}"
    );
    let text = wiring("two_drones.json").replacen("\"seed\": \"person_seed\"", "\"seed\": \"scene\"", 1);
    let e = build_loop(&text, &host("open"), &context()).unwrap_err().to_string();
    assert!(e.contains("is an Integer, and the host's scene is a String"), "{e}");
}

#[test]
fn a_wiring_whose_mixer_assumes_another_layout_than_its_plant_is_refused() {
    let text = wiring("person_following.json");
    // the Quadrotor's binding is the second one: make that plant an "x" vehicle alone
    let at = text.rfind(r#""layout": "layout""#).unwrap();
    let mut edited = text.clone();
    edited.replace_range(at..at + r#""layout": "layout""#.len(), r#""layout": {"value": "x"}"#);
    let store = host("open");
    let error = build_loop(&edited, &store, &context()).unwrap_err().to_string();
    assert!(error.contains("FollowController mixes for layout"), "{error}");
    // the file as it is binds both to one parameter
    assert!(build_loop(&text, &store, &context()).is_ok());
}

/// Flies `wiring/apf_tracking_sensed.json` on `scene` for up to `seconds` with the navigator's
/// `escape` (`blind`: the sensors' returns not wired to it): whether the navigator arrived, and
/// the smallest exact clearance the sensors' ground truth saw (centre to surface).
fn fly_sensed(scene: &str, seconds: f64, escape: &str, blind: bool) -> (bool, f64) {
    let mut json: serde_json::Value = serde_json::from_str(&wiring("apf_tracking_sensed.json")).unwrap();
    json["units"][0]["parameters"]["escape"] = serde_json::json!({ "value": escape });
    if blind {
        // the rays' returns never reach the navigator (its hit_K inputs keep their start: false)
        let connections = json["connections"].as_array_mut().unwrap();
        connections.retain(|c| !(c["from"] == "ProximitySensors" && c["to"] == "ApfNavigator"));
    }
    let mut l = build_loop(&json.to_string(), &host(scene), &context()).unwrap();
    let arrived = Tap::resolve(l.wiring(), "ApfNavigator", "arrived").unwrap();
    let clearance = Tap::resolve(l.wiring(), "ProximitySensors", "clearance").unwrap();
    let (h, mut closest) = (0.01, f64::MAX);
    for k in 0..(seconds / h) as usize {
        l.advance(k as f64 * h, h, &mut ()).unwrap();
        closest = closest.min(clearance.real(&l));
        if arrived.flag(&l) {
            return (true, closest);
        }
    }
    (false, closest)
}

#[test]
fn the_apf_navigator_on_its_sensors_flies_seed_001s_scenes_to_the_goal_without_contact() {
    // obstacles = sensors: the navigator knows only the rays' returns, yet reaches the goal with
    // the body (0.35 m) clear of every obstacle (the filter keeps the reference 0.6 m + the vehicle's
    // lag from each returned point); the local minimum is left by the tangential escape
    for (scene, seconds, escape) in [
        ("seed001-three-obstacles", 90.0, "none"),
        ("seed001-city", 200.0, "none"),
        ("seed001-local-minimum", 90.0, "tangential"),
    ] {
        let (arrived, closest) = fly_sensed(scene, seconds, escape, false);
        println!("{scene} ({escape}): arrived {arrived}, smallest clearance {closest:.3} m (centre to surface)");
        assert!(arrived, "{scene}: the goal was not reached in {seconds} s");
        assert!(closest > 0.35, "{scene}: {closest} m from the centre to an obstacle");
    }
    // what kept it clear is the returns: with none wired, the same navigator flies its route
    // through the obstacle between the start and the goal
    let (_, blind) = fly_sensed("seed001-local-minimum", 90.0, "tangential", true);
    println!("blind: smallest clearance {blind:.3} m");
    assert!(blind < 0.0, "blind: {blind} m");
}
