//! The avoidance-augmented cascaded controller of seed 000, one law per function, plain Rust,
//! seed 001's tracking laws (geometric, hierarchical, passivity-based) and external-wrench
//! estimator, seed 002's backstepping follower law, extended state observer and distributed formation
//! law (consensus over the graph, repulsion), seed 003's
//! adaptive sliding-mode law, and seed 004's fuzzy avoidance on image sections.
//! Generic over [`crate::model::Real`] where the law is smooth, so its Jacobian is exact.
#![forbid(unsafe_code)]

pub mod airframe_model;
pub mod apf;
pub mod apf_reference;
pub mod asmc;
pub mod attitude;
pub mod avoidance;
pub mod avoidance_method;
pub mod backstepping;
pub mod blocked;
pub mod cascade;
pub mod eso;
pub mod exact;
pub mod follow;
pub mod follow_params;
pub mod formation;
pub mod formation_graph;
pub mod formation_repulsion;
pub mod fuzzy_sections;
pub mod geometric;
pub mod hierarchical;
pub mod holocopter;
#[cfg(test)]
mod law_testing;
pub mod memory;
pub mod nmpc;
pub mod passivity;
pub mod position;
pub mod range_apf;
pub mod reference;
pub mod rpy_law;
pub mod rpy_model;
pub mod safety;
pub mod section_avoidance;
pub mod setpoint;
pub mod tracking;
pub mod trail;
pub mod translational;
pub mod wrench_estimator;
