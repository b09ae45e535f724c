//! Seed 003's tilting missions flown through the FMI 3 C functions in-process:
//! MissionTrajectory's reference (position and the full attitude) into HolocopterController,
//! its rotor speed and tilt commands into the TiltingQuadrotor (motor lag, tilt servos, drag,
//! 2 ms exchange), the plant's state back (Co-Simulation), nominal and under seed 003's
//! d(t) = sin(0.2 t) N on each force component.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, REFERENCE, VEHICLE_STATE, Value};
use quadfmu::fmi::types::Status;

const H: f64 = 0.002;
const ATTITUDE: [&str; 7] = [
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
struct Flight {
    /// RMS and largest position error over the mission [m].
    rms: f64,
    max: f64,
    /// Largest attitude error angle (asin |e_R|) [deg].
    attitude_max_deg: f64,
    /// The largest reference roll or pitch [deg] (what was held).
    reference_tilt_deg: f64,
    /// Share of the steps at which the allocation clamped a rotor.
    saturated: f64,
}

fn fly(mission: &'static str, disturbed: bool) -> Flight {
    let (plant, law, source) = (
        Fmu3::of("TiltingQuadrotor", true),
        Fmu3::of("HolocopterController", true),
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
        let push = if disturbed { (0.2 * t).sin() } else { 0.0 };
        for axis in ["x", "y", "z"] {
            assert_eq!(plant.set(&format!("force_ext_{axis}"), push), Status::OK);
        }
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
            assert_eq!(fmu.step(t, H), Status::OK, "{} at {t}: {:?}", fmu.model, fmu.errors());
        }
    }
    Flight {
        rms: (sum / steps as f64).sqrt(),
        max,
        attitude_max_deg: att_max,
        reference_tilt_deg: tilt,
        saturated: saturated as f64 / steps as f64,
    }
}

/// Issue 19's bars: the reference's 15 deg of roll and pitch are held (the attitude error
/// stays below 0.5 deg: a law that ignored the roll and pitch reference would be 15 deg off)
/// while the position error RMS stays <= 5 cm nominal; the allocation clamps at most 1 % of
/// the steps. Disturbed: sin(0.2 t) N on each axis is up to sqrt(3) N, a steady 0.13 m against
/// the 9 1/s^2 position gain on 1.5 kg, so the error stays below 0.2 m.
#[test]
fn the_holocopter_law_holds_the_tilted_attitude_while_it_tracks_the_missions() {
    for mission in ["tilting-square", "tilting-circle"] {
        for disturbed in [false, true] {
            let f = fly(mission, disturbed);
            println!("{mission} disturbed {disturbed}: {f:?}");
            assert!(f.reference_tilt_deg > 14.9, "{mission}: {f:?}");
            assert!(
                f.attitude_max_deg < 0.5 && f.saturated <= 0.01,
                "{mission} {disturbed}: {f:?}"
            );
            if disturbed {
                assert!(f.max < 0.2, "{mission}: {f:?}");
            } else {
                assert!(f.rms <= 0.05, "{mission}: {f:?}");
            }
        }
    }
}
