//! A forward-looking depth camera reduced to the six image sections of seed 004 (section 2.5,
//! Fig. 3a): a pinhole grid of rays cast against the scene [`World`], each section reporting
//! its minimum depth and the fraction of its rays that hit an obstacle closer than an occupancy
//! distance. The fuzzy law of [`crate::control::fuzzy_sections`] reads these sections.
//!
//! The layout (Fig. 3a is not in the seed's text, so it is defined here), as the image is seen,
//! column 0 on the left (camera +y), row 0 on top (camera +z):
//!
//! ```text
//!   +------+------+------+   top row: the rows above the horizon band
//!   |  I   |  II  | III  |   (`top_fraction` of the rows)
//!   +------+------+------+
//!   |  IV  |  V   |  VI  |   bottom row: the horizon band with the optical axis,
//!   |      |  +   |      |   down to the bottom edge of the image
//!   +------+------+------+
//!    left   centre  right
//! ```
//!
//! The columns split in thirds with equal left and right widths (`round(columns / 3)` each, the
//! rest in the centre), so a scene symmetric about the optical axis covers IV and VI alike. The
//! top row holds `round(rows * top_fraction)` rows, at most `(rows - 1) / 2`, so the optical axis
//! (the image centre, `+`) always lies in V: the flight direction. The rows below the horizon
//! stay in IV, V, VI: an obstacle low ahead is in the flight path as much as one level with it.
//!
//! Depth is the range along each ray from the camera centre (a range image, not a z-buffer);
//! a ray with no return within `range_max` reports `range_max`. The camera sits at the vehicle
//! centre; rays start at `near_clip` (the body radius: the vehicle never sees itself). The
//! ground plane is not an obstacle: the World holds the scene's obstacles only.
//!
//! Cost: `columns x rows` ray casts per sample (at most [`MAX_COLUMNS`] x [`MAX_ROWS`] = 3072;
//! the default 32 x 24 casts 768), in one walk of the scene's hierarchy per 64 rays. A sample
//! allocates nothing (the directions are computed on the fly, the rays go in fixed chunks on
//! the stack) and is deterministic: same inputs, same bits.

use nalgebra::{Matrix3, Quaternion, Vector3};

use crate::math::attitude::{euler_zyx, rotation_matrix};
use crate::scene::{RayQuery, World};

/// The most columns a camera may have.
pub const MAX_COLUMNS: usize = 64;
/// The most rows a camera may have.
pub const MAX_ROWS: usize = 48;
/// Rays cast per walk of the scene's hierarchy.
const CHUNK: usize = 64;

/// The six image sections of Fig. 3a, in reading order (index 0 .. 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Section {
    /// Top left.
    I,
    /// Top centre: above the flight direction.
    II,
    /// Top right.
    III,
    /// Bottom left: left of the flight direction.
    IV,
    /// Bottom centre: the flight direction (the optical axis).
    V,
    /// Bottom right: right of the flight direction.
    VI,
}

impl Section {
    /// All six, in index order.
    pub const ALL: [Self; 6] = [Self::I, Self::II, Self::III, Self::IV, Self::V, Self::VI];

    /// The index into a section array (I = 0 .. VI = 5).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The Roman numeral.
    pub const fn name(self) -> &'static str {
        match self {
            Self::I => "I",
            Self::II => "II",
            Self::III => "III",
            Self::IV => "IV",
            Self::V => "V",
            Self::VI => "VI",
        }
    }
}

/// Where the camera looks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraPointing {
    /// Fixed to the airframe along body +x: the rays turn with the full attitude.
    Body,
    /// Level (gimballed against roll and pitch), along the body heading (the yaw).
    Heading,
    /// Level, along the flight direction (seed 004: "Camera is oriented always in flight
    /// direction"): the azimuth of the horizontal velocity when its speed exceeds `min_speed`
    /// [m/s], else the body heading (a hovering vehicle has no flight direction). Level,
    /// because the sections are defined against the horizon: a vertical ascent (eq. 22) must
    /// not turn the camera to the sky.
    Course { min_speed: f64 },
}

/// The camera's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthCameraConfig {
    /// Full horizontal field of view [rad], in (0, pi).
    pub horizontal_fov: f64,
    /// Full vertical field of view [rad], in (0, pi).
    pub vertical_fov: f64,
    /// Rays across, 3 ..= [`MAX_COLUMNS`].
    pub columns: usize,
    /// Rays down, 3 ..= [`MAX_ROWS`].
    pub rows: usize,
    /// Longest depth reported [m]: no return reads as this.
    pub range_max: f64,
    /// Rays start this far from the camera centre [m], in [0, range_max).
    pub near_clip: f64,
    /// A ray whose depth is below this is occupied [m], in (0, range_max].
    pub occupancy_distance: f64,
    /// The share of the rows in the top row (I, II, III); `round(rows * top_fraction)` must be
    /// between 1 and `(rows - 1) / 2`.
    pub top_fraction: f64,
    pub pointing: CameraPointing,
}

impl Default for DepthCameraConfig {
    /// 90 x 60 deg, 32 x 24 rays (768 per sample), 8 m range, a 0.3 m near clip (the body
    /// radius), occupied closer than 3 m, the top third of the rows above the horizon band,
    /// looking along the flight direction above 0.3 m/s. The seed gives none of these.
    fn default() -> Self {
        Self {
            horizontal_fov: 90f64.to_radians(),
            vertical_fov: 60f64.to_radians(),
            columns: 32,
            rows: 24,
            range_max: 8.0,
            near_clip: 0.3,
            occupancy_distance: 3.0,
            top_fraction: 1.0 / 3.0,
            pointing: CameraPointing::Course { min_speed: 0.3 },
        }
    }
}

/// A camera setting that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("depth camera: {field} = {value}: {reason}")]
pub struct CameraConfigError {
    pub field: &'static str,
    pub value: String,
    pub reason: String,
}

fn invalid(field: &'static str, value: impl std::fmt::Debug, reason: &str) -> CameraConfigError {
    CameraConfigError {
        field,
        value: format!("{value:?}"),
        reason: reason.to_owned(),
    }
}

/// One section's reduction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionReading {
    /// The least depth of the section's rays [m]; `range_max` when none returns.
    pub min_depth: f64,
    /// The fraction of the section's rays with a depth below the occupancy distance, in [0, 1].
    pub occupied: f64,
    /// How many rays the section has.
    pub rays: usize,
}

/// One sample of the camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthSections {
    /// Indexed by [`Section::index`].
    pub sections: [SectionReading; 6],
    /// The azimuth of the optical axis in the world, counter-clockwise from east [rad]: the
    /// heading axis a roll correction acts about.
    pub azimuth: f64,
    /// Rays cast.
    pub rays: usize,
}

impl DepthSections {
    /// The reading of `section`.
    pub fn get(&self, section: Section) -> SectionReading {
        self.sections[section.index()]
    }

    /// The occupied fraction of each section, by index.
    pub fn coverage(&self) -> [f64; 6] {
        self.sections.map(|s| s.occupied)
    }
}

/// A validated camera: [`DepthCamera::sample`] casts its rays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthCamera {
    config: DepthCameraConfig,
    tan_half_h: f64,
    tan_half_v: f64,
    /// Columns in the left band (and in the right band).
    side_columns: usize,
    /// Rows in the top band.
    top_rows: usize,
}

impl DepthCamera {
    /// Checks the settings and derives the section bands.
    pub fn new(config: DepthCameraConfig) -> Result<Self, CameraConfigError> {
        for (field, value) in [
            ("horizontal_fov", config.horizontal_fov),
            ("vertical_fov", config.vertical_fov),
        ] {
            if !(value > 0.0 && value < std::f64::consts::PI) {
                return Err(invalid(field, value, "a pinhole field of view is in (0, pi) rad"));
            }
        }
        if !(3..=MAX_COLUMNS).contains(&config.columns) {
            return Err(invalid("columns", config.columns, "between 3 and 64 rays across"));
        }
        if !(3..=MAX_ROWS).contains(&config.rows) {
            return Err(invalid("rows", config.rows, "between 3 and 48 rays down"));
        }
        if !(config.range_max.is_finite() && config.range_max > 0.0) {
            return Err(invalid("range_max", config.range_max, "a finite positive range"));
        }
        if !(config.near_clip >= 0.0 && config.near_clip < config.range_max) {
            return Err(invalid("near_clip", config.near_clip, "in [0, range_max)"));
        }
        if !(config.occupancy_distance > 0.0 && config.occupancy_distance <= config.range_max) {
            return Err(invalid(
                "occupancy_distance",
                config.occupancy_distance,
                "in (0, range_max]",
            ));
        }
        let top = config.rows as f64 * config.top_fraction;
        if !(top.is_finite() && top.round() >= 1.0 && top.round() <= ((config.rows - 1) / 2) as f64) {
            return Err(invalid(
                "top_fraction",
                config.top_fraction,
                "round(rows * top_fraction) must be between 1 and (rows - 1) / 2, so that the optical axis lies in V",
            ));
        }
        if let CameraPointing::Course { min_speed } = config.pointing
            && !(min_speed.is_finite() && min_speed >= 0.0)
        {
            return Err(invalid("min_speed", min_speed, "a finite speed, at least 0"));
        }
        Ok(Self {
            config,
            tan_half_h: (config.horizontal_fov / 2.0).tan(),
            tan_half_v: (config.vertical_fov / 2.0).tan(),
            side_columns: (config.columns as f64 / 3.0).round() as usize,
            top_rows: top.round() as usize,
        })
    }

    /// The settings.
    pub fn config(&self) -> &DepthCameraConfig {
        &self.config
    }

    /// Rays cast per sample: columns x rows.
    pub fn rays_per_sample(&self) -> usize {
        self.config.columns * self.config.rows
    }

    /// The section ray (`column`, `row`) belongs to.
    pub fn section_of(&self, column: usize, row: usize) -> Section {
        let band = if column < self.side_columns {
            0
        } else if column < self.config.columns - self.side_columns {
            1
        } else {
            2
        };
        let top = usize::from(row >= self.top_rows);
        Section::ALL[3 * top + band]
    }

    /// The unit direction of ray (`column`, `row`) in the camera frame (x along the optical
    /// axis, y left, z up): through the pixel centre of a pinhole image plane at x = 1 whose
    /// edges are at the half fields of view.
    pub fn ray_direction(&self, column: usize, row: usize) -> Vector3<f64> {
        let u = 2.0 * (column as f64 + 0.5) / self.config.columns as f64 - 1.0;
        let v = 2.0 * (row as f64 + 0.5) / self.config.rows as f64 - 1.0;
        Vector3::new(1.0, -u * self.tan_half_h, -v * self.tan_half_v).normalize()
    }

    /// The rotation camera to world and the azimuth of the optical axis for the attitude `q`
    /// (body to world, normalized here) and the world velocity `velocity`.
    pub fn orientation(&self, q: &Quaternion<f64>, velocity: &Vector3<f64>) -> (Matrix3<f64>, f64) {
        let level = |yaw: f64| {
            let (sin, cos) = yaw.sin_cos();
            (Matrix3::new(cos, -sin, 0.0, sin, cos, 0.0, 0.0, 0.0, 1.0), yaw)
        };
        match self.config.pointing {
            CameraPointing::Body => {
                let rotation = rotation_matrix(q);
                let azimuth = rotation[(1, 0)].atan2(rotation[(0, 0)]);
                (rotation, azimuth)
            }
            CameraPointing::Heading => level(euler_zyx(q).z),
            CameraPointing::Course { min_speed } => {
                if velocity.x.hypot(velocity.y) > min_speed {
                    level(velocity.y.atan2(velocity.x))
                } else {
                    level(euler_zyx(q).z)
                }
            }
        }
    }

    /// One sample at `position` (world) with attitude `q` and velocity `velocity` (world):
    /// every ray cast, reduced to the six sections.
    pub fn sample(
        &self,
        world: &World,
        position: &Vector3<f64>,
        q: &Quaternion<f64>,
        velocity: &Vector3<f64>,
    ) -> DepthSections {
        let config = &self.config;
        let (rotation, azimuth) = self.orientation(q, velocity);
        let reach = config.range_max - config.near_clip;
        let nearby = world.near(position, config.range_max);
        let mut min_depth = [config.range_max; 6];
        let mut occupied = [0_usize; 6];
        let mut rays = [0_usize; 6];
        let total = self.rays_per_sample();
        let idle = RayQuery {
            origin: *position,
            direction: Vector3::x(),
            max_distance: 0.0,
        };
        let mut start = 0;
        while start < total {
            let len = (total - start).min(CHUNK);
            // a short last chunk is padded with rays of zero length, whose answers are dropped
            let mut queries = [idle; CHUNK];
            for (k, query) in queries.iter_mut().take(len).enumerate() {
                let ray = start + k;
                let direction = rotation * self.ray_direction(ray % config.columns, ray / config.columns);
                *query = RayQuery {
                    origin: position + direction * config.near_clip,
                    direction,
                    max_distance: reach,
                };
            }
            let hits = nearby.cast_rays(&queries);
            for (k, hit) in hits.iter().take(len).enumerate() {
                let ray = start + k;
                let s = self.section_of(ray % config.columns, ray / config.columns).index();
                rays[s] += 1;
                if let Some(hit) = hit {
                    let depth = config.near_clip + hit.distance;
                    min_depth[s] = min_depth[s].min(depth);
                    occupied[s] += usize::from(depth < config.occupancy_distance);
                }
            }
            start += len;
        }
        DepthSections {
            sections: std::array::from_fn(|s| SectionReading {
                min_depth: min_depth[s],
                occupied: occupied[s] as f64 / rays[s].max(1) as f64,
                rays: rays[s],
            }),
            azimuth,
            rays: total,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::math::attitude::quaternion_from_euler;
    use crate::scene::Obstacle;
    use crate::scene::generate::open_field;

    fn world(obstacles: Vec<Obstacle>) -> World {
        let mut scene = open_field();
        scene.obstacles = obstacles;
        World::new(scene)
    }

    fn camera(pointing: CameraPointing) -> DepthCamera {
        DepthCamera::new(DepthCameraConfig {
            pointing,
            ..DepthCameraConfig::default()
        })
        .unwrap()
    }

    const AT: Vector3<f64> = Vector3::new(0.0, 0.0, 1.5);

    fn level(yaw: f64) -> Quaternion<f64> {
        quaternion_from_euler(0.0, 0.0, yaw)
    }

    #[test]
    fn layout_is_symmetric_and_puts_the_axis_in_v() {
        let camera = camera(CameraPointing::Body);
        let mut count = [0; 6];
        for row in 0..24 {
            for column in 0..32 {
                count[camera.section_of(column, row).index()] += 1;
            }
        }
        // 11 + 10 + 11 columns, 8 + 16 rows
        assert_eq!(count, [88, 80, 88, 176, 160, 176]);
        assert_eq!(camera.section_of(15, 12), Section::V);
        assert_eq!(camera.section_of(16, 11), Section::V);
        assert_eq!(camera.section_of(0, 0), Section::I);
        assert_eq!(camera.section_of(31, 23), Section::VI);
        // column 0 looks left (+y), row 0 up (+z)
        let corner = camera.ray_direction(0, 0);
        assert!(corner.y > 0.0 && corner.z > 0.0 && (corner.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn no_obstacle_is_all_free_at_range_max() {
        let camera = camera(CameraPointing::Body);
        let sample = camera.sample(&world(Vec::new()), &AT, &level(0.3), &Vector3::zeros());
        assert_eq!(sample.rays, 768);
        for s in sample.sections {
            assert_eq!((s.occupied, s.min_depth), (0.0, 8.0));
        }
        assert_eq!(sample.sections.iter().map(|s| s.rays).sum::<usize>(), 768);
    }

    #[test]
    fn a_frontal_box_occupies_v_only_among_the_bottom_row() {
        let camera = camera(CameraPointing::Body);
        let scene = world(vec![Obstacle::Box {
            center: [2.3, 0.0, 1.5],
            half_extents: [0.3, 0.5, 0.5],
            yaw: 0.0,
        }]);
        let sample = camera.sample(&scene, &AT, &level(0.0), &Vector3::zeros());
        let v = sample.get(Section::V);
        assert!(v.occupied > 0.3, "{v:?}");
        // the face at x = 2: the rays nearest the axis are 2 m over cos(small angles)
        assert!(v.min_depth >= 2.0 && v.min_depth < 2.02, "{v:?}");
        for side in [Section::IV, Section::VI, Section::I, Section::III] {
            assert_eq!(sample.get(side).occupied, 0.0, "{side:?}");
        }
        // same inputs, same bits
        assert_eq!(camera.sample(&scene, &AT, &level(0.0), &Vector3::zeros()), sample);
    }

    #[test]
    fn an_obstacle_on_the_left_occupies_iv_not_vi() {
        let camera = camera(CameraPointing::Body);
        let scene = world(vec![Obstacle::Cylinder {
            center: [2.5, 1.6],
            radius: 0.4,
            height: 4.0,
        }]);
        let sample = camera.sample(&scene, &AT, &level(0.0), &Vector3::zeros());
        assert!(sample.get(Section::IV).occupied > 0.0, "{sample:?}");
        assert!(sample.get(Section::IV).min_depth < 3.0);
        for other in [Section::V, Section::VI, Section::III] {
            assert_eq!(sample.get(other).occupied, 0.0, "{other:?}");
            assert_eq!(sample.get(other).min_depth, 8.0, "{other:?}");
        }
    }

    #[test]
    fn yaw_attitude_and_course_turn_the_camera() {
        // a pillar due north
        let north = world(vec![Obstacle::Cylinder {
            center: [0.0, 2.5],
            radius: 0.5,
            height: 4.0,
        }]);
        let body = camera(CameraPointing::Body);
        let v = |camera: &DepthCamera, scene: &World, q: &Quaternion<f64>, velocity: Vector3<f64>| {
            camera.sample(scene, &AT, q, &velocity).get(Section::V).occupied
        };
        let still = Vector3::zeros();
        assert_eq!(v(&body, &north, &level(0.0), still), 0.0);
        assert!(v(&body, &north, &level(std::f64::consts::FRAC_PI_2), still) > 0.3);
        let sample = body.sample(&north, &AT, &level(std::f64::consts::FRAC_PI_2), &still);
        assert!((sample.azimuth - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // the course: flying north with the nose east looks north; below min_speed, east
        let course = camera(CameraPointing::Course { min_speed: 0.3 });
        assert!(v(&course, &north, &level(0.0), Vector3::new(0.0, 1.0, 0.0)) > 0.3);
        assert_eq!(v(&course, &north, &level(0.0), Vector3::new(0.0, 0.2, 0.0)), 0.0);
        // a ball 35 deg above the axis: not in V level, in V with the nose 0.5 rad up (a body
        // camera), still not in V for a level (gimballed) camera
        let above = world(vec![Obstacle::Sphere {
            center: [2.0, 0.0, 2.9],
            radius: 0.4,
        }]);
        let nose_up = quaternion_from_euler(0.0, -0.5, 0.0);
        assert_eq!(v(&body, &above, &level(0.0), still), 0.0);
        assert!(v(&body, &above, &nose_up, still) > 0.0);
        assert_eq!(v(&camera(CameraPointing::Heading), &above, &nose_up, still), 0.0);
    }

    #[test]
    fn settings_out_of_range_are_rejected() {
        let base = DepthCameraConfig::default();
        let cases = [
            ("columns", DepthCameraConfig { columns: 65, ..base }),
            ("rows", DepthCameraConfig { rows: 49, ..base }),
            ("rows", DepthCameraConfig { rows: 2, ..base }),
            (
                "horizontal_fov",
                DepthCameraConfig {
                    horizontal_fov: std::f64::consts::PI,
                    ..base
                },
            ),
            (
                "vertical_fov",
                DepthCameraConfig {
                    vertical_fov: f64::NAN,
                    ..base
                },
            ),
            ("near_clip", DepthCameraConfig { near_clip: 8.0, ..base }),
            (
                "occupancy_distance",
                DepthCameraConfig {
                    occupancy_distance: 9.0,
                    ..base
                },
            ),
            (
                "top_fraction",
                DepthCameraConfig {
                    top_fraction: 0.5,
                    ..base
                },
            ),
            (
                "top_fraction",
                DepthCameraConfig {
                    top_fraction: 0.0,
                    ..base
                },
            ),
            (
                "min_speed",
                DepthCameraConfig {
                    pointing: CameraPointing::Course { min_speed: -1.0 },
                    ..base
                },
            ),
        ];
        for (field, config) in cases {
            assert_eq!(DepthCamera::new(config).map_err(|e| e.field), Err(field));
        }
        let largest = DepthCameraConfig {
            columns: 64,
            rows: 48,
            ..base
        };
        assert_eq!(DepthCamera::new(largest).map(|c| c.rays_per_sample()), Ok(3072));
    }
}
