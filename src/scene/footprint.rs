//! Ground-plane distances for a walker: the 2-D distance from a point to the footprint of
//! every obstacle that reaches into the walking height.

use super::format::{Obstacle, Scene};

/// The person's height [m]: obstacles entirely above it do not block the walk.
pub const PERSON_HEIGHT: f64 = 1.8;

/// Signed 2-D distance from (x, y) to the footprint of `obstacle` (negative inside).
pub fn footprint_distance(obstacle: &Obstacle, x: f64, y: f64) -> f64 {
    match obstacle {
        Obstacle::Cylinder { center, radius, .. }
        | Obstacle::Sphere {
            center: [center @ .., _],
            radius,
        } => (x - center[0]).hypot(y - center[1]) - radius,
        Obstacle::Box {
            center,
            half_extents,
            yaw,
        } => {
            let (s, c) = yaw.sin_cos();
            let (dx, dy) = (x - center[0], y - center[1]);
            let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
            let (qx, qy) = (u.abs() - half_extents[0], v.abs() - half_extents[1]);
            let outside = qx.max(0.0).hypot(qy.max(0.0));
            outside + qx.max(qy).min(0.0)
        }
    }
}

/// True when the obstacle reaches into the walking height [0, PERSON_HEIGHT].
pub fn blocks_walker(obstacle: &Obstacle) -> bool {
    obstacle.z_range().0 <= PERSON_HEIGHT
}

/// The walker's clearance at (x, y): the smallest footprint distance (infinite when nothing
/// blocks), and the distance to the scene's bounds if that is smaller.
pub fn ground_clearance(scene: &Scene, x: f64, y: f64) -> f64 {
    let b = &scene.bounds;
    let to_bounds = (x - b.min[0]).min(b.max[0] - x).min(y - b.min[1]).min(b.max[1] - y);
    scene
        .obstacles
        .iter()
        .filter(|o| blocks_walker(o))
        .map(|o| footprint_distance(o, x, y))
        .fold(to_bounds, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn footprints_are_signed_distances() {
        let c = Obstacle::Cylinder {
            center: [1.0, 1.0],
            radius: 0.5,
            height: 2.0,
        };
        assert!((footprint_distance(&c, 3.0, 1.0) - 1.5).abs() < 1e-15);
        assert!((footprint_distance(&c, 1.2, 1.0) + 0.3).abs() < 1e-15);
        let b = Obstacle::Box {
            center: [0.0, 0.0, 1.0],
            half_extents: [2.0, 1.0, 1.0],
            yaw: std::f64::consts::FRAC_PI_2,
        };
        assert!((footprint_distance(&b, 0.0, 3.0) - 1.0).abs() < 1e-12); // turned: the long side is along y
        assert!((footprint_distance(&b, 0.0, 0.0) + 1.0).abs() < 1e-12);
        assert!((footprint_distance(&b, 2.0, 3.0) - 2f64.sqrt()).abs() < 1e-12);
    }
}
