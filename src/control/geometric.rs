//! Seed 001's "Geometric Control" (Homework 3, Exercise 4: Lee, Leok and McClamroch's tracking
//! control on SE(3)) on the coordinate-free model, eq. (1), in ENU/FLU:
//!
//! - e_x = p - p_d, e_v = v - v_d; F_d = -K_x e_x - K_v e_v + m g e3 + m p_ddot_d - f_e_hat;
//! - f = F_d . R e3 (thrust), b3d = F_d / |F_d|, b1d = (cos psi_d, sin psi_d, 0),
//!   b2d = b3d x b1d / |b3d x b1d|, R_d = [b2d x b3d, b2d, b3d];
//! - e_R = 1/2 vee(R_d^T R - R^T R_d), e_Omega = Omega - R^T R_d Omega_d;
//! - tau = -K_R e_R - K_Omega e_Omega + Omega x J Omega
//!   - J (hat(Omega) R^T R_d Omega_d - R^T R_d Omega_d_dot) - tau_e_hat.
//!
//! (Lee's NED form has -m g e3 and f = -F_d . R e3; z up flips both.) F_d / m - g e3 is the
//! shared outer loop of [`super::translational`]: its horizontal part is the law's
//! `acceleration`. No integral state.

use nalgebra::{Matrix3, Vector3};

use super::airframe_model::AirframeModel;
use super::exact::{scaled_down, unit};
use super::rpy_model::skew;
use super::tracking::{LawStates, Reference, Tracked, TrackingLaw, VehicleState, Wrench, no_law_states};
use super::translational::{thrust_acceleration, virtual_input, with_horizontal};
use crate::math::attitude::rotation_matrix;
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The geometric law's gains, per unit mass (K_x = m geo_kx, K_v = m geo_kv) and per unit
    /// inertia (K_R = J geo_kR, K_Omega = J geo_kOmega), so they are closed-loop accelerations.
    pub struct GeometricGains {
        geo_kx_xy = Variable::parameter("geo_kx_xy", 2.25, "1/s2", "Horizontal position gain K_x / m. Seed: K_p = 30 N/m on 1.2 kg (25 1/s2) tilts 68 deg for a 1 m error; here the cascade's 1.5 rad/s loop").min(0.0).max(10000.0),
        geo_kx_z = Variable::parameter("geo_kx_z", 9.0, "1/s2", "Vertical position gain K_x / m. Seed: 60 N/m on 1.2 kg (50 1/s2) asks 2x the Iris's thrust for 0.5 m; here the cascade's 3 rad/s loop").min(0.0).max(10000.0),
        geo_kv_xy = Variable::parameter("geo_kv_xy", 2.7, "1/s", "Horizontal velocity gain K_v / m (0.9 damping with geo_kx_xy; seed: 4 N.s/m on 1.2 kg)").min(0.0).max(10000.0),
        geo_kv_z = Variable::parameter("geo_kv_z", 5.4, "1/s", "Vertical velocity gain K_v / m (0.9 damping with geo_kx_z; seed: 20 N.s/m on 1.2 kg)").min(0.0).max(10000.0),
        geo_kR_xy = Variable::parameter("geo_kR_xy", 40.0 / 1.2416, "1/s2", "Roll/pitch attitude gain K_R / J: the seed's K_R = 40 N.m/rad on its 1.2416 kg.m2 (a 5.7 rad/s loop)").min(0.0).max(1000000.0),
        geo_kR_z = Variable::parameter("geo_kR_z", 80.0 / 2.4832, "1/s2", "Yaw attitude gain K_R / J: the seed's 80 N.m/rad on its 2.4832 kg.m2").min(0.0).max(1000000.0),
        geo_kOmega_xy = Variable::parameter("geo_kOmega_xy", 12.0, "1/s", "Roll/pitch rate gain K_Omega / J (1.06 damping). The seed's 10 N.m.s/rad on 1.2416 kg.m2 (8.05 1/s, 0.71 damping) leaves 42.8 deg of phase margin at the plant input with the wrench estimator on; 12 gives >= 49 deg (docs/margins.md)").min(0.0).max(100000.0),
        geo_kOmega_z = Variable::parameter("geo_kOmega_z", 12.0, "1/s", "Yaw rate gain K_Omega / J. The seed's 20 N.m.s/rad on 2.4832 kg.m2 (8.05 1/s) leaves 44.2 deg of phase margin in yaw with the wrench estimator on; 12 gives >= 49 deg (docs/margins.md)").min(0.0).max(100000.0),
    }
}

/// The geometric law: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometric<T> {
    pub gains: GeometricGains<T>,
    pub airframe: AirframeModel<T>,
}

/// vee of a skew-symmetric matrix: vee(S(w)) = w.
fn vee<T: Real>(m: &Matrix3<T>) -> Vector3<T> {
    Vector3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// R_d = [b2d x b3d, b2d, b3d] with b3d along the thrust acceleration `a` (= F_d / m) and
/// b2d = b3d x b1d / |b3d x b1d|, b1d the heading (cos psi_d, sin psi_d, 0).
pub fn desired_rotation<T: Real>(a: &Vector3<T>, yaw: T) -> Matrix3<T> {
    let b3 = unit(a);
    let b1d = Vector3::new(yaw.cos(), yaw.sin(), T::zero());
    let b2 = unit(&b3.cross(&b1d));
    let b1 = b2.cross(&b3);
    Matrix3::from_columns(&[b1, b2, b3])
}

/// Omega_d and Omega_d_dot (in the desired body frame). The seed's Homework 3 takes them from
/// the planner; here they come from the reference by differential flatness (Mellinger and
/// Kumar's h_Omega): h = (j - (b3d . j) b3d) / |a| with j the reference's jerk,
/// Omega_d = (-h . b2d, h . b1d, psi_dot_d b3d_z). This is exact on the reference trajectory;
/// off it, the derivative of the feedback part of F_d (it needs the measured acceleration) is
/// left out. Omega_d_dot = (0, 0, psi_ddot_d b3d_z): its tilt part needs the snap, which the
/// reference does not carry, and is neglected.
pub fn desired_rates<T: Real>(
    a: &Vector3<T>,
    r_d: &Matrix3<T>,
    jerk: &Vector3<T>,
    yaw_rate: T,
    yaw_acceleration: T,
) -> (Vector3<T>, Vector3<T>) {
    let (b1, b2, b3) = (r_d.column(0), r_d.column(1), r_d.column(2));
    let h = scaled_down(&(jerk - b3 * b3.dot(jerk)), a.norm());
    let omega_d = Vector3::new(-h.dot(&b2), h.dot(&b1), yaw_rate * b3.z);
    let omega_d_dot = Vector3::new(T::zero(), T::zero(), yaw_acceleration * b3.z);
    (omega_d, omega_d_dot)
}

impl<T: Real> Geometric<T> {
    fn position_gain(&self) -> Vector3<T> {
        let g = &self.gains;
        Vector3::new(g.geo_kx_xy, g.geo_kx_xy, g.geo_kx_z)
    }

    fn velocity_gain(&self) -> Vector3<T> {
        let g = &self.gains;
        Vector3::new(g.geo_kv_xy, g.geo_kv_xy, g.geo_kv_z)
    }

    /// Lee's attitude law with this law's gains, less the estimated torque.
    fn torque(
        &self,
        rotation: &Matrix3<T>,
        r_d: &Matrix3<T>,
        rates: &Vector3<T>,
        desired: (Vector3<T>, Vector3<T>),
        torque_hat: &Vector3<T>,
    ) -> Vector3<T> {
        let g = &self.gains;
        let gains = (
            Vector3::new(g.geo_kR_xy, g.geo_kR_xy, g.geo_kR_z),
            Vector3::new(g.geo_kOmega_xy, g.geo_kOmega_xy, g.geo_kOmega_z),
        );
        so3_torque(&self.airframe.inertia(), gains, rotation, r_d, rates, desired) - torque_hat
    }
}

/// Lee's attitude law on SO(3): tau = -K_R e_R - K_Omega e_Omega + Omega x J Omega -
/// J (hat(Omega) R^T R_d Omega_d - R^T R_d Omega_d_dot), with e_R = 1/2 vee(R_d^T R - R^T R_d)
/// and e_Omega = Omega - R^T R_d Omega_d; the gains per unit inertia (K_R = J k_R,
/// K_Omega = J k_Omega), `desired` = (Omega_d, Omega_d_dot) in the desired body frame.
pub fn so3_torque<T: Real>(
    inertia: &Vector3<T>,
    gains: (Vector3<T>, Vector3<T>),
    rotation: &Matrix3<T>,
    r_d: &Matrix3<T>,
    rates: &Vector3<T>,
    desired: (Vector3<T>, Vector3<T>),
) -> Vector3<T> {
    let k_r = inertia.component_mul(&gains.0);
    let k_omega = inertia.component_mul(&gains.1);
    let e_r = attitude_error(rotation, r_d);
    let relative = rotation.transpose() * r_d;
    let (omega_d, omega_d_dot) = desired;
    let omega_d_body = relative * omega_d;
    let e_omega = rates - omega_d_body;
    let feedforward = skew(rates) * omega_d_body - relative * omega_d_dot;
    -k_r.component_mul(&e_r) - k_omega.component_mul(&e_omega) + rates.cross(&inertia.component_mul(rates))
        - inertia.component_mul(&feedforward)
}

/// e_R = 1/2 vee(R_d^T R - R^T R_d), Lee's attitude error.
pub fn attitude_error<T: Real>(rotation: &Matrix3<T>, r_d: &Matrix3<T>) -> Vector3<T> {
    vee(&(r_d.transpose() * rotation - rotation.transpose() * r_d)) * T::from(0.5)
}

/// The ZYX Euler angles (roll, pitch, yaw) of a rotation matrix.
fn euler_of<T: Real>(r: &Matrix3<T>) -> Vector3<T> {
    let sin_pitch = (-r[(2, 0)]).max(-T::one()).min(T::one());
    Vector3::new(r[(2, 1)].atan2(r[(2, 2)]), sin_pitch.asin(), r[(1, 0)].atan2(r[(0, 0)]))
}

impl<T: Real> TrackingLaw<T> for Geometric<T> {
    /// The horizontal part of F_d / m - g e3 without the compensation: -K_x e_x - K_v e_v
    /// + m p_ddot_d, per unit mass (the acceleration the compensated vehicle gets).
    fn acceleration(&self, x: &VehicleState<T>, r: &Reference<T>, _states: &LawStates<T>) -> [T; 2] {
        let mu = virtual_input(x, r, &self.position_gain(), &self.velocity_gain());
        [mu.x, mu.y]
    }

    fn wrench(
        &self,
        x: &VehicleState<T>,
        r: &Reference<T>,
        acceleration: [T; 2],
        _states: &LawStates<T>,
    ) -> Tracked<T> {
        let mass = self.airframe.mass;
        let compensation = r.compensation_or_zero();
        let mu = with_horizontal(
            acceleration,
            &virtual_input(x, r, &self.position_gain(), &self.velocity_gain()),
        );
        let a = thrust_acceleration(&mu, &compensation.force, mass, self.airframe.g);
        let rotation = rotation_matrix(&x.attitude);
        let thrust = mass * a.dot(&rotation.column(2));
        let r_d = desired_rotation(&a, r.yaw);
        let desired = desired_rates(&a, &r_d, &r.jerk, r.yaw_rate, r.yaw_acceleration);
        let torque = self.torque(&rotation, &r_d, &x.rates, desired, &compensation.torque);
        let euler_d = euler_of(&r_d);
        Tracked {
            wrench: Wrench { thrust, torque },
            roll_des: euler_d.x,
            pitch_des: euler_d.y,
            yaw_des: euler_d.z,
            thrust_unclamped: thrust,
            state_rates: no_law_states(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::law_testing::{defaults_as, law_checks};

    fn law<T: Real>() -> Geometric<T> {
        Geometric {
            gains: defaults_as(GeometricGains::rows(), GeometricGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    law_checks!(law);
}
