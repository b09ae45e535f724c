//! Seed 000's cascade as a tracking law ("Altitude control", "Position control", "Attitude
//! control", "Heading control"): the heading-frame position PD commands a horizontal
//! acceleration; the tilt that realizes it, the altitude PID with anti-windup and the attitude
//! and yaw PDs give the wrench.

use super::airframe_model::AirframeModel;
use super::attitude::attitude_torques;
use super::avoidance::saturate;
use super::position::{collective_thrust, horizontal_acceleration, integrator_rate, tilt_for_acceleration};
use super::tracking::{LawStates, Reference, Tracked, TrackingLaw, VehicleState, Wrench, no_law_states};
use crate::math::attitude::euler_zyx;
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The cascade's gains (seed 000's loops, tuned for the Iris: docs/follow-controller.md).
    pub struct CascadeGains {
        kp_z = Variable::parameter("kp_z", 9.0, "1/s2", "Altitude P gain [m/s^2 per m]: with kd_z a 3 rad/s, 0.9-damped vertical loop").min(0.0).max(10000.0),
        ki_z = Variable::parameter("ki_z", 2.0, "1/s3", "Altitude I gain [m/s^2 per m s]: removes the hover thrust error").min(0.0).max(10000.0),
        kd_z = Variable::parameter("kd_z", 5.4, "1/s", "Altitude D gain [m/s^2 per m/s] on the vertical velocity").min(0.0).max(10000.0),
        integral_limit = Variable::parameter("integral_limit", 2.0, "m.s", "Anti-windup: bound of the altitude integral").min(0.0).max(10000.0),
        kp_xy = Variable::parameter("kp_xy", 2.25, "1/s2", "Horizontal P gain: a 1.5 rad/s outer loop, well below the attitude loop").min(0.0).max(10000.0),
        kd_xy = Variable::parameter("kd_xy", 2.7, "1/s", "Horizontal D gain on the velocity error (0.9 damping)").min(0.0).max(10000.0),
        max_tilt = Variable::parameter("max_tilt", 0.35, "rad", "Tilt limit of the desired roll and pitch (20 deg)").min(0.0).max(1.2),
        error_max = Variable::parameter("error_max", 2.0, "m", "Bound of the horizontal position error before the avoidance force is added (lets the field outweigh a distant setpoint)").min(0.001).max(1000.0),
        kp_att = Variable::parameter("kp_att", 150.0, "1/s2", "Roll/pitch P gain [rad/s^2 per rad]: a 12 rad/s inner loop").min(0.0).max(1000000.0),
        kd_att = Variable::parameter("kd_att", 20.0, "1/s", "Roll/pitch D gain on the body rate (0.8 damping)").min(0.0).max(100000.0),
        kp_yaw = Variable::parameter("kp_yaw", 9.0, "1/s2", "Yaw P gain on the wrapped heading error").min(0.0).max(1000000.0),
        kd_yaw = Variable::parameter("kd_yaw", 6.0, "1/s", "Yaw D gain on the yaw rate error").min(0.0).max(100000.0),
        yaw_accel_max = Variable::parameter("yaw_accel_max", 4.0, "1/s2", "Bound of the yaw acceleration the heading PD asks for [rad/s^2]: 4 rad/s^2 is 0.22 N.m on the Iris, a quarter of its yaw authority at hover, so a sharp turn of the heading does not run rotors at their limit").min(0.0).max(1e6),
    }
}

/// The cascade: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cascade<T> {
    pub gains: CascadeGains<T>,
    pub airframe: AirframeModel<T>,
}

/// The heading the cascade's tilt conversion works in: the ZYX yaw of the attitude.
pub fn heading<T: Real>(attitude: &nalgebra::Quaternion<T>) -> T {
    euler_zyx(attitude).z
}

impl<T: Real> TrackingLaw<T> for Cascade<T> {
    /// a = kp_xy (sat(p_ref - p, error_max) + shift) + kd_xy (v_ref - v) + a_ref, horizontal
    /// (seed 000's PD; the feed-forward a_ref is 0 in FollowController).
    fn acceleration(&self, x: &VehicleState<T>, r: &Reference<T>, _states: &LawStates<T>) -> [T; 2] {
        let raw_error = [r.position.x - x.position.x, r.position.y - x.position.y];
        let bounded = saturate(raw_error, self.gains.error_max);
        let error_xy = [bounded[0] + r.shift[0], bounded[1] + r.shift[1]];
        let error_v = [r.velocity.x - x.velocity.x, r.velocity.y - x.velocity.y];
        let feedback = horizontal_acceleration(error_xy, error_v, self.gains.kp_xy, self.gains.kd_xy);
        [feedback[0] + r.acceleration.x, feedback[1] + r.acceleration.y]
    }

    /// With a compensation (seed 001's estimated wrench), the tilt realizes the acceleration
    /// less f_e_hat / m, the altitude loop's gravity is g - f_e_hat_z / m and tau_e_hat is
    /// taken off the torque; without one the law is seed 000's, bit for bit.
    fn wrench(&self, x: &VehicleState<T>, r: &Reference<T>, acceleration: [T; 2], states: &LawStates<T>) -> Tracked<T> {
        // the law's one state: the altitude integral
        let integral = states[0];
        let mass = self.airframe.mass;
        let (acceleration, gravity) = match &r.compensation {
            Some(w) => (
                [acceleration[0] - w.force.x / mass, acceleration[1] - w.force.y / mass],
                self.airframe.g - w.force.z / mass,
            ),
            None => (acceleration, self.airframe.g),
        };
        let euler = euler_zyx(&x.attitude);
        let (roll_des, pitch_des) = tilt_for_acceleration(acceleration, euler.z, gravity, self.gains.max_tilt);
        let error_z = r.position.z - x.position.z;
        let t_rotor_max = self.airframe.k_f * self.airframe.w_max * self.airframe.w_max;
        let t_rotor_min = self.airframe.k_f * self.airframe.w_min * self.airframe.w_min;
        let limits = (T::from(4.0) * t_rotor_min, T::from(4.0) * t_rotor_max);
        let cos_tilt = euler.x.cos() * euler.y.cos();
        let unclamped = collective_thrust(
            mass,
            gravity,
            error_z,
            integral,
            -x.velocity.z,
            [self.gains.kp_z, self.gains.ki_z, self.gains.kd_z],
            cos_tilt,
            (T::from(f64::MIN), T::from(f64::MAX)),
        );
        let thrust = unclamped.max(limits.0).min(limits.1);
        let integral_rate = integrator_rate(
            error_z,
            integral,
            unclamped > limits.1,
            unclamped < limits.0,
            self.gains.integral_limit,
        );
        let torque = attitude_torques(
            &self.airframe.inertia(),
            &euler,
            &x.rates,
            (roll_des, pitch_des, r.yaw),
            r.yaw_rate,
            (self.gains.kp_att, self.gains.kd_att),
            (self.gains.kp_yaw, self.gains.kd_yaw),
            self.gains.yaw_accel_max,
        );
        let torque = match &r.compensation {
            Some(w) => torque - w.torque,
            None => torque,
        };
        Tracked {
            wrench: Wrench { thrust, torque },
            roll_des,
            pitch_des,
            yaw_des: r.yaw,
            thrust_unclamped: unclamped,
            state_rates: {
                let mut rates = no_law_states();
                rates[0] = integral_rate;
                rates
            },
        }
    }
}
