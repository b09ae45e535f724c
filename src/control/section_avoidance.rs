//! Seed 004's fuzzy avoidance (section 2.5, eqs. (16), (20)-(22); the law is
//! [`super::fuzzy_sections`]) as FollowController's acceleration correction, from the
//! DepthSections readings it takes as inputs.
//!
//! The manoeuvre is the seed's section sequence on the readings ([`manoeuvre`]); its
//! corrections become accelerations by the small-angle eq. (16) about the camera's azimuth
//! (g k_phi to the right, g k_theta forward, k_T / m up). Where FollowController leaves the seed
//! a value open, we chose:
//! - u1_des of eq. (20) is the hover thrust m g, so the climb is `thrust_fraction` g: the
//!   altitude loop's own thrust is computed after the avoidance and would make the correction
//!   depend on itself;
//! - theta_des of eq. (22) is the commanded forward acceleration over g (the cascade's small
//!   angle), so theta_des + k_theta = 0 cancels the commanded acceleration along the azimuth.
//!
//! Generic over [`Real`]: the manoeuvre is a discrete choice made on the readings' values, and
//! the roll's size is the surface of Fig. 3b, differentiable between its corners.

use nalgebra::Vector3;

use super::fuzzy_sections::{FuzzyConfig, Manoeuvre, about_azimuth, manoeuvre, surface};
use crate::model::Real;
use crate::sensing::{Section, SectionReading};

/// What FollowController reads of DepthSections: per section (I .. VI, [`Section::index`])
/// the minimum depth [m] and the occupied fraction [-], and the camera's azimuth [rad].
#[derive(Clone, Copy, Debug)]
pub struct SectionInputs<T> {
    pub min_depth: [T; 6],
    pub occupied: [T; 6],
    pub azimuth: T,
}

impl SectionInputs<f64> {
    /// Nothing seen: every section free at DepthSections' default range_max (8 m), the camera
    /// looking east; FollowController's input defaults.
    pub const FREE: Self = Self {
        min_depth: [8.0; 6],
        occupied: [0.0; 6],
        azimuth: 0.0,
    };
}

/// The correction at one instant.
#[derive(Clone, Copy, Debug)]
pub struct SectionCorrection<T> {
    pub manoeuvre: Manoeuvre,
    /// World frame [m/s^2]: the horizontal part adds to the commanded acceleration, the
    /// vertical part is the climb.
    pub acceleration: Vector3<T>,
}

/// A code for the manoeuvre, for an output: 0 clear, 1 roll, 2 climb and roll, 3 climb, 4 climb
/// straight up (nothing free); negative when it rolls left.
pub fn manoeuvre_code(m: Manoeuvre) -> f64 {
    let side = |s: super::fuzzy_sections::Side| s.roll_sign();
    match m {
        Manoeuvre::Clear => 0.0,
        Manoeuvre::Roll(s) => side(s),
        Manoeuvre::ClimbRoll(s) => 2.0 * side(s),
        Manoeuvre::Climb => 3.0,
        Manoeuvre::ClimbOver => 4.0,
    }
}

/// The correction for the readings `s`, the horizontal `velocity` and the commanded
/// horizontal acceleration `nominal`, under gravity `g`.
pub fn section_correction<T: Real>(
    config: &FuzzyConfig,
    s: &SectionInputs<T>,
    velocity: [T; 2],
    nominal: [T; 2],
    g: T,
) -> SectionCorrection<T> {
    let readings: [SectionReading; 6] = std::array::from_fn(|k| SectionReading {
        min_depth: s.min_depth[k].re(),
        occupied: s.occupied[k].re(),
        rays: 0,
    });
    let manoeuvre = manoeuvre(config, &readings);
    let roll = |side: super::fuzzy_sections::Side| {
        let squared = velocity[0] * velocity[0] + velocity[1] * velocity[1];
        // the speed's derivative is undefined at rest; the surface is flat in speed there
        let speed = if squared.re() > 0.0 { squared.sqrt() } else { T::zero() };
        let activation = surface(speed, s.occupied[Section::V.index()]);
        T::from(side.roll_sign()) * activation * T::from(config.k_phi_max)
    };
    let climb = T::from(config.thrust_fraction) * g;
    let forward = nominal[0] * s.azimuth.cos() + nominal[1] * s.azimuth.sin();
    let zero = T::zero();
    // (k_phi, g k_theta, k_T / m): eq. (21)'s corrections, eq. (16)'s accelerations
    let (k_phi, forward_correction, up) = match manoeuvre {
        Manoeuvre::Clear => (zero, zero, zero),
        Manoeuvre::Roll(side) => (roll(side), zero, zero),
        Manoeuvre::ClimbRoll(side) => (roll(side), zero, climb),
        Manoeuvre::Climb => (zero, zero, climb),
        Manoeuvre::ClimbOver => (zero, -forward, climb),
    };
    SectionCorrection {
        manoeuvre,
        acceleration: about_azimuth(forward_correction, g * k_phi, up, s.azimuth),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::fuzzy_sections::{Side, correction_acceleration, fuzzy_avoidance};

    fn inputs(occupied: [f64; 6], azimuth: f64) -> SectionInputs<f64> {
        SectionInputs {
            min_depth: [8.0; 6],
            occupied,
            azimuth,
        }
    }

    /// The correction is the law's own (fuzzy_avoidance, correction_acceleration) with
    /// u1_des = m g and theta_des = the commanded forward acceleration / g, for every manoeuvre.
    #[test]
    fn the_correction_is_seed_004s_law_at_hover_thrust() {
        let (x, o) = (0.5, 0.0);
        let config = FuzzyConfig::SEED_004;
        let (g, mass) = (9.81, 1.5);
        let cases = [
            ([o, o, o, o, o, o], Manoeuvre::Clear),
            ([o, o, o, x, 0.4, o], Manoeuvre::Roll(Side::Right)),
            ([o, o, o, o, 0.7, x], Manoeuvre::Roll(Side::Left)),
            ([o, x, x, x, x, x], Manoeuvre::ClimbRoll(Side::Left)),
            ([x, o, x, x, x, x], Manoeuvre::Climb),
            ([x, x, x, x, x, x], Manoeuvre::ClimbOver),
        ];
        let (velocity, nominal, azimuth) = ([1.1, 0.4], [1.5, -0.3], 0.35);
        for (occupied, expected) in cases {
            let s = inputs(occupied, azimuth);
            let ours = section_correction(&config, &s, velocity, nominal, g);
            assert_eq!(ours.manoeuvre, expected, "{occupied:?}");
            let theta_des = (nominal[0] * azimuth.cos() + nominal[1] * azimuth.sin()) / g;
            let readings = s.occupied.map(|occupied| SectionReading {
                min_depth: 8.0,
                occupied,
                rays: 0,
            });
            let law = fuzzy_avoidance(&config, &readings, 1.1f64.hypot(0.4), theta_des, mass * g);
            let theirs = correction_acceleration(&law, azimuth, mass, g);
            // the same arithmetic up to rounding: a few ulps of 10 m/s^2
            assert!(
                (ours.acceleration - theirs).norm() < 1e-12,
                "{occupied:?}: {ours:?} {theirs}"
            );
        }
    }

    /// A frontal obstacle with the right side free, heading north: the correction points east
    /// (the vehicle's right) and does not climb; nothing free: no forward acceleration is left
    /// and the vehicle climbs at 30 % of g.
    #[test]
    fn frontal_obstacle_rolls_right_and_a_closed_image_climbs() {
        let config = FuzzyConfig::SEED_004;
        let north = std::f64::consts::FRAC_PI_2;
        let rolled = section_correction(
            &config,
            &inputs([0.0, 0.0, 0.0, 0.5, 0.6, 0.0], north),
            [0.0, 1.5],
            [0.0, 1.0],
            9.81,
        );
        let a = rolled.acceleration;
        assert!(a.x > 0.0 && a.y.abs() < 1e-12 && a.z == 0.0, "{a}");
        let closed = section_correction(&config, &inputs([0.5; 6], north), [0.0, 1.5], [0.3, 1.0], 9.81);
        let a = closed.acceleration;
        assert!((a.y + 1.0).abs() < 1e-12 && a.x.abs() < 1e-12, "{a}");
        assert!((a.z - 0.3 * 9.81).abs() < 1e-12, "{a}");
    }

    #[test]
    fn the_codes_tell_the_manoeuvres_and_sides_apart() {
        let codes = [
            Manoeuvre::Clear,
            Manoeuvre::Roll(Side::Left),
            Manoeuvre::Roll(Side::Right),
            Manoeuvre::ClimbRoll(Side::Left),
            Manoeuvre::ClimbRoll(Side::Right),
            Manoeuvre::Climb,
            Manoeuvre::ClimbOver,
        ]
        .map(manoeuvre_code);
        assert_eq!(codes, [0.0, -1.0, 1.0, -2.0, 2.0, 3.0, 4.0]);
    }
}
