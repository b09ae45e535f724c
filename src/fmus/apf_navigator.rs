//! The `ApfNavigator` FMU: seed 001's Artificial Potential Field navigation
//! ([`crate::control::apf`]) as a reference source for the tracking family.
//!
//! Design: it outputs the tracking reference ([`super::tracking_ports::reference_outputs`],
//! the names and units every tracker reads), so any member of the family follows it, wired
//! name to name. The reference is a point moved through the field by the APF force
//! ([`crate::control::apf_reference`]: velocity = the speed-limited force, reached with a
//! bounded acceleration, the safety filter on that acceleration), from the vehicle's position
//! at initialization through the waypoints in turn.
//!
//! It is a discrete reference generator, declared as one: the reference point, the waypoint,
//! the stall monitor and the flags are discrete states updated every `sample_period` (at the
//! samples in Co-Simulation, at time events in Model Exchange); the nearest-obstacle queries
//! and the waypoint switch are not smooth, so no derivatives are declared
//! (`DIFFERENTIABLE = false`). Between samples the reference position and velocity are the
//! exact motion under the held acceleration, so they are continuous in time; the jerk output
//! is 0 (the acceleration steps at the samples). The vehicle inputs start the reference and
//! decide `arrived`; of the outputs only `lag` depends on them directly.
//!
//! Obstacles (`obstacles`): the scene's, known exactly (seed 001's setting), or `sensors`: the
//! points the rays `hit_K` return, read at each sample (wiring/apf_tracking_sensed.json wires
//! ProximitySensors to them). With sensors, the force, clearance and filter_correction outputs
//! are evaluated at the returns of the instant, so they depend on the ray inputs directly;
//! the reference depends on them through the samples only.

use std::sync::Arc;

use nalgebra::Vector3;

use super::ports::{self, RaySlots, Role, VehicleSlots};
use super::tracking_ports::{self, REFERENCE};
use crate::control::apf::{ApfGains, Escape, Escaping, StallMonitor};
use crate::control::apf_reference::{Navigation, Obstacles, ReferenceSettings, ReferenceState};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::scene::{World, seed001};
use crate::variable_table;

/// Rows of the vehicle inputs: position and velocity.
const VEHICLE_INPUTS: usize = 6;

/// The vehicle state's position and velocity rows (the names every controller reads).
fn vehicle_inputs() -> [Variable; VEHICLE_INPUTS] {
    let all = ports::vehicle_state(Role::From("Quadrotor"));
    std::array::from_fn(|k| all[k].clone())
}

/// The force outputs: attractive, repulsive, escape; x, y, z each.
fn force_outputs() -> [Variable; 9] {
    std::array::from_fn(|k| {
        let (name, what) = [
            ("f_att", "Attractive force (normalized)"),
            ("f_rep", "Repulsive force (sum over the obstacles within rho0)"),
            ("f_esc", "Escape force (virtual or tangential; 0 unless escaping)"),
        ][k / 3];
        let axis = ["x", "y", "z"][k % 3];
        Variable::output(
            format!("{name}_{axis}"),
            "m/s",
            format!("{what} at the reference point, world {axis}, read as a velocity"),
        )
    })
}

/// The reference point's discrete state rows.
fn point_states() -> [Variable; 9] {
    std::array::from_fn(|k| {
        let (name, unit, what) = [
            ("point", "m", "position"),
            ("point_v", "m/s", "velocity"),
            ("point_a", "m/s2", "acceleration held until the next sample"),
        ][k / 3];
        let axis = ["x", "y", "z"][k % 3];
        let name = if k < 3 {
            format!("{name}_{axis}")
        } else {
            format!("{name}{axis}")
        };
        Variable::discrete_local(
            name,
            unit,
            format!("Reference point at the last sample: {what}, world {axis}"),
        )
    })
}

variable_table! {
    pub enum V {
        scene = ports::scene_parameter("seed001-three-obstacles", " (its obstacles repel)"),
        waypoints = Variable::text("waypoints", "", "Waypoints \"x,y,z; x,y,z; ...\" in m (\"x,y\" flies at cruise_altitude); empty: the scene's route"),
        obstacles = Variable::text("obstacles", "scene", "What repels and what the safety filter guards against: scene (the scene's obstacles, known exactly) or sensors (the points the rays hit_K return at each sample, no memory; the rays must be level, ProximitySensors frame = level or world: docs/tracking-family.md, \"Reference sources\")"),
        escape = Variable::text("escape", "none", "Local-minimum escape: none (plain APF), virtual (seed 001's optimized APF: its repulsion and the virtual force K_vir / rho) or tangential (a force along the obstacle's surface)"),
        gains[ApfGains::ROWS] = ApfGains::rows(),
        settings[ReferenceSettings::ROWS] = ReferenceSettings::rows(),
        cruise_altitude = Variable::parameter("cruise_altitude", 7.0, "m", "Altitude of a waypoint given as \"x,y\"").min(-1e6).max(1e6),
        heading = Variable::parameter("heading", 0.0, "rad", "The reference heading ref_yaw (held)").display("deg").min(-1e3).max(1e3),
        safety_filter = Variable::flag("safety_filter", true, "Filter the reference point's horizontal acceleration (exponential CBF, exact projection) so that it keeps vehicle_radius + safety_margin + filter_lag from every obstacle beside it"),
        sample_period = Variable::parameter("sample_period", 0.01, "s", "The reference point is stepped every sample_period (Co-Simulation samples, Model Exchange time events)").min(1e-4).max(1.0),
        vehicle[VEHICLE_INPUTS] = vehicle_inputs(),
        rays[ports::RAY_RETURNS] = ports::ray_returns(Role::From("ProximitySensors")),
        reference[REFERENCE] = tracking_ports::reference_outputs("; to a tracking law's input of the same name"),
        forces[9] = force_outputs(),
        clearance = Variable::output("clearance", "m", "The reference point's clearance to the nearest obstacle within the query range (the largest double when none is)"),
        lag = Variable::output("lag", "m", "The vehicle's distance from the reference position (what the tracker has yet to close; the safety filter widens its margin by its planar part at the last sample, filter_lag)"),
        filter_correction = Variable::output("filter_correction", "m/s2", "What the safety filter changed in the reference point's horizontal acceleration"),
        arrived = Variable::flag_output("arrived", "The reference and the vehicle are both within arrival_radius of the last waypoint (latched)"),
        stalled = Variable::flag_output("stalled", "A local minimum is detected: plain APF while it holds, with an escape until the escape ends"),
        escaping = Variable::flag_output("escaping", "The escape force is on"),
        waypoint_index = Variable::discrete_counter("waypoint_index", "The waypoint sought (0-based)"),
        point[9] = point_states(),
        update_time = Variable::discrete_local("update_time", "s", "Time of the last sample"),
        stall_timer = Variable::discrete_local("stall_timer", "s", "How long the stall condition has held"),
        escape_side = Variable::discrete_local("escape_side", "1", "The escape's side: +1 counter-clockwise, -1 clockwise seen from above, 0 not escaping"),
        first_stall = Variable::discrete_local("first_stall", "s", "Time the first local minimum was detected (-1: none yet)"),
        filter_lag = Variable::discrete_local("filter_lag", "m", "The vehicle's planar distance from the reference point at the last sample, at most lag_margin_max: the safety filter widens its margin by it"),
    }
}

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());
const RAYS: RaySlots = RaySlots(V::rays.i());

/// The rays' returns (finite points whose flag is set) in the store, as points, and their
/// count; None with `obstacles` = scene (the rays are not read).
type Returns = Option<([Vector3<f64>; 8], usize)>;

fn returns(store: &Store) -> Returns {
    if !matches!(sensed_of(store), Ok(true)) {
        return None;
    }
    let mut points = [Vector3::zeros(); 8];
    let (flags, hits) = (RAYS.flags(&store.booleans), RAYS.points(&store.reals));
    let mut n = 0;
    for (flag, hit) in flags.iter().zip(hits) {
        if *flag && hit.iter().all(|x| x.is_finite()) {
            points[n] = Vector3::from(hit);
            n += 1;
        }
    }
    Some((points, n))
}

/// The obstacles of an evaluation: the scene's, or the sensed returns.
fn obstacles_of(returns: &Returns) -> Obstacles<'_> {
    match returns {
        Some((points, n)) => Obstacles::Sensed(&points[..*n]),
        None => Obstacles::Scene,
    }
}

/// `obstacles` read: true for sensors.
fn sensed_of(store: &Store) -> Result<bool, ModelError> {
    match store.strings[V::obstacles.i()].as_str() {
        "scene" => Ok(false),
        "sensors" => Ok(true),
        other => Err(ModelError::InvalidValue {
            name: "obstacles",
            value: format!("{other:?}"),
            reason: "must be scene or sensors".to_owned(),
        }),
    }
}

/// The navigator; its discrete state lives in the store, the scene and route here.
#[derive(Clone, Debug, Default)]
pub struct ApfNavigator {
    navigation: Option<Arc<Navigation>>,
}

/// Parses "x,y,z; x,y" (z = `cruise`); `None` for an empty text (the scene's route).
fn parse_waypoints(text: &str, cruise: f64) -> Result<Option<Vec<Vector3<f64>>>, ModelError> {
    if text.trim().is_empty() {
        return Ok(None);
    }
    let expected = "two or three finite numbers \"x, y[, z]\"";
    let points: Vec<Vector3<f64>> = super::parse_points("waypoints", text, &[2, 3], expected)?
        .iter()
        .map(|p| Vector3::new(p[0], p[1], p.get(2).copied().unwrap_or(cruise)))
        .collect();
    if points.is_empty() {
        return Err(ModelError::InvalidValue {
            name: "waypoints",
            value: format!("{text:?}"),
            reason: "lists no waypoint: give \"x,y,z; ...\" or leave it empty for the scene's route".to_owned(),
        });
    }
    Ok(Some(points))
}

fn escape_of(store: &Store) -> Result<Escape, ModelError> {
    let name = &store.strings[V::escape.i()];
    Escape::parse(name).ok_or_else(|| ModelError::InvalidValue {
        name: "escape",
        value: format!("{name:?}"),
        reason: format!("must be one of {}", Escape::NAMES.join(", ")),
    })
}

/// The navigation the parameters describe, in `world`.
fn navigation(world: World, store: &Store) -> Result<Navigation, ModelError> {
    let r = &store.reals;
    let route = match parse_waypoints(&store.strings[V::waypoints.i()], r[V::cruise_altitude.i()])? {
        Some(route) => route,
        None if world.scene.route.is_empty() => {
            return Err(ModelError::Failed(format!(
                "waypoints is empty and scene \"{}\" has no route: give the waypoints \"x,y,z; ...\"",
                world.scene.name
            )));
        }
        None => world.scene.route.iter().map(|p| Vector3::from(*p)).collect(),
    };
    Ok(Navigation {
        world,
        route,
        gains: ApfGains::read(r, V::gains.i()),
        settings: ReferenceSettings::read(r, V::settings.i()),
        escape: escape_of(store)?,
        safety_filter: store.booleans[V::safety_filter.i()],
        period: r[V::sample_period.i()],
    })
}

fn vector(r: &[f64], at: usize) -> Vector3<f64> {
    Vector3::new(r[at], r[at + 1], r[at + 2])
}

fn read_state(store: &Store) -> ReferenceState {
    let (r, p) = (&store.reals, V::point.i());
    let side = r[V::escape_side.i()];
    ReferenceState {
        position: vector(r, p),
        velocity: vector(r, p + 3),
        acceleration: vector(r, p + 6),
        waypoint: store.integers[V::waypoint_index.i()].max(0) as usize,
        monitor: StallMonitor {
            timer: r[V::stall_timer.i()],
            stalled: store.booleans[V::stalled.i()],
            escaping: (side != 0.0).then_some(Escaping { side }),
        },
        arrived: store.booleans[V::arrived.i()],
        lag: r[V::filter_lag.i()],
    }
}

fn write_state(store: &mut Store, state: &ReferenceState) {
    let p = V::point.i();
    for (k, vector) in [state.position, state.velocity, state.acceleration].iter().enumerate() {
        store.reals[p + 3 * k..][..3].copy_from_slice(vector.as_slice());
    }
    store.integers[V::waypoint_index.i()] = i32::try_from(state.waypoint).unwrap_or(i32::MAX);
    store.reals[V::stall_timer.i()] = state.monitor.timer;
    store.reals[V::escape_side.i()] = state.monitor.escaping.map_or(0.0, |e| e.side);
    store.booleans[V::stalled.i()] = state.monitor.stalled;
    store.booleans[V::escaping.i()] = state.monitor.escaping.is_some();
    store.booleans[V::arrived.i()] = state.arrived;
    store.reals[V::filter_lag.i()] = state.lag;
}

/// The most samples one update catches up on (a restored state far behind the time).
const MAX_CATCH_UP: f64 = 1000.0;

impl Model for ApfNavigator {
    const IDENTIFIER: &'static str = "ApfNavigator";
    const DESCRIPTION: &'static str = "Seed 001's Artificial Potential Field navigation as a reference source: a reference point moved by the normalized attraction to the waypoints and the repulsion of the obstacles within rho0 (the scene's, or the points the rays return), with the virtual-force or tangential-force escape from local minima and a CBF safety filter; outputs the tracking family's reference";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        escape_of(store)?;
        sensed_of(store)?;
        parse_waypoints(&store.strings[V::waypoints.i()], store.reals[V::cruise_altitude.i()]).map(|_| ())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        self.reload(store, context)?;
        let Some(navigation) = self.navigation.as_ref() else {
            return Err(ModelError::Failed("the navigation was not built".to_owned()));
        };
        let (position, velocity) = (VEHICLE.position(&store.reals), VEHICLE.velocity(&store.reals));
        let sensed = returns(store);
        let state = navigation.start(position, velocity, obstacles_of(&sensed));
        write_state(store, &state);
        store.reals[V::update_time.i()] = store.time();
        store.reals[V::first_stall.i()] = -1.0;
        Ok(())
    }

    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        let world = super::load_scene(&store.strings[V::scene.i()], context)?;
        self.navigation = Some(Arc::new(navigation(world, store)?));
        Ok(())
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        let r = &store.reals;
        if store.integers[V::waypoint_index.i()] < 0 {
            return Err(ModelError::Failed("waypoint_index cannot be negative".to_owned()));
        }
        let side = r[V::escape_side.i()];
        if ![-1.0, 0.0, 1.0].contains(&side) {
            return Err(ModelError::invalid("escape_side", side, "must be -1, 0 or 1"));
        }
        let lag = r[V::filter_lag.i()];
        if !(lag >= 0.0 && lag.is_finite()) {
            return Err(ModelError::invalid(
                "filter_lag",
                lag,
                "must be finite and not negative",
            ));
        }
        let last = r[V::update_time.i()];
        if last > store.time() + 1e-9 * store.time().abs().max(1.0) {
            return Err(ModelError::invalid("update_time", last, "is after the time"));
        }
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn update_discrete_states(&self, store: &mut Store) {
        let Some(navigation) = self.navigation.as_ref() else {
            return;
        };
        let (now, last, h) = (store.time(), store.reals[V::update_time.i()], navigation.period);
        let due = ((now - last) / h + 1e-6).floor().clamp(0.0, MAX_CATCH_UP);
        let vehicle = VEHICLE.position(&store.reals);
        if due < 1.0 || !vehicle.iter().all(|x| x.is_finite()) {
            return;
        }
        let mut state = read_state(store);
        let sensed = returns(store);
        for _ in 0..due as usize {
            navigation.step(&mut state, &vehicle, obstacles_of(&sensed));
            if state.monitor.stalled && store.reals[V::first_stall.i()] < 0.0 {
                store.reals[V::first_stall.i()] = last + h;
            }
        }
        write_state(store, &state);
        store.reals[V::update_time.i()] = last + due * h;
    }

    fn discrete_outputs(&self, store: &mut Store) {
        let Some(navigation) = self.navigation.as_ref() else {
            return;
        };
        let state = read_state(store);
        let sensed = returns(store);
        let command = navigation.command(&state, obstacles_of(&sensed));
        let s = (store.time() - store.reals[V::update_time.i()]).clamp(0.0, navigation.period);
        let a = state.acceleration;
        let position = state.position + state.velocity * s + a * (0.5 * s * s);
        let velocity = state.velocity + a * s;
        let f = &command.forces;
        let lag = (position - VEHICLE.position(&store.reals)).norm();
        let r = &mut store.reals;
        let (reference, forces) = (V::reference.i(), V::forces.i());
        for (k, vector) in [position, velocity, a, Vector3::zeros()].iter().enumerate() {
            r[reference + 3 * k..][..3].copy_from_slice(vector.as_slice());
        }
        r[reference + 12] = r[V::heading.i()];
        r[reference + 13] = 0.0;
        for (k, vector) in [f.attractive, f.repulsive, f.escape].iter().enumerate() {
            r[forces + 3 * k..][..3].copy_from_slice(vector.as_slice());
        }
        r[V::clearance.i()] = command.clearance.min(f64::MAX);
        r[V::filter_correction.i()] = command.correction;
        r[V::lag.i()] = lag;
    }

    fn next_event_time(&self, store: &Store) -> Option<f64> {
        let next = store.reals[V::update_time.i()] + store.reals[V::sample_period.i()];
        (next.is_finite() && next > store.time()).then_some(next)
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_model() -> Self {
        let defaults = Store::from_table(&variable_table());
        Self {
            navigation: navigation(World::new(seed001::three_obstacles()), &defaults)
                .ok()
                .map(Arc::new),
        }
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the escape force comes from the same obstacle points as the repulsion (tangential:
        // along each repelling point; virtual: from the nearest one), so with sensed obstacles
        // it reads the rays as the repulsion does (the probe's points do not escape)
        let (forces, escape) = (V::forces.i(), V::forces.i() + 6);
        (0..3).map(|k| (escape + k, forces + 3 + k)).collect()
    }

    fn symmetric_knowns() -> Vec<Vec<usize>> {
        // the eight returns enter the field and the filter alike (as 3-D points), and their flags
        let coordinates = (0..8).flat_map(|k| RAYS.point(k)).collect();
        let flags = (0..8).map(|k| RAYS.flag(k)).collect();
        vec![coordinates, flags]
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        let mut points: Vec<Store> = [0.0, 0.005, 3.0]
            .into_iter()
            .map(|t| {
                let mut s = defaults.clone();
                s.set_time(t);
                s
            })
            .collect();
        // obstacles = sensors with three returns within rho0 of the reference (at the origin):
        // the forces, the clearance and the filter then read the ray inputs
        let mut sensed = defaults.clone();
        sensed.set_string(V::obstacles.i(), "sensors".to_owned());
        for (k, hit) in [(0, [0.0, 1.0, 0.0]), (2, [1.5, 0.0, 0.0]), (4, [0.1, -1.8, 0.2])] {
            sensed.booleans[RAYS.flag(k)] = true;
            for (i, x) in RAYS.point(k).into_iter().zip(hit) {
                sensed.reals[i] = x;
            }
        }
        sensed.set_time(0.005);
        points.push(sensed);
        points
    }
}
