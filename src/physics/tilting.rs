//! Seed 003's tilting (fully actuated) quadrotor, in FLU/ENU: four rotors, each on its arm and
//! tilting about it. As in the seed's control effectiveness matrix B, rotors 1 and 2 tilt in the
//! body x-z plane and rotors 3 and 4 in the y-z plane:
//!
//! | rotor | position | tilts about | thrust axis n_i(alpha) |
//! |---|---|---|---|
//! | 1 | (0, -l, 0), right | body y | (sin a, 0, cos a) |
//! | 2 | (0, +l, 0), left | body y | (sin a, 0, cos a) |
//! | 3 | (+l, 0, 0), front | body x | (0, -sin a, cos a) |
//! | 4 | (-l, 0, 0), back | body x | (0, -sin a, cos a) |
//!
//! (a tilt alpha > 0 is a right-handed rotation about the arm's axis, +y or +x). Rotor i pushes
//! f_i = k_f w_i^2 n_i and twists the body by s_i k_m w_i^2 n_i (drag torque along its own axis;
//! s_i = +1 for a rotor spinning clockwise seen from above: rotors 1 and 2 by default, 3 and 4
//! the other way, the seed's pairs). The rigid body: m p_ddot = R f^b - R A_T R^T v + f_ext -
//! m g e3 and J w_dot = tau^b - w x J w - A_R w + tau_ext (the seed's NMPC model, with its
//! drag matrices A_T, A_R). Actuators: first-order motor lag on w_i
//! ([`super::rotors::motor_speed_derivative`]) and a servo on alpha_i, a first-order lag toward
//! the clamped command with a rate limit: alpha_dot = clamp((clamp(alpha_cmd) - alpha) / tau_servo,
//! -rate_max, rate_max). The seed applies the wrench directly; these dynamics are ours.

use nalgebra::{Quaternion, SMatrix, Vector3};

use super::rotors::motor_speed_derivative;
use crate::math::attitude::{quaternion_derivative, rotation_matrix};
use crate::model::Real;

/// Rotors per vehicle.
pub const ROTORS: usize = 4;

/// Where rotor `i` (0-based) sits, in units of the arm length.
pub const ARMS: [[f64; 3]; ROTORS] = [[0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]];

/// One sentence per rotor (1-based in the text) for the variables' descriptions.
pub const ROTOR_SENTENCES: [&str; ROTORS] = [
    "rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha > 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false",
    "rotor 2: left arm (0, +l, 0), tilts about body y (alpha > 0 leans its thrust toward +x), spins as rotor 1",
    "rotor 3: front arm (+l, 0, 0), tilts about body x (alpha > 0 leans its thrust toward -y), spins against rotor 1",
    "rotor 4: back arm (-l, 0, 0), tilts about body x (alpha > 0 leans its thrust toward -y), spins as rotor 3",
];

/// The unit thrust axis of rotor `i` at tilt `alpha`.
pub fn thrust_axis<T: Real>(i: usize, alpha: T) -> Vector3<T> {
    let (s, c) = (alpha.sin(), alpha.cos());
    if i < 2 {
        Vector3::new(s, T::zero(), c)
    } else {
        Vector3::new(T::zero(), -s, c)
    }
}

/// +1 for a rotor spinning clockwise seen from above (its drag torque on the body along +n_i).
pub fn spin<T: Real>(i: usize, rotor_1_clockwise: bool) -> T {
    if (i < 2) == rotor_1_clockwise {
        T::one()
    } else {
        -T::one()
    }
}

/// The airframe's constants.
#[derive(Clone, Copy, Debug)]
pub struct TiltingParams<T> {
    pub mass: T,
    pub inertia: Vector3<T>,
    pub arm_length: T,
    pub k_f: T,
    pub k_m: T,
    pub tau_motor: T,
    pub w_min: T,
    pub w_max: T,
    pub tau_servo: T,
    pub tilt_rate_max: T,
    pub tilt_max: T,
    /// A_T, diagonal, on the body-frame velocity [N s/m].
    pub drag: Vector3<T>,
    /// A_R, diagonal, on the body rates [N m s/rad].
    pub rotational_drag: Vector3<T>,
    pub gravity: T,
    pub rotor_1_clockwise: bool,
    /// Gain of the quaternion norm stabilization [1/s].
    pub k_norm: T,
}

/// The continuous state: position, velocity (world), attitude (body to world), body rates,
/// rotor speeds and tilts.
#[derive(Clone, Copy, Debug)]
pub struct TiltingState<T> {
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub attitude: Quaternion<T>,
    pub body_rates: Vector3<T>,
    pub rotor_speeds: [T; ROTORS],
    pub tilts: [T; ROTORS],
}

/// Inputs: rotor speed and tilt commands, the external force (world) and torque (body).
#[derive(Clone, Copy, Debug)]
pub struct TiltingInputs<T> {
    pub rotor_speed_cmd: [T; ROTORS],
    pub tilt_cmd: [T; ROTORS],
    pub force_ext: Vector3<T>,
    pub torque_ext: Vector3<T>,
}

/// The body-frame force and torque of the rotors at speeds `w` and tilts `alpha`.
pub fn rotor_wrench<T: Real>(p: &TiltingParams<T>, w: &[T; ROTORS], alpha: &[T; ROTORS]) -> (Vector3<T>, Vector3<T>) {
    let mut force = Vector3::zeros();
    let mut torque = Vector3::zeros();
    for i in 0..ROTORS {
        let n = thrust_axis(i, alpha[i]);
        let square = w[i] * w[i];
        let f = n * (p.k_f * square);
        let arm = Vector3::new(T::from(ARMS[i][0]), T::from(ARMS[i][1]), T::from(ARMS[i][2])) * p.arm_length;
        force += f;
        torque += arm.cross(&f) + n * (spin::<T>(i, p.rotor_1_clockwise) * p.k_m * square);
    }
    (force, torque)
}

/// The servo: the rate toward the clamped command, rate-limited.
pub fn tilt_rate<T: Real>(alpha: T, command: T, p: &TiltingParams<T>) -> T {
    let target = command.max(-p.tilt_max).min(p.tilt_max);
    ((target - alpha) / p.tau_servo)
        .max(-p.tilt_rate_max)
        .min(p.tilt_rate_max)
}

/// The right-hand side, and the rotors' body force (for the outputs).
pub fn tilting_response<T: Real>(
    p: &TiltingParams<T>,
    x: &TiltingState<T>,
    u: &TiltingInputs<T>,
) -> (TiltingState<T>, Vector3<T>) {
    let rotation = rotation_matrix(&x.attitude);
    let (force, torque) = rotor_wrench(p, &x.rotor_speeds, &x.tilts);
    let body_velocity = rotation.transpose() * x.velocity;
    let drag = rotation * p.drag.component_mul(&body_velocity);
    let acceleration = (rotation * force - drag + u.force_ext) / p.mass - Vector3::new(T::zero(), T::zero(), p.gravity);
    let momentum = p.inertia.component_mul(&x.body_rates);
    let net = torque - x.body_rates.cross(&momentum) - p.rotational_drag.component_mul(&x.body_rates) + u.torque_ext;
    let derivative = TiltingState {
        position: x.velocity,
        velocity: acceleration,
        attitude: quaternion_derivative(&x.attitude, &x.body_rates, p.k_norm),
        body_rates: net.component_div(&p.inertia),
        rotor_speeds: std::array::from_fn(|i| {
            motor_speed_derivative(x.rotor_speeds[i], u.rotor_speed_cmd[i], p.w_min, p.w_max, p.tau_motor)
        }),
        tilts: std::array::from_fn(|i| tilt_rate(x.tilts[i], u.tilt_cmd[i], p)),
    };
    (derivative, force)
}

/// The control effectiveness B (6 x 8) of the rotors' force components
/// u' = (f_1x, f_1z, f_2x, f_2z, f_3y, f_3z, f_4y, f_4z) [N]: (f^b, tau^b) = B u', exact,
/// the drag torques along the tilted axes included (the seed's B keeps only their z parts).
pub fn effectiveness_of<T: Real>(arm_length: T, k_m_over_k_f: T, rotor_1_clockwise: bool) -> SMatrix<T, 6, 8> {
    let mut b = SMatrix::<T, 6, 8>::zeros();
    for (i, arm) in ARMS.iter().enumerate() {
        let arm = Vector3::new(T::from(arm[0]), T::from(arm[1]), T::from(arm[2])) * arm_length;
        let s: T = spin(i, rotor_1_clockwise);
        // the lateral unit direction of this rotor's force component, then the vertical one
        let lateral = if i < 2 { Vector3::x() } else { Vector3::y() };
        for (column, direction) in [(2 * i, lateral), (2 * i + 1, Vector3::z())] {
            let torque = arm.cross(&direction) + direction * (s * k_m_over_k_f);
            for r in 0..3 {
                b[(r, column)] = direction[r];
                b[(3 + r, column)] = torque[r];
            }
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> TiltingParams<f64> {
        TiltingParams {
            mass: 1.5,
            inertia: Vector3::new(0.03, 0.03, 0.05),
            arm_length: 0.25,
            k_f: 5.84e-6,
            k_m: 9.34e-8,
            tau_motor: 0.0125,
            w_min: 0.0,
            w_max: 1100.0,
            tau_servo: 0.03,
            tilt_rate_max: 10.0,
            tilt_max: 0.8,
            drag: Vector3::new(0.1, 0.1, 0.2),
            rotational_drag: Vector3::new(0.01, 0.01, 0.01),
            gravity: 9.81,
            rotor_1_clockwise: true,
            k_norm: 1.0,
        }
    }

    /// B u' equals the wrench summed rotor by rotor, for any speeds and tilts (u' is each
    /// rotor's force components); rounding only (1e-12 relative).
    #[test]
    fn the_effectiveness_matrix_is_the_wrench_of_the_force_components() {
        for clockwise in [true, false] {
            let p = TiltingParams {
                rotor_1_clockwise: clockwise,
                ..params()
            };
            let (w, alpha) = ([500.0, 640.0, 580.0, 710.0], [0.3, -0.2, 0.5, -0.45]);
            let (force, torque) = rotor_wrench(&p, &w, &alpha);
            let mut u = SMatrix::<f64, 8, 1>::zeros();
            for i in 0..ROTORS {
                let f = thrust_axis(i, alpha[i]) * (p.k_f * w[i] * w[i]);
                u[2 * i] = if i < 2 { f.x } else { f.y };
                u[2 * i + 1] = f.z;
            }
            let wrench = effectiveness_of(p.arm_length, p.k_m / p.k_f, clockwise) * u;
            for r in 0..3 {
                assert!((wrench[r] - force[r]).abs() < 1e-12 * force.norm());
                assert!((wrench[3 + r] - torque[r]).abs() < 1e-12 * force.norm());
            }
        }
    }

    #[test]
    fn untilted_it_is_a_plus_quadrotor_and_a_tilt_pushes_sideways() {
        let p = params();
        let w = [600.0; 4];
        let (force, torque) = rotor_wrench(&p, &w, &[0.0; 4]);
        assert!((force.z - 4.0 * p.k_f * 360000.0).abs() < 1e-9 && force.xy().norm() < 1e-12);
        assert!(torque.norm() < 1e-12);
        // rotors 1 and 2 tilted by 0.2 rad: a force along +x; the arms cancel, and their drag
        // torques, both along their tilted axes, add up to 2 k_m w^2 sin(0.2) about x
        let (force, torque) = rotor_wrench(&p, &w, &[0.2, 0.2, 0.0, 0.0]);
        assert!(force.x > 0.0 && force.y.abs() < 1e-12);
        assert!((torque.x - 2.0 * p.k_m * 360000.0 * 0.2f64.sin()).abs() < 1e-12 && torque.y.abs() < 1e-12);
    }

    #[test]
    fn the_servo_lags_and_is_rate_limited() {
        let p = params();
        assert!((tilt_rate(0.0, 0.15, &p) - 5.0).abs() < 1e-12);
        assert_eq!(tilt_rate(0.0, 0.6, &p), 10.0);
        assert_eq!(tilt_rate(0.0, 2.0, &p), 10.0);
        // the command is clamped to tilt_max first
        assert!((tilt_rate(0.79, 2.0, &p) - (0.8 - 0.79) / 0.03).abs() < 1e-9);
    }
}
