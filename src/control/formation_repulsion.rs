//! Seed 002's repulsive potential field (section 3.1, "Artificial Potential Field Design"):
//! the force F_i on follower i from the entities c it perceives, the other drones within
//! R^p_u and the obstacles within R^p_o, each along the line from the entity to the drone:
//!
//!   |F_i,c| = kappa (1 / (R_i,c - R_s) - 1 / R^p) / (R_i,c - R_s)^2   for R_s < R_i,c < R^p,
//!   0 for R_i,c >= R^p,
//!
//! R_i,c = |P_i - P_c|, P_c the other drone's position or the obstacle's nearest surface
//! point (the seed's dist(P_i, Obstacle_k)), and F_i the vector sum. The seed's minus sign is
//! read as the direction: away from the entity (the force repels). The seed's values
//! (section 4's table): kappa = 0.7, R_s = 0.5 m, R^p = 3 m. F_i adds to the virtual control
//! U^P_i, an acceleration, so kappa is in m^4/s^2.
//!
//! Departures, both where the seed's formula is not defined or not bounded:
//! - the seed's magnitude grows without bound as R_i,c -> R_s and is not defined at or below
//!   R_s; here it is capped at `cap` [m/s^2] (default 10, about what the tracking family's
//!   45 degree tilt limit can realize horizontally, so a larger push would be clipped anyway),
//!   and at R_i,c <= R_s it is `cap`. The seed's guarantee R > R_s rests on the unbounded
//!   force; with the cap it does not, and the formation's safety filter
//!   ([`super::safety`]) is what keeps the distance;
//! - at R_i,c = 0 (the entity at the drone) there is no direction: that entity adds nothing;
//! - the seed's magnitude is not zero at R^p (kappa (1/(R^p - R_s) - 1/R^p) / (R^p - R_s)^2,
//!   0.0075 m/s^2 at the seed's values): the field steps there, as the seed writes it.

use nalgebra::Vector3;

/// The field's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RepulsionParams {
    /// kappa_ci, the repulsive gain [m^4/s^2] (seed 002: 0.7).
    pub kappa: f64,
    /// R_s, the safety distance [m] (seed 002: 0.5).
    pub safety_distance: f64,
    /// R^p_u, the perception range for the other drones [m] (seed 002's R^p: 3).
    pub agent_range: f64,
    /// R^p_o, the perception range for the obstacles [m] (seed 002's R^p: 3).
    pub obstacle_range: f64,
    /// The most one entity pushes [m/s^2] (not the seed's: its force is unbounded at R_s).
    pub cap: f64,
}

impl RepulsionParams {
    /// Seed 002's table (section 4) and the cap of 10 m/s^2.
    pub fn seed002() -> Self {
        Self {
            kappa: 0.7,
            safety_distance: 0.5,
            agent_range: 3.0,
            obstacle_range: 3.0,
            cap: 10.0,
        }
    }

    /// |F_i,c| at distance `distance` for the perception range `range` [m/s^2].
    pub fn magnitude(&self, distance: f64, range: f64) -> f64 {
        if distance >= range {
            return 0.0;
        }
        let gap = distance - self.safety_distance;
        if gap <= 0.0 {
            return self.cap;
        }
        let seed = self.kappa * (1.0 / gap - 1.0 / range) / (gap * gap);
        seed.min(self.cap)
    }

    /// F_i,c as a vector: `magnitude` along P_i - P_c.
    pub fn push(&self, position: &Vector3<f64>, entity: &Vector3<f64>, range: f64) -> Vector3<f64> {
        let away = position - entity;
        let distance = away.norm();
        if distance <= 0.0 {
            return Vector3::zeros();
        }
        away * (self.magnitude(distance, range) / distance)
    }

    /// F_i: the sum over the perceived drones (positions `agents`, range R^p_u) and obstacle
    /// surface points (`obstacles`, range R^p_o).
    pub fn force(
        &self,
        position: &Vector3<f64>,
        agents: impl Iterator<Item = Vector3<f64>>,
        obstacles: impl Iterator<Item = Vector3<f64>>,
    ) -> Vector3<f64> {
        let from_agents = agents.fold(Vector3::zeros(), |sum, p| {
            sum + self.push(position, &p, self.agent_range)
        });
        obstacles.fold(from_agents, |sum, p| sum + self.push(position, &p, self.obstacle_range))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnitude_is_the_seeds_inside_the_band() {
        let p = RepulsionParams::seed002();
        // R = 1.5: gap 1, 0.7 (1 - 1/3) / 1 = 0.4667 (below the cap); exact up to rounding
        let expected = 0.7 * (1.0 - 1.0 / 3.0);
        assert!((p.magnitude(1.5, 3.0) - expected).abs() < 1e-15);
        // R = 2: gap 1.5
        let expected = 0.7 * (1.0 / 1.5 - 1.0 / 3.0) / 2.25;
        assert!((p.magnitude(2.0, 3.0) - expected).abs() < 1e-15);
        assert_eq!(p.magnitude(3.0, 3.0), 0.0);
        assert_eq!(p.magnitude(7.0, 3.0), 0.0);
    }

    #[test]
    fn magnitude_is_capped_near_and_below_the_safety_distance() {
        let p = RepulsionParams::seed002();
        // gap 0.2: the seed's 81.7 m/s^2 is capped
        assert_eq!(p.magnitude(0.7, 3.0), p.cap);
        assert_eq!(p.magnitude(0.5, 3.0), p.cap);
        assert_eq!(p.magnitude(0.1, 3.0), p.cap);
        // monotone non-increasing over the band (sampled every cm)
        let mut previous = f64::INFINITY;
        for k in 0..300 {
            let m = p.magnitude(0.01 * f64::from(k), 3.0);
            assert!(m <= previous, "at {} m", 0.01 * f64::from(k));
            previous = m;
        }
    }

    #[test]
    fn force_points_away_and_sums() {
        let p = RepulsionParams::seed002();
        let me = Vector3::new(0.0, 0.0, 2.0);
        let left = Vector3::new(-1.5, 0.0, 2.0);
        let right = Vector3::new(1.5, 0.0, 2.0);
        let one = p.force(&me, [left].into_iter(), std::iter::empty());
        assert!(one.x > 0.0 && one.y == 0.0 && one.z == 0.0);
        // symmetric entities cancel
        let both = p.force(&me, [left].into_iter(), [right].into_iter());
        assert!(both.norm() < 1e-15);
        // an obstacle point beyond R^p_o adds nothing; a coincident entity adds nothing
        let far = p.force(&me, std::iter::empty(), [Vector3::new(0.0, 3.5, 2.0), me].into_iter());
        assert_eq!(far, Vector3::zeros());
    }
}
