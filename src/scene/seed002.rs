//! Seed 002's scene (section 4.1, "Leader Path Planning Result"): the virtual leader flies from
//! (5, 5, 4) m to (30, 38, 11) m over the seed's grid (n_x, n_y, n_z) = (30, 40, 15) of section
//! 2.1 (nodes at x = 1..30, y = 1..40, z = 1..15 m), among "three cylindrical obstacles" of
//! section 1's model (x - x_k)^2 + (y - y_k)^2 <= r_k^2, 0 <= z <= h_k. The seed gives neither
//! their centres nor their sizes: ours stand on the straight line from the start to the goal
//! (each 0.3-0.8 m off it, alternately on either side), so that line is blocked and the path
//! has to bend around every one of them, and they are 15 m tall, the grid's top layer, so it
//! cannot go over them.

use super::format::{Bounds, DroneStart, Obstacle, PersonWalk, Scene};

/// The leader's start (section 4.1) [m].
pub const START: [f64; 3] = [5.0, 5.0, 4.0];
/// The leader's goal (section 4.1) [m].
pub const GOAL: [f64; 3] = [30.0, 38.0, 11.0];
/// Every cylinder's height [m]: the grid's top layer (z = 15 m), so no node above one is free.
const HEIGHT: f64 = 15.0;

/// The formation scene: bounds one metre beyond the grid on every side (0..31 x 0..41 x 0..16
/// m); the three cylinders (x_k, y_k, r_k) = (12, 15, 2.5), (18.5, 21.5, 3), (24, 30.5, 2) m,
/// 0.46, 0.79 and 0.26 m off the start-goal line; the drone starts at the leader's start and
/// its route is the goal; the person walks on the ground from (2, 2) to (29, 39) m.
pub fn formation() -> Scene {
    let obstacles = [([12.0, 15.0], 2.5), ([18.5, 21.5], 3.0), ([24.0, 30.5], 2.0)]
        .map(|(center, radius)| Obstacle::Cylinder {
            center,
            radius,
            height: HEIGHT,
        })
        .to_vec();
    Scene {
        name: "seed002-formation".to_owned(),
        bounds: Bounds {
            min: [0.0, 0.0, 0.0],
            max: [31.0, 41.0, 16.0],
        },
        obstacles,
        person: PersonWalk {
            start: [2.0, 2.0],
            goal: [29.0, 39.0],
            seed: 5678,
            speed: 1.0,
        },
        drone: DroneStart { start: START, yaw: 0.0 },
        route: vec![GOAL],
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use nalgebra::Vector3;

    use super::*;
    use crate::scene::World;

    #[test]
    fn the_bundled_file_is_the_generator_and_parses() {
        let text = include_str!("../../scenes/seed002-formation.json");
        let parsed = Scene::from_json(text, "scenes/seed002-formation.json").unwrap();
        assert_eq!(parsed, formation());
        assert_eq!(formation().to_json(), text);
    }

    #[test]
    fn every_cylinder_blocks_the_straight_line_and_the_ends_are_clear() {
        let world = World::new(formation());
        let (start, goal) = (Vector3::from(START), Vector3::from(GOAL));
        let cylinders: Vec<_> = world
            .scene
            .obstacles
            .iter()
            .filter_map(|o| match o {
                Obstacle::Cylinder { center, radius, height } => Some((*center, *radius, *height)),
                _ => None,
            })
            .collect();
        assert_eq!(cylinders.len(), 3);
        for (center, radius, height) in cylinders {
            assert!(height >= 15.0 && (1.5..=3.0).contains(&radius));
            let inside = (0..=1000).any(|k| {
                let p = start + (goal - start) * (k as f64 / 1000.0);
                (p.x - center[0]).hypot(p.y - center[1]) < radius
            });
            assert!(inside, "{center:?}");
        }
        assert!(world.clearance(&start) > 3.0 && world.clearance(&goal) > 3.0);
    }
}
