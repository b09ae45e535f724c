//! The smoothed path: straight pieces joined by quadratic Bezier corners, parametrized by arc
//! length, with a continuous (unwrapped) tangent angle.

use super::bezier::QuadraticBezier;
use super::effort::Effort;
use super::search::{CHECK_STEP, PlanError};
use crate::scene::{Scene, ground_clearance};

/// One piece of the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    Line { a: [f64; 2], b: [f64; 2] },
    Curve(QuadraticBezier),
}

/// Where the path is at one arc length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    pub position: [f64; 2],
    /// Unit tangent.
    pub tangent: [f64; 2],
    /// Unwrapped tangent angle [rad].
    pub heading: f64,
    /// Signed curvature [1/m].
    pub curvature: f64,
}

/// A path ready to be walked.
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothPath {
    pub segments: Vec<Segment>,
    /// Arc length at the start of each segment, and the total at the end.
    starts: Vec<f64>,
    /// Unwrapped heading at the start of each segment, and after the last.
    headings: Vec<f64>,
    pub closed: bool,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

fn wrap(angle: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    angle - two_pi * ((angle + std::f64::consts::PI) / two_pi).floor()
}

fn angle(v: [f64; 2]) -> f64 {
    v[1].atan2(v[0])
}

impl Segment {
    fn length(&self) -> f64 {
        match self {
            Segment::Line { a, b } => norm(sub(*b, *a)),
            Segment::Curve(curve) => curve.length_to(1.0),
        }
    }

    fn start_direction(&self) -> [f64; 2] {
        match self {
            Segment::Line { a, b } => sub(*b, *a),
            Segment::Curve(curve) => curve.derivative(0.0),
        }
    }

    /// The heading change along the segment (|turn| < pi for a corner).
    fn turn(&self) -> f64 {
        match self {
            Segment::Line { .. } => 0.0,
            Segment::Curve(curve) => wrap(angle(curve.derivative(1.0)) - angle(curve.derivative(0.0))),
        }
    }

    /// The point `s` metres along the segment of length `length`.
    fn at(&self, s: f64, length: f64, heading0: f64) -> PathPoint {
        match self {
            Segment::Line { a, b } => {
                let d = sub(*b, *a);
                let f = if length > 0.0 { s / length } else { 0.0 };
                let tangent = [d[0] / length, d[1] / length];
                PathPoint {
                    position: [a[0] + f * d[0], a[1] + f * d[1]],
                    tangent,
                    heading: heading0,
                    curvature: 0.0,
                }
            }
            Segment::Curve(curve) => {
                let t = curve.parameter_at(s, length);
                let d = curve.derivative(t);
                let speed = norm(d);
                PathPoint {
                    position: curve.point(t),
                    tangent: [d[0] / speed, d[1] / speed],
                    heading: heading0 + wrap(angle(d) - angle(curve.derivative(0.0))),
                    curvature: curve.curvature(t),
                }
            }
        }
    }
}

/// True when the curve keeps `clearance` (sampled about every CHECK_STEP of its length).
fn curve_clear(scene: &Scene, curve: &QuadraticBezier, clearance: f64, effort: &Effort) -> bool {
    let n = (curve.length_to(1.0) / CHECK_STEP).ceil().max(1.0) as usize;
    (0..=n).all(|k| {
        let p = curve.point(k as f64 / n as f64);
        effort.spend(scene.obstacles.len()) && ground_clearance(scene, p[0], p[1]) >= clearance
    })
}

/// The corner at `p` between the directions from `prev` and to `next`, as large as the two
/// half-segments allow, halved until it keeps `clearance` (None: leave the corner sharp).
fn corner(
    scene: &Scene,
    (prev, p, next): ([f64; 2], [f64; 2], [f64; 2]),
    clearance: f64,
    effort: &Effort,
) -> Option<QuadraticBezier> {
    let (din, dout) = (sub(p, prev), sub(next, p));
    let (lin, lout) = (norm(din), norm(dout));
    if lin == 0.0 || lout == 0.0 {
        return None;
    }
    let (uin, uout) = ([din[0] / lin, din[1] / lin], [dout[0] / lout, dout[1] / lout]);
    if (uin[0] * uout[1] - uin[1] * uout[0]).abs() < 1e-9 && uin[0] * uout[0] + uin[1] * uout[1] > 0.0 {
        return None; // straight on: nothing to round
    }
    let mut d = 0.5 * lin.min(lout);
    while d > 1e-6 {
        let curve = QuadraticBezier {
            a: [p[0] - d * uin[0], p[1] - d * uin[1]],
            p,
            c: [p[0] + d * uout[0], p[1] + d * uout[1]],
        };
        if curve_clear(scene, &curve, clearance, effort) {
            return Some(curve);
        }
        d *= 0.5;
    }
    None
}

/// Builds the path through `points`, rounding every corner with a quadratic Bezier when
/// `rounded` (each corner uses at most half of each adjacent straight piece, so corners never
/// overlap, and is rounded less where the full curve would come closer than `clearance` to an
/// obstacle). A `closed` path also rounds the corner where it returns to its start. Fails when
/// `effort` runs out.
pub fn smooth(
    scene: &Scene,
    points: &[[f64; 2]],
    clearance: f64,
    (rounded, closed): (bool, bool),
    effort: &Effort,
) -> Result<SmoothPath, PlanError> {
    let n = points.len();
    let corner_at = |i: usize| -> Option<QuadraticBezier> {
        if !rounded || n < 3 {
            return None;
        }
        let (prev, next) = match (i, closed) {
            (0, true) => (points[n - 2], points[1]),
            (0, false) => return None,
            (i, false) if i + 1 == n => return None,
            (i, true) if i + 1 == n => return None, // the same corner as at 0
            (i, _) => (points[i - 1], points[i + 1]),
        };
        corner(scene, (prev, points[i], next), clearance, effort)
    };
    let corners: Vec<Option<QuadraticBezier>> = (0..n).map(corner_at).collect();
    effort.check()?;
    let mut segments = Vec::new();
    let start = corners.first().copied().flatten().map(|c| c.c).unwrap_or(points[0]);
    let mut cursor = start;
    for i in 1..n {
        let c = if closed && i + 1 == n { corners[0] } else { corners[i] };
        let entry = c.map(|c| c.a).unwrap_or(points[i]);
        if norm(sub(entry, cursor)) > 0.0 {
            segments.push(Segment::Line { a: cursor, b: entry });
        }
        if let Some(curve) = c {
            segments.push(Segment::Curve(curve));
            cursor = curve.c;
        } else {
            cursor = points[i];
        }
    }
    let mut starts = vec![0.0];
    for s in &segments {
        let last = starts.last().copied().unwrap_or(0.0);
        starts.push(last + s.length());
    }
    let mut headings = vec![segments.first().map(|s| angle(s.start_direction())).unwrap_or(0.0)];
    for s in &segments {
        let last = headings.last().copied().unwrap_or(0.0);
        headings.push(last + s.turn());
    }
    Ok(SmoothPath {
        segments,
        starts,
        headings,
        closed,
    })
}

impl SmoothPath {
    /// Total arc length [m].
    pub fn length(&self) -> f64 {
        self.starts.last().copied().unwrap_or(0.0)
    }

    /// The path at arc length `s` (clamped to the ends; wrapped, with whole laps of heading,
    /// on a closed path).
    pub fn at(&self, s: f64) -> PathPoint {
        let total = self.length();
        if self.segments.is_empty() || total <= 0.0 {
            return PathPoint {
                position: [0.0, 0.0],
                tangent: [1.0, 0.0],
                heading: 0.0,
                curvature: 0.0,
            };
        }
        let lap_turn = self.headings.last().copied().unwrap_or(0.0) - self.headings[0];
        let (s, laps) = if self.closed {
            let laps = (s / total).floor();
            (s - laps * total, laps)
        } else {
            (s.clamp(0.0, total), 0.0)
        };
        let index = match self.starts.binary_search_by(|x| x.total_cmp(&s)) {
            Ok(i) => i.min(self.segments.len() - 1),
            Err(i) => i.saturating_sub(1).min(self.segments.len() - 1),
        };
        let length = self.starts[index + 1] - self.starts[index];
        let mut point = self.segments[index].at(s - self.starts[index], length, self.headings[index]);
        point.heading += laps * lap_turn;
        point
    }

    /// Points every `step` metres of arc length (for plots and clearance checks).
    pub fn sample(&self, step: f64) -> Vec<[f64; 2]> {
        let n = (self.length() / step).ceil().max(1.0) as usize;
        (0..=n)
            .map(|k| self.at(self.length() * k as f64 / n as f64).position)
            .collect()
    }
}
