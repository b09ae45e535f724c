//! The obstacles of a scene as parry3d shapes inside one `Compound`, whose bounding-volume
//! hierarchy makes a ray cast or a distance query cost O(log n) in the number of obstacles.

use nalgebra::Vector3;
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::{PointQuery, Ray};
use parry3d_f64::shape::{Ball, Compound, Cuboid, Cylinder, SharedShape};

use super::convert::{from_parry, to_parry};
use super::cylinder::UprightCylinder;
use super::format::{Obstacle, Scene};

/// The first obstacle surface along a ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Distance from the ray origin [m].
    pub distance: f64,
    /// The hit point (world) [m].
    pub point: Vector3<f64>,
    /// The outward surface normal at the hit point (world).
    pub normal: Vector3<f64>,
}

/// A scene ready for queries. An empty scene answers "no hit" and infinite clearance.
#[derive(Clone)]
pub struct World {
    pub scene: Scene,
    compound: Option<Compound>,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "World({}, {} obstacles)",
            self.scene.name,
            self.scene.obstacles.len()
        )
    }
}

/// The parry shape and pose of one obstacle (parry's cylinder axis is y: turn it to z).
fn shape_of(obstacle: &Obstacle) -> (Pose, SharedShape) {
    match obstacle {
        Obstacle::Cylinder { center, radius, height } => (
            Pose::from_parts(
                Vector::new(center[0], center[1], height / 2.0),
                Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2),
            ),
            SharedShape::new(Cylinder::new(height / 2.0, *radius)),
        ),
        Obstacle::Box {
            center,
            half_extents,
            yaw,
        } => (
            Pose::from_parts(
                Vector::new(center[0], center[1], center[2]),
                Rotation::from_rotation_z(*yaw),
            ),
            SharedShape::new(Cuboid::new(Vector::new(
                half_extents[0],
                half_extents[1],
                half_extents[2],
            ))),
        ),
        Obstacle::Sphere { center, radius } => (
            Pose::from_translation(Vector::new(center[0], center[1], center[2])),
            SharedShape::new(Ball::new(*radius)),
        ),
    }
}

impl World {
    /// Builds the shapes and their hierarchy.
    pub fn new(scene: Scene) -> Self {
        let shapes: Vec<_> = scene.obstacles.iter().map(shape_of).collect();
        let compound = (!shapes.is_empty()).then(|| Compound::new(shapes));
        Self { scene, compound }
    }

    /// The first surface hit by the ray from `origin` along the unit vector `direction`
    /// within `max_distance`. A ray that starts inside an obstacle hits at distance 0.
    ///
    /// parry's hierarchy picks the candidates; each candidate is cast exactly: boxes and
    /// spheres by parry (slabs, quadratic), cylinders by [`UprightCylinder`].
    pub fn cast_ray(&self, origin: &Vector3<f64>, direction: &Vector3<f64>, max_distance: f64) -> Option<RayHit> {
        let compound = self.compound.as_ref()?;
        let ray = Ray::new(to_parry(origin), to_parry(direction));
        let exact = |leaf: u32, best: f64| -> Option<(f64, Vector3<f64>)> {
            let index = leaf as usize;
            match self.scene.obstacles.get(index)? {
                Obstacle::Cylinder { center, radius, height } => UprightCylinder {
                    center: *center,
                    radius: *radius,
                    height: *height,
                }
                .cast_ray(origin, direction, best),
                _ => {
                    let (pose, shape) = compound.shapes().get(index)?;
                    let hit = shape.cast_ray_and_get_normal(pose, &ray, best, true)?;
                    Some((hit.time_of_impact, from_parry(hit.normal)))
                }
            }
        };
        let (leaf, distance) = compound
            .bvh()
            .cast_ray(&ray, max_distance, |leaf, best| exact(leaf, best).map(|h| h.0))?;
        let (_, normal) = exact(leaf, max_distance)?;
        Some(RayHit {
            distance,
            point: origin + direction * distance,
            normal,
        })
    }

    /// Exact distance from `point` to the nearest obstacle surface; negative inside an obstacle
    /// (minus the distance to the nearest surface). Infinite for an empty scene.
    pub fn clearance(&self, point: &Vector3<f64>) -> f64 {
        let Some(compound) = self.compound.as_ref() else {
            return f64::INFINITY;
        };
        let p = to_parry(point);
        let projection = compound.project_point(&Pose::IDENTITY, p, false);
        let distance = (projection.point - p).length();
        if compound.contains_point(&Pose::IDENTITY, p) {
            -distance
        } else {
            distance
        }
    }
}
