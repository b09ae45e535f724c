//! Seed 002's virtual leader end to end (section 2): the grid over a scene, Q-learning on it
//! ([`train_within`], sections 2.1-2.3), the greedy path's cubic B-spline (section 2.4) and that
//! curve flown at constant speed ([`ConstantSpeed`]), with the curve's clearance.
//!
//! The grid: nodes `cell` apart from one cell inside the scene's lower bound to one cell inside
//! its upper bound, so that the seed002-formation scene (bounds 0..31 x 0..41 x 0..16 m) at
//! 1 m gives exactly the seed's (n_x, n_y, n_z) = (30, 40, 15) at x = 1..30, y = 1..40,
//! z = 1..15 m ([`QGrid::seed002`]).

use nalgebra::Vector3;

use super::{BSpline, ConstantSpeed, Effort, QConfig, QEnvironment, QGrid, train_within};
use crate::scene::World;

/// The clearance sampling step of the planned curve [m]: the reported clearance is at most
/// half of it above the curve's true minimum (the clearance is 1-Lipschitz).
pub const CLEARANCE_STEP: f64 = 0.01;

/// What the leader is asked to plan.
#[derive(Clone, Debug, PartialEq)]
pub struct LeaderRequest {
    pub start: Vector3<f64>,
    pub goal: Vector3<f64>,
    /// The grid spacing [m] (seed 002: 1).
    pub cell: f64,
    /// Nodes closer than this to an obstacle are obstacle nodes, Lambda_o [m].
    pub inflation: f64,
    pub episodes: usize,
    pub seed: u64,
    /// The leader's speed along the curve [m/s].
    pub speed: f64,
    /// The wall-clock limit of grid, training and smoothing [s].
    pub time_limit: f64,
}

/// What the leader flies.
#[derive(Clone, Debug, PartialEq)]
pub struct LeaderPlan {
    pub trajectory: ConstantSpeed,
    /// The greedy path's waypoints P_0^m.
    pub waypoints: Vec<Vector3<f64>>,
    /// The curve's smallest clearance to the scene [m] (sampled every [`CLEARANCE_STEP`]).
    pub clearance: f64,
    /// The reward of each training episode (the learning curve).
    pub rewards: Vec<f64>,
}

/// The grid over `world`'s bounds at spacing `cell` (see the module doc).
pub fn grid_over(world: &World, cell: f64) -> QGrid {
    let b = &world.scene.bounds;
    let count = |a: usize| {
        let n = ((b.max[a] - b.min[a]) / cell).floor() - 1.0;
        if n.is_finite() && n >= 1.0 {
            n.min(1e9) as usize
        } else {
            0
        }
    };
    QGrid {
        origin: [b.min[0] + cell, b.min[1] + cell, b.min[2] + cell],
        spacing: cell,
        dims: [count(0), count(1), count(2)],
    }
}

/// Plans the leader: every failure is an error that says which stage failed and why.
pub fn plan_leader(world: &World, request: &LeaderRequest) -> Result<LeaderPlan, String> {
    let effort = Effort::new(request.time_limit);
    let grid = grid_over(world, request.cell);
    let env = QEnvironment::new(world, grid, request.inflation, &request.start, &request.goal)
        .map_err(|e| format!("the leader's grid: {e}"))?;
    if env.shortest_moves().is_none() {
        return Err("the leader's grid: no free path of nodes joins the start and the goal".to_owned());
    }
    let config = QConfig {
        episodes: request.episodes,
        ..QConfig::seed002(&env, request.seed)
    };
    let training = train_within(&env, &config, &effort).map_err(|e| format!("Q-learning: {e}"))?;
    let cap = env.grid().nodes();
    let waypoints = training
        .waypoints(cap)
        .map_err(|e| format!("Q-learning's greedy path after {} episodes: {e}", request.episodes))?;
    let curve = BSpline::cubic(waypoints.clone()).map_err(|e| format!("the leader's B-spline: {e}"))?;
    let clearance = curve
        .min_clearance(world, CLEARANCE_STEP)
        .map_err(|e| format!("the leader's B-spline clearance: {e}"))?
        .clearance;
    effort.check().map_err(|e| format!("planning the leader: {e}"))?;
    let trajectory = ConstantSpeed::new(curve, request.speed).map_err(|e| format!("the leader's timing: {e}"))?;
    Ok(LeaderPlan {
        trajectory,
        waypoints,
        clearance,
        rewards: training.rewards().to_vec(),
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::planning::DEFAULT_INFLATION;
    use crate::scene::seed002;

    #[test]
    fn the_seed_scene_at_one_metre_is_the_seeds_grid() {
        let world = World::new(seed002::formation());
        assert_eq!(grid_over(&world, 1.0), QGrid::seed002());
    }

    #[test]
    fn a_short_training_is_a_clear_error_or_a_path_and_the_same_twice() {
        let world = World::new(seed002::formation());
        let request = LeaderRequest {
            start: Vector3::from(seed002::START),
            goal: Vector3::from(seed002::GOAL),
            cell: 1.0,
            inflation: DEFAULT_INFLATION,
            episodes: 50,
            seed: 1,
            speed: 1.0,
            time_limit: 30.0,
        };
        // 50 episodes do not learn the way: the greedy path fails, and says so
        let short = plan_leader(&world, &request);
        let message = short.clone().err().unwrap_or_default();
        assert!(message.contains("greedy path after 50 episodes"), "{short:?}");
        assert_eq!(short, plan_leader(&world, &request));
        let blocked = LeaderRequest {
            start: Vector3::new(12.0, 15.0, 4.0), // inside the first cylinder
            ..request
        };
        let message = plan_leader(&world, &blocked).err().unwrap_or_default();
        assert!(message.starts_with("the leader's grid: the start"), "{message}");
    }
}
