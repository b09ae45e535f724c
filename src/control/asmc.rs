//! Seed 003's "Adaptive Sliding Mode Control" (after Islam et al.), in ENU/FLU, on the
//! tracking interface. Errors e_1 = p_d - p, e_2 = p_dot_d - p_dot, e_3 = eta_d - eta,
//! e_4 = eta_dot_d - eta_dot; sliding functions S_L = e_2 + lambda_L e_1 and
//! S_A = e_4 + lambda_A e_3 (per axis); the laws
//!
//! - U_f: a = p_ddot_d + lambda_L e_2 + k_L S_L + theta_1_hat sat(S_L / phi_L) (+ g e3, less
//!   f_e_hat / m with the estimator), realized as a thrust and eta_d = (phi_d, theta_d, psi_d)
//!   exactly as the hierarchical law does ([`super::translational`]);
//! - U = M^-1 (eta_ddot_d + lambda_A e_4 + k_A S_A + theta_2_hat sat(S_A / phi_A)) with
//!   M = (I_b Q)^-1 (omega^b = Q eta_dot), less the estimated body torque;
//! - the adaptation theta_i_hat_dot = Gamma_i S_i sat(S_i / phi) (= Gamma_i |S_i| outside the
//!   boundary layer), one bound per axis (the seed's Gamma_1 .. Gamma_6).
//!
//! Departures from the seed, each stated:
//! - The sign of the switching term. The seed writes "- theta_hat sign(S)" in U_f and U and
//!   then S_dot = -k S + theta_tilde sign(S). With its own error dynamics the minus gives
//!   S_dot = -k S + theta_hat sign(S) - F, which pushes S away from 0; its Lyapunov argument
//!   (S^T S_dot <= -k |S|^2 - (theta_hat - theta) |S|) needs the term to oppose S: "+" here.
//! - sign(S) is sat(S / phi) inside a boundary layer phi (0 gives the seed's sign): with the
//!   2 ms sample-and-hold a pure sign chatters at the sample rate.
//! - The estimates are held in [0, cap] (projection: the rate stops at the cap and the law
//!   reads a value outside as the nearest bound): theta_hat_dot >= 0 always, so without a cap a
//!   persistent error (noise, a bias inside the layer) winds it up for ever. Inside the layer
//!   the switching term is theta_hat S / phi, a reaching gain of k + theta_hat / phi: the caps
//!   bound it.
//! - C p_dot (the seed's drag compensation) is left out: the controller's airframe model has no
//!   drag coefficient, so drag is one of the effects the adaptive bound covers. zeta (the
//!   Coriolis and gyroscopic terms) is not cancelled either: the seed leaves it to theta_2_hat.
//! - The seed gives lambda_L = diag(20, 20, 50), k_L = diag(20, 20, 50) for its ideal model
//!   (the wrench applied directly) and no lambda_A, k_A. The defaults here are retuned for the
//!   plant with motor lag and the 2 ms hold (the hierarchical law's loops: see each row).

use nalgebra::Vector3;

use super::airframe_model::AirframeModel;
use super::attitude::wrap_angle;
use super::rpy_model::q_inverse;
use super::tracking::{LAW_STATES, LawStates, Reference, Tracked, TrackingLaw, VehicleState, Wrench, no_law_states};
use super::translational::{thrust_acceleration, tilt_reference, with_horizontal};
use crate::math::attitude::euler_zyx;
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The ASMC's gains: per axis the sliding slope lambda, the reaching gain k (S_dot = -k S
    /// on the surface: the error's two poles are -lambda and -k), the adaptation gain Gamma,
    /// the boundary layers and the caps of the bound estimates.
    pub struct AsmcGains {
        asmc_lambda_xy = Variable::parameter("asmc_lambda_xy", 1.5, "1/s", "Horizontal sliding slope lambda_L (seed 003: 20; with its k_L a 20 rad/s position loop, faster than the attitude loop can follow on a plant with motor lag: here the hierarchical law's 1.5 rad/s)").min(0.0).max(1000.0),
        asmc_lambda_z = Variable::parameter("asmc_lambda_z", 3.0, "1/s", "Vertical sliding slope lambda_L (seed 003: 50; here the hierarchical law's 3 rad/s)").min(0.0).max(1000.0),
        asmc_k_xy = Variable::parameter("asmc_k_xy", 1.5, "1/s", "Horizontal reaching gain k_L (seed 003: 20)").min(0.0).max(1000.0),
        asmc_k_z = Variable::parameter("asmc_k_z", 3.0, "1/s", "Vertical reaching gain k_L (seed 003: 50)").min(0.0).max(1000.0),
        asmc_lambda_rp = Variable::parameter("asmc_lambda_rp", 12.0, "1/s", "Roll/pitch sliding slope lambda_A (the seed gives none; the hierarchical law's 12 rad/s inner loop)").min(0.0).max(10000.0),
        asmc_k_rp = Variable::parameter("asmc_k_rp", 12.0, "1/s", "Roll/pitch reaching gain k_A (the seed gives none)").min(0.0).max(10000.0),
        asmc_lambda_yaw = Variable::parameter("asmc_lambda_yaw", 4.0, "1/s", "Yaw sliding slope lambda_A (the seed gives none; about the hierarchical law's yaw loop)").min(0.0).max(10000.0),
        asmc_k_yaw = Variable::parameter("asmc_k_yaw", 4.0, "1/s", "Yaw reaching gain k_A (the seed gives none)").min(0.0).max(10000.0),
        asmc_gamma_x = Variable::parameter("asmc_gamma_x", 0.001, "1/s2", "Adaptation gain Gamma_1 of the x bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_gamma_y = Variable::parameter("asmc_gamma_y", 0.001, "1/s2", "Adaptation gain Gamma_2 of the y bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_gamma_z = Variable::parameter("asmc_gamma_z", 0.001, "1/s2", "Adaptation gain Gamma_3 of the z bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_gamma_roll = Variable::parameter("asmc_gamma_roll", 0.001, "1/s2", "Adaptation gain Gamma_4 of the roll bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_gamma_pitch = Variable::parameter("asmc_gamma_pitch", 0.001, "1/s2", "Adaptation gain Gamma_5 of the pitch bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_gamma_yaw = Variable::parameter("asmc_gamma_yaw", 0.001, "1/s2", "Adaptation gain Gamma_6 of the yaw bound (seed 003: 0.001)").min(0.0).max(1e6),
        asmc_phi_L = Variable::parameter("asmc_phi_L", 0.05, "m/s", "Boundary layer of S_L: sign(S) is sat(S / phi); 0 is the seed's sign (chatters at the sample rate in Co-Simulation; in Model Exchange a discontinuous right-hand side without an event indicator)").min(0.0).max(100.0),
        asmc_phi_A = Variable::parameter("asmc_phi_A", 0.05, "rad/s", "Boundary layer of S_A (0: the seed's sign)").min(0.0).max(100.0),
        asmc_cap_L = Variable::parameter("asmc_cap_L", 1.0, "m/s2", "Cap of the translational bound estimates (projection; the seed has none). Inside the boundary layer the reaching gain is k + theta_hat / phi: at the defaults up to 21.5 1/s horizontally, so a cap raised with phi kept can destabilize the loop").min(0.0).max(1000.0),
        asmc_cap_A = Variable::parameter("asmc_cap_A", 5.0, "rad/s2", "Cap of the rotational bound estimates (projection; the seed has none; the reaching gain inside the layer is k + theta_hat / phi)").min(0.0).max(100000.0),
    }
}

/// The law's states: the bound estimates theta_1_hat (x, y, z) [m/s^2], then theta_2_hat
/// (roll, pitch, yaw) [rad/s^2].
pub const ASMC_STATES: usize = 6;
const _: () = assert!(ASMC_STATES <= LAW_STATES);

/// The ASMC: its gains and the airframe constants it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Asmc<T> {
    pub gains: AsmcGains<T>,
    pub airframe: AirframeModel<T>,
}

/// sat(s / phi), or sign(s) for phi = 0 (0 at s = 0).
fn switching<T: Real>(s: T, phi: T) -> T {
    if phi > T::zero() {
        (s / phi).min(T::one()).max(-T::one())
    } else if s > T::zero() {
        T::one()
    } else if s < T::zero() {
        -T::one()
    } else {
        T::zero()
    }
}

/// An estimate as the law uses it: held in [0, cap] (a start outside, or an integrator's
/// overshoot past the cap, acts as the nearest bound).
fn bound<T: Real>(estimate: T, cap: T) -> T {
    estimate.max(T::zero()).min(cap)
}

/// The adaptation rate Gamma s sat(s / phi), held at 0 once the estimate reaches its cap.
fn adaptation<T: Real>(gamma: T, s: T, phi: T, estimate: T, cap: T) -> T {
    let rate = gamma * s * switching(s, phi);
    if estimate >= cap && rate > T::zero() {
        T::zero()
    } else {
        rate
    }
}

impl<T: Real> Asmc<T> {
    fn lambda_l(&self) -> Vector3<T> {
        let g = &self.gains;
        Vector3::new(g.asmc_lambda_xy, g.asmc_lambda_xy, g.asmc_lambda_z)
    }

    fn k_l(&self) -> Vector3<T> {
        let g = &self.gains;
        Vector3::new(g.asmc_k_xy, g.asmc_k_xy, g.asmc_k_z)
    }

    /// e_2 and S_L (the position error includes the reference's horizontal shift, as the
    /// other laws' do).
    fn translational_surface(&self, x: &VehicleState<T>, r: &Reference<T>) -> (Vector3<T>, Vector3<T>) {
        let shift = Vector3::new(r.shift[0], r.shift[1], T::zero());
        let e1 = r.position + shift - x.position;
        let e2 = r.velocity - x.velocity;
        (e2, e2 + self.lambda_l().component_mul(&e1))
    }

    /// p_ddot_d + lambda_L e_2 + k_L S_L + theta_1_hat sat(S_L / phi_L), and S_L.
    fn translational(&self, x: &VehicleState<T>, r: &Reference<T>, states: &LawStates<T>) -> (Vector3<T>, Vector3<T>) {
        let (e2, s) = self.translational_surface(x, r);
        let phi = self.gains.asmc_phi_L;
        let switch = Vector3::from_fn(|i, _| bound(states[i], self.gains.asmc_cap_L) * switching(s[i], phi));
        let a = r.acceleration + self.lambda_l().component_mul(&e2) + self.k_l().component_mul(&s) + switch;
        (a, s)
    }
}

impl<T: Real> TrackingLaw<T> for Asmc<T> {
    /// The horizontal part of U_f / m before gravity and the compensation.
    fn acceleration(&self, x: &VehicleState<T>, r: &Reference<T>, states: &LawStates<T>) -> [T; 2] {
        let (a, _) = self.translational(x, r, states);
        [a.x, a.y]
    }

    fn wrench(&self, x: &VehicleState<T>, r: &Reference<T>, acceleration: [T; 2], states: &LawStates<T>) -> Tracked<T> {
        let g = &self.gains;
        let compensation = r.compensation_or_zero();
        let (a, s_l) = self.translational(x, r, states);
        let mu = with_horizontal(acceleration, &a);
        let thrust_a = thrust_acceleration(&mu, &compensation.force, self.airframe.mass, self.airframe.g);
        let tilt = tilt_reference(&thrust_a, self.airframe.mass, r.yaw, r.yaw_rate, &r.jerk);
        let eta = euler_zyx(&x.attitude);
        let q_inv = q_inverse(&eta);
        let eta_dot = q_inv * x.rates;
        let e3 = Vector3::new(tilt.eta.x - eta.x, tilt.eta.y - eta.y, wrap_angle(tilt.eta.z - eta.z));
        let e4 = tilt.eta_dot - eta_dot;
        let lambda_a = Vector3::new(g.asmc_lambda_rp, g.asmc_lambda_rp, g.asmc_lambda_yaw);
        let k_a = Vector3::new(g.asmc_k_rp, g.asmc_k_rp, g.asmc_k_yaw);
        let s_a = e4 + lambda_a.component_mul(&e3);
        let switch = Vector3::from_fn(|i, _| bound(states[3 + i], g.asmc_cap_A) * switching(s_a[i], g.asmc_phi_A));
        // eta_ddot_d = (0, 0, psi_ddot_d): the roll and pitch parts need the reference's snap
        // (and the tracking family's reference port carries no psi_ddot_d: 0 there)
        let eta_ddot_d = Vector3::new(T::zero(), T::zero(), r.yaw_acceleration);
        let v = eta_ddot_d + lambda_a.component_mul(&e4) + k_a.component_mul(&s_a) + switch;
        // U = M^-1 v = I_b Q v
        let q = super::rpy_model::q_matrix(&eta);
        let torque = self.airframe.inertia().component_mul(&(q * v)) - compensation.torque;
        let gammas = [
            g.asmc_gamma_x,
            g.asmc_gamma_y,
            g.asmc_gamma_z,
            g.asmc_gamma_roll,
            g.asmc_gamma_pitch,
            g.asmc_gamma_yaw,
        ];
        let mut state_rates = no_law_states();
        for i in 0..3 {
            state_rates[i] = adaptation(gammas[i], s_l[i], g.asmc_phi_L, states[i], g.asmc_cap_L);
            state_rates[3 + i] = adaptation(gammas[3 + i], s_a[i], g.asmc_phi_A, states[3 + i], g.asmc_cap_A);
        }
        Tracked {
            wrench: Wrench {
                thrust: tilt.thrust,
                torque,
            },
            roll_des: tilt.eta.x,
            pitch_des: tilt.eta.y,
            yaw_des: tilt.eta.z,
            thrust_unclamped: tilt.thrust,
            state_rates,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::law_testing::{defaults_as, law_checks};

    fn law<T: Real>() -> Asmc<T> {
        Asmc {
            gains: defaults_as(AsmcGains::rows(), AsmcGains::read),
            airframe: defaults_as(AirframeModel::rows(), AirframeModel::read),
        }
    }

    law_checks!(law);

    #[test]
    fn the_switching_term_opposes_the_surface_and_the_bounds_only_grow_to_their_cap() {
        assert_eq!(switching(0.2, 0.05), 1.0);
        assert_eq!(switching(-0.125, 0.5), -0.25);
        assert_eq!(switching(-3.0, 0.0), -1.0);
        assert_eq!(switching(0.0, 0.0), 0.0);
        // outside the layer the rate is Gamma |S|; at the cap it stops
        assert!((adaptation(0.001_f64, -0.4, 0.05, 0.0, 5.0) - 0.0004).abs() < 1e-15);
        assert_eq!(adaptation(0.001, -0.4, 0.05, 5.0, 5.0), 0.0);
        // a bound estimate pushes the commanded acceleration along S_L (which is along e_1 here)
        let asmc = law::<f64>();
        let r = crate::control::law_testing::hover_reference();
        let x = crate::control::law_testing::at_rest(r.position - Vector3::new(0.3, 0.0, 0.0), r.yaw);
        let mut states = no_law_states();
        let without = asmc.acceleration(&x, &r, &states);
        states[0] = 0.5;
        let with = asmc.acceleration(&x, &r, &states);
        assert!((with[0] - without[0] - 0.5).abs() < 1e-12, "{with:?} vs {without:?}");
    }
}
