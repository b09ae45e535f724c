//! The one place where nalgebra (our math) meets glam (parry3d-f64 0.31's math).

use nalgebra::Vector3;
use parry3d_f64::math::Vector;

/// nalgebra -> parry.
pub fn to_parry(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// parry -> nalgebra.
pub fn from_parry(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}
