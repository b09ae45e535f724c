//! The virtual setpoint behind the person (seed 000, "Target kinematics and follow strategy").

use nalgebra::Vector3;

use crate::model::Real;

/// p_sp = p_t - follow_dist (cos yaw_t, sin yaw_t) + lateral_offset (-sin yaw_t, cos yaw_t),
/// z_sp = z_t + desired altitude (above the person's ground).
pub fn virtual_setpoint<T: Real>(
    person: &Vector3<T>,
    person_yaw: T,
    follow_dist: T,
    lateral_offset: T,
    altitude: T,
) -> Vector3<T> {
    let (s, c) = (person_yaw.sin(), person_yaw.cos());
    Vector3::new(
        person.x - follow_dist * c - lateral_offset * s,
        person.y - follow_dist * s + lateral_offset * c,
        person.z + altitude,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn behind_and_beside_the_person() {
        let p = virtual_setpoint(&Vector3::new(2.0, 3.0, 0.0), std::f64::consts::FRAC_PI_2, 1.2, 0.5, 1.5);
        // facing north: 1.2 m behind is south, 0.5 m lateral (left) is west
        assert!((p - Vector3::new(1.5, 1.8, 1.5)).norm() < 1e-12, "{p}");
    }
}
