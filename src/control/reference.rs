//! The reference stage of seed 000 ("Target kinematics and follow strategy", "Obstacle
//! avoidance"): the setpoint's velocity and the avoidance field as a reference shift, with the
//! seed's heuristics (blending, smoothing, saturation; the hysteresis is the discrete mode).

use super::avoidance::{blend_weight, point_forces, saturate};
use crate::model::Real;

/// The avoidance field's parameters (seed 000's symbols).
#[derive(Clone, Copy, Debug)]
pub struct FieldParams<T> {
    pub k_rep: T,
    pub k_vor: T,
    pub d_influence: T,
    pub d_full: T,
    pub d_on: f64,
    pub d_off: f64,
    pub d_soft: T,
    /// The seed's smoothing factor a at the sample period (time constant = period / a).
    pub smoothing_factor: T,
    pub sample_period: T,
    pub f_max: T,
}

/// The heuristics of seed 000, each switchable (all off = the seed's unstable second scenario).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Heuristics {
    pub avoidance: bool,
    pub blending: bool,
    pub hysteresis: bool,
    pub smoothing: bool,
    pub saturation: bool,
}

impl Heuristics {
    /// Every heuristic on.
    pub const ALL: Self = Self {
        avoidance: true,
        blending: true,
        hysteresis: true,
        smoothing: true,
        saturation: true,
    };
    /// The seed's "no heuristics" scenario: the field acts, unblended, unsmoothed, unbounded.
    pub const NONE: Self = Self {
        avoidance: true,
        blending: false,
        hysteresis: false,
        smoothing: false,
        saturation: false,
    };
}

/// The field at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Field<T> {
    /// Raw repulsive and vortex sums over the detected points.
    pub f_rep: [T; 2],
    pub f_vor: [T; 2],
    /// Blend weight w.
    pub weight: T,
    /// The shift applied to the reference (after blending, smoothing, saturation).
    pub applied: [T; 2],
    /// d(smoothed force)/dt: the smoothing state's derivative.
    pub force_rate: [T; 2],
}

/// The avoidance field over the detected points (`hits`, planar, world frame), gated by the
/// mode (`active`, vortex direction `rho`), blended by `d_min`, smoothed through the state
/// `smoothed` and saturated, each heuristic as `h` switches it.
#[allow(clippy::too_many_arguments)]
pub fn avoidance_field<T: Real>(
    p: &FieldParams<T>,
    h: &Heuristics,
    vehicle: [T; 2],
    hits: &[[T; 3]; 8],
    hit: &[bool; 8],
    d_min: T,
    smoothed: [T; 2],
    active: bool,
    rho: f64,
) -> Field<T> {
    let zero = T::zero();
    let (mut f_rep, mut f_vor) = ([zero; 2], [zero; 2]);
    if h.avoidance && active {
        for (point, &detected) in hits.iter().zip(hit) {
            if detected {
                let (rep, vor) = point_forces(
                    vehicle,
                    [point[0], point[1]],
                    p.k_rep,
                    p.k_vor,
                    T::from(rho),
                    p.d_influence,
                    p.d_full,
                );
                for i in 0..2 {
                    f_rep[i] += rep[i];
                    f_vor[i] += vor[i];
                }
            }
        }
    }
    let weight = if h.blending {
        blend_weight(d_min, T::from(p.d_on), T::from(p.d_off), p.d_soft)
    } else {
        T::one()
    };
    let blended = [weight * (f_rep[0] + f_vor[0]), weight * (f_rep[1] + f_vor[1])];
    let time_constant = p.sample_period / p.smoothing_factor;
    let force_rate = [
        (blended[0] - smoothed[0]) / time_constant,
        (blended[1] - smoothed[1]) / time_constant,
    ];
    let filtered = if h.smoothing { smoothed } else { blended };
    let applied = if h.saturation {
        saturate(filtered, p.f_max)
    } else {
        filtered
    };
    Field {
        f_rep,
        f_vor,
        weight,
        applied,
        force_rate,
    }
}
