//! Seed 002, section 2.1 (state and action space discretization): the grid of n_x x n_y x n_z
//! nodes, each a state s of the virtual leader, the 26 moves to the centres of the faces
//! (d = 1), edges (d = sqrt 2) and vertices (d = sqrt 3) of the cube around a node, and the
//! obstacle set Lambda_o of section 2.2's reward. A planar grid (n_z = 1, for a walking person)
//! keeps the 8 in-plane moves.

use nalgebra::Vector3;

use crate::scene::World;

/// The most nodes a grid may have: the Q table then holds at most 26 x 250 000 doubles
/// (52 MB). Seed 002's grid has 18 000.
pub const MAX_NODES: usize = 250_000;

/// Default obstacle inflation [m]: a node is in Lambda_o when its exact clearance
/// ([`World::clearance`]) is below this. 1 m keeps the B-spline of the learned path at least
/// 0.5 m (seed 002's R_s) from every obstacle: every node of the path is at least 1 m away; the
/// straight move between two such nodes beside a round obstacle of radius r dips toward it by
/// at most the sagitta R - sqrt(R^2 - 1/2), R = r + 1 (0.1 m for r = 1.5 m: a move spans at
/// most sqrt 2 m across a vertical cylinder); and a cubic B-spline cuts a corner of its control
/// polygon by |P_{m-1} - 2 P_m + P_{m+1}| / 6 at the knots (0.17 m for a 45 degree turn of face
/// and edge moves, 0.24 m for a right angle of face moves). That leaves about 0.6 m: an
/// estimate, not a bound for every path, so the tests measure the curve itself on seed 002's
/// scene (2.2 m), and [`super::BSpline::min_clearance`] measures it for any scene.
pub const DEFAULT_INFLATION: f64 = 1.0;

/// A node by its indices along x, y, z (each from 0).
pub type Node = [usize; 3];

/// sqrt 3, the length of a vertex move in grid steps.
const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// Every move of the 26-neighbourhood, in lexicographic order of (dx, dy, dz).
const fn moves_3d() -> [[i8; 3]; 26] {
    let mut out = [[0; 3]; 26];
    let mut n = 0;
    let mut code = 0;
    while code < 27 {
        let step = [(code / 9) as i8 - 1, ((code / 3) % 3) as i8 - 1, (code % 3) as i8 - 1];
        if code != 13 {
            out[n] = step;
            n += 1;
        }
        code += 1;
    }
    out
}

/// The 8 in-plane moves (dz = 0), in the same order.
const fn moves_2d() -> [[i8; 3]; 8] {
    let all = moves_3d();
    let mut out = [[0; 3]; 8];
    let mut n = 0;
    let mut i = 0;
    while i < 26 {
        if all[i][2] == 0 {
            out[n] = all[i];
            n += 1;
        }
        i += 1;
    }
    out
}

/// The action set A of a 3-D grid: a_1 .. a_26.
pub const MOVES_3D: [[i8; 3]; 26] = moves_3d();
/// The action set of a planar grid.
pub const MOVES_2D: [[i8; 3]; 8] = moves_2d();

/// The step length d of a move, in grid steps: 1, sqrt 2 or sqrt 3 (the seed's d, whatever the
/// spacing in metres).
pub fn move_length(step: [i8; 3]) -> f64 {
    match step.iter().filter(|&&c| c != 0).count() {
        1 => 1.0,
        2 => std::f64::consts::SQRT_2,
        _ => SQRT_3,
    }
}

/// A regular grid of nodes: node (i, j, k) stands at origin + spacing (i, j, k).
#[derive(Clone, Debug, PartialEq)]
pub struct QGrid {
    /// The position of node (0, 0, 0) [m].
    pub origin: [f64; 3],
    /// The distance between neighbouring nodes along an axis [m].
    pub spacing: f64,
    /// (n_x, n_y, n_z); n_z = 1 is a planar grid.
    pub dims: [usize; 3],
}

/// Why a grid, an inflation or a start or goal point cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    #[error("the grid is unusable: {0}")]
    BadGrid(String),
    #[error("the inflation radius {0} m must be finite and non-negative")]
    BadInflation(f64),
    #[error("the {which} {point:?} is not within half a spacing of a grid node")]
    OffGrid { which: &'static str, point: [f64; 3] },
    #[error("the {which} {point:?} is an obstacle node (clearance {clearance:.3} m below the inflation {inflation} m)")]
    Blocked {
        which: &'static str,
        point: [f64; 3],
        clearance: f64,
        inflation: f64,
    },
    #[error("the start and the goal are the same node {0:?}")]
    StartIsGoal(Node),
}

impl QGrid {
    /// Seed 002's grid (n_x, n_y, n_z) = (30, 40, 15): nodes at x = 1..30, y = 1..40,
    /// z = 1..15 m, 1 m apart.
    pub fn seed002() -> Self {
        Self {
            origin: [1.0; 3],
            spacing: 1.0,
            dims: [30, 40, 15],
        }
    }

    /// A planar grid of n_x x n_y nodes at height `z` (8 moves).
    pub fn planar(origin: [f64; 2], z: f64, spacing: f64, dims: [usize; 2]) -> Self {
        Self {
            origin: [origin[0], origin[1], z],
            spacing,
            dims: [dims[0], dims[1], 1],
        }
    }

    /// Ok when the numbers are finite, the spacing positive and the node count within
    /// [`MAX_NODES`].
    pub fn check(&self) -> Result<(), GridError> {
        let bad = |reason: String| Err(GridError::BadGrid(reason));
        if !(self.spacing.is_finite() && self.spacing > 0.0) {
            return bad(format!("spacing {} m must be finite and positive", self.spacing));
        }
        if self.origin.iter().any(|c| !c.is_finite()) {
            return bad(format!("origin {:?} must be finite", self.origin));
        }
        let nodes = self.dims.iter().try_fold(1usize, |n, &d| n.checked_mul(d));
        match nodes {
            Some(n) if (1..=MAX_NODES).contains(&n) => {}
            _ => return bad(format!("{:?} nodes: between 1 and {MAX_NODES} allowed", self.dims)),
        }
        let far = self.dims.map(|d| d as f64 * self.spacing);
        if (0..3).any(|a| !(self.origin[a] + far[a]).is_finite()) {
            return bad("the far corner is not finite".to_owned());
        }
        Ok(())
    }

    /// The action set: 26 moves, or 8 on a planar grid.
    pub fn moves(&self) -> &'static [[i8; 3]] {
        if self.dims[2] == 1 { &MOVES_2D } else { &MOVES_3D }
    }

    /// The number of nodes (states).
    pub fn nodes(&self) -> usize {
        self.dims.iter().product()
    }

    /// The state index of a node (x fastest), None outside the grid.
    pub fn index(&self, node: Node) -> Option<usize> {
        let [nx, ny, nz] = self.dims;
        (node[0] < nx && node[1] < ny && node[2] < nz).then(|| node[0] + nx * (node[1] + ny * node[2]))
    }

    /// The node of a state index (no check).
    pub fn node(&self, index: usize) -> Node {
        let [nx, ny, _] = self.dims;
        let (nx, ny) = (nx.max(1), ny.max(1));
        [index % nx, (index / nx) % ny, index / (nx * ny)]
    }

    /// A node's position [m].
    pub fn position(&self, node: Node) -> Vector3<f64> {
        Vector3::from_fn(|a, _| self.origin[a] + self.spacing * node[a] as f64)
    }

    /// The node nearest to `point`, None when that is more than half a spacing beyond the
    /// grid along some axis or the point is not finite.
    pub fn nearest(&self, point: &Vector3<f64>) -> Option<Node> {
        let mut node = [0; 3];
        for (a, slot) in node.iter_mut().enumerate() {
            let f = ((point[a] - self.origin[a]) / self.spacing).round();
            if !(f >= 0.0 && f < self.dims[a] as f64) {
                return None;
            }
            *slot = f as usize;
        }
        Some(node)
    }

    /// The node one move from `node`, None out of bounds.
    pub fn neighbour(&self, node: Node, step: [i8; 3]) -> Option<Node> {
        let mut next = [0; 3];
        for a in 0..3 {
            next[a] = node[a].checked_add_signed(step[a] as isize)?;
        }
        self.index(next).map(|_| next)
    }
}

/// The grid as the leader sees it: the nodes in Lambda_o, the start and the goal.
#[derive(Clone, Debug, PartialEq)]
pub struct QEnvironment {
    grid: QGrid,
    blocked: Vec<bool>,
    start: Node,
    goal: Node,
    inflation: f64,
}

impl QEnvironment {
    /// The nodes nearest to `start` and `goal` (each within half a spacing of its node), and
    /// Lambda_o: the nodes whose exact clearance in `world` is below `inflation` (one
    /// [`World::clearance`] per node). Errors when the start or the goal is off the grid or in
    /// Lambda_o, or both are the same node.
    pub fn new(
        world: &World,
        grid: QGrid,
        inflation: f64,
        start: &Vector3<f64>,
        goal: &Vector3<f64>,
    ) -> Result<Self, GridError> {
        Self::with_clearance(|p| world.clearance(p), grid, inflation, start, goal)
    }

    /// [`QEnvironment::new`] with another clearance than the world's exact distance (a walker's:
    /// the distance to the obstacles' footprints).
    pub fn with_clearance(
        clearance: impl Fn(&Vector3<f64>) -> f64,
        grid: QGrid,
        inflation: f64,
        start: &Vector3<f64>,
        goal: &Vector3<f64>,
    ) -> Result<Self, GridError> {
        grid.check()?;
        if !(inflation.is_finite() && inflation >= 0.0) {
            return Err(GridError::BadInflation(inflation));
        }
        let blocked: Vec<bool> = (0..grid.nodes())
            .map(|i| clearance(&grid.position(grid.node(i))) < inflation)
            .collect();
        let place = |which: &'static str, point: &Vector3<f64>| {
            let p = [point.x, point.y, point.z];
            let node = grid.nearest(point).ok_or(GridError::OffGrid { which, point: p })?;
            let clearance = clearance(&grid.position(node));
            if clearance < inflation {
                return Err(GridError::Blocked {
                    which,
                    point: p,
                    clearance,
                    inflation,
                });
            }
            Ok(node)
        };
        let (start, goal) = (place("start", start)?, place("goal", goal)?);
        if start == goal {
            return Err(GridError::StartIsGoal(start));
        }
        Ok(Self {
            grid,
            blocked,
            start,
            goal,
            inflation,
        })
    }

    pub fn grid(&self) -> &QGrid {
        &self.grid
    }

    pub fn start(&self) -> Node {
        self.start
    }

    pub fn goal(&self) -> Node {
        self.goal
    }

    pub fn inflation(&self) -> f64 {
        self.inflation
    }

    /// True for a node in Lambda_o (and for one off the grid).
    pub fn is_blocked(&self, node: Node) -> bool {
        self.grid
            .index(node)
            .and_then(|i| self.blocked.get(i).copied())
            .unwrap_or(true)
    }

    /// How many nodes are in Lambda_o.
    pub fn blocked_count(&self) -> usize {
        self.blocked.iter().filter(|&&b| b).count()
    }

    /// The fewest moves from the start to the goal through free nodes (breadth-first over the
    /// grid's moves, one visit per node), or None when Lambda_o separates them: then no
    /// training can find a path.
    pub fn shortest_moves(&self) -> Option<usize> {
        let (Some(start), Some(goal)) = (self.grid.index(self.start), self.grid.index(self.goal)) else {
            return None;
        };
        let mut moves = vec![u32::MAX; self.grid.nodes()];
        moves[start] = 0;
        let mut queue = std::collections::VecDeque::from([start]);
        while let Some(i) = queue.pop_front() {
            if i == goal {
                return Some(moves[i] as usize);
            }
            let node = self.grid.node(i);
            for &step in self.grid.moves() {
                let Some(j) = self.grid.neighbour(node, step).and_then(|n| self.grid.index(n)) else {
                    continue;
                };
                if !self.blocked[j] && moves[j] == u32::MAX {
                    moves[j] = moves[i] + 1;
                    queue.push_back(j);
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::scene::{Scene, seed002};

    #[test]
    fn the_moves_are_the_26_and_8_neighbours_with_the_seeds_lengths() {
        let lengths: Vec<f64> = MOVES_3D.iter().map(|&m| move_length(m)).collect();
        assert_eq!(lengths.iter().filter(|&&d| d == 1.0).count(), 6);
        assert_eq!(lengths.iter().filter(|&&d| d == std::f64::consts::SQRT_2).count(), 12);
        assert_eq!(lengths.iter().filter(|&&d| d == 3f64.sqrt()).count(), 8);
        let mut distinct = MOVES_3D.to_vec();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), 26);
        assert!(MOVES_2D.iter().all(|m| m[2] == 0 && *m != [0, 0, 0]));
        assert_eq!(QGrid::planar([0.0; 2], 0.9, 0.5, [10, 10]).moves().len(), 8);
        assert_eq!(QGrid::seed002().moves().len(), 26);
    }

    #[test]
    fn nodes_indices_and_positions_agree_on_the_seeds_grid() {
        let grid = QGrid::seed002();
        assert_eq!(grid.nodes(), 18_000);
        for i in [0, 1, 29, 30, 1199, 1200, 17_999] {
            assert_eq!(grid.index(grid.node(i)), Some(i));
        }
        let corner = grid.position([29, 39, 14]);
        assert_eq!([corner.x, corner.y, corner.z], [30.0, 40.0, 15.0]);
        assert_eq!(grid.nearest(&Vector3::new(5.2, 4.8, 4.0)), Some([4, 4, 3]));
        assert_eq!(grid.nearest(&Vector3::new(0.4, 5.0, 4.0)), None);
        assert_eq!(grid.nearest(&Vector3::new(f64::NAN, 5.0, 4.0)), None);
        assert_eq!(grid.neighbour([0, 0, 0], [-1, 0, 0]), None);
        assert_eq!(grid.neighbour([29, 0, 0], [1, 0, 0]), None);
        assert_eq!(grid.neighbour([3, 3, 3], [1, -1, 1]), Some([4, 2, 4]));
    }

    #[test]
    fn bad_grids_and_points_are_errors() {
        let world = World::new(seed002::formation());
        let (start, goal) = (Vector3::from(seed002::START), Vector3::from(seed002::GOAL));
        let mut grid = QGrid::seed002();
        grid.spacing = 0.0;
        assert!(matches!(
            QEnvironment::new(&world, grid, 1.0, &start, &goal),
            Err(GridError::BadGrid(_))
        ));
        let mut grid = QGrid::seed002();
        grid.dims = [1000, 1000, 1000];
        assert!(matches!(
            QEnvironment::new(&world, grid, 1.0, &start, &goal),
            Err(GridError::BadGrid(_))
        ));
        let grid = QGrid::seed002();
        let inside = Vector3::new(12.0, 15.0, 4.0);
        let far = Vector3::new(50.0, 5.0, 4.0);
        assert!(matches!(
            QEnvironment::new(&world, grid.clone(), f64::NAN, &start, &goal),
            Err(GridError::BadInflation(_))
        ));
        assert!(matches!(
            QEnvironment::new(&world, grid.clone(), 1.0, &inside, &goal),
            Err(GridError::Blocked { which: "start", .. })
        ));
        assert!(matches!(
            QEnvironment::new(&world, grid.clone(), 1.0, &start, &far),
            Err(GridError::OffGrid { which: "goal", .. })
        ));
        assert!(matches!(
            QEnvironment::new(&world, grid, 1.0, &start, &start),
            Err(GridError::StartIsGoal(_))
        ));
    }

    #[test]
    fn the_shortest_free_path_counts_moves_and_a_wall_separates() {
        let world = World::new(seed002::formation());
        let (start, goal) = (Vector3::from(seed002::START), Vector3::from(seed002::GOAL));
        let env = QEnvironment::new(&world, QGrid::seed002(), DEFAULT_INFLATION, &start, &goal).unwrap();
        // [4, 4, 3] to [29, 37, 10]: 33 moves in free space (the largest index difference),
        // 36 around the three cylinders
        assert_eq!(env.shortest_moves(), Some(36));
        // a wall of obstacle nodes across a planar grid at x = 5 (clearance |x - 5| < 0.6)
        let grid = QGrid::planar([0.0, 0.0], 0.0, 1.0, [10, 10]);
        let wall = |p: &Vector3<f64>| (p.x - 5.0).abs();
        let (a, b) = (Vector3::new(1.0, 1.0, 0.0), Vector3::new(9.0, 8.0, 0.0));
        let walled = QEnvironment::with_clearance(wall, grid.clone(), 0.6, &a, &b).unwrap();
        assert_eq!(walled.shortest_moves(), None);
        let open = QEnvironment::with_clearance(wall, grid, 0.0, &a, &b).unwrap();
        assert_eq!(open.shortest_moves(), Some(8));
    }

    #[test]
    fn the_obstacle_nodes_are_those_closer_than_the_inflation() {
        let scene: Scene = seed002::formation();
        let world = World::new(scene);
        let (start, goal) = (Vector3::from(seed002::START), Vector3::from(seed002::GOAL));
        let env = QEnvironment::new(&world, QGrid::seed002(), DEFAULT_INFLATION, &start, &goal).unwrap();
        assert_eq!(env.start(), [4, 4, 3]);
        assert_eq!(env.goal(), [29, 37, 10]);
        let grid = env.grid();
        for i in 0..grid.nodes() {
            let node = grid.node(i);
            assert_eq!(env.is_blocked(node), world.clearance(&grid.position(node)) < 1.0);
        }
        // every layer is cut by the three 15 m cylinders: the same footprint on every z
        let per_layer = env.blocked_count() / 15;
        assert_eq!(env.blocked_count(), 15 * per_layer);
        assert!(per_layer > 40, "{per_layer}");
        assert!(env.is_blocked([100, 0, 0]));
    }
}
