//! The safety filter between the position loop and the attitude loop: the horizontal
//! acceleration closest to the one the tracking law commands that keeps every remembered or
//! detected obstacle point outside the body radius plus a margin.
//!
//! Barrier per point o (planar): h = |p - o| - epsilon, epsilon = body radius + margin. h has
//! relative degree 2 in the commanded acceleration a of the double integrator p'' = a:
//! h' = n . v and h'' = n . a + (|v|^2 - (n . v)^2) / |p - o|, n = (p - o) / |p - o|. The
//! exponential CBF condition (Nguyen & Sreenath, "Exponential control barrier functions for
//! enforcing high relative-degree safety-critical constraints", ACC 2016) with both poles at
//! -lambda, h'' + 2 lambda h' + lambda^2 h >= 0, is one half-plane in a per point:
//! n . a >= -(|v|^2 - (n . v)^2) / |p - o| - 2 lambda h' - lambda^2 h. It keeps
//! {h >= 0, h' + lambda h >= 0} forward invariant (Ames et al., "Control barrier functions:
//! theory and applications", ECC 2019), so h >= 0 holds as long as the half-planes can be met.
//!
//! Input delay: the attitude loop and the motors realize a commanded acceleration some 0.1 s
//! late, so the conditions are imposed at the state predicted that far ahead with the
//! acceleration the vehicle has now (the predictor of Molnar, Kiss, Ames & Orosz,
//! "Safety-critical control with input delay in dynamic environment", IEEE TCST 2022):
//! p + v tau + a tau^2 / 2, v + a tau. The barrier reported is the one at the present state.
//!
//! The tilt limit is four more half-planes: |a| <= g max_tilt along the heading and across it
//! (the box the cascade's tilt clamp allows), so the filtered command is never clipped after
//! the filter. The result is the exact Euclidean projection of the command onto all of them
//! ([`crate::math::projection`], Seidel's algorithm; no iterative solver). When they have no
//! common point the tilt limit is dropped (the attitude loop clips what is left); when even
//! the obstacle half-planes alone have none (the vehicle pinched between points on opposite
//! sides), the filter brakes: a = -2 lambda v.

use crate::math::projection::{HalfPlane, project};
use crate::model::Real;

/// The most half-planes one evaluation takes: the tilt box and every point that can bind.
pub const MAX_CONSTRAINTS: usize = 4 + 2 * (super::memory::MEMORY_CAPACITY + 8);

/// The filter's settings.
#[derive(Clone, Copy, Debug)]
pub struct SafetyParams<T> {
    /// epsilon: body radius plus margin [m].
    pub radius: T,
    /// How much farther than epsilon the filter keeps the remembered points [m]: the sag of
    /// the surface between two samples (see [`sampling_margin`]).
    pub sampling_margin: T,
    /// lambda: the double pole of the barrier dynamics [1/s].
    pub rate: T,
    /// The acceleration the tilt limit allows along each heading-frame axis [m/s^2].
    pub accel_limit: T,
    /// tau: how far ahead the conditions are imposed [s] (the loop's delay).
    pub delay: T,
}

/// The sag of a surface between two remembered samples `spacing` apart, seen from a body
/// at `radius` from both: radius - sqrt(radius^2 - spacing^2 / 4) (the memory keeps samples at
/// least the merge radius apart and a ray refreshes them, so two neighbours on a surface lie
/// within about twice the merge radius). Keeping the samples this much farther than epsilon
/// keeps the surface between them at epsilon or more.
pub fn sampling_margin(radius: f64, spacing: f64) -> f64 {
    let half = (spacing / 2.0).min(radius);
    radius - (radius * radius - half * half).sqrt()
}

/// How many half-planes [`Planes`] holds inline: the tilt box and 16 points' two conditions.
const INLINE: usize = 4 + 32;

/// The half-planes of one evaluation, up to [`MAX_CONSTRAINTS`] (more are not taken). The
/// first [`INLINE`] are held in a small array and the full-size one is only filled when more
/// bind, so a call does not zero the worst case's 6.6 kB (nor allocate).
struct Planes<T> {
    inline: [HalfPlane<T>; INLINE],
    all: Option<[HalfPlane<T>; MAX_CONSTRAINTS]>,
    len: usize,
}

impl<T: Real> Planes<T> {
    fn new(zero: T) -> Self {
        Self {
            inline: [HalfPlane {
                normal: [zero; 2],
                bound: zero,
            }; INLINE],
            all: None,
            len: 0,
        }
    }

    fn push(&mut self, plane: HalfPlane<T>) {
        if self.len < INLINE {
            self.inline[self.len] = plane;
        } else if self.len < MAX_CONSTRAINTS {
            let all = self.all.get_or_insert_with(|| {
                let mut all = [plane; MAX_CONSTRAINTS];
                all[..INLINE].copy_from_slice(&self.inline);
                all
            });
            all[self.len] = plane;
        } else {
            return;
        }
        self.len += 1;
    }

    fn as_slice(&self) -> &[HalfPlane<T>] {
        match &self.all {
            Some(all) => &all[..self.len],
            None => &self.inline[..self.len],
        }
    }
}

fn speed<T: Real>(v: [T; 2]) -> T {
    let squared = v[0] * v[0] + v[1] * v[1];
    if squared > T::zero() { squared.sqrt() } else { T::zero() }
}

/// What the filter returns.
#[derive(Clone, Copy, Debug)]
pub struct Filtered<T> {
    /// The filtered horizontal acceleration [m/s^2], world frame.
    pub acceleration: [T; 2],
    /// min over the points of h [m].
    pub barrier: T,
    /// |filtered - nominal within the tilt box| [m/s^2]: what the obstacles changed.
    pub correction: T,
    /// False when the constraints had no common point (tilt limit dropped, or braking).
    pub feasible: bool,
}

/// Filters `nominal` at `position`, `velocity`, the present `acceleration` (world, planar)
/// and heading `yaw` against `points` (world, planar). `barrier_floor` is the barrier when no point is known (d_min -
/// epsilon, the free range of the rays). With `enforce` false the command passes unchanged
/// and only the barrier is measured (the ablation).
#[allow(clippy::too_many_arguments)]
pub fn filter<T: Real>(
    nominal: [T; 2],
    position: [T; 2],
    velocity: [T; 2],
    acceleration: [T; 2],
    yaw: T,
    points: impl Iterator<Item = [T; 2]>,
    barrier_floor: T,
    p: &SafetyParams<T>,
    enforce: bool,
) -> Filtered<T> {
    let (s, c) = (yaw.sin(), yaw.cos());
    let limit = p.accel_limit;
    let zero = T::zero();
    let mut planes = Planes::new(zero);
    for normal in [[c, s], [-c, -s], [-s, c], [s, -c]] {
        planes.push(HalfPlane { normal, bound: -limit });
    }
    let mut barrier = barrier_floor;
    // a half-plane whose bound is below -sqrt(2) limit holds everywhere in the box
    let never_binds = -limit * T::from(std::f64::consts::SQRT_2);
    let lambda = p.rate;
    let tau = p.delay;
    let half_tau2 = tau * tau / T::from(2.0);
    let ahead = [
        position[0] + velocity[0] * tau + acceleration[0] * half_tau2,
        position[1] + velocity[1] * tau + acceleration[1] * half_tau2,
    ];
    let predicted = [velocity[0] + acceleration[0] * tau, velocity[1] + acceleration[1] * tau];
    let states = [(position, velocity), (ahead, predicted)];
    // a point binds only if its bound exceeds never_binds; with d >= epsilon that needs
    // lambda^2 h < 2 lambda |v| + |v|^2 / epsilon + sqrt(2) limit: farther points are skipped
    // without a square root (the barrier takes the nearest point's distance, squared until then)
    let fastest = speed(velocity).max(speed(predicted)).re();
    let (lambda_f, radius_f) = (lambda.re(), (p.radius + p.sampling_margin).re());
    let shift = speed(velocity).re() * tau.re() + speed(acceleration).re() * half_tau2.re();
    let reach = radius_f
        + (2.0 * lambda_f * fastest + fastest * fastest / p.radius.re().max(1e-3) - never_binds.re())
            / (lambda_f * lambda_f)
        + shift
        + 1e-6;
    let mut nearest2 = T::from(f64::MAX);
    for point in points {
        let now2 = (position[0] - point[0]).powi(2) + (position[1] - point[1]).powi(2);
        if now2 < nearest2 {
            nearest2 = now2;
        }
        if !enforce || now2.re() > reach * reach {
            continue;
        }
        for (at, v) in states {
            let (dx, dy) = (at[0] - point[0], at[1] - point[1]);
            let d = (dx * dx + dy * dy).sqrt();
            if d <= T::from(1e-9) {
                continue;
            }
            let h = d - p.radius - p.sampling_margin;
            let normal = [dx / d, dy / d];
            let h_dot = normal[0] * v[0] + normal[1] * v[1];
            let speed2 = v[0] * v[0] + v[1] * v[1];
            let bound = -(speed2 - h_dot * h_dot) / d - T::from(2.0) * lambda * h_dot - lambda * lambda * h;
            if bound > never_binds {
                planes.push(HalfPlane { normal, bound });
            }
        }
    }
    if nearest2.re() < f64::MAX {
        barrier = barrier.min(nearest2.sqrt() - p.radius);
    }
    if !enforce {
        return Filtered {
            acceleration: nominal,
            barrier,
            correction: zero,
            feasible: true,
        };
    }
    // the nominal within the tilt box (what the cascade would fly without the filter)
    let (forward, left) = (c * nominal[0] + s * nominal[1], -s * nominal[0] + c * nominal[1]);
    let inside = forward.abs() <= limit && left.abs() <= limit;
    let (forward, left) = (forward.max(-limit).min(limit), left.max(-limit).min(limit));
    // inside the box the nominal is its own projection (taken as is: no rounding from the turn)
    let boxed = if inside {
        nominal
    } else {
        [c * forward - s * left, s * forward + c * left]
    };
    let planes = planes.as_slice();
    let (acceleration, feasible) = match project(nominal, planes) {
        Some(a) => (a, true),
        None => match project(nominal, &planes[4..]) {
            Some(a) => (a, false),
            None => (
                [
                    -T::from(2.0) * lambda * velocity[0],
                    -T::from(2.0) * lambda * velocity[1],
                ],
                false,
            ),
        },
    };
    let (ex, ey) = (acceleration[0] - boxed[0], acceleration[1] - boxed[1]);
    let squared = ex * ex + ey * ey;
    Filtered {
        acceleration,
        barrier,
        // |.| has no derivative at 0: there the correction's is taken as 0 (a subgradient)
        correction: if squared > zero { squared.sqrt() } else { zero },
        feasible,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: SafetyParams<f64> = SafetyParams {
        radius: 0.4,
        sampling_margin: 0.0,
        rate: 2.0,
        accel_limit: 3.0,
        delay: 0.0,
    };

    #[test]
    fn leaves_a_safe_command_alone_and_brakes_before_a_wall() {
        // nothing near: the command passes (within the tilt box)
        let f = filter(
            [1.0, 0.5],
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0; 2],
            0.0,
            std::iter::empty(),
            4.6,
            &P,
            true,
        );
        assert!(f.feasible && f.correction < 1e-12 && f.acceleration == [1.0, 0.5]);
        // a point 1 m ahead, closing at 1.5 m/s: h = 0.6, h' = -1.5, so -a_x >= 6 - 2.4:
        // braking at 3.6 m/s^2 is more than the 3 m/s^2 box: the box is dropped
        let f = filter(
            [1.0, 0.0],
            [0.0, 0.0],
            [1.5, 0.0],
            [0.0; 2],
            0.0,
            [[1.0, 0.0]].into_iter(),
            4.6,
            &P,
            true,
        );
        assert!(!f.feasible && (f.acceleration[0] + 3.6).abs() < 1e-12, "{f:?}");
        assert!((f.barrier - 0.6).abs() < 1e-12);
        // slower, at 0.5 m/s: -a_x >= 2 - 2.4, so a_x <= 0.4, inside the box
        let f = filter(
            [1.0, 0.0],
            [0.0, 0.0],
            [0.5, 0.0],
            [0.0; 2],
            0.0,
            [[1.0, 0.0]].into_iter(),
            4.6,
            &P,
            true,
        );
        assert!(f.feasible && (f.acceleration[0] - 0.4).abs() < 1e-12, "{f:?}");
        assert!((f.correction - 0.6).abs() < 1e-12);
    }

    #[test]
    fn every_point_condition_holds_after_the_filter() {
        // wall points 0.7 m to the north, moving east along it at 1 m/s, commanded towards it
        let wall: Vec<[f64; 2]> = (-10..=10).map(|k| [k as f64 * 0.1, 0.7]).collect();
        let (v, command) = ([1.0, 0.0], [1.0, 2.0]);
        let f = filter(
            command,
            [0.0, 0.0],
            v,
            [0.0; 2],
            0.0,
            wall.iter().copied(),
            4.6,
            &P,
            true,
        );
        assert!(f.feasible && f.acceleration[1] < 1.0, "{f:?}");
        for o in &wall {
            let (dx, dy) = (-o[0], -o[1]);
            let d = dx.hypot(dy);
            let n = [dx / d, dy / d];
            let h_dot = n[0] * v[0] + n[1] * v[1];
            let h_ddot = n[0] * f.acceleration[0] + n[1] * f.acceleration[1] + (1.0 - h_dot * h_dot) / d;
            assert!(
                h_ddot + 2.0 * P.rate * h_dot + P.rate * P.rate * (d - P.radius) >= -1e-9,
                "{o:?}"
            );
        }
    }
}
