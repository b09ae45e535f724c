//! The controller closed around the plant in plain Rust (no FFI): settling, heading, hover
//! margins, and going around a cylinder and a wall; the ablation numbers are printed.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{Quaternion, Vector3};
use quadfmu::control::follow::{Heuristics, Inputs, Mode, Params, discrete_update, evaluate};
use quadfmu::physics::airframe::Airframe;
use quadfmu::physics::quadrotor::{QuadrotorInputs, QuadrotorParams, QuadrotorState, quadrotor_response};
use quadfmu::scene::generate::open_field;
use quadfmu::scene::{Obstacle, World};
use quadfmu::sensing::{SensorConfig, SensorFrame, read_sensors};

fn plant() -> QuadrotorParams<f64> {
    let a = Airframe::IRIS;
    QuadrotorParams {
        mass: a.mass,
        inertia: Vector3::new(a.inertia[0], a.inertia[1], a.inertia[2]),
        arm_length: a.arm_length,
        k_f: a.k_f,
        k_m: a.k_m,
        tau_motor: a.tau_motor,
        w_min: a.w_min,
        w_max: a.w_max,
        drag: Vector3::new(a.drag[0], a.drag[1], a.drag[2]),
        gravity: 9.80665,
        ground_effect: false,
        ceiling_effect: false,
        rotor_radius: a.rotor_radius,
        rotor_spacing: a.rotor_spacing,
        ceiling_height: 10.0,
        ceiling_k1: 6.924,
        ceiling_k2: 3.782,
        k_norm: 1.0,
    }
}

fn add(x: &QuadrotorState<f64>, d: &QuadrotorState<f64>, h: f64) -> QuadrotorState<f64> {
    QuadrotorState {
        position: x.position + d.position * h,
        velocity: x.velocity + d.velocity * h,
        attitude: x.attitude + d.attitude * h,
        body_rates: x.body_rates + d.body_rates * h,
        rotor_speeds: [0, 1, 2, 3].map(|i| x.rotor_speeds[i] + d.rotor_speeds[i] * h),
    }
}

fn rk4(p: &QuadrotorParams<f64>, x: &QuadrotorState<f64>, u: &QuadrotorInputs<f64>, h: f64) -> QuadrotorState<f64> {
    let f = |s: &QuadrotorState<f64>| quadrotor_response(p, s, u).derivative;
    let k1 = f(x);
    let k2 = f(&add(x, &k1, h / 2.0));
    let k3 = f(&add(x, &k2, h / 2.0));
    let k4 = f(&add(x, &k3, h));
    let mut out = add(x, &k1, h / 6.0);
    out = add(&out, &k2, h / 3.0);
    out = add(&out, &k3, h / 3.0);
    add(&out, &k4, h / 6.0)
}

struct Trace {
    position: Vec<Vector3<f64>>,
    yaw: Vec<f64>,
    roll_pitch_peak: f64,
    max_rotor: f64,
    min_clearance: f64,
    switches: usize,
    setpoint: Vector3<f64>,
}

/// Person standing at `person` facing `person_yaw`; drone starting at `start`.
fn fly(
    obstacles: Vec<Obstacle>,
    person: Vector3<f64>,
    person_yaw: f64,
    start: Vector3<f64>,
    seconds: f64,
    heuristics: Heuristics,
) -> Trace {
    let mut scene = open_field();
    scene.obstacles = obstacles;
    let world = World::new(scene);
    let p = Params::iris();
    let plant = plant();
    let hover = Airframe::IRIS.hover_speed(9.80665);
    let sensors = SensorConfig {
        max_range: 5.0,
        body_radius: 0.35,
        frame: SensorFrame::Body,
        noise_std: 0.0,
        dropout: 0.0,
        seed: 0,
    };
    let mut x = QuadrotorState {
        position: start,
        velocity: Vector3::zeros(),
        attitude: Quaternion::identity(),
        body_rates: Vector3::zeros(),
        rotor_speeds: [hover; 4],
    };
    let (mut integral, mut smoothed, mut mode) = (
        0.0,
        [0.0; 2],
        Mode {
            active: false,
            rho: 1.0,
        },
    );
    let mut trace = Trace {
        position: vec![],
        yaw: vec![],
        roll_pitch_peak: 0.0,
        max_rotor: 0.0,
        min_clearance: f64::INFINITY,
        switches: 0,
        setpoint: Vector3::zeros(),
    };
    let steps = (seconds / p.field.sample_period).round() as usize;
    for _ in 0..steps {
        let readings = read_sensors(&world, &x.position, &x.attitude, &sensors, 0);
        let d_min = readings
            .iter()
            .filter(|r| r.hit)
            .map(|r| r.range)
            .fold(sensors.max_range, f64::min);
        let inputs = Inputs {
            time: 0.0,
            position: x.position,
            velocity: x.velocity,
            attitude: x.attitude,
            rates: x.body_rates,
            person,
            person_velocity: [0.0, 0.0],
            person_yaw,
            person_yaw_rate: 0.0,
            hits: readings.map(|r| [r.point.x, r.point.y, r.point.z]),
            hit: readings.map(|r| r.hit),
            d_min,
        };
        let next = discrete_update(&p, &heuristics, &inputs, &mode);
        trace.switches += usize::from(next.active != mode.active);
        mode = next;
        let out = evaluate(&p, &heuristics, &inputs, integral, smoothed, &mode);
        integral += p.field.sample_period * out.integral_rate;
        smoothed = [
            smoothed[0] + p.field.sample_period * out.force_rate[0],
            smoothed[1] + p.field.sample_period * out.force_rate[1],
        ];
        let u = QuadrotorInputs {
            rotor_speed_cmd: out.rotor_speeds,
            force_ext: Vector3::zeros(),
            torque_ext: Vector3::zeros(),
            wind: Vector3::zeros(),
        };
        for _ in 0..2 {
            x = rk4(&plant, &x, &u, p.field.sample_period / 2.0);
        }
        let e = quadfmu::math::attitude::euler_zyx(&x.attitude);
        trace.roll_pitch_peak = trace.roll_pitch_peak.max(e.x.abs()).max(e.y.abs());
        trace.max_rotor = trace
            .max_rotor
            .max(out.rotor_speeds.iter().fold(0.0, |m: f64, &w| m.max(w)));
        trace.min_clearance = trace.min_clearance.min(world.clearance(&x.position) - 0.35);
        trace.position.push(x.position);
        trace.yaw.push(e.z);
        trace.setpoint = out.setpoint;
    }
    trace
}

#[test]
fn settles_from_a_1_m_offset_within_3_percent_and_tracks_the_heading() {
    let person = Vector3::new(0.0, 0.0, 0.0);
    let trace = fly(
        vec![],
        person,
        0.5,
        Vector3::new(-1.2 * 0.5f64.cos(), -1.2 * 0.5f64.sin() + 1.0, 1.5),
        10.0,
        Heuristics::ALL,
    );
    let sp = trace.setpoint;
    let settle = trace
        .position
        .iter()
        .rposition(|p| (p - sp).norm() > 0.03)
        .map(|k| (k + 1) as f64 * 0.002)
        .unwrap_or(0.0);
    println!(
        "settling time to 3 % of 1 m: {settle:.3} s, roll/pitch peak {:.2} deg, max rotor {:.1} rad/s",
        trace.roll_pitch_peak.to_degrees(),
        trace.max_rotor
    );
    assert!(settle < 6.0, "settling {settle}");
    assert!((trace.yaw.last().unwrap() - 0.5).abs() < 0.01);
    assert!(
        trace.max_rotor < Airframe::IRIS.w_max * 0.9,
        "no rotor near saturation in hover: {}",
        trace.max_rotor
    );
}

fn around(obstacle: Obstacle, heuristics: Heuristics) -> Trace {
    fly(
        vec![obstacle],
        Vector3::new(0.0, 0.0, 0.0),
        0.0,
        Vector3::new(-7.0, 0.05, 1.5),
        20.0,
        heuristics,
    )
}

/// A cylinder and a 3 m wall, each placed between the drone's start and its setpoint.
fn obstacles_between_drone_and_setpoint() -> [(&'static str, Obstacle); 2] {
    [
        (
            "cylinder",
            Obstacle::Cylinder {
                center: [-4.0, 0.0],
                radius: 0.5,
                height: 3.0,
            },
        ),
        (
            "wall",
            Obstacle::Box {
                center: [-4.0, 0.0, 1.5],
                half_extents: [0.2, 1.5, 1.5],
                yaw: 0.0,
            },
        ),
    ]
}

#[test]
fn goes_around_a_cylinder_and_a_wall_with_positive_clearance() {
    for (name, obstacle) in obstacles_between_drone_and_setpoint() {
        let trace = around(obstacle, Heuristics::ALL);
        let end = trace.position.last().unwrap();
        println!(
            "{name}: min clearance {:.3} m, roll/pitch peak {:.2} deg, switches {}, end {:.2?}",
            trace.min_clearance,
            trace.roll_pitch_peak.to_degrees(),
            trace.switches,
            end
        );
        assert!(trace.min_clearance > 0.0, "{name}: collision");
        assert!((end - trace.setpoint).norm() < 0.2, "{name}: stalled at {end:?}");
        assert!(trace.switches >= 1, "{name}: avoidance never engaged");
    }
}

#[test]
fn ablation_heuristics_on_and_off() {
    for (label, h) in [("all heuristics", Heuristics::ALL), ("no heuristics", Heuristics::NONE)] {
        for (name, obstacle) in obstacles_between_drone_and_setpoint() {
            let t = around(obstacle, h);
            println!(
                "ablation {label:>14} {name:>8}: roll/pitch peak {:6.2} deg, avoidance switches {:3}, min clearance {:.3} m, final error {:.3} m",
                t.roll_pitch_peak.to_degrees(),
                t.switches,
                t.min_clearance,
                (t.position.last().unwrap() - t.setpoint).norm()
            );
        }
    }
}
