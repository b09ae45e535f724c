//! Attitude math shared by the physics and the controllers (generic over [`crate::model::Real`]).
#![forbid(unsafe_code)]

pub mod attitude;
pub mod projection;
pub mod rng;
