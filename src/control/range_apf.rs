//! Seed 001's APF repulsion ("Artificial Potential Field", Khatib's F_rep; the law is
//! [`super::apf::khatib`]) as FollowController's avoidance on the rays' detected points.
//!
//! F = sum over the detected points within rho0 of K_rep (1/rho - 1/rho0) (1/rho^2) (x - x_o) / rho,
//! planar, rho the horizontal distance from the vehicle centre to the point (not the ray's
//! range: on a tilted drone a body-frame ray's point off the horizontal plane reads nearer),
//! floored at [`super::apf::RHO_FLOOR`]. The attraction of seed 001's APF is the cascade's own
//! position loop toward the setpoint, so only the repulsion is added. The force is a velocity
//! command [m/s], as seed 001's Simulink feeds it to the desired velocity: it adds to the
//! reference velocity, i.e. kd_xy F to the commanded acceleration. Generic over [`Real`].

use super::apf::{RHO_FLOOR, khatib};
use crate::model::Real;

/// The planar repulsion [m/s] at `vehicle` from the detected points `hits` (`hit` says which
/// rays detect anything).
pub fn range_repulsion<T: Real>(k_rep: T, rho0: T, vehicle: [T; 2], hits: &[[T; 3]; 8], hit: &[bool; 8]) -> [T; 2] {
    let mut force = [T::zero(); 2];
    for (point, _) in hits.iter().zip(hit).filter(|(_, detected)| **detected) {
        let (dx, dy) = (vehicle[0] - point[0], vehicle[1] - point[1]);
        let squared = dx * dx + dy * dy;
        if squared.re() <= 0.0 {
            continue;
        }
        let distance = squared.sqrt();
        if distance.re() >= rho0.re() {
            continue;
        }
        let rho = distance.max(T::from(RHO_FLOOR));
        let magnitude = khatib(k_rep, rho0, rho);
        force[0] += magnitude * dx / distance;
        force[1] += magnitude * dy / distance;
    }
    force
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_point_pushes_away_with_khatibs_magnitude_and_none_beyond_rho0() {
        let mut hit = [false; 8];
        let mut hits = [[0.0; 3]; 8];
        hit[0] = true;
        hits[0] = [1.0, 0.0, 1.5];
        // 1 m east of the vehicle: 0.5 (1 - 1/2) / 1 = 0.25 m/s westward
        let f = range_repulsion(0.5f64, 2.0, [0.0, 0.0], &hits, &hit);
        assert!((f[0] + 0.25).abs() < 1e-15 && f[1] == 0.0, "{f:?}");
        // at 2 m and beyond: nothing; undetected rays are ignored
        hits[0] = [2.0, 0.0, 1.5];
        hits[1] = [0.5, 0.0, 1.5];
        assert_eq!(range_repulsion(0.5f64, 2.0, [0.0, 0.0], &hits, &hit), [0.0, 0.0]);
        // two points mirrored about the vehicle cancel
        hit[1] = true;
        hits[0] = [0.0, 0.8, 1.5];
        hits[1] = [0.0, -0.8, 1.5];
        let f = range_repulsion(0.5f64, 2.0, [0.0, 0.0], &hits, &hit);
        assert!(f[0].abs() < 1e-15 && f[1].abs() < 1e-15, "{f:?}");
    }

    #[test]
    fn the_repulsion_grows_as_the_point_nears() {
        let mut hit = [false; 8];
        hit[3] = true;
        let mut previous = 0.0;
        for k in (1..20).rev() {
            let mut hits = [[0.0; 3]; 8];
            hits[3] = [0.1 * k as f64, 0.0, 0.0];
            let f = range_repulsion(0.5f64, 2.0, [0.0, 0.0], &hits, &hit)[0].abs();
            assert!(f > previous, "{k}: {f} <= {previous}");
            previous = f;
        }
    }
}
