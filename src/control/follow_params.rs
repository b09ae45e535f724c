//! The follow controller's parameters, each declared once as a row of a parameter set
//! ([`crate::parameter_set!`]): the FMU table places the sets as blocks, [`Params::new`] and
//! [`DiscreteParams::new`] derive what the laws use, and the defaults are the rows' start
//! values (docs/follow-controller.md explains each choice).

use super::airframe_model::AirframeModel;
use super::avoidance_method::AvoidanceGains;
use super::cascade::{Cascade, CascadeGains};
use super::memory::MemoryParams;
use super::reference::FieldParams;
use super::safety::{SafetyParams, sampling_margin};
use super::trail::TRAIL_CAPACITY;
use crate::model::{Real, Variable};
use crate::physics::layout::RotorLayout;

crate::parameter_set! {
    /// Where the setpoint sits relative to the person (seed 000: 1.2 m behind, 1.5 m up).
    pub struct Guidance {
        follow_dist = Variable::parameter("follow_dist", 1.2, "m", "Follow distance behind the person (seed 000: 1.2 m)").min(0.0).max(100.0),
        lateral_offset = Variable::parameter("lateral_offset", 0.0, "m", "Lateral offset of the setpoint, to the person's left").min(-100.0).max(100.0),
        altitude = Variable::parameter("altitude", 1.5, "m", "Desired altitude above the person's ground (seed 000: 1.5 m)").min(0.0).max(100.0),
    }
}

crate::parameter_set! {
    /// The yaw scan added to the person's heading.
    pub struct YawScan {
        yaw_scan = Variable::parameter("yaw_scan", std::f64::consts::FRAC_PI_8, "rad", "Amplitude of a yaw scan added to the person's heading, yaw_scan sin(2 pi t / yaw_scan_period): pi/8 (half the 45 deg ray spacing) sweeps every bearing, so thin obstacles between rays are detected and remembered early").min(0.0).max(1.6).display("deg"),
        yaw_scan_period = Variable::parameter("yaw_scan_period", 2.5, "s", "Period of the yaw scan").min(0.01).max(1000.0),
    }
}

crate::parameter_set! {
    /// Safe following: the safety filter, the obstacle memory, the trail and the blocked state.
    pub struct SafetySettings {
        body_radius = Variable::parameter("body_radius", 0.35, "m", "Radius of the drone's body for the safety filter (Quadrotor: arm 0.255 m + a 10-inch rotor's 0.127 m, less the overlap)").min(0.0).max(10.0),
        safety_margin = Variable::parameter("safety_margin", 0.05, "m", "Margin added to body_radius by the safety filter; gaps narrower than 2 (body_radius + safety_margin) block the drone").min(0.0).max(10.0),
        cbf_rate = Variable::parameter("cbf_rate", 4.0, "1/s", "Safety filter: double pole lambda of the barrier dynamics h'' + 2 lambda h' + lambda^2 h >= 0 (approach speed towards a point at most about lambda h)").min(0.01).max(100.0),
        cbf_delay = Variable::parameter("cbf_delay", 0.1, "s", "Safety filter: the conditions hold at the state predicted this far ahead with the present tilt's acceleration (the attitude loop's and motors' delay)").min(0.0).max(1.0),
        memory_merge = Variable::parameter("memory_merge", 0.05, "m", "Obstacle memory: a hit closer than this to a remembered point refreshes that point (and is not kept)").min(0.001).max(10.0),
        memory_age = Variable::parameter("memory_age", 30.0, "s", "Obstacle memory: a point not detected again for this long is forgotten").min(0.0).max(1e6),
        trail_spacing = Variable::parameter("trail_spacing", 0.1, "m", "Trail: spacing of the person's breadcrumbs (raised to (follow_dist + 2 m) / 127 when smaller, so the 128-crumb trail covers the follow distance)").min(0.01).max(10.0),
        stall_time = Variable::parameter("stall_time", 0.3, "s", "Blocked: how long the safety filter must hold the drone without progress (slower than 0.2 m/s, setpoint farther than 0.3 m, correction above 0.5 m/s2)").min(0.0).max(100.0),
    }
}

/// The guidance parameters, the tracking law's gains, the safety filter's settings and the
/// allocation's airframe constants (the cascade's airframe model).
#[derive(Clone, Copy, Debug)]
pub struct Params<T> {
    pub guidance: Guidance<T>,
    pub scan: YawScan<T>,
    pub field: FieldParams<T>,
    /// The fuzzy-sections and apf methods' settings.
    pub avoidance: AvoidanceGains<T>,
    pub cascade: Cascade<T>,
    pub safety: SafetyParams<T>,
    /// The mixer's rotor layout and spins (the plant's, or the mismatch shows).
    pub rotors: RotorLayout,
}

impl<T: Real> Params<T> {
    /// The parameters the laws use, from the sets (the filter's radius is body_radius +
    /// safety_margin; its acceleration bound is what the tilt limit allows, g tan-free:
    /// g max_tilt).
    pub fn new(
        (guidance, scan, field, avoidance): (Guidance<T>, YawScan<T>, FieldParams<T>, AvoidanceGains<T>),
        cascade: Cascade<T>,
        settings: &SafetySettings<T>,
        rotors: RotorLayout,
    ) -> Self {
        let radius = settings.body_radius + settings.safety_margin;
        Self {
            guidance,
            scan,
            field,
            avoidance,
            safety: SafetyParams {
                radius,
                sampling_margin: T::from(sampling_margin(radius.re(), 2.0 * settings.memory_merge.re())),
                rate: settings.cbf_rate,
                accel_limit: cascade.airframe.g * cascade.gains.max_tilt,
                delay: settings.cbf_delay,
            },
            cascade,
            rotors,
        }
    }
}

impl Params<f64> {
    /// The FollowController FMU's defaults (the Iris, the "+" layout).
    pub fn defaults() -> Self {
        let cascade = Cascade {
            gains: CascadeGains::defaults(),
            airframe: AirframeModel::defaults(),
        };
        let sets = (
            Guidance::defaults(),
            YawScan::defaults(),
            FieldParams::defaults(),
            AvoidanceGains::defaults(),
        );
        Self::new(sets, cascade, &SafetySettings::defaults(), RotorLayout::PLUS)
    }
}

/// The settings of the discrete parts (memory, trail, blocked).
#[derive(Clone, Copy, Debug)]
pub struct DiscreteParams {
    pub memory: MemoryParams,
    /// The crumb spacing in use: trail_spacing, raised so the trail covers follow_dist + 2 m.
    pub trail_spacing: f64,
    /// How long the filter must hold the drone without progress before it is blocked [s].
    pub stall_time: f64,
}

impl DiscreteParams {
    /// The settings of the discrete parts, from the set and the follow distance.
    pub fn new(settings: &SafetySettings<f64>, follow_dist: f64) -> Self {
        Self {
            memory: MemoryParams {
                merge_radius: settings.memory_merge,
                max_age: settings.memory_age,
            },
            trail_spacing: trail_spacing(settings.trail_spacing, follow_dist),
            stall_time: settings.stall_time,
        }
    }

    /// The FollowController FMU's defaults.
    pub fn defaults() -> Self {
        Self::new(&SafetySettings::defaults(), Guidance::defaults().follow_dist)
    }
}

/// The crumb spacing in use: the parameter, raised so the trail covers follow_dist + 2 m.
pub fn trail_spacing(parameter: f64, follow_dist: f64) -> f64 {
    parameter.max((follow_dist + 2.0) / (TRAIL_CAPACITY - 1) as f64)
}
