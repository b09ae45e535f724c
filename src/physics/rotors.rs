//! Rotors: motor lag and thrust (seed 000, "Actuation"); where they sit: [`super::layout`].

use crate::model::Real;

/// First-order motor lag towards the saturated command:
/// w_dot = (clamp(w_cmd, w_min, w_max) - w) / tau_motor.
#[inline]
pub fn motor_speed_derivative<T: Real>(w: T, w_cmd: T, w_min: T, w_max: T, tau_motor: T) -> T {
    let target = w_cmd.max(w_min).min(w_max);
    (target - w) / tau_motor
}

/// Rotor thrust T_i = k_f w_i^2 (seed 000), scaled by the aerodynamic `thrust_factor`.
#[inline]
pub fn rotor_thrust<T: Real>(w: T, k_f: T, thrust_factor: T) -> T {
    k_f * w * w * thrust_factor
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lag_saturates_the_command() {
        assert_eq!(motor_speed_derivative(100.0, 5000.0, 0.0, 1000.0, 0.5), 1800.0);
        assert_eq!(motor_speed_derivative(100.0, -50.0, 0.0, 1000.0, 0.5), -200.0);
    }
}
