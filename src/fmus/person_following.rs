//! The `PersonFollowing` FMU: the four models closed in one FMU, composed in Rust from the
//! same models and the same wiring file as the four-FMU co-simulation, with the metrics as
//! outputs. Each step of 2 ms: the exchange in wiring order (Gauss-Seidel), then every unit
//! steps as its own FMU would (the plant by RK4 at its internal step, the controller sampled).

use std::sync::Arc;

use crate::model::stepper::{Rk4, sampled_euler};
use crate::model::{Context, DefaultExperiment, DynModel, Model, ModelError, ModelInfo, Real, Store, Variable};
use crate::variable_table;

use super::wiring::{Wiring, resolve};
use super::{by_identifier, load_scene};

variable_table! {
    pub enum V {
        scene = Variable::text("scene", "forest-sparse", "Scene: a bundled name or a path (for the sensors and the person)"),
        person_seed = Variable::integer("person_seed", 5678, "Seed of the person's RRT-Connect planner"),
        loop_walk = Variable::flag("loop_walk", false, "The person walks the route as a closed loop (back to the start and on, never arriving)"),
        safety_filter = Variable::flag("safety_filter", true, "FollowController: the safety filter on the commanded acceleration (off: seed 000's method alone)"),
        setpoint_mode = Variable::text("setpoint_mode", "trail", "FollowController: setpoint on the person's trail (trail) or seed 000's rigid point behind (behind)"),
        range_noise_std = Variable::parameter("range_noise_std", 0.0, "m", "ProximitySensors: standard deviation of the range noise").min(0.0).max(10.0),
        dropout_probability = Variable::parameter("dropout_probability", 0.0, "1", "ProximitySensors: probability that a ray reports no return").min(0.0).max(1.0),
        noise_seed = Variable::integer("noise_seed", 0, "ProximitySensors: seed of the noise and dropout"),
        yaw_scan = Variable::parameter("yaw_scan", std::f64::consts::FRAC_PI_8, "rad", "FollowController: amplitude of the yaw scan").min(0.0).max(1.6).display("deg"),
        yaw_scan_period = Variable::parameter("yaw_scan_period", 2.5, "s", "FollowController: period of the yaw scan").min(0.01).max(1000.0),
        safety_margin = Variable::parameter("safety_margin", 0.05, "m", "FollowController: margin of the safety filter beyond the body radius").min(0.0).max(10.0),
        memory_merge = Variable::parameter("memory_merge", 0.05, "m", "FollowController: merge radius of the obstacle memory").min(0.001).max(10.0),
        cbf_delay = Variable::parameter("cbf_delay", 0.1, "s", "FollowController: prediction horizon of the safety filter").min(0.0).max(1.0),
        cbf_rate = Variable::parameter("cbf_rate", 4.0, "1/s", "FollowController: pole lambda of the safety filter's barrier dynamics").min(0.01).max(100.0),
        avoidance_enabled = Variable::flag("avoidance_enabled", false, "FollowController: apply seed 000's repulsive + vortex field"),
        blending = Variable::flag("blending", true, "FollowController heuristic: blending"),
        hysteresis = Variable::flag("hysteresis", true, "FollowController heuristic: hysteresis"),
        smoothing = Variable::flag("smoothing", true, "FollowController heuristic: smoothing"),
        saturation = Variable::flag("saturation", true, "FollowController heuristic: saturation"),
        follow_dist = Variable::parameter("follow_dist", 1.2, "m", "Follow distance (FollowController and the follow-error metric)").min(0.0).max(100.0),
        altitude = Variable::parameter("altitude", 1.5, "m", "Desired altitude above the person's ground").min(0.0).max(100.0),
        drone_radius = Variable::parameter("drone_radius", 0.35, "m", "Drone radius for the clearance metric").min(0.0).max(10.0),
        clearance_threshold = Variable::parameter("clearance_threshold", 0.3, "m", "Clearance below which time is counted").min(0.0).max(100.0),
        x = Variable::output("x", "m", "Drone position, world x"),
        y = Variable::output("y", "m", "Drone position, world y"),
        z = Variable::output("z", "m", "Drone position, world z"),
        roll = Variable::output("roll", "rad", "Drone roll").display("deg"),
        pitch = Variable::output("pitch", "rad", "Drone pitch").display("deg"),
        yaw = Variable::output("yaw", "rad", "Drone yaw").display("deg"),
        attitude_norm_error = Variable::output("attitude_norm_error", "1", "| |q| - 1 | of the plant's attitude quaternion (held near 0 by its norm stabilization)"),
        person_x = Variable::output("person_x", "m", "Person position, world x"),
        person_y = Variable::output("person_y", "m", "Person position, world y"),
        person_yaw = Variable::output("person_yaw", "rad", "Person heading").display("deg"),
        follow_error = Variable::output("follow_error", "m", "|planar distance(drone, person) - follow_dist|"),
        clearance = Variable::output("clearance", "m", "Exact clearance: distance to the nearest obstacle surface minus the drone radius"),
        min_clearance = Variable::output("min_clearance", "m", "Smallest clearance so far"),
        time_below_threshold = Variable::output("time_below_threshold", "s", "Time spent with clearance below clearance_threshold"),
        avoidance_switches = Variable::output("avoidance_switches", "1", "Number of avoidance on/off switches so far"),
        saturation_time = Variable::output("saturation_time", "s", "Time with any rotor command at its speed limit"),
        longest_saturation = Variable::output("longest_saturation", "s", "Longest stretch with a rotor command at its speed limit"),
        last_avoidance_time = Variable::output("last_avoidance_time", "s", "Last time the avoidance was active (-1 before the first)"),
        saturation_stretch = Variable::discrete_local("saturation_stretch", "s", "Length of the current saturation stretch"),
        setpoint_x = Variable::output("setpoint_x", "m", "The controller's setpoint, world x"),
        setpoint_y = Variable::output("setpoint_y", "m", "The controller's setpoint, world y"),
        setpoint_error = Variable::output("setpoint_error", "m", "Planar distance from the drone to the controller's setpoint"),
        barrier = Variable::output("barrier", "m", "The controller's safety barrier h (distance to the nearest known obstacle point less body radius and margin)"),
        min_barrier = Variable::output("min_barrier", "m", "Smallest barrier so far"),
        filter_correction = Variable::output("filter_correction", "m/s2", "What the safety filter changed in the commanded acceleration"),
        filter_active_time = Variable::output("filter_active_time", "s", "Time with the safety filter's correction above 0.01 m/s2"),
        blocked_time = Variable::output("blocked_time", "s", "Time the controller reported blocked"),
        blocked = Variable::flag_output("blocked", "The controller holds: the trail ahead is impassable for the drone"),
        collision = Variable::flag_output("collision", "True once the clearance has been negative"),
        avoidance_active = Variable::flag_output("avoidance_active", "The controller's avoidance mode"),
        arrived = Variable::flag_output("arrived", "The person has reached the goal"),
    }
}

/// One sub-model with its values, stepped as its own FMU would be. The model object is
/// shared: after initialization a model only reads itself (its equations take `&self`).
struct Unit {
    info: &'static ModelInfo,
    model: Arc<dyn DynModel>,
    store: Store,
    rk4: Rk4,
    /// See [`Wiring::read_before_exchanged`]: false skips a dead evaluation per step (for the
    /// sensors, a whole ray query).
    evaluate_after_step: bool,
}

impl Clone for Unit {
    fn clone(&self) -> Self {
        Self {
            info: self.info,
            model: Arc::clone(&self.model),
            store: self.store.clone(),
            rk4: self.rk4.clone(),
            evaluate_after_step: self.evaluate_after_step,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.info = source.info;
        self.model = Arc::clone(&source.model);
        self.store.clone_from(&source.store);
        self.rk4.clone_from(&source.rk4);
        self.evaluate_after_step = source.evaluate_after_step;
    }
}

impl std::fmt::Debug for Unit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Unit({})", self.info.identifier)
    }
}

/// The closed loop. Its copies (the FMI layer's per-step working copy) reuse their
/// allocations: `clone_from` goes down to the units' stores.
#[derive(Debug, Default)]
pub struct PersonFollowing {
    loop_: Option<Loop>,
}

impl Clone for PersonFollowing {
    fn clone(&self) -> Self {
        Self {
            loop_: self.loop_.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.loop_.clone_from(&source.loop_);
    }
}

#[derive(Debug)]
struct Loop {
    wiring: Arc<Wiring>,
    units: Vec<Unit>,
    taps: Taps,
}

impl Clone for Loop {
    fn clone(&self) -> Self {
        Self {
            wiring: Arc::clone(&self.wiring),
            units: self.units.clone(),
            taps: self.taps,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.wiring = Arc::clone(&source.wiring);
        self.units.clone_from(&source.units);
        self.taps = source.taps;
    }
}

/// A sub-model variable, resolved once: (unit, slot).
#[derive(Clone, Copy, Debug)]
struct Tap(usize, usize);

/// Every sub-model variable the metrics read, resolved by name when the loop is built (so a
/// step looks nothing up by name).
#[derive(Clone, Copy, Debug)]
struct Taps {
    drone: [Tap; 6],
    attitude: [Tap; 4],
    person: [Tap; 3],
    arrived: Tap,
    clearance: Tap,
    rotor_commands: [Tap; 4],
    speed_limits: [Tap; 2],
    avoidance_active: Tap,
    setpoint: [Tap; 2],
    barrier: Tap,
    filter_correction: Tap,
    blocked: Tap,
}

fn tap(units: &[Unit], identifier: &str, name: &str) -> Result<Tap, ModelError> {
    let unit = units
        .iter()
        .position(|u| u.info.identifier == identifier)
        .ok_or_else(|| ModelError::Failed(format!("the loop has no {identifier}")))?;
    Ok(Tap(unit, index(units[unit].info, name)?))
}

fn taps<const N: usize>(units: &[Unit], identifier: &str, names: [&str; N]) -> Result<[Tap; N], ModelError> {
    let mut out = [Tap(0, 0); N];
    for (slot, name) in out.iter_mut().zip(names) {
        *slot = tap(units, identifier, name)?;
    }
    Ok(out)
}

impl Taps {
    fn resolve(units: &[Unit]) -> Result<Self, ModelError> {
        Ok(Self {
            drone: taps(units, "Quadrotor", ["x", "y", "z", "roll", "pitch", "yaw"])?,
            attitude: taps(units, "Quadrotor", ["qw", "qx", "qy", "qz"])?,
            person: taps(units, "PersonTarget", ["x", "y", "yaw"])?,
            arrived: tap(units, "PersonTarget", "arrived")?,
            clearance: tap(units, "ProximitySensors", "clearance")?,
            rotor_commands: taps(units, "FollowController", ROTOR_COMMANDS)?,
            speed_limits: taps(units, "FollowController", ["w_min", "w_max"])?,
            avoidance_active: tap(units, "FollowController", "avoidance_active")?,
            setpoint: taps(units, "FollowController", ["setpoint_x", "setpoint_y"])?,
            barrier: tap(units, "FollowController", "barrier")?,
            filter_correction: tap(units, "FollowController", "filter_correction")?,
            blocked: tap(units, "FollowController", "blocked")?,
        })
    }
}

const ROTOR_COMMANDS: [&str; 4] = [
    "rotor_speed_cmd_1",
    "rotor_speed_cmd_2",
    "rotor_speed_cmd_3",
    "rotor_speed_cmd_4",
];

fn index(info: &ModelInfo, name: &str) -> Result<usize, ModelError> {
    info.variables
        .iter()
        .position(|v| v.name == name)
        .ok_or_else(|| ModelError::Failed(format!("{} has no variable {name}", info.identifier)))
}

impl Loop {
    fn real(&self, tap: Tap) -> f64 {
        self.units[tap.0].store.reals[tap.1]
    }

    fn flag(&self, tap: Tap) -> bool {
        self.units[tap.0].store.booleans[tap.1]
    }

    /// Every unit computes its outputs from its store.
    fn evaluate_all(&mut self) {
        for unit in &mut self.units {
            unit.info.evaluate(unit.model.as_ref(), &mut unit.store);
        }
    }

    /// The exchange at the current time, as the Python master does it: in wiring order each
    /// unit gets its inputs and recomputes (so the sensors see the plant's pose, the controller
    /// the fresh readings, the plant the fresh commands). Every unit's outputs must be current
    /// (after `step`, or [`Loop::evaluate_all`]).
    fn exchange(&mut self) {
        for target in 0..self.units.len() {
            for &link in self.wiring.links_into(target) {
                let source = &self.units[link.source].store;
                let (real, boolean) = (source.reals[link.output], source.booleans[link.output]);
                let dest = &mut self.units[link.target].store;
                if link.boolean {
                    dest.booleans[link.input] = boolean;
                } else {
                    dest.reals[link.input] = real;
                }
            }
            let unit = &mut self.units[target];
            unit.info.evaluate(unit.model.as_ref(), &mut unit.store);
        }
    }

    /// Every unit steps from `time` over `h` as its FMU's doStep does. The outputs the
    /// exchange does not read before recomputing them are left to the exchange (the results
    /// are the same: an evaluation is a function of the store).
    fn step(&mut self, time: f64, h: f64) {
        for unit in &mut self.units {
            let (model, info, store) = (unit.model.as_ref(), unit.info, &mut unit.store);
            store.set_time(time);
            match model.co_simulation_step(store) {
                Some(period) => sampled_euler(model, store, &info.states, time + h, period),
                None => {
                    let dt = store.reals[1];
                    let events = !info.event_indicators.is_empty();
                    unit.rk4.integrate(model, store, &info.states, (h, dt), events);
                }
            }
            store.set_time(time + h);
            if unit.evaluate_after_step {
                info.evaluate(model, store);
            }
        }
    }
}

impl Model for PersonFollowing {
    const IDENTIFIER: &'static str = "PersonFollowing";
    const DESCRIPTION: &'static str = "The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController) in one Co-Simulation FMU, with the metrics as outputs";
    const DIFFERENTIABLE: bool = false;
    const MODEL_EXCHANGE: bool = false;
    const SERIALIZABLE: bool = false;
    const COMPOSITE: bool = true;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 36.0,
            tolerance: 1e-6,
            step_size: 2e-3,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, _store: &Store) -> Result<(), ModelError> {
        Ok(())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        let wiring = resolve(super::wiring::WIRING_JSON, by_identifier).map_err(ModelError::Failed)?;
        let scene_name = store.strings[V::scene.i()].clone();
        let scene = load_scene(&scene_name, context)?.scene;
        let mut units = Vec::with_capacity(wiring.units.len());
        for &info in &wiring.units {
            let mut sub = info.defaults();
            sub.set_time(store.time());
            let set_real = |s: &mut Store, name: &str, value: f64| index(info, name).map(|i| s.reals[i] = value);
            match info.identifier {
                "Quadrotor" => {
                    let (start, yaw) = (scene.drone.start, scene.drone.yaw);
                    for (name, value) in [
                        ("x", start[0]),
                        ("y", start[1]),
                        ("z", start[2]),
                        ("qw", (yaw / 2.0).cos()),
                        ("qz", (yaw / 2.0).sin()),
                    ] {
                        set_real(&mut sub, name, value)?;
                    }
                }
                "ProximitySensors" => {
                    sub.set_string(index(info, "scene")?, scene_name.clone());
                    set_real(&mut sub, "range_noise_std", store.reals[V::range_noise_std.i()])?;
                    set_real(&mut sub, "dropout_probability", store.reals[V::dropout_probability.i()])?;
                    sub.integers[index(info, "noise_seed")?] = store.integers[V::noise_seed.i()];
                }
                "PersonTarget" => {
                    sub.set_string(index(info, "scene")?, scene_name.clone());
                    sub.integers[index(info, "seed")?] = store.integers[V::person_seed.i()];
                    sub.booleans[index(info, "loop_walk")?] = store.booleans[V::loop_walk.i()];
                }
                "FollowController" => {
                    sub.set_string(
                        index(info, "setpoint_mode")?,
                        store.strings[V::setpoint_mode.i()].clone(),
                    );
                    for (name, flag) in [
                        ("safety_filter", V::safety_filter),
                        ("avoidance_enabled", V::avoidance_enabled),
                        ("blending", V::blending),
                        ("hysteresis", V::hysteresis),
                        ("smoothing", V::smoothing),
                        ("saturation", V::saturation),
                    ] {
                        sub.booleans[index(info, name)?] = store.booleans[flag.i()];
                    }
                    set_real(&mut sub, "follow_dist", store.reals[V::follow_dist.i()])?;
                    set_real(&mut sub, "altitude", store.reals[V::altitude.i()])?;
                    for (name, slot) in [
                        ("yaw_scan", V::yaw_scan),
                        ("yaw_scan_period", V::yaw_scan_period),
                        ("safety_margin", V::safety_margin),
                        ("cbf_rate", V::cbf_rate),
                        ("cbf_delay", V::cbf_delay),
                        ("memory_merge", V::memory_merge),
                    ] {
                        set_real(&mut sub, name, store.reals[slot.i()])?;
                    }
                }
                _ => {}
            }
            let mut model = info.new_model();
            model
                .check_parameters(&sub)
                .map_err(|e| ModelError::Failed(format!("{}: {e}", info.identifier)))?;
            let sub_context = Context {
                resources: context.resources.clone(),
                co_simulation: true,
            };
            model
                .initialize(&mut sub, &sub_context)
                .map_err(|e| ModelError::Failed(format!("{}: {e}", info.identifier)))?;
            let rk4 = Rk4::new(info.states.len(), sub.reals.len());
            units.push(Unit {
                info,
                model: Arc::from(model),
                store: sub,
                rk4,
                evaluate_after_step: wiring.read_before_exchanged(units.len()),
            });
        }
        let taps = Taps::resolve(&units)?;
        let mut the_loop = Loop {
            wiring: Arc::new(wiring),
            units,
            taps,
        };
        the_loop.evaluate_all();
        the_loop.exchange();
        for unit in &mut the_loop.units {
            unit.model.event_update(&mut unit.store);
        }
        the_loop.evaluate_all();
        the_loop.exchange();
        store.reals[V::min_clearance.i()] = f64::MAX;
        store.reals[V::min_barrier.i()] = f64::MAX;
        store.reals[V::last_avoidance_time.i()] = -1.0;
        let now = store.time();
        record(&the_loop, store, 0.0, now);
        self.loop_ = Some(the_loop);
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn advance(&mut self, store: &mut Store, h: f64) -> Option<Result<(), ModelError>> {
        let Some(the_loop) = self.loop_.as_mut() else {
            return Some(Err(ModelError::Failed("PersonFollowing is not initialized".to_owned())));
        };
        let start = store.time();
        let (n, regular, last) = Rk4::substeps(h, the_loop.wiring.step);
        let mut time = start;
        for k in 0..n {
            let dt = if k + 1 == n { last } else { regular };
            // the loop is exchanged already: at initialization and at the end of every sub-step
            the_loop.step(time, dt);
            time = if k + 1 == n { start + h } else { time + dt };
            the_loop.exchange();
            let was_active = store.booleans[V::avoidance_active.i()];
            record(the_loop, store, dt, time);
            if store.booleans[V::avoidance_active.i()] != was_active {
                store.reals[V::avoidance_switches.i()] += 1.0;
            }
        }
        Some(Ok(()))
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        vec![defaults.clone()]
    }
}

/// Copies the units' outputs into the store and accumulates the metrics over `dt`.
fn record(l: &Loop, store: &mut Store, dt: f64, now: f64) {
    {
        let r = &mut store.reals;
        let t = &l.taps;
        let [x, y, z, roll, pitch, yaw] = t.drone.map(|tap| l.real(tap));
        let [px, py, person_yaw] = t.person.map(|tap| l.real(tap));
        r[V::x.i()] = x;
        r[V::y.i()] = y;
        r[V::z.i()] = z;
        r[V::roll.i()] = roll;
        r[V::pitch.i()] = pitch;
        r[V::yaw.i()] = yaw;
        let norm = t
            .attitude
            .map(|tap| l.real(tap))
            .iter()
            .map(|c| c * c)
            .sum::<f64>()
            .sqrt();
        r[V::attitude_norm_error.i()] = (norm - 1.0).abs();
        r[V::person_x.i()] = px;
        r[V::person_y.i()] = py;
        r[V::person_yaw.i()] = person_yaw;
        r[V::follow_error.i()] = ((x - px).hypot(y - py) - r[V::follow_dist.i()]).abs();
        let clearance = l.real(l.taps.clearance) - r[V::drone_radius.i()];
        r[V::clearance.i()] = clearance;
        r[V::min_clearance.i()] = r[V::min_clearance.i()].min(clearance);
        if clearance < r[V::clearance_threshold.i()] {
            r[V::time_below_threshold.i()] += dt;
        }
        store.booleans[V::collision.i()] |= clearance < 0.0;
        let [w_min, w_max] = l.taps.speed_limits.map(|tap| l.real(tap));
        let saturated = l.taps.rotor_commands.iter().any(|&tap| {
            let w = l.real(tap);
            w >= w_max || w <= w_min
        });
        let r = &mut store.reals;
        if saturated {
            r[V::saturation_time.i()] += dt;
            r[V::saturation_stretch.i()] += dt;
            r[V::longest_saturation.i()] = r[V::longest_saturation.i()].max(r[V::saturation_stretch.i()]);
        } else {
            r[V::saturation_stretch.i()] = 0.0;
        }
        if l.flag(l.taps.avoidance_active) {
            r[V::last_avoidance_time.i()] = now;
        }
        let [sx, sy] = l.taps.setpoint.map(|tap| l.real(tap));
        r[V::setpoint_x.i()] = sx;
        r[V::setpoint_y.i()] = sy;
        r[V::setpoint_error.i()] = (x - sx).hypot(y - sy);
        let barrier = l.real(l.taps.barrier);
        r[V::barrier.i()] = barrier;
        r[V::min_barrier.i()] = r[V::min_barrier.i()].min(barrier);
        let correction = l.real(l.taps.filter_correction);
        r[V::filter_correction.i()] = correction;
        if correction > 0.01 {
            r[V::filter_active_time.i()] += dt;
        }
        let blocked = l.flag(l.taps.blocked);
        if blocked {
            r[V::blocked_time.i()] += dt;
        }
        store.booleans[V::blocked.i()] = blocked;
        store.booleans[V::avoidance_active.i()] = l.flag(l.taps.avoidance_active);
        store.booleans[V::arrived.i()] = l.flag(l.taps.arrived);
    }
}
