//! PersonFollowing's external-wrench inputs and its `wrench_estimator` switch, through the
//! exported FMI 3 functions: the wrench acts through the steps only (no output moves when it
//! is set, as the ModelStructure declares), it pushes the drone off its setpoint, and the
//! tracker's estimator, switched on from PersonFollowing, cancels the push. The estimator
//! without a tracker is refused.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, Value};
use quadfmu::fmi::types::Status;

const STEP: f64 = 0.002;

/// PersonFollowing on the open field with `tracker` flying, `force_x` N of world-x force.
fn follower(tracker: &'static str, estimator: bool, force_x: f64) -> Fmu3 {
    let fmu = Fmu3::of("PersonFollowing", true);
    assert_eq!(fmu.set_value("scene", &Value::Text("open")), Status::OK);
    assert_eq!(fmu.set_value("tracker", &Value::Text(tracker)), Status::OK);
    assert_eq!(fmu.set_flag("wrench_estimator", estimator), Status::OK);
    assert_eq!(fmu.set("force_ext_x", force_x), Status::OK);
    fmu.initialize();
    fmu
}

/// Flies `seconds` and returns the mean setpoint error over the last `tail` seconds.
fn mean_setpoint_error(fmu: &Fmu3, seconds: f64, tail: f64) -> f64 {
    let steps = (seconds / STEP).round() as usize;
    let from = steps - (tail / STEP).round() as usize;
    let mut sum = 0.0;
    for k in 0..steps {
        assert_eq!(fmu.step(k as f64 * STEP, STEP), Status::OK, "{:?}", fmu.errors());
        if k >= from {
            sum += fmu.get("setpoint_error");
        }
    }
    sum / (steps - from) as f64
}

#[test]
fn the_wrench_acts_through_the_steps_only() {
    let (pushed, calm) = (
        follower("GeometricTracker", false, 0.0),
        follower("GeometricTracker", false, 0.0),
    );
    let outputs = ["x", "y", "z", "roll", "pitch", "setpoint_error"];
    for k in 0..100 {
        let t = k as f64 * STEP;
        assert_eq!(pushed.step(t, STEP), Status::OK);
        assert_eq!(calm.step(t, STEP), Status::OK);
    }
    let before: Vec<f64> = outputs.iter().map(|n| pushed.get(n)).collect();
    assert_eq!(pushed.set("force_ext_y", 3.0), Status::OK);
    assert_eq!(pushed.set("torque_ext_z", 0.05), Status::OK);
    let after_set: Vec<f64> = outputs.iter().map(|n| pushed.get(n)).collect();
    assert_eq!(before, after_set, "an output moved with the wrench before any step");
    for k in 100..300 {
        let t = k as f64 * STEP;
        assert_eq!(pushed.step(t, STEP), Status::OK);
        assert_eq!(calm.step(t, STEP), Status::OK);
    }
    // 3 N on 1.5 kg for 0.4 s, less what the tracker takes back: centimetres, not nanometres
    let drift = pushed.get("y") - calm.get("y");
    assert!(drift > 0.01, "the wrench moved the drone {drift} m along y");
    assert!((pushed.get("yaw") - calm.get("yaw")).abs() > 1e-4);
}

#[test]
fn the_trackers_estimator_switched_from_person_following_cancels_a_constant_force() {
    // 2 N along world x for 15 s; the error is averaged over the last 5 s, when the estimate
    // has converged (the estimator's double pole at 10 rad/s settles in under 1 s).
    let without = mean_setpoint_error(&follower("GeometricTracker", false, 2.0), 15.0, 5.0);
    let with = mean_setpoint_error(&follower("GeometricTracker", true, 2.0), 15.0, 5.0);
    let calm = mean_setpoint_error(&follower("GeometricTracker", false, 0.0), 15.0, 5.0);
    println!("mean setpoint error: calm {calm:.4} m, 2 N with the estimator off {without:.4} m, on {with:.4} m");
    // off: the law's static offset F / (m K_x) = 2 / (1.5 x 2.25) = 0.59 m along x, combined
    // with the calm following's lag; on: at most the calm following's error (the estimate
    // takes in the air drag too, which lags the calm following), and at most a tenth of the
    // error off (issue 18's bar: the estimator removes >= 90 % of it)
    assert!(without > calm + 0.4, "off: {without} m against calm {calm} m");
    assert!(with <= calm + 0.01, "on: {with} m against calm {calm} m");
    assert!(with <= 0.1 * without, "on: {with} m against {without} m off");
}

#[test]
fn the_estimator_without_a_tracker_is_refused_with_a_reason() {
    let fmu = Fmu3::of("PersonFollowing", true);
    assert_eq!(fmu.set_value("scene", &Value::Text("open")), Status::OK);
    assert_eq!(fmu.set_flag("wrench_estimator", true), Status::OK);
    assert_ne!(fmu.try_initialize(), Status::OK);
    let errors = fmu.errors().join("\n");
    assert!(
        errors.contains("wrench_estimator") && errors.contains("needs a tracker"),
        "{errors}"
    );
}
