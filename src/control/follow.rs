//! The follow controller, assembled from its stages: the reference (the setpoint on the
//! person's trail or seed 000's rigid point behind the person, [`super::trail`],
//! [`super::setpoint`]; seed 000's avoidance field, [`super::reference`]), the tracking law
//! (seed 000's cascade, [`super::cascade`], split at the commanded acceleration), the safety
//! filter on that acceleration ([`super::safety`]) and the allocation
//! ([`crate::physics::vehicle::Vehicle::allocate`], seed 000's priority mixer). The avoidance
//! is one of seed 000's field, seed 004's fuzzy law on the image sections
//! ([`super::section_avoidance`]) or seed 001's APF repulsion ([`super::range_apf`]), all
//! ahead of the same safety filter ([`super::avoidance_method`]).
//!
//! Continuous states: the altitude integral and the smoothed avoidance force. Discrete state
//! ([`Discrete`]), changed only at samples (CS) or events (ME) in place by [`next_discrete_state`]: the
//! avoidance mode (hysteresis) and the vortex direction rho, the obstacle memory
//! ([`super::memory`]), the trail and the blocked state ([`super::blocked`]).

use nalgebra::{Quaternion, Vector3};

use super::avoidance::{avoidance_state, vortex_direction};
pub use super::avoidance_method::AvoidanceMethod;
use super::blocked::{self, BlockedState, Progress, narrow_gap, trail_ahead};
pub use super::follow_params::{DiscreteParams, Params};
use super::fuzzy_sections::{FuzzyConfig, Manoeuvre};
use super::memory::{MEMORY_CAPACITY, MemoryView, Remembered, remember};
use super::range_apf::range_repulsion;
use super::reference::avoidance_field;
pub use super::reference::{FieldParams, Heuristics};
use super::safety::filter;
pub use super::section_avoidance::SectionInputs;
use super::section_avoidance::section_correction;
use super::setpoint::virtual_setpoint;
use super::tracking::{ExternalWrench, Reference, TrackingLaw, VehicleState, no_law_states};
use super::trail::{TRAIL_CAPACITY, Trail, extend, point_behind, straight};
use crate::model::Real;
use crate::physics::vehicle::Vehicle;

/// Where the setpoint comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetpointMode {
    /// `follow_dist` of path length behind the person along the trail.
    Trail,
    /// Seed 000's rigid point `follow_dist` behind the person along the heading.
    Behind,
}

/// The controller's switches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Seed 000's heuristics; `heuristics.avoidance` is true exactly when `avoidance` is the
    /// vortex field.
    pub heuristics: Heuristics,
    /// The avoidance applied, if any.
    pub avoidance: Option<AvoidanceMethod>,
    pub safety_filter: bool,
    pub setpoint: SetpointMode,
}

impl Options {
    /// Seed 000's controller alone: its heuristics, the rigid setpoint, no safety filter.
    pub const SEED: Self = Self {
        heuristics: Heuristics::ALL,
        avoidance: Some(AvoidanceMethod::Vortex),
        safety_filter: false,
        setpoint: SetpointMode::Behind,
    };
    /// The default: the trail setpoint and the safety filter, seed 000's field off (its
    /// heuristics set, should it be switched on).
    pub const SAFE: Self = Self {
        heuristics: Heuristics {
            avoidance: false,
            ..Heuristics::ALL
        },
        avoidance: None,
        safety_filter: true,
        setpoint: SetpointMode::Trail,
    };
}

/// What the controller sees.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<T> {
    /// The time [s] (the yaw scan's phase).
    pub time: T,
    pub position: Vector3<T>,
    pub velocity: Vector3<T>,
    pub attitude: Quaternion<T>,
    pub rates: Vector3<T>,
    pub person: Vector3<T>,
    pub person_velocity: [T; 2],
    pub person_yaw: T,
    pub person_yaw_rate: T,
    /// The eight detected points (world) and whether each ray detects anything.
    pub hits: [[T; 3]; 8],
    pub hit: [bool; 8],
    pub d_min: T,
    /// DepthSections' readings (avoidance = fuzzy-sections).
    pub sections: SectionInputs<T>,
    /// The climb state [m] (avoidance = fuzzy-sections): the altitude reference's rise above
    /// the follow altitude. A continuous state of the controller, carried here with the other
    /// values an evaluation reads.
    pub climb: T,
}

/// The hysteresis mode and the vortex direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub active: bool,
    pub rho: f64,
}

/// Every discrete state of the controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Discrete {
    pub mode: Mode,
    pub memory: [Remembered; MEMORY_CAPACITY],
    pub memory_count: usize,
    pub trail: [[f64; 2]; TRAIL_CAPACITY],
    pub trail_head: usize,
    pub trail_count: usize,
    pub blocked: BlockedState,
    /// The time of the last discrete update [s].
    pub updated: f64,
}

impl Discrete {
    /// The blocked state before the first update (and with the safety filter off).
    pub const UNBLOCKED: BlockedState = BlockedState {
        blocked: false,
        hold: [0.0; 2],
        stall_time: 0.0,
        blocked_time: 0.0,
    };

    /// The state before the first update: avoidance off, nothing remembered, no trail (the
    /// first update lays it straight behind the person).
    pub fn new(now: f64) -> Self {
        Self {
            mode: Mode {
                active: false,
                rho: 1.0,
            },
            memory: [Remembered {
                x: 0.0,
                y: 0.0,
                seen: 0.0,
            }; MEMORY_CAPACITY],
            memory_count: 0,
            trail: [[0.0; 2]; TRAIL_CAPACITY],
            trail_head: 0,
            trail_count: 0,
            blocked: Self::UNBLOCKED,
            updated: now,
        }
    }

    /// Why this state is not one the controller can hold at time `now`, if it is not: counts
    /// beyond the capacity, a head outside the ring, a remembered point or an update from the
    /// future, a vortex direction other than +-1, negative timers.
    pub fn inconsistency(&self, now: f64) -> Option<String> {
        let late = |t: f64| t > now + 1e-9 * now.abs().max(1.0);
        if self.memory_count > MEMORY_CAPACITY {
            return Some(format!(
                "memory_count = {} exceeds the capacity {MEMORY_CAPACITY}",
                self.memory_count
            ));
        }
        if self.trail_count > TRAIL_CAPACITY || self.trail_head >= TRAIL_CAPACITY {
            return Some(format!(
                "trail_count = {} / trail_head = {} do not fit the ring of {TRAIL_CAPACITY}",
                self.trail_count, self.trail_head
            ));
        }
        if let Some(k) = self.memory[..self.memory_count].iter().position(|m| late(m.seen)) {
            return Some(format!("memory_{}_seen is after the time {now}", k + 1));
        }
        if late(self.updated) {
            return Some(format!("update_time = {} is after the time {now}", self.updated));
        }
        if self.mode.rho.abs() != 1.0 {
            return Some(format!("rho = {} is neither +1 nor -1", self.mode.rho));
        }
        if self.blocked.stall_time < 0.0 || self.blocked.blocked_time < 0.0 {
            return Some("stall_timer and blocked_timer cannot be negative".to_owned());
        }
        None
    }

    /// The trail as a view.
    pub fn trail(&self) -> Trail<'_> {
        Trail {
            slots: self.trail.as_flattened(),
            head: self.trail_head,
            count: self.trail_count,
        }
    }

    /// The live remembered points.
    pub fn remembered(&self) -> &[Remembered] {
        &self.memory[..self.memory_count.min(MEMORY_CAPACITY)]
    }
}

/// What an evaluation reads of the discrete state, borrowed (from a [`Discrete`], or from where
/// an FMU keeps it, without copying the memory and the trail).
#[derive(Clone, Copy, Debug)]
pub struct Known<'a> {
    pub mode: Mode,
    pub blocked: BlockedState,
    pub trail: Trail<'a>,
    pub memory: MemoryView<'a>,
}

/// A discrete state an evaluation can read.
pub trait AsKnown {
    fn known(&self) -> Known<'_>;
}

impl AsKnown for Discrete {
    fn known(&self) -> Known<'_> {
        Known {
            mode: self.mode,
            blocked: self.blocked,
            trail: self.trail(),
            memory: MemoryView::Remembered(self.remembered()),
        }
    }
}

impl AsKnown for Known<'_> {
    fn known(&self) -> Known<'_> {
        *self
    }
}

/// Everything one evaluation produces.
#[derive(Clone, Copy, Debug)]
pub struct Output<T> {
    pub rotor_speeds: [T; 4],
    pub setpoint: Vector3<T>,
    pub roll_des: T,
    pub pitch_des: T,
    pub yaw_des: T,
    /// The reference heading's rate [rad/s].
    pub yaw_rate: T,
    pub thrust: T,
    pub torque: Vector3<T>,
    pub f_rep: [T; 2],
    pub f_vor: [T; 2],
    pub weight: T,
    pub applied_force: [T; 2],
    pub error: Vector3<T>,
    /// d(altitude integral)/dt and d(smoothed force)/dt.
    pub integral_rate: T,
    pub force_rate: [T; 2],
    pub saturated: bool,
    /// The horizontal acceleration the law commanded and the one the filter let through.
    pub acceleration_nominal: [T; 2],
    pub acceleration: [T; 2],
    /// The barrier h (min over the known points of distance - epsilon) [m].
    pub barrier: T,
    /// What the filter changed [m/s^2] (0 with the filter off).
    pub filter_correction: T,
    /// The number of trail crumbs newer than the setpoint (trail mode).
    pub setpoint_newer: usize,
    /// What the fuzzy-sections or apf avoidance added [m/s^2]: horizontally to the commanded
    /// acceleration ahead of the filter, vertically the climb (0 for the vortex field, whose
    /// effect is the reference shift, and with no avoidance).
    pub avoidance_acceleration: Vector3<T>,
    /// The fuzzy-sections manoeuvre ([`Manoeuvre::Clear`] with any other avoidance).
    pub manoeuvre: Manoeuvre,
    /// d(climb)/dt [m/s].
    pub climb_rate: T,
}

fn setpoint_velocity<T: Real>(p: &Params<T>, x: &Inputs<T>) -> [T; 2] {
    // d/dt of the setpoint: the person's velocity plus the turn of the offset vector
    let (s, c) = (x.person_yaw.sin(), x.person_yaw.cos());
    let w = x.person_yaw_rate;
    [
        x.person_velocity[0] + p.guidance.follow_dist * w * s - p.guidance.lateral_offset * w * c,
        x.person_velocity[1] - p.guidance.follow_dist * w * c - p.guidance.lateral_offset * w * s,
    ]
}

/// True when the person at `person` is walking the trail: it has a crumb, and the person is
/// closer than max(10 spacing, 1 m) to the newest one. Otherwise (the first update, or a person
/// moved by the importer) the trail is laid again behind them.
fn on_trail(trail: &Trail, person: [f64; 2], spacing: f64) -> bool {
    !trail.is_empty() && {
        let newest = trail.crumb(0);
        (person[0] - newest[0]).hypot(person[1] - newest[1]) < (10.0 * spacing).max(1.0)
    }
}

/// The setpoint (planar), its velocity and the number of crumbs newer than it.
fn setpoint<T: Real>(
    p: &Params<T>,
    o: &Options,
    x: &Inputs<T>,
    trail: Trail<'_>,
    spacing: f64,
) -> ([T; 2], [T; 2], usize) {
    let person = [x.person.x, x.person.y];
    let walked = on_trail(&trail, [person[0].re(), person[1].re()], spacing);
    if o.setpoint == SetpointMode::Behind || !walked {
        let sp = virtual_setpoint(
            &x.person,
            x.person_yaw,
            p.guidance.follow_dist,
            p.guidance.lateral_offset,
            p.guidance.altitude,
        );
        return ([sp.x, sp.y], setpoint_velocity(p, x), 0);
    }
    let heading = [x.person_yaw.cos(), x.person_yaw.sin()];
    let at = point_behind(&trail, person, p.guidance.follow_dist, heading);
    let [dx, dy] = at.direction;
    let point = [
        at.point[0] - p.guidance.lateral_offset * dy,
        at.point[1] + p.guidance.lateral_offset * dx,
    ];
    // the setpoint moves along the trail at the rate the trail grows: the person's velocity
    // along the newest segment (a projection, not the norm: smooth at a standing person)
    let [vx, vy] = x.person_velocity;
    let [nx, ny] = at.newest_direction;
    let speed = vx * nx + vy * ny;
    (point, [speed * dx, speed * dy], at.newer)
}

/// The yaw scan: yaw_scan sin(2 pi t / period) and its rate. Eight rays 45 deg apart leave
/// wedges a thin pillar can hide in until it is closer than the body radius
/// (follow-avoid-anchors §3.4); turning the rays by half their spacing either way sweeps every
/// bearing once per half period, so the memory learns such a pillar while it is still far.
fn yaw_scan<T: Real>(p: &Params<T>, time: T) -> (T, T) {
    let omega = T::from(std::f64::consts::TAU) / p.scan.yaw_scan_period;
    let phase = omega * time;
    (p.scan.yaw_scan * phase.sin(), p.scan.yaw_scan * omega * phase.cos())
}

/// The horizontal acceleration the present tilt gives with the thrust holding the altitude:
/// g (R e3)_xy / (R e3)_z, R the body-to-world rotation of the unit quaternion q.
fn tilt_acceleration<T: Real>(q: &Quaternion<T>, gravity: T) -> [T; 2] {
    let two = T::from(2.0);
    let up = [
        two * (q.i * q.k + q.w * q.j),
        two * (q.j * q.k - q.w * q.i),
        T::one() - two * (q.i * q.i + q.j * q.j),
    ];
    let z = up[2].max(T::from(0.2));
    [gravity * up[0] / z, gravity * up[1] / z]
}

impl<T: Real> Inputs<T> {
    /// The vehicle part of the inputs.
    pub fn vehicle(&self) -> VehicleState<T> {
        VehicleState {
            position: self.position,
            velocity: self.velocity,
            attitude: self.attitude,
            rates: self.rates,
        }
    }
}

/// The controller at one instant, from its inputs, continuous states (altitude integral,
/// smoothed force) and discrete state: reference, tracking law, safety filter, allocation.
/// `spacing` is the trail's crumb spacing.
pub fn evaluate<T: Real>(
    p: &Params<T>,
    o: &Options,
    x: &Inputs<T>,
    integral: T,
    smoothed: [T; 2],
    d: &impl AsKnown,
    spacing: f64,
) -> Output<T> {
    let d = d.known();
    let ([spx, spy], setpoint_v, setpoint_newer) = setpoint(p, o, x, d.trail, spacing);
    let setpoint = Vector3::new(spx, spy, x.person.z + p.guidance.altitude + x.climb);
    let vehicle = [x.position.x, x.position.y];
    let field = avoidance_field(
        &p.field,
        &o.heuristics,
        vehicle,
        &x.hits,
        &x.hit,
        x.d_min,
        smoothed,
        d.mode.active,
        d.mode.rho,
    );
    let (scan, scan_rate) = yaw_scan(p, x.time);
    let mut reference = Reference {
        position: setpoint,
        velocity: Vector3::new(setpoint_v[0], setpoint_v[1], T::zero()),
        acceleration: Vector3::zeros(),
        jerk: Vector3::zeros(),
        shift: field.applied,
        yaw: x.person_yaw + scan,
        yaw_rate: x.person_yaw_rate + scan_rate,
        yaw_acceleration: T::zero(),
        compensation: None,
    };
    if o.safety_filter && d.blocked.blocked {
        // hold where the drone stopped
        reference.position.x = T::from(d.blocked.hold[0]);
        reference.position.y = T::from(d.blocked.hold[1]);
        reference.velocity = Vector3::zeros();
        reference.shift = [T::zero(); 2];
    }
    let holding = o.safety_filter && d.blocked.blocked;
    let method = if holding { None } else { o.avoidance };
    if method == Some(AvoidanceMethod::Apf) {
        // seed 001's repulsion as a velocity command, fed to the desired velocity
        let f = range_repulsion(p.avoidance.apf_k_rep, p.avoidance.apf_rho0, vehicle, &x.hits, &x.hit);
        reference.velocity.x += f[0];
        reference.velocity.y += f[1];
    }
    let state = x.vehicle();
    let law = &p.cascade;
    let mut states = no_law_states();
    states[0] = integral;
    let commanded = law.acceleration(&state, &reference, &states);
    let (mut nominal, mut avoidance_acceleration, mut manoeuvre) = (commanded, Vector3::zeros(), Manoeuvre::Clear);
    if method == Some(AvoidanceMethod::Apf) {
        // what the repulsion added through the velocity loop
        let plain = law.acceleration(
            &state,
            &Reference {
                velocity: Vector3::new(setpoint_v[0], setpoint_v[1], T::zero()),
                ..reference
            },
            &states,
        );
        avoidance_acceleration = Vector3::new(commanded[0] - plain[0], commanded[1] - plain[1], T::zero());
    }
    if method == Some(AvoidanceMethod::FuzzySections) {
        let config = FuzzyConfig {
            k_phi_max: p.avoidance.fuzzy_k_phi_max.re(),
            thrust_fraction: p.avoidance.fuzzy_thrust_fraction.re(),
            ..FuzzyConfig::SEED_004
        };
        let correction = section_correction(
            &config,
            &x.sections,
            [x.velocity.x, x.velocity.y],
            commanded,
            p.cascade.airframe.g,
        );
        let a = correction.acceleration;
        nominal = [commanded[0] + a.x, commanded[1] + a.y];
        // the climb: k_T = m a_z on the altitude loop's thrust (eq. 21), as a wrench to cancel
        if a.z.re() != 0.0 {
            reference.compensation = Some(ExternalWrench {
                force: Vector3::new(T::zero(), T::zero(), -p.cascade.airframe.mass * a.z),
                torque: Vector3::zeros(),
            });
        }
        (avoidance_acceleration, manoeuvre) = (a, correction.manoeuvre);
    }
    // the climb rises while the manoeuvre climbs (up to fuzzy_climb_max) and is released
    // otherwise, so the altitude loop holds a climb while the vehicle passes over what made it
    let g = &p.avoidance;
    let climb_rate = if avoidance_acceleration.z.re() > 0.0 && x.climb.re() < g.fuzzy_climb_max.re() {
        g.fuzzy_climb_rate
    } else {
        -x.climb / g.fuzzy_climb_release
    };
    // the barrier is built from the memory alone: the discrete update merges the rays' hits
    // into it at every sample before the outputs are computed, so it holds every point the
    // rays see, and a ray's noise does not make the barrier jump between samples
    let remembered = d.memory;
    let floor = if remembered.is_empty() {
        x.d_min - p.safety.radius
    } else {
        T::from(f64::MAX)
    };
    let filtered = filter(
        nominal,
        vehicle,
        [x.velocity.x, x.velocity.y],
        tilt_acceleration(&x.attitude, p.cascade.airframe.g),
        super::cascade::heading(&x.attitude),
        remembered.points().map(|[x, y]| [T::from(x), T::from(y)]),
        floor,
        &p.safety,
        o.safety_filter,
    );
    let mut tracked = law.wrench(&state, &reference, filtered.acceleration, &states);
    if avoidance_acceleration.z.re() != 0.0 {
        // while climbing the altitude integral holds, or it would unwind the climb
        tracked.state_rates[0] = T::zero();
    }
    let wrench = tracked.wrench;
    let mixed = p.cascade.airframe.rotor_craft(p.rotors).allocate(&wrench);
    Output {
        rotor_speeds: mixed.commands,
        setpoint,
        roll_des: tracked.roll_des,
        pitch_des: tracked.pitch_des,
        yaw_des: tracked.yaw_des,
        yaw_rate: reference.yaw_rate,
        thrust: wrench.thrust,
        torque: wrench.torque,
        f_rep: field.f_rep,
        f_vor: field.f_vor,
        weight: field.weight,
        applied_force: field.applied,
        error: Vector3::new(
            setpoint.x - x.position.x,
            setpoint.y - x.position.y,
            setpoint.z - x.position.z,
        ),
        integral_rate: tracked.state_rates[0],
        force_rate: field.force_rate,
        saturated: mixed.saturated || tracked.thrust_unclamped != wrench.thrust,
        acceleration_nominal: nominal,
        acceleration: filtered.acceleration,
        barrier: filtered.barrier,
        filter_correction: filtered.correction,
        setpoint_newer,
        avoidance_acceleration,
        manoeuvre,
        climb_rate,
    }
}

/// The planar points the rays detect.
fn detected(x: &Inputs<f64>) -> impl Iterator<Item = [f64; 2]> + '_ {
    x.hits
        .iter()
        .zip(&x.hit)
        .filter(|(_, hit)| **hit)
        .map(|(point, _)| [point[0], point[1]])
}

/// Makes `d` the next discrete state, in place (no copy of the memory and the trail), at a
/// sample (CS) or an event (ME) at time `now`:
/// - hysteresis on d_min, and rho chosen when avoidance engages and held while it stays on
///   (see [`vortex_direction`]);
/// - the detected points merged into the memory;
/// - a crumb laid when the person has walked `spacing` (the trail laid straight behind the
///   person when they are not on it);
/// - with the safety filter on, the blocked logic over the trail ahead.
///
/// With the safety filter on, the blocked logic evaluates the controller on the new memory,
/// trail and mode. That evaluation is returned when the blocked logic left what [`evaluate`]
/// reads of its state unchanged (blocked or not, and where it holds): it is then exactly the
/// evaluation at the new state, and a sample need not repeat it.
#[allow(clippy::too_many_arguments)]
pub fn next_discrete_state(
    p: &Params<f64>,
    o: &Options,
    dp: &DiscreteParams,
    x: &Inputs<f64>,
    integral: f64,
    smoothed: [f64; 2],
    d: &mut Discrete,
    now: f64,
) -> Option<Output<f64>> {
    let h = &o.heuristics;
    let vehicle = [x.position.x, x.position.y];
    let was_active = d.mode.active;
    let active = h.avoidance && avoidance_state(was_active, x.d_min, p.field.d_on, p.field.d_off, h.hysteresis);
    if active && !was_active {
        let nearest = detected(x).min_by(|a, b| {
            (a[0] - vehicle[0])
                .hypot(a[1] - vehicle[1])
                .total_cmp(&(b[0] - vehicle[0]).hypot(b[1] - vehicle[1]))
        });
        if let Some(nearest) = nearest {
            // the setpoint of the state before this update (only the mode has changed yet,
            // and the setpoint does not read it)
            let (sp, _, _) = setpoint(p, o, x, d.trail(), dp.trail_spacing);
            d.mode.rho = vortex_direction(vehicle, nearest, sp);
        }
    }
    d.mode.active = active;
    d.memory_count = remember(&mut d.memory, d.memory_count, detected(x), vehicle, now, &dp.memory);
    let person = [x.person.x, x.person.y];
    (d.trail_head, d.trail_count) = if on_trail(&d.trail(), person, dp.trail_spacing) {
        extend(&mut d.trail, d.trail_head, d.trail_count, person, dp.trail_spacing)
    } else {
        straight(
            &mut d.trail,
            person,
            x.person_yaw,
            p.guidance.follow_dist,
            dp.trail_spacing,
        )
    };
    let dt = (now - d.updated).max(0.0);
    d.updated = now;
    if o.safety_filter {
        // the blocked logic sees the new memory, trail and mode with the blocked state before
        // this update
        let out = evaluate(p, o, x, integral, smoothed, d, dp.trail_spacing);
        let sp = [out.setpoint.x, out.setpoint.y];
        let ahead = trail_ahead(&d.trail(), out.setpoint_newer, sp, vehicle);
        // the drone's own way onto the trail counts too (the crumb it starts from may lie past a
        // gap the drone is in front of)
        let width = 2.0 * (p.safety.radius + p.safety.sampling_margin);
        let gap_ahead = narrow_gap(&ahead, d.remembered(), width) || (d.blocked.blocked && ahead.is_empty());
        let progress = Progress {
            drone: vehicle,
            speed: x.velocity.x.hypot(x.velocity.y),
            setpoint: sp,
            correction: out.filter_correction,
            gap_ahead,
            dt,
        };
        let before = d.blocked;
        d.blocked = blocked::step(&before, &progress, dp.stall_time);
        let after = &d.blocked;
        let held_alike = after.hold.map(f64::to_bits) == before.hold.map(f64::to_bits);
        (after.blocked == before.blocked && (!after.blocked || held_alike)).then_some(out)
    } else {
        d.blocked = Discrete::UNBLOCKED;
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_mode(active: bool, rho: f64) -> Discrete {
        Discrete {
            mode: Mode { active, rho },
            ..Discrete::new(0.0)
        }
    }

    fn seed(h: Heuristics) -> Options {
        Options {
            heuristics: h,
            ..Options::SEED
        }
    }

    fn hovering_with_a_hit(point: [f64; 3], d_min: f64) -> Inputs<f64> {
        let mut hit = [false; 8];
        hit[2] = true;
        let mut hits = [[0.0; 3]; 8];
        hits[2] = point;
        Inputs {
            time: 0.0,
            position: Vector3::new(-1.2, 0.0, 1.5),
            velocity: Vector3::zeros(),
            attitude: Quaternion::identity(),
            rates: Vector3::zeros(),
            person: Vector3::zeros(),
            person_velocity: [0.0; 2],
            person_yaw: 0.0,
            person_yaw_rate: 0.0,
            hits,
            hit,
            d_min,
            sections: SectionInputs::FREE,
            climb: 0.0,
        }
    }

    #[test]
    fn smoothing_step_response_is_the_seeds_filter() {
        // Euler at the sample period on dF/dt = (F_raw - F) / (T / a) is F_k = (1-a) F_k-1 + a F_raw,
        // so the step response after k samples is F_raw (1 - (1 - a)^k)
        let p = Params::defaults();
        let x = hovering_with_a_hit([-0.2, 0.0, 1.5], 1.0);
        let mode = with_mode(true, 1.0);
        let h = Heuristics::ALL;
        let raw = evaluate(&p, &seed(h), &x, 0.0, [0.0; 2], &mode, 0.1);
        let target = [
            raw.weight * (raw.f_rep[0] + raw.f_vor[0]),
            raw.weight * (raw.f_rep[1] + raw.f_vor[1]),
        ];
        assert!(target[0] < 0.0, "the repulsion points away from the obstacle (east)");
        let mut force = [0.0; 2];
        for k in 1..=100 {
            let out = evaluate(&p, &seed(h), &x, 0.0, force, &mode, 0.1);
            force = [
                force[0] + p.field.sample_period * out.force_rate[0],
                force[1] + p.field.sample_period * out.force_rate[1],
            ];
            let expected = target[0] * (1.0 - (1.0 - p.field.smoothing_factor).powi(k));
            assert!(
                (force[0] - expected).abs() < 1e-12 * target[0].abs(),
                "sample {k}: {} vs {expected}",
                force[0]
            );
        }
    }

    #[test]
    fn the_field_is_gated_by_the_mode_and_bounded_by_f_max() {
        let p = Params::defaults();
        let x = hovering_with_a_hit([-0.9, 0.0, 1.5], 0.3);
        let off = evaluate(
            &p,
            &seed(Heuristics::ALL),
            &x,
            0.0,
            [0.0; 2],
            &with_mode(false, 1.0),
            0.1,
        );
        assert_eq!(off.f_rep, [0.0; 2]);
        let h = Heuristics {
            smoothing: false,
            ..Heuristics::ALL
        };
        let on = evaluate(&p, &seed(h), &x, 0.0, [0.0; 2], &with_mode(true, 1.0), 0.1);
        let applied = on.applied_force[0].hypot(on.applied_force[1]);
        let raw = (on.f_rep[0] + on.f_vor[0]).hypot(on.f_rep[1] + on.f_vor[1]);
        assert!(
            raw > p.field.f_max && (applied - p.field.f_max).abs() < 1e-12,
            "{raw} {applied}"
        );
        let unbounded = evaluate(
            &p,
            &seed(Heuristics { saturation: false, ..h }),
            &x,
            0.0,
            [0.0; 2],
            &with_mode(true, 1.0),
            0.1,
        );
        assert!((unbounded.applied_force[0].hypot(unbounded.applied_force[1]) - raw).abs() < 1e-12);
    }

    #[test]
    fn rho_is_chosen_on_engagement_and_held() {
        let p = Params::defaults();
        let o = seed(Heuristics::ALL);
        let dp = DiscreteParams::defaults();
        // obstacle east of the vehicle, setpoint (-1.2, 0) ... vehicle at (-3, 0.5): setpoint to
        // the east-south-east, obstacle due east: the setpoint lies to the right -> rho = -1
        let mut x = hovering_with_a_hit([-1.8, 0.5, 1.5], 1.2);
        x.position = Vector3::new(-3.0, 0.5, 1.5);
        let mut engaged = with_mode(false, 1.0);
        next_discrete_state(&p, &o, &dp, &x, 0.0, [0.0; 2], &mut engaged, 0.0);
        assert!(engaged.mode.active && engaged.mode.rho == -1.0);
        // still inside d_off with the geometry mirrored: rho is held
        x.position.y = -0.5;
        x.d_min = 2.0;
        let mut held = engaged;
        next_discrete_state(&p, &o, &dp, &x, 0.0, [0.0; 2], &mut held, 0.002);
        assert!(held.mode.active && held.mode.rho == -1.0);
        x.d_min = 2.3;
        next_discrete_state(&p, &o, &dp, &x, 0.0, [0.0; 2], &mut held, 0.004);
        assert!(!held.mode.active);
    }

    #[test]
    fn the_hit_is_remembered_and_the_trail_laid_behind_the_person() {
        let p = Params::defaults();
        let x = hovering_with_a_hit([-0.2, 0.0, 1.5], 1.0);
        let mut d = Discrete::new(0.0);
        next_discrete_state(
            &p,
            &Options::SAFE,
            &DiscreteParams::defaults(),
            &x,
            0.0,
            [0.0; 2],
            &mut d,
            0.0,
        );
        assert_eq!(
            d.remembered(),
            &[Remembered {
                x: -0.2,
                y: 0.0,
                seen: 0.0
            }]
        );
        // the first trail is seed 000's geometry: the trail setpoint equals the rigid one
        let safe = evaluate(&p, &Options::SAFE, &x, 0.0, [0.0; 2], &d, 0.1);
        let rigid = evaluate(&p, &Options::SEED, &x, 0.0, [0.0; 2], &d, 0.1);
        assert!(
            (safe.setpoint - rigid.setpoint).norm() < 1e-12,
            "{} {}",
            safe.setpoint,
            rigid.setpoint
        );
        // the remembered point 1 m ahead of the drone: the barrier is 1 - 0.4
        assert!((safe.barrier - 0.6).abs() < 1e-12, "{}", safe.barrier);
    }
}
