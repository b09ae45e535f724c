//! Seed 002's communication topology (section 1): an undirected graph G over the followers
//! 1..N with weights a_ij = a_ji >= 0 (a_ii = 0), and the leader access a_i0 >= 0 (the
//! diagonal of the seed's B in L + B, section 3.3).
//!
//! The seed asks for an undirected connected graph; its stability argument (section 3.3) also
//! needs L + B positive definite, which for a connected G holds exactly when some follower has
//! a_i0 > 0. [`FormationGraph::new`] checks all three (symmetry, connectivity, leader access),
//! so a graph that exists is one the seed's analysis covers.

/// The most followers a graph (and the formation built on it) holds.
pub const MAX_FOLLOWERS: usize = 8;

/// Why a graph was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GraphError {
    #[error("a formation needs 1 to {MAX_FOLLOWERS} followers, got {0}")]
    FollowerCount(usize),
    #[error("weight a_{i}{j} = {value} is not a finite number >= 0")]
    BadWeight { i: usize, j: usize, value: f64 },
    #[error("self-loop a_{0}{0} must be 0")]
    SelfLoop(usize),
    #[error("the graph is not undirected: a_{i}{j} != a_{j}{i}")]
    Asymmetric { i: usize, j: usize },
    #[error("the graph is not connected: follower {0} is not reachable from follower 1")]
    Disconnected(usize),
    #[error("no follower has leader access (every a_i0 = 0): L + B is singular")]
    NoLeaderAccess,
}

/// An undirected, connected, weighted graph over up to [`MAX_FOLLOWERS`] followers, with the
/// leader access of each. Followers are indexed from 0 here (the seed's 1..N).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormationGraph {
    followers: usize,
    adjacency: [[f64; MAX_FOLLOWERS]; MAX_FOLLOWERS],
    leader: [f64; MAX_FOLLOWERS],
}

impl FormationGraph {
    /// The graph of `adjacency` (row i, column j: a_ij; the first `followers` rows and
    /// columns are read) and `leader` (a_i0), checked.
    pub fn new(
        followers: usize,
        adjacency: [[f64; MAX_FOLLOWERS]; MAX_FOLLOWERS],
        leader: [f64; MAX_FOLLOWERS],
    ) -> Result<Self, GraphError> {
        if followers == 0 || followers > MAX_FOLLOWERS {
            return Err(GraphError::FollowerCount(followers));
        }
        let n = followers;
        for (i, row) in adjacency.iter().enumerate().take(n) {
            if !(leader[i].is_finite() && leader[i] >= 0.0) {
                return Err(GraphError::BadWeight {
                    i: i + 1,
                    j: 0,
                    value: leader[i],
                });
            }
            for (j, &value) in row.iter().enumerate().take(n) {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(GraphError::BadWeight {
                        i: i + 1,
                        j: j + 1,
                        value,
                    });
                }
                if i == j && value != 0.0 {
                    return Err(GraphError::SelfLoop(i + 1));
                }
                if value != adjacency[j][i] {
                    return Err(GraphError::Asymmetric { i: i + 1, j: j + 1 });
                }
            }
        }
        // connectivity: breadth-first from follower 0 over the positive weights
        let mut reached = [false; MAX_FOLLOWERS];
        let mut queue = [0usize; MAX_FOLLOWERS];
        let (mut head, mut tail) = (0, 1);
        reached[0] = true;
        while head < tail {
            let i = queue[head];
            head += 1;
            for j in 0..n {
                if adjacency[i][j] > 0.0 && !reached[j] {
                    reached[j] = true;
                    queue[tail] = j;
                    tail += 1;
                }
            }
        }
        if let Some(missing) = (0..n).find(|&i| !reached[i]) {
            return Err(GraphError::Disconnected(missing + 1));
        }
        if leader.iter().take(n).all(|&a| a == 0.0) {
            return Err(GraphError::NoLeaderAccess);
        }
        let mut graph = Self {
            followers: n,
            adjacency: [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS],
            leader: [0.0; MAX_FOLLOWERS],
        };
        for i in 0..n {
            graph.leader[i] = leader[i];
            graph.adjacency[i][..n].copy_from_slice(&adjacency[i][..n]);
        }
        Ok(graph)
    }

    /// The complete graph with unit weights and every follower seeing the leader (the seed's
    /// three followers all exchange states; it does not print its a_ij, so unit weights).
    pub fn complete(followers: usize) -> Result<Self, GraphError> {
        let mut adjacency = [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS];
        for (i, row) in adjacency.iter_mut().enumerate() {
            for (j, a) in row.iter_mut().enumerate() {
                *a = if i == j { 0.0 } else { 1.0 };
            }
        }
        Self::new(followers, adjacency, [1.0; MAX_FOLLOWERS])
    }

    /// The number of followers N.
    pub fn followers(&self) -> usize {
        self.followers
    }

    /// a_ij (0-based followers; 0 outside the graph).
    pub fn weight(&self, i: usize, j: usize) -> f64 {
        if i < self.followers && j < self.followers {
            self.adjacency[i][j]
        } else {
            0.0
        }
    }

    /// a_i0, the leader access of follower i (0-based; 0 outside the graph).
    pub fn leader_access(&self, i: usize) -> f64 {
        if i < self.followers { self.leader[i] } else { 0.0 }
    }

    /// The neighbours j of follower i (a_ij > 0) with their weights.
    pub fn neighbours(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        (0..self.followers).filter_map(move |j| {
            let a = self.weight(i, j);
            (a > 0.0).then_some((j, a))
        })
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn path(n: usize) -> [[f64; MAX_FOLLOWERS]; MAX_FOLLOWERS] {
        let mut a = [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS];
        for i in 1..n {
            a[i - 1][i] = 1.0;
            a[i][i - 1] = 1.0;
        }
        a
    }

    fn first_only() -> [f64; MAX_FOLLOWERS] {
        let mut b = [0.0; MAX_FOLLOWERS];
        b[0] = 1.0;
        b
    }

    #[test]
    fn complete_and_path_graphs_are_accepted() {
        let complete = FormationGraph::complete(3).unwrap();
        assert_eq!(complete.neighbours(0).map(|(j, _)| j).collect::<Vec<_>>(), vec![1, 2]);
        assert_eq!(complete.leader_access(2), 1.0);
        assert_eq!(complete.weight(0, 5), 0.0);
        let chain = FormationGraph::new(5, path(5), first_only()).unwrap();
        assert_eq!(chain.neighbours(2).map(|(j, _)| j).collect::<Vec<_>>(), vec![1, 3]);
        assert_eq!(chain.leader_access(4), 0.0);
    }

    #[test]
    fn asymmetric_disconnected_and_leaderless_graphs_are_refused() {
        let mut a = path(3);
        a[0][1] = 2.0;
        assert_eq!(
            FormationGraph::new(3, a, first_only()),
            Err(GraphError::Asymmetric { i: 1, j: 2 })
        );
        let mut cut = path(4);
        cut[1][2] = 0.0;
        cut[2][1] = 0.0;
        assert_eq!(
            FormationGraph::new(4, cut, first_only()),
            Err(GraphError::Disconnected(3))
        );
        assert_eq!(
            FormationGraph::new(3, path(3), [0.0; MAX_FOLLOWERS]),
            Err(GraphError::NoLeaderAccess)
        );
        let mut looped = path(3);
        looped[1][1] = 1.0;
        assert_eq!(
            FormationGraph::new(3, looped, first_only()),
            Err(GraphError::SelfLoop(2))
        );
        let mut negative = path(3);
        negative[0][1] = -1.0;
        negative[1][0] = -1.0;
        assert!(matches!(
            FormationGraph::new(3, negative, first_only()),
            Err(GraphError::BadWeight { i: 1, j: 2, .. })
        ));
        assert_eq!(FormationGraph::complete(0), Err(GraphError::FollowerCount(0)));
        assert_eq!(
            FormationGraph::complete(MAX_FOLLOWERS + 1),
            Err(GraphError::FollowerCount(MAX_FOLLOWERS + 1))
        );
    }

    #[test]
    fn weights_outside_the_followers_are_ignored() {
        let mut a = path(2);
        a[5][6] = 3.0; // beyond N = 2: not read
        let graph = FormationGraph::new(2, a, first_only()).unwrap();
        assert_eq!(graph.weight(5, 6), 0.0);
    }
}
