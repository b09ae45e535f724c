//! Seed 002's follower law (section 3) on one drone's tracking interface, in ENU/FLU:
//!
//! - the position loop, section 3.1 with a_i0 = 1: U^P = p_ddot_d - Gamma_1 P_tilde -
//!   Gamma_2 V_tilde, with T_i and phi_d, theta_d from U^P and psi_d
//!   ([`super::translational`]). The seed's consensus sum over neighbours and the repulsion F_i
//!   are the formation's: it passes them in the reference acceleration, so that the law here is
//!   the seed's U^P exactly. The feed-forward p_ddot_d is an addition (the seed's U^P omits it;
//!   without it a moving leader leaves an error Gamma_1^-1 p_ddot_d);
//! - the attitude loop, section 3.2: Omega_d = Theta_dot_d - K_Theta E_Theta,
//!   E_Omega = Theta_dot - Omega_d, and U^Theta = G^-1 (-K_Omega E_Omega - E_Theta - F + Omega_dot_d),
//!   on the RPY model, eq. (2) of seed 001 ([`super::rpy_model`]): with the Euler-angle
//!   dynamics made Theta_ddot = tau_tilde by feedback linearization, the law is
//!   tau_tilde = Omega_dot_d - K_Omega E_Omega - E_Theta, and the error dynamics
//!   E_Theta_dot = E_Omega - K_Theta E_Theta, E_Omega_dot = -E_Theta - K_Omega E_Omega.
//!   The seed's -D_hat is the family's compensation: the extended state observer
//!   ([`super::eso`]) or the wrench estimator gives the torque, which
//!   [`super::rpy_law::rpy_wrench`] subtracts.
//!
//! Omega_dot_d = Theta_ddot_d - K_Theta (Theta_dot - Theta_dot_d), with Theta_ddot_d's roll and
//! pitch parts neglected, as in the family's other Euler-angle laws.

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use super::rpy_law::{EulerTracking, OuterGains, RpyLaw, rpy_tracking_law};
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The law's gains, diagonal: per axis x, y equal and z, and roll, pitch equal and yaw.
    /// The seed's (section 4's table) are Gamma_1 = 5, Gamma_2 = 1, K_Theta = 100 and
    /// K_Omega = 5 on every axis, for a plant without actuator lag: here the position loop has
    /// the family's 1.5 and 3 rad/s at 0.9 damping (the seed's is damped 0.22), and the attitude
    /// loop's equivalent PD (K_Theta K_Omega + 1, K_Theta + K_Omega) is the hierarchical law's
    /// (the seed's has a 105 1/s rate gain, a crossover the 2 ms sample and the motor lag
    /// leave no phase margin at).
    pub struct BacksteppingGains {
        bs_gamma1_xy = Variable::parameter("bs_gamma1_xy", 2.25, "1/s2", "Horizontal position gain of Gamma_1 (seed 002: 5)").min(0.0).max(10000.0),
        bs_gamma1_z = Variable::parameter("bs_gamma1_z", 9.0, "1/s2", "Vertical position gain of Gamma_1 (seed 002: 5)").min(0.0).max(10000.0),
        bs_gamma2_xy = Variable::parameter("bs_gamma2_xy", 2.7, "1/s", "Horizontal velocity gain of Gamma_2 (seed 002: 1, damping 0.22 with Gamma_1 = 5; here 0.9)").min(0.0).max(10000.0),
        bs_gamma2_z = Variable::parameter("bs_gamma2_z", 5.4, "1/s", "Vertical velocity gain of Gamma_2 (seed 002: 1)").min(0.0).max(10000.0),
        bs_k_theta_rp = Variable::parameter("bs_k_theta_rp", 12.0, "1/s", "Roll/pitch gain K_Theta of the virtual rate Omega_d = Theta_dot_d - K_Theta E_Theta (seed 002: 100); the error's poles are the roots of s^2 + (K_Theta + K_Omega) s + K_Theta K_Omega + 1: -12 +- 1i here, -5 and -100 at the seed's").min(0.0).max(100000.0),
        bs_k_omega_rp = Variable::parameter("bs_k_omega_rp", 12.0, "1/s", "Roll/pitch rate gain K_Omega (seed 002: 5)").min(0.0).max(100000.0),
        bs_k_theta_yaw = Variable::parameter("bs_k_theta_yaw", 14.0, "1/s", "Yaw gain K_Theta (seed 002: 100); with bs_k_omega_yaw the equivalent PD is 15 1/s2, 15 1/s, the family's yaw loop").min(0.0).max(100000.0),
        bs_k_omega_yaw = Variable::parameter("bs_k_omega_yaw", 1.0, "1/s", "Yaw rate gain K_Omega (seed 002: 5)").min(0.0).max(100000.0),
    }
}

/// Seed 002's follower law: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Backstepping<T> {
    pub gains: BacksteppingGains<T>,
    pub airframe: AirframeModel<T>,
}

impl<T: Real> RpyLaw<T> for Backstepping<T> {
    fn outer_gains(&self) -> OuterGains<T> {
        let g = &self.gains;
        OuterGains {
            kp: Vector3::new(g.bs_gamma1_xy, g.bs_gamma1_xy, g.bs_gamma1_z),
            kd: Vector3::new(g.bs_gamma2_xy, g.bs_gamma2_xy, g.bs_gamma2_z),
        }
    }

    fn airframe(&self) -> &AirframeModel<T> {
        &self.airframe
    }

    /// tau^b = I_b Q tau_tilde + Q^-T C eta_dot (the -F of the seed), with
    /// tau_tilde = Omega_dot_d - K_Omega E_Omega - E_Theta.
    fn inner_torque(&self, t: &EulerTracking<T>) -> Vector3<T> {
        let g = &self.gains;
        let k_theta = Vector3::new(g.bs_k_theta_rp, g.bs_k_theta_rp, g.bs_k_theta_yaw);
        let k_omega = Vector3::new(g.bs_k_omega_rp, g.bs_k_omega_rp, g.bs_k_omega_yaw);
        // E_Omega = Theta_dot - (Theta_dot_d - K_Theta E_Theta)
        let e_omega = t.error_rate + k_theta.component_mul(&t.error);
        let omega_d_dot = t.eta_d_ddot - k_theta.component_mul(&t.error_rate);
        let tau_tilde = omega_d_dot - k_omega.component_mul(&e_omega) - t.error;
        t.linearizing_torque(&self.airframe.inertia(), &tau_tilde)
    }
}

rpy_tracking_law!(Backstepping);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::law_testing::{defaults_as, law_checks};

    fn law<T: Real>() -> Backstepping<T> {
        Backstepping {
            gains: defaults_as(BacksteppingGains::rows(), BacksteppingGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    law_checks!(law);
}
