//! Seed 000's cascade as a tracking law ("Altitude control", "Position control", "Attitude
//! control", "Heading control"): the heading-frame position PD commands a horizontal
//! acceleration; the tilt that realizes it, the altitude PID with anti-windup and the attitude
//! and yaw PDs give the wrench.

use nalgebra::Vector3;

use super::attitude::attitude_torques;
use super::avoidance::saturate;
use super::position::{collective_thrust, horizontal_acceleration, integrator_rate, tilt_for_acceleration};
use super::tracking::{Reference, Tracked, TrackingLaw, VehicleState, Wrench};
use crate::math::attitude::euler_zyx;
use crate::model::Real;

/// The cascade's gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug)]
pub struct Cascade<T> {
    pub kp_z: T,
    pub ki_z: T,
    pub kd_z: T,
    pub integral_limit: T,
    pub kp_xy: T,
    pub kd_xy: T,
    pub max_tilt: T,
    pub error_max: T,
    pub kp_att: T,
    pub kd_att: T,
    pub kp_yaw: T,
    pub kd_yaw: T,
    /// The bound of the yaw acceleration the heading PD asks for [rad/s^2].
    pub yaw_accel_max: T,
    pub mass: T,
    pub gravity: T,
    pub inertia: Vector3<T>,
    pub k_f: T,
    pub w_min: T,
    pub w_max: T,
}

/// The heading the cascade's tilt conversion works in: the ZYX yaw of the attitude.
pub fn heading<T: Real>(attitude: &nalgebra::Quaternion<T>) -> T {
    euler_zyx(attitude).z
}

impl<T: Real> TrackingLaw<T> for Cascade<T> {
    /// a = kp_xy (sat(p_ref - p, error_max) + shift) + kd_xy (v_ref - v), horizontal.
    fn acceleration(&self, x: &VehicleState<T>, r: &Reference<T>) -> [T; 2] {
        let raw_error = [r.position.x - x.position.x, r.position.y - x.position.y];
        let bounded = saturate(raw_error, self.error_max);
        let error_xy = [bounded[0] + r.shift[0], bounded[1] + r.shift[1]];
        let error_v = [r.velocity[0] - x.velocity.x, r.velocity[1] - x.velocity.y];
        horizontal_acceleration(error_xy, error_v, self.kp_xy, self.kd_xy)
    }

    fn wrench(&self, x: &VehicleState<T>, r: &Reference<T>, acceleration: [T; 2], integral: T) -> Tracked<T> {
        let euler = euler_zyx(&x.attitude);
        let (roll_des, pitch_des) = tilt_for_acceleration(acceleration, euler.z, self.gravity, self.max_tilt);
        let error_z = r.position.z - x.position.z;
        let t_rotor_max = self.k_f * self.w_max * self.w_max;
        let t_rotor_min = self.k_f * self.w_min * self.w_min;
        let limits = (T::from(4.0) * t_rotor_min, T::from(4.0) * t_rotor_max);
        let cos_tilt = euler.x.cos() * euler.y.cos();
        let unclamped = collective_thrust(
            self.mass,
            self.gravity,
            error_z,
            integral,
            -x.velocity.z,
            [self.kp_z, self.ki_z, self.kd_z],
            cos_tilt,
            (T::from(f64::MIN), T::from(f64::MAX)),
        );
        let thrust = unclamped.max(limits.0).min(limits.1);
        let integral_rate = integrator_rate(
            error_z,
            integral,
            unclamped > limits.1,
            unclamped < limits.0,
            self.integral_limit,
        );
        let torque = attitude_torques(
            &self.inertia,
            &euler,
            &x.rates,
            (roll_des, pitch_des, r.yaw),
            r.yaw_rate,
            (self.kp_att, self.kd_att),
            (self.kp_yaw, self.kd_yaw),
            self.yaw_accel_max,
        );
        Tracked {
            wrench: Wrench { thrust, torque },
            roll_des,
            pitch_des,
            yaw_des: r.yaw,
            thrust_unclamped: unclamped,
            integral_rate,
        }
    }
}
