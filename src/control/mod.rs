//! The avoidance-augmented cascaded controller of seed 000, one law per function, plain Rust.
//! Generic over [`crate::model::Real`] where the law is smooth, so its Jacobian is exact.
#![forbid(unsafe_code)]

pub mod airframe_model;
pub mod attitude;
pub mod avoidance;
pub mod blocked;
pub mod cascade;
pub mod follow;
pub mod follow_params;
pub mod memory;
pub mod position;
pub mod reference;
pub mod safety;
pub mod setpoint;
pub mod tracking;
pub mod trail;
