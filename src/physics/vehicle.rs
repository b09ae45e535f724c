//! What a vehicle's actuators do to its body, both ways: `forward` (actuator values to the
//! body wrench: the plant) and `allocate` (a commanded wrench to actuator commands within
//! their limits: the mixer), with the table the docs print. One implementation per airframe
//! kind, so its geometry is written once: [`RotorCraft`] (four fixed rotors in the "+" or "x"
//! layout, [`super::layout`]); a tilting airframe is the next.

use nalgebra::Vector3;

use super::layout::RotorLayout;
use super::mixer::mix;
use super::rotors::rotor_thrust;
use crate::model::Real;

/// Collective thrust along body z [N] and body torques (FLU) [N m].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench<T> {
    pub thrust: T,
    pub torque: Vector3<T>,
}

/// Actuator commands for a wrench, and whether a limit cut any part of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation<A> {
    pub commands: A,
    pub saturated: bool,
}

/// A vehicle's actuation: forward and inverse, over the same geometry.
pub trait Vehicle<T: Real> {
    /// The actuator values (four rotor speeds [rad/s] for a [`RotorCraft`]).
    type Actuators;

    /// The body wrench the actuators produce.
    fn forward(&self, actuators: &Self::Actuators) -> Wrench<T>;

    /// Actuator commands that produce `wrench`, or the nearest the limits allow.
    fn allocate(&self, wrench: &Wrench<T>) -> Allocation<Self::Actuators>;

    /// The actuator table of docs/conventions.md (a test holds the file to it).
    fn actuator_table() -> String;
}

/// Four fixed rotors: thrust T_i = k_f w_i^2 (times `thrust_factor`, the ground and ceiling
/// effect), drag torque k_m w_i^2 about the spin axis, at `arm_length` in the layout's places.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorCraft<T> {
    pub rotors: RotorLayout,
    pub arm_length: T,
    pub k_f: T,
    pub k_m: T,
    /// Rotor speed limits (w_min, w_max) [rad/s].
    pub speed_limits: (T, T),
    /// The aerodynamic thrust factor (1 out of ground and ceiling effect).
    pub thrust_factor: T,
}

impl<T: Real> Vehicle<T> for RotorCraft<T> {
    type Actuators = [T; 4];

    /// T = sum T_i, tau = sum r_i x (0, 0, T_i) + sum s_i k_m w_i^2 z (seed 000, "Actuation").
    #[inline]
    fn forward(&self, speeds: &[T; 4]) -> Wrench<T> {
        let thrusts = speeds.map(|w| rotor_thrust(w, self.k_f, self.thrust_factor));
        Wrench {
            thrust: thrusts[0] + thrusts[1] + thrusts[2] + thrusts[3],
            torque: self.rotors.torques(&thrusts, speeds, self.arm_length, self.k_m),
        }
    }

    /// Seed 000's priority mixer ([`mix`]), the inverse of `forward` inside the limits.
    fn allocate(&self, wrench: &Wrench<T>) -> Allocation<[T; 4]> {
        let mixed = mix(
            self.rotors,
            wrench.thrust,
            [wrench.torque.x, wrench.torque.y, wrench.torque.z],
            self.arm_length,
            self.k_f,
            self.k_m,
            self.speed_limits,
        );
        Allocation {
            commands: mixed.speeds,
            saturated: mixed.saturated,
        }
    }

    fn actuator_table() -> String {
        RotorLayout::markdown_table()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocate_inverts_forward_inside_the_limits_for_every_layout() {
        for rotors in RotorLayout::ALL {
            let craft: RotorCraft<f64> = RotorCraft {
                rotors,
                arm_length: 0.255,
                k_f: 5.84e-6,
                k_m: 3.504e-7,
                speed_limits: (0.0, 1100.0),
                thrust_factor: 1.0,
            };
            let wanted = Wrench {
                thrust: 16.0,
                torque: Vector3::new(0.3, -0.2, 0.05),
            };
            let allocation = craft.allocate(&wanted);
            assert!(!allocation.saturated);
            let got = craft.forward(&allocation.commands);
            assert!((got.thrust - wanted.thrust).abs() < 1e-12);
            assert!((got.torque - wanted.torque).norm() < 1e-12, "{rotors:?}: {got:?}");
        }
    }
}
