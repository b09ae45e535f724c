//! The FMI 2.0 / 3.0 export layer: thin `extern "C"` shims ([`fmi2`], [`fmi3`]) over one
//! version-neutral [`instance::Instance`]. This is the only module with `unsafe` code.

pub mod common;
pub mod fmi2;
pub mod fmi3;
pub mod handle;
pub mod instance;
pub mod logger;
pub mod resources;
pub mod sequence;
pub mod shim;
pub mod snapshot;
pub mod types;
