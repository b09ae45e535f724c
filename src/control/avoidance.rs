//! Reference modulation by a repulsive + vortex field (seed 000, "Obstacle avoidance"): no
//! attractive force; the field only shifts the horizontal reference. Heuristics: blending with
//! cubic shaping, hysteresis between d_on and d_off, exponential smoothing, saturation.

use crate::model::Real;

/// sigma(d) = (d0 - d) / (d0 - d_full), clamped to [0, 1]: 0 at the influence radius d0,
/// 1 at d_full and closer.
pub fn sigma<T: Real>(d: T, d0: T, d_full: T) -> T {
    ((d0 - d) / (d0 - d_full)).max(T::zero()).min(T::one())
}

/// The repulsive and the vortex component of one detected point (planar):
/// F_rep = -k_rep sigma(d)^3 u_obs, F_vor = k_vor sigma(d)^3 rho u_tan, with u_obs the unit
/// vector from the vehicle to the point and u_tan = u_obs turned by +90 deg (counter-clockwise).
pub fn point_forces<T: Real>(
    vehicle: [T; 2],
    point: [T; 2],
    k_rep: T,
    k_vor: T,
    rho: T,
    d0: T,
    d_full: T,
) -> ([T; 2], [T; 2]) {
    let (dx, dy) = (point[0] - vehicle[0], point[1] - vehicle[1]);
    let d = (dx * dx + dy * dy).sqrt();
    if d <= T::zero() || d >= d0 {
        return ([T::zero(); 2], [T::zero(); 2]);
    }
    let s3 = sigma(d, d0, d_full).powi(3);
    let u = [dx / d, dy / d];
    (
        [-k_rep * s3 * u[0], -k_rep * s3 * u[1]],
        [k_vor * s3 * rho * -u[1], k_vor * s3 * rho * u[0]],
    )
}

/// The blend weight (seed 000): w = clamp((d_off - (d_min - d_soft)) / (d_off - d_on), 0, 1)^3.
pub fn blend_weight<T: Real>(d_min: T, d_on: T, d_off: T, d_soft: T) -> T {
    ((d_off - (d_min - d_soft)) / (d_off - d_on))
        .max(T::zero())
        .min(T::one())
        .powi(3)
}

/// Hysteresis (seed 000): avoidance turns on below d_on and off above d_off; between them it
/// keeps its state. Without hysteresis it is simply d_min < d_on.
pub fn avoidance_state(active: bool, d_min: f64, d_on: f64, d_off: f64, hysteresis: bool) -> bool {
    if !hysteresis {
        return d_min < d_on;
    }
    if active { d_min <= d_off } else { d_min < d_on }
}

/// The vortex direction. Rule: rho is chosen once, when avoidance engages, and held until it
/// disengages: +1 (counter-clockwise around the obstacle) when the setpoint lies to the left
/// of the direction to the nearest obstacle or straight behind it, -1 when it lies to the right.
/// Reason: the seed's rule (the sign of the angle between the velocity and the obstacle
/// direction, evaluated every step) flips whenever the vehicle heads straight at the obstacle,
/// exactly when a decision matters; a decision held for the whole engagement cannot flip-flop,
/// and taking the setpoint's side sends the vehicle round the short way.
pub fn vortex_direction(vehicle: [f64; 2], nearest: [f64; 2], setpoint: [f64; 2]) -> f64 {
    let to_obstacle = [nearest[0] - vehicle[0], nearest[1] - vehicle[1]];
    let to_setpoint = [setpoint[0] - vehicle[0], setpoint[1] - vehicle[1]];
    let cross = to_obstacle[0] * to_setpoint[1] - to_obstacle[1] * to_setpoint[0];
    // the vortex carries the vehicle along u_tan = +90 deg from u_obs for rho = +1: that is
    // towards a setpoint on the left
    if cross >= 0.0 { 1.0 } else { -1.0 }
}

/// Saturation: |F| <= F_max, direction kept.
pub fn saturate<T: Real>(force: [T; 2], f_max: T) -> [T; 2] {
    let n = (force[0] * force[0] + force[1] * force[1]).sqrt();
    if n > f_max && n > T::zero() {
        [force[0] * f_max / n, force[1] * f_max / n]
    } else {
        force
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_values_by_hand() {
        // seed 000: k_rep = k_vor = 0.7, d_on = 0.3, d_off = 1.0
        assert_eq!(sigma(2.0_f64, 1.5, 0.4), 0.0);
        assert_eq!(sigma(0.2, 1.5, 0.4), 1.0);
        assert!((sigma(0.95_f64, 1.5, 0.4) - 0.5).abs() < 1e-15);
        let (rep, vor) = point_forces([0.0_f64, 0.0], [0.95, 0.0], 0.7, 0.7, 1.0, 1.5, 0.4);
        assert!((rep[0] + 0.7 * 0.125).abs() < 1e-15 && rep[1] == 0.0);
        assert!(vor[0].abs() < 1e-15 && (vor[1] - 0.7 * 0.125).abs() < 1e-15);
        assert_eq!(blend_weight(0.3_f64 + 0.2, 0.3, 1.0, 0.2), 1.0);
        assert_eq!(blend_weight(1.0 + 0.2, 0.3, 1.0, 0.2), 0.0);
        assert!((blend_weight(0.65_f64 + 0.2, 0.3, 1.0, 0.2) - 0.125).abs() < 1e-15);
    }

    #[test]
    fn hysteresis_switches_exactly_at_d_on_and_d_off() {
        assert!(!avoidance_state(false, 0.3, 0.3, 1.0, true));
        assert!(avoidance_state(false, 0.3 - 1e-12, 0.3, 1.0, true));
        assert!(avoidance_state(true, 1.0, 0.3, 1.0, true));
        assert!(!avoidance_state(true, 1.0 + 1e-12, 0.3, 1.0, true));
        assert!(avoidance_state(true, 0.6, 0.3, 1.0, true) && !avoidance_state(false, 0.6, 0.3, 1.0, true));
        assert!(!avoidance_state(true, 0.6, 0.3, 1.0, false));
    }

    #[test]
    fn blend_weight_is_continuous() {
        let mut previous = blend_weight(0.0_f64, 0.3, 1.0, 0.2);
        for k in 1..=2000 {
            let w: f64 = blend_weight(k as f64 * 1e-3, 0.3, 1.0, 0.2);
            assert!((w - previous).abs() < 0.01, "jump at {k}");
            previous = w;
        }
    }

    #[test]
    fn saturation_bound_and_vortex_side() {
        let f = saturate([3.0_f64, 4.0], 2.0);
        assert!((f[0].hypot(f[1]) - 2.0).abs() < 1e-15 && (f[0] / f[1] - 0.75).abs() < 1e-15);
        assert_eq!(saturate([0.3_f64, 0.4], 2.0), [0.3, 0.4]);
        // obstacle east, setpoint north-east (to the left of the obstacle direction): rho = +1,
        // and the vortex then points north
        assert_eq!(vortex_direction([0.0, 0.0], [1.0, 0.0], [3.0, 1.0]), 1.0);
        assert_eq!(vortex_direction([0.0, 0.0], [1.0, 0.0], [3.0, -1.0]), -1.0);
        let (_, vor) = point_forces([0.0_f64, 0.0], [1.0, 0.0], 1.0, 1.0, 1.0, 1.5, 0.4);
        assert!(vor[1] > 0.0);
    }
}
