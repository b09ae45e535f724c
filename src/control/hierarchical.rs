//! Seed 001's "Hierarchical Control" on the RPY model, eq. (2), in ENU/FLU: the outer loop
//! mu_d = -K_p [e_p; e_p_dot] + p_ddot_d, mu_bar = mu_d - f_e_hat / m, u_T = m |mu_bar + g e3|
//! and phi_d, theta_d from mu_bar and psi_d ([`super::translational`]); the inner loop is the
//! feedback linearization of the angular part,
//! tau^b = I_b Q tau_tilde + Q^-T C eta_dot - Q^-T tau_e_hat, with the virtual input
//! tau_tilde = -K_e [e_eta; e_eta_dot] + eta_ddot_d, so that eta_ddot = tau_tilde.
//! No integral state (the seed's footnote 7 says practice needs one; the estimator's
//! compensation takes its place for constant disturbances).

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use super::rpy_law::{EulerTracking, OuterGains, RpyLaw, rpy_tracking_law};
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The hierarchical law's gains: K_p = [kp I, kd I] of the outer loop and K_e of the
    /// inner one (closed-loop accelerations: eta_ddot = tau_tilde).
    pub struct HierarchicalGains {
        hier_kp_xy = Variable::parameter("hier_kp_xy", 2.25, "1/s2", "Horizontal position gain of K_p. Seed: 10 1/s2 with 0.7 1/s is 0.11 damping and tilts 45 deg for a 1 m error; here the cascade's 1.5 rad/s loop").min(0.0).max(10000.0),
        hier_kp_z = Variable::parameter("hier_kp_z", 9.0, "1/s2", "Vertical position gain of K_p (seed: 10; here the cascade's 3 rad/s loop)").min(0.0).max(10000.0),
        hier_kd_xy = Variable::parameter("hier_kd_xy", 2.7, "1/s", "Horizontal velocity gain of K_p (seed: 0.7; here 0.9 damping with hier_kp_xy)").min(0.0).max(10000.0),
        hier_kd_z = Variable::parameter("hier_kd_z", 5.4, "1/s", "Vertical velocity gain of K_p (seed: 0.7; here 0.9 damping with hier_kp_z)").min(0.0).max(10000.0),
        hier_ke_rp = Variable::parameter("hier_ke_rp", 144.0, "1/s2", "Roll/pitch angle gain of K_e. Seed: K_e = [15 I, 15 I] has a 1.1 rad/s pole, slower than the position loop it must outrun; here a 12 rad/s loop").min(0.0).max(1000000.0),
        hier_ked_rp = Variable::parameter("hier_ked_rp", 21.6, "1/s", "Roll/pitch rate gain of K_e (0.9 damping with hier_ke_rp)").min(0.0).max(100000.0),
        hier_ke_yaw = Variable::parameter("hier_ke_yaw", 15.0, "1/s2", "Yaw angle gain of K_e (the seed's 15)").min(0.0).max(1000000.0),
        hier_ked_yaw = Variable::parameter("hier_ked_yaw", 15.0, "1/s", "Yaw rate gain of K_e (the seed's 15)").min(0.0).max(100000.0),
    }
}

/// The hierarchical law: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hierarchical<T> {
    pub gains: HierarchicalGains<T>,
    pub airframe: AirframeModel<T>,
}

impl<T: Real> RpyLaw<T> for Hierarchical<T> {
    fn outer_gains(&self) -> OuterGains<T> {
        let g = &self.gains;
        OuterGains {
            kp: Vector3::new(g.hier_kp_xy, g.hier_kp_xy, g.hier_kp_z),
            kd: Vector3::new(g.hier_kd_xy, g.hier_kd_xy, g.hier_kd_z),
        }
    }

    /// tau^b = I_b Q tau_tilde + Q^-T C eta_dot (the compensation is subtracted by
    /// [`super::rpy_law::rpy_wrench`]), tau_tilde = -K_e [e_eta; e_eta_dot] + eta_ddot_d.
    fn airframe(&self) -> &AirframeModel<T> {
        &self.airframe
    }

    fn inner_torque(&self, t: &EulerTracking<T>) -> Vector3<T> {
        let g = &self.gains;
        let kp = Vector3::new(g.hier_ke_rp, g.hier_ke_rp, g.hier_ke_yaw);
        let kd = Vector3::new(g.hier_ked_rp, g.hier_ked_rp, g.hier_ked_yaw);
        let tau_tilde = t.eta_d_ddot - kp.component_mul(&t.error) - kd.component_mul(&t.error_rate);
        t.linearizing_torque(&self.airframe.inertia(), &tau_tilde)
    }
}

rpy_tracking_law!(Hierarchical);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::law_testing::{defaults_as, law_checks};

    fn law<T: Real>() -> Hierarchical<T> {
        Hierarchical {
            gains: defaults_as(HierarchicalGains::rows(), HierarchicalGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    law_checks!(law);
}
