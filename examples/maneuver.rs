//! The hover-and-waypoints maneuver of the rotorpy comparison (`python -m quadfmu.cli.peers`,
//! BENCHMARKS.md), flown by our FMUs through their FMI 3 C functions, with no Python in the
//! loop: the Quadrotor (RK4), the FollowController tracking the reference as its "person"
//! (follow distance 0, yaw 0) and, with a scene, the ProximitySensors feeding its avoidance.
//! Every FMU steps 1 ms, as rotorpy's plant and SE3 controller do; the exchange follows
//! `wiring/person_following.json` (Gauss-Seidel), batched into one get and one set per pair.
//!
//!     cargo run --release --example maneuver -- SECONDS HOVER SPEED ALTITUDE "x,y;x,y;..." G [SCENE]
//!
//! prints one JSON line: the steps, the loop's wall time (instantiation excluded, as on the
//! rotorpy side), the tracking error against the reference and the final position.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code, dead_code)]

#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;

use common::{Fmu3, Value, vr_of};
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;
use quadfmu::fmus::by_identifier;
use quadfmu::fmus::wiring::{WIRING_JSON, resolve};

/// Hover at the first waypoint for `hover` s, then the waypoints in order at `speed` m/s,
/// then hold the last one: (position, velocity) at `t`. `python/quadfmu/bench/peers.py` flies the
/// same reference in rotorpy.
fn reference(waypoints: &[[f64; 2]], hover: f64, speed: f64, t: f64) -> ([f64; 2], [f64; 2]) {
    let mut start = hover;
    for pair in waypoints.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        let duration = length / speed;
        if t < start + duration && length > 0.0 {
            let s = ((t - start) / duration).max(0.0);
            let direction = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
            let velocity = if t < start {
                [0.0; 2]
            } else {
                direction.map(|d| d * speed)
            };
            return ([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])], velocity);
        }
        start += duration;
    }
    (waypoints[waypoints.len() - 1], [0.0; 2])
}

/// The batched links from one FMU to another.
struct Pair {
    source: usize,
    target: usize,
    reals: (Vec<u32>, Vec<u32>),
    booleans: (Vec<u32>, Vec<u32>),
    real_buffer: Vec<f64>,
    boolean_buffer: Vec<u8>,
}

fn check(status: Status, what: &str) {
    assert!(matches!(status, Status::OK), "{what}: {status:?}");
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    assert!(
        args.len() == 7 || args.len() == 8,
        "usage: maneuver SECONDS HOVER SPEED ALTITUDE \"x,y;x,y;...\" G [SCENE]"
    );
    let seconds: f64 = args[1].parse().unwrap();
    let hover: f64 = args[2].parse().unwrap();
    let speed: f64 = args[3].parse().unwrap();
    let altitude: f64 = args[4].parse().unwrap();
    let waypoints: Vec<[f64; 2]> = args[5]
        .split(';')
        .map(|p| {
            let xy: Vec<f64> = p.split(',').map(|v| v.parse().unwrap()).collect();
            [xy[0], xy[1]]
        })
        .collect();
    let gravity: f64 = args[6].parse().unwrap();
    let scene = args.get(7);
    let h = 1e-3;

    let mut names: Vec<&'static str> = vec!["FollowController", "Quadrotor"];
    if scene.is_some() {
        names.insert(0, "ProximitySensors");
    }
    let fmus: Vec<Fmu3> = names.iter().map(|&name| Fmu3::of(name, true)).collect();
    let unit = |name: &str| names.iter().position(|&n| n == name);
    let (controller, plant) = (unit("FollowController").unwrap(), unit("Quadrotor").unwrap());
    for (name, value) in [
        ("follow_dist", 0.0),
        ("altitude", altitude),
        ("sample_period", h),
        // the smoothing's time constant (period / a) stays 0.1 s at the 1 ms period
        ("smoothing_factor", 0.01),
    ] {
        check(fmus[controller].set(name, value), name);
    }
    let [x0, y0] = waypoints[0];
    for (name, value) in [("x", x0), ("y", y0), ("z", altitude), ("g", gravity)] {
        check(fmus[plant].set(name, value), name);
    }
    if let (Some(scene), Some(sensors)) = (scene, unit("ProximitySensors")) {
        let scene: &'static str = Box::leak(scene.clone().into_boxed_str());
        check(fmus[sensors].set_value("scene", &Value::Text(scene)), "scene");
    }
    for fmu in &fmus {
        // an importer's default: no per-call debug log
        check(
            unsafe { fmi3SetDebugLogging(fmu.handle, false, 0, std::ptr::null()) },
            "logging off",
        );
        fmu.initialize();
    }

    // the wiring's links among the units present; the person's are the reference
    let wiring = resolve(WIRING_JSON, by_identifier).unwrap();
    let mut pairs: Vec<Pair> = Vec::new();
    for link in &wiring.links {
        let (Some(source), Some(target)) = (
            unit(wiring.units[link.source].identifier),
            unit(wiring.units[link.target].identifier),
        ) else {
            continue;
        };
        let k = match pairs.iter().position(|p| p.source == source && p.target == target) {
            Some(k) => k,
            None => {
                pairs.push(Pair {
                    source,
                    target,
                    reals: (vec![], vec![]),
                    booleans: (vec![], vec![]),
                    real_buffer: vec![],
                    boolean_buffer: vec![],
                });
                pairs.len() - 1
            }
        };
        let lists = if link.boolean {
            &mut pairs[k].booleans
        } else {
            &mut pairs[k].reals
        };
        lists.0.push(link.output as u32);
        lists.1.push(link.input as u32);
    }
    // exchange order: by target, in unit order (the wiring's order without the person)
    pairs.sort_by_key(|p| p.target);
    for p in &mut pairs {
        p.real_buffer = vec![0.0; p.reals.0.len()];
        p.boolean_buffer = vec![0; p.booleans.0.len()];
    }
    let person: Vec<u32> = ["person_x", "person_y", "person_vx", "person_vy"]
        .iter()
        .map(|n| vr_of("FollowController", n))
        .collect();
    let position: Vec<u32> = ["x", "y", "z"].iter().map(|n| vr_of("Quadrotor", n)).collect();

    let steps = (seconds / h).round() as usize;
    let (mut max_error, mut square_sum) = (0.0_f64, 0.0);
    let mut pose = [0.0; 3];
    let started = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let (p, v) = reference(&waypoints, hover, speed, t);
        let person_values = [p[0], p[1], v[0], v[1]];
        unsafe {
            // the pose at t, read before the exchange sets the plant's inputs (so it is
            // not recomputed)
            check(
                fmi3GetFloat64(fmus[plant].handle, position.as_ptr(), 3, pose.as_mut_ptr(), 3),
                "pose",
            );
            check(
                fmi3SetFloat64(fmus[controller].handle, person.as_ptr(), 4, person_values.as_ptr(), 4),
                "person",
            );
            for pair in &mut pairs {
                let (from, to) = (fmus[pair.source].handle, fmus[pair.target].handle);
                let n = pair.reals.0.len();
                if n > 0 {
                    let buffer = pair.real_buffer.as_mut_ptr();
                    check(fmi3GetFloat64(from, pair.reals.0.as_ptr(), n, buffer, n), "get");
                    check(fmi3SetFloat64(to, pair.reals.1.as_ptr(), n, buffer, n), "set");
                }
                let n = pair.booleans.0.len();
                if n > 0 {
                    let buffer = pair.boolean_buffer.as_mut_ptr();
                    check(fmi3GetBoolean(from, pair.booleans.0.as_ptr(), n, buffer, n), "get");
                    check(fmi3SetBoolean(to, pair.booleans.1.as_ptr(), n, buffer, n), "set");
                }
            }
        }
        let error = ((pose[0] - p[0]).powi(2) + (pose[1] - p[1]).powi(2) + (pose[2] - altitude).powi(2)).sqrt();
        max_error = max_error.max(error);
        square_sum += error * error;
        for fmu in &fmus {
            check(fmu.step(t, h), "doStep");
        }
    }
    let wall = started.elapsed().as_secs_f64();
    unsafe {
        check(
            fmi3GetFloat64(fmus[plant].handle, position.as_ptr(), 3, pose.as_mut_ptr(), 3),
            "pose",
        );
    }
    println!(
        "{{\"steps\": {steps}, \"wall_s\": {wall:.6}, \"steps_per_s\": {:.1}, \"max_error\": {max_error:.6}, \"rms_error\": {:.6}, \"final\": [{:.6}, {:.6}, {:.6}]}}",
        steps as f64 / wall,
        (square_sum / steps as f64).sqrt(),
        pose[0],
        pose[1],
        pose[2]
    );
}
