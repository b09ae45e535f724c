//! The `FormationGuide` FMU: seed 002's distributed position law (section 3.1,
//! [`crate::control::formation`]) for up to [`MAX_FOLLOWERS`] followers, as one unit of a
//! wiring (wiring/formation.json). It reads the leader's reference (the tracking family's
//! `ref_*`, from VirtualLeader or any reference source) and every follower's position and
//! velocity (`x_k` .. `vz_k`), and writes each follower's tracking reference (`ref_x_k` ..
//! `ref_yaw_rate_k`) for its tracker: P^d_k = P_0 - Delta_k0, its velocity, and the reference
//! acceleration under which a tracker with the same Gamma commands p_ddot^d_k + U^P_k, after
//! the safety filter.
//!
//! Why one unit with slots rather than a unit per follower: a follower's law needs its graph
//! neighbours' states, and the wiring format's `{i}` templates only name a unit's own index.
//! Slots keep the format as it is (no new syntax in the Rust and Python readers); slot k's
//! output is computed from slot k's graph neighbours only (the law is distributed; the unit is
//! where the exchange happens). Slots beyond `followers` are ignored and output their leader's
//! offset reference.
//!
//! Each follower's commanded horizontal acceleration goes through the CBF safety filter
//! ([`crate::control::safety`]) against the other followers' positions and the obstacles'
//! nearest surface points (parry, exact), with radius `safety_radius`; the repulsion F_k uses
//! the neighbours within R^p_u and the same obstacle points within R^p_o. Outputs are computed
//! from the inputs when read (direct feedthrough, no states).

use std::sync::Arc;

use nalgebra::Vector3;

use crate::control::backstepping::BacksteppingGains;
use crate::control::formation::{
    FormationGains, SEED002_OFFSETS, TrackingError, TrajectoryPoint, commanded, position_law, realizing,
};
use crate::control::formation_graph::{FormationGraph, MAX_FOLLOWERS};
use crate::control::formation_repulsion::RepulsionParams;
use crate::control::safety::{SafetyParams, filter};
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::scene::{SurfacePoint, World};
use crate::variable_table;

use super::tracking_ports::{self, REFERENCE};

/// Inputs per follower slot: x, y, z, vx, vy, vz.
const STATE: usize = 6;
const STATE_ROWS: [(&str, &str); STATE] = [
    ("x", "m"),
    ("y", "m"),
    ("z", "m"),
    ("vx", "m/s"),
    ("vy", "m/s"),
    ("vz", "m/s"),
];
/// The reference rows' names (the tracking port's), suffixed per slot.
const REFERENCE_NAMES: [&str; REFERENCE] = [
    "ref_x",
    "ref_y",
    "ref_z",
    "ref_vx",
    "ref_vy",
    "ref_vz",
    "ref_ax",
    "ref_ay",
    "ref_az",
    "ref_jx",
    "ref_jy",
    "ref_jz",
    "ref_yaw",
    "ref_yaw_rate",
];
const REFERENCE_UNITS: [&str; REFERENCE] = [
    "m", "m", "m", "m/s", "m/s", "m/s", "m/s2", "m/s2", "m/s2", "m/s3", "m/s3", "m/s3", "rad", "rad/s",
];
/// The most obstacle points a follower takes (the nearest one per obstacle, closest first).
const OBSTACLE_POINTS: usize = 16;

/// Offsets Delta_k0 of the slots: seed 002's three, then the mirrored ones and two diagonals
/// (every pair of the first five at least 2 m apart in the plane or 1 m in height).
const OFFSETS: [[f64; 3]; MAX_FOLLOWERS] = [
    SEED002_OFFSETS[0],
    SEED002_OFFSETS[1],
    SEED002_OFFSETS[2],
    [2.0, 0.0, 0.0],
    [0.0, 2.0, 0.0],
    [2.0, 2.0, 0.0],
    [-2.0, -2.0, 0.0],
    [2.0, -2.0, 0.0],
];

fn state_inputs() -> [Variable; STATE * MAX_FOLLOWERS] {
    std::array::from_fn(|n| {
        let (k, c) = (n / STATE + 1, n % STATE);
        let (name, unit) = STATE_ROWS[c];
        Variable::input(
            format!("{name}_{k}"),
            0.0,
            unit,
            format!("Follower {k}'s {name}, world ENU (from its Quadrotor)"),
        )
    })
}

fn offset_parameters() -> [Variable; 3 * MAX_FOLLOWERS] {
    std::array::from_fn(|n| {
        let (k, a) = (n / 3 + 1, n % 3);
        let axis = ["x", "y", "z"][a];
        let seed = if k <= 3 { " (seed 002's)" } else { "" };
        Variable::parameter(
            format!("offset_{axis}_{k}"),
            OFFSETS[k - 1][a],
            "m",
            format!("Delta_{k}0's {axis}{seed}: follower {k} flies at P_0 - Delta_{k}0"),
        )
        .min(-1e3)
        .max(1e3)
    })
}

fn reference_outputs() -> [Variable; REFERENCE * MAX_FOLLOWERS] {
    std::array::from_fn(|n| {
        let (k, c) = (n / REFERENCE + 1, n % REFERENCE);
        let row = Variable::output(
            format!("{}_{k}", REFERENCE_NAMES[c]),
            REFERENCE_UNITS[c],
            format!(
                "Follower {k}'s tracking reference {} (connect to its tracker's {})",
                REFERENCE_NAMES[c], REFERENCE_NAMES[c]
            ),
        );
        match REFERENCE_UNITS[c] {
            "rad" => row.display("deg"),
            "rad/s" => row.display("deg/s"),
            _ => row,
        }
    })
}

variable_table! {
    pub enum V {
        scene = Variable::text("scene", "seed002-formation", "Scene whose obstacles repel the followers and bound their safety filter: a bundled name or a scene JSON path"),
        followers = Variable::integer("followers", 3, "N: the followers in use (slots 1..N); at most 8").min(1.0).max(MAX_FOLLOWERS as f64),
        graph = Variable::text("graph", "complete", "The communication graph over the followers: complete (every pair, a_ij = 1; every a_i0 = 1), ring (k ~ k+1 and N ~ 1; every a_i0 = 1) or chain (k ~ k+1; only a_10 = 1)"),
        gamma1_xy = Variable::parameter("gamma1_xy", BacksteppingGains::defaults().bs_gamma1_xy, "1/s2", "Gamma_1, horizontal (seed 002: 5); must equal the trackers' bs_gamma1_xy for the law to be the seed's").min(0.0).max(10000.0),
        gamma1_z = Variable::parameter("gamma1_z", BacksteppingGains::defaults().bs_gamma1_z, "1/s2", "Gamma_1, vertical (seed 002: 5); equal to the trackers' bs_gamma1_z").min(0.0).max(10000.0),
        gamma2_xy = Variable::parameter("gamma2_xy", BacksteppingGains::defaults().bs_gamma2_xy, "1/s", "Gamma_2, horizontal (seed 002: 1); equal to the trackers' bs_gamma2_xy").min(0.0).max(10000.0),
        gamma2_z = Variable::parameter("gamma2_z", BacksteppingGains::defaults().bs_gamma2_z, "1/s", "Gamma_2, vertical (seed 002: 1); equal to the trackers' bs_gamma2_z").min(0.0).max(10000.0),
        kappa = Variable::parameter("kappa", 0.7, "m4/s2", "Repulsive gain kappa (seed 002: 0.7)").min(0.0).max(1000.0),
        safety_distance = Variable::parameter("safety_distance", 0.5, "m", "R_s (seed 002: 0.5): the repulsion is capped at and below it").min(0.0).max(100.0),
        agent_range = Variable::parameter("agent_range", 3.0, "m", "R^p_u, the neighbours' perception range (seed 002's R^p: 3)").min(0.0).max(1000.0),
        obstacle_range = Variable::parameter("obstacle_range", 3.0, "m", "R^p_o, the obstacles' perception range (seed 002's R^p: 3)").min(0.0).max(1000.0),
        repulsion_cap = Variable::parameter("repulsion_cap", 10.0, "m/s2", "The most one entity pushes (the seed's force is unbounded at R_s)").min(0.0).max(1000.0),
        safety_filter = Variable::flag("safety_filter", true, "Filter each follower's commanded horizontal acceleration against the other followers and the obstacles (CBF, src/control/safety.rs)"),
        safety_radius = Variable::parameter("safety_radius", 0.6, "m", "The filter's epsilon: the distance kept in the plane from the other followers' centres and the obstacle surfaces (R_s + 0.1 m)").min(0.0).max(100.0),
        cbf_rate = Variable::parameter("cbf_rate", 4.0, "1/s", "Safety filter: double pole lambda of the barrier dynamics").min(0.01).max(100.0),
        cbf_delay = Variable::parameter("cbf_delay", 0.1, "s", "Safety filter: the conditions hold at the state predicted this far ahead").min(0.0).max(1.0),
        accel_limit = Variable::parameter("accel_limit", 9.80665, "m/s2", "Safety filter: the horizontal acceleration allowed per heading axis (the trackers' 45 degree tilt limit at 1 g)").min(0.0).max(100.0),
        collision_radius = Variable::parameter("collision_radius", 0.35, "m", "A follower closer than this to an obstacle surface has collided (FollowController's body_radius)").min(0.0).max(100.0),
        offsets[3 * MAX_FOLLOWERS] = offset_parameters(),
        leader[REFERENCE] = tracking_ports::reference_inputs(),
        states[STATE * MAX_FOLLOWERS] = state_inputs(),
        references[REFERENCE * MAX_FOLLOWERS] = reference_outputs(),
        formation_error = Variable::output("formation_error", "m", "max over the followers of |P_k - P^d_k|"),
        min_agent_distance = Variable::output("min_agent_distance", "m", "The smallest distance between two followers (the largest double with one follower)"),
        min_obstacle_clearance = Variable::output("min_obstacle_clearance", "m", "The smallest exact distance from a follower to an obstacle surface (negative inside)"),
        collision = Variable::flag_output("collision", "True when two followers are within safety_distance or a follower within collision_radius of an obstacle"),
    }
}

/// The guide: the scene it repels from (set when initialized).
#[derive(Clone, Debug, Default)]
pub struct FormationGuide {
    world: Option<Arc<World>>,
}

/// The graph the parameters name.
fn graph(store: &Store) -> Result<FormationGraph, ModelError> {
    let n = store.integers[V::followers.i()].clamp(1, MAX_FOLLOWERS as i32) as usize;
    let mut adjacency = [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS];
    let name = store.strings[V::graph.i()].as_str();
    let result = match name {
        "complete" => FormationGraph::complete(n),
        "ring" | "chain" => {
            for k in 1..n {
                adjacency[k - 1][k] = 1.0;
                adjacency[k][k - 1] = 1.0;
            }
            if name == "ring" && n > 2 {
                adjacency[0][n - 1] = 1.0;
                adjacency[n - 1][0] = 1.0;
            }
            let mut leader = [0.0; MAX_FOLLOWERS];
            if name == "ring" {
                leader = [1.0; MAX_FOLLOWERS];
            } else {
                leader[0] = 1.0;
            }
            FormationGraph::new(n, adjacency, leader)
        }
        other => {
            return Err(ModelError::Failed(format!(
                "graph = \"{other}\": must be complete, ring or chain"
            )));
        }
    };
    result.map_err(|e| ModelError::Failed(format!("graph = \"{name}\": {e}")))
}

fn vector(r: &[f64], at: usize) -> Vector3<f64> {
    Vector3::new(r[at], r[at + 1], r[at + 2])
}

impl FormationGuide {
    fn repulsion(store: &Store) -> RepulsionParams {
        let r = &store.reals;
        RepulsionParams {
            kappa: r[V::kappa.i()],
            safety_distance: r[V::safety_distance.i()],
            agent_range: r[V::agent_range.i()],
            obstacle_range: r[V::obstacle_range.i()],
            cap: r[V::repulsion_cap.i()],
        }
    }

    fn gains(store: &Store) -> FormationGains {
        let r = &store.reals;
        FormationGains {
            gamma1: Vector3::new(r[V::gamma1_xy.i()], r[V::gamma1_xy.i()], r[V::gamma1_z.i()]),
            gamma2: Vector3::new(r[V::gamma2_xy.i()], r[V::gamma2_xy.i()], r[V::gamma2_z.i()]),
        }
    }

    fn safety(store: &Store) -> SafetyParams<f64> {
        let r = &store.reals;
        SafetyParams {
            radius: r[V::safety_radius.i()],
            sampling_margin: 0.0,
            rate: r[V::cbf_rate.i()],
            accel_limit: r[V::accel_limit.i()],
            delay: r[V::cbf_delay.i()],
        }
    }
}

impl Model for FormationGuide {
    const IDENTIFIER: &'static str = "FormationGuide";
    const DESCRIPTION: &'static str = "Seed 002's distributed formation law (consensus over the graph, leader term, repulsion from neighbours and obstacles) with a CBF safety filter, for up to 8 followers: each follower's tracking reference for its tracker";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 2e-3,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        graph(store).map(|_| ())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        self.reload(store, context)
    }

    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        self.world = Some(Arc::new(super::load_scene(&store.strings[V::scene.i()], context)?));
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn discrete_outputs(&self, store: &mut Store) {
        let (Some(world), Ok(graph)) = (self.world.as_ref(), graph(store)) else {
            return;
        };
        let n = graph.followers();
        let (gains, repulsion, safety) = (Self::gains(store), Self::repulsion(store), Self::safety(store));
        let enforce = store.booleans[V::safety_filter.i()];
        let r = &store.reals;
        let l = V::leader.i();
        let leader = TrajectoryPoint {
            position: vector(r, l),
            velocity: vector(r, l + 3),
            acceleration: vector(r, l + 6),
            jerk: vector(r, l + 9),
        };
        let (yaw, yaw_rate) = (r[l + 12], r[l + 13]);
        let mut positions = [Vector3::zeros(); MAX_FOLLOWERS];
        let mut desired = [leader; MAX_FOLLOWERS];
        let mut errors = [TrackingError::zero(); MAX_FOLLOWERS];
        for k in 0..MAX_FOLLOWERS {
            let s = V::states.i() + STATE * k;
            positions[k] = vector(r, s);
            desired[k] = leader.offset_by(&vector(r, V::offsets.i() + 3 * k));
            errors[k] = TrackingError::of(&positions[k], &vector(r, s + 3), &desired[k]);
        }
        let mut outputs = [[0.0; REFERENCE]; MAX_FOLLOWERS];
        let (mut formation_error, mut min_agent, mut min_clearance) = (0.0_f64, f64::MAX, f64::MAX);
        let mut points = [SurfacePoint {
            point: Vector3::zeros(),
            distance: 0.0,
        }; OBSTACLE_POINTS];
        for k in 0..MAX_FOLLOWERS {
            let d = &desired[k];
            let mut acceleration = d.acceleration;
            if k < n {
                let p = positions[k];
                let reach = repulsion.obstacle_range.max(safety.radius);
                let found = world.nearest_points(&p, reach, &mut points);
                let obstacles = &points[..found];
                let neighbours = graph.neighbours(k).map(|(j, _)| positions[j]);
                let force = repulsion.force(&p, neighbours, obstacles.iter().map(|o| o.point));
                let law = position_law(&graph, &gains, k, &errors[..n], &force);
                let mut command = commanded(d, &law);
                let others = (0..n).filter(|&j| j != k).map(|j| [positions[j].x, positions[j].y]);
                let walls = obstacles.iter().map(|o| [o.point.x, o.point.y]);
                let v = errors[k].velocity + d.velocity;
                let filtered = filter(
                    [command.x, command.y],
                    [p.x, p.y],
                    [v.x, v.y],
                    [command.x, command.y],
                    yaw,
                    others.chain(walls),
                    reach,
                    &safety,
                    enforce,
                );
                (command.x, command.y) = (filtered.acceleration[0], filtered.acceleration[1]);
                acceleration = realizing(&command, &gains, &errors[k]);
                formation_error = formation_error.max(errors[k].position.norm());
                min_clearance = min_clearance.min(world.clearance(&p));
                for other in &positions[k + 1..n] {
                    min_agent = min_agent.min((p - other).norm());
                }
            }
            let rows = [d.position, d.velocity, acceleration, d.jerk];
            for (order, row) in rows.iter().enumerate() {
                outputs[k][3 * order..3 * order + 3].copy_from_slice(row.as_slice());
            }
            outputs[k][12] = yaw;
            outputs[k][13] = yaw_rate;
        }
        let collision = min_agent <= repulsion.safety_distance || min_clearance <= r[V::collision_radius.i()];
        let r = &mut store.reals;
        for (k, rows) in outputs.iter().enumerate() {
            let at = V::references.i() + REFERENCE * k;
            r[at..at + REFERENCE].copy_from_slice(rows);
        }
        r[V::formation_error.i()] = formation_error;
        r[V::min_agent_distance.i()] = min_agent;
        r[V::min_obstacle_clearance.i()] = min_clearance;
        store.booleans[V::collision.i()] = collision;
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_model() -> Self {
        Self {
            world: Some(Arc::new(World::new(crate::scene::seed002::formation()))),
        }
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // followers spread round the leader near the first cylinder, moving
        [0.0, 1.0]
            .into_iter()
            .map(|shift| {
                let mut s = defaults.clone();
                let l = V::leader.i();
                s.reals[l..l + 3].copy_from_slice(&[9.0 + shift, 12.0, 4.0]);
                s.reals[l + 3] = 1.0;
                for k in 0..MAX_FOLLOWERS {
                    let at = V::states.i() + STATE * k;
                    let spread = 0.3 * k as f64;
                    s.reals[at..at + STATE].copy_from_slice(&[10.0 + spread, 12.5 - spread, 4.2, 0.5, -0.2, 0.1]);
                }
                s
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Followers on their places round a leader at (5, 5, 4) moving +x (no obstacle within
    /// 3 m there), follower `moved` displaced by `by`.
    fn store(graph: &str, filter_on: bool, moved: usize, by: [f64; 3]) -> Store {
        let mut s = Store::from_table(&variable_table());
        s.set_string(V::graph.i(), graph.to_owned());
        s.booleans[V::safety_filter.i()] = filter_on;
        let l = V::leader.i();
        s.reals[l..l + 4].copy_from_slice(&[5.0, 5.0, 4.0, 1.0]);
        for (k, offset) in OFFSETS.iter().enumerate().take(3) {
            let at = V::states.i() + STATE * k;
            for a in 0..3 {
                let shift = if k == moved { by[a] } else { 0.0 };
                s.reals[at + a] = s.reals[l + a] - offset[a] + shift;
            }
            s.reals[at + 3] = 1.0;
        }
        s
    }

    fn follower_rows(s: &Store, k: usize) -> Vec<u64> {
        let at = V::references.i() + REFERENCE * k;
        s.reals[at..at + REFERENCE].iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn a_followers_reference_reads_only_its_graph_neighbours_with_the_filter_off() {
        let guide = FormationGuide::probe_model();
        // chain 1 - 2 - 3: follower 1 does not hear follower 3
        let (mut a, mut b) = (
            store("chain", false, 2, [0.0; 3]),
            store("chain", false, 2, [0.4, -0.3, 0.2]),
        );
        guide.discrete_outputs(&mut a);
        guide.discrete_outputs(&mut b);
        assert_eq!(follower_rows(&a, 0), follower_rows(&b, 0));
        assert_ne!(follower_rows(&a, 1), follower_rows(&b, 1));
        // on the complete graph it does
        let (mut a, mut b) = (
            store("complete", false, 2, [0.0; 3]),
            store("complete", false, 2, [0.4, -0.3, 0.2]),
        );
        guide.discrete_outputs(&mut a);
        guide.discrete_outputs(&mut b);
        assert_ne!(follower_rows(&a, 0), follower_rows(&b, 0));
    }

    #[test]
    fn a_follower_driven_at_another_is_turned_by_the_filter() {
        let guide = FormationGuide::probe_model();
        // follower 2 0.9 m north of follower 1, which closes on it at 3 m/s (everyone flies
        // north at 3 m/s, follower 2 stopped); no repulsion: the filter alone changes follower
        // 1's command (h = 0.3 m, h' = -3 m/s: at most -19 m/s^2 north, the law asks -10.6)
        let run = |filter_on: bool| {
            let mut s = store("complete", filter_on, 1, [2.0, -1.1, 0.0]);
            s.reals[V::kappa.i()] = 0.0;
            s.reals[V::leader.i() + 4] = 3.0;
            for k in [0, 2] {
                s.reals[V::states.i() + STATE * k + 4] = 3.0;
            }
            s.reals[V::states.i() + STATE + 3] = 0.0;
            guide.discrete_outputs(&mut s);
            s
        };
        let (on, off) = (run(true), run(false));
        let ay = V::references.i() + 7;
        assert!(
            on.reals[ay] < off.reals[ay] - 1.0,
            "{} vs {}",
            on.reals[ay],
            off.reals[ay]
        );
        assert!((on.reals[V::min_agent_distance.i()] - 0.9).abs() < 1e-9);
        assert!(!on.booleans[V::collision.i()]);
    }
}
