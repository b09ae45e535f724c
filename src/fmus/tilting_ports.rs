//! The rows the tilting airframe's controllers share (HolocopterController, NmpcController):
//! the airframe the law assumes, the attitude reference after the tracking family's
//! reference port, and the rotor speed and tilt commands; with their readers.

use nalgebra::Vector3;

use super::ports::VehicleSlots;
use super::tracking_ports::ReferenceSlots;
use crate::control::holocopter::{TiltingModel, TiltingReference, TiltingVehicle};
use crate::math::attitude::attitude_input;
use crate::model::{Real, Store, Variable};
use crate::physics::airframe::{Airframe, STANDARD_GRAVITY};
use crate::physics::tilting::{ROTOR_SENTENCES, ROTORS};

const AF: Airframe = Airframe::IRIS;

/// Rows of [`airframe`].
pub const AIRFRAME: usize = 12;

/// The airframe the law assumes (the TiltingQuadrotor's defaults), the spin flag last.
pub fn airframe() -> [Variable; AIRFRAME] {
    [
        Variable::parameter("mass", AF.mass, "kg", "Vehicle mass (TiltingQuadrotor default)")
            .min(0.001)
            .max(1000.0),
        Variable::parameter("g", STANDARD_GRAVITY, "m/s2", "Gravitational acceleration")
            .min(0.0)
            .max(100.0),
        Variable::parameter(
            "Ixx",
            AF.inertia[0],
            "kg.m2",
            "Inertia about body x (TiltingQuadrotor default)",
        )
        .min(1e-09)
        .max(1000.0),
        Variable::parameter(
            "Iyy",
            AF.inertia[1],
            "kg.m2",
            "Inertia about body y (TiltingQuadrotor default)",
        )
        .min(1e-09)
        .max(1000.0),
        Variable::parameter(
            "Izz",
            AF.inertia[2],
            "kg.m2",
            "Inertia about body z (TiltingQuadrotor default)",
        )
        .min(1e-09)
        .max(1000.0),
        Variable::parameter(
            "arm_length",
            AF.arm_length,
            "m",
            "Arm length l (TiltingQuadrotor default)",
        )
        .min(0.001)
        .max(10.0),
        Variable::parameter(
            "k_f",
            AF.k_f,
            "N.s2/rad2",
            "Rotor thrust coefficient (TiltingQuadrotor default)",
        )
        .min(1e-12)
        .max(1.0),
        Variable::parameter(
            "k_m",
            AF.k_m,
            "N.m.s2/rad2",
            "Rotor drag-torque coefficient (TiltingQuadrotor default)",
        )
        .min(0.0)
        .max(1.0),
        Variable::parameter(
            "w_min",
            AF.w_min,
            "rad/s",
            "Minimum rotor speed command (TiltingQuadrotor default)",
        )
        .min(0.0)
        .max(100000.0),
        Variable::parameter(
            "w_max",
            AF.w_max,
            "rad/s",
            "Maximum rotor speed command (TiltingQuadrotor default); must exceed w_min",
        )
        .min(0.0)
        .max(100000.0),
        Variable::parameter(
            "tilt_max",
            std::f64::consts::FRAC_PI_4,
            "rad",
            "Tilt command bound (TiltingQuadrotor default)",
        )
        .min(0.0)
        .max(1.5)
        .display("deg"),
        Variable::flag(
            "rotor_1_clockwise",
            true,
            "Rotors 1 and 2 spin clockwise seen from above, 3 and 4 counter-clockwise; false: the other way round; must be the plant's",
        ),
    ]
}

/// The airframe block starting at table index `at`.
pub fn model<T: Real>(store: &Store, v: &[T], at: usize) -> TiltingModel<T> {
    TiltingModel {
        mass: v[at],
        gravity: v[at + 1],
        inertia: Vector3::new(v[at + 2], v[at + 3], v[at + 4]),
        arm_length: v[at + 5],
        k_f: v[at + 6],
        k_m: v[at + 7],
        w_min: v[at + 8],
        w_max: v[at + 9],
        tilt_max: v[at + 10],
        rotor_1_clockwise: store.booleans[at + 11],
    }
}

/// Rows of [`attitude_reference`].
pub const ATTITUDE_REFERENCE: usize = 7;

/// The attitude reference beyond the tracking port's yaw: (name, unit, display, what).
const ATTITUDE_ROWS: [(&str, &str, &str, &str); ATTITUDE_REFERENCE] = [
    ("ref_yaw_acc", "rad/s2", "deg/s2", "Second derivative of ref_yaw"),
    ("ref_roll", "rad", "deg", "Reference roll (ZYX, world ENU to body FLU)"),
    ("ref_roll_rate", "rad/s", "deg/s", "Rate of ref_roll"),
    ("ref_roll_acc", "rad/s2", "deg/s2", "Second derivative of ref_roll"),
    (
        "ref_pitch",
        "rad",
        "deg",
        "Reference pitch (ZYX, world ENU to body FLU)",
    ),
    ("ref_pitch_rate", "rad/s", "deg/s", "Rate of ref_pitch"),
    ("ref_pitch_acc", "rad/s2", "deg/s2", "Second derivative of ref_pitch"),
];

/// The attitude reference as inputs, each naming its source.
pub fn attitude_reference() -> [Variable; ATTITUDE_REFERENCE] {
    ATTITUDE_ROWS.map(|(name, unit, display, what)| {
        let source = match name {
            "ref_yaw_acc" => "; from MissionTrajectory.ref_yaw_acc (0 when the source has none)".to_string(),
            "ref_roll" | "ref_pitch" => format!("; from MissionTrajectory.{name}"),
            _ => String::new(),
        };
        Variable::input(name, 0.0, unit, format!("{what}{source}")).display(display)
    })
}

/// The attitude reference as outputs (MissionTrajectory), each with `note`; `what_roll` and
/// `what_pitch` say what the angle is on the source's missions.
pub fn attitude_reference_outputs(note: &str, what_roll: &str, what_pitch: &str) -> [Variable; ATTITUDE_REFERENCE] {
    ATTITUDE_ROWS.map(|(name, unit, display, what)| {
        let description = match name {
            "ref_yaw_acc" => what.to_string(),
            "ref_roll" => format!("Reference {what_roll} (ZYX, world ENU to body FLU){note}"),
            "ref_pitch" => format!("Reference {what_pitch} (ZYX, world ENU to body FLU){note}"),
            _ => what.to_string(),
        };
        Variable::output(name, unit, description).display(display)
    })
}

/// The reference the laws read: the tracking port at `reference`, the attitude block at `attitude`.
pub fn reference<T: Real>(v: &[T], reference: ReferenceSlots, attitude: usize) -> TiltingReference<T> {
    let (yaw, yaw_rate) = reference.yaw(v);
    let a = attitude;
    TiltingReference {
        position: reference.position(v),
        velocity: reference.velocity(v),
        acceleration: reference.acceleration(v),
        eta: Vector3::new(v[a + 1], v[a + 4], yaw),
        eta_dot: Vector3::new(v[a + 2], v[a + 5], yaw_rate),
        eta_ddot: Vector3::new(v[a + 3], v[a + 6], v[a]),
    }
}

/// The vehicle state the laws read.
pub fn vehicle<T: Real>(v: &[T], slots: VehicleSlots) -> TiltingVehicle<T> {
    let [w, x, y, z] = slots.quaternion(v);
    TiltingVehicle {
        position: slots.position(v),
        velocity: slots.velocity(v),
        attitude: attitude_input(w, x, y, z),
        rates: slots.rates(v),
    }
}

/// Rows of [`commands`].
pub const COMMANDS: usize = 2 * ROTORS;

/// The rotor speed commands, then the tilt commands; `when` says when they change.
pub fn commands(when: &str) -> [Variable; COMMANDS] {
    std::array::from_fn(|k| {
        let (name, unit, what) = if k < ROTORS {
            ("rotor_speed_cmd", "rad/s", "Speed command")
        } else {
            ("tilt_cmd", "rad", "Tilt command")
        };
        let i = k % ROTORS;
        Variable::output(
            format!("{name}_{}", i + 1),
            unit,
            format!(
                "{what} of {} (the TiltingQuadrotor's rotor numbering){when}",
                ROTOR_SENTENCES[i]
            ),
        )
    })
}
