//! Proximity sensing (seed 000, "Sensors"): eight rays N, NE, E, SE, S, SW, W, NW cast
//! against a scene, self-filtered within the body radius, with deterministic noise and dropout;
//! and seed 004's forward depth camera reduced to six image sections.
#![forbid(unsafe_code)]

pub mod depth_camera;
mod noise;
mod rays;

pub use depth_camera::{
    CameraConfigError, CameraPointing, DepthCamera, DepthCameraConfig, DepthSections, MAX_COLUMNS, MAX_ROWS, Section,
    SectionReading,
};
pub use noise::{gaussian, uniform};
pub use rays::{DIRECTIONS, Reading, SensorConfig, SensorFrame, ray_directions, read_sensors};
