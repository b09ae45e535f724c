//! One tilting flight through the FMI 3 C functions in-process: MissionTrajectory's reference
//! (position and the full attitude) into a tilting-airframe controller, its rotor speed and
//! tilt commands into the TiltingQuadrotor (motor lag, tilt servos, drag, 2 ms exchange), the
//! plant's state back (Co-Simulation), nominal, under seed 003's d(t) = sin(0.2 t) N on each
//! force component, or under a constant wrench. Shared by tests/tilting_mission.rs and benches/nmpc.rs (which times the
//! controller's steps through the hook).

use super::{Disturbance, Fmu3, REFERENCE, VEHICLE_STATE, Value};
use quadfmu::fmi::types::Status;

pub const H: f64 = 0.002;
pub const ATTITUDE: [&str; 7] = [
    "ref_yaw_acc",
    "ref_roll",
    "ref_roll_rate",
    "ref_roll_acc",
    "ref_pitch",
    "ref_pitch_rate",
    "ref_pitch_acc",
];

/// What a tilting flight saw.
#[derive(Debug)]
pub struct Flight {
    /// RMS and largest position error over the mission [m].
    pub rms: f64,
    pub max: f64,
    /// Largest attitude error angle (asin |e_R|) [deg].
    pub attitude_max_deg: f64,
    /// The largest reference roll or pitch [deg] (what was held).
    pub reference_tilt_deg: f64,
    /// Share of the steps at which the allocation clamped a rotor.
    pub saturated: f64,
    /// NmpcController: its solves, and the share that fell back; the most iterations.
    pub solves: i32,
    pub fallback_share: f64,
}

/// Flies `mission` with `controller`; `step_law(law, t)` makes the controller's doStep at t.
pub fn fly(
    controller: &'static str,
    mission: &'static str,
    disturbance: Disturbance,
    step_law: &mut dyn FnMut(&Fmu3, f64) -> Status,
) -> Flight {
    let (plant, law, source) = (
        Fmu3::of("TiltingQuadrotor", true),
        Fmu3::of(controller, true),
        Fmu3::of("MissionTrajectory", true),
    );
    assert_eq!(source.set_value("mission", &Value::Text(mission)), Status::OK);
    for fmu in [&plant, &law] {
        assert_eq!(fmu.set("z", 1.0), Status::OK);
    }
    for fmu in [&plant, &law, &source] {
        fmu.initialize();
    }
    let end = source.get("mission_end");
    let steps = (end / H).round() as usize;
    let (mut sum, mut max, mut att_max, mut tilt, mut saturated) = (0.0, 0.0_f64, 0.0_f64, 0.0_f64, 0);
    for k in 0..steps {
        let t = k as f64 * H;
        for name in VEHICLE_STATE {
            assert_eq!(law.set(name, plant.get(name)), Status::OK);
        }
        for name in REFERENCE.iter().chain(ATTITUDE.iter()) {
            assert_eq!(law.set(name, source.get(name)), Status::OK);
        }
        for i in 1..=4 {
            for name in [format!("rotor_speed_cmd_{i}"), format!("tilt_cmd_{i}")] {
                assert_eq!(plant.set(&name, law.get(&name)), Status::OK);
            }
        }
        disturbance.apply(&plant, t);
        let e = ["x", "y", "z"].map(|a| law.get(&format!("error_{a}")));
        let error = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        sum += error * error;
        max = max.max(error);
        let angle = law.get("attitude_error").min(1.0).asin().to_degrees();
        att_max = att_max.max(angle);
        tilt = tilt.max(
            source
                .get("ref_roll")
                .abs()
                .max(source.get("ref_pitch").abs())
                .to_degrees(),
        );
        if law.get("allocation_saturated") > 0.5 {
            saturated += 1;
        }
        for fmu in [&source, &law, &plant] {
            let status = if std::ptr::eq(fmu, &law) {
                step_law(fmu, t)
            } else {
                fmu.step(t, H)
            };
            assert!(
                status == Status::OK || (controller == "NmpcController" && status == Status::Warning),
                "{} at {t}: {status:?} {:?}",
                fmu.model,
                fmu.errors()
            );
        }
    }
    let (solves, fallbacks) = if controller == "NmpcController" {
        (law.get_integer("nmpc_solves"), law.get_integer("nmpc_fallbacks"))
    } else {
        (0, 0)
    };
    Flight {
        rms: (sum / steps as f64).sqrt(),
        max,
        attitude_max_deg: att_max,
        reference_tilt_deg: tilt,
        saturated: saturated as f64 / steps as f64,
        solves,
        fallback_share: fallbacks as f64 / solves.max(1) as f64,
    }
}
