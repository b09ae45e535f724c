//! Proximity sensing (seed 000, "Sensors"): eight rays N, NE, E, SE, S, SW, W, NW cast
//! against a scene, self-filtered within the body radius, with deterministic noise and dropout.
#![forbid(unsafe_code)]

mod noise;
mod rays;

pub use noise::{gaussian, uniform};
pub use rays::{DIRECTIONS, Reading, SensorConfig, SensorFrame, ray_directions, read_sensors};
