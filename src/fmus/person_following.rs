//! The `PersonFollowing` FMU: the four models closed in one FMU, composed in Rust from the
//! same models and the same wiring file as the four-FMU co-simulation, with the metrics as
//! outputs. Each step of 2 ms: the exchange in wiring order (Gauss-Seidel), then every unit
//! steps as its own FMU would (the plant by RK4 at its internal step, the controller sampled).

use std::sync::Arc;

use crate::control::follow_params::{Guidance, SafetySettings, YawScan};
use crate::model::composite::{Loop, Observer, Tap, Wiring};
use crate::model::{
    Causality, CoSim, Composite, CompositeStep, Context, DefaultExperiment, Model, ModelError, Real, Store, Value,
    Variable,
};
use crate::scene::Scene;
use crate::variable_table;

use super::ports;
use super::wiring::{
    FUZZY_WIRING_JSON, ModelChoice, TRACKED_FUZZY_WIRING_JSON, TRACKED_WIRING_JSON, TRACKER_UNIT, WIRING_JSON,
    resolve_choosing,
};
use super::{by_identifier, load_scene, registry};
use crate::control::avoidance_method::AvoidanceMethod;

variable_table! {
    pub enum V {
        scene = Variable::text("scene", "forest-sparse", "Scene: a bundled name or a path (for the sensors, the camera and the person)"),
        person_seed = Variable::integer("person_seed", 5678, "Seed of the person's RRT-Connect planner"),
        loop_walk = Variable::flag("loop_walk", false, "The person walks the route as a closed loop (back to the start and on, never arriving)"),
        safety_filter = Variable::flag("safety_filter", true, "FollowController: the safety filter on the commanded acceleration (off: seed 000's method alone)"),
        setpoint_mode = Variable::text("setpoint_mode", "trail", "FollowController: setpoint on the person's trail (trail) or seed 000's rigid point behind (behind)"),
        range_noise_std = Variable::parameter("range_noise_std", 0.0, "m", "ProximitySensors: standard deviation of the range noise").min(0.0).max(10.0),
        dropout_probability = Variable::parameter("dropout_probability", 0.0, "1", "ProximitySensors: probability that a ray reports no return").min(0.0).max(1.0),
        noise_seed = Variable::integer("noise_seed", 0, "ProximitySensors: seed of the noise and dropout"),
        yaw_scan = Variable::parameter("yaw_scan", YawScan::defaults().yaw_scan, "rad", "FollowController: amplitude of the yaw scan").min(0.0).max(1.6).display("deg"),
        yaw_scan_period = Variable::parameter("yaw_scan_period", YawScan::defaults().yaw_scan_period, "s", "FollowController: period of the yaw scan").min(0.01).max(1000.0),
        safety_margin = Variable::parameter("safety_margin", SafetySettings::defaults().safety_margin, "m", "FollowController: margin of the safety filter beyond the body radius").min(0.0).max(10.0),
        memory_merge = Variable::parameter("memory_merge", SafetySettings::defaults().memory_merge, "m", "FollowController: merge radius of the obstacle memory").min(0.001).max(10.0),
        cbf_delay = Variable::parameter("cbf_delay", SafetySettings::defaults().cbf_delay, "s", "FollowController: prediction horizon of the safety filter").min(0.0).max(1.0),
        cbf_rate = Variable::parameter("cbf_rate", SafetySettings::defaults().cbf_rate, "1/s", "FollowController: pole lambda of the safety filter's barrier dynamics").min(0.01).max(100.0),
        avoidance_enabled = Variable::flag("avoidance_enabled", false, "FollowController: apply the avoidance chosen by avoidance"),
        avoidance = Variable::text("avoidance", "vortex", "FollowController's avoidance method when avoidance_enabled: vortex (seed 000's repulsive + vortex field), fuzzy-sections (seed 004's fuzzy law on a DepthSections camera's six image sections: the loop gains a DepthSections unit, wiring/person_following_fuzzy.json, or wiring/person_following_tracked_fuzzy.json with tracker set) or apf (seed 001's repulsion from the rays' points)"),
        blending = Variable::flag("blending", true, "FollowController heuristic: blending"),
        hysteresis = Variable::flag("hysteresis", true, "FollowController heuristic: hysteresis"),
        smoothing = Variable::flag("smoothing", true, "FollowController heuristic: smoothing"),
        saturation = Variable::flag("saturation", true, "FollowController heuristic: saturation"),
        follow_dist = Variable::parameter("follow_dist", Guidance::defaults().follow_dist, "m", "Follow distance (FollowController and the follow-error metric)").min(0.0).max(100.0),
        altitude = Variable::parameter("altitude", Guidance::defaults().altitude, "m", "Desired altitude above the person's ground").min(0.0).max(100.0),
        drone_radius = Variable::parameter("drone_radius", SafetySettings::defaults().body_radius, "m", "Drone radius for the clearance metric").min(0.0).max(10.0),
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
        tracker = Variable::text("tracker", "", "Empty: FollowController flies the drone with seed 000's cascade (wiring/person_following.json). The identifier of a tracking-family FMU (CascadeTracker, GeometricTracker, HierarchicalTracker, PassivityTracker, AsmcTracker, BacksteppingTracker): FollowController guides and that law flies the drone (wiring/person_following_tracked.json)"),
        layout = Variable::text("layout", "+", "Quadrotor and FollowController: the rotor layout, '+' (rotor 1 on the nose, seed 000) or 'x' (rotor 1 front-right); both units get it, so the mixer always matches the plant"),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Quadrotor and FollowController: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise (false: the other way round)"),
        wrench_estimator = Variable::flag("wrench_estimator", false, "The tracker's seed 001 wrench estimator (needs tracker set: FollowController's own cascade has none)"),
        wrench[ports::WRENCH] = ports::external_wrench(),
    }
}

/// The closed loop, once initialized. Its copies (the FMI layer's per-step working copy)
/// reuse their allocations: `clone_from` goes down to the units' stores.
#[derive(Debug, Default)]
pub struct PersonFollowing {
    loop_: Option<(Loop, Taps)>,
}

impl Clone for PersonFollowing {
    fn clone(&self) -> Self {
        Self {
            loop_: self.loop_.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        // field by field: a tuple's own clone_from would clone the loop anew (allocating)
        match (&mut self.loop_, &source.loop_) {
            (Some((the_loop, taps)), Some((from_loop, from_taps))) => {
                the_loop.clone_from(from_loop);
                *taps = *from_taps;
            }
            (to, from) => *to = from.clone(),
        }
    }
}

/// Every sub-model variable the metrics read, resolved by unit instance name when the loop
/// is built (so a step looks nothing up by name).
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
    /// The plant's external-wrench inputs, set from this FMU's before every step.
    wrench: [Tap; ports::WRENCH],
}

/// The units of `wiring/person_following.json` the metrics read.
const DRONE: &str = "Quadrotor";
const PERSON: &str = "PersonTarget";
const SENSORS: &str = "ProximitySensors";
const CONTROLLER: &str = "FollowController";

impl Taps {
    fn resolve(w: &Wiring) -> Result<Self, ModelError> {
        Ok(Self {
            drone: Tap::resolve_all(w, DRONE, ["x", "y", "z", "roll", "pitch", "yaw"])?,
            attitude: Tap::resolve_all(w, DRONE, ["qw", "qx", "qy", "qz"])?,
            person: Tap::resolve_all(w, PERSON, ["x", "y", "yaw"])?,
            arrived: Tap::resolve(w, PERSON, "arrived")?,
            clearance: Tap::resolve(w, SENSORS, "clearance")?,
            rotor_commands: Tap::resolve_all(w, commander(w)?, ROTOR_COMMANDS)?,
            speed_limits: Tap::resolve_all(w, commander(w)?, ["w_min", "w_max"])?,
            avoidance_active: Tap::resolve(w, CONTROLLER, "avoidance_active")?,
            setpoint: Tap::resolve_all(w, CONTROLLER, ["setpoint_x", "setpoint_y"])?,
            barrier: Tap::resolve(w, CONTROLLER, "barrier")?,
            filter_correction: Tap::resolve(w, CONTROLLER, "filter_correction")?,
            blocked: Tap::resolve(w, CONTROLLER, "blocked")?,
            wrench: unlinked(w, Tap::resolve_all(w, DRONE, WRENCH_INPUTS)?)?,
        })
    }
}

/// `taps`, refused when a link drives one of them (the exchange would overwrite what this
/// FMU sets).
fn unlinked<const N: usize>(w: &Wiring, taps: [Tap; N]) -> Result<[Tap; N], ModelError> {
    for tap in &taps {
        if w.links_into(tap.0).iter().any(|l| l.input == tap.1) {
            let name = &w.units[tap.0].variables[tap.1].name;
            return Err(ModelError::Failed(format!(
                "{DRONE}.{name} is driven by a link: PersonFollowing's {name} sets it"
            )));
        }
    }
    Ok(taps)
}

/// The unit whose rotor commands fly the drone: the source of its `rotor_speed_cmd_1`
/// (FollowController, or the tracked loop's Tracker).
fn commander(w: &Wiring) -> Result<&str, ModelError> {
    let missing = || ModelError::Failed(format!("nothing drives {DRONE}.rotor_speed_cmd_1"));
    let drone = w.unit(DRONE).ok_or_else(missing)?;
    let input = w.units[drone]
        .variables
        .iter()
        .position(|v| v.name == ROTOR_COMMANDS[0])
        .ok_or_else(missing)?;
    let link = w
        .links_into(drone)
        .iter()
        .find(|l| l.input == input)
        .ok_or_else(missing)?;
    Ok(&w.names[link.source])
}

/// The plant's inputs this FMU's `force_ext_*` and `torque_ext_*` drive (the same names).
const WRENCH_INPUTS: [&str; ports::WRENCH] = [
    "force_ext_x",
    "force_ext_y",
    "force_ext_z",
    "torque_ext_x",
    "torque_ext_y",
    "torque_ext_z",
];

const ROTOR_COMMANDS: [&str; 4] = [
    "rotor_speed_cmd_1",
    "rotor_speed_cmd_2",
    "rotor_speed_cmd_3",
    "rotor_speed_cmd_4",
];

/// The values a wiring's bindings may name: every PersonFollowing parameter by its name, and
/// the scene's drone start as `drone.x`, `drone.y`, `drone.z` and the yaw quaternion's
/// `drone.qw`, `drone.qz`.
pub fn host_value(store: &Store, scene: &Scene, name: &str) -> Option<Value> {
    let (start, yaw) = (scene.drone.start, scene.drone.yaw);
    let derived = match name {
        "drone.x" => Some(start[0]),
        "drone.y" => Some(start[1]),
        "drone.z" => Some(start[2]),
        "drone.qw" => Some((yaw / 2.0).cos()),
        "drone.qz" => Some((yaw / 2.0).sin()),
        _ => None,
    };
    if let Some(x) = derived {
        return Some(Value::Real(x));
    }
    let table = variable_table();
    let index = table
        .iter()
        .position(|v| v.name == name && v.causality == Causality::Parameter)?;
    Some(store.value(&table, index))
}

/// Builds the composite engine's loop for `wiring_json` with this PersonFollowing store's
/// parameters (and its scene) as the host values, at the store's time. PersonFollowing runs
/// `wiring/person_following.json`; any other wiring over the same host values runs the same
/// way (the two-drone loop in the tests).
pub fn build_loop(wiring_json: &str, store: &Store, context: &Context) -> Result<Loop, ModelError> {
    build_loop_choosing(wiring_json, &[], store, context)
}

/// [`build_loop`] with the units' models of `choices` (see [`resolve_choosing`]): the tracked
/// loop with its tracker chosen.
pub fn build_loop_choosing(
    wiring_json: &str,
    choices: &[ModelChoice],
    store: &Store,
    context: &Context,
) -> Result<Loop, ModelError> {
    let wiring = resolve_choosing(wiring_json, choices, by_identifier).map_err(ModelError::Failed)?;
    let scene = load_scene(&store.strings[V::scene.i()], context)?.scene;
    Loop::build(
        Arc::new(wiring),
        store.time(),
        &|name| host_value(store, &scene, name),
        context,
    )
}

impl Model for PersonFollowing {
    const IDENTIFIER: &'static str = "PersonFollowing";
    const DESCRIPTION: &'static str = "The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController, a tracking-family law when tracker is set, and a DepthSections camera when avoidance is fuzzy-sections) in one Co-Simulation FMU, with the metrics as outputs";
    const DIFFERENTIABLE: bool = false;
    const MODEL_EXCHANGE: bool = false;
    const SERIALIZABLE: bool = false;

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

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_layout(&store.strings[V::layout.i()])?;
        let avoidance = &store.strings[V::avoidance.i()];
        if AvoidanceMethod::parse(avoidance).is_none() {
            return Err(ModelError::InvalidValue {
                name: "avoidance",
                value: format!("{avoidance:?}"),
                reason: format!("must be one of {:?}", AvoidanceMethod::NAMES),
            });
        }
        let tracker = &store.strings[V::tracker.i()];
        if tracker.is_empty() && store.booleans[V::wrench_estimator.i()] {
            return Err(ModelError::InvalidValue {
                name: "wrench_estimator",
                value: "true".to_owned(),
                reason: "needs a tracker (FollowController's own cascade has no estimator): set tracker to a tracking-family FMU".to_owned(),
            });
        }
        if tracker.is_empty() || (tracker.ends_with("Tracker") && by_identifier(tracker).is_some()) {
            return Ok(());
        }
        let members: Vec<_> = registry()
            .iter()
            .map(|m| m.identifier)
            .filter(|m| m.ends_with("Tracker"))
            .collect();
        Err(ModelError::InvalidValue {
            name: "tracker",
            value: format!("{tracker:?}"),
            reason: format!("must be empty or a tracking-family FMU: {}", members.join(", ")),
        })
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        let tracker = &store.strings[V::tracker.i()];
        let tracked = [(TRACKER_UNIT, tracker.as_str())];
        let fuzzy = store.booleans[V::avoidance_enabled.i()]
            && AvoidanceMethod::parse(&store.strings[V::avoidance.i()]) == Some(AvoidanceMethod::FuzzySections);
        let (wiring, choices): (&str, &[ModelChoice]) = match (tracker.is_empty(), fuzzy) {
            (true, false) => (WIRING_JSON, &[]),
            (true, true) => (FUZZY_WIRING_JSON, &[]),
            (false, false) => (TRACKED_WIRING_JSON, &tracked),
            (false, true) => (TRACKED_FUZZY_WIRING_JSON, &tracked),
        };
        let the_loop = build_loop_choosing(wiring, choices, store, context)?;
        let taps = Taps::resolve(the_loop.wiring())?;
        store.reals[V::min_clearance.i()] = f64::MAX;
        store.reals[V::min_barrier.i()] = f64::MAX;
        store.reals[V::last_avoidance_time.i()] = -1.0;
        let now = store.time();
        record(&the_loop, &taps, store, 0.0, now);
        self.loop_ = Some((the_loop, taps));
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn co_simulation(&self, _store: &Store) -> CoSim {
        CoSim::Composite(CompositeStep::of::<Self>())
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        vec![defaults.clone()]
    }
}

impl Composite for PersonFollowing {
    fn step(&mut self, store: &mut Store, h: f64) -> Result<(), ModelError> {
        let Some((the_loop, taps)) = self.loop_.as_mut() else {
            return Err(ModelError::Failed("PersonFollowing is not initialized".to_owned()));
        };
        let start = store.time();
        // the external wrench holds over the communication step (a zero-order hold)
        for (k, tap) in taps.wrench.iter().enumerate() {
            tap.set_real(the_loop, store.reals[V::wrench.i() + k]);
        }
        the_loop.advance(start, h, &mut Metrics { taps, store })
    }
}

/// The metrics, accumulated into the PersonFollowing store after every exchange.
struct Metrics<'a> {
    taps: &'a Taps,
    store: &'a mut Store,
}

impl Observer for Metrics<'_> {
    fn exchanged(&mut self, l: &Loop, dt: f64, time: f64) {
        let was_active = self.store.booleans[V::avoidance_active.i()];
        record(l, self.taps, self.store, dt, time);
        if self.store.booleans[V::avoidance_active.i()] != was_active {
            self.store.reals[V::avoidance_switches.i()] += 1.0;
        }
    }
}

/// Copies the units' outputs into the store and accumulates the metrics over `dt`.
fn record(l: &Loop, t: &Taps, store: &mut Store, dt: f64, now: f64) {
    {
        let r = &mut store.reals;
        let [x, y, z, roll, pitch, yaw] = t.drone.map(|tap| tap.real(l));
        let [px, py, person_yaw] = t.person.map(|tap| tap.real(l));
        r[V::x.i()] = x;
        r[V::y.i()] = y;
        r[V::z.i()] = z;
        r[V::roll.i()] = roll;
        r[V::pitch.i()] = pitch;
        r[V::yaw.i()] = yaw;
        let norm = t
            .attitude
            .map(|tap| tap.real(l))
            .iter()
            .map(|c| c * c)
            .sum::<f64>()
            .sqrt();
        r[V::attitude_norm_error.i()] = (norm - 1.0).abs();
        r[V::person_x.i()] = px;
        r[V::person_y.i()] = py;
        r[V::person_yaw.i()] = person_yaw;
        r[V::follow_error.i()] = ((x - px).hypot(y - py) - r[V::follow_dist.i()]).abs();
        let clearance = t.clearance.real(l) - r[V::drone_radius.i()];
        r[V::clearance.i()] = clearance;
        r[V::min_clearance.i()] = r[V::min_clearance.i()].min(clearance);
        if clearance < r[V::clearance_threshold.i()] {
            r[V::time_below_threshold.i()] += dt;
        }
        store.booleans[V::collision.i()] |= clearance < 0.0;
        let [w_min, w_max] = t.speed_limits.map(|tap| tap.real(l));
        let saturated = t.rotor_commands.iter().any(|&tap| {
            let w = tap.real(l);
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
        if t.avoidance_active.flag(l) {
            r[V::last_avoidance_time.i()] = now;
        }
        let [sx, sy] = t.setpoint.map(|tap| tap.real(l));
        r[V::setpoint_x.i()] = sx;
        r[V::setpoint_y.i()] = sy;
        r[V::setpoint_error.i()] = (x - sx).hypot(y - sy);
        let barrier = t.barrier.real(l);
        r[V::barrier.i()] = barrier;
        r[V::min_barrier.i()] = r[V::min_barrier.i()].min(barrier);
        let correction = t.filter_correction.real(l);
        r[V::filter_correction.i()] = correction;
        if correction > 0.01 {
            r[V::filter_active_time.i()] += dt;
        }
        let blocked = t.blocked.flag(l);
        if blocked {
            r[V::blocked_time.i()] += dt;
        }
        store.booleans[V::blocked.i()] = blocked;
        store.booleans[V::avoidance_active.i()] = t.avoidance_active.flag(l);
        store.booleans[V::arrived.i()] = t.arrived.flag(l);
    }
}
