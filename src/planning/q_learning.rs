//! Seed 002, sections 2.2-2.3: Q-learning of the virtual leader's path on a [`QEnvironment`].
//! The reward r = r_act(d) + r_env(s') with r_act = -d and r_env = +100 at the goal, -50 in
//! Lambda_o or out of bounds, 0 otherwise; the epsilon-greedy policy pi(s); the update
//! Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)] from Q = 0; the seed's
//! alpha 0.1, gamma 0.8, epsilon 0.1 and 6e5 episodes; then the greedy path, the waypoints
//! P_0^m that section 2.4's B-spline smooths (section 4.1: start (5, 5, 4), goal (30, 38, 11)).
//!
//! What the seed leaves open, decided here:
//! - Every episode starts at the start node. Reaching the goal ends it (r = 100 - d, no
//!   bootstrap); so does a move into Lambda_o or out of bounds (r = -50 - d, no bootstrap):
//!   the leader has crashed, and the Q value of that move is exactly its reward.
//! - An episode also ends after `max_steps` moves, a time limit and not a terminal state (its
//!   last update still bootstraps). The default 4 (n_x + n_y + n_z) (340 on the seed's grid)
//!   is nearly ten times the 36 moves of the seed's shortest start-goal path
//!   ([`QEnvironment::shortest_moves`]), room for the early exploring episodes (Q = 0 is
//!   optimistic: every reward but the goal's is negative), and it bounds the work: at most
//!   episodes x max_steps moves (2.04e8 for the seed's numbers).
//! - argmax ties go to the lowest action index ([`super::MOVES_3D`]'s order); a random action
//!   is uniform over all of A, the greedy one included.
//! - The only randomness is one [`SplitMix64`] stream from `seed`: per move one draw decides
//!   exploring (u < epsilon) and an exploring move draws its action. Same seed, same Q table,
//!   learning curve and path, bit for bit.
//!
//! Cost: one move is a table look-up and one update; the lowest-index argmax of every row is
//! kept with the table, and a row is rescanned (26 values) only when its greedy value drops.
//! Measured in release on a shared 2-core machine: 2.0-3.1 s for the seed's 6e5 episodes on
//! seed 002's scene (4.8e7 moves, 40-65 ns a move); memory 8 + 4 bytes per (s, a) (5.6 MB).

use nalgebra::Vector3;

use super::effort::Effort;
use super::q_grid::{GridError, Node, QEnvironment, move_length};
use crate::math::rng::{SplitMix64, unit_interval};

/// The seed's learning rate alpha.
pub const ALPHA: f64 = 0.1;
/// The seed's discount factor gamma.
pub const GAMMA: f64 = 0.8;
/// The seed's exploration rate epsilon.
pub const EPSILON: f64 = 0.1;
/// The seed's N_episodes.
pub const EPISODES: usize = 600_000;
/// r_env at the goal.
pub const GOAL_REWARD: f64 = 100.0;
/// r_env in Lambda_o or out of bounds.
pub const OBSTACLE_REWARD: f64 = -50.0;
/// The most episodes one training may run (its learning curve: 12 bytes per episode).
pub const MAX_EPISODES: usize = 10_000_000;
/// The most moves one training may make: episodes x max_steps must stay within this (at the
/// measured 40-65 ns a move, under 35 s; the seed's numbers allow 2.04e8).
pub const MAX_TRAINING_STEPS: u64 = 500_000_000;

/// The learning parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct QConfig {
    pub alpha: f64,
    pub gamma: f64,
    pub epsilon: f64,
    pub episodes: usize,
    /// The most moves of one episode.
    pub max_steps: usize,
    /// The seed of the SplitMix64 stream.
    pub seed: u64,
}

impl QConfig {
    /// The seed's parameters, the default step cap 4 (n_x + n_y + n_z) of `env`'s grid.
    pub fn seed002(env: &QEnvironment, seed: u64) -> Self {
        Self {
            alpha: ALPHA,
            gamma: GAMMA,
            epsilon: EPSILON,
            episodes: EPISODES,
            max_steps: 4 * env.grid().dims.iter().sum::<usize>(),
            seed,
        }
    }
}

/// Why a training did not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QLearningError {
    #[error(transparent)]
    Grid(#[from] GridError),
    #[error("{name} = {value} is out of range: {range}")]
    BadParameter {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    #[error(
        "too much work: {episodes} episodes of up to {max_steps} moves exceed the limit of {MAX_TRAINING_STEPS} moves"
    )]
    TooMuchWork { episodes: usize, max_steps: usize },
    #[error("training stopped after {episodes} episodes: {detail}")]
    Stopped { episodes: usize, detail: String },
}

/// Why the greedy policy gives no path from the start to the goal.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GreedyPathError {
    #[error("the greedy policy enters the obstacle node {node:?} at move {step}")]
    EntersObstacle { node: Node, step: usize },
    #[error("the greedy policy leaves the grid from {node:?} at move {step}")]
    LeavesGrid { node: Node, step: usize },
    #[error("the greedy policy loops: it comes back to {node:?} at move {step}")]
    Loops { node: Node, step: usize },
    #[error("the greedy policy does not reach the goal within {cap} moves")]
    TooLong { cap: usize },
}

/// The next state of a move out of bounds or into Lambda_o (MAX_NODES < 2^32).
const OUT: u32 = u32::MAX;

/// A trained Q table with its learning curve.
#[derive(Clone, Debug)]
pub struct Training {
    env: QEnvironment,
    config: QConfig,
    q: Vec<f64>,
    rewards: Vec<f64>,
    steps: Vec<u32>,
}

fn check(config: &QConfig) -> Result<(), QLearningError> {
    let bad = |name, value, range| Err(QLearningError::BadParameter { name, value, range });
    if !(config.alpha > 0.0 && config.alpha <= 1.0) {
        return bad("alpha", config.alpha, "(0, 1]");
    }
    if !(config.gamma >= 0.0 && config.gamma < 1.0) {
        return bad("gamma", config.gamma, "[0, 1)");
    }
    if !(0.0..=1.0).contains(&config.epsilon) {
        return bad("epsilon", config.epsilon, "[0, 1]");
    }
    if config.episodes > MAX_EPISODES {
        return bad("episodes", config.episodes as f64, "at most MAX_EPISODES = 1e7");
    }
    if config.max_steps == 0 || config.max_steps > u32::MAX as usize {
        return bad("max_steps", config.max_steps as f64, "1 to 2^32 - 1");
    }
    if (config.episodes as u64).saturating_mul(config.max_steps as u64) > MAX_TRAINING_STEPS {
        return Err(QLearningError::TooMuchWork {
            episodes: config.episodes,
            max_steps: config.max_steps,
        });
    }
    Ok(())
}

/// The lowest-index argmax of one row and its value.
fn best(row: &[f64]) -> (usize, f64) {
    let mut best = (0, f64::NEG_INFINITY);
    for (a, &v) in row.iter().enumerate() {
        if v > best.1 {
            best = (a, v);
        }
    }
    best
}

/// The state each (s, a) leads to, row by state: [`OUT`] for a move out of bounds or into
/// Lambda_o.
fn transitions(env: &QEnvironment) -> Vec<u32> {
    let grid = env.grid();
    let moves = grid.moves();
    let mut next = vec![OUT; grid.nodes() * moves.len()];
    for (k, slot) in next.iter_mut().enumerate() {
        let node = grid.node(k / moves.len());
        let target = moves
            .get(k % moves.len())
            .and_then(|&m| grid.neighbour(node, m))
            .filter(|&n| !env.is_blocked(n));
        if let Some(i) = target.and_then(|n| grid.index(n)) {
            *slot = i as u32;
        }
    }
    next
}

/// Trains a Q table on `env` (sections 2.2-2.3). Bounded: at most episodes x max_steps moves.
pub fn train(env: &QEnvironment, config: &QConfig) -> Result<Training, QLearningError> {
    train_within(env, config, &Effort::new(1e6))
}

/// How often [`train_within`] reads its budget's clock [episodes].
const CLOCK_EVERY_EPISODES: usize = 1024;

/// [`train`] charged to `effort`'s wall-clock limit (read every 1024 episodes): a training that
/// passes it stops with [`QLearningError::Stopped`], never with a partial result.
pub fn train_within(env: &QEnvironment, config: &QConfig, effort: &Effort) -> Result<Training, QLearningError> {
    check(config)?;
    let grid = env.grid();
    let moves = grid.moves();
    let (actions, states) = (moves.len(), grid.nodes());
    let goal = grid.index(env.goal()).unwrap_or(OUT as usize);
    let start = grid.index(env.start()).unwrap_or(0);
    let next = transitions(env);
    let r_act: Vec<f64> = moves.iter().map(|&m| -move_length(m)).collect();
    let (alpha, gamma) = (config.alpha, config.gamma);
    let mut q = vec![0.0; states * actions];
    // every row's lowest-index argmax and its value, kept exact through every update
    let mut greedy = vec![(0usize, 0.0f64); states];
    let mut rng = SplitMix64::new(config.seed);
    let mut rewards = Vec::with_capacity(config.episodes);
    let mut steps = Vec::with_capacity(config.episodes);
    for episode in 0..config.episodes {
        if episode % CLOCK_EVERY_EPISODES == 0 && !effort.iterate() {
            return Err(QLearningError::Stopped {
                episodes: episode,
                detail: effort.check().err().map(|e| e.to_string()).unwrap_or_default(),
            });
        }
        let mut s = start;
        let (mut total, mut count) = (0.0, 0u32);
        while (count as usize) < config.max_steps {
            let a = if unit_interval(rng.next_u64()) < config.epsilon {
                ((rng.next_u64() as u128 * actions as u128) >> 64) as usize
            } else {
                greedy[s].0
            };
            let k = s * actions + a;
            let target = next[k] as usize;
            let (r_env, terminal) = if target == goal {
                (GOAL_REWARD, true)
            } else if target >= states {
                (OBSTACLE_REWARD, true)
            } else {
                (0.0, false)
            };
            let r = r_act[a] + r_env;
            total += r;
            count += 1;
            let bootstrap = if terminal { 0.0 } else { gamma * greedy[target].1 };
            let value = q[k] + alpha * (r + bootstrap - q[k]);
            q[k] = value;
            let (best_a, best_v) = greedy[s];
            if a == best_a && value < best_v {
                greedy[s] = best(&q[s * actions..(s + 1) * actions]);
            } else if a == best_a || value > best_v || (value == best_v && a < best_a) {
                greedy[s] = (a, value);
            }
            if terminal {
                break;
            }
            s = target;
        }
        rewards.push(total);
        steps.push(count);
    }
    Ok(Training {
        env: env.clone(),
        config: config.clone(),
        q,
        rewards,
        steps,
    })
}

impl Training {
    /// The environment it was trained on.
    pub fn environment(&self) -> &QEnvironment {
        &self.env
    }

    pub fn config(&self) -> &QConfig {
        &self.config
    }

    /// The Q table, row by state index ([`super::QGrid::index`]), one column per action.
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// The learning curve: the total reward of every episode.
    pub fn rewards(&self) -> &[f64] {
        &self.rewards
    }

    /// The moves of every episode.
    pub fn steps(&self) -> &[u32] {
        &self.steps
    }

    /// The moves of the whole training.
    pub fn total_steps(&self) -> u64 {
        self.steps.iter().map(|&n| n as u64).sum()
    }

    /// The greedy action at `node` (lowest index on ties), None off the grid.
    pub fn greedy_action(&self, node: Node) -> Option<usize> {
        let actions = self.env.grid().moves().len();
        let s = self.env.grid().index(node)?;
        self.q.get(s * actions..(s + 1) * actions).map(|row| best(row).0)
    }

    /// The greedy policy's nodes from the start to the goal, both included: an error when it
    /// enters Lambda_o, leaves the grid, comes back to a node (it would loop for ever) or
    /// takes more than `cap` moves.
    pub fn greedy_path(&self, cap: usize) -> Result<Vec<Node>, GreedyPathError> {
        let grid = self.env.grid();
        let moves = grid.moves();
        let mut visited = vec![false; grid.nodes()];
        let mut node = self.env.start();
        let mut path = vec![node];
        for step in 1..=cap {
            if let Some(seen) = grid.index(node).and_then(|i| visited.get_mut(i)) {
                *seen = true;
            }
            let a = self.greedy_action(node).unwrap_or(0);
            let Some(next) = moves.get(a).and_then(|&m| grid.neighbour(node, m)) else {
                return Err(GreedyPathError::LeavesGrid { node, step });
            };
            if self.env.is_blocked(next) {
                return Err(GreedyPathError::EntersObstacle { node: next, step });
            }
            if grid.index(next).and_then(|i| visited.get(i).copied()).unwrap_or(false) {
                return Err(GreedyPathError::Loops { node: next, step });
            }
            path.push(next);
            if next == self.env.goal() {
                return Ok(path);
            }
            node = next;
        }
        Err(GreedyPathError::TooLong { cap })
    }

    /// The greedy path's node positions [m]: the waypoints P_0^m of section 2.4.
    pub fn waypoints(&self, cap: usize) -> Result<Vec<Vector3<f64>>, GreedyPathError> {
        let grid = self.env.grid();
        Ok(self.greedy_path(cap)?.into_iter().map(|n| grid.position(n)).collect())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use std::sync::OnceLock;
    use std::time::Instant;

    use super::*;
    use crate::planning::{BSpline, ConstantSpeed, DEFAULT_INFLATION, MOVES_3D, QGrid};
    use crate::scene::{World, seed002};

    /// The seed of the seed-count training.
    const SEED: u64 = 2024;

    fn world() -> World {
        World::new(seed002::formation())
    }

    fn environment(world: &World) -> QEnvironment {
        let (start, goal) = (Vector3::from(seed002::START), Vector3::from(seed002::GOAL));
        QEnvironment::new(world, QGrid::seed002(), DEFAULT_INFLATION, &start, &goal).unwrap()
    }

    /// The seed's full training (6e5 episodes) on the seed 002 scene, once for all the tests
    /// that need it, and its time.
    fn full() -> &'static (Training, f64) {
        static FULL: OnceLock<(Training, f64)> = OnceLock::new();
        FULL.get_or_init(|| {
            let env = environment(&world());
            let config = QConfig::seed002(&env, SEED);
            let started = Instant::now();
            let training = train(&env, &config).unwrap();
            (training, started.elapsed().as_secs_f64())
        })
    }

    fn mean(values: &[f64]) -> f64 {
        values.iter().sum::<f64>() / values.len() as f64
    }

    #[test]
    fn the_seeds_training_converges_to_a_path_from_start_to_goal() {
        let (training, seconds) = full();
        let curve = training.rewards();
        assert_eq!(curve.len(), EPISODES);
        assert_eq!(training.config().max_steps, 340);
        let (first, last) = (mean(&curve[..6000]), mean(&curve[EPISODES - 6000..]));
        let path = training.greedy_path(1000).unwrap();
        let env = training.environment();
        assert_eq!((path.first(), path.last()), (Some(&env.start()), Some(&env.goal())));
        let moves = env.grid().moves();
        let mut cost = 0.0;
        for pair in path.windows(2) {
            let step = [0, 1, 2].map(|a| (pair[1][a] as i64 - pair[0][a] as i64) as i8);
            assert!(moves.contains(&step), "{pair:?}");
            assert!(!env.is_blocked(pair[1]));
            cost += move_length(step);
        }
        // the greedy episode's total reward: 100 at the goal less the path's cost
        let greedy_return = GOAL_REWARD - cost;
        eprintln!(
            "seed 002, {EPISODES} episodes (seed {SEED}): {seconds:.2} s in release, {} moves; mean reward of the \
             first / last 1 %: {first:.1} / {last:.1}; greedy path {} nodes, cost {cost:.2}, return {greedy_return:.2}",
            training.total_steps(),
            path.len()
        );
        assert!(last > first + 50.0, "{first} -> {last}");
        assert!(last > 0.0, "{last}");
        // at least the 33 moves of the longest axis (25, 33, 7), and not much more
        assert!((34..=70).contains(&path.len()), "{}", path.len());
        assert!(training.total_steps() <= (EPISODES * 340) as u64);
    }

    #[test]
    fn the_smoothed_path_keeps_the_seeds_safety_distance() {
        let (training, _) = full();
        let waypoints = training.waypoints(1000).unwrap();
        let curve = BSpline::cubic(waypoints.clone()).unwrap();
        let world = world();
        let nearest = curve.min_clearance(&world, 0.01).unwrap();
        let nodes = waypoints
            .iter()
            .map(|p| world.clearance(p))
            .fold(f64::INFINITY, f64::min);
        let nodes_xyz: Vec<_> = waypoints.iter().map(|p| [p.x, p.y, p.z]).collect();
        eprintln!("waypoints: {nodes_xyz:?}");
        eprintln!(
            "clearance: nodes {nodes:.3} m, B-spline {:.3} m at {:?}",
            nearest.clearance, nearest.point
        );
        assert!(nodes >= DEFAULT_INFLATION);
        assert!(nearest.clearance >= 0.5 + 0.005, "{nearest:?}");
        assert!((curve.position(0.0) - Vector3::from(seed002::START)).norm() < 1e-12);
        assert!((curve.position(curve.end()) - Vector3::from(seed002::GOAL)).norm() < 1e-12);
        // the leader's reference P_0(t) at 1 m/s along it
        let reference = ConstantSpeed::new(curve, 1.0).unwrap();
        let (first, last) = (reference.at(0.0), reference.at(reference.duration()));
        assert!((first.position - Vector3::from(seed002::START)).norm() < 1e-9);
        assert!((last.position - Vector3::from(seed002::GOAL)).norm() < 1e-9);
        assert!((first.velocity.norm() - 1.0).abs() < 1e-9 && (last.velocity.norm() - 1.0).abs() < 1e-9);
        eprintln!(
            "reference: {:.2} m in {:.2} s",
            reference.length(),
            reference.duration()
        );
    }

    #[test]
    fn the_same_seed_trains_bit_for_bit_the_same() {
        let (first, _) = full();
        let env = environment(&world());
        let again = train(&env, &QConfig::seed002(&env, SEED)).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert!(bits(first.q()) == bits(again.q()));
        assert!(bits(first.rewards()) == bits(again.rewards()));
        assert_eq!(first.steps(), again.steps());
        assert_eq!(first.greedy_path(1000), again.greedy_path(1000));
    }

    #[test]
    fn another_seed_explores_differently() {
        let env = environment(&world());
        let run = |seed| {
            let config = QConfig {
                episodes: 20_000,
                ..QConfig::seed002(&env, seed)
            };
            train(&env, &config).unwrap()
        };
        let (a, b, c) = (run(1), run(2), run(1));
        assert_ne!(a.steps(), b.steps());
        assert!(
            a.rewards()
                .iter()
                .zip(b.rewards())
                .any(|(x, y)| x.to_bits() != y.to_bits())
        );
        assert!(a.q().iter().zip(c.q()).all(|(x, y)| x.to_bits() == y.to_bits()));
    }

    #[test]
    fn a_walker_learns_on_a_planar_grid_with_8_moves() {
        let world = world();
        let grid = QGrid::planar([1.0, 1.0], 1.0, 1.0, [30, 40]);
        let (start, goal) = (Vector3::new(5.0, 5.0, 1.0), Vector3::new(30.0, 38.0, 1.0));
        let env = QEnvironment::new(&world, grid, DEFAULT_INFLATION, &start, &goal).unwrap();
        let config = QConfig {
            episodes: 100_000,
            ..QConfig::seed002(&env, 7)
        };
        assert_eq!(config.max_steps, 4 * 71);
        let training = train(&env, &config).unwrap();
        assert_eq!(training.q().len(), 1200 * 8);
        let path = training.greedy_path(1000).unwrap();
        assert!(path.iter().all(|n| n[2] == 0 && !env.is_blocked(*n)));
        assert_eq!(path.last(), Some(&env.goal()));
    }

    #[test]
    fn a_training_past_its_time_limit_stops_with_an_error() {
        let env = environment(&world());
        let stopped = train_within(&env, &QConfig::seed002(&env, 1), &Effort::new(0.0)).err();
        assert!(
            matches!(stopped, Some(QLearningError::Stopped { episodes: 0, .. })),
            "{stopped:?}"
        );
        let message = stopped.map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains("time"), "{message}");
    }

    #[test]
    fn bad_parameters_are_errors_before_any_work() {
        let env = environment(&world());
        let base = QConfig::seed002(&env, 1);
        let bad = |change: fn(&mut QConfig)| {
            let mut config = base.clone();
            change(&mut config);
            train(&env, &config).err()
        };
        assert!(matches!(
            bad(|c| c.alpha = 0.0),
            Some(QLearningError::BadParameter { name: "alpha", .. })
        ));
        assert!(matches!(
            bad(|c| c.gamma = 1.0),
            Some(QLearningError::BadParameter { name: "gamma", .. })
        ));
        assert!(matches!(
            bad(|c| c.epsilon = f64::NAN),
            Some(QLearningError::BadParameter { name: "epsilon", .. })
        ));
        assert!(matches!(
            bad(|c| c.max_steps = 0),
            Some(QLearningError::BadParameter { name: "max_steps", .. })
        ));
        assert!(matches!(
            bad(|c| c.episodes = usize::MAX),
            Some(QLearningError::BadParameter { name: "episodes", .. })
        ));
        assert!(matches!(
            bad(|c| (c.episodes, c.max_steps) = (MAX_EPISODES, 100)),
            Some(QLearningError::TooMuchWork { .. })
        ));
    }

    #[test]
    fn a_policy_that_fails_is_an_error_not_a_panic() {
        let world = world();
        let env = environment(&world);
        let untrained = train(
            &env,
            &QConfig {
                episodes: 0,
                ..QConfig::seed002(&env, 1)
            },
        )
        .unwrap();
        // Q = 0: every tie goes to action 0, (-1, -1, -1), from (4, 4, 3) off the grid's corner
        assert_eq!(
            untrained.greedy_path(100),
            Err(GreedyPathError::LeavesGrid {
                node: [1, 1, 0],
                step: 4
            })
        );
        assert_eq!(full().0.greedy_path(3), Err(GreedyPathError::TooLong { cap: 3 }));
        // beside the first pillar, (-1, -1, -1) enters it
        let (start, goal) = (Vector3::new(14.0, 18.0, 5.0), Vector3::from(seed002::GOAL));
        let env = QEnvironment::new(&world, QGrid::seed002(), DEFAULT_INFLATION, &start, &goal).unwrap();
        let untrained = train(
            &env,
            &QConfig {
                episodes: 0,
                ..QConfig::seed002(&env, 1)
            },
        )
        .unwrap();
        assert_eq!(
            untrained.greedy_path(100),
            Err(GreedyPathError::EntersObstacle {
                node: [12, 16, 3],
                step: 1
            })
        );
        // a table that sends +x from the start and -x back: a loop
        let mut looping = untrained;
        let (plus_x, minus_x) = (
            MOVES_3D.iter().position(|m| *m == [1, 0, 0]).unwrap(),
            MOVES_3D.iter().position(|m| *m == [-1, 0, 0]).unwrap(),
        );
        let grid = looping.env.grid().clone();
        let here = grid.index(looping.env.start()).unwrap();
        let there = grid
            .index(grid.neighbour(looping.env.start(), [1, 0, 0]).unwrap())
            .unwrap();
        looping.q[here * 26 + plus_x] = 1.0;
        looping.q[there * 26 + minus_x] = 1.0;
        assert_eq!(
            looping.greedy_path(100),
            Err(GreedyPathError::Loops {
                node: looping.env.start(),
                step: 2
            })
        );
    }
}
