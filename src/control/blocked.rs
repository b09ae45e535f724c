//! Blocked: when the trail leads through a gap the drone does not fit, or the safety filter
//! holds the drone without progress, the drone holds its position and says so; it resumes by
//! itself when the trail ahead becomes passable. Safety never depends on this logic (the
//! filter runs either way); it is liveness and reporting (follow-avoid-anchors §6.4).
//!
//! The trail ahead is the drone's way onto the trail (to the newest crumb within `reach` that is
//! not newer than the setpoint) and the trail from there up to the setpoint. A gap is narrow when the trail
//! ahead crosses the segment between two remembered points closer than 2 epsilon (body radius
//! plus margin, on both sides): the person walked between them, the drone cannot.

use std::ops::Deref;

use super::memory::{MEMORY_CAPACITY, Remembered};
use super::trail::{TRAIL_CAPACITY, Trail};

/// A crumb this close to the drone [m] counts as where the drone is on the trail.
pub const REACH: f64 = 1.0;
/// Stall: the filter's correction above this [m/s^2] ...
pub const STALL_CORRECTION: f64 = 0.5;
/// ... with the drone slower than this [m/s] ...
pub const STALL_SPEED: f64 = 0.2;
/// ... and the setpoint farther than this [m].
pub const STALL_DISTANCE: f64 = 0.3;
/// After a stall without a narrow gap, the drone tries again after this long blocked [s].
pub const RETRY_AFTER: f64 = 2.0;

/// The blocked state (discrete, in the FMU's store).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockedState {
    pub blocked: bool,
    /// Where the drone holds while blocked.
    pub hold: [f64; 2],
    /// How long the stall condition has held [s].
    pub stall_time: f64,
    /// How long the drone has been blocked [s].
    pub blocked_time: f64,
}

/// The most points the trail ahead holds: the drone, every crumb and the setpoint.
pub const AHEAD_CAPACITY: usize = TRAIL_CAPACITY + 2;

/// Up to `N` planar points held inline, so a sample allocates nothing; collecting more keeps
/// the first `N` (every use below is bounded by a capacity: the trail's, the memory's).
#[derive(Clone, Copy, Debug)]
pub struct Points<const N: usize> {
    points: [[f64; 2]; N],
    len: usize,
}

impl<const N: usize> FromIterator<[f64; 2]> for Points<N> {
    fn from_iter<I: IntoIterator<Item = [f64; 2]>>(iter: I) -> Self {
        let mut points = [[0.0; 2]; N];
        let mut len = 0;
        for (slot, point) in points.iter_mut().zip(iter) {
            *slot = point;
            len += 1;
        }
        Self { points, len }
    }
}

impl<const N: usize> Deref for Points<N> {
    type Target = [[f64; 2]];

    fn deref(&self) -> &[[f64; 2]] {
        &self.points[..self.len]
    }
}

/// The trail ahead of `drone`, in walking order: the drone, the crumb it joins the trail at,
/// the crumbs after it, and the `setpoint`; empty when no crumb not newer than the setpoint is
/// within [`REACH`].
pub fn trail_ahead(
    trail: &Trail,
    setpoint_newer: usize,
    setpoint: [f64; 2],
    drone: [f64; 2],
) -> Points<AHEAD_CAPACITY> {
    let start = (setpoint_newer..trail.len()).find(|&k| {
        let c = trail.crumb(k);
        (c[0] - drone[0]).powi(2) + (c[1] - drone[1]).powi(2) <= REACH * REACH
    });
    let Some(start) = start else {
        return std::iter::empty().collect();
    };
    let crumbs = (setpoint_newer..=start).rev().map(|k| trail.crumb(k));
    std::iter::once(drone).chain(crumbs).chain([setpoint]).collect()
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// True when segments ab and cd cross (touching counts).
fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (cross(a, b, c), cross(a, b, d));
    let (d3, d4) = (cross(c, d, a), cross(c, d, b));
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && !(d1 == 0.0 && d2 == 0.0)
}

fn squared_distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ab, ap) = ([b[0] - a[0], b[1] - a[1]], [p[0] - a[0], p[1] - a[1]]);
    let length2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if length2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1]) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (ap[0] - t * ab[0]).powi(2) + (ap[1] - t * ab[1]).powi(2)
}

/// True when `path` crosses a segment between two `points` closer than `width`. The points
/// are the obstacle memory's: only the first [`MEMORY_CAPACITY`] near the path are paired.
pub fn narrow_gap(path: &[[f64; 2]], points: &[Remembered], width: f64) -> bool {
    // a point farther than `width` from the path's bounding box along x or y is farther than
    // `width` from every segment: it is culled before the segments are measured. The 1 % to
    // spare covers the rounding of the distance below (far smaller at the scene's scales)
    let reach = 1.01 * width.abs();
    let (low, high) = path.iter().fold(([f64::MAX; 2], [f64::MIN; 2]), |(lo, hi), p| {
        ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
    });
    let near: Points<MEMORY_CAPACITY> = points
        .iter()
        .map(|m| [m.x, m.y])
        .filter(|p| (0..2).all(|k| p[k] >= low[k] - reach && p[k] <= high[k] + reach))
        .filter(|&p| {
            path.windows(2)
                .any(|s| squared_distance_to_segment(p, s[0], s[1]) < width * width)
        })
        .collect();
    for (i, &a) in near.iter().enumerate() {
        for &b in &near[i + 1..] {
            if (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) < width * width
                && path.windows(2).any(|s| segments_cross(a, b, s[0], s[1]))
            {
                return true;
            }
        }
    }
    false
}

/// What the blocked logic sees at one sample.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    pub drone: [f64; 2],
    pub speed: f64,
    pub setpoint: [f64; 2],
    pub correction: f64,
    /// A narrow gap on the trail ahead (or, while blocked, no trail ahead within reach).
    pub gap_ahead: bool,
    pub dt: f64,
}

/// One sample of the blocked logic; `stall_limit` is how long a stall must last.
pub fn step(state: &BlockedState, x: &Progress, stall_limit: f64) -> BlockedState {
    let stalled = x.correction > STALL_CORRECTION
        && x.speed < STALL_SPEED
        && (x.setpoint[0] - x.drone[0]).hypot(x.setpoint[1] - x.drone[1]) > STALL_DISTANCE;
    let stall_time = if stalled { state.stall_time + x.dt } else { 0.0 };
    if !state.blocked {
        let blocked = x.gap_ahead || (stalled && stall_time >= stall_limit);
        return BlockedState {
            blocked,
            hold: if blocked { x.drone } else { state.hold },
            stall_time,
            blocked_time: 0.0,
        };
    }
    let blocked_time = state.blocked_time + x.dt;
    let near = (x.setpoint[0] - state.hold[0]).hypot(x.setpoint[1] - state.hold[1]) <= STALL_DISTANCE;
    let resume = !x.gap_ahead && (near || blocked_time >= RETRY_AFTER);
    BlockedState {
        blocked: !resume,
        hold: state.hold,
        stall_time: 0.0,
        blocked_time: if resume { 0.0 } else { blocked_time },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, y: f64) -> Remembered {
        Remembered { x, y, seen: 0.0 }
    }

    /// The bounding-box cull changes no answer: against the pairing of every near point, on
    /// random paths and points (gaps and clear ones), a fifth of them with a negative width.
    #[test]
    fn the_cull_gives_the_answer_of_pairing_every_near_point() {
        let reference = |path: &[[f64; 2]], points: &[Remembered], width: f64| {
            let near: Vec<[f64; 2]> = points
                .iter()
                .map(|m| [m.x, m.y])
                .filter(|&p| {
                    path.windows(2)
                        .any(|s| squared_distance_to_segment(p, s[0], s[1]) < width * width)
                })
                .collect();
            near.iter().enumerate().any(|(i, &a)| {
                near[i + 1..].iter().any(|&b| {
                    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) < width * width
                        && path.windows(2).any(|s| segments_cross(a, b, s[0], s[1]))
                })
            })
        };
        let mut rng = crate::math::rng::SplitMix64::new(7);
        let (mut gaps, mut clear) = (0, 0);
        for k in 0..2000 {
            let path: Vec<[f64; 2]> = (0..1 + (rng.uniform(0.0, 6.0) as usize))
                .map(|_| [rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)])
                .collect();
            // a negative width means its magnitude (the test squares it)
            let width = rng.uniform(0.2, 1.2) * if k % 5 == 0 { -1.0 } else { 1.0 };
            let points: Vec<Remembered> = (0..(rng.uniform(0.0, 40.0) as usize))
                .map(|_| at(rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5)))
                .collect();
            let expected = reference(&path, &points, width);
            assert_eq!(
                narrow_gap(&path, &points, width),
                expected,
                "{path:?} {points:?} {width}"
            );
            if expected {
                gaps += 1;
            } else {
                clear += 1;
            }
        }
        assert!(gaps > 200 && clear > 200, "{gaps} gaps, {clear} clear");
    }

    #[test]
    fn a_door_narrower_than_the_drone_is_a_narrow_gap() {
        let path = [[-2.0, 0.0], [0.0, 0.0], [2.0, 0.0]];
        // door posts at y = +-0.35: 0.7 m apart, the drone needs 0.8
        assert!(narrow_gap(&path, &[at(0.0, 0.35), at(0.0, -0.35)], 0.8));
        // a 0.9 m door is passable
        assert!(!narrow_gap(&path, &[at(0.0, 0.45), at(0.0, -0.45)], 0.8));
        // two points on the same side are not a gap
        assert!(!narrow_gap(&path, &[at(0.0, 0.35), at(0.3, 0.35)], 0.8));
    }

    #[test]
    fn a_stall_blocks_and_holds_then_the_person_coming_back_resumes() {
        let mut s = BlockedState {
            blocked: false,
            hold: [0.0; 2],
            stall_time: 0.0,
            blocked_time: 0.0,
        };
        let stuck = Progress {
            drone: [1.0, 2.0],
            speed: 0.05,
            setpoint: [3.0, 2.0],
            correction: 2.0,
            gap_ahead: false,
            dt: 0.002,
        };
        for _ in 0..149 {
            s = step(&s, &stuck, 0.3);
        }
        assert!(!s.blocked);
        s = step(&s, &stuck, 0.3);
        assert!(s.blocked && s.hold == [1.0, 2.0]);
        s = step(&s, &stuck, 0.3);
        assert!(s.blocked);
        let back = Progress {
            setpoint: [1.1, 2.0],
            ..stuck
        };
        assert!(!step(&s, &back, 0.3).blocked);
        // a narrow gap keeps it blocked even with the setpoint near
        assert!(
            step(
                &s,
                &Progress {
                    gap_ahead: true,
                    ..back
                },
                0.3
            )
            .blocked
        );
    }
}
