//! Division as num-dual computes it: a dual quotient's value is a * (1 / b), one rounding more
//! than f64's a / b. Seed 001's laws divide through these, so their f64 evaluation and the real
//! part of their dual evaluation agree bit for bit (the FMU's directional derivatives evaluate
//! the same equations in dual numbers).

use nalgebra::Vector3;

use crate::model::Real;

/// a / b, as a * (1 / b).
#[inline]
pub fn quotient<T: Real>(a: T, b: T) -> T {
    a * b.recip()
}

/// v / s, as v * (1 / s).
#[inline]
pub fn scaled_down<T: Real>(v: &Vector3<T>, s: T) -> Vector3<T> {
    v * s.recip()
}

/// v / |v|, as v * (1 / |v|).
#[inline]
pub fn unit<T: Real>(v: &Vector3<T>) -> Vector3<T> {
    scaled_down(v, v.norm())
}
