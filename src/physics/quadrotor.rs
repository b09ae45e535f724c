//! The quadrotor plant: rotors + aerodynamics + rigid body, assembled into one derivative
//! function used by the `Quadrotor` FMU (and later by the closed-loop FMU).

use nalgebra::{Quaternion, Vector3};

use super::aerodynamics::{body_drag_force, ceiling_effect_factor, ground_effect_factor};
use super::layout::RotorLayout;
use super::rigid_body::{angular_acceleration, linear_acceleration};
use super::rotors::motor_speed_derivative;
use super::vehicle::{RotorCraft, Vehicle, Wrench};
use crate::math::attitude::{quaternion_derivative, rotation_matrix};
use crate::model::Real;

/// Plant parameters (see [`super::airframe::Airframe`] for units and sources).
#[derive(Clone, Copy, Debug)]
pub struct QuadrotorParams<T> {
    pub mass: T,
    pub inertia: Vector3<T>,
    pub arm_length: T,
    /// Where the rotors sit and which way they spin.
    pub rotors: RotorLayout,
    pub k_f: T,
    pub k_m: T,
    pub tau_motor: T,
    pub w_min: T,
    pub w_max: T,
    pub drag: Vector3<T>,
    pub gravity: T,
    pub ground_effect: bool,
    pub ceiling_effect: bool,
    pub rotor_radius: T,
    pub rotor_spacing: T,
    pub ceiling_height: T,
    pub ceiling_k1: T,
    pub ceiling_k2: T,
    /// Gain of the quaternion norm stabilization [1/s].
    pub k_norm: T,
}

/// The continuous state: position, velocity (world), attitude, body rates (FLU), rotor speeds.
#[derive(Clone, Copy, Debug)]
pub struct QuadrotorState<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub attitude: Quaternion<T>,
    pub body_rates: Vector3<T>,
    pub rotor_speeds: [T; 4],
}

/// Inputs: rotor speed commands [rad/s], external force (world) [N] and torque (body) [N m],
/// wind velocity (world) [m/s].
#[derive(Clone, Copy, Debug)]
pub struct QuadrotorInputs<T> {
    pub rotor_speed_cmd: [T; 4],
    pub force_ext: Vector3<T>,
    pub torque_ext: Vector3<T>,
    pub wind: Vector3<T>,
}

/// Everything the right-hand side produces: the state derivative and the total thrust.
#[derive(Clone, Copy, Debug)]
pub struct QuadrotorResponse<T> {
    pub derivative: QuadrotorState<T>,
    /// Total rotor thrust including ground/ceiling effect [N].
    pub thrust: T,
}

impl<T: Real> QuadrotorParams<T> {
    /// The plant's four rotors, their thrust scaled by `thrust_factor` (ground and ceiling effect).
    #[inline]
    pub fn rotor_craft(&self, thrust_factor: T) -> RotorCraft<T> {
        RotorCraft {
            rotors: self.rotors,
            arm_length: self.arm_length,
            k_f: self.k_f,
            k_m: self.k_m,
            speed_limits: (self.w_min, self.w_max),
            thrust_factor,
        }
    }
}

/// The aerodynamic thrust factor at height `z` (1 when both effects are off).
#[inline]
fn thrust_factor<T: Real>(p: &QuadrotorParams<T>, z: T) -> T {
    let mut factor = T::one();
    if p.ground_effect {
        factor *= ground_effect_factor(z, p.rotor_radius, p.rotor_spacing);
    }
    if p.ceiling_effect {
        factor *= ceiling_effect_factor(p.ceiling_height - z, p.rotor_radius, p.ceiling_k1, p.ceiling_k2);
    }
    factor
}

/// The plant's right-hand side.
#[inline(always)]
pub fn quadrotor_response<T: Real>(
    p: &QuadrotorParams<T>,
    x: &QuadrotorState<T>,
    u: &QuadrotorInputs<T>,
) -> QuadrotorResponse<T> {
    let rotation = rotation_matrix(&x.attitude);
    let factor = thrust_factor(p, x.position.z);
    let Wrench { thrust, torque } = p.rotor_craft(factor).forward(&x.rotor_speeds);
    let torque = torque + u.torque_ext;
    let force = body_drag_force(&rotation, &x.velocity, &u.wind, &p.drag) + u.force_ext;
    let mut rotor_speeds = x.rotor_speeds;
    for (i, w_dot) in rotor_speeds.iter_mut().enumerate() {
        *w_dot = motor_speed_derivative(x.rotor_speeds[i], u.rotor_speed_cmd[i], p.w_min, p.w_max, p.tau_motor);
    }
    QuadrotorResponse {
        derivative: QuadrotorState {
            position: x.velocity,
            velocity: linear_acceleration(p.mass, p.gravity, &rotation, thrust, &force),
            attitude: quaternion_derivative(&x.attitude, &x.body_rates, p.k_norm),
            body_rates: angular_acceleration(&p.inertia, &x.body_rates, &torque),
            rotor_speeds,
        },
        thrust,
    }
}
