//! Plant physics, plain Rust and generic over [`crate::model::Real`] so the same equations give
//! values (f64) and exact Jacobians (dual numbers). One file per concept.
#![forbid(unsafe_code)]

pub mod aerodynamics;
pub mod airframe;
pub mod ground;
pub mod layout;
pub mod mixer;
pub mod quadrotor;
pub mod rigid_body;
pub mod rotors;
pub mod tilting;
pub mod vehicle;
