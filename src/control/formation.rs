//! Seed 002's distributed position law (section 3.1), on the tracking interface:
//!
//!   U^P_i = -sum_j a_ij [Gamma_1 (P~_i - P~_j) + Gamma_2 (V~_i - V~_j)]
//!           - a_i0 (Gamma_1 P~_i + Gamma_2 V~_i) + F_i,
//!
//! with P^d_i = P_0 - Delta_i0 (section 1), P~_i = P_i - P^d_i, V~_i = V_i - P_dot^d_i, the
//! graph's a_ij and a_i0 ([`super::formation_graph`]) and the repulsion F_i
//! ([`super::formation_repulsion`]). Gamma_1, Gamma_2 are diagonal (the seed's are
//! diag(5, 5, 5) and diag(1, 1, 1), section 4).
//!
//! How it feeds a tracking law: every member of the family (seed 002's
//! [`super::backstepping`] among them) commands mu = p_ddot_ref - Gamma_1 (P - P_ref) -
//! Gamma_2 (V - V_ref) ([`super::translational::virtual_input`]). Given the reference
//! P_ref = P^d_i, V_ref = P_dot^d_i and
//!
//!   p_ddot_ref = p_ddot^d_i + U^P_i + Gamma_1 P~_i + Gamma_2 V~_i
//!              = p_ddot^d_i - sum_j a_ij [..] + (1 - a_i0) (Gamma_1 P~_i + Gamma_2 V~_i) + F_i,
//!
//! a law with the same Gamma commands exactly p_ddot^d_i + U^P_i: the seed's U^P_i plus the
//! leader's acceleration as a feed-forward (the backstepping law's one addition to the seed,
//! see its doc). [`realizing`] is that map for any commanded acceleration, so a safety filter
//! can act on the command (the drones' and obstacles' points) and hand the tracker the
//! reference that produces the filtered command.
//!
//! Nothing here allocates: the followers' errors are a slice the caller owns.

use nalgebra::Vector3;

use super::backstepping::BacksteppingGains;
use super::formation_graph::FormationGraph;

/// Gamma_1 and Gamma_2, diagonal (per axis x, y, z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormationGains {
    /// Gamma_1 [1/s^2].
    pub gamma1: Vector3<f64>,
    /// Gamma_2 [1/s].
    pub gamma2: Vector3<f64>,
}

impl FormationGains {
    /// Seed 002's gains (section 4): Gamma_1 = diag(5, 5, 5), Gamma_2 = diag(1, 1, 1).
    pub fn seed002() -> Self {
        Self {
            gamma1: Vector3::repeat(5.0),
            gamma2: Vector3::repeat(1.0),
        }
    }

    /// The position-loop gains of a backstepping tracker (so that the law and the tracker
    /// share Gamma, as [`realizing`] requires).
    pub fn of_backstepping(g: &BacksteppingGains<f64>) -> Self {
        Self {
            gamma1: Vector3::new(g.bs_gamma1_xy, g.bs_gamma1_xy, g.bs_gamma1_z),
            gamma2: Vector3::new(g.bs_gamma2_xy, g.bs_gamma2_xy, g.bs_gamma2_z),
        }
    }

    /// Gamma_1 e.position + Gamma_2 e.velocity.
    fn feedback(&self, e: &TrackingError) -> Vector3<f64> {
        self.gamma1.component_mul(&e.position) + self.gamma2.component_mul(&e.velocity)
    }
}

/// Seed 002's formation offsets Delta_i0 (section 4): the vertical triangle (-2, 0, 0),
/// (0, -2, 0), (0, 0, -1) m, so that P^d_i = P_0 - Delta_i0.
pub const SEED002_OFFSETS: [[f64; 3]; 3] = [[-2.0, 0.0, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, -1.0]];

/// A trajectory point: position and its derivatives up to the jerk (world ENU).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectoryPoint {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub jerk: Vector3<f64>,
}

impl TrajectoryPoint {
    /// P^d_i = P_0 - Delta_i0 (section 1) and its derivatives (those of P_0: Delta is constant).
    pub fn offset_by(&self, offset: &Vector3<f64>) -> Self {
        Self {
            position: self.position - offset,
            ..*self
        }
    }
}

/// P~_i = P_i - P^d_i and V~_i = V_i - P_dot^d_i (section 3.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingError {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
}

impl TrackingError {
    /// The error of a follower at `position`, `velocity` against its `desired` point.
    pub fn of(position: &Vector3<f64>, velocity: &Vector3<f64>, desired: &TrajectoryPoint) -> Self {
        Self {
            position: position - desired.position,
            velocity: velocity - desired.velocity,
        }
    }

    /// No error.
    pub fn zero() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
        }
    }
}

/// The consensus and leader terms of U^P_i for follower `i` (0-based): -sum_j a_ij
/// [Gamma_1 (P~_i - P~_j) + Gamma_2 (V~_i - V~_j)] - a_i0 (Gamma_1 P~_i + Gamma_2 V~_i).
/// `errors[j]` is follower j's error; only i's graph neighbours are read.
pub fn consensus(graph: &FormationGraph, gains: &FormationGains, i: usize, errors: &[TrackingError]) -> Vector3<f64> {
    let Some(own) = errors.get(i) else {
        return Vector3::zeros();
    };
    let mut sum = -gains.feedback(own) * graph.leader_access(i);
    for (j, a) in graph.neighbours(i) {
        if let Some(other) = errors.get(j) {
            let relative = TrackingError {
                position: own.position - other.position,
                velocity: own.velocity - other.velocity,
            };
            sum -= gains.feedback(&relative) * a;
        }
    }
    sum
}

/// U^P_i: [`consensus`] plus the repulsion `repulsion` (F_i).
pub fn position_law(
    graph: &FormationGraph,
    gains: &FormationGains,
    i: usize,
    errors: &[TrackingError],
    repulsion: &Vector3<f64>,
) -> Vector3<f64> {
    consensus(graph, gains, i, errors) + repulsion
}

/// The reference acceleration under which a tracking law with gains `gains` commands
/// `commanded`, for a follower with error `error` against the reference's position and
/// velocity: commanded + Gamma_1 P~ + Gamma_2 V~.
pub fn realizing(commanded: &Vector3<f64>, gains: &FormationGains, error: &TrackingError) -> Vector3<f64> {
    commanded + gains.feedback(error)
}

/// The acceleration the seed's law commands for follower i: p_ddot^d_i + U^P_i.
pub fn commanded(desired: &TrajectoryPoint, law: &Vector3<f64>) -> Vector3<f64> {
    desired.acceleration + law
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::control::airframe_model::AirframeModel;
    use crate::control::backstepping::Backstepping;
    use crate::control::formation_graph::MAX_FOLLOWERS;
    use crate::control::rpy_law::RpyLaw;
    use crate::control::tracking::{Reference, TrackingLaw, VehicleState, no_law_states};
    use crate::control::translational::virtual_input;
    use crate::math::attitude::quaternion_from_euler;
    use crate::math::rng::SplitMix64;

    fn seed_gains_tracker() -> Backstepping<f64> {
        let mut gains = BacksteppingGains::defaults();
        (
            gains.bs_gamma1_xy,
            gains.bs_gamma1_z,
            gains.bs_gamma2_xy,
            gains.bs_gamma2_z,
        ) = (5.0, 5.0, 1.0, 1.0);
        Backstepping {
            gains,
            airframe: AirframeModel::defaults(),
        }
    }

    fn vector(rng: &mut SplitMix64, scale: f64) -> Vector3<f64> {
        Vector3::new(
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
        )
    }

    #[test]
    fn the_tracker_fed_the_reference_commands_the_seeds_law_exactly() {
        let tracker = seed_gains_tracker();
        let gains = FormationGains::of_backstepping(&tracker.gains);
        assert_eq!(gains, FormationGains::seed002());
        let mut adjacency = [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS];
        (adjacency[0][1], adjacency[1][0], adjacency[1][2], adjacency[2][1]) = (1.0, 1.0, 0.5, 0.5);
        let mut leader = [0.0; MAX_FOLLOWERS];
        leader[0] = 1.0; // followers 2 and 3 do not see the leader: the (1 - a_i0) case
        let graph = FormationGraph::new(3, adjacency, leader).unwrap();
        let mut rng = SplitMix64::new(7);
        for _ in 0..200 {
            let leader_point = TrajectoryPoint {
                position: vector(&mut rng, 20.0),
                velocity: vector(&mut rng, 3.0),
                acceleration: vector(&mut rng, 2.0),
                jerk: vector(&mut rng, 1.0),
            };
            let states: [(Vector3<f64>, Vector3<f64>); 3] =
                std::array::from_fn(|_| (vector(&mut rng, 20.0), vector(&mut rng, 3.0)));
            let desired: [TrajectoryPoint; 3] =
                std::array::from_fn(|i| leader_point.offset_by(&Vector3::from(SEED002_OFFSETS[i])));
            let errors: [TrackingError; 3] =
                std::array::from_fn(|i| TrackingError::of(&states[i].0, &states[i].1, &desired[i]));
            for i in 0..3 {
                let force = vector(&mut rng, 5.0);
                let law = position_law(&graph, &gains, i, &errors, &force);
                let expected = commanded(&desired[i], &law);
                let reference = Reference {
                    position: desired[i].position,
                    velocity: desired[i].velocity,
                    acceleration: realizing(&expected, &gains, &errors[i]),
                    jerk: desired[i].jerk,
                    shift: [0.0; 2],
                    yaw: 0.3,
                    yaw_rate: 0.0,
                    yaw_acceleration: 0.0,
                    compensation: None,
                };
                let x = VehicleState {
                    position: states[i].0,
                    velocity: states[i].1,
                    attitude: quaternion_from_euler(0.0, 0.0, 0.3),
                    rates: Vector3::zeros(),
                };
                let horizontal = tracker.acceleration(&x, &reference, &no_law_states());
                let outer = tracker.outer_gains();
                let mu = virtual_input(&x, &reference, &outer.kp, &outer.kd);
                // the terms are O(100) m/s^2 at most (5 * 40 m); a few ulps of that
                let tolerance = 1e-12 * (1.0 + expected.norm());
                assert!((horizontal[0] - expected.x).abs() < tolerance);
                assert!((horizontal[1] - expected.y).abs() < tolerance);
                assert!((mu.z - expected.z).abs() < tolerance);
            }
        }
    }

    #[test]
    fn equal_errors_leave_only_the_leader_term_and_zero_errors_nothing() {
        let graph = FormationGraph::complete(4).unwrap();
        let gains = FormationGains::seed002();
        let e = TrackingError {
            position: Vector3::new(0.3, -0.2, 0.1),
            velocity: Vector3::new(0.0, 0.5, -0.4),
        };
        let errors = [e; 4];
        let u = consensus(&graph, &gains, 2, &errors);
        let expected = -(gains.gamma1.component_mul(&e.position) + gains.gamma2.component_mul(&e.velocity));
        assert!((u - expected).norm() < 1e-15);
        assert_eq!(
            consensus(&graph, &gains, 1, &[TrackingError::zero(); 4]),
            Vector3::zeros()
        );
        // an index outside the slice commands nothing
        assert_eq!(consensus(&graph, &gains, 7, &errors), Vector3::zeros());
    }

    #[test]
    fn the_neighbour_terms_sum_to_zero_over_an_undirected_graph() {
        // 1^T (L kron Gamma) x = 0 for a symmetric Laplacian: the leader terms are all that remain
        let graph = FormationGraph::complete(5).unwrap();
        let gains = FormationGains::seed002();
        let mut rng = SplitMix64::new(11);
        let errors: [TrackingError; 5] = std::array::from_fn(|_| TrackingError {
            position: vector(&mut rng, 2.0),
            velocity: vector(&mut rng, 1.0),
        });
        let total: Vector3<f64> = (0..5).map(|i| consensus(&graph, &gains, i, &errors)).sum();
        let leader: Vector3<f64> = errors.iter().map(|e| -gains.feedback(e)).sum();
        assert!((total - leader).norm() < 1e-12);
    }

    #[test]
    fn double_integrators_under_the_law_reach_the_formation() {
        // P_ddot_i = p_ddot^d_i + U^P_i (section 3.1's position loop, the seed's own plant):
        // the errors obey E_ddot = -((L + B) kron Gamma_2) E_dot - ((L + B) kron Gamma_1) E.
        // On the path 1-2-3 with only follower 1 seeing the leader, L + B has eigenvalues
        // 0.198, 1.555, 3.247; the slowest error mode s^2 + 0.198 s + 0.99 decays as
        // e^(-0.099 t), so from 2 m errors 120 s leaves 2 e^-11.9 = 1.4e-5 m (bar 1e-4).
        let mut adjacency = [[0.0; MAX_FOLLOWERS]; MAX_FOLLOWERS];
        (adjacency[0][1], adjacency[1][0], adjacency[1][2], adjacency[2][1]) = (1.0, 1.0, 1.0, 1.0);
        let mut leader = [0.0; MAX_FOLLOWERS];
        leader[0] = 1.0;
        let graph = FormationGraph::new(3, adjacency, leader).unwrap();
        let gains = FormationGains::seed002();
        // a leader at constant velocity: with semi-implicit Euler the discrete error dynamics
        // are then exactly autonomous (a curved path would force an O(dt) residual)
        let leader_at = |t: f64| TrajectoryPoint {
            position: Vector3::new(1.0 + 0.8 * t, 0.5 * t, 4.0 + 0.1 * t),
            velocity: Vector3::new(0.8, 0.5, 0.1),
            acceleration: Vector3::zeros(),
            jerk: Vector3::zeros(),
        };
        let mut p = [
            Vector3::new(2.0, 0.0, 4.0),
            Vector3::new(0.0, 2.0, 3.0),
            Vector3::new(-1.0, 1.0, 6.0),
        ];
        let mut v = [Vector3::zeros(); 3];
        let dt = 1e-3;
        let steps = 120_000;
        let mut errors = [TrackingError::zero(); 3];
        for k in 0..steps {
            let t = f64::from(k) * dt;
            let desired: [TrajectoryPoint; 3] =
                std::array::from_fn(|i| leader_at(t).offset_by(&Vector3::from(SEED002_OFFSETS[i])));
            for i in 0..3 {
                errors[i] = TrackingError::of(&p[i], &v[i], &desired[i]);
            }
            for i in 0..3 {
                let a = commanded(
                    &desired[i],
                    &position_law(&graph, &gains, i, &errors, &Vector3::zeros()),
                );
                // semi-implicit Euler: stable at dt = 1 ms for poles up to |s| ~ 5 rad/s
                v[i] += a * dt;
                p[i] += v[i] * dt;
            }
        }
        for e in errors {
            assert!(e.position.norm() < 1e-4, "{e:?}");
        }
    }
}
