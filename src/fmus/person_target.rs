//! The `PersonTarget` FMU: seed 000's walking person ("Bill"). At the end of initialization it
//! plans a seeded RRT-Connect path through the scene, prunes it, rounds its corners with
//! quadratic Bezier curves and walks it at constant speed with bounded acceleration; the yaw
//! follows the tangent. Planning and walking: [`crate::planning`].

use std::sync::Arc;

use super::ports;
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::planning::{Effort, PlanRequest, Planner, Route, Walk, plan_route_with, smooth};
use crate::scene::{Scene, generate};
use crate::variable_table;

variable_table! {
    pub enum V {
        scene = ports::scene_parameter("forest-sparse", " (the person walks around its obstacles)"),
        endpoints_from_scene = Variable::flag("endpoints_from_scene", true, "Walk from the scene's person start to its goal (false: use start_x/start_y and goal_x/goal_y)"),
        start_x = Variable::parameter("start_x", -15.0, "m", "Start of the walk, world x (used when endpoints_from_scene is false)"),
        start_y = Variable::parameter("start_y", 0.0, "m", "Start of the walk, world y"),
        goal_x = Variable::parameter("goal_x", 15.0, "m", "Goal of the walk, world x (used when endpoints_from_scene is false)"),
        goal_y = Variable::parameter("goal_y", 0.0, "m", "Goal of the walk, world y"),
        waypoints = Variable::text("waypoints", "", "Points to pass between start and goal, \"x1,y1; x2,y2; ...\" in m (corners near them are rounded)"),
        loop_walk = Variable::flag("loop_walk", false, "Walk the route as a closed loop (back to the start and on, never arriving)"),
        seed = Variable::integer("seed", 5678, "Seed of the planner: RRT-Connect's sampler (seed 000: 5678) or Q-learning's exploration"),
        planner = Variable::text("planner", "rrt-connect", "Search of each leg: rrt-connect (seed 000) or q-learning (seed 002's Q-learning on a planar grid of q_cell over the scene's bounds, its alpha 0.1, gamma 0.8 and epsilon 0.1; the greedy path is then pruned and rounded like RRT-Connect's)"),
        q_cell = Variable::parameter("q_cell", 0.5, "m", "planner = q-learning: the grid spacing; nodes closer than person_radius + 0.05 m + q_cell / sqrt(2) to an obstacle are obstacle nodes").min(0.05).max(100.0),
        q_episodes = Variable::integer("q_episodes", 600000, "planner = q-learning: training episodes per leg (seed 002: 600000); charged to plan_time_limit").min(1.0).max(10000000.0),
        walk_speed = Variable::parameter("walk_speed", 1.0, "m/s", "Walking speed between the ramps").min(1e-3).max(20.0),
        acceleration = Variable::parameter("acceleration", 0.5, "m/s2", "Acceleration limit at the start and the stop of the walk").min(1e-3).max(100.0),
        person_radius = Variable::parameter("person_radius", 0.3, "m", "Radius by which obstacles are inflated for the walk").min(0.0).max(10.0),
        budget = Variable::integer("budget", 20000, "Planning budget: RRT-Connect iterations per leg; an exhausted budget is an Error").min(1.0).max(1e6),
        plan_time_limit = Variable::parameter("plan_time_limit", 5.0, "s", "Wall-clock limit of planning at initialization (search, pruning, rounding); passing it, or 3e6 clearance tests, or 1.5e9 obstacle-distance evaluations, is an Error that names the limit").min(0.01).max(8.0),
        smoothing = Variable::flag("smoothing", true, "Round every corner with a quadratic Bezier curve"),
        shortcut = Variable::flag("shortcut", true, "Prune the raw RRT-Connect path by shortcuts before smoothing"),
        x = Variable::output("x", "m", "Person position, world x"),
        y = Variable::output("y", "m", "Person position, world y"),
        z = Variable::output("z", "m", "Ground level under the person (the scene's floor)"),
        vx = Variable::output("vx", "m/s", "Person velocity, world x"),
        vy = Variable::output("vy", "m/s", "Person velocity, world y"),
        speed = Variable::output("speed", "m/s", "Person speed along the path"),
        yaw = Variable::output("yaw", "rad", "Heading = tangent angle of the path, unwrapped (continuous)").display("deg"),
        yaw_rate = Variable::output("yaw_rate", "rad/s", "Rate of the heading (curvature x speed)").display("deg/s"),
        path_length = Variable::output("path_length", "m", "Length of the smoothed path (one lap in loop mode)"),
        arrival_time = Variable::output("arrival_time", "s", "Time at which the person reaches the goal (a time event in Model Exchange); the largest double (never) in loop mode"),
        arrived = Variable::flag_output("arrived", "True once the person has reached the goal"),
        walk_start = Variable::discrete_local("walk_start", "s", "Simulation time at which the walk starts (the start time of the experiment)"),
    }
}

/// The walker: the planned route and the walk along it (shared between snapshots).
#[derive(Clone, Debug, Default)]
pub struct PersonTarget {
    plan: Option<Arc<Plan>>,
}

/// What planning produced.
#[derive(Clone, Debug)]
pub struct Plan {
    pub scene: Scene,
    pub route: Route,
    pub walk: Walk,
}

/// Parses "x1,y1; x2,y2" (empty: no waypoints).
fn parse_waypoints(text: &str) -> Result<Vec<[f64; 2]>, ModelError> {
    let points = super::parse_points("waypoints", text, &[2], "two finite numbers \"x, y\"")?;
    Ok(points.iter().map(|p| [p[0], p[1]]).collect())
}

/// The planner the parameters name.
fn planner(store: &Store) -> Result<Planner, ModelError> {
    match store.strings[V::planner.i()].as_str() {
        "rrt-connect" => Ok(Planner::RrtConnect),
        "q-learning" => Ok(Planner::QLearning {
            cell: store.reals[V::q_cell.i()],
            episodes: store.integers[V::q_episodes.i()].max(1) as usize,
        }),
        other => Err(ModelError::Failed(format!(
            "planner = \"{other}\": must be rrt-connect or q-learning"
        ))),
    }
}

/// Plans the walk the parameters in `store` describe, in `scene`.
pub fn plan_walk(scene: Scene, store: &Store) -> Result<Plan, ModelError> {
    let r = &store.reals;
    let (start, goal) = if store.booleans[V::endpoints_from_scene.i()] {
        (scene.person.start, scene.person.goal)
    } else {
        (
            [r[V::start_x.i()], r[V::start_y.i()]],
            [r[V::goal_x.i()], r[V::goal_y.i()]],
        )
    };
    let closed = store.booleans[V::loop_walk.i()];
    let mut route = vec![start];
    route.extend(parse_waypoints(&store.strings[V::waypoints.i()])?);
    route.push(goal);
    if closed {
        route.push(start);
    }
    let request = PlanRequest {
        route,
        person_radius: r[V::person_radius.i()],
        seed: u64::from(store.integers[V::seed.i()] as u32),
        budget: store.integers[V::budget.i()].max(1) as usize,
        shortcut: store.booleans[V::shortcut.i()],
        time_limit: r[V::plan_time_limit.i()],
    };
    let failed = |e| ModelError::Failed(format!("planning the walk in \"{}\": {e}", scene.name));
    let effort = Effort::new(request.time_limit);
    let planned = plan_route_with(&scene, &request, planner(store)?, &effort).map_err(failed)?;
    let path = smooth(
        &scene,
        &planned.pruned,
        request.person_radius,
        (store.booleans[V::smoothing.i()], closed),
        &effort,
    )
    .map_err(failed)?;
    let walk = Walk {
        path,
        speed: r[V::walk_speed.i()],
        acceleration: r[V::acceleration.i()],
    };
    Ok(Plan {
        scene,
        route: planned,
        walk,
    })
}

impl PersonTarget {
    /// The plan, once initialized.
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_deref()
    }
}

impl Model for PersonTarget {
    const IDENTIFIER: &'static str = "PersonTarget";
    const DESCRIPTION: &'static str = "The walking person: a seeded RRT-Connect (or seed 002 Q-learning) path through the scene, Bezier-smoothed, walked at constant speed with bounded acceleration, yaw along the tangent";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 40.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        planner(store)?;
        parse_waypoints(&store.strings[V::waypoints.i()]).map(|_| ())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        store.reals[V::walk_start.i()] = store.time();
        self.reload(store, context)
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        let start = store.reals[V::walk_start.i()];
        if start > store.time() + 1e-9 * store.time().abs().max(1.0) {
            return Err(ModelError::Failed(format!(
                "walk_start = {start} is after the time {}",
                store.time()
            )));
        }
        Ok(())
    }

    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        let scene = crate::fmus::load_scene(&store.strings[V::scene.i()], context)?;
        self.plan = Some(Arc::new(plan_walk(scene.scene, store)?));
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn discrete_outputs(&self, store: &mut Store) {
        let Some(plan) = self.plan.as_ref() else {
            return;
        };
        let walk = &plan.walk;
        let state = walk.at(store.time() - store.reals[V::walk_start.i()]);
        let r = &mut store.reals;
        r[V::x.i()] = state.position[0];
        r[V::y.i()] = state.position[1];
        r[V::z.i()] = plan.scene.bounds.min[2];
        r[V::vx.i()] = state.velocity[0];
        r[V::vy.i()] = state.velocity[1];
        r[V::speed.i()] = state.speed;
        r[V::yaw.i()] = state.yaw;
        r[V::yaw_rate.i()] = state.yaw_rate;
        r[V::path_length.i()] = walk.path.length();
        let arrival = walk.arrival_time();
        r[V::arrival_time.i()] = if arrival.is_finite() {
            arrival + r[V::walk_start.i()]
        } else {
            f64::MAX
        };
        store.booleans[V::arrived.i()] = state.arrived;
    }

    fn next_event_time(&self, store: &Store) -> Option<f64> {
        let walk = &self.plan.as_ref()?.walk;
        let arrival = walk.arrival_time() + store.reals[V::walk_start.i()];
        (arrival.is_finite() && arrival > store.time()).then_some(arrival)
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_model() -> Self {
        let scene = generate::open_field();
        let defaults = Store::from_table(&variable_table());
        Self {
            plan: plan_walk(scene, &defaults).ok().map(Arc::new),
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
    use crate::scene::ground_clearance;

    /// The parameters' defaults with the planner set to Q-learning.
    fn q_learning(seed: i32) -> Store {
        let mut store = Store::from_table(&variable_table());
        store.set_string(V::planner.i(), "q-learning".to_owned());
        store.integers[V::seed.i()] = seed;
        store
    }

    #[test]
    fn q_learning_walks_the_open_and_sparse_scenes_clear_of_the_trees_and_bit_for_bit_again() {
        for name in ["open", "forest-sparse"] {
            let scene = generate::bundled(name).unwrap();
            let plan = plan_walk(scene.clone(), &q_learning(5678)).unwrap();
            let path = &plan.walk.path;
            let closest = path
                .sample(0.01)
                .iter()
                .map(|p| ground_clearance(&scene, p[0], p[1]))
                .fold(f64::INFINITY, f64::min);
            println!(
                "{name}: Q-learning walk {:.2} m, closest approach {closest:.3} m",
                path.length()
            );
            // the smoothing keeps the person radius (0.3 m) clear
            assert!(closest >= 0.3 - 1e-9, "{name}: {closest}");
            let again = plan_walk(scene, &q_learning(5678)).unwrap();
            assert_eq!(plan.route, again.route, "{name}");
        }
    }

    #[test]
    fn a_grid_whose_gaps_are_closed_is_a_clear_error_before_any_training() {
        // forest-dense at 0.5 m: obstacle nodes within 0.70 m close every gap; measured, finer
        // grids (0.25 m, 0.3 m) connect but 3e5-4e5 episodes of the seed's gamma 0.8 leave a
        // looping greedy policy on its 30 m leg (docs/fmus/PersonTarget.md)
        let scene = generate::bundled("forest-dense").unwrap();
        let message = plan_walk(scene, &q_learning(5678))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(message.contains("do not connect the start and the goal"), "{message}");
    }

    #[test]
    fn an_unknown_planner_is_a_clear_error() {
        let mut store = q_learning(1);
        store.set_string(V::planner.i(), "a-star".to_owned());
        let message = PersonTarget::new()
            .check_parameters(&store)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(message.contains("rrt-connect or q-learning"), "{message}");
    }
}
