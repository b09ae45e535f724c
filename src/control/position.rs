//! The outer loops: altitude PID with gravity feed-forward, horizontal PD in the heading frame
//! to desired roll and pitch (seed 000, "Altitude control", "Position control").

use crate::model::Real;

/// Altitude PID with gravity feed-forward and tilt compensation (seed 000:
/// T = g + Kp e_z + Ki int e_z + Kd e_vz), in newtons:
/// T = m (g + kp e_z + ki I + kd (vz_ref - vz)) / (cos roll cos pitch), limited to [t_min, t_max].
#[allow(clippy::too_many_arguments)]
pub fn collective_thrust<T: Real>(
    mass: T,
    gravity: T,
    error_z: T,
    integral: T,
    error_vz: T,
    gains: [T; 3],
    cos_tilt: T,
    limits: (T, T),
) -> T {
    let [kp, ki, kd] = gains;
    let thrust = mass * (gravity + kp * error_z + ki * integral + kd * error_vz) / cos_tilt.max(T::from(0.2));
    thrust.max(limits.0).min(limits.1)
}

/// Anti-windup: the integrator runs on e_z, except when the thrust is saturated in the
/// direction the error pushes, and never beyond +-limit [m s].
pub fn integrator_rate<T: Real>(error_z: T, integral: T, saturated_high: bool, saturated_low: bool, limit: T) -> T {
    let pushing_up = error_z > T::zero();
    if (saturated_high && pushing_up) || (saturated_low && !pushing_up) {
        return T::zero();
    }
    if (integral >= limit && pushing_up) || (integral <= -limit && !pushing_up) {
        return T::zero();
    }
    error_z
}

/// Horizontal PD (seed 000's position control): a = kp e + kd e_dot, world frame [m/s^2].
pub fn horizontal_acceleration<T: Real>(error_xy: [T; 2], error_v_xy: [T; 2], kp: T, kd: T) -> [T; 2] {
    [
        kp * error_xy[0] + kd * error_v_xy[0],
        kp * error_xy[1] + kd * error_v_xy[1],
    ]
}

/// The tilt that realizes a horizontal acceleration, in the heading frame (the world vector
/// turned by -yaw; seed 000's e = R^T (p_t - p) without the tilt, which would mix the altitude
/// error in): theta_des = a_forward / g, phi_des = -a_left / g (small angles; positive pitch
/// tilts the thrust forward, positive roll tilts it to the right), each limited to +-max_tilt.
pub fn tilt_for_acceleration<T: Real>(acceleration: [T; 2], yaw: T, gravity: T, max_tilt: T) -> (T, T) {
    let (s, c) = (yaw.sin(), yaw.cos());
    let [ax, ay] = acceleration;
    let (forward, left) = (c * ax + s * ay, -s * ax + c * ay);
    let clamp = |v: T| v.max(-max_tilt).min(max_tilt);
    (clamp(-left / gravity), clamp(forward / gravity))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thrust_balances_gravity_and_saturates() {
        let t: f64 = collective_thrust(1.5, 9.81, 0.0, 0.0, 0.0, [9.0, 2.0, 5.4], 1.0, (0.0, 100.0));
        assert!((t - 1.5 * 9.81).abs() < 1e-12);
        let t: f64 = collective_thrust(1.5, 9.81, 0.1, 0.05, -0.2, [9.0, 2.0, 5.4], 1.0, (0.0, 100.0));
        assert!((t - 1.5 * (9.81 + 0.9 + 0.1 - 1.08)).abs() < 1e-12);
        assert_eq!(
            collective_thrust(1.5, 9.81, 100.0, 0.0, 0.0, [9.0, 2.0, 5.4], 1.0, (0.0, 20.0)),
            20.0
        );
        assert_eq!(integrator_rate(0.5, 0.0, true, false, 1.0), 0.0);
        assert_eq!(integrator_rate(-0.5, 0.0, true, false, 1.0), -0.5);
        assert_eq!(integrator_rate(0.5, 1.0, false, false, 1.0), 0.0);
    }

    fn desired_tilt(e: [f64; 2], ev: [f64; 2], yaw: f64, kp: f64, kd: f64, g: f64, max_tilt: f64) -> (f64, f64) {
        tilt_for_acceleration(horizontal_acceleration(e, ev, kp, kd), yaw, g, max_tilt)
    }

    #[test]
    fn tilt_points_the_thrust_at_the_error() {
        // facing east, setpoint 1 m north: roll to the left (negative), no pitch
        let (roll, pitch): (f64, f64) = desired_tilt([0.0, 1.0], [0.0, 0.0], 0.0, 3.0, 3.6, 9.81, 0.4);
        assert!((roll + 3.0 / 9.81).abs() < 1e-12 && pitch.abs() < 1e-12);
        // facing north, setpoint 1 m north: pitch forward
        let (roll, pitch): (f64, f64) =
            desired_tilt([0.0, 1.0], [0.0, 0.0], std::f64::consts::FRAC_PI_2, 3.0, 3.6, 9.81, 0.4);
        assert!(roll.abs() < 1e-12 && (pitch - 3.0 / 9.81).abs() < 1e-12);
        let (_, pitch): (f64, f64) = desired_tilt([100.0, 0.0], [0.0, 0.0], 0.0, 4.0, 3.6, 9.81, 0.4);
        assert_eq!(pitch, 0.4);
    }
}
