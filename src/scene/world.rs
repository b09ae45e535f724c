//! The obstacles of a scene as parry3d shapes inside one `Compound`, whose bounding-volume
//! hierarchy makes a ray cast or a distance query cost O(log n) in the number of obstacles.

use nalgebra::Vector3;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::{PointQuery, Ray, RayCast};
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

/// One obstacle's nearest surface point to a query point ([`World::nearest_points`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// The nearest point of the obstacle's surface (world) [m].
    pub point: Vector3<f64>,
    /// Distance from the query point to it; negative when the query point is inside [m].
    pub distance: f64,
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
        let (leaf, distance) = compound.bvh().cast_ray(&ray, max_distance, |leaf, best| {
            self.exact_hit(compound, leaf, &ray, best).map(|h| h.0)
        })?;
        let (_, normal) = self.exact_hit(compound, leaf, &ray, max_distance)?;
        Some(RayHit {
            distance,
            point: origin + direction * distance,
            normal,
        })
    }

    /// The exact hit (distance, normal) of `ray` on obstacle `leaf` within `best`: boxes and
    /// spheres by parry (slabs, quadratic), cylinders by [`UprightCylinder`].
    fn exact_hit(&self, compound: &Compound, leaf: u32, ray: &Ray, best: f64) -> Option<(f64, Vector3<f64>)> {
        let index = leaf as usize;
        match self.scene.obstacles.get(index)? {
            Obstacle::Cylinder { center, radius, height } => UprightCylinder {
                center: *center,
                radius: *radius,
                height: *height,
            }
            .cast_ray(&from_parry(ray.origin), &from_parry(ray.dir), best),
            _ => {
                let (pose, shape) = compound.shapes().get(index)?;
                let hit = shape.cast_ray_and_get_normal(pose, ray, best, true)?;
                Some((hit.time_of_impact, from_parry(hit.normal)))
            }
        }
    }

    /// The obstacles whose bounding boxes come within `radius` of `center`: the rays a sensor
    /// casts from there then test only these, all in one walk of the hierarchy
    /// ([`Nearby::cast_rays`]), instead of each ray descending it.
    pub fn near(&self, center: &Vector3<f64>, radius: f64) -> Nearby<'_> {
        let reach = Vector3::repeat(radius);
        Nearby {
            world: self,
            query: Aabb::new(to_parry(&(center - reach)), to_parry(&(center + reach))),
        }
    }

    /// The nearest surface point of each obstacle whose surface lies within `radius` of
    /// `center`, closest first, written into `out`; returns how many (at most `out.len()`: the
    /// farther ones are left out). One walk of the hierarchy over the obstacles whose bounding
    /// boxes come within `radius`, each projected exactly (parry).
    pub fn nearest_points(&self, center: &Vector3<f64>, radius: f64, out: &mut [SurfacePoint]) -> usize {
        let Some(compound) = self.compound.as_ref() else {
            return 0;
        };
        let reach = Vector3::repeat(radius.max(0.0));
        let query = Aabb::new(to_parry(&(center - reach)), to_parry(&(center + reach)));
        let p = to_parry(center);
        let mut count = 0;
        for leaf in compound.bvh().intersect_aabb(&query) {
            let Some((pose, shape)) = compound.shapes().get(leaf as usize) else {
                continue;
            };
            let projection = shape.project_point(pose, p, false);
            let gap = (projection.point - p).length();
            let found = SurfacePoint {
                point: from_parry(projection.point),
                distance: if projection.is_inside { -gap } else { gap },
            };
            if found.distance > radius {
                continue;
            }
            // insertion into the sorted prefix; a full array drops its farthest
            let at = out[..count].partition_point(|q| q.distance <= found.distance);
            if at >= out.len() {
                continue;
            }
            count = (count + 1).min(out.len());
            out.copy_within(at..count - 1, at + 1);
            out[at] = found;
        }
        count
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

/// The obstacles near a point ([`World::near`]): those whose bounding boxes meet `query`.
#[derive(Debug)]
pub struct Nearby<'a> {
    world: &'a World,
    query: Aabb,
}

/// One ray of a [`Nearby::cast_rays`] query: from `origin` along the unit vector `direction`,
/// at most `max_distance`.
#[derive(Clone, Copy, Debug)]
pub struct RayQuery {
    pub origin: Vector3<f64>,
    pub direction: Vector3<f64>,
    pub max_distance: f64,
}

impl Nearby<'_> {
    /// [`World::cast_ray`] for a ray whose whole length (`max_distance` from `origin`) stays
    /// within the radius given to [`World::near`]: the same first hit, from the nearby
    /// obstacles only (any surface the ray reaches is inside that radius).
    pub fn cast_ray(&self, origin: &Vector3<f64>, direction: &Vector3<f64>, max_distance: f64) -> Option<RayHit> {
        let [hit] = self.cast_rays(&[RayQuery {
            origin: *origin,
            direction: *direction,
            max_distance,
        }]);
        hit
    }

    /// [`Nearby::cast_ray`] of every ray in `rays`, in one walk of the hierarchy: each nearby
    /// obstacle is tested against every ray in turn (so each ray meets the obstacles in the
    /// walk's order, as it would alone), and nothing is collected on the way.
    pub fn cast_rays<const N: usize>(&self, rays: &[RayQuery; N]) -> [Option<RayHit>; N] {
        let Some(compound) = self.world.compound.as_ref() else {
            return [None; N];
        };
        let parry_rays = rays.map(|r| Ray::new(to_parry(&r.origin), to_parry(&r.direction)));
        let mut first: [Option<(f64, Vector3<f64>)>; N] = [None; N];
        for leaf in compound.bvh().intersect_aabb(&self.query) {
            for ((ray, query), first) in parry_rays.iter().zip(rays).zip(&mut first) {
                self.closer_hit(compound, leaf, ray, query.max_distance, first);
            }
        }
        std::array::from_fn(|k| {
            first[k].map(|(distance, normal)| RayHit {
                distance,
                point: rays[k].origin + rays[k].direction * distance,
                normal,
            })
        })
    }

    /// Replaces `first` (distance, normal) by the hit of `ray` on obstacle `leaf` when that one
    /// is closer (or `first` is none yet and it lies within `max_distance`).
    fn closer_hit(
        &self,
        compound: &Compound,
        leaf: u32,
        ray: &Ray,
        max_distance: f64,
        first: &mut Option<(f64, Vector3<f64>)>,
    ) {
        let best = first.map_or(max_distance, |(distance, _)| distance);
        // the bounding box first: most nearby obstacles are beside the ray
        let reaches = compound
            .aabbs()
            .get(leaf as usize)
            .is_some_and(|aabb| aabb.intersects_local_ray(ray, best));
        if !reaches {
            return;
        }
        if let Some(hit) = self.world.exact_hit(compound, leaf, ray, best)
            && first.is_none_or(|(distance, _)| hit.0 < distance)
        {
            *first = Some(hit);
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::math::rng::SplitMix64;
    use crate::scene::format::Bounds;
    use crate::scene::generate::open_field;

    /// The nearest points are each obstacle's exact nearest surface point, closest first, and
    /// the closest of them is the clearance; a full array keeps the closest.
    #[test]
    fn nearest_points_are_the_closest_surface_points() {
        let mut scene = open_field();
        scene.obstacles = vec![
            Obstacle::Cylinder {
                center: [3.0, 0.0],
                radius: 1.0,
                height: 4.0,
            },
            Obstacle::Box {
                center: [0.0, -2.5, 1.0],
                half_extents: [1.0, 0.5, 1.0],
                yaw: 0.0,
            },
            Obstacle::Sphere {
                center: [-9.0, 0.0, 1.0],
                radius: 0.5,
            },
        ];
        let world = World::new(scene);
        let at = Vector3::new(0.0, 0.0, 1.0);
        let mut out = [SurfacePoint {
            point: Vector3::zeros(),
            distance: 0.0,
        }; 4];
        assert_eq!(world.nearest_points(&at, 3.0, &mut out), 2, "the sphere is 8.5 m away");
        // the box's face at y = -2 (2 m), then the cylinder's side at x = 2 (2 m): exact
        assert!((out[0].distance - 2.0).abs() < 1e-12 && (out[1].distance - 2.0).abs() < 1e-12);
        let points = [out[0].point, out[1].point];
        assert!(points.iter().any(|p| (p - Vector3::new(0.0, -2.0, 1.0)).norm() < 1e-12));
        assert!(points.iter().any(|p| (p - Vector3::new(2.0, 0.0, 1.0)).norm() < 1e-12));
        assert!((world.clearance(&at) - out[0].distance).abs() < 1e-12);
        let inside = Vector3::new(3.0, 0.5, 1.0);
        assert_eq!(world.nearest_points(&inside, 3.0, &mut out[..1]), 1);
        assert!((out[0].distance + 0.5).abs() < 1e-12, "{:?}", out[0]);
    }

    /// The nearby-candidates cast gives the hierarchy's hit (distance, point and normal; at a
    /// start inside overlapping obstacles the normal may be either's), for random rays among
    /// random cylinders, boxes and spheres.
    #[test]
    fn nearby_rays_hit_what_the_hierarchy_hits() {
        let mut rng = SplitMix64::new(99);
        let mut obstacles = Vec::new();
        for k in 0..300 {
            let (x, y) = (rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0));
            obstacles.push(match k % 3 {
                0 => Obstacle::Cylinder {
                    center: [x, y],
                    radius: rng.uniform(0.2, 1.0),
                    height: rng.uniform(1.0, 5.0),
                },
                1 => Obstacle::Box {
                    center: [x, y, 1.0],
                    half_extents: [rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0), 1.0],
                    yaw: rng.uniform(-3.0, 3.0),
                },
                _ => Obstacle::Sphere {
                    center: [x, y, rng.uniform(0.5, 3.0)],
                    radius: rng.uniform(0.2, 1.0),
                },
            });
        }
        let mut scene = open_field();
        scene.bounds = Bounds {
            min: [-40.0, -40.0, 0.0],
            max: [40.0, 40.0, 6.0],
        };
        scene.obstacles = obstacles;
        let world = World::new(scene);
        let (mut hits, range) = (0, 5.0);
        for _ in 0..2000 {
            let center = Vector3::new(
                rng.uniform(-30.0, 30.0),
                rng.uniform(-30.0, 30.0),
                rng.uniform(0.2, 3.0),
            );
            let nearby = world.near(&center, range);
            for _ in 0..8 {
                let direction =
                    Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-0.3, 0.3)).normalize();
                let start = center + direction * 0.35;
                let expected = world.cast_ray(&start, &direction, range - 0.35);
                let found = nearby.cast_ray(&start, &direction, range - 0.35);
                match (found, expected) {
                    // a start inside two overlapping obstacles: either surface is first
                    (Some(a), Some(b)) if b.distance == 0.0 => assert_eq!((a.distance, a.point), (b.distance, b.point)),
                    _ => assert_eq!(found, expected),
                }
                hits += usize::from(expected.is_some());
            }
        }
        assert!(
            hits > 2000,
            "only {hits} of 16000 rays hit: the test must exercise hits"
        );
    }
}
