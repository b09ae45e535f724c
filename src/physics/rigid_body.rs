//! Newton-Euler rigid-body dynamics (seed 000, "System model").

use nalgebra::{Matrix3, Vector3};

use crate::model::Real;

/// Translational dynamics in the world frame: m p_ddot = T R e3 + F + m g, g = (0, 0, -g).
/// `force` is the sum of every other world-frame force (drag, external).
#[inline]
pub fn linear_acceleration<T: Real>(
    mass: T,
    gravity: T,
    rotation: &Matrix3<T>,
    thrust: T,
    force: &Vector3<T>,
) -> Vector3<T> {
    let thrust_world = rotation.column(2) * thrust;
    (thrust_world + force) / mass - Vector3::new(T::zero(), T::zero(), gravity)
}

/// Euler's rotation equation with a diagonal inertia J: J w_dot = tau - w x (J w).
#[inline]
pub fn angular_acceleration<T: Real>(inertia: &Vector3<T>, body_rates: &Vector3<T>, torque: &Vector3<T>) -> Vector3<T> {
    let momentum = inertia.component_mul(body_rates);
    (torque - body_rates.cross(&momentum)).component_div(inertia)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_hover_balances_gravity() {
        let a = linear_acceleration(2.0, 9.81, &Matrix3::identity(), 2.0 * 9.81, &Vector3::zeros());
        assert!(a.norm() < 1e-15);
    }

    #[test]
    fn symmetric_body_spinning_about_z_has_no_gyroscopic_torque() {
        let a = angular_acceleration(
            &Vector3::new(1.0, 1.0, 2.0),
            &Vector3::new(0.0, 0.0, 5.0),
            &Vector3::zeros(),
        );
        assert!(a.norm() < 1e-15);
    }
}
