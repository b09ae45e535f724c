//! Allocation, the mixer (seed 000, "Mixing"): collective thrust and body torques to rotor
//! thrusts and rotor speed commands w_i = sqrt(T_i / k_f), for either layout. It is the
//! inverse of the forward geometry ([`RotorLayout::torques`]), and its tests hold the two
//! against each other.
//!
//! Saturation priority: roll and pitch torque first (they keep the vehicle upright), then the
//! collective thrust (it keeps the altitude), then yaw torque (a heading error is harmless for
//! a while). Roll/pitch differential thrust is scaled down only if it alone exceeds the rotor
//! range; the collective then moves as far as the range allows; the yaw part gets what is left.

use super::layout::RotorLayout;
use crate::model::Real;

/// The mixer's output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixed<T> {
    /// Rotor thrusts [N].
    pub thrusts: [T; 4],
    /// Rotor speed commands [rad/s].
    pub speeds: [T; 4],
    /// True when a limit cut anything.
    pub saturated: bool,
}

fn largest<T: Real>(values: &[T; 4]) -> T {
    values[1..].iter().fold(values[0], |m, &v| m.max(v))
}

fn smallest<T: Real>(values: &[T; 4]) -> T {
    values[1..].iter().fold(values[0], |m, &v| m.min(v))
}

/// Allocates (T, tau) to the four rotors within [k_f w_min^2, k_f w_max^2] per rotor.
/// Inverse of T = sum T_i, (tau_x, tau_y) of the layout ([`RotorLayout::attitude_thrusts`]),
/// tau_z = (k_m / k_f) sum s_i T_i with the spin signs s_i.
pub fn mix<T: Real>(
    rotors: RotorLayout,
    thrust: T,
    torque: [T; 3],
    arm_length: T,
    k_f: T,
    k_m: T,
    speed_limits: (T, T),
) -> Mixed<T> {
    let (t_min, t_max) = (
        k_f * speed_limits.0 * speed_limits.0,
        k_f * speed_limits.1 * speed_limits.1,
    );
    let yaw_signs = rotors.yaw_signs().map(T::from);
    let mut attitude = rotors.attitude_thrusts(torque[0], torque[1], arm_length);
    let mut saturated = false;
    let spread = largest(&attitude) - smallest(&attitude);
    if spread > t_max - t_min {
        let scale = (t_max - t_min) / spread;
        attitude.iter_mut().for_each(|v| *v *= scale);
        saturated = true;
    }
    let base_wanted = thrust / T::from(4.0);
    let base = base_wanted
        .max(t_min - smallest(&attitude))
        .min(t_max - largest(&attitude));
    saturated |= base != base_wanted;
    let yaw_wanted = torque[2] * k_f / (T::from(4.0) * k_m.max(T::from(1e-300)));
    let (mut y_low, mut y_high) = (T::from(f64::MIN), T::from(f64::MAX));
    for (a, s) in attitude.iter().zip(yaw_signs) {
        let (from, to) = ((t_min - base - *a) * s, (t_max - base - *a) * s);
        y_low = y_low.max(from.min(to));
        y_high = y_high.min(from.max(to));
    }
    let yaw = yaw_wanted.max(y_low.min(T::zero())).min(y_high.max(T::zero()));
    saturated |= yaw != yaw_wanted;
    let thrusts = [0, 1, 2, 3].map(|i| (base + attitude[i] + yaw_signs[i] * yaw).max(t_min).min(t_max));
    Mixed {
        thrusts,
        speeds: thrusts.map(|t| (t / k_f).max(T::zero()).sqrt()),
        saturated,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::vehicle::{RotorCraft, Vehicle};

    const L: f64 = 0.255;
    const KF: f64 = 5.84e-6;
    const KM: f64 = 0.06 * 5.84e-6;

    /// The plant's forward geometry ([`Vehicle::forward`]) applied to the mixer's thrusts.
    fn wrench_of(rotors: RotorLayout, t: &[f64; 4]) -> [f64; 4] {
        let craft = RotorCraft {
            rotors,
            arm_length: L,
            k_f: KF,
            k_m: KM,
            speed_limits: (0.0, 1100.0),
            thrust_factor: 1.0,
        };
        let w = craft.forward(&t.map(|thrust| (thrust / KF).sqrt()));
        [w.thrust, w.torque.x, w.torque.y, w.torque.z]
    }

    fn wrench(t: &[f64; 4]) -> [f64; 4] {
        wrench_of(RotorLayout::PLUS, t)
    }

    #[test]
    fn unsaturated_mixing_inverts_the_plus_geometry() {
        let m = mix(RotorLayout::PLUS, 15.0_f64, [0.3, -0.2, 0.05], L, KF, KM, (0.0, 1100.0));
        let w = wrench(&m.thrusts);
        for (a, b) in w.iter().zip([15.0, 0.3, -0.2, 0.05]) {
            assert!((a - b).abs() < 1e-12, "{w:?}");
        }
        assert!(!m.saturated);
        assert!((m.speeds[0] - (m.thrusts[0] / KF).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn saturation_keeps_roll_and_pitch_first_then_thrust_then_yaw() {
        let t_max = KF * 1100.0 * 1100.0;
        // a big yaw demand near full thrust: roll/pitch exact, thrust kept, yaw cut
        let m = mix(
            RotorLayout::PLUS,
            4.0_f64 * t_max - 2.0,
            [0.2, 0.1, 5.0],
            L,
            KF,
            KM,
            (0.0, 1100.0),
        );
        let w = wrench(&m.thrusts);
        assert!(m.saturated && (w[1] - 0.2).abs() < 1e-9 && (w[2] - 0.1).abs() < 1e-9);
        assert!(w[3] < 5.0 && w[3] >= 0.0);
        assert!(m.thrusts.iter().all(|&t| t <= t_max + 1e-12 && t >= 0.0));
        // a roll demand beyond the range: scaled, but the sign and the ratio to pitch kept
        let m = mix(RotorLayout::PLUS, 10.0_f64, [10.0, 5.0, 0.0], L, KF, KM, (0.0, 1100.0));
        let w = wrench(&m.thrusts);
        assert!(m.saturated && w[1] > 0.0 && (w[1] / w[2] - 2.0).abs() < 1e-9);
    }
}
