//! Seed 001's "Passivity-Based Control" on the RPY model, eq. (2), in ENU/FLU. The outer loop
//! is the PD + feed-forward mu_d = -K_d e_p_dot - K_p e_p + p_ddot_d with mu_bar = mu_d -
//! f_e_hat / m and "the same equations like in the Hierarchical Control" for u_T, phi_d and
//! theta_d ([`super::rpy_law`]). The inner (angular) loop does not cancel the model:
//!
//! - eta_dot_r = eta_dot_d - sigma e_eta, eta_ddot_r = eta_ddot_d - nu e_eta_dot,
//!   v_eta = e_eta_dot + sigma e_eta;
//! - tau^b = Q^-T (M eta_ddot_r + C eta_dot_r - tau_e_hat - D_0 v_eta - K_0 e_eta).
//!
//! With nu = sigma the closed loop is the seed's footnote 9, M v_eta_dot + (C + D_0) v_eta +
//! K_0 e_eta = 0; the seed keeps nu separate and so does this law. No integral state.

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use super::rpy_law::{EulerTracking, OuterGains, RpyLaw, rpy_tracking_law};
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The passivity-based law's gains: the seed's pbc_kp and pbc_sigma, pbc_kd, pbc_nu and D_0 retuned for GM >= 6 dB, PM >= 45 deg (docs/margins.md); D_0 per unit inertia (D_0 = J pbc_D0)
    /// because the seed's D_0 = 15 I N.m.s was set for its inertia diag(1.2416, 1.2416, 2.4832)
    /// kg.m2, 43 times the Iris's (on the Iris it would ask 260 N.m for a 20 deg yaw error).
    pub struct PassivityGains {
        pbc_kp = Variable::parameter("pbc_kp", 1.5, "1/s2", "Position gain K_p (the seed's 1.5 I)").min(0.0).max(10000.0),
        pbc_kd = Variable::parameter("pbc_kd", 2.0, "1/s", "Velocity gain K_D (0.82 damping with pbc_kp). The seed's I (0.41 damping) leaves 41.9 deg of phase margin in the position loops with the wrench estimator on (docs/margins.md)").min(0.0).max(10000.0),
        pbc_sigma = Variable::parameter("pbc_sigma", 25.0, "1/s", "Coupling sigma of eta_dot_r and v_eta (the seed's 25); K_0 = sigma D_0").min(0.0).max(10000.0),
        pbc_nu = Variable::parameter("pbc_nu", 20.0, "1/s", "Coupling nu of eta_ddot_r: the angular loop's damping is nu + D_0 and its stiffness 2 sigma D_0. The seed's 10 with its D_0 is a 25 rad/s, 0.45-damped roll loop with 24 deg of phase margin at the plant input; 20 with pbc_D0_xy = 2.5 is 11 rad/s, 1.0-damped (>= 48 deg, docs/margins.md)").min(0.0).max(10000.0),
        pbc_D0_xy = Variable::parameter("pbc_D0_xy", 2.5, "1/s", "Roll/pitch damping D_0 / J (K_0 / J = 62.5 1/s2 with pbc_sigma). The seed's 15 N.m.s/rad on its 1.2416 kg.m2 (12.1 1/s) gives 24 deg of phase margin at the plant input (docs/margins.md)").min(0.0).max(100000.0),
        pbc_D0_z = Variable::parameter("pbc_D0_z", 0.5, "1/s", "Yaw damping D_0 / J (a 5 rad/s, 2-damped yaw loop with pbc_nu and pbc_sigma). The seed's 15 N.m.s/rad on its 2.4832 kg.m2 (6.04 1/s) gives 32 deg of phase margin in yaw (docs/margins.md)").min(0.0).max(100000.0),
    }
}

/// The passivity-based law: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Passivity<T> {
    pub gains: PassivityGains<T>,
    pub airframe: AirframeModel<T>,
}

impl<T: Real> RpyLaw<T> for Passivity<T> {
    fn outer_gains(&self) -> OuterGains<T> {
        let g = &self.gains;
        OuterGains {
            kp: Vector3::repeat(g.pbc_kp),
            kd: Vector3::repeat(g.pbc_kd),
        }
    }

    /// tau^b = Q^-T (M eta_ddot_r + C eta_dot_r - D_0 v_eta - K_0 e_eta) (the compensation is
    /// subtracted by [`super::rpy_law::rpy_wrench`]).
    fn airframe(&self) -> &AirframeModel<T> {
        &self.airframe
    }

    fn inner_torque(&self, t: &EulerTracking<T>) -> Vector3<T> {
        let g = &self.gains;
        let d0 = self
            .airframe
            .inertia()
            .component_mul(&Vector3::new(g.pbc_D0_xy, g.pbc_D0_xy, g.pbc_D0_z));
        let k0 = d0 * g.pbc_sigma;
        let eta_dot_r = t.eta_d_dot - t.error * g.pbc_sigma;
        let eta_ddot_r = t.eta_d_ddot - t.error_rate * g.pbc_nu;
        let v_eta = t.error_rate + t.error * g.pbc_sigma;
        let m = &t.model;
        let generalized =
            m.mass * eta_ddot_r + m.coriolis * eta_dot_r - d0.component_mul(&v_eta) - k0.component_mul(&t.error);
        m.q_inv.transpose() * generalized
    }
}

rpy_tracking_law!(Passivity);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::law_testing::{defaults_as, law_checks};

    fn law<T: Real>() -> Passivity<T> {
        Passivity {
            gains: defaults_as(PassivityGains::rows(), PassivityGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    law_checks!(law);
}
