//! Rotors: motor lag, thrust and the "+" mixer geometry (seed 000, "Actuation").

use nalgebra::Vector3;

use crate::model::Real;

/// First-order motor lag towards the saturated command:
/// w_dot = (clamp(w_cmd, w_min, w_max) - w) / tau_motor.
pub fn motor_speed_derivative<T: Real>(w: T, w_cmd: T, w_min: T, w_max: T, tau_motor: T) -> T {
    let target = w_cmd.max(w_min).min(w_max);
    (target - w) / tau_motor
}

/// Rotor thrust T_i = k_f w_i^2 (seed 000), scaled by the aerodynamic `thrust_factor`.
pub fn rotor_thrust<T: Real>(w: T, k_f: T, thrust_factor: T) -> T {
    k_f * w * w * thrust_factor
}

/// Body torques of the "+" layout (seed 000): tau_phi = l (T2 - T4), tau_theta = l (T3 - T1),
/// tau_psi = k_m (w1^2 - w2^2 + w3^2 - w4^2) (rotors 1 and 3 turn clockwise seen from above).
pub fn mixer_torques<T: Real>(thrusts: &[T; 4], speeds: &[T; 4], arm_length: T, k_m: T) -> Vector3<T> {
    let [t1, t2, t3, t4] = *thrusts;
    let [w1, w2, w3, w4] = *speeds;
    Vector3::new(
        arm_length * (t2 - t4),
        arm_length * (t3 - t1),
        k_m * (w1 * w1 - w2 * w2 + w3 * w3 - w4 * w4),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lag_saturates_the_command() {
        assert_eq!(motor_speed_derivative(100.0, 5000.0, 0.0, 1000.0, 0.5), 1800.0);
        assert_eq!(motor_speed_derivative(100.0, -50.0, 0.0, 1000.0, 0.5), -200.0);
    }

    #[test]
    fn torque_signs_follow_the_plus_layout() {
        let tau: Vector3<f64> = mixer_torques(&[1.0, 2.0, 3.0, 0.5], &[1.0, 0.0, 0.0, 0.0], 0.2, 0.1);
        assert!((tau.x - 0.2 * 1.5).abs() < 1e-15); // left rotor stronger: roll right-hand about +x
        assert!((tau.y - 0.2 * 2.0).abs() < 1e-15); // back rotor stronger: nose down, +y
        assert!((tau.z - 0.1).abs() < 1e-15); // clockwise rotor 1: reaction about +z
    }
}
