//! The `VirtualLeader` FMU: seed 002's virtual leader (section 2, 4.1). At the end of
//! initialization it trains the seeded Q-learning on the grid over the scene (the seed's
//! alpha 0.1, gamma 0.8, epsilon 0.1, its rewards and by default its 6e5 episodes), smooths the
//! greedy path with the cubic B-spline and flies it at constant speed
//! ([`crate::planning::plan_leader`]). Its `ref_*` outputs are the tracking family's reference
//! inputs (the names and units of MissionTrajectory's), P_0(t) and its derivatives; the heading
//! is the constant `yaw`. Planning is charged to `plan_time_limit`; any failure is an Error that
//! names the stage.

use std::sync::Arc;

use nalgebra::Vector3;

use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::planning::{BSpline, ConstantSpeed, DEFAULT_INFLATION, EPISODES, LeaderPlan, LeaderRequest, plan_leader};
use crate::scene::seed002;
use crate::variable_table;

use super::tracking_ports;

/// What every reference output says of its source.
const NOTE: &str = "; seed 002's virtual leader P_0(t): the Q-learning path's cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)";

variable_table! {
    pub enum V {
        scene = Variable::text("scene", "seed002-formation", "Scene: a bundled name (seed002-formation: seed 002's three cylinders) or a path to a scene JSON file"),
        start_x = Variable::parameter("start_x", seed002::START[0], "m", "Leader start, world x (seed 002: 5)").min(-1e6).max(1e6),
        start_y = Variable::parameter("start_y", seed002::START[1], "m", "Leader start, world y (seed 002: 5)").min(-1e6).max(1e6),
        start_z = Variable::parameter("start_z", seed002::START[2], "m", "Leader start, world z (seed 002: 4)").min(-1e6).max(1e6),
        goal_x = Variable::parameter("goal_x", seed002::GOAL[0], "m", "Leader goal, world x (seed 002: 30)").min(-1e6).max(1e6),
        goal_y = Variable::parameter("goal_y", seed002::GOAL[1], "m", "Leader goal, world y (seed 002: 38)").min(-1e6).max(1e6),
        goal_z = Variable::parameter("goal_z", seed002::GOAL[2], "m", "Leader goal, world z (seed 002: 11)").min(-1e6).max(1e6),
        seed = Variable::integer("seed", 2024, "Seed of Q-learning's exploration (SplitMix64): the same seed gives the same path, bit for bit"),
        episodes = Variable::integer("episodes", EPISODES as i32, "Training episodes (seed 002: 600000); charged to plan_time_limit").min(1.0).max(10000000.0),
        cell = Variable::parameter("cell", 1.0, "m", "Grid spacing; nodes from one cell inside the scene's lower bounds to one inside its upper (seed 002's 30 x 40 x 15 grid on seed002-formation at 1 m)").min(0.05).max(100.0),
        inflation = Variable::parameter("inflation", DEFAULT_INFLATION, "m", "Nodes closer than this to an obstacle are obstacle nodes (Lambda_o)").min(0.0).max(100.0),
        speed = Variable::parameter("speed", 1.0, "m/s", "Leader speed along the B-spline (the seed gives none)").min(1e-3).max(20.0),
        yaw = Variable::parameter("yaw", 0.0, "rad", "Constant reference heading").min(-1e3).max(1e3).display("deg"),
        plan_time_limit = Variable::parameter("plan_time_limit", 30.0, "s", "Wall-clock limit of planning at initialization (grid, training, smoothing); passing it is an Error that names the limit").min(0.01).max(120.0),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_outputs(NOTE),
        min_clearance = Variable::output("min_clearance", "m", "The B-spline's smallest distance to the scene's obstacles (sampled every 1 cm: at most 5 mm above the true minimum)"),
        path_length = Variable::output("path_length", "m", "Length of the B-spline"),
        arrival_time = Variable::output("arrival_time", "s", "Time at which the leader reaches the goal"),
        leader_start = Variable::discrete_local("leader_start", "s", "Simulation time at which the leader starts (the start time of the experiment)"),
    }
}

/// The leader: its plan once initialized (shared between snapshots).
#[derive(Clone, Debug, Default)]
pub struct VirtualLeader {
    plan: Option<Arc<LeaderPlan>>,
}

/// The request the parameters in `store` describe.
pub fn request(store: &Store) -> LeaderRequest {
    let r = &store.reals;
    LeaderRequest {
        start: Vector3::new(r[V::start_x.i()], r[V::start_y.i()], r[V::start_z.i()]),
        goal: Vector3::new(r[V::goal_x.i()], r[V::goal_y.i()], r[V::goal_z.i()]),
        cell: r[V::cell.i()],
        inflation: r[V::inflation.i()],
        episodes: store.integers[V::episodes.i()].max(1) as usize,
        seed: u64::from(store.integers[V::seed.i()] as u32),
        speed: r[V::speed.i()],
        time_limit: r[V::plan_time_limit.i()],
    }
}

impl VirtualLeader {
    /// The plan, once initialized.
    pub fn plan(&self) -> Option<&LeaderPlan> {
        self.plan.as_deref()
    }
}

impl Model for VirtualLeader {
    const IDENTIFIER: &'static str = "VirtualLeader";
    const DESCRIPTION: &'static str = "Seed 002's virtual leader: seeded Q-learning on a 26-connected grid over the scene, its greedy path's cubic B-spline at constant speed; the tracking family's reference";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    /// Everything else needs the scene, read at initialization.
    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        let r = request(store);
        if r.start == r.goal {
            return Err(ModelError::Failed(
                "the leader's start and goal are the same point".to_owned(),
            ));
        }
        Ok(())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        store.reals[V::leader_start.i()] = store.time();
        self.reload(store, context)
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        let start = store.reals[V::leader_start.i()];
        if !start.is_finite() || start > store.time() + 1e-9 * store.time().abs().max(1.0) {
            return Err(ModelError::Failed(format!(
                "leader_start = {start} is after the time {}",
                store.time()
            )));
        }
        Ok(())
    }

    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        let world = super::load_scene(&store.strings[V::scene.i()], context)?;
        let plan = plan_leader(&world, &request(store))
            .map_err(|e| ModelError::Failed(format!("VirtualLeader in \"{}\": {e}", world.scene.name)))?;
        self.plan = Some(Arc::new(plan));
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn discrete_outputs(&self, store: &mut Store) {
        let Some(plan) = self.plan.as_ref() else {
            return;
        };
        let start = store.reals[V::leader_start.i()];
        let trajectory = &plan.trajectory;
        let sample = trajectory.at(store.time() - start);
        let r = &mut store.reals;
        let reference = V::reference.i();
        let rows = [sample.position, sample.velocity, sample.acceleration, sample.jerk];
        for (order, v) in rows.iter().enumerate() {
            r[reference + 3 * order..reference + 3 * order + 3].copy_from_slice(v.as_slice());
        }
        r[reference + 12] = r[V::yaw.i()];
        r[reference + 13] = 0.0;
        r[V::min_clearance.i()] = plan.clearance;
        r[V::path_length.i()] = trajectory.length();
        r[V::arrival_time.i()] = start + trajectory.duration();
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    /// A plan without training (the probe only needs outputs that move with time): the cubic
    /// B-spline of four fixed points.
    fn probe_model() -> Self {
        let points = [[5.0, 5.0, 4.0], [12.0, 9.0, 6.0], [20.0, 25.0, 9.0], [30.0, 38.0, 11.0]];
        let waypoints: Vec<Vector3<f64>> = points.iter().map(|p| Vector3::from(*p)).collect();
        let plan = BSpline::cubic(waypoints.clone())
            .and_then(|curve| ConstantSpeed::new(curve, 1.0))
            .ok()
            .map(|trajectory| LeaderPlan {
                trajectory,
                waypoints,
                clearance: 0.0,
                rewards: Vec::new(),
            });
        Self {
            plan: plan.map(Arc::new),
        }
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        [3.0, 20.0, 40.0]
            .into_iter()
            .map(|t| {
                let mut s = defaults.clone();
                s.set_time(t);
                s
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_reference_rows_are_mission_trajectorys() {
        let names = |table: Vec<Variable>| -> Vec<(String, String)> {
            table
                .iter()
                .filter(|v| v.name.starts_with("ref_"))
                .map(|v| (v.name.to_string(), v.unit().to_string()))
                .collect()
        };
        let ours = names(variable_table());
        assert_eq!(ours.len(), tracking_ports::REFERENCE);
        // MissionTrajectory has the tilting airframe's attitude rows after these
        let mission = names(<super::super::mission_trajectory::MissionTrajectory as Model>::variables());
        assert_eq!(ours[..], mission[..tracking_ports::REFERENCE]);
    }

    #[test]
    fn the_probe_plan_moves_with_time() {
        let leader = VirtualLeader::probe_model();
        let mut store = Store::from_table(&variable_table());
        store.set_time(10.0);
        leader.discrete_outputs(&mut store);
        let x = store.reals[V::reference.i()];
        store.set_time(20.0);
        leader.discrete_outputs(&mut store);
        assert!(store.reals[V::reference.i()] > x);
        // at 1 m/s the velocity row is a unit vector
        let v = &store.reals[V::reference.i() + 3..V::reference.i() + 6];
        assert!(((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 1.0).abs() < 1e-9);
    }
}
