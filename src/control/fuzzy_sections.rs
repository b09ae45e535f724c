//! Seed 004's fuzzy obstacle-avoidance law (section 2.5, eqs. (20)-(22), Fig. 3b), evaluated
//! at the camera's samples on the six image sections of [`crate::sensing::depth_camera`].
//!
//! V occupied starts the avoidance; the other sections, searched in `search` order, pick the
//! manoeuvre: a free IV or VI rolls toward it; else a free I or III climbs and rolls toward it;
//! else a free II climbs; else nothing is free and the vehicle climbs straight up
//! (theta_des + k_theta = 0, eq. 22) until free space appears. Corrections apply as
//! phi_k = phi_des + k_phi, theta_k = theta_des + k_theta, u1_k = u1_des + k_T (eq. 21): the
//! seed's +- is folded into the signs of k_phi and k_theta. k_T = 30 % u1_des (eq. 20).
//!
//! The roll magnitude is a zero-order Sugeno system on (ground speed, coverage of V), the
//! surface of Fig. 3b: product inference, weighted-average defuzzification over the tables
//! [`SPEED_SETS`], [`COVERAGE_SETS`] and [`RULES`]. Each input's sets form a partition of
//! unity, so the surface interpolates the rule table bilinearly: continuous, increasing in
//! both inputs because the table is, and exactly 0 wherever V is free. A sampled law: f64.

use nalgebra::Vector3;

use crate::model::Real;
use crate::sensing::{Section, SectionReading};

/// A section whose occupied fraction is at most this is free [-]. It is also the end of the
/// plateau of the `none` coverage set, so the surface is exactly 0 while V is free and the
/// corrections start continuously from 0 when V becomes occupied.
pub const FREE_COVERAGE: f64 = 0.05;

/// A trapezoidal membership function: 0 below `a`, rising to 1 at `b`, 1 up to `c`, falling
/// to 0 at `d`. Infinite ends make shoulders (1 out to -inf or +inf).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoid {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
}

impl Trapezoid {
    /// The membership of `x`, in [0, 1] (generic, so the surface's derivative is exact
    /// between the corners).
    pub fn membership<T: Real>(&self, x: T) -> T {
        let at = x.re();
        if at < self.a || at > self.d {
            T::zero()
        } else if at < self.b {
            (x - T::from(self.a)) / T::from(self.b - self.a)
        } else if at <= self.c {
            T::one()
        } else {
            (T::from(self.d) - x) / T::from(self.d - self.c)
        }
    }
}

const fn trapezoid(a: f64, b: f64, c: f64, d: f64) -> Trapezoid {
    Trapezoid { a, b, c, d }
}

/// Ground speed [m/s]: slow (1 at 0, gone at 1.5), medium (a triangle 0, 1.5, 3), fast (from
/// 1.5, full at 3 and beyond). The seed gives no numbers; these span the follower's speeds.
pub const SPEED_SETS: [(&str, Trapezoid); 3] = [
    ("slow", trapezoid(f64::NEG_INFINITY, f64::NEG_INFINITY, 0.0, 1.5)),
    ("medium", trapezoid(0.0, 1.5, 1.5, 3.0)),
    ("fast", trapezoid(1.5, 3.0, f64::INFINITY, f64::INFINITY)),
];

/// Coverage of V (its occupied fraction) [-]: none (1 up to [`FREE_COVERAGE`], gone at 0.3),
/// small (a triangle 0.05, 0.3, 0.6), large (from 0.3, full at 0.6 and beyond).
pub const COVERAGE_SETS: [(&str, Trapezoid); 3] = [
    (
        "none",
        trapezoid(f64::NEG_INFINITY, f64::NEG_INFINITY, FREE_COVERAGE, 0.3),
    ),
    ("small", trapezoid(FREE_COVERAGE, 0.3, 0.3, 0.6)),
    ("large", trapezoid(0.3, 0.6, f64::INFINITY, f64::INFINITY)),
];

/// The rule consequents, `RULES[speed][coverage]`: the roll correction as a fraction of
/// `k_phi_max` (IF speed is S AND coverage of V is C THEN k_phi = `RULES[S][C]` k_phi_max).
/// Increasing along both axes; none -> 0 at any speed.
pub const RULES: [[f64; 3]; 3] = [
    // none, small, large
    [0.0, 0.2, 0.4], // slow
    [0.0, 0.4, 0.7], // medium
    [0.0, 0.6, 1.0], // fast
];

/// The surface of Fig. 3b: the Sugeno output for (`ground_speed` [m/s], `coverage_v` [-]),
/// in [0, 1]. A NaN coverage reads as 1 and a NaN speed as fast (the largest correction).
/// Generic over [`Real`] (FollowController differentiates it; the law's samples use f64).
pub fn surface<T: Real>(ground_speed: T, coverage_v: T) -> T {
    let speed = if ground_speed.re().is_nan() {
        T::from(f64::INFINITY)
    } else {
        ground_speed.abs()
    };
    let coverage = if coverage_v.re().is_nan() { T::one() } else { coverage_v };
    let (mut weighted, mut total) = (T::zero(), T::zero());
    for ((_, speed_set), row) in SPEED_SETS.iter().zip(&RULES) {
        let mu_speed = speed_set.membership(speed);
        for ((_, coverage_set), consequent) in COVERAGE_SETS.iter().zip(row) {
            let weight = mu_speed * coverage_set.membership(coverage);
            weighted += weight * T::from(*consequent);
            total += weight;
        }
    }
    if total.re() > 0.0 { weighted / total } else { T::zero() }
}

/// A side of the image, and of the roll.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// The sign of a roll toward this side: positive roll (FLU) lowers the right side and
    /// accelerates the vehicle to the right.
    pub const fn roll_sign(self) -> f64 {
        match self {
            Self::Left => -1.0,
            Self::Right => 1.0,
        }
    }
}

/// One stage of the search for free space once V is occupied (Fig. 7: the order decides the
/// manoeuvre).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchStage {
    /// IV and VI: roll toward the freer.
    Sides,
    /// I and III: climb and roll toward the freer.
    UpperSides,
    /// II: climb only.
    Upper,
}

/// The manoeuvre chosen at a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Manoeuvre {
    /// V is free: no correction.
    Clear,
    /// Roll toward a free IV or VI.
    Roll(Side),
    /// Climb (k_T) and roll toward a free I or III.
    ClimbRoll(Side),
    /// Climb only (II free).
    Climb,
    /// Nothing free: climb straight up, theta_des + k_theta = 0 (eq. 22).
    ClimbOver,
}

/// The law's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FuzzyConfig {
    /// The roll correction at the top of the surface [rad].
    pub k_phi_max: f64,
    /// k_T / u1_des (eq. 20: 30 %).
    pub thrust_fraction: f64,
    /// The side taken when both candidates are equally free (same coverage, same min depth).
    pub tie_side: Side,
    /// The order the sections are searched in once V is occupied.
    pub search: [SearchStage; 3],
}

impl FuzzyConfig {
    /// The seed's law: k_T = 30 % u1_des, the search IV/VI, then I/III, then II (the order of
    /// section 2.5). Chosen where the seed is silent: k_phi_max = 0.3 rad (17 deg, a lateral
    /// 2.9 m/s^2 at the top of the surface) and ties to the right (keep right).
    pub const SEED_004: Self = Self {
        k_phi_max: 0.3,
        thrust_fraction: 0.3,
        tie_side: Side::Right,
        search: [SearchStage::Sides, SearchStage::UpperSides, SearchStage::Upper],
    };
}

impl Default for FuzzyConfig {
    fn default() -> Self {
        Self::SEED_004
    }
}

/// The law's output at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FuzzyCorrection {
    /// Added to phi_des [rad]; positive rolls right.
    pub k_phi: f64,
    /// Added to theta_des [rad]; nonzero only in [`Manoeuvre::ClimbOver`] (-theta_des).
    pub k_theta: f64,
    /// Added to u1_des [N].
    pub k_thrust: f64,
    pub manoeuvre: Manoeuvre,
    /// The surface value at this sample, in [0, 1] (k_phi = +-activation k_phi_max when the
    /// manoeuvre rolls).
    pub activation: f64,
}

impl FuzzyCorrection {
    /// (phi_k, theta_k, u1_k) of eq. (21) and section 2.5.
    pub fn apply(&self, phi_des: f64, theta_des: f64, u1_des: f64) -> (f64, f64, f64) {
        (phi_des + self.k_phi, theta_des + self.k_theta, u1_des + self.k_thrust)
    }
}

/// True when the section's occupied fraction is at most [`FREE_COVERAGE`] (NaN: not free).
pub fn is_free(reading: &SectionReading) -> bool {
    reading.occupied <= FREE_COVERAGE
}

/// The freer of two sections, if either is free: the free one; of two free ones the lower
/// coverage, then the farther min depth, then `tie`.
fn freer(left: &SectionReading, right: &SectionReading, tie: Side) -> Option<Side> {
    match (is_free(left), is_free(right)) {
        (false, false) => None,
        (true, false) => Some(Side::Left),
        (false, true) => Some(Side::Right),
        (true, true) => Some(if left.occupied < right.occupied {
            Side::Left
        } else if right.occupied < left.occupied {
            Side::Right
        } else if left.min_depth > right.min_depth {
            Side::Left
        } else if right.min_depth > left.min_depth {
            Side::Right
        } else {
            tie
        }),
    }
}

/// The manoeuvre for the sections (indexed by [`Section::index`]): the seed's sequence.
pub fn manoeuvre(config: &FuzzyConfig, sections: &[SectionReading; 6]) -> Manoeuvre {
    let at = |s: Section| &sections[s.index()];
    if is_free(at(Section::V)) {
        return Manoeuvre::Clear;
    }
    for stage in config.search {
        let found = match stage {
            SearchStage::Sides => freer(at(Section::IV), at(Section::VI), config.tie_side).map(Manoeuvre::Roll),
            SearchStage::UpperSides => {
                freer(at(Section::I), at(Section::III), config.tie_side).map(Manoeuvre::ClimbRoll)
            }
            SearchStage::Upper => is_free(at(Section::II)).then_some(Manoeuvre::Climb),
        };
        if let Some(found) = found {
            return found;
        }
    }
    Manoeuvre::ClimbOver
}

/// The corrections at one sample, from the sections, the ground (horizontal) speed [m/s] and
/// the position loop's theta_des [rad] and u1_des [N] (a negative u1_des gives k_T = 0).
pub fn fuzzy_avoidance(
    config: &FuzzyConfig,
    sections: &[SectionReading; 6],
    ground_speed: f64,
    theta_des: f64,
    u1_des: f64,
) -> FuzzyCorrection {
    let manoeuvre = manoeuvre(config, sections);
    let activation = surface(ground_speed, sections[Section::V.index()].occupied);
    let roll = |side: Side| side.roll_sign() * activation * config.k_phi_max;
    let climb = config.thrust_fraction * u1_des.max(0.0);
    let (k_phi, k_theta, k_thrust) = match manoeuvre {
        Manoeuvre::Clear => (0.0, 0.0, 0.0),
        Manoeuvre::Roll(side) => (roll(side), 0.0, 0.0),
        Manoeuvre::ClimbRoll(side) => (roll(side), 0.0, climb),
        Manoeuvre::Climb => (0.0, 0.0, climb),
        Manoeuvre::ClimbOver => (0.0, -theta_des, climb),
    };
    FuzzyCorrection {
        k_phi,
        k_theta,
        k_thrust,
        manoeuvre,
        activation,
    }
}

/// The correction as a world-frame acceleration [m/s^2] for controllers that command
/// accelerations: the small-angle eq. (16) about the camera's azimuth psi (the heading axis,
/// [`crate::sensing::DepthSections::azimuth`]): g k_theta forward, g k_phi to the right, k_T / m up.
pub fn correction_acceleration(correction: &FuzzyCorrection, azimuth: f64, mass: f64, g: f64) -> Vector3<f64> {
    about_azimuth(
        g * correction.k_theta,
        g * correction.k_phi,
        correction.k_thrust / mass,
        azimuth,
    )
}

/// The world-frame vector of `forward` along the azimuth psi, `right` to its right and `up`.
pub fn about_azimuth<T: Real>(forward: T, right: T, up: T, azimuth: T) -> Vector3<T> {
    let (sin, cos) = (azimuth.sin(), azimuth.cos());
    Vector3::new(forward * cos + right * sin, forward * sin - right * cos, up)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::math::attitude::quaternion_from_euler;
    use crate::scene::generate::open_field;
    use crate::scene::{Obstacle, World};
    use crate::sensing::{DepthCamera, DepthCameraConfig};

    /// Sections with these coverages (I .. VI) and min depths 8 m.
    fn sections(coverage: [f64; 6]) -> [SectionReading; 6] {
        coverage.map(|occupied| SectionReading {
            min_depth: 8.0,
            occupied,
            rays: 100,
        })
    }

    const SEED: FuzzyConfig = FuzzyConfig::SEED_004;

    #[test]
    fn memberships_are_partitions_of_unity() {
        for k in 0..=500 {
            let x = -1.0 + k as f64 * 0.01;
            for sets in [SPEED_SETS, COVERAGE_SETS] {
                let sum: f64 = sets.iter().map(|(_, set)| set.membership(x)).sum();
                assert!((sum - 1.0).abs() < 1e-12, "{x}: {sum}");
            }
        }
        assert_eq!(surface(0.0, 0.0), 0.0);
        assert_eq!(surface(3.0, 1.0), 1.0);
        assert_eq!(surface(1.5, 0.3), 0.4);
    }

    #[test]
    fn no_obstacle_gives_no_correction() {
        let free = sections([0.0; 6]);
        for speed in [0.0, 1.0, 5.0] {
            let c = fuzzy_avoidance(&SEED, &free, speed, 0.1, 10.0);
            assert_eq!((c.k_phi, c.k_theta, c.k_thrust, c.activation), (0.0, 0.0, 0.0, 0.0));
            assert_eq!(c.manoeuvre, Manoeuvre::Clear);
        }
        // below FREE_COVERAGE, V is still free, the sides' clutter notwithstanding
        let c = fuzzy_avoidance(
            &SEED,
            &sections([1.0, 1.0, 1.0, 1.0, FREE_COVERAGE, 1.0]),
            2.0,
            0.1,
            10.0,
        );
        assert_eq!((c.manoeuvre, c.k_phi, c.k_thrust), (Manoeuvre::Clear, 0.0, 0.0));
    }

    /// V occupied, IV blocked, VI free: a roll to the right, growing with speed and coverage.
    #[test]
    fn frontal_obstacle_rolls_right_increasing_with_speed_and_coverage() {
        let at = |speed: f64, coverage: f64| {
            let c = fuzzy_avoidance(&SEED, &sections([0.0, 0.0, 0.0, 0.5, coverage, 0.0]), speed, 0.0, 10.0);
            assert_eq!(c.manoeuvre, Manoeuvre::Roll(Side::Right));
            assert_eq!((c.k_theta, c.k_thrust), (0.0, 0.0));
            c.k_phi
        };
        let speeds: Vec<f64> = (0..=50).map(|k| k as f64 * 0.1).collect();
        let coverages: Vec<f64> = (6..=100).map(|k| k as f64 * 0.01).collect();
        for (i, &speed) in speeds.iter().enumerate() {
            for (j, &coverage) in coverages.iter().enumerate() {
                let k_phi = at(speed, coverage);
                assert!(k_phi > 0.0 && k_phi <= SEED.k_phi_max, "{speed} {coverage}: {k_phi}");
                if i > 0 {
                    assert!(
                        k_phi >= at(speeds[i - 1], coverage),
                        "speed {speed}, coverage {coverage}"
                    );
                }
                if j > 0 {
                    assert!(
                        k_phi >= at(speed, coverages[j - 1]),
                        "speed {speed}, coverage {coverage}"
                    );
                }
            }
        }
        // strictly increasing across the table's span
        assert!(at(0.0, 0.3) < at(1.5, 0.3) && at(1.5, 0.3) < at(3.0, 0.3));
        assert!(at(1.5, 0.1) < at(1.5, 0.3) && at(1.5, 0.3) < at(1.5, 0.6));
        assert!((at(3.0, 1.0) - SEED.k_phi_max).abs() < 1e-15);
    }

    #[test]
    fn all_blocked_climbs_straight_up() {
        let (theta_des, u1_des) = (0.12, 9.81);
        let c = fuzzy_avoidance(&SEED, &sections([0.4; 6]), 1.0, theta_des, u1_des);
        assert_eq!(c.manoeuvre, Manoeuvre::ClimbOver);
        let (phi_k, theta_k, u1_k) = c.apply(0.05, theta_des, u1_des);
        assert_eq!((phi_k, theta_k), (0.05, 0.0));
        assert_eq!(c.k_thrust, 0.3 * u1_des);
        assert!((u1_k - 1.3 * u1_des).abs() < 1e-12);
        // the acceleration: g k_theta = -g theta_des cancels the forward part of theta_des;
        // 0.3 u1_des / m up
        let a = correction_acceleration(&c, 0.7, 1.0, 9.81);
        assert!((a.norm_squared() - a.z * a.z - (9.81 * theta_des).powi(2)).abs() < 1e-12);
        assert!((a.z - 0.3 * u1_des).abs() < 1e-15);
    }

    /// The search sequence of section 2.5 and how reordering it (Fig. 7) changes the manoeuvre.
    #[test]
    fn the_section_sequence_decides_the_manoeuvre() {
        use Manoeuvre::*;
        use Side::*;
        let (x, o) = (0.5, 0.0); // blocked, free
        let reordered = FuzzyConfig {
            search: [SearchStage::Upper, SearchStage::UpperSides, SearchStage::Sides],
            ..SEED
        };
        // I, II, III, IV, V, VI -> the seed's order, the order II, I/III, IV/VI
        let table = [
            ([o, o, o, o, o, o], Clear, Clear),
            ([x, x, x, x, o, x], Clear, Clear),
            ([o, o, o, o, x, x], Roll(Left), Climb),
            ([o, o, o, x, x, o], Roll(Right), Climb),
            ([o, o, o, 0.02, x, 0.04], Roll(Left), Climb),
            ([o, o, o, 0.03, x, 0.03], Roll(Right), Climb),
            ([o, x, o, x, x, x], ClimbRoll(Right), ClimbRoll(Right)),
            ([o, x, x, x, x, x], ClimbRoll(Left), ClimbRoll(Left)),
            ([x, o, x, x, x, x], Climb, Climb),
            ([x, o, x, o, x, x], Roll(Left), Climb),
            ([x, x, o, o, x, x], Roll(Left), ClimbRoll(Right)),
            ([x, x, x, x, x, x], ClimbOver, ClimbOver),
        ];
        for (coverage, seed, other) in table {
            let readings = sections(coverage);
            assert_eq!(manoeuvre(&SEED, &readings), seed, "{coverage:?}");
            assert_eq!(manoeuvre(&reordered, &readings), other, "{coverage:?}");
        }
        // equal coverage: the farther min depth, then the tie side
        let mut readings = sections([o, o, o, o, x, o]);
        readings[Section::IV.index()].min_depth = 5.0;
        assert_eq!(manoeuvre(&SEED, &readings), Roll(Right));
        readings[Section::VI.index()].min_depth = 4.0;
        assert_eq!(manoeuvre(&SEED, &readings), Roll(Left));
        let left_tie = FuzzyConfig { tie_side: Left, ..SEED };
        assert_eq!(manoeuvre(&left_tie, &sections([o, o, o, o, x, o])), Roll(Left));
        // NaN coverage is not free
        assert_eq!(manoeuvre(&SEED, &sections([x, x, x, f64::NAN, x, x])), ClimbOver);
    }

    #[test]
    fn roll_maps_to_lateral_acceleration_about_the_heading() {
        let c = FuzzyCorrection {
            k_phi: 0.1,
            k_theta: 0.0,
            k_thrust: 2.0,
            manoeuvre: Manoeuvre::Roll(Side::Right),
            activation: 1.0 / 3.0,
        };
        // heading north: right is east
        let a = correction_acceleration(&c, std::f64::consts::FRAC_PI_2, 0.5, 9.81);
        assert!((a - Vector3::new(0.981, 0.0, 4.0)).norm() < 1e-12, "{a}");
        // heading east: right is south (eq. 16 at psi = 0: y'' = -phi g)
        let a = correction_acceleration(&c, 0.0, 0.5, 9.81);
        assert!((a - Vector3::new(0.0, -0.981, 4.0)).norm() < 1e-12, "{a}");
    }

    /// The camera and the law together: a wall ahead reaching out to the left rolls right.
    #[test]
    fn camera_sections_drive_the_law() {
        let mut scene = open_field();
        scene.obstacles = vec![Obstacle::Box {
            center: [2.5, 1.0, 1.5],
            half_extents: [0.2, 1.5, 3.0],
            yaw: 0.0,
        }];
        let camera = DepthCamera::new(DepthCameraConfig::default()).unwrap();
        let (position, velocity) = (Vector3::new(0.0, 0.0, 1.5), Vector3::new(1.2, 0.0, 0.0));
        let sample = camera.sample(
            &World::new(scene),
            &position,
            &quaternion_from_euler(0.0, 0.05, 0.0),
            &velocity,
        );
        let c = fuzzy_avoidance(&SEED, &sample.sections, velocity.xy().norm(), 0.05, 9.81);
        assert_eq!(c.manoeuvre, Manoeuvre::Roll(Side::Right), "{sample:?}");
        assert!(c.k_phi > 0.0 && c.activation > 0.0);
        let a = correction_acceleration(&c, sample.azimuth, 1.0, 9.81);
        assert!(a.y < 0.0 && a.x.abs() < 1e-12, "{a}");
    }
}
