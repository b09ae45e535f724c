//! Can the person walk from start to goal? A flood fill over an occupancy grid of the
//! ground, with every obstacle that reaches into the walking height inflated by the person's
//! radius. Used by the generators to reject scenes the person cannot cross.

use std::collections::VecDeque;

use super::footprint::{blocks_walker, footprint_distance};
use super::format::Scene;

/// True when a path of width 2 `person_radius` joins the person's start and goal, on a grid of
/// `resolution` [m] (4-connected).
pub fn walkable(scene: &Scene, person_radius: f64, resolution: f64) -> bool {
    let (min, max) = (scene.bounds.min, scene.bounds.max);
    let nx = ((max[0] - min[0]) / resolution).ceil() as usize + 1;
    let ny = ((max[1] - min[1]) / resolution).ceil() as usize + 1;
    let mut blocked = vec![false; nx * ny];
    let cell = |i: usize, j: usize| (min[0] + i as f64 * resolution, min[1] + j as f64 * resolution);
    for obstacle in &scene.obstacles {
        if !blocks_walker(obstacle) {
            continue;
        }
        let (low, high) = obstacle.aabb();
        let to_index =
            |v: f64, origin: f64, n: usize| (((v - origin) / resolution).floor().max(0.0) as usize).min(n - 1);
        let (i0, i1) = (
            to_index(low[0] - person_radius, min[0], nx),
            to_index(high[0] + person_radius, min[0], nx) + 1,
        );
        let (j0, j1) = (
            to_index(low[1] - person_radius, min[1], ny),
            to_index(high[1] + person_radius, min[1], ny) + 1,
        );
        for i in i0..i1.min(nx) {
            for j in j0..j1.min(ny) {
                let (x, y) = cell(i, j);
                if footprint_distance(obstacle, x, y) <= person_radius {
                    blocked[i * ny + j] = true;
                }
            }
        }
    }
    let index_of = |p: [f64; 2]| {
        let i = ((p[0] - min[0]) / resolution).round().clamp(0.0, (nx - 1) as f64) as usize;
        let j = ((p[1] - min[1]) / resolution).round().clamp(0.0, (ny - 1) as f64) as usize;
        (i, j)
    };
    let (start, goal) = (index_of(scene.person.start), index_of(scene.person.goal));
    if blocked[start.0 * ny + start.1] || blocked[goal.0 * ny + goal.1] {
        return false;
    }
    let mut seen = vec![false; nx * ny];
    let mut queue = VecDeque::from([start]);
    seen[start.0 * ny + start.1] = true;
    while let Some((i, j)) = queue.pop_front() {
        if (i, j) == goal {
            return true;
        }
        let neighbours = [(i.wrapping_sub(1), j), (i + 1, j), (i, j.wrapping_sub(1)), (i, j + 1)];
        for (a, b) in neighbours {
            if a < nx && b < ny && !seen[a * ny + b] && !blocked[a * ny + b] {
                seen[a * ny + b] = true;
                queue.push_back((a, b));
            }
        }
    }
    false
}
