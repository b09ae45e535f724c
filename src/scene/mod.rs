//! Scenes: the JSON format of docs/scene-format.md, strict parsing and validation, the
//! parry3d world that answers ray casts and exact clearance, and seeded scene generators.
#![forbid(unsafe_code)]

mod convert;
mod cylinder;
mod error;
mod footprint;
mod format;
pub mod generate;
pub mod seed001;
pub mod seed002;
mod walkable;
mod world;

pub use error::SceneError;
pub use footprint::{PERSON_HEIGHT, blocks_walker, footprint_distance, ground_clearance};
pub use format::{
    Bounds, DroneStart, MAX_COORDINATE, MAX_OBSTACLES, MAX_ROUTE, MAX_SCENE_BYTES, MIN_SIZE, Obstacle, PersonWalk,
    Scene,
};
pub use walkable::walkable;
pub use world::{RayHit, RayQuery, SurfacePoint, World};
