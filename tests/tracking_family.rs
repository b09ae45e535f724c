//! Every member of the tracking family flies the Quadrotor plant through the FMI 3 C functions
//! (Co-Simulation, 2 ms exchange, the plant's state into the law, the law's commands into the
//! plant): a step of the reference settles, and the outputs follow the inputs between samples.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, VEHICLE_STATE, Value, models};
use quadfmu::fmi::types::Status;

const H: f64 = 0.002;

fn trackers() -> Vec<&'static str> {
    models().into_iter().filter(|m| m.ends_with("Tracker")).collect()
}

/// What a flight saw.
struct Flight {
    /// |reference - position| at the end [m].
    final_error: f64,
    /// The heading error at the end [rad].
    final_yaw_error: f64,
    /// The largest roll or pitch on the way [rad].
    peak_tilt: f64,
    /// The last time the estimated force x or torque z was off the true one by more than 5 %
    /// (0 if never) [s].
    estimate_settled: f64,
}

/// A constant external wrench on the plant: world force x [N], body torque z [N m].
const WRENCH: (f64, f64) = (2.0, 0.1);

/// `tracker` closed around the plant for `seconds` from hover at (0, 0, 1.5) with the
/// reference `goal` (x, y, z, yaw) held, the plant under `wrench` (world force x, body torque
/// z) and the law's estimator on or off.
fn fly(tracker: &'static str, goal: [f64; 4], seconds: f64, wrench: (f64, f64), estimator: bool) -> Flight {
    fly_from(1.5, tracker, goal, seconds, wrench, estimator)
}

/// The same from hover at (0, 0, `start_z`).
fn fly_from(
    start_z: f64,
    tracker: &'static str,
    goal: [f64; 4],
    seconds: f64,
    wrench: (f64, f64),
    estimator: bool,
) -> Flight {
    let (plant, law) = (Fmu3::of("Quadrotor", true), Fmu3::of(tracker, true));
    assert_eq!(plant.set("z", start_z), Status::OK);
    for (name, value) in ["ref_x", "ref_y", "ref_z", "ref_yaw"].iter().zip(goal) {
        assert_eq!(law.set(name, value), Status::OK);
    }
    assert_eq!(law.set_flag("wrench_estimator", estimator), Status::OK);
    assert_eq!(plant.set("force_ext_x", wrench.0), Status::OK);
    assert_eq!(plant.set("torque_ext_z", wrench.1), Status::OK);
    plant.initialize();
    law.initialize();
    let (mut peak_tilt, mut estimate_settled) = (0.0f64, 0.0);
    let steps = (seconds / H).round() as usize;
    for k in 0..steps {
        let t = k as f64 * H;
        for name in VEHICLE_STATE {
            assert_eq!(law.set(name, plant.get(name)), Status::OK);
        }
        for i in 1..=4 {
            let name = format!("rotor_speed_cmd_{i}");
            assert_eq!(plant.set(&name, law.get(&name)), Status::OK);
        }
        let off = |estimate: f64, truth: f64| (estimate - truth).abs() > 0.05 * truth.abs();
        if estimator && (off(law.get("est_force_x"), wrench.0) || off(law.get("est_torque_z"), wrench.1)) {
            estimate_settled = t;
        }
        assert_eq!(law.step(t, H), Status::OK, "{tracker} at {t}: {:?}", law.errors());
        assert_eq!(plant.step(t, H), Status::OK, "{tracker} at {t}: {:?}", plant.errors());
        peak_tilt = peak_tilt.max(plant.get("roll").abs()).max(plant.get("pitch").abs());
    }
    let position = [plant.get("x"), plant.get("y"), plant.get("z")];
    let error = (0..3).map(|i| (goal[i] - position[i]).powi(2)).sum::<f64>().sqrt();
    let yaw_error =
        (goal[3] - plant.get("yaw") + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    Flight {
        final_error: error,
        final_yaw_error: yaw_error.abs(),
        peak_tilt,
        estimate_settled,
    }
}

#[test]
fn every_member_settles_a_step_of_the_reference() {
    let members = trackers();
    assert!(!members.is_empty());
    for tracker in members {
        // 1.4 m sideways, 1 m up and a 0.5 rad turn: well inside every law's tilt limit
        let flight = fly(tracker, [1.0, -1.0, 2.5, 0.5], 20.0, (0.0, 0.0), false);
        println!(
            "{tracker}: final error {:.2e} m, yaw error {:.2e} rad, peak tilt {:.1} deg",
            flight.final_error,
            flight.final_yaw_error,
            flight.peak_tilt.to_degrees()
        );
        // settled within 2 mm and 0.01 rad after 20 s: the slowest mode of the family is the
        // cascade's altitude integral (s^3 + kd s^2 + kp s + ki: a real pole at -0.26 1/s), which
        // decays as e^(-0.26 t): 1.2 mm measured at 20 s, 10 mm at 12 s
        assert!(flight.final_error < 0.002, "{tracker}: {} m", flight.final_error);
        assert!(
            flight.final_yaw_error < 0.01,
            "{tracker}: {} rad",
            flight.final_yaw_error
        );
        // the bar: roll and pitch stay within 35 degrees
        assert!(
            flight.peak_tilt < 35f64.to_radians(),
            "{tracker}: {} rad",
            flight.peak_tilt
        );
    }
}

#[test]
fn every_member_descends_a_step_larger_than_g_over_kp_upright() {
    for tracker in trackers() {
        // 3 m down: the seed's laws alone would ask for thrust pointing down (mu_z < -g beyond
        // g / kp_z = 1.1 m) and fly inverted; the thrust guard keeps at least 0.2 g up
        let flight = fly_from(5.0, tracker, [0.0, 0.0, 2.0, 0.0], 20.0, (0.0, 0.0), false);
        println!(
            "{tracker}: 3 m down, final error {:.2e} m, peak tilt {:.1} deg",
            flight.final_error,
            flight.peak_tilt.to_degrees()
        );
        assert!(
            flight.peak_tilt < 35f64.to_radians(),
            "{tracker}: {} rad",
            flight.peak_tilt
        );
        // the same slowest mode as above, from a 3 m step: 3 x 1.2 mm at 20 s
        assert!(flight.final_error < 0.005, "{tracker}: {} m", flight.final_error);
    }
}

#[test]
fn the_outputs_follow_an_input_between_samples() {
    for tracker in trackers() {
        let law = Fmu3::of(tracker, true);
        law.initialize();
        assert_eq!(law.step(0.0, 0.001), Status::OK);
        let before = law.get("thrust_cmd");
        // half-way to the next sample, the reference moves up: the thrust command follows
        assert_eq!(law.set("ref_z", 1.6), Status::OK);
        let after = law.get("thrust_cmd");
        assert!(after > before, "{tracker}: {before} -> {after}");
        assert!((law.get("error_z") - 0.1).abs() < 1e-12, "{tracker}");
    }
}

#[test]
fn the_estimator_finds_a_constant_wrench_and_removes_the_offset_it_causes() {
    for tracker in trackers() {
        let hover = [0.0, 0.0, 1.5, 0.0];
        let without = fly(tracker, hover, 20.0, WRENCH, false);
        let with = fly(tracker, hover, 20.0, WRENCH, true);
        println!(
            "{tracker}: offset {:.2e} m without the estimator, {:.2e} m with it; estimate within 5 % from {:.3} s; peak tilt {:.1} deg",
            without.final_error,
            with.final_error,
            with.estimate_settled,
            with.peak_tilt.to_degrees()
        );
        // the bars: the estimate within 5 % of the true wrench in 1 s, and >= 90 % of
        // the steady-state offset removed (a law with an integral removes its own part of it)
        assert!(with.estimate_settled <= 1.0, "{tracker}: {} s", with.estimate_settled);
        assert!(
            with.final_error <= 0.1 * without.final_error,
            "{tracker}: {} m against {} m",
            with.final_error,
            without.final_error
        );
        assert!(with.peak_tilt < 35f64.to_radians() && without.peak_tilt < 35f64.to_radians());
    }
}

/// The follow error RMS [m] after a 3 s transient of PersonFollowing over 36 s in `scene` with
/// `tracker` flying the drone ("" for FollowController's own cascade), and whether it collided.
fn follow(tracker: &'static str, scene: &'static str) -> (f64, bool) {
    let fmu = Fmu3::of("PersonFollowing", true);
    assert_eq!(fmu.set_value("scene", &Value::Text(scene)), Status::OK);
    assert_eq!(fmu.set_value("tracker", &Value::Text(tracker)), Status::OK);
    fmu.initialize();
    let (mut sum, mut n) = (0.0, 0usize);
    let steps = (36.0 / H).round() as usize;
    for k in 0..steps {
        assert_eq!(fmu.step(k as f64 * H, H), Status::OK, "{tracker}: {:?}", fmu.errors());
        if (k + 1) as f64 * H >= 3.0 {
            sum += fmu.get("follow_error").powi(2);
            n += 1;
        }
    }
    ((sum / n as f64).sqrt(), fmu.get_flag("collision"))
}

#[test]
fn every_member_follows_the_person_in_place_of_the_cascade() {
    let (own, _) = follow("", "open");
    println!("FollowController's own cascade: follow error RMS {own:.4} m");
    for tracker in trackers() {
        let (rms, collided) = follow(tracker, "open");
        println!("{tracker}: follow error RMS {rms:.4} m");
        // the bar: each law flies the open scene within the open-field bar
        assert!(rms <= 0.10, "{tracker}: {rms} m");
        assert!(!collided, "{tracker}");
    }
}
