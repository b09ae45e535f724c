//! Air drag and the ground and ceiling effects (seed 001, "Ground Effect and Ceiling Effect").

use nalgebra::{Matrix3, Vector3};

use crate::model::Real;

/// Linear drag against the air-relative velocity, diagonal in the body frame:
/// F = -R D R^T (v - v_wind), D = diag(drag) [N s/m].
#[inline]
pub fn body_drag_force<T: Real>(
    rotation: &Matrix3<T>,
    velocity: &Vector3<T>,
    wind: &Vector3<T>,
    drag: &Vector3<T>,
) -> Vector3<T> {
    let air_body = rotation.transpose() * (velocity - wind);
    -(rotation * air_body.component_mul(drag))
}

/// Multirotor ground effect (seed 001, after Sanchez-Cuevas et al. 2017):
/// T_IGE / T_OGE = 1 / (1 - (rho/4z)^2 - z rho^2 / sqrt((d^2 + 4z^2)^3)
///                  - z rho^2 / (2 sqrt((2d^2 + 4z^2)^3))),
/// rho the rotor radius, d the rotor spacing, z the height above the ground. The height is
/// floored at rho (where the single-rotor term is already 1/16) so the factor stays finite
/// and positive when the vehicle sits on the ground.
#[inline]
pub fn ground_effect_factor<T: Real>(height: T, rotor_radius: T, rotor_spacing: T) -> T {
    let z = height.max(rotor_radius);
    let rho2 = rotor_radius * rotor_radius;
    let d2 = rotor_spacing * rotor_spacing;
    let four_z2 = T::from(4.0) * z * z;
    let single = (rotor_radius / (T::from(4.0) * z)).powi(2);
    let pow_three_halves = |a: T| a * a.sqrt();
    let neighbours = z * rho2 / pow_three_halves(d2 + four_z2);
    let diagonal = z * rho2 / (T::from(2.0) * pow_three_halves(T::from(2.0) * d2 + four_z2));
    T::one() / (T::one() - single - neighbours - diagonal)
}

/// Ceiling effect (seed 001, after Sanchez-Cuevas, Heredia, Ollero 2017, k1 = 6.924,
/// k2 = 3.782): T_ICE / T_OCE = 1 / (1 - (1/k1) (rho / (z + k2))^2), z the distance from the
/// rotor plane to the ceiling (floored at 0).
#[inline]
pub fn ceiling_effect_factor<T: Real>(distance: T, rotor_radius: T, k1: T, k2: T) -> T {
    let z = distance.max(T::zero());
    T::one() / (T::one() - (rotor_radius / (z + k2)).powi(2) / k1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ground_effect_grows_near_the_ground_and_fades_with_height() {
        let (rho, d) = (0.15, 0.2);
        let low = ground_effect_factor(0.2, rho, d);
        let high = ground_effect_factor(3.0, rho, d);
        assert!(low > 1.05, "{low}");
        assert!(high > 1.0 && high < 1.001, "{high}");
        assert!(ground_effect_factor(-1.0_f64, rho, d).is_finite());
    }

    #[test]
    fn ceiling_effect_is_strongest_at_contact() {
        let at = ceiling_effect_factor(0.0, 0.15, 6.924, 3.782);
        let far = ceiling_effect_factor(5.0, 0.15, 6.924, 3.782);
        assert!(at > far && far > 1.0);
    }

    #[test]
    fn drag_opposes_air_relative_velocity() {
        let r = Matrix3::identity();
        let f = body_drag_force(
            &r,
            &Vector3::new(2.0, 0.0, 0.0),
            &Vector3::new(1.0, 0.0, 0.0),
            &Vector3::new(0.5, 0.5, 0.5),
        );
        assert!((f - Vector3::new(-0.5, 0.0, 0.0)).norm() < 1e-15);
    }
}
