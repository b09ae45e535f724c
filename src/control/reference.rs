//! The reference stage of seed 000 ("Target kinematics and follow strategy", "Obstacle
//! avoidance"): the setpoint's velocity and the avoidance field as a reference shift, with the
//! seed's heuristics (blending, smoothing, saturation; the hysteresis is the discrete mode).

use super::avoidance::{blend_weight, point_forces, saturate};
use crate::model::{Real, Variable};

crate::parameter_set! {
    /// The avoidance field's parameters (seed 000's symbols) and the controller's sample
    /// period, at which the seed's smoothing factor applies.
    pub struct FieldParams {
        k_rep = Variable::parameter("k_rep", 3.0, "m", "Repulsive gain k_rep: reference shift at full strength (seed 000: 0.7 in CoppeliaSim units)").min(0.0).max(1000.0),
        k_vor = Variable::parameter("k_vor", 1.5, "m", "Vortex gain k_vor: tangential reference shift at full strength (seed 000: 0.7)").min(0.0).max(1000.0),
        d_influence = Variable::parameter("d_influence", 2.5, "m", "Influence radius d0 of the field, from the vehicle center").min(0.001).max(1000.0),
        d_full = Variable::parameter("d_full", 0.8, "m", "Distance at which sigma(d) reaches 1 (full strength)").min(0.0).max(1000.0),
        d_on = Variable::parameter("d_on", 1.5, "m", "Avoidance turns on when d_min falls below d_on (seed 000: 0.3 in its units)").min(0.0).max(1000.0),
        d_off = Variable::parameter("d_off", 2.2, "m", "Avoidance turns off when d_min exceeds d_off; must exceed d_on (seed 000: 1.0)").min(0.0).max(1000.0),
        d_soft = Variable::parameter("d_soft", 0.2, "m", "Blending buffer d_soft").min(0.0).max(1000.0),
        smoothing_factor = Variable::parameter("smoothing_factor", 0.02, "1", "Force smoothing a in F_k = (1 - a) F_k-1 + a F_raw at the sample period (time constant period / a = 0.1 s; the seed's 0.4 at its 50 ms step is 0.125 s)").min(1e-06).max(1.0),
        sample_period = Variable::parameter("sample_period", 0.002, "s", "Controller sample period. Co-Simulation: the discrete update (memory, trail, blocked, hysteresis) and one Euler step of the continuous states happen at the instants k * sample_period only, whatever the communication step; between samples the states hold, and every output is recomputed from the current inputs and the held states when it is read (read outputs after doStep, after setting the inputs). Model Exchange: a time event at every k * sample_period").min(1e-05).max(1.0),
        f_max = Variable::parameter("f_max", 2.5, "m", "Saturation F_max of the avoidance reference shift").min(0.0).max(1000.0),
    }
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
        blend_weight(d_min, T::from(p.d_on.re()), T::from(p.d_off.re()), p.d_soft)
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
