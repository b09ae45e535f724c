//! Seed 002's linear extended state observer (section 3.2) of the lumped attitude
//! disturbance, in the body rates the plant integrates:
//!
//! - the model: omega_dot = J^-1 (tau - omega x J omega) + D(t), D the lumped disturbance
//!   [rad/s^2] (an external torque J^-1 tau_ext, the motor lag's torque error, a wrong inertia);
//! - the observer: omega_hat_dot = J^-1 (tau - omega x J omega) + D_hat - beta_1 (omega_hat - omega),
//!   D_hat_dot = -beta_2 (omega_hat - omega), with the seed's beta_1 = 10, beta_2 = 100;
//! - the estimation error obeys e_ddot + beta_1 e_dot + beta_2 e = -D_dot, so D_hat follows D
//!   through beta_2 / (s^2 + beta_1 s + beta_2), exactly for a constant D.
//!
//! Departure from the seed: its Omega is the Euler-angle rate and F(Theta, Omega) the Euler
//! model's terms; here omega is the body rate (the plant's state) and F = -J^-1 (omega x J omega),
//! the same at level attitude. A law cancels the estimate as the body torque J D_hat.

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The observer's gains (the seed's beta_1 = diag(10), beta_2 = diag(100)).
    pub struct EsoGains {
        eso_beta1 = Variable::parameter("eso_beta1", 10.0, "1/s", "Extended state observer gain beta_1 (seed 002: 10): with eso_beta2 the error poles are the roots of s^2 + beta_1 s + beta_2; forward Euler at sample_period must keep them inside the unit circle").min(1e-06).max(100000.0),
        eso_beta2 = Variable::parameter("eso_beta2", 100.0, "1/s2", "Extended state observer gain beta_2 (seed 002: 100): the disturbance estimate's bandwidth is sqrt(beta_2) rad/s").min(1e-06).max(10000000000.0),
    }
}

/// The observer's states: the rate estimate omega_hat [rad/s] and the disturbance estimate
/// D_hat [rad/s^2], body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EsoStates<T> {
    pub rates: Vector3<T>,
    pub disturbance: Vector3<T>,
}

/// The observer: its gains and the inertia it models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExtendedStateObserver<T> {
    pub gains: EsoGains<T>,
    pub airframe: AirframeModel<T>,
}

impl<T: Real> ExtendedStateObserver<T> {
    /// The states' rates, with the body rates `omega` measured and `torque` the body torque
    /// applied (the commanded rotors').
    pub fn derivatives(&self, s: &EsoStates<T>, omega: &Vector3<T>, torque: &Vector3<T>) -> EsoStates<T> {
        let inertia = self.airframe.inertia();
        let gyroscopic = omega.cross(&inertia.component_mul(omega));
        let modelled = (torque - gyroscopic).component_div(&inertia);
        let error = s.rates - omega;
        EsoStates {
            rates: modelled + s.disturbance - error * self.gains.eso_beta1,
            disturbance: -error * self.gains.eso_beta2,
        }
    }

    /// The torque that cancels the estimate: J D_hat [N m], body axes.
    pub fn compensation(&self, s: &EsoStates<T>) -> Vector3<T> {
        self.airframe.inertia().component_mul(&s.disturbance)
    }
}

/// The largest magnitude of the error dynamics' poles under forward Euler at `period`:
/// the eigenvalues of I + period [[-beta_1, 1], [-beta_2, 0]]. Below 1 the sampled observer
/// converges.
pub fn euler_spectral_radius(gains: &EsoGains<f64>, period: f64) -> f64 {
    let (b1, b2) = (gains.eso_beta1 * period, gains.eso_beta2 * period * period);
    // z = 1 + period s, s^2 + beta_1 s + beta_2 = 0: (z - 1)^2 + b1 (z - 1) + b2 = 0
    let (trace, det) = (2.0 - b1, 1.0 - b1 + b2);
    let discriminant = trace * trace / 4.0 - det;
    if discriminant >= 0.0 {
        let root = discriminant.sqrt();
        (trace / 2.0 + root).abs().max((trace / 2.0 - root).abs())
    } else {
        det.max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::control::law_testing::defaults_as;

    fn observer() -> ExtendedStateObserver<f64> {
        ExtendedStateObserver {
            gains: EsoGains::defaults(),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    /// Integrates a rigid body under `disturbance` [rad/s^2] and the observer beside it, by
    /// forward Euler at 1 ms for `seconds`, and returns the last estimate.
    fn estimate_after(disturbance: impl Fn(f64) -> Vector3<f64>, seconds: f64) -> (Vector3<f64>, Vector3<f64>) {
        let eso = observer();
        let inertia = eso.airframe.inertia();
        let torque = Vector3::new(1e-3, -2e-3, 5e-4);
        let mut omega = Vector3::new(0.1, -0.2, 0.3);
        let mut s = EsoStates {
            rates: Vector3::zeros(),
            disturbance: Vector3::zeros(),
        };
        let dt = 1e-3;
        let steps = (seconds / dt).round() as usize;
        for k in 0..steps {
            let t = k as f64 * dt;
            let rate = eso.derivatives(&s, &omega, &torque);
            let omega_dot =
                (torque - omega.cross(&inertia.component_mul(&omega))).component_div(&inertia) + disturbance(t);
            s.rates += rate.rates * dt;
            s.disturbance += rate.disturbance * dt;
            omega += omega_dot * dt;
        }
        (s.disturbance, disturbance(steps as f64 * dt))
    }

    #[test]
    fn a_constant_disturbance_is_estimated_exactly() {
        let d = Vector3::new(1.0, -0.5, 0.25);
        let (estimate, truth) = estimate_after(|_| d, 3.0);
        // the error decays as exp(-5 t) (poles -5 +- 8.7i): below 1e-6 after 3 s
        assert!((estimate - truth).norm() < 1e-5 * truth.norm(), "{estimate} vs {truth}");
    }

    #[test]
    fn a_sinusoid_is_followed_with_the_observer_s_gain() {
        // at 1 rad/s |1 - beta_2 / (beta_2 - 1 + i beta_1)| = |(-1 + 10i) / (99 + 10i)| = 0.1005
        let (estimate, truth) = estimate_after(|t| Vector3::new((t).sin(), 0.0, 0.0), 10.0);
        let bound = 0.1005 * 1.0 + 0.01;
        assert!((estimate - truth).norm() < bound, "{estimate} vs {truth}");
    }

    #[test]
    fn the_euler_radius_is_below_one_at_the_default_and_above_for_a_coarse_period() {
        let gains = EsoGains::defaults();
        let fine = euler_spectral_radius(&gains, 0.002);
        assert!(fine < 1.0 && fine > 0.98, "{fine}");
        // period 0.15 s: b1 = 1.5, b2 = 2.25, the poles at |z| = sqrt(1.75) > 1
        assert!((euler_spectral_radius(&gains, 0.15) - 1.75f64.sqrt()).abs() < 1e-12);
    }
}
