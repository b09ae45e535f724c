//! The person's walk (seed 000, "Target trajectory generation"): a seeded RRT-Connect path
//! among the scene's obstacles, shortcut pruning, quadratic Bezier corners, and the walk along
//! it at constant speed with bounded acceleration; seed 002's virtual-leader planner (section
//! 2): Q-learning on a 26-connected grid ([`train`]), the B-spline of its waypoints
//! ([`BSpline`]) and that curve flown at constant speed ([`ConstantSpeed`]); and seed 003's
//! polynomial inspection missions ([`Mission`]). Plain Rust, no IO.
#![forbid(unsafe_code)]

mod bezier;
mod bspline;
mod bspline_timing;
mod effort;
mod mission;
mod path;
mod q_grid;
mod q_learning;
mod rrt_connect;
mod search;
mod walk;

pub use bezier::QuadraticBezier;
pub use bspline::{
    BSpline, BSplineError, ClearanceSample, MAX_CLEARANCE_SAMPLES, MAX_CONTROL_POINTS, MAX_DEGREE, REPEATED_POINT,
};
pub use bspline_timing::{ARC_PIECES_PER_SPAN, ConstantSpeed, TrajectorySample};
pub use effort::{Effort, MAX_CLEARANCE_TESTS, MAX_DISTANCE_EVALUATIONS};
pub use mission::{Derivatives, Mission, MissionSample};
pub use path::{PathPoint, Segment, SmoothPath, smooth};
pub use q_grid::{DEFAULT_INFLATION, GridError, MAX_NODES, MOVES_2D, MOVES_3D, Node, QEnvironment, QGrid, move_length};
pub use q_learning::{
    ALPHA, EPISODES, EPSILON, GAMMA, GOAL_REWARD, GreedyPathError, MAX_EPISODES, MAX_TRAINING_STEPS, OBSTACLE_REWARD,
    QConfig, QLearningError, Training, train, train_within,
};
pub use search::{PlanError, PlanRequest, Planner, Route, plan_route, plan_route_with};
pub use walk::{Walk, WalkState};
