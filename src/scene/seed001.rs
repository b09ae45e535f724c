//! Seed 001's scenes ("Tasks and Simulations", "Environment"): the city with its ten waypoints,
//! the three-obstacle environment and the single obstacle of the local minimum. The seed writes
//! NED (x north, y east, z down); a seed point (n, e, d) is ours (e, n, -d) in ENU. The seed
//! gives the waypoints but no obstacle coordinates: the buildings and obstacles are ours, placed
//! so that each leg of the route passes within rho0 of some of them (the seed's "the largest
//! peaks are when the drone has to pass between two obstacles that are very close": one street
//! 2.4 m wide), no waypoint lies within rho0 + 1 m of an obstacle (the seed's "no reachable
//! goal near obstacle" is another experiment), and every obstacle is taller than the highest
//! waypoint, so every encounter is beside the drone.

use super::format::{Bounds, Obstacle, Scene};

/// Every obstacle's height [m]: above the seed's highest waypoint (10 m).
const HEIGHT: f64 = 14.0;

/// The seed's NED point as ENU.
fn enu([north, east, down]: [f64; 3]) -> [f64; 3] {
    [east, north, -down]
}

/// A building: x, y, half sizes [m], standing on the floor.
fn building(x: f64, y: f64, half_x: f64, half_y: f64) -> Obstacle {
    Obstacle::Box {
        center: [x, y, HEIGHT / 2.0],
        half_extents: [half_x, half_y, HEIGHT / 2.0],
        yaw: 0.0,
    }
}

/// A scene in the region [min, max] x [min, max] x [0, 16] m, the drone at `start`.
fn frame(name: &str, (min, max): (f64, f64), start: [f64; 3]) -> Scene {
    let mut scene = super::generate::open_field();
    scene.name = name.to_owned();
    scene.bounds = Bounds {
        min: [min, min, 0.0],
        max: [max, max, 16.0],
    };
    scene.person.start = [min + 1.0, min + 1.0];
    scene.person.goal = [min + 1.0, max - 1.0];
    scene.drone.start = start;
    scene
}

/// The city: K_att = 1.25, K_rep = 0.5, rho0 = 2 m in the seed; its ten waypoints.
pub fn city() -> Scene {
    let mut scene = frame("seed001-city", (-5.0, 35.0), [0.0, 0.0, 6.0]);
    let waypoints = [
        [0.0, 20.0, -6.0],
        [8.0, 28.0, -8.0],
        [22.0, 27.0, -6.0],
        [26.0, 20.0, -7.0],
        [26.0, 2.0, -9.0],
        [12.0, 6.0, -7.0],
        [11.0, 15.0, -10.0],
        [11.0, 25.0, -6.0],
        [17.0, 11.0, -3.0],
        [4.0, 0.0, -7.0],
    ];
    scene.route = waypoints.map(enu).to_vec();
    scene.obstacles = vec![
        // beside the first leg, on either side in turn (1.5 m and 1.3 m off it)
        building(10.0, 3.0, 2.0, 1.5),
        building(15.0, -2.8, 1.5, 1.5),
        // the narrow street of the fifth leg (y = 26): 2.4 m between the two
        building(12.0, 28.2, 2.0, 1.0),
        building(12.0, 23.8, 2.0, 1.0),
        // beside the third, fourth, sixth, eighth, ninth and tenth legs
        building(30.3, 15.0, 1.2, 2.0),
        building(25.0, 27.0, 1.5, 1.0),
        building(1.0, 19.0, 1.2, 2.0),
        building(20.0, 8.0, 2.0, 1.5),
        building(18.0, 16.8, 1.5, 1.2),
        building(1.2, 10.0, 1.0, 1.0),
        // farther blocks
        building(6.0, 31.0, 2.0, 1.5),
        building(31.0, 31.0, 2.0, 2.0),
        building(32.0, 2.0, 1.5, 1.5),
    ];
    scene
}

/// The three-obstacle environment: K_att = 1, K_rep = 0.5, rho0 = 3 m in the seed; one tower
/// 0.5 m off each of its three legs.
pub fn three_obstacles() -> Scene {
    let mut scene = frame("seed001-three-obstacles", (-5.0, 25.0), [0.0, 0.0, 7.0]);
    scene.route = [[0.0, 20.0, -7.0], [20.0, 20.0, -7.0], [20.0, 0.0, -7.0]]
        .map(enu)
        .to_vec();
    scene.obstacles = [[10.0, 1.5], [21.5, 10.0], [10.0, 18.5]]
        .map(|center| Obstacle::Cylinder {
            center,
            radius: 1.0,
            height: HEIGHT,
        })
        .to_vec();
    scene
}

/// The local minimum: one wall square across the line from the start (0, 0, 7) to the goal
/// (20, 0, 7), so that behind it the repulsion meets the attraction head on and plain APF
/// stops (a flat face: the stop is stable, not a saddle as behind a round obstacle).
pub fn local_minimum() -> Scene {
    let mut scene = frame("seed001-local-minimum", (-10.0, 25.0), [0.0, 0.0, 7.0]);
    scene.route = vec![[20.0, 0.0, 7.0]];
    scene.obstacles = vec![building(10.0, 0.0, 0.5, 3.0)];
    scene
}
