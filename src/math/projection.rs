//! The exact Euclidean projection of a point onto a convex polygon given by half-planes, in
//! two dimensions: min |a - a0|^2 subject to n_i . a >= b_i.
//!
//! Method: Seidel's incremental algorithm for low-dimensional LP-type problems (R. Seidel,
//! "Small-dimensional linear programming and convex hulls made easy", Discrete Comput. Geom.
//! 6, 1991), with the strictly convex objective in place of the linear one. The constraints are
//! taken in the given order; the optimum of the first k is kept; when constraint k+1 is
//! violated the new optimum lies on its line, where it is a one-dimensional projection onto an
//! interval bounded by the earlier constraints. It is exact and finite (at most n(n+1)/2
//! constraint visits, no iteration stopped by a tolerance). The only tolerance, [`ROUNDING`],
//! keeps a point that satisfies a constraint up to rounding from being re-projected.
//!
//! Generic over [`Real`]: with a fixed active set the result is a smooth function of a0, n
//! and b, so dual numbers carry its exact derivative.

use crate::model::Real;

/// Constraint violations and empty intervals below this size [units of a] are rounding.
pub const ROUNDING: f64 = 1e-12;

/// One half-plane n . a >= b with a unit normal n.
#[derive(Clone, Copy, Debug)]
pub struct HalfPlane<T> {
    pub normal: [T; 2],
    pub bound: T,
}

/// The projection, or `None` when the half-planes have no common point.
pub fn project<T: Real>(a0: [T; 2], planes: &[HalfPlane<T>]) -> Option<[T; 2]> {
    let dot = |n: [T; 2], a: [T; 2]| n[0] * a[0] + n[1] * a[1];
    let mut x = a0;
    for (k, plane) in planes.iter().enumerate() {
        if dot(plane.normal, x) >= plane.bound - T::from(ROUNDING) {
            continue;
        }
        // on the line n . a = b: a = p0 + t d, p0 = b n, d = n turned by +90 deg
        let n = plane.normal;
        let p0 = [plane.bound * n[0], plane.bound * n[1]];
        let d = [-n[1], n[0]];
        let (mut low, mut high) = (T::from(f64::NEG_INFINITY), T::from(f64::INFINITY));
        for earlier in &planes[..k] {
            let along = dot(earlier.normal, d);
            let rest = earlier.bound - dot(earlier.normal, p0);
            if along.abs() <= T::from(ROUNDING) {
                if rest > T::from(ROUNDING) {
                    return None;
                }
            } else if along > T::zero() {
                low = low.max(rest / along);
            } else {
                high = high.min(rest / along);
            }
        }
        if low > high + T::from(ROUNDING) {
            return None;
        }
        let unconstrained = d[0] * (a0[0] - p0[0]) + d[1] * (a0[1] - p0[1]);
        let t = if unconstrained < low {
            low
        } else if unconstrained > high {
            high
        } else {
            unconstrained
        };
        x = [p0[0] + t * d[0], p0[1] + t * d[1]];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use super::*;
    use crate::math::rng::SplitMix64;

    fn plane(angle: f64, bound: f64) -> HalfPlane<f64> {
        HalfPlane {
            normal: [angle.cos(), angle.sin()],
            bound,
        }
    }

    /// Brute force: the best of a0, every single-line projection and every vertex that is
    /// feasible.
    fn brute(a0: [f64; 2], planes: &[HalfPlane<f64>]) -> Option<[f64; 2]> {
        let feasible = |a: [f64; 2]| {
            planes
                .iter()
                .all(|p| p.normal[0] * a[0] + p.normal[1] * a[1] >= p.bound - 1e-9)
        };
        let mut candidates = vec![a0];
        for p in planes {
            let s = p.normal[0] * a0[0] + p.normal[1] * a0[1] - p.bound;
            candidates.push([a0[0] - s * p.normal[0], a0[1] - s * p.normal[1]]);
        }
        for (i, p) in planes.iter().enumerate() {
            for q in &planes[i + 1..] {
                let det = p.normal[0] * q.normal[1] - p.normal[1] * q.normal[0];
                if det.abs() > 1e-12 {
                    candidates.push([
                        (p.bound * q.normal[1] - q.bound * p.normal[1]) / det,
                        (p.normal[0] * q.bound - q.normal[0] * p.bound) / det,
                    ]);
                }
            }
        }
        candidates.into_iter().filter(|&a| feasible(a)).min_by(|a, b| {
            let da = (a[0] - a0[0]).powi(2) + (a[1] - a0[1]).powi(2);
            let db = (b[0] - a0[0]).powi(2) + (b[1] - a0[1]).powi(2);
            da.total_cmp(&db)
        })
    }

    #[test]
    fn equals_brute_force_on_random_polygons() {
        let mut rng = SplitMix64::new(11);
        let (mut solved, mut empty) = (0, 0);
        for _ in 0..4000 {
            let n = 1 + (rng.next_u64() % 12) as usize;
            let planes: Vec<_> = (0..n)
                .map(|_| plane(rng.uniform(-3.2, 3.2), rng.uniform(-2.0, 1.0)))
                .collect();
            let a0 = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
            match (project(a0, &planes), brute(a0, &planes)) {
                (Some(a), Some(b)) => {
                    solved += 1;
                    assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9, "{a:?} {b:?}");
                }
                (None, None) => empty += 1,
                (a, b) => panic!("projection {a:?}, brute force {b:?} for {planes:?} from {a0:?}"),
            }
        }
        assert!(solved > 1000 && empty > 100, "{solved} solved, {empty} empty");
    }

    #[test]
    fn a_feasible_point_is_its_own_projection() {
        let planes = [plane(0.0, -1.0), plane(1.5, -1.0)];
        assert_eq!(project([0.3, 0.2], &planes), Some([0.3, 0.2]));
        let a = project([-2.0, 0.0], &planes).unwrap();
        assert!((a[0] + 1.0).abs() < 1e-15 && a[1].abs() < 1e-15);
    }
}
