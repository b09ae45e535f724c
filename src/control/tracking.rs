//! The tracking interface: what a tracking law is given (the vehicle state and a reference)
//! and what it returns (a wrench for the allocation). Seed 000's cascade
//! ([`super::cascade::Cascade`]) is the first member; the guidance (reference and safety
//! stages, [`super::follow`]) drives any member the same way.
//!
//! A law is split at the horizontal acceleration it commands, because that is where the
//! safety filter acts ([`super::safety`]): `acceleration` is the outer loop, `wrench` turns
//! a (possibly filtered) acceleration into thrust and torques.

use nalgebra::{Quaternion, Vector3};

use crate::model::Real;

/// The vehicle state a law reads (world ENU position and velocity, body-to-world attitude,
/// body FLU rates).
#[derive(Clone, Copy, Debug)]
pub struct VehicleState<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub attitude: Quaternion<T>,
    pub rates: Vector3<T>,
}

/// What to track: a position and its derivatives up to the jerk (world ENU; zero where
/// unknown), a heading and its rate and acceleration, a horizontal shift of the position error
/// (seed 000's reference modulation by the avoidance field, added after the error bound), and
/// the estimated external wrench a law cancels (seed 001's f_e hat, tau_e hat, from
/// [`super::wrench_estimator`]).
///
/// Seed 000's cascade reads the position, the x and y of the velocity and of the acceleration
/// (a feed-forward), the shift, the yaw and its rate, and the compensation; seed 001's laws ([`super::geometric`],
/// [`super::hierarchical`], [`super::passivity`]) read every field.
#[derive(Clone, Copy, Debug)]
pub struct Reference<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub acceleration: Vector3<T>,
    pub jerk: Vector3<T>,
    pub shift: [T; 2],
    pub yaw: T,
    pub yaw_rate: T,
    pub yaw_acceleration: T,
    /// The external wrench to cancel; `None` is no compensation, and gives the same result as
    /// an estimate of zero.
    pub compensation: Option<ExternalWrench<T>>,
}

/// An external wrench on the vehicle: a world-frame force [N] and a body-frame torque [N m]
/// (the frames of the Quadrotor plant's `force_ext` and `torque_ext` inputs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalWrench<T> {
    pub force: Vector3<T>,
    pub torque: Vector3<T>,
}

impl<T: Real> ExternalWrench<T> {
    /// No wrench.
    pub fn zero() -> Self {
        Self {
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
        }
    }
}

impl<T: Real> Reference<T> {
    /// The wrench to cancel: the compensation, or zero.
    pub fn compensation_or_zero(&self) -> ExternalWrench<T> {
        self.compensation.unwrap_or_else(ExternalWrench::zero)
    }
}

pub use crate::physics::vehicle::Wrench;

/// What a law reports beside its wrench.
#[derive(Clone, Copy, Debug)]
pub struct Tracked<T> {
    pub wrench: Wrench<T>,
    pub roll_des: T,
    pub pitch_des: T,
    pub yaw_des: T,
    /// The thrust before the rotor range limited it.
    pub thrust_unclamped: T,
    /// The time derivatives of the law's own states (the cascade's altitude integral, the
    /// ASMC's bound estimates; zero in the slots a law does not use).
    pub state_rates: LawStates<T>,
}

/// The most continuous states a law keeps (seed 003's ASMC: six bound estimates).
pub const LAW_STATES: usize = 6;

/// A law's own continuous states, or their rates; a law with fewer uses the first slots.
pub type LawStates<T> = [T; LAW_STATES];

/// No states, or no rates.
pub fn no_law_states<T: Real>() -> LawStates<T> {
    [T::zero(); LAW_STATES]
}

/// A tracking law, split at the commanded horizontal acceleration.
pub trait TrackingLaw<T: Real> {
    /// The outer loop: the world-frame horizontal acceleration [m/s^2] the law commands
    /// (`states` are the law's own states).
    fn acceleration(&self, x: &VehicleState<T>, r: &Reference<T>, states: &LawStates<T>) -> [T; 2];
    /// The rest of the law: the wrench that realizes `acceleration` (the filtered one) and
    /// holds the reference's altitude and heading. `states` are the law's own states.
    fn wrench(&self, x: &VehicleState<T>, r: &Reference<T>, acceleration: [T; 2], states: &LawStates<T>) -> Tracked<T>;
}
