//! Quadratic Bezier curves with exact tangents and an arc length accurate to round-off.

/// B(t) = (1-t)^2 a + 2 (1-t) t p + t^2 c, t in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadraticBezier {
    pub a: [f64; 2],
    pub p: [f64; 2],
    pub c: [f64; 2],
}

/// 8-point Gauss-Legendre nodes and weights on [-1, 1].
const GAUSS: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

impl QuadraticBezier {
    /// The point at parameter t.
    pub fn point(&self, t: f64) -> [f64; 2] {
        let (u, v, w) = ((1.0 - t) * (1.0 - t), 2.0 * (1.0 - t) * t, t * t);
        [
            u * self.a[0] + v * self.p[0] + w * self.c[0],
            u * self.a[1] + v * self.p[1] + w * self.c[1],
        ]
    }

    /// dB/dt.
    pub fn derivative(&self, t: f64) -> [f64; 2] {
        let d = |i: usize| 2.0 * (1.0 - t) * (self.p[i] - self.a[i]) + 2.0 * t * (self.c[i] - self.p[i]);
        [d(0), d(1)]
    }

    /// d2B/dt2 (constant).
    pub fn second_derivative(&self) -> [f64; 2] {
        let d = |i: usize| 2.0 * (self.c[i] - 2.0 * self.p[i] + self.a[i]);
        [d(0), d(1)]
    }

    fn speed(&self, t: f64) -> f64 {
        let d = self.derivative(t);
        d[0].hypot(d[1])
    }

    /// Arc length from 0 to t (8-point Gauss-Legendre on 4 sub-intervals).
    pub fn length_to(&self, t: f64) -> f64 {
        let pieces = 4;
        let h = t / pieces as f64;
        (0..pieces)
            .map(|k| {
                let mid = (k as f64 + 0.5) * h;
                GAUSS
                    .iter()
                    .map(|(x, w)| w * self.speed(mid + 0.5 * h * x))
                    .sum::<f64>()
                    * 0.5
                    * h
            })
            .sum()
    }

    /// The parameter at arc length s (Newton's method, safeguarded by bisection).
    pub fn parameter_at(&self, s: f64, total: f64) -> f64 {
        let (mut low, mut high) = (0.0, 1.0);
        let mut t = (s / total).clamp(0.0, 1.0);
        for _ in 0..60 {
            let error = self.length_to(t) - s;
            if error.abs() <= 1e-14 * total.max(1.0) {
                break;
            }
            if error > 0.0 {
                high = t;
            } else {
                low = t;
            }
            let speed = self.speed(t);
            let newton = t - error / speed;
            t = if speed > 0.0 && newton > low && newton < high {
                newton
            } else {
                0.5 * (low + high)
            };
        }
        t
    }

    /// Signed curvature at t: (B' x B'') / |B'|^3.
    pub fn curvature(&self, t: f64) -> f64 {
        let (d, dd) = (self.derivative(t), self.second_derivative());
        let speed = d[0].hypot(d[1]);
        (d[0] * dd[1] - d[1] * dd[0]) / (speed * speed * speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_length_of_a_straight_bezier_and_its_inverse() {
        let line = QuadraticBezier {
            a: [0.0, 0.0],
            p: [1.0, 0.0],
            c: [3.0, 0.0],
        };
        assert!((line.length_to(1.0) - 3.0).abs() < 1e-14);
        let t = line.parameter_at(1.7, 3.0);
        assert!((line.point(t)[0] - 1.7).abs() < 1e-13);
        let corner = QuadraticBezier {
            a: [0.0, 0.0],
            p: [1.0, 0.0],
            c: [1.0, 1.0],
        };
        let total = corner.length_to(1.0);
        // |B'| = 2 sqrt((1-t)^2 + t^2), whose integral over [0, 1] is 1 + asinh(1) / sqrt(2)
        let exact = 1.0 + 1f64.asinh() / 2f64.sqrt();
        assert!((total - exact).abs() < 1e-13, "{total} vs {exact}");
        let t = corner.parameter_at(0.4 * total, total);
        assert!((corner.length_to(t) - 0.4 * total).abs() < 1e-13);
    }
}
