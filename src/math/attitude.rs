//! Unit quaternions (w, x, y, z), rotation matrices and ZYX Euler angles.
//!
//! Convention (docs/conventions.md): R = Rz(yaw) Ry(pitch) Rx(roll) maps body (FLU)
//! vectors into the world (ENU) frame.

use nalgebra::{Matrix3, Quaternion, Vector3};

use crate::model::Real;

/// The rotation matrix of the quaternion `q`, normalized first (so a slightly drifted
/// quaternion still gives an orthonormal matrix).
#[inline]
pub fn rotation_matrix<T: Real>(q: &Quaternion<T>) -> Matrix3<T> {
    let n = q.norm();
    let (w, x, y, z) = (q.w / n, q.i / n, q.j / n, q.k / n);
    let one = T::one();
    let two = T::from(2.0);
    Matrix3::new(
        one - two * (y * y + z * z),
        two * (x * y - w * z),
        two * (x * z + w * y),
        two * (x * y + w * z),
        one - two * (x * x + z * z),
        two * (y * z - w * x),
        two * (x * z - w * y),
        two * (y * z + w * x),
        one - two * (x * x + y * y),
    )
}

/// Below this norm an attitude input is not a rotation at all.
pub const ZERO_ATTITUDE_NORM: f64 = 1e-9;

/// True when the attitude input (w, x, y, z) has (next to) zero norm: what a master that
/// starts every connector at 0 (fmpy's SSP master) delivers before its first exchange.
pub fn is_zero_attitude(w: f64, x: f64, y: f64, z: f64) -> bool {
    (w * w + x * x + y * y + z * z).sqrt() < ZERO_ATTITUDE_NORM
}

/// The warning an FMU gives when its attitude inputs (w, x, y, z) have zero norm.
pub fn zero_attitude_warning(w: f64, x: f64, y: f64, z: f64) -> Option<String> {
    is_zero_attitude(w, x, y, z).then(|| {
        format!(
            "the attitude input (qw, qx, qy, qz) = ({w}, {x}, {y}, {z}) is not a rotation; it is read as level \
             (the identity) until a quaternion arrives (a master that starts its connectors at 0 sends this before \
             its first exchange)"
        )
    })
}

/// The pitch beyond which an FMU that maps body rates to ZYX Euler-angle rates warns [rad]:
/// Q(eta)^-1 grows as 1/cos(pitch) (5.8 at 80 deg) and is singular at +-90 deg.
pub const EULER_PITCH_WARNING: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// The warning an FMU whose `user` (a law, the estimator) maps body rates to ZYX Euler-angle
/// rates gives when the attitude input (w, x, y, z) pitches beyond [`EULER_PITCH_WARNING`].
pub fn euler_singularity_warning(w: f64, x: f64, y: f64, z: f64, user: &str) -> Option<String> {
    let norm2 = w * w + x * x + y * y + z * z;
    if !(norm2 > 0.0 && norm2.is_finite()) {
        return None;
    }
    let pitch = (2.0 * (w * y - z * x) / norm2).clamp(-1.0, 1.0).asin();
    (pitch.abs() > EULER_PITCH_WARNING).then(|| {
        format!(
            "the attitude input pitches {:.1} deg: {user} maps body rates to ZYX Euler-angle rates through \
             Q(eta)^-1, which grows as 1/cos(pitch) and is singular at +-90 deg, so its outputs grow without \
             bound there (warned beyond +-{:.0} deg)",
            pitch.to_degrees(),
            EULER_PITCH_WARNING.to_degrees()
        )
    })
}

/// The attitude read from a quaternion input: the quaternion itself (consumers normalize it),
/// or level (the identity) when it has zero norm, see [`is_zero_attitude`]. The FMUs that read
/// attitude inputs report that substitution as a Warning.
pub fn attitude_input<T: Real>(w: T, x: T, y: T, z: T) -> Quaternion<T> {
    if is_zero_attitude(w.re(), x.re(), y.re(), z.re()) {
        Quaternion::identity()
    } else {
        Quaternion::new(w, x, y, z)
    }
}

/// ZYX Euler angles (roll, pitch, yaw) of `q`; pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].
pub fn euler_zyx<T: Real>(q: &Quaternion<T>) -> Vector3<T> {
    let n = q.norm();
    let (w, x, y, z) = (q.w / n, q.i / n, q.j / n, q.k / n);
    let one = T::one();
    let two = T::from(2.0);
    let roll = (two * (w * x + y * z)).atan2(one - two * (x * x + y * y));
    let sin_pitch = (two * (w * y - z * x)).max(-one).min(one);
    let pitch = sin_pitch.asin();
    let yaw = (two * (w * z + x * y)).atan2(one - two * (y * y + z * z));
    Vector3::new(roll, pitch, yaw)
}

/// The quaternion of ZYX Euler angles (roll, pitch, yaw).
pub fn quaternion_from_euler<T: Real>(roll: T, pitch: T, yaw: T) -> Quaternion<T> {
    let half = T::from(0.5);
    let (sr, cr) = ((roll * half).sin(), (roll * half).cos());
    let (sp, cp) = ((pitch * half).sin(), (pitch * half).cos());
    let (sy, cy) = ((yaw * half).sin(), (yaw * half).cos());
    Quaternion::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )
}

/// Quaternion kinematics with norm stabilization:
/// q_dot = 1/2 q (x) (0, omega) + k_norm (1 - |q|^2) q.
///
/// The second term is zero on the unit sphere and pulls a drifted quaternion back to it
/// (Baumgarte-style), so the norm stays 1 under any integrator without renormalization events.
#[inline]
pub fn quaternion_derivative<T: Real>(q: &Quaternion<T>, omega_body: &Vector3<T>, k_norm: T) -> Quaternion<T> {
    let half = T::from(0.5);
    let rate = Quaternion::new(T::zero(), omega_body.x, omega_body.y, omega_body.z);
    let kinematic = (q * rate) * half;
    let correction = q * (k_norm * (T::one() - q.norm_squared()));
    kinematic + correction
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn euler_round_trip_and_matrix_convention() {
        let (roll, pitch, yaw) = (0.3_f64, -0.4, 2.5);
        let q = quaternion_from_euler(roll, pitch, yaw);
        let e = euler_zyx(&q);
        assert!((e.x - roll).abs() < 1e-14 && (e.y - pitch).abs() < 1e-14 && (e.z - yaw).abs() < 1e-14);
        let r = rotation_matrix(&q);
        let rz = Matrix3::new(yaw.cos(), -yaw.sin(), 0.0, yaw.sin(), yaw.cos(), 0.0, 0.0, 0.0, 1.0);
        let ry = Matrix3::new(
            pitch.cos(),
            0.0,
            pitch.sin(),
            0.0,
            1.0,
            0.0,
            -pitch.sin(),
            0.0,
            pitch.cos(),
        );
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, roll.cos(), -roll.sin(), 0.0, roll.sin(), roll.cos());
        assert!((r - rz * ry * rx).norm() < 1e-14);
    }

    #[test]
    fn norm_correction_vanishes_on_unit_sphere_and_restores_drift() {
        let q = quaternion_from_euler(0.1_f64, 0.2, 0.3);
        let w = Vector3::new(0.5, -0.2, 0.1);
        // d|q|^2/dt = 2 q.q_dot = 0 on the sphere
        let qd = quaternion_derivative(&q, &w, 1.0);
        assert!(q.coords.dot(&qd.coords).abs() < 1e-15);
        let drifted = q * 1.01;
        let qd = quaternion_derivative(&drifted, &w, 1.0);
        assert!(drifted.coords.dot(&qd.coords) < 0.0);
    }

    #[test]
    fn zero_quaternion_input_reads_as_level_and_is_reported() {
        let q = attitude_input(0.0_f64, 0.0, 0.0, 0.0);
        assert_eq!(q, Quaternion::identity());
        assert!(zero_attitude_warning(0.0, 0.0, 0.0, 0.0).is_some_and(|m| m.contains("not a rotation")));
        let tilted = quaternion_from_euler(0.1_f64, 0.0, 0.0);
        assert_eq!(attitude_input(tilted.w, tilted.i, tilted.j, tilted.k), tilted);
        assert!(zero_attitude_warning(tilted.w, tilted.i, tilted.j, tilted.k).is_none());
    }
}
