//! quadfmu: a quadrotor person-following system exported as FMI 2.0 and 3.0 FMUs.
//!
//! The physics, math and model tables are plain Rust (`#![forbid(unsafe_code)]` in each);
//! only [`fmi`] touches raw pointers, to expose the C ABI. See `ARCHITECTURE.md`.

// the variable_table! macro takes one recursion step per row
#![recursion_limit = "512"]

pub mod control;
pub mod description;
pub mod fmi;
pub mod fmus;
pub mod math;
pub mod model;
pub mod physics;
pub mod planning;
pub mod scene;
pub mod sensing;
