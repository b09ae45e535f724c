//! The tracking family's ports: the reference every tracking law reads (position, velocity,
//! acceleration, jerk, heading and its rate), the mixer's layout rows every controller has, and
//! the wrench a law reports for inspection. Names, units and starts are written once here, so
//! every member of the family ([`super::tracker`]) has the same interface and a reference
//! source (a mission, a guidance FMU) connects to any of them unchanged.

use nalgebra::Vector3;

use crate::control::wrench_estimator::ORDER;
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

/// An angle's row shows in degrees.
fn with_display(row: Variable, unit: &str) -> Variable {
    if unit.starts_with("rad") {
        row.display(if unit == "rad" { "deg" } else { "deg/s" })
    } else {
        row
    }
}

/// The reference as a tracking law's inputs (any reference source connects here).
pub fn reference_inputs() -> [Variable; REFERENCE] {
    ROWS.map(|(name, unit, start, what)| {
        let row = Variable::input(
            name,
            start,
            unit,
            format!("{what}; from the reference source (mission or guidance), finite"),
        );
        with_display(row, unit)
    })
}

/// The reference as its source's outputs; `note` (the source's own words on what it sends)
/// is appended to every description.
pub fn reference_outputs(note: &str) -> [Variable; REFERENCE] {
    ROWS.map(|(name, unit, _, what)| with_display(Variable::output(name, unit, format!("{what}{note}")), unit))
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

/// Rows of the wrench estimator's states (and of their derivatives): six per stage.
pub const ESTIMATOR_STATES: usize = 6 * ORDER;
/// Rows of the estimated wrench outputs.
pub const ESTIMATED_WRENCH: usize = 6;

/// The components of one estimator stage: the world force, then the generalized torque in
/// the ZYX Euler coordinates (roll, pitch, yaw).
const COMPONENTS: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

/// Stage `j`'s name (0: the momentum integral, j > 0: gamma_(j+1)) and its units (force, torque).
fn stage(j: usize) -> (String, [&'static str; 2]) {
    if j == 0 {
        ("est_momentum".to_owned(), ["N.s", "N.m.s"])
    } else {
        (format!("est_gamma{}", j + 1), ["N", "N.m"])
    }
}

/// The wrench estimator's continuous states (seed 001's momentum-based estimator,
/// [`crate::control::wrench_estimator`]): the momentum integral, then gamma_2 .. gamma_r.
pub fn estimator_states() -> [Variable; ESTIMATOR_STATES] {
    std::array::from_fn(|k| {
        let (name, units) = stage(k / 6);
        let component = COMPONENTS[k % 6];
        let what = if k / 6 == 0 {
            "the integral of the estimate plus the modelled momentum rate; its start is the vehicle's initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)"
        } else {
            "a stage of the estimate (the last stage is the estimate, in the generalized coordinates)"
        };
        Variable::local_state(
            format!("{name}_{component}"),
            0.0,
            units[usize::from(k % 6 >= 3)],
            format!("Wrench estimator state, {component} component: {what}"),
        )
    })
}

/// The derivatives of the estimator states whose block starts at `state`.
pub fn estimator_state_derivatives(state: usize) -> [Variable; ESTIMATOR_STATES] {
    std::array::from_fn(|k| {
        let (name, _) = stage(k / 6);
        let component = COMPONENTS[k % 6];
        let unit = match (k / 6 == 0, k % 6 >= 3) {
            (true, false) => "N",
            (true, true) => "N.m",
            (false, false) => "N/s",
            (false, true) => "N.m/s",
        };
        Variable::derivative(
            format!("der({name}_{component})"),
            state + k,
            unit,
            format!("Time derivative of {name}_{component}"),
        )
    })
}

/// The estimated external wrench, in the frames of the Quadrotor's force_ext and torque_ext.
pub fn estimated_wrench_outputs() -> [Variable; ESTIMATED_WRENCH] {
    [
        (
            "est_force_x",
            "N",
            "Estimated external force, world x (0 with wrench_estimator off)",
        ),
        (
            "est_force_y",
            "N",
            "Estimated external force, world y (0 with wrench_estimator off)",
        ),
        (
            "est_force_z",
            "N",
            "Estimated external force, world z (0 with wrench_estimator off)",
        ),
        (
            "est_torque_x",
            "N.m",
            "Estimated external torque, body x (0 with wrench_estimator off)",
        ),
        (
            "est_torque_y",
            "N.m",
            "Estimated external torque, body y (0 with wrench_estimator off)",
        ),
        (
            "est_torque_z",
            "N.m",
            "Estimated external torque, body z (0 with wrench_estimator off)",
        ),
    ]
    .map(|(name, unit, what)| Variable::output(name, unit, what))
}

/// Rows of the extended state observer's states (and of their derivatives): the rate estimate,
/// then the disturbance estimate, body x, y, z.
pub const ESO_STATES: usize = 6;

const BODY_AXES: [&str; 3] = ["x", "y", "z"];

/// Seed 002's extended state observer ([`crate::control::eso`]): omega_hat (local states) and
/// D_hat (states and outputs).
pub fn eso_states() -> [Variable; ESO_STATES] {
    std::array::from_fn(|k| {
        let axis = BODY_AXES[k % 3];
        if k < 3 {
            Variable::local_state(
                format!("eso_rate_{axis}"),
                0.0,
                "rad/s",
                format!(
                    "Extended state observer state: the body {axis} rate estimate omega_hat (seed 002's Omega_hat; held with eso off)"
                ),
            )
        } else {
            Variable::state_output(
                format!("eso_disturbance_{axis}"),
                0.0,
                "rad/s2",
                format!(
                    "Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body {axis} (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)"
                ),
            )
        }
    })
}

/// The derivatives of the observer's states whose block starts at `state`.
pub fn eso_state_derivatives(state: usize) -> [Variable; ESO_STATES] {
    std::array::from_fn(|k| {
        let axis = BODY_AXES[k % 3];
        let (name, unit) = if k < 3 {
            (format!("eso_rate_{axis}"), "rad/s2")
        } else {
            (format!("eso_disturbance_{axis}"), "rad/s3")
        };
        Variable::derivative(
            format!("der({name})"),
            state + k,
            unit,
            format!("Time derivative of {name}"),
        )
    })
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

    #[test]
    fn the_outputs_are_the_inputs_names_and_units() {
        for (input, output) in reference_inputs().iter().zip(reference_outputs("")) {
            assert_eq!((&input.name, input.unit()), (&output.name, output.unit()));
        }
    }
}
