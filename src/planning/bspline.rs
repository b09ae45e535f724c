//! Seed 002, section 2.4 (path smoothing with B-spline): the clamped uniform B-spline
//! P_0(u) = sum_m P_0^m R_{m,l}(u) of degree l (the seed's l = 3) whose control points are the
//! waypoints, with R_{m,l} by the de Boor-Cox recursion; a C^(l-1) curve from the first waypoint
//! to the last. Knots: l + 1 zeros, 1, 2, .., M - l, then l + 1 copies of M - l + 1, so u runs
//! over [0, M - l + 1], one unit per span. Derivatives up to the third (the tracking
//! reference's velocity, acceleration and jerk) are the B-splines of the differenced control
//! points; and the clearance of the curve along dense samples.

use nalgebra::Vector3;

use crate::scene::World;

/// The highest degree accepted (the seed's is 3).
pub const MAX_DEGREE: usize = 7;
/// The most control points a curve may have.
pub const MAX_CONTROL_POINTS: usize = 1_000_000;
/// The most samples one clearance check may take.
pub const MAX_CLEARANCE_SAMPLES: usize = 10_000_000;
/// Consecutive control points closer than this are one repeated point [m].
pub const REPEATED_POINT: f64 = 1e-9;

/// Why a curve, or its timing, cannot be built or checked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BSplineError {
    #[error("degree {0} is out of range: 1 to {MAX_DEGREE}")]
    BadDegree(usize),
    #[error("{points} control points are too few for degree {degree}: at least degree + 1")]
    TooFewPoints { points: usize, degree: usize },
    #[error("{0} control points exceed the limit of {MAX_CONTROL_POINTS}")]
    TooManyPoints(usize),
    #[error("control point {0} is not finite")]
    NonFinite(usize),
    #[error("control points {0} and the next coincide (closer than {REPEATED_POINT} m)")]
    Repeated(usize),
    #[error("the sampling step {0} m must be finite and positive")]
    BadStep(f64),
    #[error("{0:e} clearance samples exceed the limit of {MAX_CLEARANCE_SAMPLES}")]
    TooManySamples(f64),
    #[error("the speed {0} m/s must be finite and positive")]
    BadSpeed(f64),
    #[error("the curve comes to a stop (|dP/du| = {speed:e} m) at u = {u}: it has no arc-length timing")]
    Stationary { u: f64, speed: f64 },
}

/// One B-spline: degree, control points, knots (points + degree + 1 of them).
#[derive(Clone, Debug, PartialEq)]
struct Level {
    degree: usize,
    points: Vec<Vector3<f64>>,
    knots: Vec<f64>,
}

impl Level {
    /// The knot span i (knots[i] <= u < knots[i + 1], degree <= i < points) holding u; the
    /// last one for u at the end.
    fn span(&self, u: f64) -> usize {
        let i = self.knots.partition_point(|&t| t <= u).saturating_sub(1);
        i.clamp(self.degree, self.points.len().saturating_sub(1))
    }

    /// The point at u: the degree + 1 non-zero basis functions of span i by the de Boor-Cox
    /// recursion in its triangular form (Piegl and Tiller, The NURBS Book, A2.2).
    fn at(&self, u: f64) -> Vector3<f64> {
        let p = self.degree;
        let i = self.span(u);
        let mut n = [0.0; MAX_DEGREE + 1];
        let (mut left, mut right) = ([0.0; MAX_DEGREE + 1], [0.0; MAX_DEGREE + 1]);
        n[0] = 1.0;
        for j in 1..=p {
            left[j] = u - self.knots[i + 1 - j];
            right[j] = self.knots[i + j] - u;
            let mut saved = 0.0;
            for r in 0..j {
                let temp = n[r] / (right[r + 1] + left[j - r]);
                n[r] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            n[j] = saved;
        }
        (0..=p).map(|j| self.points[i - p + j] * n[j]).sum()
    }

    /// The derivative curve: degree - 1, control points degree (P_{i+1} - P_i) /
    /// (t_{i+degree+1} - t_{i+1}), the knots without the first and the last.
    fn derivative(&self) -> Level {
        let p = self.degree;
        let points = (0..self.points.len() - 1)
            .map(|i| (self.points[i + 1] - self.points[i]) * (p as f64 / (self.knots[i + p + 1] - self.knots[i + 1])))
            .collect();
        Level {
            degree: p - 1,
            points,
            knots: self.knots[1..self.knots.len() - 1].to_vec(),
        }
    }
}

/// A clamped uniform B-spline curve and its derivative curves.
#[derive(Clone, Debug, PartialEq)]
pub struct BSpline {
    /// The curve, then its derivatives up to the third or the degree, whichever is lower.
    levels: Vec<Level>,
}

/// The curve's nearest approach to the scene ([`BSpline::min_clearance`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearanceSample {
    /// The smallest [`World::clearance`] among the samples [m].
    pub clearance: f64,
    /// Where: the parameter and the point.
    pub u: f64,
    pub point: Vector3<f64>,
}

impl BSpline {
    /// The curve of degree `degree` through the control points `points` (at least degree + 1,
    /// finite, no two consecutive ones the same).
    pub fn new(points: Vec<Vector3<f64>>, degree: usize) -> Result<Self, BSplineError> {
        if !(1..=MAX_DEGREE).contains(&degree) {
            return Err(BSplineError::BadDegree(degree));
        }
        let count = points.len();
        if count < degree + 1 {
            return Err(BSplineError::TooFewPoints { points: count, degree });
        }
        if count > MAX_CONTROL_POINTS {
            return Err(BSplineError::TooManyPoints(count));
        }
        if let Some(i) = points.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(BSplineError::NonFinite(i));
        }
        if let Some(i) = points.windows(2).position(|w| (w[1] - w[0]).norm() < REPEATED_POINT) {
            return Err(BSplineError::Repeated(i));
        }
        let end = (count - degree) as f64;
        let knots = (0..count + degree + 1)
            .map(|k| (k as f64 - degree as f64).clamp(0.0, end))
            .collect();
        let mut levels = vec![Level { degree, points, knots }];
        while levels.len() < 4 {
            let Some(last) = levels.last().filter(|l| l.degree > 0) else {
                break;
            };
            let next = last.derivative();
            levels.push(next);
        }
        Ok(Self { levels })
    }

    /// The seed's cubic (l = 3).
    pub fn cubic(points: Vec<Vector3<f64>>) -> Result<Self, BSplineError> {
        Self::new(points, 3)
    }

    fn curve(&self) -> &Level {
        &self.levels[0]
    }

    /// The degree l.
    pub fn degree(&self) -> usize {
        self.curve().degree
    }

    /// The control points P_0^m.
    pub fn points(&self) -> &[Vector3<f64>] {
        &self.curve().points
    }

    /// The knot vector.
    pub fn knots(&self) -> &[f64] {
        &self.curve().knots
    }

    /// The parameter's end: u runs over [0, end] (end = M - l + 1, the number of spans).
    pub fn end(&self) -> f64 {
        (self.curve().points.len() - self.curve().degree) as f64
    }

    /// R_{m,l}(u), the seed's basis function, by the de Boor-Cox recursion itself (for checks:
    /// 2^l terms; [`BSpline::derivatives`] evaluates the curve in O(l^2)). Zero for m beyond M.
    pub fn basis(&self, m: usize, u: f64) -> f64 {
        let curve = self.curve();
        if m >= curve.points.len() {
            return 0.0;
        }
        cox_de_boor(&curve.knots, m, curve.degree, u.clamp(0.0, self.end()), self.end())
    }

    /// Position and its first three derivatives in u at u (clamped to [0, end]); the
    /// derivatives above the degree are zero.
    pub fn derivatives(&self, u: f64) -> [Vector3<f64>; 4] {
        let u = u.clamp(0.0, self.end());
        let mut out = [Vector3::zeros(); 4];
        for (slot, level) in out.iter_mut().zip(&self.levels) {
            *slot = level.at(u);
        }
        out
    }

    /// The position at u (clamped to [0, end]).
    pub fn position(&self, u: f64) -> Vector3<f64> {
        self.curve().at(u.clamp(0.0, self.end()))
    }

    /// An upper bound of |dP/du|: the longest control point of the derivative curve (which
    /// holds dP/du in its convex hull).
    pub fn speed_bound(&self) -> f64 {
        self.levels
            .get(1)
            .map(|l| l.points.iter().map(|q| q.norm()).fold(0.0, f64::max))
            .unwrap_or(0.0)
    }

    /// The smallest [`World::clearance`] over samples of the curve at most `step` apart
    /// (uniform in u, as many as [`BSpline::speed_bound`] needs). The clearance is 1-Lipschitz,
    /// so the curve's true minimum is at most `step / 2` below the one returned.
    pub fn min_clearance(&self, world: &World, step: f64) -> Result<ClearanceSample, BSplineError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(BSplineError::BadStep(step));
        }
        let intervals = (self.end() * self.speed_bound() / step).ceil().max(1.0);
        if intervals.is_nan() || intervals >= MAX_CLEARANCE_SAMPLES as f64 {
            return Err(BSplineError::TooManySamples(intervals + 1.0));
        }
        let n = intervals as usize;
        let mut nearest = ClearanceSample {
            clearance: f64::INFINITY,
            u: 0.0,
            point: self.position(0.0),
        };
        for k in 0..=n {
            let u = self.end() * k as f64 / n as f64;
            let point = self.position(u);
            let clearance = world.clearance(&point);
            if clearance < nearest.clearance {
                nearest = ClearanceSample { clearance, u, point };
            }
        }
        Ok(nearest)
    }
}

/// R_{m,l}(u) on `knots` by the recursion R_{m,0} = 1 on [t_m, t_{m+1}) (the last non-empty
/// span also at u = end), R_{m,l} = (u - t_m) / (t_{m+l} - t_m) R_{m,l-1}
/// + (t_{m+l+1} - u) / (t_{m+l+1} - t_{m+1}) R_{m+1,l-1}, with 0 / 0 = 0.
fn cox_de_boor(knots: &[f64], m: usize, l: usize, u: f64, end: f64) -> f64 {
    let t = |i: usize| knots.get(i).copied().unwrap_or(end);
    if l == 0 {
        let inside = t(m) <= u && u < t(m + 1);
        let at_end = u == end && t(m) < end && t(m + 1) == end;
        return if inside || at_end { 1.0 } else { 0.0 };
    }
    let ratio = |num: f64, den: f64| if den > 0.0 { num / den } else { 0.0 };
    ratio(u - t(m), t(m + l) - t(m)) * cox_de_boor(knots, m, l - 1, u, end)
        + ratio(t(m + l + 1) - u, t(m + l + 1) - t(m + 1)) * cox_de_boor(knots, m + 1, l - 1, u, end)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::scene::{Obstacle, Scene, generate};

    /// A wiggly 3-D polygon of n points.
    fn points(n: usize) -> Vec<Vector3<f64>> {
        (0..n)
            .map(|i| {
                let x = i as f64;
                Vector3::new(x, (0.7 * x).sin() * 2.0, (0.3 * x).cos() + 0.1 * x * x)
            })
            .collect()
    }

    #[test]
    fn the_basis_functions_are_a_partition_of_unity_and_give_the_curve() {
        for degree in 1..=5 {
            let curve = BSpline::new(points(9), degree).unwrap();
            let n = 9;
            for k in 0..=200 {
                let u = curve.end() * k as f64 / 200.0;
                let basis: Vec<f64> = (0..n).map(|m| curve.basis(m, u)).collect();
                assert!(basis.iter().all(|&b| b >= 0.0), "degree {degree} u {u}");
                let sum: f64 = basis.iter().sum();
                assert!((sum - 1.0).abs() < 1e-12, "degree {degree} u {u}: {sum}");
                let by_basis: Vector3<f64> = curve.points().iter().zip(&basis).map(|(p, b)| p * *b).sum();
                assert!((by_basis - curve.position(u)).norm() < 1e-12, "degree {degree} u {u}");
            }
        }
    }

    #[test]
    fn the_clamped_curve_starts_and_ends_at_the_first_and_last_points() {
        for degree in 1..=MAX_DEGREE {
            let p = points(12);
            let curve = BSpline::new(p.clone(), degree).unwrap();
            assert!((curve.position(0.0) - p[0]).norm() < 1e-12);
            assert!((curve.position(curve.end()) - p[11]).norm() < 1e-12);
            assert_eq!(curve.end(), (12 - degree) as f64);
            // and leaves along the first leg, arrives along the last
            let [_, d0, ..] = curve.derivatives(0.0);
            assert!((d0.normalize() - (p[1] - p[0]).normalize()).norm() < 1e-12);
            let [_, d1, ..] = curve.derivatives(curve.end());
            assert!((d1.normalize() - (p[11] - p[10]).normalize()).norm() < 1e-12);
        }
    }

    #[test]
    fn the_derivatives_match_finite_differences() {
        let curve = BSpline::cubic(points(10)).unwrap();
        let h = 1e-5;
        for k in 0..70 {
            // inside the spans, away from the knots (the third derivative jumps there)
            let u = 0.05 + k as f64 * 0.1;
            if (u - u.round()).abs() < 2.0 * h {
                continue;
            }
            let d = curve.derivatives(u);
            let (m, p) = (curve.derivatives(u - h), curve.derivatives(u + h));
            for order in 1..4 {
                let fd = (p[order - 1] - m[order - 1]) / (2.0 * h);
                let error = (fd - d[order]).norm();
                assert!(error < 1e-6 * (1.0 + d[order].norm()), "order {order} u {u}: {error}");
            }
        }
        // above the degree the derivatives are zero; a line's second derivative too
        let line = BSpline::new(points(4), 1).unwrap();
        let d = line.derivatives(1.5);
        assert_eq!((d[2], d[3]), (Vector3::zeros(), Vector3::zeros()));
    }

    #[test]
    fn degenerate_inputs_are_errors() {
        let p = points(6);
        assert_eq!(BSpline::new(p.clone(), 0), Err(BSplineError::BadDegree(0)));
        assert_eq!(BSpline::new(p.clone(), 8), Err(BSplineError::BadDegree(8)));
        assert_eq!(
            BSpline::cubic(p[..3].to_vec()),
            Err(BSplineError::TooFewPoints { points: 3, degree: 3 })
        );
        assert!(BSpline::cubic(p[..4].to_vec()).is_ok());
        let mut repeated = p.clone();
        repeated[3] = repeated[2];
        assert_eq!(BSpline::cubic(repeated), Err(BSplineError::Repeated(2)));
        let mut nan = p.clone();
        nan[4].y = f64::NAN;
        assert_eq!(BSpline::cubic(nan), Err(BSplineError::NonFinite(4)));
        let mut infinite = p;
        infinite[0].z = f64::INFINITY;
        assert_eq!(BSpline::cubic(infinite), Err(BSplineError::NonFinite(0)));
        assert_eq!(
            BSpline::cubic(Vec::new()),
            Err(BSplineError::TooFewPoints { points: 0, degree: 3 })
        );
    }

    #[test]
    fn the_clearance_check_finds_the_nearest_approach() {
        let mut scene: Scene = generate::open_field();
        scene.obstacles = vec![Obstacle::Cylinder {
            center: [0.0, 2.0],
            radius: 0.5,
            height: 4.0,
        }];
        let world = World::new(scene);
        // a straight line along y = 0 at 1 m height: 1.5 m from the pillar at x = 0
        let line: Vec<_> = (0..5).map(|i| Vector3::new(-4.0 + 2.0 * i as f64, 0.0, 1.0)).collect();
        let curve = BSpline::cubic(line).unwrap();
        let nearest = curve.min_clearance(&world, 0.01).unwrap();
        assert!((nearest.clearance - 1.5).abs() < 1e-4, "{nearest:?}");
        assert!(nearest.point.x.abs() < 0.01, "{nearest:?}");
        assert_eq!(curve.min_clearance(&world, 0.0), Err(BSplineError::BadStep(0.0)));
        assert!(matches!(
            curve.min_clearance(&world, 1e-9),
            Err(BSplineError::TooManySamples(_))
        ));
    }
}
