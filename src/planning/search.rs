//! The search: dual RRT-Connect ([`super::rrt_connect`]) with our seeded sampler and a
//! free-space test on the scene's footprints, then optional shortcut pruning, all within one
//! [`Effort`].

use nalgebra::Vector3;

use super::effort::Effort;
use super::q_grid::{QEnvironment, QGrid};
use super::q_learning::{QConfig, train_within};
use super::rrt_connect::dual_rrt_connect;
use crate::math::rng::SplitMix64;
use crate::scene::{Scene, ground_clearance};

/// Extra clearance the search keeps, so that the straight edges between its nodes (at most
/// `2 x SEARCH_MARGIN` long) stay at least the person radius away: the clearance is
/// 1-Lipschitz along an edge, so it drops by at most half the edge length between nodes.
const SEARCH_MARGIN: f64 = 0.05;
/// Spacing of the clearance samples along straight and curved pieces [m].
pub(crate) const CHECK_STEP: f64 = 0.01;

/// What to plan.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanRequest {
    /// The points to visit in order: start, optional waypoints, goal (and start again in a loop).
    pub route: Vec<[f64; 2]>,
    pub person_radius: f64,
    pub seed: u64,
    /// RRT-Connect iterations allowed per leg.
    pub budget: usize,
    pub shortcut: bool,
    /// Wall-clock limit of the whole plan (search, pruning, rounding) [s].
    pub time_limit: f64,
}

/// Which search finds each leg of the route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Planner {
    /// Seed 000's RRT-Connect, seeded by the request's seed, within its budget.
    RrtConnect,
    /// Seed 002's Q-learning (section 2, its alpha, gamma and epsilon) on a planar grid of
    /// `cell` m over the scene's bounds with the 8 in-plane moves, `episodes` episodes seeded by
    /// the request's seed; the greedy path from the node nearest the start to the node nearest
    /// the goal. A node is an obstacle node (Lambda_o) when its footprint clearance is below
    /// the person radius + the search margin + cell / sqrt(2): then every point of a move
    /// between two free nodes, within cell / sqrt(2) of one of them, clears the person radius.
    QLearning { cell: f64, episodes: usize },
}

/// Why no path was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    #[error("{field} = {point:?} is {problem}")]
    BadPoint {
        field: String,
        point: [f64; 2],
        problem: String,
    },
    #[error("planning stopped: too much work ({what}): {detail}")]
    TooMuchWork { what: String, detail: String },
    #[error("Q-learning from {from:?} to {to:?}: {detail}")]
    Learning {
        from: [f64; 2],
        to: [f64; 2],
        detail: String,
    },
    #[error("no path from {from:?} to {to:?} within the budget of {budget} iterations (the goal may be unreachable)")]
    Exhausted {
        from: [f64; 2],
        to: [f64; 2],
        budget: usize,
    },
}

/// True when the straight segment a-b keeps `clearance` (sampled every CHECK_STEP); false
/// as well once `effort` is spent (the caller then fails with the effort's error).
pub(crate) fn segment_clear(scene: &Scene, a: [f64; 2], b: [f64; 2], clearance: f64, effort: &Effort) -> bool {
    let length = (b[0] - a[0]).hypot(b[1] - a[1]);
    let n = (length / CHECK_STEP).ceil().max(1.0) as usize;
    (0..=n).all(|k| {
        let f = k as f64 / n as f64;
        effort.spend(scene.obstacles.len())
            && ground_clearance(scene, a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])) >= clearance
    })
}

/// Checks a route point is inside the bounds and clear of obstacles.
fn check_point(scene: &Scene, field: &str, p: [f64; 2], radius: f64) -> Result<(), PlanError> {
    let b = &scene.bounds;
    let bad = |problem: String| {
        Err(PlanError::BadPoint {
            field: field.to_owned(),
            point: p,
            problem,
        })
    };
    if !(p[0] > b.min[0] && p[0] < b.max[0] && p[1] > b.min[1] && p[1] < b.max[1]) {
        return bad(format!("outside the bounds {:?} to {:?}", &b.min[..2], &b.max[..2]));
    }
    let clearance = ground_clearance(scene, p[0], p[1]);
    if clearance < radius + SEARCH_MARGIN {
        return bad(format!(
            "inside an obstacle or closer to one than the person radius {radius} m plus {SEARCH_MARGIN} m (clearance {clearance:.3} m)"
        ));
    }
    Ok(())
}

/// Greedy shortcut pruning: from each kept point jump to the farthest later point in view.
fn shortcut(scene: &Scene, points: &[[f64; 2]], radius: f64, effort: &Effort) -> Result<Vec<[f64; 2]>, PlanError> {
    let mut kept = Vec::with_capacity(points.len());
    let mut i = 0;
    while i + 1 < points.len() {
        kept.push(points[i]);
        let mut j = points.len() - 1;
        while j > i + 1 && !segment_clear(scene, points[i], points[j], radius, effort) {
            effort.check()?;
            j -= 1;
        }
        i = j;
    }
    effort.check()?;
    kept.extend(points.last());
    Ok(kept)
}

/// The seed of leg `leg_index` of a route planned with `seed`.
fn leg_seed(seed: u64, leg_index: u64) -> u64 {
    seed ^ leg_index.wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// One leg by Q-learning ([`Planner::QLearning`]): the start, the greedy path's nodes, the goal.
fn q_leg(
    scene: &Scene,
    (from, to): ([f64; 2], [f64; 2]),
    request: &PlanRequest,
    (cell, episodes): (f64, usize),
    leg_index: u64,
    effort: &Effort,
) -> Result<Vec<[f64; 2]>, PlanError> {
    let failed = |detail: String| PlanError::Learning { from, to, detail };
    let b = &scene.bounds;
    let count = |axis: usize| ((b.max[axis] - b.min[axis]) / cell).floor().clamp(1.0, 1e9) as usize;
    let grid = QGrid::planar(
        [b.min[0] + cell / 2.0, b.min[1] + cell / 2.0],
        b.min[2],
        cell,
        [count(0), count(1)],
    );
    let inflation = request.person_radius + SEARCH_MARGIN + cell * std::f64::consts::FRAC_1_SQRT_2;
    let clearance = |p: &Vector3<f64>| {
        effort.spend(scene.obstacles.len());
        ground_clearance(scene, p.x, p.y)
    };
    let at = |p: [f64; 2]| Vector3::new(p[0], p[1], b.min[2]);
    let env = QEnvironment::with_clearance(clearance, grid, inflation, &at(from), &at(to)).map_err(|e| {
        failed(format!(
            "{e} (grid of {cell} m, obstacle nodes within {inflation:.3} m)"
        ))
    })?;
    effort.check()?;
    if env.shortest_moves().is_none() {
        return Err(failed(format!(
            "the grid's free nodes do not connect the start and the goal (grid of {cell} m, obstacle nodes within {inflation:.3} m of an obstacle; a finer q_cell keeps narrower gaps)"
        )));
    }
    let config = QConfig {
        episodes,
        ..QConfig::seed002(&env, leg_seed(request.seed, leg_index))
    };
    let training = train_within(&env, &config, effort).map_err(|e| failed(e.to_string()))?;
    let nodes = training
        .waypoints(env.grid().nodes())
        .map_err(|e| failed(format!("{e} after {episodes} episodes (more episodes may converge)")))?;
    let mut points = vec![from];
    points.extend(nodes.iter().map(|p| [p.x, p.y]));
    points.push(to);
    // the start and the goal are within cell / sqrt(2) of their nodes, and clear
    for pair in [&points[..2], &points[points.len() - 2..]] {
        if !segment_clear(scene, pair[0], pair[1], request.person_radius, effort) {
            effort.check()?;
            return Err(failed(format!(
                "the way from {:?} to its grid node {:?} is blocked",
                pair[0], pair[1]
            )));
        }
    }
    Ok(points)
}

/// One leg by RRT-Connect, with a sampler seeded per leg.
fn leg(
    scene: &Scene,
    from: [f64; 2],
    to: [f64; 2],
    request: &PlanRequest,
    leg_index: u64,
    effort: &Effort,
) -> Result<Vec<[f64; 2]>, PlanError> {
    let b = &scene.bounds;
    let mut rng = SplitMix64::new(leg_seed(request.seed, leg_index));
    let sample = || [rng.uniform(b.min[0], b.max[0]), rng.uniform(b.min[1], b.max[1])];
    let free = |q: &[f64; 2]| {
        effort.spend(scene.obstacles.len())
            && ground_clearance(scene, q[0], q[1]) >= request.person_radius + SEARCH_MARGIN
    };
    let found = dual_rrt_connect((from, to), free, sample, 2.0 * SEARCH_MARGIN, request.budget, effort);
    effort.check()?;
    found.ok_or(PlanError::Exhausted {
        from,
        to,
        budget: request.budget,
    })
}

/// A planned route: the raw RRT-Connect polyline and the pruned one (equal when pruning is off).
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    pub raw: Vec<[f64; 2]>,
    pub pruned: Vec<[f64; 2]>,
}

/// Plans the whole route within `effort`.
pub fn plan_route(scene: &Scene, request: &PlanRequest, effort: &Effort) -> Result<Route, PlanError> {
    plan_route_with(scene, request, Planner::RrtConnect, effort)
}

/// [`plan_route`] with the legs found by `planner`.
pub fn plan_route_with(
    scene: &Scene,
    request: &PlanRequest,
    planner: Planner,
    effort: &Effort,
) -> Result<Route, PlanError> {
    for (i, p) in request.route.iter().enumerate() {
        let field = match i {
            0 => "start".to_owned(),
            i if i + 1 == request.route.len() => "goal".to_owned(),
            i => format!("waypoints[{}]", i - 1),
        };
        check_point(scene, &field, *p, request.person_radius)?;
    }
    let mut raw: Vec<[f64; 2]> = Vec::new();
    let mut pruned: Vec<[f64; 2]> = Vec::new();
    for (k, pair) in request.route.windows(2).enumerate() {
        let points = match planner {
            Planner::RrtConnect => leg(scene, pair[0], pair[1], request, k as u64, effort)?,
            Planner::QLearning { cell, episodes } => {
                q_leg(scene, (pair[0], pair[1]), request, (cell, episodes), k as u64, effort)?
            }
        };
        let short = if request.shortcut {
            shortcut(scene, &points, request.person_radius, effort)?
        } else {
            points.clone()
        };
        for (target, piece) in [(&mut raw, points), (&mut pruned, short)] {
            let skip = usize::from(!target.is_empty());
            target.extend(piece.into_iter().skip(skip));
        }
    }
    Ok(Route { raw, pruned })
}
