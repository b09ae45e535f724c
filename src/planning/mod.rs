//! The person's walk (seed 000, "Target trajectory generation"): a seeded RRT-Connect path
//! among the scene's obstacles, shortcut pruning, quadratic Bezier corners, and the walk along
//! it at constant speed with bounded acceleration; and seed 003's polynomial inspection missions
//! ([`Mission`]). Plain Rust, no IO.
#![forbid(unsafe_code)]

mod bezier;
mod effort;
mod mission;
mod path;
mod rrt_connect;
mod search;
mod walk;

pub use bezier::QuadraticBezier;
pub use effort::{Effort, MAX_CLEARANCE_TESTS, MAX_DISTANCE_EVALUATIONS};
pub use mission::{Derivatives, Mission, MissionSample};
pub use path::{PathPoint, Segment, SmoothPath, smooth};
pub use search::{PlanError, PlanRequest, Route, plan_route};
pub use walk::{Walk, WalkState};
