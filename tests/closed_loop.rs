//! The controller closed around the plant in plain Rust (no FFI): settling, heading, hover
//! margins, and going around a cylinder and a wall; the ablation numbers are printed.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{Quaternion, Vector3};
use quadfmu::control::follow::{
    Discrete, DiscreteParams, Heuristics, Inputs, Options, Params, SectionInputs, evaluate, next_discrete_state,
};
use quadfmu::physics::airframe::Airframe;
use quadfmu::physics::layout::{Layout, RotorLayout};
use quadfmu::physics::quadrotor::{QuadrotorInputs, QuadrotorParams, QuadrotorState, quadrotor_response};
use quadfmu::scene::generate::open_field;
use quadfmu::scene::{Obstacle, World};
use quadfmu::sensing::{SensorConfig, SensorFrame, read_sensors};

fn plant(rotors: RotorLayout) -> QuadrotorParams<f64> {
    let a = Airframe::IRIS;
    QuadrotorParams {
        rotors,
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
    rates: Vec<Vector3<f64>>,
    yaw: Vec<f64>,
    roll_pitch_peak: f64,
    max_rotor: f64,
    min_clearance: f64,
    switches: usize,
    setpoint: Vector3<f64>,
    blocked: bool,
    min_barrier: f64,
}

/// The plant's rotor layout and the one the controller's mixer assumes.
#[derive(Clone, Copy, Debug)]
struct Vehicle {
    plant: RotorLayout,
    mixer: RotorLayout,
}

/// Seed 000's "+" vehicle, flown by a "+" mixer.
const PLUS: Vehicle = Vehicle {
    plant: RotorLayout::PLUS,
    mixer: RotorLayout::PLUS,
};

/// Person standing at `person` facing `person_yaw`; drone starting at `start`.
fn fly(
    vehicle: Vehicle,
    obstacles: Vec<Obstacle>,
    person: Vector3<f64>,
    person_yaw: f64,
    start: Vector3<f64>,
    seconds: f64,
    options: Options,
) -> Trace {
    let mut scene = open_field();
    scene.obstacles = obstacles;
    let world = World::new(scene);
    let mut p = Params::defaults();
    p.rotors = vehicle.mixer;
    if !options.safety_filter {
        p.scan.yaw_scan = 0.0; // seed 000's method has no yaw scan
    }
    let plant = plant(vehicle.plant);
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
    let (mut integral, mut smoothed, mut discrete) = (0.0, [0.0; 2], Discrete::new(0.0));
    let mut trace = Trace {
        position: vec![],
        rates: vec![],
        yaw: vec![],
        roll_pitch_peak: 0.0,
        max_rotor: 0.0,
        min_clearance: f64::INFINITY,
        switches: 0,
        setpoint: Vector3::zeros(),
        blocked: false,
        min_barrier: f64::INFINITY,
    };
    let steps = (seconds / p.field.sample_period).round() as usize;
    for k in 0..steps {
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
            sections: SectionInputs::FREE,
            climb: 0.0,
        };
        let now = k as f64 * p.field.sample_period;
        let inputs = Inputs { time: now, ..inputs };
        let mut next = discrete.clone();
        next_discrete_state(
            &p,
            &options,
            &DiscreteParams::defaults(),
            &inputs,
            integral,
            smoothed,
            &mut next,
            now,
        );
        trace.switches += usize::from(next.mode.active != discrete.mode.active);
        trace.blocked |= next.blocked.blocked;
        discrete = next;
        let out = evaluate(&p, &options, &inputs, integral, smoothed, &discrete, 0.1);
        trace.min_barrier = trace.min_barrier.min(out.barrier);
        if std::env::var("TRACE_FLY").is_ok() && k % 250 == 0 {
            println!(
                "t {now:.2} x {:.3} nominal {:.2?} filtered {:.2?} barrier {:.3} blocked {} memory {} stall {:.2}",
                x.position.x,
                out.acceleration_nominal,
                out.acceleration,
                out.barrier,
                discrete.blocked.blocked,
                discrete.memory_count,
                discrete.blocked.stall_time
            );
        }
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
        trace.rates.push(x.body_rates);
        trace.yaw.push(e.z);
        trace.setpoint = out.setpoint;
    }
    trace
}

#[test]
fn settles_from_a_1_m_offset_within_3_percent_and_tracks_the_heading() {
    let person = Vector3::new(0.0, 0.0, 0.0);
    let trace = fly(
        PLUS,
        vec![],
        person,
        0.5,
        Vector3::new(-1.2 * 0.5f64.cos(), -1.2 * 0.5f64.sin() + 1.0, 1.5),
        10.0,
        Options::SEED,
    );
    let settle = settling_time(&trace);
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

/// The time after which the drone stays within 3 cm of its final setpoint.
fn settling_time(trace: &Trace) -> f64 {
    let sp = trace.setpoint;
    trace
        .position
        .iter()
        .rposition(|p| (p - sp).norm() > 0.03 || (p - sp).norm().is_nan())
        .map(|k| (k + 1) as f64 * 0.002)
        .unwrap_or(0.0)
}

/// Settling of [`settles_from_a_1_m_offset_within_3_percent_and_tracks_the_heading`]'s
/// maneuver, its final yaw error, its attitude peak and its body rates.
fn settle_maneuver(vehicle: Vehicle) -> (f64, f64, f64, Vec<Vector3<f64>>) {
    let trace = fly(
        vehicle,
        vec![],
        Vector3::zeros(),
        0.5,
        Vector3::new(-1.2 * 0.5f64.cos(), -1.2 * 0.5f64.sin() + 1.0, 1.5),
        10.0,
        Options::SEED,
    );
    let settle = settling_time(&trace);
    let yaw_error = (trace.yaw.last().copied().unwrap_or(f64::NAN) - 0.5).abs();
    (settle, yaw_error, trace.roll_pitch_peak, trace.rates)
}

/// The largest difference between two body-rate histories, relative to the first one's
/// largest rate.
fn largest_gap(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    let peak = b.iter().map(|w| w.norm()).fold(0.0, f64::max);
    a.iter().zip(b).map(|(p, q)| (p - q).norm()).fold(0.0, f64::max) / peak
}

#[test]
fn every_layout_flies_the_maneuver_and_a_mismatch_shows() {
    let plus = settle_maneuver(PLUS);
    for rotors in RotorLayout::ALL.into_iter().filter(|&r| r != RotorLayout::PLUS) {
        let (settle, yaw_error, peak, path) = settle_maneuver(Vehicle {
            plant: rotors,
            mixer: rotors,
        });
        let gap = largest_gap(&path, &plus.3);
        println!(
            "{rotors:?}: settling {settle:.3} s, yaw error {yaw_error:.2e} rad, peak {:.2} deg, rate gap to '+' {:.1} %",
            peak.to_degrees(),
            100.0 * gap
        );
        // the mixer inverts the plant's geometry, so a matched layout gets the same wrench;
        // the flights differ only while the lagged rotor speeds differ (thrust ~ w^2 of
        // another speed split): measured 2.5-3.4 % of the peak rate
        assert!(settle < 6.0 && yaw_error < 0.01, "{rotors:?}");
        assert!(
            gap < 0.1,
            "{rotors:?}: rates {gap} of the peak away from the '+' flight"
        );
    }
    for (plant, mixer) in [
        (
            RotorLayout {
                layout: Layout::X,
                rotor_1_clockwise: true,
            },
            RotorLayout::PLUS,
        ),
        (
            RotorLayout {
                layout: Layout::Plus,
                rotor_1_clockwise: false,
            },
            RotorLayout::PLUS,
        ),
    ] {
        let (settle, yaw_error, peak, path) = settle_maneuver(Vehicle { plant, mixer });
        let gap = largest_gap(&path, &plus.3);
        println!(
            "plant {plant:?}, mixer {mixer:?}: settling {settle:.3} s, yaw error {yaw_error:.2e} rad, peak {:.2} deg, rate gap to '+' {:.1} %",
            peak.to_degrees(),
            100.0 * gap
        );
        // a cascade is robust enough to fly a 45 deg torque rotation (the "x" plant under a
        // "+" mixer settles), so the mismatch shows as cross-coupled rates (measured 77 % of
        // the peak rate) rather than a crash; reversed spins diverge in yaw
        assert!(
            gap >= 0.3 || gap.is_nan(),
            "a mismatched layout went unnoticed: plant {plant:?}, mixer {mixer:?}"
        );
    }
}

fn around(obstacle: Obstacle, options: Options) -> Trace {
    fly(
        PLUS,
        vec![obstacle],
        Vector3::new(0.0, 0.0, 0.0),
        0.0,
        Vector3::new(-7.0, 0.05, 1.5),
        20.0,
        options,
    )
}

fn seed(heuristics: Heuristics) -> Options {
    Options {
        heuristics,
        ..Options::SEED
    }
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
        let trace = around(obstacle, seed(Heuristics::ALL));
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
            let t = around(obstacle, seed(h));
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

#[test]
fn the_safety_filter_keeps_off_an_obstacle_between_drone_and_setpoint() {
    for (name, obstacle) in obstacles_between_drone_and_setpoint() {
        let trace = around(obstacle, Options::SAFE);
        let end = trace.position.last().unwrap();
        println!(
            "safe {name}: min clearance {:.3} m, min barrier {:.4} m, blocked {}, end {end:.2?}",
            trace.min_clearance, trace.min_barrier, trace.blocked
        );
        assert!(trace.min_clearance > 0.03, "{name}: clearance {}", trace.min_clearance);
        // the filter keeps every remembered point beyond epsilon (to its sampling margin)
        assert!(trace.min_barrier > -1e-3, "{name}: barrier {}", trace.min_barrier);
        // straight at the obstacle's centre the projection has no sideways component (the CBF
        // deadlock; the person's trail goes round obstacles, this setpoint does not): the drone
        // holds and says so
        let reached = (end - trace.setpoint).norm() < 0.2;
        assert!(
            reached || trace.blocked,
            "{name}: stopped at {end:?} without reporting it"
        );
    }
}

#[test]
fn the_safety_filter_holds_the_drone_off_a_wall_it_cannot_pass_and_reports_blocked() {
    // a 30 m wall between the drone and the person's setpoint: no way round
    let wall = Obstacle::Box {
        center: [-4.0, 0.0, 1.5],
        half_extents: [0.2, 15.0, 1.5],
        yaw: 0.0,
    };
    let trace = around(wall, Options::SAFE);
    let front = trace.position.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    let last_second = &trace.position[trace.position.len() - 500..];
    let drift = last_second
        .iter()
        .map(|p| (p - last_second[0]).norm())
        .fold(0.0, f64::max);
    println!(
        "safe long wall: min clearance {:.3} m, min barrier {:.4} m, blocked {}, farthest x {front:.3}, drift {drift:.3} m in the last second",
        trace.min_clearance, trace.min_barrier, trace.blocked
    );
    assert!(trace.min_clearance > 0.03 && trace.min_barrier > -1e-3);
    assert!(trace.blocked, "the stall at the wall is reported");
    assert!(front < -4.2 - 0.35 - 0.05 + 0.01, "kept off the wall: {front}");
    assert!(drift < 0.1, "held: {drift}");
}
