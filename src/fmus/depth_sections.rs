//! The `DepthSections` FMU: seed 004's forward-looking camera (section 2.5, Fig. 3a) as a
//! depth camera: a grid of rays cast against the scene, reduced to the seed's six image
//! sections, each with its minimum depth and occupied fraction. Camera and layout:
//! [`crate::sensing::depth_camera`].
//!
//! Time: with `update_period` 0 the sections are those of the current inputs at every
//! evaluation; with `update_period` > 0 (Co-Simulation only; the seed's simulation runs the
//! camera at 10 fps, 0.1 s) the inputs are sampled at the multiples of the period and every
//! output holds the last sample's reading until the next.

use std::sync::Arc;

use super::ports::{self, Role, VehicleSlots};
use crate::math::attitude::{attitude_input, zero_attitude_warning};
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::scene::{Obstacle, World, generate};
use crate::sensing::depth_camera::{CameraPointing, DepthCamera, DepthCameraConfig, MAX_COLUMNS, MAX_ROWS, Section};
use crate::variable_table;

/// The rows of one reading per section: the minimum depth, then the occupied fraction.
fn section_rows() -> [Variable; 12] {
    std::array::from_fn(|k| {
        let section = Section::ALL[k % 6];
        let (name, place) = (section.name(), place(section));
        if k < 6 {
            Variable::output(
                format!("min_depth_{name}"),
                "m",
                format!(
                    "Section {name} ({place}): the smallest depth along its rays; no return anywhere in the section reads range_max"
                ),
            )
        } else {
            Variable::output(
                format!("occupied_{name}"),
                "1",
                format!(
                    "Section {name} ({place}): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)"
                ),
            )
        }
    })
}

/// Where a section lies in the image (Fig. 3a as defined in [`crate::sensing::depth_camera`]).
fn place(section: Section) -> &'static str {
    match section {
        Section::I => "top left",
        Section::II => "top centre, above the flight direction",
        Section::III => "top right",
        Section::IV => "bottom left, left of the flight direction",
        Section::V => "bottom centre, the flight direction",
        Section::VI => "bottom right, right of the flight direction",
    }
}

variable_table! {
    pub enum V {
        scene = ports::scene_parameter("forest-sparse", " (the rays are cast against it)"),
        horizontal_fov = Variable::parameter("horizontal_fov", 90f64.to_radians(), "rad", "Full horizontal field of view (the seed gives none: 90 deg)").display("deg").min(1e-3).max(3.1),
        vertical_fov = Variable::parameter("vertical_fov", 60f64.to_radians(), "rad", "Full vertical field of view (60 deg)").display("deg").min(1e-3).max(3.1),
        columns = Variable::integer("columns", 32, "Rays across the image (3 .. 64); columns x rows rays are cast per sample").min(3.0).max(MAX_COLUMNS as f64),
        rows = Variable::integer("rows", 24, "Rays down the image (3 .. 48)").min(3.0).max(MAX_ROWS as f64),
        range_max = Variable::parameter("range_max", 8.0, "m", "Longest depth reported: a ray with no return reads range_max").min(1e-3).max(1e4),
        near_clip = Variable::parameter("near_clip", 0.3, "m", "Rays start this far from the vehicle centre (the body radius: the vehicle never sees itself); below range_max").min(0.0).max(1e4),
        occupancy_distance = Variable::parameter("occupancy_distance", 3.0, "m", "A ray returning closer than this is occupied; at most range_max").min(1e-6).max(1e4),
        top_fraction = Variable::parameter("top_fraction", 1.0 / 3.0, "1", "Share of the rows in the top sections (I, II, III); round(rows x top_fraction) must lie in 1 .. (rows - 1) / 2, so the optical axis stays in section V").min(0.0).max(0.5),
        pointing = Variable::text("pointing", "course", "Where the camera looks: course (level, along the horizontal velocity above course_min_speed, else the heading: the seed's 'oriented always in flight direction'), heading (level, along the body yaw) or body (fixed along body +x, turning with the full attitude)"),
        course_min_speed = Variable::parameter("course_min_speed", 0.3, "m/s", "pointing = course: below this horizontal speed the camera looks along the heading").min(0.0).max(1e3),
        update_period = Variable::parameter("update_period", 0.0, "s", "Co-Simulation: sample-and-hold period of the reading (0 = every evaluation; the seed's 10 fps is 0.1); must be 0 in Model Exchange").min(0.0).max(1e3),
        vehicle[ports::POSE_VELOCITY] = ports::pose_and_velocity(Role::From("Quadrotor")),
        sections[12] = section_rows(),
        nearest_depth = Variable::output("nearest_depth", "m", "The smallest depth over the whole image (range_max when nothing returns)"),
        camera_azimuth = Variable::output("camera_azimuth", "rad", "Azimuth of the optical axis, counter-clockwise from east (world ENU); with pointing = body, the azimuth of body +x").display("deg"),
        held[ports::POSE_VELOCITY] = held_rows(),
        held_sample = Variable::discrete_local("held_sample", "1", "Sample-and-hold: 1 + the index of the last sample (0 before the first)"),
    }
}

/// The held inputs of the last sample.
fn held_rows() -> [Variable; ports::POSE_VELOCITY] {
    ports::pose_and_velocity(Role::From("Quadrotor")).map(|row| {
        let name = row.name.clone();
        Variable::discrete_local(
            format!("held_{name}"),
            row.unit(),
            format!("Sample-and-hold: the input {name} of the last sample"),
        )
    })
}

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());

/// The camera model: the loaded scene (shared between snapshots; it never changes).
#[derive(Clone, Debug, Default)]
pub struct DepthSections {
    world: Option<Arc<World>>,
}

/// The camera the parameters describe.
fn camera(store: &Store) -> Result<DepthCamera, ModelError> {
    let r = &store.reals;
    let pointing = match store.strings[V::pointing.i()].as_str() {
        "course" => CameraPointing::Course {
            min_speed: r[V::course_min_speed.i()],
        },
        "heading" => CameraPointing::Heading,
        "body" => CameraPointing::Body,
        other => {
            return Err(ModelError::Failed(format!(
                "pointing = \"{other}\": must be course, heading or body"
            )));
        }
    };
    let count = |v: V| store.integers[v.i()].max(0) as usize;
    DepthCamera::new(DepthCameraConfig {
        horizontal_fov: r[V::horizontal_fov.i()],
        vertical_fov: r[V::vertical_fov.i()],
        columns: count(V::columns),
        rows: count(V::rows),
        range_max: r[V::range_max.i()],
        near_clip: r[V::near_clip.i()],
        occupancy_distance: r[V::occupancy_distance.i()],
        top_fraction: r[V::top_fraction.i()],
        pointing,
    })
    .map_err(|e| ModelError::Failed(e.to_string()))
}

impl Model for DepthSections {
    const IDENTIFIER: &'static str = "DepthSections";
    const DESCRIPTION: &'static str = "Seed 004's forward camera as a depth camera: a grid of rays cast against a scene, reduced to the seed's six image sections (minimum depth and occupied fraction of each)";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        camera(store).map(|_| ())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        super::check_hold_interface(store.reals[V::update_period.i()], context, "update_period")?;
        self.reload(store, context)
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        super::check_held_sample(store, store.reals[V::update_period.i()], V::held_sample.i())
    }

    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        self.world = Some(Arc::new(crate::fmus::load_scene(
            &store.strings[V::scene.i()],
            context,
        )?));
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        zero_attitude_warning(w, x, y, z)
    }

    fn discrete_outputs(&self, store: &mut Store) {
        let (Some(world), Ok(camera)) = (self.world.as_ref(), camera(store)) else {
            return;
        };
        let current: [f64; ports::POSE_VELOCITY] = std::array::from_fn(|k| store.reals[V::vehicle.i() + k]);
        let held: [usize; ports::POSE_VELOCITY] = std::array::from_fn(|k| V::held.i() + k);
        let period = store.reals[V::update_period.i()];
        let (inputs, _) = super::sample_and_hold(store, period, held, V::held_sample.i(), current);
        let slots = VehicleSlots(0);
        let [w, x, y, z] = slots.quaternion(&inputs);
        let reading = camera.sample(
            world,
            &slots.position(&inputs),
            &attitude_input(w, x, y, z),
            &slots.velocity(&inputs),
        );
        let r = &mut store.reals;
        let mut nearest = camera.config().range_max;
        for section in Section::ALL {
            let s = reading.get(section);
            r[V::sections.i() + section.index()] = s.min_depth;
            r[V::sections.i() + 6 + section.index()] = s.occupied;
            nearest = nearest.min(s.min_depth);
        }
        r[V::nearest_depth.i()] = nearest;
        r[V::camera_azimuth.i()] = reading.azimuth;
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the nearest depth is the smallest of the sections' minimum depths
        (0..6).map(|k| (V::nearest_depth.i(), V::sections.i() + k)).collect()
    }

    /// A ring of spheres around the origin at camera height: every section sees one, in every
    /// pointing, so each reading depends on the pose (and, pointing along the course, on the
    /// velocity).
    fn probe_model() -> Self {
        let mut scene = generate::open_field();
        scene.obstacles = (0..16)
            .map(|k| {
                let angle = k as f64 * std::f64::consts::PI / 8.0;
                Obstacle::Sphere {
                    center: [3.0 * angle.cos(), 3.0 * angle.sin(), 1.5],
                    radius: 1.2,
                }
            })
            .collect();
        Self {
            world: Some(Arc::new(World::new(scene))),
        }
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0004);
        (0..6)
            .map(|k| {
                let mut s = defaults.clone();
                s.set_string(V::pointing.i(), ["course", "heading", "body"][k % 3].to_owned());
                let v = VEHICLE.0;
                for i in [0, 1] {
                    s.reals[v + i] = rng.uniform(-0.3, 0.3);
                }
                s.reals[v + 2] = rng.uniform(1.2, 1.8);
                // moving: the course is the velocity's azimuth
                for i in [3, 4, 5] {
                    s.reals[v + i] = rng.uniform(-2.0, 2.0);
                }
                let q = crate::math::attitude::quaternion_from_euler(
                    rng.uniform(-0.3, 0.3),
                    rng.uniform(-0.3, 0.3),
                    rng.uniform(-3.0, 3.0),
                );
                for (i, value) in VEHICLE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[i] = value;
                }
                s
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_table_names_every_section_once() {
        let names: Vec<String> = variable_table().iter().map(|v| v.name.to_string()).collect();
        for section in Section::ALL {
            for prefix in ["min_depth_", "occupied_"] {
                let name = format!("{prefix}{}", section.name());
                assert_eq!(names.iter().filter(|n| **n == name).count(), 1, "{name}");
            }
        }
    }
}
