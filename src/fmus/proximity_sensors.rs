//! The `ProximitySensors` FMU: seed 000's eight proximity sensors (N, NE, E, SE, S, SW, W,
//! NW) cast against a scene, each reporting the closest obstacle point along its ray in world
//! coordinates, self-filtered within the body radius, plus d_min and the exact clearance.
//! Rays and noise: [`crate::sensing`]; scenes: [`crate::scene`].

use std::sync::Arc;

use nalgebra::Vector3;

use super::ports::{self, PoseSlots, RangeSlots, RaySlots, Role};
use crate::math::attitude::{attitude_input, zero_attitude_warning};
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::scene::{Obstacle, World, generate};
use crate::sensing::{Reading, SensorConfig, SensorFrame, read_sensors};
use crate::variable_table;

variable_table! {
    pub enum V {
        scene = ports::scene_parameter("forest-sparse", " (the rays are cast against it)"),
        max_range = Variable::parameter("max_range", 5.0, "m", "Longest range a ray reports; no return is range = max_range with hit = false").min(1e-3).max(1e4),
        frame = Variable::text("frame", "body", "Ray frame: body (rays turn with the full attitude, as in the seed), level (yaw only), world (fixed compass)"),
        body_radius = Variable::parameter("body_radius", 0.35, "m", "Self-filter: surfaces closer than this to the vehicle center are ignored").min(0.0).max(1e3),
        range_noise_std = Variable::parameter("range_noise_std", 0.0, "m", "Standard deviation of the Gaussian noise added to every detected range").min(0.0).max(1e3),
        dropout_probability = Variable::parameter("dropout_probability", 0.0, "1", "Probability that a ray reports no return").min(0.0).max(1.0),
        noise_seed = Variable::integer("noise_seed", 0, "Seed of the counter-based noise and dropout (a hash of seed, ray and sample index)"),
        update_period = Variable::parameter("update_period", 0.0, "s", "Co-Simulation: sample-and-hold period of the readings (0 = every evaluation); must be 0 in Model Exchange").min(0.0).max(1e3),
        pose[ports::POSE] = ports::pose(Role::From("Quadrotor")),
        ranges[ports::RAY_RANGES] = ports::ray_ranges(),
        returns[ports::RAY_RETURNS] = ports::ray_returns(Role::Source),
        d_min = Variable::output("d_min", "m", "Smallest range over the eight rays (seed 000's d_min); max_range when no ray detects anything"),
        nearest_x = Variable::output("nearest_x", "m", "The detected point nearest to the vehicle, world x (the vehicle position when nothing is detected)"),
        nearest_y = Variable::output("nearest_y", "m", "The detected point nearest to the vehicle, world y"),
        nearest_z = Variable::output("nearest_z", "m", "The detected point nearest to the vehicle, world z"),
        clearance = Variable::output("clearance", "m", "Ground truth, not a sensor: exact distance from the vehicle center to the nearest obstacle surface, negative inside; the scene's bounds diagonal when it has no obstacles"),
        held_x = Variable::discrete_local("held_x", "m", "Sample-and-hold: the position x of the last sample"),
        held_y = Variable::discrete_local("held_y", "m", "Sample-and-hold: the position y of the last sample"),
        held_z = Variable::discrete_local("held_z", "m", "Sample-and-hold: the position z of the last sample"),
        held_qw = Variable::discrete_local("held_qw", "1", "Sample-and-hold: the attitude qw of the last sample"),
        held_qx = Variable::discrete_local("held_qx", "1", "Sample-and-hold: the attitude qx of the last sample"),
        held_qy = Variable::discrete_local("held_qy", "1", "Sample-and-hold: the attitude qy of the last sample"),
        held_qz = Variable::discrete_local("held_qz", "1", "Sample-and-hold: the attitude qz of the last sample"),
        held_sample = Variable::discrete_local("held_sample", "1", "Sample-and-hold: 1 + the index of the last sample (0 before the first)"),
    }
}

const RANGES: RangeSlots = RangeSlots(V::ranges.i());
const RETURNS: RaySlots = RaySlots(V::returns.i());
const POSE: PoseSlots = PoseSlots(V::pose.i());
const HELD: [V; 7] = [
    V::held_x,
    V::held_y,
    V::held_z,
    V::held_qw,
    V::held_qx,
    V::held_qy,
    V::held_qz,
];

/// The sensor model: the loaded scene (shared between snapshots; it never changes).
#[derive(Clone, Debug, Default)]
pub struct ProximitySensors {
    world: Option<Arc<World>>,
}

fn config(store: &Store) -> Option<SensorConfig> {
    let r = &store.reals;
    Some(SensorConfig {
        max_range: r[V::max_range.i()],
        body_radius: r[V::body_radius.i()],
        frame: SensorFrame::parse(&store.strings[V::frame.i()])?,
        noise_std: r[V::range_noise_std.i()],
        dropout: r[V::dropout_probability.i()],
        seed: u64::from(store.integers[V::noise_seed.i()] as u32),
    })
}

impl ProximitySensors {
    /// The pose the readings use and the noise sample index: the current inputs (index from
    /// the time's bits) or, with an update period, the pose held since the last sample instant.
    fn sample(store: &mut Store) -> ([f64; 7], u64) {
        let (period, current) = (store.reals[V::update_period.i()], POSE.values(&store.reals));
        super::sample_and_hold(store, period, HELD.map(|v| v.i()), V::held_sample.i(), current)
    }

    fn write(store: &mut Store, readings: &[Reading; 8], position: &Vector3<f64>, clearance: f64, max_range: f64) {
        let mut nearest = (max_range, *position);
        for (k, reading) in readings.iter().enumerate() {
            store.reals[RANGES.range(k)] = reading.range;
            store.booleans[RETURNS.flag(k)] = reading.hit;
            for (slot, value) in RETURNS.point(k).iter().zip(reading.point.iter()) {
                store.reals[*slot] = *value;
            }
            if reading.hit && reading.range < nearest.0 {
                nearest = (reading.range, reading.point);
            }
        }
        store.reals[V::d_min.i()] = nearest.0;
        for (slot, value) in [V::nearest_x, V::nearest_y, V::nearest_z].iter().zip(nearest.1.iter()) {
            store.reals[slot.i()] = *value;
        }
        store.reals[V::clearance.i()] = clearance;
    }
}

impl Model for ProximitySensors {
    const IDENTIFIER: &'static str = "ProximitySensors";
    const DESCRIPTION: &'static str = "Eight proximity rays (N, NE, E, SE, S, SW, W, NW) cast against a scene, with self-filter, noise and dropout, plus d_min and the exact clearance";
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
        let frame = &store.strings[V::frame.i()];
        if SensorFrame::parse(frame).is_none() {
            return Err(ModelError::Failed(format!(
                "frame = \"{frame}\": must be body, level or world"
            )));
        }
        let (max_range, body_radius) = (store.reals[V::max_range.i()], store.reals[V::body_radius.i()]);
        if body_radius >= max_range {
            return Err(ModelError::invalid(
                "body_radius",
                body_radius,
                format!("must be below max_range = {max_range:?}"),
            ));
        }
        Ok(())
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
        let q = POSE.quaternion_slots().map(|i| store.reals[i]);
        zero_attitude_warning(q[0], q[1], q[2], q[3])
    }

    fn discrete_outputs(&self, store: &mut Store) {
        let (Some(world), Some(config)) = (self.world.as_ref(), config(store)) else {
            return;
        };
        let (pose, sample) = Self::sample(store);
        let position = Vector3::new(pose[0], pose[1], pose[2]);
        let attitude = attitude_input(pose[3], pose[4], pose[5], pose[6]);
        let readings = read_sensors(world, &position, &attitude, &config, sample);
        let b = &world.scene.bounds;
        let diagonal = (0..3).map(|a| (b.max[a] - b.min[a]).powi(2)).sum::<f64>().sqrt();
        let clearance = world.clearance(&position).min(diagonal);
        Self::write(store, &readings, &position, clearance, config.max_range);
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // a hit flag is a function of its range; d_min and the nearest point of all ranges
        let nearest = [V::d_min, V::nearest_x, V::nearest_y, V::nearest_z];
        let flags = (0..8).map(|k| (RETURNS.flag(k), RANGES.range(k)));
        let minima = nearest
            .iter()
            .flat_map(|n| (0..8).map(move |k| (n.i(), RANGES.range(k))));
        flags.chain(minima).collect()
    }

    /// A ring of spheres around the origin: every ray hits, in every frame, and ranges
    /// depend on every pose component.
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
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0003);
        // the first point is noise-free; the others add noise and dropout at different sample
        // indices, so no ray is dropped at every point
        [
            (0.0, 0.0, 0.0),
            (0.37, 0.05, 0.2),
            (0.71, 0.05, 0.2),
            (1.13, 0.05, 0.2),
            (1.9, 0.05, 0.2),
        ]
        .into_iter()
        .map(|(time, noise, dropout)| {
            let mut s = defaults.clone();
            s.set_time(time);
            s.reals[V::range_noise_std.i()] = noise;
            s.reals[V::dropout_probability.i()] = dropout;
            for k in [0, 1] {
                s.reals[V::pose.i() + k] = rng.uniform(-0.3, 0.3);
            }
            s.reals[V::pose.i() + PoseSlots::Z] = rng.uniform(1.2, 1.8);
            let q = crate::math::attitude::quaternion_from_euler(
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.3, 0.3),
                rng.uniform(-3.0, 3.0),
            );
            for (i, value) in POSE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                s.reals[i] = value;
            }
            s
        })
        .collect()
    }
}
