//! The inner loops: attitude PD for roll and pitch, yaw PD on the wrapped error (seed 000,
//! "Attitude control", "Heading control").

use nalgebra::Vector3;

use crate::model::Real;

/// The angle wrapped to (-pi, pi]: the short way round.
/// The number of turns is taken from the value part (dual numbers have no floor; the
/// derivative of the wrap is 1 away from the cut).
pub fn wrap_angle<T: Real>(angle: T) -> T {
    let two_pi = std::f64::consts::TAU;
    let turns = ((angle.re() + std::f64::consts::PI) / two_pi).floor();
    angle - T::from(turns * two_pi)
}

/// Body torques from the attitude and heading PDs, scaled by the inertia so the gains are
/// closed-loop accelerations: tau_x = Ixx (kp e_roll - kd p), tau_y = Iyy (kp e_pitch - kd q),
/// tau_z = Izz clamp(kp_yaw wrap(yaw_des - yaw) + kd_yaw (yaw_rate_des - r), +-yaw_accel_max).
/// Rates, not error derivatives, damp the loops (no derivative kick when the setpoint jumps).
/// The yaw acceleration limit keeps a sharp turn of the person's heading from asking more yaw
/// torque than the rotors have left after roll, pitch and thrust (a quadrotor's yaw authority
/// is the drag torque, about 6 % of the thrust authority): the mixer would otherwise run rotors
/// at their speed limit for the whole turn.
#[allow(clippy::too_many_arguments)]
pub fn attitude_torques<T: Real>(
    inertia: &Vector3<T>,
    euler: &Vector3<T>,
    rates: &Vector3<T>,
    desired: (T, T, T),
    yaw_rate_desired: T,
    roll_pitch_gains: (T, T),
    yaw_gains: (T, T),
    yaw_accel_max: T,
) -> Vector3<T> {
    let (roll_des, pitch_des, yaw_des) = desired;
    let (kp, kd) = roll_pitch_gains;
    let (kp_yaw, kd_yaw) = yaw_gains;
    Vector3::new(
        inertia.x * (kp * (roll_des - euler.x) - kd * rates.x),
        inertia.y * (kp * (pitch_des - euler.y) - kd * rates.y),
        inertia.z
            * (kp_yaw * wrap_angle(yaw_des - euler.z) + kd_yaw * (yaw_rate_desired - rates.z))
                .max(-yaw_accel_max)
                .min(yaw_accel_max),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaw_error_goes_the_short_way_round() {
        assert!((wrap_angle(3.0_f64 * std::f64::consts::PI / 2.0) + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let tau: Vector3<f64> = attitude_torques(
            &Vector3::new(0.03, 0.03, 0.05),
            &Vector3::new(0.1, -0.1, 3.0),
            &Vector3::new(0.5, 0.0, 0.0),
            (0.0, 0.0, -3.0),
            0.0,
            (225.0, 24.0),
            (16.0, 8.0),
            1e9,
        );
        assert!((tau.x - 0.03 * (225.0 * -0.1 - 24.0 * 0.5)).abs() < 1e-12);
        assert!((tau.y - 0.03 * 225.0 * 0.1).abs() < 1e-12);
        // from 3.0 to -3.0 rad the short way is +0.283 rad, not -6 rad
        assert!(tau.z > 0.0 && (tau.z - 0.05 * 16.0 * (2.0 * std::f64::consts::PI - 6.0)).abs() < 1e-12);
    }
}
