//! The eight rays, their frames, and one reading per ray.

use nalgebra::{Quaternion, Vector3};

use super::noise::{gaussian, uniform};
use crate::math::attitude::{euler_zyx, rotation_matrix};
use crate::scene::{RayQuery, World};

/// Compass names, their words, and angles from +x, counter-clockwise (N = +y, E = +x), in the
/// sensor frame: the one list every ray variable and ray loop is built from.
pub const DIRECTIONS: [(&str, &str, f64); 8] = [
    ("N", "north (+y)", 90.0),
    ("NE", "north-east", 45.0),
    ("E", "east (+x)", 0.0),
    ("SE", "south-east", -45.0),
    ("S", "south (-y)", -90.0),
    ("SW", "south-west", -135.0),
    ("W", "west (-x)", 180.0),
    ("NW", "north-west", 135.0),
];

/// Which frame the compass of the rays is fixed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SensorFrame {
    /// Fixed to the airframe: rays turn with the full attitude (the seed's sensors).
    Body,
    /// Turned by the yaw only: rays stay horizontal.
    Level,
    /// A fixed world compass.
    World,
}

impl SensorFrame {
    /// Parses "body", "level" or "world".
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "body" => Some(Self::Body),
            "level" => Some(Self::Level),
            "world" => Some(Self::World),
            _ => None,
        }
    }
}

/// Sensor settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorConfig {
    /// Longest range reported [m]; "no return" is range = max_range with hit = false.
    pub max_range: f64,
    /// Surfaces closer than this to the center are the vehicle itself and are ignored [m].
    pub body_radius: f64,
    pub frame: SensorFrame,
    /// Standard deviation of the additive Gaussian range noise [m].
    pub noise_std: f64,
    /// Probability that a ray reports no return.
    pub dropout: f64,
    pub seed: u64,
}

/// One ray's reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// Distance from the vehicle center [m].
    pub range: f64,
    pub hit: bool,
    /// The detected point (world) [m]; the ray end at max_range when there is no hit.
    pub point: Vector3<f64>,
}

/// The world-frame unit direction of every ray for the attitude `q` (body to world).
pub fn ray_directions(frame: SensorFrame, q: &Quaternion<f64>) -> [Vector3<f64>; 8] {
    let compass = DIRECTIONS.map(|(_, _, degrees)| {
        let angle = degrees.to_radians();
        Vector3::new(angle.cos(), angle.sin(), 0.0)
    });
    // the attitude's part is computed once for all eight rays
    match frame {
        SensorFrame::Body => {
            let rotation = rotation_matrix(q);
            compass.map(|c| rotation * c)
        }
        SensorFrame::Level => {
            let yaw = euler_zyx(q).z;
            let (sin, cos) = (yaw.sin(), yaw.cos());
            compass.map(|c| Vector3::new(cos * c.x - sin * c.y, sin * c.x + cos * c.y, 0.0))
        }
        SensorFrame::World => compass,
    }
}

/// The eight readings at `position` with attitude `q`; `sample` indexes the noise.
///
/// Each ray starts at the body radius (so the vehicle never sees itself) and the range is
/// measured from the center: range = body_radius + distance along the ray, noise added to
/// hits (floored at 0), a dropout turning a hit into no return.
pub fn read_sensors(
    world: &World,
    position: &Vector3<f64>,
    q: &Quaternion<f64>,
    config: &SensorConfig,
    sample: u64,
) -> [Reading; 8] {
    let directions = ray_directions(config.frame, q);
    // every ray ends within max_range of the center: one walk of the hierarchy serves all eight
    let reach = config.max_range - config.body_radius;
    let rays = directions.map(|direction| RayQuery {
        origin: position + direction * config.body_radius,
        direction,
        max_distance: reach,
    });
    let hits = if reach > 0.0 {
        world.near(position, config.max_range).cast_rays(&rays)
    } else {
        [None; 8]
    };
    std::array::from_fn(|ray| {
        let (direction, hit) = (directions[ray], hits[ray]);
        let dropped = config.dropout > 0.0 && uniform(config.seed, ray as u64, sample, 2) < config.dropout;
        match hit {
            Some(hit) if !dropped => {
                let noise = if config.noise_std > 0.0 {
                    config.noise_std * gaussian(config.seed, ray as u64, sample)
                } else {
                    0.0
                };
                let range = (config.body_radius + hit.distance + noise).max(0.0);
                Reading {
                    range,
                    hit: true,
                    point: position + direction * range,
                }
            }
            _ => Reading {
                range: config.max_range,
                hit: false,
                point: position + direction * config.max_range,
            },
        }
    })
}
