//! Exact ray casts on an upright capped cylinder. parry3d casts rays on cylinders by GJK
//! iterations (errors of ~1e-8 m at grazing incidence); this solves the quadratic instead.

use nalgebra::Vector3;

/// An upright cylinder standing on z = 0: axis through (cx, cy), radius, height.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UprightCylinder {
    pub center: [f64; 2],
    pub radius: f64,
    pub height: f64,
}

impl UprightCylinder {
    fn contains(&self, p: &Vector3<f64>) -> bool {
        (p.x - self.center[0]).hypot(p.y - self.center[1]) <= self.radius && p.z >= 0.0 && p.z <= self.height
    }

    /// The first (distance, outward normal) along the ray within `max_distance`; a ray that
    /// starts inside hits at distance 0 with the normal of the nearest surface direction.
    pub fn cast_ray(
        &self,
        origin: &Vector3<f64>,
        direction: &Vector3<f64>,
        max_distance: f64,
    ) -> Option<(f64, Vector3<f64>)> {
        if self.contains(origin) {
            return Some((0.0, -direction));
        }
        let (ox, oy) = (origin.x - self.center[0], origin.y - self.center[1]);
        let mut best: Option<(f64, Vector3<f64>)> = None;
        let mut consider = |t: f64, normal: Vector3<f64>| {
            if t >= 0.0 && t <= max_distance && best.is_none_or(|(b, _)| t < b) {
                best = Some((t, normal));
            }
        };
        // the side: |o_xy + t d_xy|^2 = r^2, entering root, with z in [0, h]
        let a = direction.x * direction.x + direction.y * direction.y;
        if a > 0.0 {
            let b = ox * direction.x + oy * direction.y;
            let c = ox * ox + oy * oy - self.radius * self.radius;
            let discriminant = b * b - a * c;
            if discriminant >= 0.0 {
                let root = discriminant.sqrt();
                // numerically stable entering root (smaller t)
                let t = if b > 0.0 { c / (-b - root) } else { (-b - root) / a };
                let z = origin.z + t * direction.z;
                if (0.0..=self.height).contains(&z) {
                    let (hx, hy) = (ox + t * direction.x, oy + t * direction.y);
                    consider(t, Vector3::new(hx, hy, 0.0) / self.radius);
                }
            }
        }
        // the caps
        if direction.z != 0.0 {
            for (plane, normal_z) in [(self.height, 1.0), (0.0, -1.0)] {
                let t = (plane - origin.z) / direction.z;
                let (hx, hy) = (ox + t * direction.x, oy + t * direction.y);
                if hx.hypot(hy) <= self.radius && direction.z * normal_z < 0.0 {
                    consider(t, Vector3::new(0.0, 0.0, normal_z));
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grazing_side_top_and_inside() {
        let c = UprightCylinder {
            center: [0.0, 1.5],
            radius: 0.5,
            height: 3.0,
        };
        for x in [-0.49, -0.3, 0.0, 0.35, 0.4999] {
            let (t, n) = c
                .cast_ray(&Vector3::new(x, 0.0, 1.5), &Vector3::y(), 10.0)
                .unwrap_or_default();
            assert!((t - (1.5 - (0.25 - x * x).sqrt())).abs() < 1e-12, "{x}: {t}");
            assert!((n.norm() - 1.0).abs() < 1e-12 && n.y < 0.0);
        }
        assert!(c.cast_ray(&Vector3::new(0.51, 0.0, 1.5), &Vector3::y(), 10.0).is_none());
        let (t, n) = c
            .cast_ray(&Vector3::new(0.0, 1.5, 5.0), &(-Vector3::z()), 10.0)
            .unwrap_or_default();
        assert!((t - 2.0).abs() < 1e-15 && n == Vector3::z());
        assert_eq!(
            c.cast_ray(&Vector3::new(0.0, 1.5, 1.0), &Vector3::x(), 10.0)
                .map(|h| h.0),
            Some(0.0)
        );
        assert!(
            c.cast_ray(&Vector3::new(0.0, 0.0, 3.5), &Vector3::y(), 10.0).is_none(),
            "over the top"
        );
    }
}
