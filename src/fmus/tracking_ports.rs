//! The tracking family's ports: the reference every tracking law reads (position, velocity,
//! acceleration, jerk, heading and its rate), the mixer's layout rows every controller has, and
//! the wrench a law reports for inspection. Names, units and starts are written once here, so
//! every member of the family ([`super::tracker`]) has the same interface and a reference
//! source (a mission, a guidance FMU) connects to any of them unchanged.

use nalgebra::Vector3;

use crate::model::{Real, Variable};

/// Rows of the tracking reference port.
pub const REFERENCE: usize = 14;

/// The reference's rows: name, unit, start, meaning. The start is hover at the vehicle
/// state's start (z = 1.5 m), heading east.
const ROWS: [(&str, &str, f64, &str); REFERENCE] = [
    ("ref_x", "m", 0.0, "Reference position, world ENU x (east)"),
    ("ref_y", "m", 0.0, "Reference position, world ENU y (north)"),
    ("ref_z", "m", 1.5, "Reference position, world ENU z (up)"),
    ("ref_vx", "m/s", 0.0, "Reference velocity, world ENU x"),
    ("ref_vy", "m/s", 0.0, "Reference velocity, world ENU y"),
    ("ref_vz", "m/s", 0.0, "Reference velocity, world ENU z"),
    (
        "ref_ax",
        "m/s2",
        0.0,
        "Reference acceleration (feed-forward), world ENU x",
    ),
    (
        "ref_ay",
        "m/s2",
        0.0,
        "Reference acceleration (feed-forward), world ENU y",
    ),
    (
        "ref_az",
        "m/s2",
        0.0,
        "Reference acceleration (feed-forward), world ENU z",
    ),
    (
        "ref_jx",
        "m/s3",
        0.0,
        "Reference jerk, world ENU x (optional: leave 0 when the source has none)",
    ),
    (
        "ref_jy",
        "m/s3",
        0.0,
        "Reference jerk, world ENU y (optional: leave 0 when the source has none)",
    ),
    (
        "ref_jz",
        "m/s3",
        0.0,
        "Reference jerk, world ENU z (optional: leave 0 when the source has none)",
    ),
    (
        "ref_yaw",
        "rad",
        0.0,
        "Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above",
    ),
    ("ref_yaw_rate", "rad/s", 0.0, "Rate of ref_yaw"),
];

/// The reference as a tracking law's inputs (any reference source connects here).
pub fn reference_inputs() -> [Variable; REFERENCE] {
    ROWS.map(|(name, unit, start, what)| {
        let row = Variable::input(
            name,
            start,
            unit,
            format!("{what}; from the reference source (mission or guidance), finite"),
        );
        if unit.starts_with("rad") {
            row.display(if unit == "rad" { "deg" } else { "deg/s" })
        } else {
            row
        }
    })
}

/// Slots of a reference block starting at the index given.
#[derive(Clone, Copy, Debug)]
pub struct ReferenceSlots(pub usize);

impl ReferenceSlots {
    fn vector<T: Real>(self, v: &[T], at: usize) -> Vector3<T> {
        Vector3::new(v[self.0 + at], v[self.0 + at + 1], v[self.0 + at + 2])
    }

    /// Position [m], world ENU.
    pub fn position<T: Real>(self, v: &[T]) -> Vector3<T> {
        self.vector(v, 0)
    }

    /// Velocity [m/s], world ENU.
    pub fn velocity<T: Real>(self, v: &[T]) -> Vector3<T> {
        self.vector(v, 3)
    }

    /// Acceleration [m/s^2], world ENU.
    pub fn acceleration<T: Real>(self, v: &[T]) -> Vector3<T> {
        self.vector(v, 6)
    }

    /// Jerk [m/s^3], world ENU.
    pub fn jerk<T: Real>(self, v: &[T]) -> Vector3<T> {
        self.vector(v, 9)
    }

    /// Heading [rad] and its rate [rad/s].
    pub fn yaw<T: Real>(self, v: &[T]) -> (T, T) {
        (v[self.0 + 12], v[self.0 + 13])
    }
}

/// Rows of the mixer's layout block.
pub const MIXER: usize = 2;

/// The mixer's rotor layout and spin, as a controller declares them (they must be the plant's).
pub fn mixer_layout() -> [Variable; MIXER] {
    [
        Variable::text(
            "layout",
            "+",
            "Rotor layout of the mixer: '+' (rotor 1 on the nose, seed 000) or 'x' (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant's",
        ),
        Variable::flag(
            "rotor_1_clockwise",
            true,
            "Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant's",
        ),
    ]
}

/// Rows of the commanded wrench block.
pub const WRENCH_COMMAND: usize = 4;

/// The wrench a law commands, for inspection (before the mixer's limits).
pub fn wrench_command_outputs() -> [Variable; WRENCH_COMMAND] {
    [
        Variable::output("thrust_cmd", "N", "Collective thrust command"),
        Variable::output("torque_x", "N.m", "Roll torque command"),
        Variable::output("torque_y", "N.m", "Pitch torque command"),
        Variable::output("torque_z", "N.m", "Yaw torque command"),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slots_read_the_rows_they_name() {
        let rows = reference_inputs();
        let v: Vec<f64> = (0..REFERENCE).map(|k| k as f64).collect();
        let slots = ReferenceSlots(0);
        let position = slots.position(&v);
        assert_eq!(rows[position.x as usize].name, "ref_x");
        assert_eq!(rows[slots.velocity(&v).z as usize].name, "ref_vz");
        assert_eq!(rows[slots.acceleration(&v).y as usize].name, "ref_ay");
        assert_eq!(rows[slots.jerk(&v).x as usize].name, "ref_jx");
        let (yaw, rate) = slots.yaw(&v);
        assert_eq!(rows[yaw as usize].name, "ref_yaw");
        assert_eq!(rows[rate as usize].name, "ref_yaw_rate");
    }
}
