//! Seed 001's RPY dynamic model, eq. (2) ("RPY Dynamic Model"):
//! M(eta) eta_ddot = -C(eta, eta_dot) eta_dot + Q^T(eta) tau^b + tau_e, with omega^b = Q eta_dot,
//! M = Q^T I_b Q and C = Q^T S(Q eta_dot) I_b Q + Q^T I_b Q_dot (footnotes 2 and 3).
//!
//! The ZYX relation between Euler rates and body rates is the same in the seed's NED/FRD
//! frames and in our ENU/FLU ones (R = Rz(psi) Ry(theta) Rx(phi) in both), so Q is the seed's.
//! It is singular at theta = +-pi/2, as the seed says.

use nalgebra::{Matrix3, Vector3};

use super::exact::quotient;
use crate::model::Real;

/// Q(eta) of footnote 3: omega^b = Q eta_dot.
pub fn q_matrix<T: Real>(eta: &Vector3<T>) -> Matrix3<T> {
    let (sp, cp) = (eta.x.sin(), eta.x.cos());
    let (st, ct) = (eta.y.sin(), eta.y.cos());
    let (zero, one) = (T::zero(), T::one());
    Matrix3::new(one, zero, -st, zero, cp, ct * sp, zero, -sp, ct * cp)
}

/// Q^-1(eta) in closed form: eta_dot = Q^-1 omega^b (the ZYX kinematics
/// phi_dot = p + (q s_phi + r c_phi) t_theta, theta_dot = q c_phi - r s_phi,
/// psi_dot = (q s_phi + r c_phi) / c_theta).
pub fn q_inverse<T: Real>(eta: &Vector3<T>) -> Matrix3<T> {
    let (sp, cp) = (eta.x.sin(), eta.x.cos());
    let (st, ct) = (eta.y.sin(), eta.y.cos());
    let (zero, one) = (T::zero(), T::one());
    let tt = quotient(st, ct);
    Matrix3::new(
        one,
        sp * tt,
        cp * tt,
        zero,
        cp,
        -sp,
        zero,
        quotient(sp, ct),
        quotient(cp, ct),
    )
}

/// dQ/dt along eta_dot.
pub fn q_dot<T: Real>(eta: &Vector3<T>, eta_dot: &Vector3<T>) -> Matrix3<T> {
    let (sp, cp) = (eta.x.sin(), eta.x.cos());
    let (st, ct) = (eta.y.sin(), eta.y.cos());
    let (dp, dt) = (eta_dot.x, eta_dot.y);
    let zero = T::zero();
    Matrix3::new(
        zero,
        zero,
        -ct * dt,
        zero,
        -sp * dp,
        -st * sp * dt + ct * cp * dp,
        zero,
        -cp * dp,
        -st * cp * dt - ct * sp * dp,
    )
}

/// The skew-symmetric S(w): S(w) v = w x v.
pub fn skew<T: Real>(w: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    Matrix3::new(zero, -w.z, w.y, w.z, zero, -w.x, -w.y, w.x, zero)
}

/// The model's matrices at (eta, eta_dot) for the diagonal inertia I_b.
#[derive(Clone, Copy, Debug)]
pub struct RpyModel<T: Real> {
    pub q: Matrix3<T>,
    /// Q^-1 (so Q^-T = q_inv^T).
    pub q_inv: Matrix3<T>,
    /// M(eta) = Q^T I_b Q.
    pub mass: Matrix3<T>,
    /// C(eta, eta_dot) = Q^T S(Q eta_dot) I_b Q + Q^T I_b Q_dot.
    pub coriolis: Matrix3<T>,
}

impl<T: Real> RpyModel<T> {
    /// The matrices of eq. (2) at the Euler angles `eta` and their rates `eta_dot`.
    pub fn at(inertia: &Vector3<T>, eta: &Vector3<T>, eta_dot: &Vector3<T>) -> Self {
        let q = q_matrix(eta);
        let i_b = Matrix3::from_diagonal(inertia);
        let q_t = q.transpose();
        Self {
            q,
            q_inv: q_inverse(eta),
            mass: q_t * i_b * q,
            coriolis: q_t * skew(&(q * eta_dot)) * i_b * q + q_t * i_b * q_dot(eta, eta_dot),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The model must agree with Euler's equation in body rates: for any torque,
    /// M eta_ddot + C eta_dot = Q^T tau with eta_ddot = Q^-1 (omega_dot - Q_dot eta_dot).
    /// Tolerance 1e-12: a handful of well-conditioned 3x3 products away from the singularity.
    #[test]
    fn rpy_model_matches_euler_equation_in_body_rates() {
        let inertia = Vector3::new(0.029125, 0.029125, 0.055225);
        let eta = Vector3::new(0.3, -0.4, 1.2);
        let omega = Vector3::new(0.7, -0.5, 0.9);
        let tau = Vector3::new(0.1, -0.2, 0.05);
        let eta_dot = q_inverse(&eta) * omega;
        assert!((q_matrix(&eta) * q_inverse(&eta) - Matrix3::identity()).norm() < 1e-14);
        let omega_dot = crate::physics::rigid_body::angular_acceleration(&inertia, &omega, &tau);
        let eta_ddot = q_inverse(&eta) * (omega_dot - q_dot(&eta, &eta_dot) * eta_dot);
        let model = RpyModel::at(&inertia, &eta, &eta_dot);
        let residual = model.mass * eta_ddot + model.coriolis * eta_dot - model.q.transpose() * tau;
        assert!(residual.norm() < 1e-12, "{residual}");
        // (dM/dt - C) eta_dot = Q_dot^T I omega - Q^T (omega x I omega), the momentum rate the
        // estimator uses, with dM/dt by central difference (h = 1e-6: error ~1e-10)
        let h = 1e-6;
        let m_at = |e: &Vector3<f64>| RpyModel::at(&inertia, e, &eta_dot).mass;
        let m_dot = (m_at(&(eta + eta_dot * h)) - m_at(&(eta - eta_dot * h))) / (2.0 * h);
        let spin = inertia.component_mul(&omega);
        let expected = q_dot(&eta, &eta_dot).transpose() * spin - model.q.transpose() * omega.cross(&spin);
        assert!(((m_dot - model.coriolis) * eta_dot - expected).norm() < 1e-8);
        // and it is not C^T eta_dot: the seed's footnote-2 C lacks the skew-symmetry property
        assert!((model.coriolis.transpose() * eta_dot - expected).norm() > 1e-4);
    }
}
