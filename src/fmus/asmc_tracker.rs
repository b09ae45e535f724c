//! The `AsmcTracker` FMU: seed 003's adaptive sliding-mode control
//! ([`crate::control::asmc`]) on the tracking family's interface ([`super::tracker`]), its six
//! bound estimates as continuous states and outputs.

use crate::control::asmc::{ASMC_STATES, Asmc, AsmcGains};
use crate::model::Variable;

/// The axes of the bound estimates: theta_1_hat (x, y, z), then theta_2_hat (roll, pitch, yaw).
const AXES: [(&str, &str, &str); ASMC_STATES] = [
    ("x", "m/s2", "m/s3"),
    ("y", "m/s2", "m/s3"),
    ("z", "m/s2", "m/s3"),
    ("roll", "rad/s2", "rad/s3"),
    ("pitch", "rad/s2", "rad/s3"),
    ("yaw", "rad/s2", "rad/s3"),
];

/// The bound estimates (outputs, with their start 0) and their derivatives.
pub fn bound_estimate_rows(first: usize) -> Vec<Variable> {
    let states = AXES.iter().map(|(axis, unit, _)| {
        Variable::state_output(
            format!("asmc_theta_{axis}"),
            0.0,
            unit,
            format!("State: the adaptive bound estimate of the {axis} disturbance (seed 003's theta_hat; grows as Gamma |S| outside the boundary layer, held in [0, cap])"),
        )
    });
    let derivatives = AXES.iter().enumerate().map(|(k, (axis, _, rate))| {
        Variable::derivative(
            format!("der(asmc_theta_{axis})"),
            first + k,
            rate,
            format!("Adaptation rate of asmc_theta_{axis}"),
        )
    });
    states.chain(derivatives).collect()
}

crate::tracker_member! {
    /// Seed 003's ASMC as a member of the tracking family.
    AsmcTracker = Asmc<AsmcGains> {
        identifier: "AsmcTracker",
        description: "Tracking law: seed 003's adaptive sliding-mode control (sliding surfaces on the position and Euler-angle errors, adaptive switching gains in a boundary layer) on the tracking family's interface, with seed 001's wrench estimator switchable",
        states: ASMC_STATES, bound_estimate_rows,
        euler_rates: true,
        est_c0_torque: 10.0,
    }
}
