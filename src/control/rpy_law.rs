//! What seed 001's hierarchical and passivity-based laws share ("Hierarchical Control",
//! "Passivity-Based Control": "the same equations like in the Hierarchical Control"): the
//! outer PD + feed-forward mu_d ([`super::translational`]), mu_bar = mu_d - f_e_hat / m, the
//! thrust u_T and eta_d from it, and the Euler-angle errors e_eta = eta_b - eta_b,d and
//! e_eta_dot = eta_b_dot - eta_b,d_dot the inner loops act on, on the RPY model, eq. (2).
//! Only the inner loop's torque differs between the two laws.

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use super::attitude::wrap_angle;
use super::rpy_model::{RpyModel, q_inverse};
use super::tracking::{Reference, Tracked, VehicleState, Wrench};
use super::translational::{thrust_acceleration, tilt_reference, virtual_input, with_horizontal};
use crate::math::attitude::euler_zyx;
use crate::model::Real;

/// The inner loop's inputs: the RPY model at the measured attitude and the errors.
#[derive(Clone, Copy, Debug)]
pub struct EulerTracking<T: Real> {
    pub model: RpyModel<T>,
    /// eta_b_dot = Q^-1 omega^b, from the measured body rates.
    pub eta_dot: Vector3<T>,
    /// e_eta = eta_b - eta_b,d, the yaw error wrapped the short way round.
    pub error: Vector3<T>,
    /// e_eta_dot = eta_b_dot - eta_b,d_dot.
    pub error_rate: Vector3<T>,
    pub eta_d_dot: Vector3<T>,
    /// eta_b,d_ddot = (0, 0, psi_ddot_d): the roll and pitch parts need the reference's snap,
    /// which it does not carry, and are neglected (the seed differentiates numerically).
    pub eta_d_ddot: Vector3<T>,
}

impl<T: Real> EulerTracking<T> {
    /// The body torque that makes the Euler-angle dynamics eta_ddot = `tau_tilde` (the
    /// feedback linearization of eq. (2)): tau^b = I_b Q tau_tilde + Q^-T C eta_dot.
    pub fn linearizing_torque(&self, inertia: &Vector3<T>, tau_tilde: &Vector3<T>) -> Vector3<T> {
        let m = &self.model;
        inertia.component_mul(&(m.q * tau_tilde)) + m.q_inv.transpose() * (m.coriolis * self.eta_dot)
    }
}

/// The outer loop's gains (diagonal, per axis x, y, z) [1/s^2], [1/s].
#[derive(Clone, Copy, Debug)]
pub struct OuterGains<T> {
    pub kp: Vector3<T>,
    pub kd: Vector3<T>,
}

/// The horizontal part of mu_d (the law's `acceleration`, before the compensation).
pub fn outer_acceleration<T: Real>(x: &VehicleState<T>, r: &Reference<T>, gains: &OuterGains<T>) -> [T; 2] {
    let mu = virtual_input(x, r, &gains.kp, &gains.kd);
    [mu.x, mu.y]
}

/// The law's wrench: u_T from mu_bar (horizontal part `acceleration`), and the body torque
/// `inner` computes from the Euler-angle errors, less the estimated body torque
/// (the seed's -Q^-T tau_e_hat with tau_e_hat = Q^T tau_hat^b, the generalized torque of a
/// body-frame external torque).
pub fn rpy_wrench<T: Real>(
    x: &VehicleState<T>,
    r: &Reference<T>,
    acceleration: [T; 2],
    gains: &OuterGains<T>,
    airframe: &AirframeModel<T>,
    inner: impl Fn(&EulerTracking<T>) -> Vector3<T>,
) -> Tracked<T> {
    let compensation = r.compensation_or_zero();
    let mu = with_horizontal(acceleration, &virtual_input(x, r, &gains.kp, &gains.kd));
    let a = thrust_acceleration(&mu, &compensation.force, airframe.mass, airframe.g);
    let tilt = tilt_reference(&a, airframe.mass, r.yaw, r.yaw_rate, &r.jerk);
    let eta = euler_zyx(&x.attitude);
    let eta_dot = q_inverse(&eta) * x.rates;
    let error = Vector3::new(eta.x - tilt.eta.x, eta.y - tilt.eta.y, wrap_angle(eta.z - tilt.eta.z));
    let tracking = EulerTracking {
        model: RpyModel::at(&airframe.inertia(), &eta, &eta_dot),
        eta_dot,
        error,
        error_rate: eta_dot - tilt.eta_dot,
        eta_d_dot: tilt.eta_dot,
        eta_d_ddot: Vector3::new(T::zero(), T::zero(), r.yaw_acceleration),
    };
    let torque = inner(&tracking) - compensation.torque;
    Tracked {
        wrench: Wrench {
            thrust: tilt.thrust,
            torque,
        },
        roll_des: tilt.eta.x,
        pitch_des: tilt.eta.y,
        yaw_des: tilt.eta.z,
        thrust_unclamped: tilt.thrust,
        state_rates: super::tracking::no_law_states(),
    }
}

/// A law on the RPY model: the shared outer loop and its own inner (angular) loop. Such a law
/// is made a [`super::tracking::TrackingLaw`] by [`rpy_tracking_law!`]: `acceleration` is the
/// horizontal part of mu_d, `wrench` is [`rpy_wrench`] with the law's inner loop.
pub trait RpyLaw<T: Real> {
    /// K_p and K_d of mu_d, per axis.
    fn outer_gains(&self) -> OuterGains<T>;
    /// The airframe constants (m, g, I_b).
    fn airframe(&self) -> &AirframeModel<T>;
    /// The body torque of the inner loop, before the compensation.
    fn inner_torque(&self, tracking: &EulerTracking<T>) -> Vector3<T>;
}

/// `impl TrackingLaw<T> for $law<T>` through its [`RpyLaw`] (a blanket impl would overlap the
/// cascade's).
macro_rules! rpy_tracking_law {
    ($law:ident) => {
        impl<T: $crate::model::Real> $crate::control::tracking::TrackingLaw<T> for $law<T> {
            /// The horizontal part of mu_d.
            fn acceleration(
                &self,
                x: &$crate::control::tracking::VehicleState<T>,
                r: &$crate::control::tracking::Reference<T>,
                _states: &$crate::control::tracking::LawStates<T>,
            ) -> [T; 2] {
                $crate::control::rpy_law::outer_acceleration(x, r, &self.outer_gains())
            }

            fn wrench(
                &self,
                x: &$crate::control::tracking::VehicleState<T>,
                r: &$crate::control::tracking::Reference<T>,
                acceleration: [T; 2],
                _states: &$crate::control::tracking::LawStates<T>,
            ) -> $crate::control::tracking::Tracked<T> {
                $crate::control::rpy_law::rpy_wrench(x, r, acceleration, &self.outer_gains(), self.airframe(), |t| {
                    self.inner_torque(t)
                })
            }
        }
    };
}
pub(crate) use rpy_tracking_law;
