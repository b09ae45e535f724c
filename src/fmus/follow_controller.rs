//! The `FollowController` FMU: safe following (trail setpoint, obstacle memory, safety filter,
//! blocked state) around seed 000's cascade, with seed 000's field and rigid setpoint
//! selectable. Laws: [`crate::control`]; this file maps the variables.
//!
//! Time: in Co-Simulation it samples every `sample_period` with its inputs held, runs the
//! discrete update at each sample (hysteresis and rho, the memory, the trail, the blocked state)
//! and steps its continuous states (altitude integral, smoothed force) by forward Euler at the
//! period, which is exactly the seed's discrete smoothing with a = period / time constant. Model
//! Exchange exposes the same states and derivatives; the discrete update runs at a time event
//! every `sample_period` and at the hysteresis events of `switching_function`.
//!
//! A non-finite input is refused when it is set (Error, logged, nothing changes): the
//! controller keeps the last good input, so its command stays the last good command.

use std::any::Any;

use super::follow_state;
use super::ports::{self, PersonSlots, RaySlots, Role, VehicleSlots};
use super::section_ports::{SECTION_INPUTS, SectionSlots, section_inputs};
use super::tracking_ports;
use crate::control::airframe_model::AirframeModel;
use crate::control::avoidance_method::{AvoidanceGains, AvoidanceMethod};
use crate::control::blocked::BlockedState;
use crate::control::cascade::{Cascade, CascadeGains};
use crate::control::follow::{
    AsKnown, Discrete, FieldParams, Heuristics, Inputs, Known, Mode, Options, Output, Params, SetpointMode, evaluate,
    next_discrete_state,
};
use crate::control::follow_params::{DiscreteParams, Guidance, SafetySettings, YawScan, trail_spacing};
use crate::math::attitude::{attitude_input, zero_attitude_warning};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::layout::RotorLayout;
use crate::variable_table;

variable_table! {
    pub enum V {
        guidance[Guidance::ROWS] = Guidance::rows(),
        gains[CascadeGains::ROWS] = CascadeGains::rows(),
        field[FieldParams::ROWS] = FieldParams::rows(),
        airframe[AirframeModel::ROWS] = AirframeModel::rows(),
        safety_filter = Variable::flag("safety_filter", true, "Safety filter on the commanded horizontal acceleration: keeps every remembered obstacle point (the memory takes every detected one at each sample) beyond body_radius + safety_margin (exponential CBF, exact projection)"),
        setpoint_mode = Variable::text("setpoint_mode", "trail", "Setpoint: trail (follow_dist of path length behind the person along the trail they walked) or behind (seed 000's rigid point behind the person along the heading)"),
        settings[SafetySettings::ROWS] = SafetySettings::rows(),
        scan[YawScan::ROWS] = YawScan::rows(),
        avoidance_enabled = Variable::flag("avoidance_enabled", false, "Apply the avoidance chosen by avoidance (off by default: with the safety filter the trail already goes round obstacles; vortex on with safety_filter off and setpoint_mode behind is seed 000's method)"),
        avoidance = Variable::text("avoidance", "vortex", "Avoidance method when avoidance_enabled: vortex (seed 000's repulsive + vortex reference shift), fuzzy-sections (seed 004's fuzzy roll / pitch / thrust corrections from DepthSections' six image sections: wire min_depth_*, occupied_*, camera_azimuth) or apf (seed 001's Khatib repulsion from the rays' detected points, a velocity command); every method acts ahead of the safety filter"),
        avoidance_gains[AvoidanceGains::ROWS] = AvoidanceGains::rows(),
        blending = Variable::flag("blending", true, "Heuristic: blend the field in with the cubic weight w(d_min)"),
        hysteresis = Variable::flag("hysteresis", true, "Heuristic: switch avoidance on below d_on and off above d_off (off: on whenever d_min < d_on)"),
        smoothing = Variable::flag("smoothing", true, "Heuristic: low-pass the field (exponential smoothing)"),
        saturation = Variable::flag("saturation", true, "Heuristic: bound the field by f_max"),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::From("Quadrotor")),
        person[ports::PERSON] = ports::person("PersonTarget"),
        returns[ports::RAY_RETURNS] = ports::ray_returns(Role::From("ProximitySensors")),
        sections[SECTION_INPUTS] = section_inputs(),
        d_min = Variable::input("d_min", 5.0, "m", "Nearest detection over the eight rays (ProximitySensors.d_min); with no return on any ray feed the sensors' max_range (any value >= d_off means nothing near); finite, as every input"),
        altitude_integral = Variable::local_state("altitude_integral", 0.0, "m.s", "State: integral of the altitude error"),
        force_x = Variable::local_state("force_x", 0.0, "m", "State: smoothed avoidance reference shift, x"),
        force_y = Variable::local_state("force_y", 0.0, "m", "State: smoothed avoidance reference shift, y"),
        climb = Variable::local_state("climb", 0.0, "m", "State: avoidance = fuzzy-sections: how far the altitude reference has risen above the follow altitude (rises at fuzzy_climb_rate while the manoeuvre climbs, released with fuzzy_climb_release)"),
        der_altitude_integral = Variable::derivative("der(altitude_integral)", V::altitude_integral.i(), "m", "Altitude error (anti-windup applied)"),
        der_force_x = Variable::derivative("der(force_x)", V::force_x.i(), "m/s", "Rate of the smoothed force, x"),
        der_force_y = Variable::derivative("der(force_y)", V::force_y.i(), "m/s", "Rate of the smoothed force, y"),
        der_climb = Variable::derivative("der(climb)", V::climb.i(), "m/s", "Rate of the climb"),
        rotor_commands[ports::ROTORS] = ports::rotor_command_outputs(),
        setpoint_x = Variable::output("setpoint_x", "m", "Virtual setpoint x"),
        setpoint_y = Variable::output("setpoint_y", "m", "Virtual setpoint y"),
        setpoint_z = Variable::output("setpoint_z", "m", "Virtual setpoint z"),
        roll_des = Variable::output("roll_des", "rad", "Desired roll").display("deg"),
        pitch_des = Variable::output("pitch_des", "rad", "Desired pitch").display("deg"),
        yaw_des = Variable::output("yaw_des", "rad", "Desired yaw (the person's heading)").display("deg"),
        thrust_cmd = Variable::output("thrust_cmd", "N", "Collective thrust command"),
        torque_x = Variable::output("torque_x", "N.m", "Roll torque command"),
        torque_y = Variable::output("torque_y", "N.m", "Pitch torque command"),
        torque_z = Variable::output("torque_z", "N.m", "Yaw torque command"),
        f_rep_x = Variable::output("f_rep_x", "m", "Raw repulsive component, x"),
        f_rep_y = Variable::output("f_rep_y", "m", "Raw repulsive component, y"),
        f_vor_x = Variable::output("f_vor_x", "m", "Raw vortex component, x"),
        f_vor_y = Variable::output("f_vor_y", "m", "Raw vortex component, y"),
        force_applied_x = Variable::output("force_applied_x", "m", "Avoidance shift applied to the reference, x (after blending, smoothing, saturation)"),
        force_applied_y = Variable::output("force_applied_y", "m", "Avoidance shift applied to the reference, y"),
        blend_weight = Variable::output("blend_weight", "1", "Blend weight w"),
        error_x = Variable::output("error_x", "m", "Tracking error to the setpoint, x"),
        error_y = Variable::output("error_y", "m", "Tracking error to the setpoint, y"),
        error_z = Variable::output("error_z", "m", "Tracking error to the setpoint, z"),
        barrier = Variable::output("barrier", "m", "Safety barrier h: the smallest distance from the vehicle center to a remembered obstacle point, less body_radius + safety_margin (d_min less that while the memory is empty)"),
        filter_correction = Variable::output("filter_correction", "m/s2", "Change the safety filter made to the commanded horizontal acceleration (0 with the filter off or inactive)"),
        accel_cmd_x = Variable::output("accel_cmd_x", "m/s2", "Commanded horizontal acceleration after the safety filter, world x"),
        accel_cmd_y = Variable::output("accel_cmd_y", "m/s2", "Commanded horizontal acceleration after the safety filter, world y"),
        avoidance_accel_x = Variable::output("avoidance_accel_x", "m/s2", "What the fuzzy-sections or apf avoidance added to the commanded acceleration ahead of the safety filter, world x (0 with vortex, whose effect is force_applied, or with avoidance off)"),
        avoidance_accel_y = Variable::output("avoidance_accel_y", "m/s2", "What the fuzzy-sections or apf avoidance added ahead of the safety filter, world y"),
        avoidance_accel_z = Variable::output("avoidance_accel_z", "m/s2", "avoidance = fuzzy-sections: the climb k_T / m (seed 004 eq. 20, fuzzy_thrust_fraction g) added to the altitude loop's thrust (its integral holds meanwhile); 0 otherwise"),
        fuzzy_manoeuvre = Variable::output("fuzzy_manoeuvre", "1", "avoidance = fuzzy-sections: seed 004's manoeuvre from the sections: 0 V free, 1 roll, 2 climb and roll, 3 climb (II free), 4 climb straight up (nothing free); negative when rolling left; 0 otherwise"),
        guided[tracking_ports::REFERENCE] = tracking_ports::reference_outputs(GUIDED),
        blocked = Variable::flag_output("blocked", "The trail ahead leads through a gap narrower than 2 (body_radius + safety_margin), or the filter held the drone without progress for stall_time: the drone holds its position; changed at samples (CS) and time events (ME)"),
        memory_count = Variable::discrete_counter("memory_count", "Obstacle memory: the number of live points (memory_1 .. memory_count)"),
        trail_head = Variable::discrete_counter("trail_head", "Trail: the ring slot of the newest crumb (0-based: trail_{head+1})"),
        trail_count = Variable::discrete_counter("trail_count", "Trail: the number of crumbs laid"),
        hold_x = Variable::discrete_local("hold_x", "m", "Blocked: where the drone holds, world x"),
        hold_y = Variable::discrete_local("hold_y", "m", "Blocked: where the drone holds, world y"),
        stall_timer = Variable::discrete_local("stall_timer", "s", "Blocked: how long the stall condition has held"),
        blocked_timer = Variable::discrete_local("blocked_timer", "s", "Blocked: how long the drone has been blocked"),
        update_time = Variable::discrete_local("update_time", "s", "Time of the last discrete update"),
        avoidance_active = Variable::flag_output("avoidance_active", "Avoidance mode (hysteresis state), changed at samples (CS) and events (ME)"),
        rho = Variable::discrete_local("rho", "1", "Vortex direction: +1 counter-clockwise, -1 clockwise, chosen when avoidance engages"),
        switching_function = Variable::local("switching_function", "m", "Event indicator of the hysteresis: d_min - d_off while active, d_min - d_on otherwise"),
        layout = Variable::text("layout", "+", "Rotor layout of the mixer: '+' (rotor 1 on the nose, seed 000) or 'x' (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant's"),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant's"),
    }
    then follow_state::rows()
}

/// What the guidance outputs say: the reference a tracking-family FMU flies in place of the
/// cascade (docs/tracking-family.md, "FollowController as guidance").
const GUIDED: &str = ". Guidance for a tracking-family FMU: horizontally the vehicle's own position and velocity with the safety-filtered acceleration as feed-forward (so the law's horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint's altitude; the heading and its rate as the cascade's";

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());
const PERSON: PersonSlots = PersonSlots(V::person.i());
const RETURNS: RaySlots = RaySlots(V::returns.i());
const SECTIONS: SectionSlots = SectionSlots(V::sections.i());

/// The controller model; its state lives in the store.
#[derive(Clone, Debug, Default)]
pub struct FollowController;

fn params<T: Real>(store: &Store, v: &[T]) -> Params<T> {
    let cascade = Cascade {
        gains: CascadeGains::read(v, V::gains.i()),
        airframe: AirframeModel::read(v, V::airframe.i()),
    };
    let sets = (
        Guidance::read(v, V::guidance.i()),
        YawScan::read(v, V::scan.i()),
        FieldParams::read(v, V::field.i()),
        AvoidanceGains::read(v, V::avoidance_gains.i()),
    );
    Params::new(
        sets,
        cascade,
        &SafetySettings::read(v, V::settings.i()),
        rotor_layout(store),
    )
}

fn rotor_layout(store: &Store) -> RotorLayout {
    RotorLayout::from_parameters(&store.strings[V::layout.i()], store.booleans[V::rotor_1_clockwise.i()])
}

/// The avoidance method the `avoidance` parameter names (vortex when it names none:
/// `check_parameters` refuses that before any evaluation).
fn method(store: &Store) -> AvoidanceMethod {
    AvoidanceMethod::parse(&store.strings[V::avoidance.i()]).unwrap_or(AvoidanceMethod::Vortex)
}

fn options(store: &Store) -> Options {
    let enabled = store.booleans[V::avoidance_enabled.i()];
    Options {
        heuristics: heuristics(store),
        avoidance: enabled.then(|| method(store)),
        safety_filter: store.booleans[V::safety_filter.i()],
        setpoint: if store.strings[V::setpoint_mode.i()] == "behind" {
            SetpointMode::Behind
        } else {
            SetpointMode::Trail
        },
    }
}

fn discrete_params(store: &Store) -> DiscreteParams {
    let follow_dist = Guidance::read(&store.reals, V::guidance.i()).follow_dist;
    DiscreteParams::new(&SafetySettings::read(&store.reals, V::settings.i()), follow_dist)
}

/// The discrete state; `reals` is the real-valued slots (the store's own are taken while the
/// equations run).
fn discrete<T: Real>(store: &Store, reals: &[T]) -> Discrete {
    let count = |slot: V| usize::try_from(store.integers[slot.i()]).unwrap_or(0);
    let r = |slot: V| reals[slot.i()].re();
    let (memory_count, trail_count) = (count(V::memory_count), count(V::trail_count));
    Discrete {
        mode: Mode {
            active: store.booleans[V::avoidance_active.i()],
            rho: r(V::rho),
        },
        memory: follow_state::memory(reals, V::COUNT, memory_count),
        memory_count,
        trail: follow_state::trail(reals, V::COUNT),
        trail_head: count(V::trail_head),
        trail_count,
        blocked: BlockedState {
            blocked: store.booleans[V::blocked.i()],
            hold: [r(V::hold_x), r(V::hold_y)],
            stall_time: r(V::stall_timer),
            blocked_time: r(V::blocked_timer),
        },
        updated: r(V::update_time),
    }
}

/// Evaluates `f` on the discrete state as the equations read it: borrowed from the generated
/// rows of `reals` when they are the f64 slots (no copy of the memory and the trail), otherwise
/// (dual numbers) from a [`Discrete`] read from them.
fn with_known<T: Real, R>(store: &Store, reals: &[T], f: impl FnOnce(&Known<'_>) -> R) -> R {
    let count = |slot: V| usize::try_from(store.integers[slot.i()]).unwrap_or(0);
    let r = |slot: V| reals[slot.i()].re();
    let rows = reals
        .get(V::COUNT..V::COUNT + follow_state::ROWS)
        .and_then(|rows| <&[T; follow_state::ROWS]>::try_from(rows).ok())
        .and_then(|rows| (rows as &dyn Any).downcast_ref::<[f64; follow_state::ROWS]>());
    let view = rows.map(|rows| {
        follow_state::view(
            rows,
            count(V::memory_count),
            count(V::trail_head),
            count(V::trail_count),
        )
    });
    match view {
        Some((memory, trail)) => f(&Known {
            mode: Mode {
                active: store.booleans[V::avoidance_active.i()],
                rho: r(V::rho),
            },
            blocked: BlockedState {
                blocked: store.booleans[V::blocked.i()],
                hold: [r(V::hold_x), r(V::hold_y)],
                stall_time: r(V::stall_timer),
                blocked_time: r(V::blocked_timer),
            },
            trail,
            memory,
        }),
        None => f(&discrete(store, reals).known()),
    }
}

fn store_discrete(store: &mut Store, d: &Discrete) {
    let to_int = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
    store.booleans[V::avoidance_active.i()] = d.mode.active;
    store.integers[V::memory_count.i()] = to_int(d.memory_count);
    store.integers[V::trail_head.i()] = to_int(d.trail_head);
    store.integers[V::trail_count.i()] = to_int(d.trail_count);
    store.booleans[V::blocked.i()] = d.blocked.blocked;
    let r = &mut store.reals;
    r[V::rho.i()] = d.mode.rho;
    r[V::hold_x.i()] = d.blocked.hold[0];
    r[V::hold_y.i()] = d.blocked.hold[1];
    r[V::stall_timer.i()] = d.blocked.stall_time;
    r[V::blocked_timer.i()] = d.blocked.blocked_time;
    r[V::update_time.i()] = d.updated;
    follow_state::write(r, V::COUNT, d);
}

fn heuristics(store: &Store) -> Heuristics {
    let b = |slot: V| store.booleans[slot.i()];
    Heuristics {
        avoidance: b(V::avoidance_enabled) && method(store) == AvoidanceMethod::Vortex,
        blending: b(V::blending),
        hysteresis: b(V::hysteresis),
        smoothing: b(V::smoothing),
        saturation: b(V::saturation),
    }
}

fn inputs<T: Real>(store: &Store, v: &[T]) -> Inputs<T> {
    Inputs {
        time: v[0],
        position: VEHICLE.position(v),
        velocity: VEHICLE.velocity(v),
        attitude: {
            let [w, x, y, z] = VEHICLE.quaternion(v);
            attitude_input(w, x, y, z)
        },
        rates: VEHICLE.rates(v),
        person: PERSON.position(v),
        person_velocity: PERSON.velocity(v),
        person_yaw: PERSON.yaw(v),
        person_yaw_rate: PERSON.yaw_rate(v),
        hits: RETURNS.points(v),
        hit: RETURNS.flags(&store.booleans),
        d_min: v[V::d_min.i()],
        sections: SECTIONS.read(v),
        climb: v[V::climb.i()],
    }
}

/// The discrete update in place (see [`next_discrete_state`]), returning the evaluation its
/// blocked logic made when it is the evaluation at the updated state, with the new mode.
fn update(store: &mut Store) -> Option<(Output<f64>, Mode)> {
    let r = &store.reals;
    let (p, o, x) = (params(store, r), options(store), inputs(store, r));
    let mut d = discrete(store, r);
    let reused = next_discrete_state(
        &p,
        &o,
        &discrete_params(store),
        &x,
        r[V::altitude_integral.i()],
        [r[V::force_x.i()], r[V::force_y.i()]],
        &mut d,
        store.time(),
    );
    store_discrete(store, &d);
    reused.map(|out| (out, d.mode))
}

/// Writes the controller's outputs, the derivatives of its continuous states and its event
/// indicator from one evaluation `out` of the inputs `x` in mode `m`.
fn write_outputs<T: Real>(v: &mut [T], out: &Output<T>, p: &Params<T>, o: &Options, x: &Inputs<T>, m: Mode) {
    let h = o.heuristics;
    v[V::rotor_commands.i()..][..ports::ROTORS].copy_from_slice(&out.rotor_speeds);
    let write = |v: &mut [T], pairs: &[(V, T)]| pairs.iter().for_each(|(slot, value)| v[slot.i()] = *value);
    write(
        v,
        &[
            (V::setpoint_x, out.setpoint.x),
            (V::setpoint_y, out.setpoint.y),
            (V::setpoint_z, out.setpoint.z),
            (V::roll_des, out.roll_des),
            (V::pitch_des, out.pitch_des),
            (V::yaw_des, out.yaw_des),
            (V::thrust_cmd, out.thrust),
            (V::torque_x, out.torque.x),
            (V::torque_y, out.torque.y),
            (V::torque_z, out.torque.z),
            (V::f_rep_x, out.f_rep[0]),
            (V::f_rep_y, out.f_rep[1]),
            (V::f_vor_x, out.f_vor[0]),
            (V::f_vor_y, out.f_vor[1]),
            (V::force_applied_x, out.applied_force[0]),
            (V::force_applied_y, out.applied_force[1]),
            (V::blend_weight, out.weight),
            (V::error_x, out.error.x),
            (V::error_y, out.error.y),
            (V::error_z, out.error.z),
            (V::der_altitude_integral, out.integral_rate),
            (V::der_force_x, out.force_rate[0]),
            (V::der_force_y, out.force_rate[1]),
            (V::der_climb, out.climb_rate),
            (V::barrier, out.barrier),
            (V::filter_correction, out.filter_correction),
            (V::accel_cmd_x, out.acceleration[0]),
            (V::accel_cmd_y, out.acceleration[1]),
            (V::avoidance_accel_x, out.avoidance_acceleration.x),
            (V::avoidance_accel_y, out.avoidance_acceleration.y),
            (V::avoidance_accel_z, out.avoidance_acceleration.z),
            (
                V::fuzzy_manoeuvre,
                T::from(crate::control::section_avoidance::manoeuvre_code(out.manoeuvre)),
            ),
        ],
    );
    let guided = V::guided.i();
    let zero = T::zero();
    v[guided..][..tracking_ports::REFERENCE].copy_from_slice(&[
        x.position.x,
        x.position.y,
        out.setpoint.z,
        x.velocity.x,
        x.velocity.y,
        zero,
        out.acceleration[0],
        out.acceleration[1],
        out.avoidance_acceleration.z,
        zero,
        zero,
        zero,
        out.yaw_des,
        out.yaw_rate,
    ]);
    // the hysteresis' event indicator: d_min - d_off while active, d_min - d_on otherwise
    let threshold = if m.active && h.hysteresis {
        p.field.d_off
    } else {
        p.field.d_on
    };
    v[V::switching_function.i()] = if h.avoidance { x.d_min - threshold } else { T::one() };
}

impl Model for FollowController {
    const IDENTIFIER: &'static str = "FollowController";
    const DESCRIPTION: &'static str = "Safe person following: setpoint on the person's trail, a safety filter (exponential CBF on remembered range points) on the commanded acceleration, a blocked state; seed 000's cascade (altitude PID, position PD, attitude PD, yaw PD, priority mixer); an avoidance method ahead of the filter (seed 000's repulsive + vortex field, seed 004's fuzzy law on DepthSections' image sections, or seed 001's APF repulsion on the rays' points) and seed 000's rigid setpoint selectable";

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 2e-3,
        }
    }

    fn new() -> Self {
        Self
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_layout(&store.strings[V::layout.i()])?;
        let mode = &store.strings[V::setpoint_mode.i()];
        let avoidance = &store.strings[V::avoidance.i()];
        if AvoidanceMethod::parse(avoidance).is_none() {
            return Err(ModelError::InvalidValue {
                name: "avoidance",
                value: format!("{avoidance:?}"),
                reason: format!("must be one of {:?}", AvoidanceMethod::NAMES),
            });
        }
        if mode != "trail" && mode != "behind" {
            return Err(ModelError::InvalidValue {
                name: "setpoint_mode",
                value: format!("{mode:?}"),
                reason: "must be \"trail\" or \"behind\"".to_owned(),
            });
        }
        let r = &store.reals;
        let (field, airframe) = (
            FieldParams::read(r, V::field.i()),
            AirframeModel::read(r, V::airframe.i()),
        );
        if field.d_off <= field.d_on {
            return Err(ModelError::invalid(
                "d_off",
                field.d_off,
                format!("must exceed d_on = {:?}", field.d_on),
            ));
        }
        if field.d_influence <= field.d_full {
            return Err(ModelError::invalid(
                "d_influence",
                field.d_influence,
                format!("must exceed d_full = {:?}", field.d_full),
            ));
        }
        airframe.check()
    }

    fn initialize(&mut self, store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        store_discrete(store, &Discrete::new(store.time()));
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let p = params(store, v);
        let o = options(store);
        let x = inputs(store, v);
        let settings = SafetySettings::read(v, V::settings.i());
        let spacing = trail_spacing(settings.trail_spacing.re(), p.guidance.follow_dist.re());
        let (integral, smoothed) = (v[V::altitude_integral.i()], [v[V::force_x.i()], v[V::force_y.i()]]);
        let (out, m) = with_known(store, v, |d| {
            (evaluate(&p, &o, &x, integral, smoothed, d, spacing), d.mode)
        });
        write_outputs(v, &out, &p, &o, &x, m);
    }

    fn update_discrete_states(&self, store: &mut Store) {
        update(store);
    }

    /// A CS sample: the discrete update, whose blocked logic evaluates the controller at the
    /// new memory, trail and mode; when that evaluation is the one at the updated state (see
    /// [`next_discrete_state`]) its outputs are written, otherwise the equations run again.
    /// Either way the store ends as the default's update + equations leave it.
    fn sample(&self, store: &mut Store) {
        let reused = update(store);
        let mut reals = std::mem::take(&mut store.reals);
        match reused {
            Some((out, mode)) => {
                let (p, x) = (params(store, &reals), inputs(store, &reals));
                write_outputs(&mut reals, &out, &p, &options(store), &x, mode);
            }
            None => self.equations(store, &mut reals),
        }
        store.reals = reals;
    }

    fn next_event_time(&self, store: &Store) -> Option<f64> {
        // Model Exchange: the discrete update (memory, trail, blocked) at every sample tick
        let period = FieldParams::read(&store.reals, V::field.i()).sample_period;
        super::next_sample(store.time(), period)
    }

    fn event_indicators() -> Vec<usize> {
        vec![V::switching_function.i()]
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        zero_attitude_warning(w, x, y, z)
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        for (slot, name) in [
            (V::memory_count, "memory_count"),
            (V::trail_head, "trail_head"),
            (V::trail_count, "trail_count"),
        ] {
            let n = store.integers[slot.i()];
            if n < 0 {
                return Err(ModelError::Failed(format!("{name} = {n} cannot be negative")));
            }
        }
        match discrete(store, &store.reals).inconsistency(store.time()) {
            Some(reason) => Err(ModelError::Failed(reason)),
            None => Ok(()),
        }
    }

    fn symmetric_knowns() -> Vec<Vec<usize>> {
        // the eight rays' hit points enter the same memory and filter: x and y alike, z alike
        let planar = (0..8)
            .flat_map(|k| [RETURNS.point(k)[0], RETURNS.point(k)[1]])
            .collect();
        let heights = (0..8).map(|k| RETURNS.point(k)[2]).collect();
        let flags = (0..8).map(|k| RETURNS.flag(k)).collect();
        vec![planar, heights, flags]
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one priority mixer computes all four commands from the same thrust and torques
        vec![(0..ports::ROTORS).map(|k| V::rotor_commands.i() + k).collect()]
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(FieldParams::read(&store.reals, V::field.i()).sample_period)
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // hover near the person with an obstacle point in range and avoidance on, so the
        // field's dependencies show; a tilted, turning state for the attitude terms; every
        // avoidance method in turn (k % 3), the fuzzy points with sections whose perturbation
        // changes the manoeuvre (see `fuzzy_sections_probe`)
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0005);
        (0..9)
            .map(|k| {
                let mut s = defaults.clone();
                super::vary_rotor_layout(&mut s, V::layout.i(), V::rotor_1_clockwise.i(), k);
                let q = crate::math::attitude::quaternion_from_euler(
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-1.0, 1.0),
                );
                for (i, value) in VEHICLE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[i] = value;
                }
                let (vehicle, person) = (V::vehicle.i(), V::person.i());
                for i in [0, 1, 3, 4, 5, 10, 11, 12]
                    .map(|k| vehicle + k)
                    .into_iter()
                    .chain([PersonSlots::VX, PersonSlots::VX + 1, PersonSlots::YAW_RATE].map(|k| person + k))
                    .chain([V::force_x.i(), V::force_y.i()])
                {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                s.reals[vehicle + VehicleSlots::Z] = rng.uniform(1.2, 1.8);
                s.reals[person + PersonSlots::YAW] = rng.uniform(-1.0, 1.0);
                s.reals[V::altitude_integral.i()] = rng.uniform(-0.2, 0.2);
                s.reals[V::climb.i()] = rng.uniform(0.0, 0.5);
                s.booleans[V::avoidance_active.i()] = true;
                s.reals[V::rho.i()] = 1.0;
                let position = VEHICLE.position(&s.reals);
                for k in 0..8 {
                    s.booleans[RETURNS.flag(k)] = true;
                    let angle = k as f64 * std::f64::consts::FRAC_PI_4;
                    let range = rng.uniform(1.0, 2.0);
                    let [x, y, z] = RETURNS.point(k);
                    s.reals[x] = position.x + range * angle.cos();
                    s.reals[y] = position.y + range * angle.sin();
                    s.reals[z] = position.z;
                }
                s.reals[V::d_min.i()] = rng.uniform(1.0, 1.6);
                let method = AvoidanceMethod::NAMES[k % 3];
                s.set_string(V::avoidance.i(), method.to_owned());
                s.booleans[V::avoidance_enabled.i()] = k % 3 != 0 || k == 3;
                if k % 3 == 1 {
                    fuzzy_sections_probe(&mut s, k / 3);
                    s.reals[SECTIONS.0 + 12] = rng.uniform(-1.0, 1.0);
                }
                s
            })
            .collect()
    }
}

/// Sections at which each input decides (I .. VI, min depth then occupied): `case` 0 a tie of
/// free IV and VI that the min depths break (a roll, its size on the surface of V), 1 only II
/// free (a climb: I, III, IV, VI and V each change it when freed, II when closed), 2 a tie of
/// free I and III that the min depths break (a climb and roll).
fn fuzzy_sections_probe(s: &mut Store, case: usize) {
    let (min_depth, occupied) = match case {
        0 => ([6.0, 6.0, 6.0, 5.0, 2.0, 6.5], [0.5, 0.5, 0.5, 0.0, 0.45, 0.0]),
        1 => ([2.0; 6], [0.4, 0.02, 0.6, 0.5, 0.5, 0.5]),
        _ => ([4.0, 3.0, 5.0, 2.0, 2.0, 2.0], [0.0, 0.5, 0.0, 0.5, 0.5, 0.5]),
    };
    for k in 0..6 {
        s.reals[SECTIONS.0 + k] = min_depth[k];
        s.reals[SECTIONS.0 + 6 + k] = occupied[k];
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The sample hook leaves the store, bit for bit, as the update and the equations do, at
    /// every sample of tests/allocations.rs's clutter: the drone at (-0.8, 0) behind the
    /// person, six rays reporting a new point 1 to 4 m away each sample (the memory fills and
    /// the filter acts), and
    /// - a 0.6 m door (posts at (-0.4, +-0.3)) ahead: the drone blocks at the first sample (a
    ///   switch, whose update's evaluation is not reused) and stays blocked;
    /// - no door, the person walking east at 2 m/s: the drone stays unblocked and the trail's
    ///   ring wraps;
    /// - the same from a restored trail whose live crumbs are not its first slots (head 100,
    ///   count 50, which `check_discrete_states` admits).
    ///
    /// In each, most samples reuse the update's evaluation.
    #[test]
    fn a_sample_ends_as_the_update_and_the_equations_leave_the_store() {
        for (door, ring) in [(true, None), (false, None), (false, Some((100, 50)))] {
            let run = sample_in_clutter(door, ring);
            assert!(run.reused > 2000, "{run:?}: few samples reused the update's evaluation");
            if door {
                assert!(
                    run.blocked_at_end && run.switches > 0,
                    "{run:?}: the drone never blocked"
                );
            } else {
                assert!(run.unblocked > 2000, "{run:?}: the drone was blocked too often");
                assert_eq!(run.trail_count, crate::control::trail::TRAIL_CAPACITY, "{run:?}");
            }
        }
    }

    /// What [`sample_in_clutter`] saw.
    #[derive(Debug)]
    struct Run {
        blocked_at_end: bool,
        switches: usize,
        unblocked: usize,
        reused: usize,
        trail_count: usize,
    }

    /// [`a_sample_ends_as_the_update_and_the_equations_leave_the_store`]'s run, 3,000 samples;
    /// `ring` = (head, count) of a restored trail to start from.
    fn sample_in_clutter(door: bool, ring: Option<(i32, i32)>) -> Run {
        let table = variable_table();
        let slot = |name: &str| table.iter().position(|v| v.name == name).unwrap();
        let mut store = Store::from_table(&table);
        let mut model = FollowController;
        model.initialize(&mut store, &Context::default()).unwrap();
        store.reals[slot("x")] = -0.8;
        store.reals[slot("y")] = 0.0;
        if let Some((head, count)) = ring {
            store.integers[V::trail_head.i()] = head;
            store.integers[V::trail_count.i()] = count;
            // the newest crumb (slot head) at the person, the older ones behind it
            let capacity = crate::control::trail::TRAIL_CAPACITY;
            for k in 0..capacity {
                let age = (head as usize + capacity - k) % capacity;
                store.reals[slot(&format!("trail_{}_x", k + 1))] = 1.2 - 0.05 * age as f64;
            }
            model.check_discrete_states(&store).unwrap();
        }
        let rays = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
        let mut run = Run {
            blocked_at_end: false,
            switches: 0,
            unblocked: 0,
            reused: 0,
            trail_count: 0,
        };
        for step in 0..3000 {
            let now = step as f64 * 0.002;
            if !door {
                store.reals[slot("person_x")] = 1.2 + 2.0 * now;
                store.reals[slot("person_vx")] = 2.0;
            }
            for (ray, name) in rays.iter().enumerate() {
                let point = match ray {
                    0 | 1 if door => [-0.4, 0.3 - 0.6 * ray as f64],
                    0 | 1 => [-0.8, 10.0 - 20.0 * ray as f64],
                    _ => {
                        let k = (step * 6 + ray) as f64;
                        let (angle, r) = (
                            k * 2.399_963_229_728_653,
                            1.0 + 3.0 * (k * 0.618_033_988_749_895).fract(),
                        );
                        [-0.8 + r * angle.cos(), r * angle.sin()]
                    }
                };
                store.booleans[slot(&format!("hit_{name}"))] = true;
                for (axis, value) in ["x", "y", "z"].iter().zip([point[0], point[1], 1.5]) {
                    store.reals[slot(&format!("hit_{name}_{axis}"))] = value;
                }
            }
            store.set_time(now);
            let mut expected = store.clone();
            model.update_discrete_states(&mut expected);
            let mut reals = std::mem::take(&mut expected.reals);
            model.equations(&expected, &mut reals);
            expected.reals = reals;
            run.reused += usize::from(update(&mut store.clone()).is_some());
            model.sample(&mut store);
            let bits = |s: &Store| s.reals.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&store), bits(&expected), "reals at sample {step}");
            assert_eq!(
                (&store.booleans, &store.integers),
                (&expected.booleans, &expected.integers)
            );
            let blocked = store.booleans[V::blocked.i()];
            run.switches += usize::from(blocked != run.blocked_at_end);
            run.unblocked += usize::from(!blocked);
            run.blocked_at_end = blocked;
        }
        assert_eq!(
            store.integers[V::memory_count.i()] as usize,
            crate::control::memory::MEMORY_CAPACITY
        );
        run.trail_count = store.integers[V::trail_count.i()] as usize;
        run
    }

    #[test]
    fn the_table_places_every_parameter_set_where_its_reader_looks() {
        let store = Store::from_table(&variable_table());
        let from_table = params(&store, &store.reals);
        let defaults = Params::defaults();
        assert_eq!(format!("{from_table:?}"), format!("{defaults:?}"));
        let names = |at: V, names: &[&str]| {
            let table = variable_table();
            names
                .iter()
                .enumerate()
                .all(|(k, name)| table[at.i() + k].name == *name)
        };
        assert!(names(V::guidance, &Guidance::NAMES));
        assert!(names(V::gains, &CascadeGains::NAMES));
        assert!(names(V::field, &FieldParams::NAMES));
        assert!(names(V::airframe, &AirframeModel::NAMES));
        assert!(names(V::settings, &SafetySettings::NAMES));
        assert!(names(V::scan, &YawScan::NAMES));
    }
}
