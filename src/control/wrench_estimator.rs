//! Seed 001's "Estimator": the momentum-based external-wrench estimator of order r (Ruggiero,
//! Cacace, Sadeghian and Lippiello, ICRA 2014, the seed's ref. [6]; as in the seed's Homework 3
//! code) on the RPY model, eq. (2), in ENU:
//!
//! - generalized momentum q = [m p_dot; M(eta) eta_dot], whose rate is
//!   q_dot = [u_T R e3 - m g e3; (M_dot - C) eta_dot + Q^T tau^b] + [f_e; tau_e], with
//!   tau_e = Q^T tau_e^b the generalized external torque. The seed writes C^T eta_dot for
//!   (M_dot - C) eta_dot, which holds when M_dot - 2C is skew-symmetric; its footnote-2 C is
//!   not (the two differ by Q^T (omega x I_b omega), a gyroscopic bias in the estimate), so
//!   this uses (M_dot - C) eta_dot = Q_dot^T I_b omega - Q^T (omega x I_b omega), exact;
//! - gamma_1 = K_1 (q - integral_0^t (wrench_hat + modelled q_dot)),
//!   gamma_j = K_j integral_0^t (gamma_(j-1) - wrench_hat), j = 2..r, wrench_hat = gamma_r;
//! - so that wrench_hat = G(s) wrench with G(s) = c0^r / (s + c0)^r; the K_j follow from the
//!   coefficients of (s + c0)^r = s^r + c_(r-1) s^(r-1) + .. + c_0 as K_r = c_(r-1) and
//!   K_j = c_(j-1) / (K_(j+1) .. K_r). The seed uses r = 2, c0 = 10 (K_1 = 5, K_2 = 20) for
//!   the whole wrench; here the torque rows have their own pole (`est_c0_torque`), the seed's
//!   10 except in CascadeTracker, where it is 7, a departure from the seed: at 10 the torque
//!   estimate, half a decade below the cascade's 20 rad/s attitude crossover, cut its phase
//!   margin to 43.0 deg. (Slower for every law, it let the seed's 0.8 N m yaw disturbance
//!   saturate the hierarchical law.)
//!
//! As a dynamic block its continuous states are the momentum integral (6) and gamma_2..gamma_r
//! (6 each); [`WrenchEstimator::derivatives`] is their right-hand side, pure and generic over
//! [`Real`], and [`WrenchEstimator::estimate`] reads the wrench from them. Whatever the model
//! leaves out (the plant's drag, a wrong mass) is estimated as part of the external wrench.

use nalgebra::{Matrix3, Vector3, Vector6};

use super::airframe_model::AirframeModel;
use super::exact::quotient;
use super::rpy_model::{RpyModel, q_dot, q_inverse, q_matrix};
use super::tracking::{ExternalWrench, VehicleState, Wrench};
use crate::math::attitude::{euler_zyx, rotation_matrix};
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The estimator's bandwidths: the force channel's and the torque channel's.
    pub struct EstimatorGains {
        est_c0 = Variable::parameter("est_c0", 10.0, "1/s", "Pole c0 of the force estimate's G(s) = c0^r / (s + c0)^r (the seed's 10, with k0 = c0): a constant force is estimated to 5 % in 4.74 / c0 s, 0.47 s at the default; est_c0 x sample_period must not exceed 1").min(1e-06).max(100000.0),
        est_c0_torque = Variable::parameter("est_c0_torque", 10.0, "1/s", "Pole of the torque estimate's G(s): the seed's c0 = 10 (it uses one c0 for the whole wrench), except CascadeTracker's 7, which keeps its attitude loops' phase margin >= 45 deg (43.0 deg at 10, 46.8 at 7; docs/margins.md); a constant torque is estimated to 5 % in 4.74 / est_c0_torque s; est_c0_torque x sample_period must not exceed 1").min(1e-06).max(100000.0),
    }
}

/// The seed's order r.
pub const ORDER: usize = 2;

/// The estimator's continuous states: `stages[0]` is the momentum integral
/// (integral of wrench_hat + the modelled momentum rate, started at q(0)); `stages[j]` is
/// gamma_(j+1), j = 1..r-1. Each is [force (world, N or N.s); generalized torque].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimatorStates<T> {
    pub stages: [Vector6<T>; ORDER],
}

/// The estimator: its bandwidth and the airframe model it integrates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WrenchEstimator<T> {
    pub gains: EstimatorGains<T>,
    pub airframe: AirframeModel<T>,
}

/// The vehicle state's ZYX Euler angles eta, Q(eta)^-1 and the angle rates eta_dot =
/// Q^-1 omega^b: computed once per evaluation and shared by the estimator's momentum, its
/// modelled rate and its estimate (each would otherwise recompute them).
#[derive(Clone, Copy, Debug)]
pub struct EulerState<T> {
    pub eta: Vector3<T>,
    pub q_inverse: Matrix3<T>,
    pub eta_dot: Vector3<T>,
}

impl<T: Real> EulerState<T> {
    pub fn of(x: &VehicleState<T>) -> Self {
        let eta = euler_zyx(&x.attitude);
        let q_inverse = q_inverse(&eta);
        Self {
            eta,
            q_inverse,
            eta_dot: q_inverse * x.rates,
        }
    }
}

impl<T: Real> WrenchEstimator<T> {
    /// K_1..K_r of one channel from the coefficients c_k = binom(r, k) c0^(r-k) of
    /// (s + c0)^r.
    pub fn channel_gains(c0: T) -> [T; ORDER] {
        let mut k = [T::zero(); ORDER];
        let mut product = T::one();
        let mut binomial = 1.0;
        let mut power = T::one();
        for j in 0..ORDER {
            // c_(r-1-j) = binom(r, j + 1) c0^(j+1)
            binomial = binomial * (ORDER - j) as f64 / (j + 1) as f64;
            power *= c0;
            let stage = ORDER - 1 - j;
            k[stage] = quotient(T::from(binomial) * power, product);
            product *= k[stage];
        }
        k
    }

    /// K_1..K_r per row of the wrench: the force rows at est_c0, the torque rows at
    /// est_c0_torque.
    pub fn stage_gains(&self) -> [Vector6<T>; ORDER] {
        let (force, torque) = (
            Self::channel_gains(self.gains.est_c0),
            Self::channel_gains(self.gains.est_c0_torque),
        );
        std::array::from_fn(|j| Vector6::new(force[j], force[j], force[j], torque[j], torque[j], torque[j]))
    }

    /// q = [m p_dot; M(eta) eta_dot].
    pub fn momentum(&self, x: &VehicleState<T>, euler: &EulerState<T>) -> Vector6<T> {
        let (eta, eta_dot) = (euler.eta, euler.eta_dot);
        let model = RpyModel::at(&self.airframe.inertia(), &eta, &eta_dot);
        let linear = x.velocity * self.airframe.mass;
        let angular = model.mass * eta_dot;
        Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
    }

    /// The states at the start: the integral at q(0), every gamma zero (estimate zero).
    pub fn initial_states(&self, x: &VehicleState<T>) -> EstimatorStates<T> {
        let mut stages = [Vector6::zeros(); ORDER];
        stages[0] = self.momentum(x, &EulerState::of(x));
        EstimatorStates { stages }
    }

    /// The modelled momentum rate [u_T R e3 - m g e3; Q_dot^T I_b omega + Q^T (tau^b - omega x
    /// I_b omega)] for the applied thrust and body torque (the second row is
    /// (M_dot - C) eta_dot + Q^T tau^b).
    fn modelled_rate(&self, x: &VehicleState<T>, euler: &EulerState<T>, applied: &Wrench<T>) -> Vector6<T> {
        let (eta, eta_dot) = (euler.eta, euler.eta_dot);
        let inertia = self.airframe.inertia();
        let spin = inertia.component_mul(&x.rates);
        let weight = Vector3::new(T::zero(), T::zero(), self.airframe.mass * self.airframe.g);
        let linear = rotation_matrix(&x.attitude).column(2) * applied.thrust - weight;
        let angular = q_dot(&eta, &eta_dot).transpose() * spin
            + q_matrix(&eta).transpose() * (applied.torque - x.rates.cross(&spin));
        Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
    }

    /// The states' derivatives: d(integral)/dt = wrench_hat + modelled rate,
    /// d(gamma_j)/dt = K_j (gamma_(j-1) - wrench_hat) with gamma_1 = K_1 (q - integral);
    /// `euler` is [`EulerState::of`] `x`.
    pub fn derivatives(
        &self,
        s: &EstimatorStates<T>,
        x: &VehicleState<T>,
        euler: &EulerState<T>,
        applied: &Wrench<T>,
    ) -> EstimatorStates<T> {
        let k = self.stage_gains();
        let estimate = Self::generalized_estimate(s);
        let mut rates = [Vector6::zeros(); ORDER];
        rates[0] = estimate + self.modelled_rate(x, euler, applied);
        let mut previous = (self.momentum(x, euler) - s.stages[0]).component_mul(&k[0]);
        for j in 1..ORDER {
            rates[j] = (previous - estimate).component_mul(&k[j]);
            previous = s.stages[j];
        }
        EstimatorStates { stages: rates }
    }

    /// wrench_hat = gamma_r = [f_e_hat (world); tau_e_hat (generalized, eta coordinates)].
    pub fn generalized_estimate(s: &EstimatorStates<T>) -> Vector6<T> {
        s.stages[ORDER - 1]
    }

    /// The estimated wrench in the plant's frames: the world force, and the body torque
    /// tau_e_hat^b = Q^-T tau_e_hat (what the laws cancel, [`super::tracking::Reference`]),
    /// `euler` being the vehicle's [`EulerState`].
    pub fn estimate(s: &EstimatorStates<T>, euler: &EulerState<T>) -> ExternalWrench<T> {
        let w = Self::generalized_estimate(s);
        ExternalWrench {
            force: Vector3::new(w[0], w[1], w[2]),
            torque: euler.q_inverse.transpose() * Vector3::new(w[3], w[4], w[5]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::geometric::{Geometric, GeometricGains};
    use crate::control::law_testing::{Scenario, defaults_as, hover_reference, simulate, simulate_from, test_wrench};
    use crate::math::attitude::quaternion_from_euler;

    fn estimator<T: Real>() -> WrenchEstimator<T> {
        WrenchEstimator {
            gains: defaults_as(EstimatorGains::rows(), EstimatorGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    #[test]
    fn stage_gains_are_the_seeds_and_the_torque_rows_have_their_own() {
        let mut e = estimator::<f64>();
        // the seed's K_1 = 5, K_2 = 20 at c0 = 10
        assert_eq!(e.stage_gains().map(|g| [g[0], g[2], g[3], g[5]]), [[5.0; 4], [20.0; 4]]);
        // the torque at 7: K_2 = 2 c0 = 14, K_1 = c0^2 / K_2 = 3.5
        e.gains.est_c0_torque = 7.0;
        assert_eq!(
            e.stage_gains().map(|g| [g[0], g[2], g[3], g[5]]),
            [[5.0, 5.0, 3.5, 3.5], [20.0, 20.0, 14.0, 14.0]]
        );
    }

    /// A 2 N lateral force and a 0.1 N.m yaw torque on the body hovering under the geometric
    /// law (no compensation): the estimate is within 5 % of each after 1 s. G(s) = 100 /
    /// (s + 10)^2 reaches 95 % of a step at 0.47 s; the RK4 step (1 ms) adds errors of order
    /// (c0 h)^4 = 1e-8, so the margin is the law's own motion, which the estimator models.
    #[test]
    fn estimate_reaches_a_constant_wrench_within_a_second() {
        let law = Geometric::<f64> {
            gains: GeometricGains::defaults(),
            airframe: AirframeModel::defaults(),
        };
        let wrench = test_wrench();
        let estimator = estimator();
        let scenario = Scenario {
            estimator: Some(&estimator),
            compensate: false,
            external: wrench,
            duration: 1.0,
            reference: hover_reference(),
        };
        let run = simulate(&law, &scenario);
        let estimate = run.estimate;
        let force_error = (estimate.force - wrench.force).norm() / wrench.force.norm();
        let torque_error = (estimate.torque - wrench.torque).norm() / wrench.torque.norm();
        assert!(force_error < 0.05 && torque_error < 0.05, "{estimate:?}");
    }

    /// No external wrench, a tumbling start (tilted, 1-2 rad/s about every axis): the estimate
    /// stays at zero, because the modelled momentum rate is exact (gyroscopic terms included).
    /// The bound 1e-6 is the RK4 error at 1 ms on motion of a few rad/s.
    #[test]
    fn estimate_is_zero_without_an_external_wrench() {
        let law = Geometric::<f64> {
            gains: GeometricGains::defaults(),
            airframe: AirframeModel::defaults(),
        };
        let r = hover_reference();
        let initial = VehicleState {
            position: r.position,
            velocity: Vector3::new(0.5, -0.3, 0.2),
            attitude: quaternion_from_euler(0.3, -0.2, 0.5),
            rates: Vector3::new(1.0, -1.5, 2.0),
        };
        let estimator = estimator();
        let scenario = Scenario {
            estimator: Some(&estimator),
            compensate: false,
            external: ExternalWrench::zero(),
            duration: 2.0,
            reference: r,
        };
        let run = simulate_from(&law, &scenario, initial);
        assert!(
            run.estimate.force.norm() < 1e-6 && run.estimate.torque.norm() < 1e-6,
            "{:?}",
            run.estimate
        );
    }
}
