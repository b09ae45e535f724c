//! Ground contact on the plane z = 0 (issue 15): a vehicle on the ground rests there, level,
//! while the net force would not lift it, and lifts off when its free vertical acceleration
//! is positive. In Model Exchange a landing and a takeoff are state events (the sign change
//! of [`contact_indicator`]); in Co-Simulation they are checked after each integrator step.

use nalgebra::{Quaternion, Vector3};

use super::quadrotor::QuadrotorState;
use crate::math::attitude::euler_zyx;
use crate::model::Real;

/// The event indicator: the height z in flight, the free vertical acceleration [m/s^2] on the
/// ground (negative while the ground holds the vehicle).
pub fn contact_indicator<T: Real>(on_ground: bool, z: T, free_vertical_acceleration: T) -> T {
    if on_ground { free_vertical_acceleration } else { z }
}

/// On the ground the rigid body does not move: position, velocity, attitude and body rates
/// hold (the rotor speeds keep their lag).
pub fn hold_on_ground<T: Real>(derivative: &mut QuadrotorState<T>) {
    derivative.position = Vector3::zeros();
    derivative.velocity = Vector3::zeros();
    derivative.attitude = Quaternion::new(T::zero(), T::zero(), T::zero(), T::zero());
    derivative.body_rates = Vector3::zeros();
}

/// True when a vehicle in flight touches down: below the ground, or on it and not rising.
pub fn touches_down(z: f64, vz: f64) -> bool {
    z < 0.0 || (z <= 0.0 && vz <= 0.0)
}

/// The state right after a touchdown: on z = 0, at rest, level with its heading kept.
pub fn touchdown(x: &QuadrotorState<f64>) -> QuadrotorState<f64> {
    let yaw = euler_zyx(&x.attitude).z;
    QuadrotorState {
        position: Vector3::new(x.position.x, x.position.y, 0.0),
        velocity: Vector3::zeros(),
        attitude: Quaternion::new((0.5 * yaw).cos(), 0.0, 0.0, (0.5 * yaw).sin()),
        body_rates: Vector3::zeros(),
        rotor_speeds: x.rotor_speeds,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_touchdown_levels_the_vehicle_and_keeps_its_heading() {
        let tilted = crate::math::attitude::quaternion_from_euler(0.2, -0.1, 1.0);
        let x = QuadrotorState {
            position: Vector3::new(1.0, 2.0, -1e-4),
            velocity: Vector3::new(0.5, 0.0, -1.0),
            attitude: tilted,
            body_rates: Vector3::new(0.1, 0.2, 0.3),
            rotor_speeds: [1.0, 2.0, 3.0, 4.0],
        };
        assert!(touches_down(x.position.z, x.velocity.z));
        assert!(!touches_down(0.0, 0.1) && !touches_down(1e-9, -1.0));
        let after = touchdown(&x);
        let e = euler_zyx(&after.attitude);
        assert_eq!(
            (after.position.z, after.velocity, after.body_rates),
            (0.0, Vector3::zeros(), Vector3::zeros())
        );
        assert!(e.x.abs() < 1e-15 && e.y.abs() < 1e-15 && (e.z - euler_zyx(&tilted).z).abs() < 1e-12);
        assert_eq!(after.rotor_speeds, x.rotor_speeds);
    }
}
