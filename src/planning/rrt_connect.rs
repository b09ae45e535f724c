//! Dual-tree RRT-Connect (Kuffner & LaValle 2000) over a 2-D free-space test, with every
//! iteration charged to an [`Effort`] so that the search stops within its budget, its
//! clearance-test cap and its wall-clock limit, including inside a connect phase. The nearest
//! vertex comes from the `kdtree` crate. The steps and their order are those of the `rrt`
//! crate's `dual_rrt_connect` (which this replaces because its connect loop has no bound), so
//! a seed gives the same path as before.

use kdtree::KdTree;
use kdtree::distance::squared_euclidean;

use super::effort::Effort;

/// One search tree: vertices, their parents, and a k-d tree over the vertices.
struct Tree {
    index: KdTree<f64, usize, [f64; 2]>,
    points: Vec<[f64; 2]>,
    parents: Vec<Option<usize>>,
    from_start: bool,
}

enum Extend {
    Reached(usize),
    Advanced(usize),
    Trapped,
}

fn distance(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    squared_euclidean(a, b).sqrt()
}

impl Tree {
    fn new(root: [f64; 2], from_start: bool) -> Self {
        let mut tree = Self {
            index: KdTree::new(2),
            points: Vec::new(),
            parents: Vec::new(),
            from_start,
        };
        let _ = tree.add(root, None);
        tree
    }

    /// Adds a vertex (None for a non-finite one, which the k-d tree refuses).
    fn add(&mut self, q: [f64; 2], parent: Option<usize>) -> Option<usize> {
        let i = self.points.len();
        self.index.add(q, i).ok()?;
        self.points.push(q);
        self.parents.push(parent);
        Some(i)
    }

    fn nearest(&self, q: &[f64; 2]) -> Option<usize> {
        let found = self.index.nearest(q, 1, &squared_euclidean).ok()?;
        found.first().map(|&(_, &i)| i)
    }

    /// One step of at most `step` from the nearest vertex towards `target`.
    fn extend(&mut self, target: &[f64; 2], step: f64, free: &mut impl FnMut(&[f64; 2]) -> bool) -> Extend {
        let Some(near_index) = self.nearest(target) else {
            return Extend::Trapped;
        };
        let near = self.points[near_index];
        let gap = distance(target, &near);
        let q = if gap < step {
            *target
        } else {
            [
                near[0] + (target[0] - near[0]) * step / gap,
                near[1] + (target[1] - near[1]) * step / gap,
            ]
        };
        if !free(&q) {
            return Extend::Trapped;
        }
        let Some(new_index) = self.add(q, Some(near_index)) else {
            return Extend::Trapped;
        };
        if distance(&q, target) < step {
            Extend::Reached(new_index)
        } else {
            Extend::Advanced(new_index)
        }
    }

    /// Extends towards `target` until it is reached, the way is blocked or `effort` is spent.
    fn connect(&mut self, target: &[f64; 2], step: f64, free: &mut impl FnMut(&[f64; 2]) -> bool) -> Extend {
        loop {
            match self.extend(target, step, free) {
                Extend::Advanced(_) => {}
                other => return other,
            }
        }
    }

    /// The ancestors of vertex `i`, nearest first (not `i` itself).
    fn ancestors(&self, mut i: usize) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        while let Some(parent) = self.parents.get(i).copied().flatten() {
            out.push(self.points[parent]);
            i = parent;
        }
        out
    }
}

/// A path from `start` to `goal` through free space, or None when `budget` iterations pass
/// (or `effort` is spent: the caller then reports the effort's error). `sample` draws the
/// random points; `free` tests a point (and is charged to `effort` by the caller).
pub fn dual_rrt_connect(
    (start, goal): ([f64; 2], [f64; 2]),
    mut free: impl FnMut(&[f64; 2]) -> bool,
    mut sample: impl FnMut() -> [f64; 2],
    step: f64,
    budget: usize,
    effort: &Effort,
) -> Option<Vec<[f64; 2]>> {
    let mut a = Tree::new(start, true);
    let mut b = Tree::new(goal, false);
    for _ in 0..budget {
        if !effort.iterate() {
            return None;
        }
        let target = sample();
        if let Extend::Advanced(new) | Extend::Reached(new) = a.extend(&target, step, &mut free) {
            let q_new = a.points[new];
            if let Extend::Reached(reached) = b.connect(&q_new, step, &mut free) {
                let mut path = a.ancestors(new);
                path.reverse();
                path.extend(b.ancestors(reached));
                if b.from_start {
                    path.reverse();
                }
                return Some(path);
            }
        }
        std::mem::swap(&mut a, &mut b);
    }
    None
}
