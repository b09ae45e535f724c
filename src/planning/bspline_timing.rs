//! Seed 002, section 2.4 and Assumption 1: the leader's trajectory P_0(t), "smooth and
//! differentiable", as the B-spline of section 2.4 flown at a constant speed v along its arc
//! length. An arc-length table s(u) (Gauss-Legendre on 16 pieces of every knot span) and its
//! monotone inverse u(s) (safeguarded Newton inside the table's bracket) give u(t) with
//! s(u(t)) = v t, and the chain rule gives velocity, acceleration and jerk:
//! with sigma = |P'|, sigma' = P'.P'' / sigma, sigma'' = (|P''|^2 + P'.P''') / sigma - sigma'^2 /
//! sigma (primes in u), u_t = v / sigma, u_tt = -v^2 sigma' / sigma^3,
//! u_ttt = -v^3 (sigma'' / sigma^4 - 3 sigma'^2 / sigma^5), and
//! dP/dt = P' u_t, d2P/dt2 = P'' u_t^2 + P' u_tt, d3P/dt3 = P''' u_t^3 + 3 P'' u_t u_tt + P' u_ttt.
//! For the seed's cubic, the acceleration is continuous and the jerk jumps at the knots.

use nalgebra::Vector3;

use super::bspline::{BSpline, BSplineError};

/// Arc-length table pieces per knot span.
pub const ARC_PIECES_PER_SPAN: usize = 16;
/// The curve counts as stopped where |dP/du| falls below this fraction of its bound
/// ([`BSpline::speed_bound`]) at a table or quadrature point.
const STATIONARY: f64 = 1e-9;
/// Five-point Gauss-Legendre nodes and weights on [-1, 1].
const GAUSS_5: [(f64, f64); 5] = [
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.0, 0.568_888_888_888_888_9),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// A B-spline flown at constant speed.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstantSpeed {
    curve: BSpline,
    speed: f64,
    /// The table: parameters and the arc lengths up to them (both increasing, from 0).
    u: Vec<f64>,
    s: Vec<f64>,
}

/// The trajectory at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectorySample {
    /// Arc length flown [m] and the curve parameter there.
    pub arc_length: f64,
    pub parameter: f64,
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub jerk: Vector3<f64>,
}

/// The arc length of `curve` from u = a to u = b (five-point Gauss-Legendre).
fn arc(curve: &BSpline, a: f64, b: f64) -> f64 {
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    GAUSS_5
        .iter()
        .map(|&(x, w)| w * curve.derivatives(mid + half * x)[1].norm())
        .sum::<f64>()
        * half
}

impl ConstantSpeed {
    /// The timing of `curve` at `speed` [m/s]: an error for a bad speed or a curve that stops
    /// (|dP/du| = 0, a cusp) at a table or quadrature point.
    pub fn new(curve: BSpline, speed: f64) -> Result<Self, BSplineError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(BSplineError::BadSpeed(speed));
        }
        let pieces = curve.end() as usize * ARC_PIECES_PER_SPAN;
        let floor = STATIONARY * curve.speed_bound();
        let u: Vec<f64> = (0..=pieces).map(|k| curve.end() * k as f64 / pieces as f64).collect();
        let mut s = Vec::with_capacity(u.len());
        s.push(0.0);
        for w in u.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
            let checked = std::iter::once(a).chain(GAUSS_5.iter().map(|&(x, _)| mid + half * x));
            for at in checked.chain(std::iter::once(b)) {
                let speed = curve.derivatives(at)[1].norm();
                if speed.is_nan() || speed <= floor {
                    return Err(BSplineError::Stationary { u: at, speed });
                }
            }
            let total = s.last().copied().unwrap_or(0.0) + arc(&curve, a, b);
            s.push(total);
        }
        Ok(Self { curve, speed, u, s })
    }

    pub fn curve(&self) -> &BSpline {
        &self.curve
    }

    /// The speed v [m/s].
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The curve's arc length [m].
    pub fn length(&self) -> f64 {
        self.s.last().copied().unwrap_or(0.0)
    }

    /// The flight time length / v [s].
    pub fn duration(&self) -> f64 {
        self.length() / self.speed
    }

    /// The parameter u at arc length `s` (clamped to [0, length]): nondecreasing in s, exact
    /// at the table's points, within 1e-12 m of arc length between them.
    pub fn parameter_at(&self, s: f64) -> f64 {
        let s = if s.is_nan() { 0.0 } else { s.clamp(0.0, self.length()) };
        // the piece [u_k, u_{k+1}] with s_k <= s <= s_{k+1}
        let k = self
            .s
            .partition_point(|&x| x <= s)
            .saturating_sub(1)
            .min(self.u.len().saturating_sub(2));
        let (Some(&ua), Some(&ub), Some(&sa)) = (self.u.get(k), self.u.get(k + 1), self.s.get(k)) else {
            return 0.0;
        };
        let sb = self.s.get(k + 1).copied().unwrap_or(sa);
        if s <= sa {
            return ua;
        }
        if s >= sb {
            return ub;
        }
        let tolerance = 1e-12 * self.length().max(1.0);
        let (mut low, mut high) = (ua, ub);
        let mut u = ua + (s - sa) / (sb - sa) * (ub - ua);
        for _ in 0..100 {
            let f = sa + arc(&self.curve, ua, u) - s;
            if f.abs() <= tolerance {
                break;
            }
            if f > 0.0 {
                high = u;
            } else {
                low = u;
            }
            let newton = u - f / self.curve.derivatives(u)[1].norm();
            u = if newton > low && newton < high {
                newton
            } else {
                (low + high) / 2.0
            };
            if high - low <= f64::EPSILON * high.abs().max(1.0) {
                break;
            }
        }
        u
    }

    /// The trajectory at time `t` [s]: position, velocity, acceleration, jerk. Before 0 and
    /// after the duration it rests at the curve's first and last point (zero derivatives).
    pub fn at(&self, t: f64) -> TrajectorySample {
        let v = self.speed;
        let resting = |arc_length: f64, parameter: f64| TrajectorySample {
            arc_length,
            parameter,
            position: self.curve.position(parameter),
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            jerk: Vector3::zeros(),
        };
        if t.is_nan() || t < 0.0 {
            return resting(0.0, 0.0);
        }
        if t > self.duration() {
            return resting(self.length(), self.curve.end());
        }
        let arc_length = v * t;
        let u = self.parameter_at(arc_length);
        let [p, d1, d2, d3] = self.curve.derivatives(u);
        let sigma = d1.norm();
        let sigma_u = d1.dot(&d2) / sigma;
        let sigma_uu = (d2.norm_squared() + d1.dot(&d3)) / sigma - sigma_u * sigma_u / sigma;
        let u_t = v / sigma;
        let u_tt = -v * v * sigma_u / sigma.powi(3);
        let u_ttt = -v.powi(3) * (sigma_uu / sigma.powi(4) - 3.0 * sigma_u * sigma_u / sigma.powi(5));
        TrajectorySample {
            arc_length,
            parameter: u,
            position: p,
            velocity: d1 * u_t,
            acceleration: d2 * (u_t * u_t) + d1 * u_tt,
            jerk: d3 * u_t.powi(3) + d2 * (3.0 * u_t * u_tt) + d1 * u_ttt,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn wiggle() -> BSpline {
        let points = (0..9)
            .map(|i| {
                let x = i as f64;
                Vector3::new(x, (0.9 * x).sin() * 1.5, 0.2 * x + (0.4 * x).cos())
            })
            .collect();
        BSpline::cubic(points).unwrap()
    }

    #[test]
    fn the_speed_is_constant_and_the_arc_length_is_right() {
        // collinear control points: a straight line, its length the distance
        let line: Vec<_> = [0.0, 1.0, 3.0, 4.0, 7.0]
            .iter()
            .map(|&x| Vector3::new(x, 2.0 * x, 0.5))
            .collect();
        let timed = ConstantSpeed::new(BSpline::cubic(line).unwrap(), 2.0).unwrap();
        assert!((timed.length() - 7.0 * 5f64.sqrt()).abs() < 1e-10, "{}", timed.length());
        assert!((timed.duration() - timed.length() / 2.0).abs() < 1e-12);
        let timed = ConstantSpeed::new(wiggle(), 1.5).unwrap();
        let n = 500;
        for k in 0..=n {
            let t = timed.duration() * k as f64 / n as f64;
            let sample = timed.at(t);
            assert!(
                (sample.velocity.norm() - 1.5).abs() < 1e-9,
                "t {t}: {}",
                sample.velocity.norm()
            );
            // no tangential acceleration at constant speed
            assert!(sample.acceleration.dot(&sample.velocity).abs() < 1e-8, "t {t}");
        }
        let end = timed.at(timed.duration());
        assert!((end.position - timed.curve().points()[8]).norm() < 1e-9);
        assert_eq!(timed.at(-1.0).position, timed.curve().points()[0]);
        assert_eq!(timed.at(timed.duration() + 1.0).velocity, Vector3::zeros());
    }

    #[test]
    fn the_inverse_is_monotone_and_inverts() {
        let timed = ConstantSpeed::new(wiggle(), 1.0).unwrap();
        let mut previous = -1.0;
        for k in 0..=2000 {
            let s = timed.length() * k as f64 / 2000.0;
            let u = timed.parameter_at(s);
            assert!(u >= previous, "s {s}");
            previous = u;
            let back = timed_arc(&timed, 0.0, u);
            assert!((back - s).abs() < 1e-8, "s {s}: {back}");
        }
        assert_eq!(timed.parameter_at(f64::NAN), 0.0);
        assert_eq!(timed.parameter_at(1e9), timed.curve().end());
    }

    /// The arc length from a to b, in pieces of at most 1/64 in u.
    fn timed_arc(timed: &ConstantSpeed, a: f64, b: f64) -> f64 {
        let n = ((b - a) * 64.0).ceil().max(1.0) as usize;
        (0..n)
            .map(|k| {
                arc(
                    timed.curve(),
                    a + (b - a) * k as f64 / n as f64,
                    a + (b - a) * (k + 1) as f64 / n as f64,
                )
            })
            .sum()
    }

    #[test]
    fn velocity_acceleration_and_jerk_are_the_time_derivatives() {
        let timed = ConstantSpeed::new(wiggle(), 2.0).unwrap();
        let h = 1e-5;
        let mut checked = 0;
        for k in 1..200 {
            let t = timed.duration() * k as f64 / 200.0;
            let sample = timed.at(t);
            // the jerk jumps at the knots: stay away from them
            let u = sample.parameter;
            if (u - u.round()).abs() < 1e-3 {
                continue;
            }
            let (m, p) = (timed.at(t - h), timed.at(t + h));
            let fd = |a: Vector3<f64>, b: Vector3<f64>| (b - a) / (2.0 * h);
            let pairs = [
                (fd(m.position, p.position), sample.velocity),
                (fd(m.velocity, p.velocity), sample.acceleration),
                (fd(m.acceleration, p.acceleration), sample.jerk),
            ];
            for (order, (numeric, exact)) in pairs.iter().enumerate() {
                let error = (numeric - exact).norm();
                assert!(
                    error < 1e-5 * (1.0 + exact.norm()),
                    "t {t} order {}: {error}",
                    order + 1
                );
            }
            checked += 1;
        }
        assert!(checked > 150);
    }

    #[test]
    fn bad_speeds_and_cusps_are_errors() {
        assert_eq!(ConstantSpeed::new(wiggle(), 0.0), Err(BSplineError::BadSpeed(0.0)));
        assert!(matches!(
            ConstantSpeed::new(wiggle(), f64::NAN),
            Err(BSplineError::BadSpeed(_))
        ));
        // the Bezier (0,0), (1,1), (0,1), (1,0) stops at u = 1/2: a cusp
        let cusp = [[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]].map(|[x, y]| Vector3::new(x, y, 0.0));
        let error = ConstantSpeed::new(BSpline::cubic(cusp.to_vec()).unwrap(), 1.0);
        assert!(matches!(error, Err(BSplineError::Stationary { .. })), "{error:?}");
    }
}
