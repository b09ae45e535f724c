//! The outer loop seed 001's three laws share, in ENU (z up, gravity -g e3): the virtual input
//! mu_d = -Kp e_p - Kd e_p_dot + p_ddot_d ("Hierarchical Control"; the same PD + feed-forward in
//! "Passivity-Based Control" and, divided by the mass, Lee's -kx ex - kv ev + m x_ddot_d in
//! "Geometric Control"), its compensated form mu_bar = mu_d - f_e_hat / m, and the thrust and
//! desired roll and pitch that realize it (the seed's u_T, phi_d, theta_d), with their rates.
//!
//! The seed writes NED: m p_ddot = m g e3 - u_T R e3 + f_e, so u_T R e3 = m (g e3 - mu_bar)
//! and u_T = m sqrt(mu_x^2 + mu_y^2 + (mu_z - g)^2) (the seed's "(mu_x - g)" is a typo for
//! mu_z). In ENU, m p_ddot = u_T R e3 - m g e3 + f_e, so u_T R e3 = m (mu_bar + g e3).

use nalgebra::Vector3;

use super::exact::{quotient, scaled_down};
use super::tracking::{Reference, VehicleState};
use crate::model::Real;

/// mu_d = -Kp e_p - Kd e_p_dot + p_ddot_d with diagonal gains (per axis x, y, z), where
/// e_p = p - p_d - (shift, 0) (seed 000's avoidance modulation enters as a shift of the
/// setpoint, as it does in the cascade) and e_p_dot = v - v_d [m/s^2].
pub fn virtual_input<T: Real>(x: &VehicleState<T>, r: &Reference<T>, kp: &Vector3<T>, kd: &Vector3<T>) -> Vector3<T> {
    let shift = Vector3::new(r.shift[0], r.shift[1], T::zero());
    let e_p = x.position - r.position - shift;
    let e_v = x.velocity - r.velocity;
    r.acceleration - kp.component_mul(&e_p) - kd.component_mul(&e_v)
}

/// mu_d with its horizontal part replaced by `horizontal` (the tracking interface's filtered
/// acceleration); the vertical part is the law's own.
pub fn with_horizontal<T: Real>(horizontal: [T; 2], mu: &Vector3<T>) -> Vector3<T> {
    Vector3::new(horizontal[0], horizontal[1], mu.z)
}

/// The least upward thrust acceleration the laws ask for, as a fraction of g.
pub const MIN_LIFT: f64 = 0.2;
/// The most the laws tilt the thrust from the vertical [rad] (45 degrees).
pub const MAX_TILT: f64 = std::f64::consts::FRAC_PI_4;

/// The thrust acceleration the law asks for: u_T R_d e3 / m = mu_bar + g e3 with
/// mu_bar = mu_d - f_e_hat / m [m/s^2], guarded where the seed's laws are not (a departure
/// from the seed): its vertical part is at least MIN_LIFT g (a step down larger than g / k_p
/// would otherwise ask for thrust pointing down, inverted flight, and a = 0 has no direction),
/// and its tilt at most MAX_TILT (the horizontal part scaled down, the vertical kept). Inside
/// the guards it is the seed's, bit for bit.
pub fn thrust_acceleration<T: Real>(mu: &Vector3<T>, force_hat: &Vector3<T>, mass: T, gravity: T) -> Vector3<T> {
    let a = mu - scaled_down(force_hat, mass) + Vector3::new(T::zero(), T::zero(), gravity);
    let floor = (gravity * T::from(MIN_LIFT)).max(T::from(0.01));
    let z = if a.z < floor { floor } else { a.z };
    let limit = z * T::from(MAX_TILT.tan());
    let horizontal2 = a.x * a.x + a.y * a.y;
    if horizontal2 > limit * limit {
        let scale = quotient(limit, horizontal2.sqrt());
        Vector3::new(a.x * scale, a.y * scale, z)
    } else {
        Vector3::new(a.x, a.y, z)
    }
}

/// The attitude reference of the hierarchical and passivity-based laws: the thrust and
/// eta_d = (phi_d, theta_d, psi_d) with its rate.
#[derive(Clone, Copy, Debug)]
pub struct TiltReference<T> {
    /// u_T [N].
    pub thrust: T,
    pub eta: Vector3<T>,
    pub eta_dot: Vector3<T>,
}

/// The seed's u_T, phi_d and theta_d in ENU, from a = mu_bar + g e3 and b = Rz(-psi_d) a
/// (a in the heading frame): R_d e3 = a / |a| with R_d = Rz(psi) Ry(theta) Rx(phi) gives
/// u_T = m |a|, phi_d = asin(m / u_T (s_psi mu_x - c_psi mu_y)), theta_d = atan2(b_x, b_z)
/// (the seed's tan^-1 of (mu_x c_psi + mu_y s_psi) / (g - mu_z) in NED; atan2 equals it while
/// the thrust points up, and stays right beyond).
///
/// The rates: the seed differentiates eta_d numerically through a filter, which a pure law
/// has no state for. Here eta_dot_d is the exact derivative of these formulas along
/// a_dot = the reference's jerk and psi_dot_d = its yaw rate: exact on the reference
/// trajectory (where the feedback terms of mu are zero); off it, the derivative of the
/// feedback terms (which needs the measured acceleration) is left out.
pub fn tilt_reference<T: Real>(a: &Vector3<T>, mass: T, yaw: T, yaw_rate: T, jerk: &Vector3<T>) -> TiltReference<T> {
    let (s, c) = (yaw.sin(), yaw.cos());
    let b = Vector3::new(c * a.x + s * a.y, -s * a.x + c * a.y, a.z);
    let b_dot = Vector3::new(
        c * jerk.x + s * jerk.y + yaw_rate * b.y,
        -s * jerk.x + c * jerk.y - yaw_rate * b.x,
        jerk.z,
    );
    let n = a.norm();
    let n_dot = quotient(a.dot(jerk), n);
    let tilt_sq = b.x * b.x + b.z * b.z;
    // |b.y| <= n in exact arithmetic; the clamp keeps a rounding excess out of asin's domain
    let roll = quotient(-b.y, n).min(T::one()).max(-T::one()).asin();
    let pitch = b.x.atan2(b.z);
    let roll_rate = -quotient(b_dot.y * n - b.y * n_dot, n * tilt_sq.sqrt());
    let pitch_rate = quotient(b.z * b_dot.x - b.x * b_dot.z, tilt_sq);
    TiltReference {
        thrust: mass * n,
        eta: Vector3::new(roll, pitch, yaw),
        eta_dot: Vector3::new(roll_rate, pitch_rate, yaw_rate),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::attitude::{quaternion_from_euler, rotation_matrix};

    /// R_d(eta_d) e3 must point along a, and eta_dot_d must be the time derivative of eta_d
    /// along a_dot = jerk: a central difference with h = 1e-6 s has a truncation error of
    /// order h^2 |eta'''| ~ 1e-12 and a rounding error of order 1e-16 / h = 1e-10, so 1e-8.
    #[test]
    fn tilt_reference_points_the_thrust_and_its_rates_are_the_derivative() {
        let a = Vector3::new(1.2, -0.7, 9.3);
        let jerk = Vector3::new(0.4, 0.9, -0.3);
        let (yaw, yaw_rate) = (0.8, 0.35);
        let t = tilt_reference(&a, 1.5, yaw, yaw_rate, &jerk);
        let r = rotation_matrix(&quaternion_from_euler(t.eta.x, t.eta.y, t.eta.z));
        assert!((r.column(2) * t.thrust / 1.5 - a).norm() < 1e-12);
        let h = 1e-6;
        let plus = tilt_reference(&(a + jerk * h), 1.5, yaw + yaw_rate * h, yaw_rate, &jerk);
        let minus = tilt_reference(&(a - jerk * h), 1.5, yaw - yaw_rate * h, yaw_rate, &jerk);
        let numeric = (plus.eta - minus.eta) / (2.0 * h);
        assert!((numeric - t.eta_dot).norm() < 1e-8, "{numeric} vs {}", t.eta_dot);
    }
}
