//! Seed 003's "Tilting UAV control with Holocopter approach" for the fully actuated
//! [`crate::physics::tilting`] airframe: a virtual wrench v = (f^b, tau^b), then the seed's
//! pseudo-inverse allocation u' = B^+ v, then rotor speeds and tilts.
//!
//! - Position: f^b = R^T (m (p_ddot_d - k_p e_p - k_v e_v + g e3) - f_e_hat), e_p = p - p_d
//!   (k_p = K_p / m, k_v = K_v / m: closed-loop accelerations).
//! - Attitude: the full reference R_d = R(phi_d, theta_d, psi_d) (the mission's roll and pitch,
//!   not derived from the thrust), omega_d = Q(eta_d) eta_dot_d,
//!   omega_dot_d = Q eta_ddot_d + Q_dot eta_dot_d, and Lee's law on SO(3)
//!   ([`super::geometric::so3_torque`]: the seed's e_R, e_omega).
//! - Allocation: u' = B^+ v with B the exact effectiveness of the rotors' force components
//!   ([`crate::physics::tilting::effectiveness_of`]); rotor i's speed w_i = sqrt(|f_i| / k_f) and
//!   tilt alpha_i = atan2(lateral, f_iz) (the seed's u_omega and alpha_i).
//! - Saturation: each rotor's tilt is clamped to [-tilt_max, tilt_max] and its speed to
//!   [w_min, w_max], rotor by rotor (no redistribution); a rotor asked for a force with no
//!   upward part (which no tilt within +-90 deg gives) idles at w_min, untilted; `saturated`
//!   reports any of these.
//!
//! The departure from the seed: its law inverts the dynamics at the jerk level
//! ([u_nu; u_alpha] = A^+ (v - b)), commanding the rates of the squared rotor speeds and of the
//! tilts as if the actuators followed them exactly. Here the rotors have motor lag and the tilts
//! a servo, so the law works at the acceleration level, as the seed's NMPC does, and leaves the
//! actuators to track the allocated speeds and tilts. Its jerk-level gains (k_pl, k_vl, k_al)
//! have no counterpart.

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::geometric::{attitude_error, so3_torque};
use super::rpy_model::{q_dot, q_matrix};
use crate::math::attitude::{quaternion_from_euler, rotation_matrix};
use crate::model::{Real, Variable};
use crate::physics::tilting::{ROTORS, effectiveness_of};

crate::parameter_set! {
    /// The holocopter law's gains: the position loop per axis (closed-loop accelerations) and
    /// the attitude loop per unit inertia.
    pub struct HolocopterGains {
        holo_kp_xy = Variable::parameter("holo_kp_xy", 9.0, "1/s2", "Horizontal position gain K_p / m (a 3 rad/s loop: translation needs no tilt of the body here)").min(0.0).max(10000.0),
        holo_kp_z = Variable::parameter("holo_kp_z", 9.0, "1/s2", "Vertical position gain K_p / m").min(0.0).max(10000.0),
        holo_kv_xy = Variable::parameter("holo_kv_xy", 5.4, "1/s", "Horizontal velocity gain K_v / m (0.9 damping)").min(0.0).max(10000.0),
        holo_kv_z = Variable::parameter("holo_kv_z", 5.4, "1/s", "Vertical velocity gain K_v / m (0.9 damping)").min(0.0).max(10000.0),
        holo_kR_xy = Variable::parameter("holo_kR_xy", 144.0, "1/s2", "Roll/pitch attitude gain K_R / J (a 12 rad/s loop)").min(0.0).max(1000000.0),
        holo_kR_z = Variable::parameter("holo_kR_z", 36.0, "1/s2", "Yaw attitude gain K_R / J (6 rad/s)").min(0.0).max(1000000.0),
        holo_kOmega_xy = Variable::parameter("holo_kOmega_xy", 21.6, "1/s", "Roll/pitch rate gain K_Omega / J (0.9 damping)").min(0.0).max(100000.0),
        holo_kOmega_z = Variable::parameter("holo_kOmega_z", 10.8, "1/s", "Yaw rate gain K_Omega / J (0.9 damping)").min(0.0).max(100000.0),
    }
}

/// What the law knows of the airframe.
#[derive(Clone, Copy, Debug)]
pub struct TiltingModel<T> {
    pub mass: T,
    pub gravity: T,
    pub inertia: Vector3<T>,
    pub arm_length: T,
    pub k_f: T,
    pub k_m: T,
    pub w_min: T,
    pub w_max: T,
    pub tilt_max: T,
    pub rotor_1_clockwise: bool,
}

/// The vehicle state the law reads.
#[derive(Clone, Copy, Debug)]
pub struct TiltingVehicle<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub attitude: nalgebra::Quaternion<T>,
    pub rates: Vector3<T>,
}

/// The reference: position and its derivatives (world ENU), the ZYX attitude (roll, pitch,
/// yaw) with its rates and accelerations.
#[derive(Clone, Copy, Debug)]
pub struct TiltingReference<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub acceleration: Vector3<T>,
    pub eta: Vector3<T>,
    pub eta_dot: Vector3<T>,
    pub eta_ddot: Vector3<T>,
}

/// What the law commands.
#[derive(Clone, Copy, Debug)]
pub struct Allocated<T> {
    /// The virtual wrench, body frame [N], [N m].
    pub force: Vector3<T>,
    pub torque: Vector3<T>,
    pub rotor_speeds: [T; ROTORS],
    pub tilts: [T; ROTORS],
    /// A rotor's speed or tilt was clamped.
    pub saturated: bool,
    /// e_R [1] (sin of the attitude error's angle, along its axis).
    pub attitude_error: Vector3<T>,
}

/// The law.
#[derive(Clone, Copy, Debug)]
pub struct Holocopter<T> {
    pub gains: HolocopterGains<T>,
    pub model: TiltingModel<T>,
}

impl<T: Real> Holocopter<T> {
    /// The virtual wrench and its allocation; `force_hat` is an estimated external world force
    /// to cancel (zero without an estimator).
    pub fn command(&self, x: &TiltingVehicle<T>, r: &TiltingReference<T>, force_hat: &Vector3<T>) -> Allocated<T> {
        let g = &self.gains;
        let m = &self.model;
        let rotation = rotation_matrix(&x.attitude);
        let kp = Vector3::new(g.holo_kp_xy, g.holo_kp_xy, g.holo_kp_z);
        let kv = Vector3::new(g.holo_kv_xy, g.holo_kv_xy, g.holo_kv_z);
        let a = r.acceleration
            - kp.component_mul(&(x.position - r.position))
            - kv.component_mul(&(x.velocity - r.velocity));
        let world = (a + Vector3::new(T::zero(), T::zero(), m.gravity)) * m.mass - force_hat;
        let force = rotation.transpose() * world;
        let q_d = quaternion_from_euler(r.eta.x, r.eta.y, r.eta.z);
        let r_d: Matrix3<T> = rotation_matrix(&q_d);
        let q = q_matrix(&r.eta);
        let omega_d = q * r.eta_dot;
        let omega_d_dot = q * r.eta_ddot + q_dot(&r.eta, &r.eta_dot) * r.eta_dot;
        let gains = (
            Vector3::new(g.holo_kR_xy, g.holo_kR_xy, g.holo_kR_z),
            Vector3::new(g.holo_kOmega_xy, g.holo_kOmega_xy, g.holo_kOmega_z),
        );
        let torque = so3_torque(&m.inertia, gains, &rotation, &r_d, &x.rates, (omega_d, omega_d_dot));
        let (rotor_speeds, tilts, saturated) = allocate(m, &force, &torque);
        Allocated {
            force,
            torque,
            rotor_speeds,
            tilts,
            saturated,
            attitude_error: attitude_error(&rotation, &r_d),
        }
    }
}

/// u' = B^+ v = B^T (B B^T)^-1 v, then each rotor's speed and tilt, clamped (the flag says so).
pub fn allocate<T: Real>(
    m: &TiltingModel<T>,
    force: &Vector3<T>,
    torque: &Vector3<T>,
) -> ([T; ROTORS], [T; ROTORS], bool) {
    let b: SMatrix<T, 6, 8> = effectiveness_of(m.arm_length, m.k_m / m.k_f, m.rotor_1_clockwise);
    let v = SMatrix::<T, 6, 1>::from_fn(|i, _| if i < 3 { force[i] } else { torque[i - 3] });
    let gram = b * b.transpose();
    let Some(inverse) = gram.try_inverse() else {
        return ([m.w_min; ROTORS], [T::zero(); ROTORS], true);
    };
    let u = b.transpose() * (inverse * v);
    let mut saturated = false;
    let speeds_tilts: [(T, T); ROTORS] = std::array::from_fn(|i| {
        let (lateral, vertical) = (u[2 * i], u[2 * i + 1]);
        if vertical <= T::zero() {
            // no upward part: no tilt can give it (and atan2, sqrt have no derivative at 0)
            saturated = true;
            return (m.w_min, T::zero());
        }
        // rotors 1, 2 lean toward +x with alpha > 0, rotors 3, 4 toward -y
        let lean = if i < 2 { lateral } else { -lateral };
        let magnitude = (lateral * lateral + vertical * vertical).sqrt();
        let tilt = lean.atan2(vertical);
        let speed = (magnitude / m.k_f).sqrt();
        let clamped_tilt = tilt.max(-m.tilt_max).min(m.tilt_max);
        let clamped_speed = speed.max(m.w_min).min(m.w_max);
        if clamped_tilt != tilt || clamped_speed != speed {
            saturated = true;
        }
        (clamped_speed, clamped_tilt)
    });
    (speeds_tilts.map(|(w, _)| w), speeds_tilts.map(|(_, a)| a), saturated)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::tilting::{TiltingParams, rotor_wrench};

    fn model() -> TiltingModel<f64> {
        TiltingModel {
            mass: 1.5,
            gravity: 9.81,
            inertia: Vector3::new(0.029, 0.029, 0.055),
            arm_length: 0.255,
            k_f: 5.84e-6,
            k_m: 0.06 * 5.84e-6,
            w_min: 0.0,
            w_max: 1100.0,
            tilt_max: 0.8,
            rotor_1_clockwise: true,
        }
    }

    /// Inside the limits the allocated speeds and tilts give back the wrench asked for (the
    /// pseudo-inverse of a full-rank B is a right inverse; rounding 1e-9 N).
    #[test]
    fn the_allocation_realizes_the_wrench() {
        let m = model();
        for (force, torque) in [
            (Vector3::new(0.0, 0.0, 14.7), Vector3::zeros()),
            (Vector3::new(2.0, -1.5, 14.0), Vector3::new(0.05, -0.08, 0.03)),
        ] {
            let (w, alpha, saturated) = allocate(&m, &force, &torque);
            assert!(!saturated);
            let p = TiltingParams {
                mass: m.mass,
                inertia: m.inertia,
                arm_length: m.arm_length,
                k_f: m.k_f,
                k_m: m.k_m,
                tau_motor: 0.01,
                w_min: m.w_min,
                w_max: m.w_max,
                tau_servo: 0.03,
                tilt_rate_max: 10.0,
                tilt_max: m.tilt_max,
                drag: Vector3::zeros(),
                rotational_drag: Vector3::zeros(),
                gravity: m.gravity,
                rotor_1_clockwise: m.rotor_1_clockwise,
                k_norm: 1.0,
            };
            let (f, t) = rotor_wrench(&p, &w, &alpha);
            assert!((f - force).norm() < 1e-9 && (t - torque).norm() < 1e-9, "{f} {t}");
        }
    }

    #[test]
    fn a_wrench_beyond_the_rotors_is_clamped_and_flagged() {
        let m = model();
        let (w, alpha, saturated) = allocate(&m, &Vector3::new(30.0, 0.0, 5.0), &Vector3::zeros());
        assert!(saturated);
        assert!(alpha.iter().all(|a| a.abs() <= m.tilt_max) && w.iter().all(|w| *w <= m.w_max));
    }

    #[test]
    fn a_rotor_asked_to_push_down_idles_untilted() {
        let m = model();
        let (w, alpha, saturated) = allocate(&m, &Vector3::new(0.0, 0.0, -5.0), &Vector3::zeros());
        assert!(saturated && w == [m.w_min; ROTORS] && alpha == [0.0; ROTORS]);
    }
}
