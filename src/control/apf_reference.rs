//! The navigator's reference point: seed 001's APF ([`super::apf`]) turned into a reference a
//! tracking law can follow. The seed feeds the APF force to the desired position and velocity
//! ("Position and Velocity Desired Values"); it does not say how, so we chose a reference point
//! p moved as a double integrator, p'' = a, whose velocity follows the force:
//! v_des = sat(F_tot(p), speed_limit), a = sat((v_des - v) / response_time, accel_limit),
//! sampled every period (p and v exact for the held a). The APF is evaluated at the reference
//! point, not at the vehicle: the reference is then a plan through the field, which the vehicle
//! follows with the tracker's error, and the safety filter can act on its motion.
//!
//! The safety filter ([`super::safety::filter`], on): the horizontal a is projected so that
//! every obstacle whose nearest surface point lies at the reference's altitude (a wall or a
//! cylinder spanning it; not a sphere or an edge above or below) keeps h = clearance - (vehicle_radius +
//! safety_margin) >= 0 (exponential CBF, double pole at -barrier_rate). An obstacle enters as
//! its nearest surface point pushed [`FLAT`] behind its surface along the normal, with the
//! radius grown by as much: the filter's point barrier is then the obstacle's tangent plane,
//! whose curvature term (|v_t|^2 / (d + FLAT)) is below any convex obstacle's, so the condition
//! is a sufficient one for the true clearance of a convex obstacle. What it guarantees: the
//! reference point's lateral clearance stays >= vehicle_radius + safety_margin + lag, up to the
//! sampling (a held a over one period) and while the half-planes have a common point (else the
//! filter brakes), where lag is the vehicle's planar distance behind the reference at the
//! last sample, at most lag_margin_max. The vehicle's clearance is the reference's less the
//! tracker's error, so it keeps vehicle_radius + safety_margin less what its error grew by
//! since the last sample (and beyond lag_margin_max): a steady offset (an uncancelled constant
//! wrench) widens the margin by itself, and safety_margin covers the error's change. The cap
//! bounds the widening when the vehicle is far behind or not connected (its inputs left at
//! their starts), so the filter's push never grows without bound. Obstacles above or below the
//! reference (a roof, an overhang) are left to the APF's 3-D repulsion.
//!
//! Sensed obstacles ([`Obstacles::Sensed`]): the obstacles are then the points the vehicle's
//! rays return at each sample, not the scene (the seed's "replace the predefined knowledge of
//! obstacles with sensors"). Each point repels as a point of surface, and the filter keeps the
//! reference vehicle_radius + safety_margin + lag from each one (a point barrier: no surface
//! normal is known). What this does not guarantee: a point no ray returns is not known (no memory:
//! an obstacle narrower than the gap between two rays at its range can be missed), and the
//! rays start at the vehicle, so the reference is guarded against what the vehicle sees.

use nalgebra::Vector3;

/// The farthest a sample looks for obstacles [m]: a bound on the work of a query. The filter's
/// reach exceeds it only at extreme settings (barrier_rate near its minimum with a high speed
/// limit); there, the filter does not see the points beyond it.
pub const MAX_RANGE: f64 = 100.0;

use super::apf::{ApfGains, Escape, Forces, StallMonitor, StallRule, escape_side, forces, side_basis};
use super::safety::{SafetyParams, filter};
use crate::model::Variable;
use crate::scene::{SurfacePoint, World};

crate::parameter_set! {
    /// How the reference point moves and when it has arrived or stalled.
    pub struct ReferenceSettings {
        speed_limit = Variable::parameter("speed_limit", 1.5, "m/s", "Speed limit of the reference point: v_des = sat(F_tot, speed_limit)").min(0.01).max(50.0),
        accel_limit = Variable::parameter("accel_limit", 2.0, "m/s2", "Acceleration limit of the reference point (its norm; the safety filter's box per horizontal axis)").min(0.01).max(50.0),
        response_time = Variable::parameter("response_time", 0.5, "s", "Time constant of the reference velocity following v_des: a = (v_des - v) / response_time").min(0.001).max(100.0),
        waypoint_radius = Variable::parameter("waypoint_radius", 0.5, "m", "The reference moves on to the next waypoint within this distance of the current one").min(0.01).max(100.0),
        arrival_radius = Variable::parameter("arrival_radius", 0.3, "m", "arrived: the reference and the vehicle both within this distance of the last waypoint").min(0.01).max(100.0),
        stall_speed = Variable::parameter("stall_speed", 0.05, "m/s", "Local minimum: the reference slower than this with an obstacle within rho0 and the goal not reached ...").min(0.0).max(10.0),
        stall_time = Variable::parameter("stall_time", 1.0, "s", "... for this long").min(0.0).max(1000.0),
        vehicle_radius = Variable::parameter("vehicle_radius", 0.35, "m", "Safety filter: the vehicle's radius").min(0.0).max(100.0),
        safety_margin = Variable::parameter("safety_margin", 0.25, "m", "Safety filter: margin beyond vehicle_radius (and the vehicle's lag), to cover how much the tracker's error grows within a sample").min(0.0).max(100.0),
        lag_margin_max = Variable::parameter("lag_margin_max", 1.0, "m", "Safety filter: the most it widens its margin by the vehicle's lag behind the reference (0: never)").min(0.0).max(100.0),
        barrier_rate = Variable::parameter("barrier_rate", 1.5, "1/s", "Safety filter: the double pole lambda of the barrier dynamics").min(0.01).max(100.0),
    }
}

/// How far behind an obstacle's surface its filter point is placed [m] (see the module doc).
pub const FLAT: f64 = 100.0;
/// The most obstacles a sample looks at (the nearest ones; more are left out).
pub const MAX_NEAR: usize = 32;

/// Everything the navigator derives from its parameters at initialization.
#[derive(Clone, Debug)]
pub struct Navigation {
    pub world: World,
    /// The waypoints, in order; never empty.
    pub route: Vec<Vector3<f64>>,
    pub gains: ApfGains<f64>,
    pub settings: ReferenceSettings<f64>,
    pub escape: Escape,
    pub safety_filter: bool,
    /// The sample period [s].
    pub period: f64,
}

/// What repels the reference and what its filter guards against, given to each evaluation.
#[derive(Clone, Copy, Debug)]
pub enum Obstacles<'a> {
    /// The world's obstacles, known exactly.
    Scene,
    /// Points of obstacle surfaces the sensors return now (no normal known).
    Sensed(&'a [Vector3<f64>]),
}

/// The reference point's state between samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceState {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    /// Held until the next sample.
    pub acceleration: Vector3<f64>,
    /// The waypoint sought (index into the route).
    pub waypoint: usize,
    pub monitor: StallMonitor,
    pub arrived: bool,
    /// The vehicle's planar distance from the reference at the last sample, at most
    /// `lag_margin_max` [m]: the filter widens its margin by it.
    pub lag: f64,
}

/// What one evaluation at the reference point gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    pub forces: Forces,
    pub acceleration: Vector3<f64>,
    /// What the safety filter changed in the horizontal acceleration [m/s^2].
    pub correction: f64,
    /// The reference point's clearance to the nearest obstacle in range [m].
    pub clearance: f64,
}

fn saturate(v: Vector3<f64>, limit: f64) -> Vector3<f64> {
    let norm = v.norm();
    if norm > limit { v * (limit / norm) } else { v }
}

impl Navigation {
    /// How far behind an obstacle's surface its filter point lies: [`FLAT`] for the scene's
    /// obstacles, 0 for sensed points (the point itself: no normal is known).
    fn flat(obstacles: Obstacles) -> f64 {
        match obstacles {
            Obstacles::Scene => FLAT,
            Obstacles::Sensed(_) => 0.0,
        }
    }

    /// How far a sample looks for obstacles: rho0, and every point the filter can bind for
    /// (see [`super::safety::filter`]'s reach) plus one period of motion, at most [`MAX_RANGE`].
    fn range(&self, obstacles: Obstacles, lag: f64) -> f64 {
        let s = &self.settings;
        let epsilon = s.vehicle_radius + s.safety_margin + lag;
        let (v, lambda) = (s.speed_limit, s.barrier_rate);
        let filter_reach = epsilon
            + (2.0 * lambda * v + v * v / (epsilon + Self::flat(obstacles)) + std::f64::consts::SQRT_2 * s.accel_limit)
                / (lambda * lambda)
            + v * self.period;
        self.gains.rho0.max(filter_reach).min(MAX_RANGE)
    }

    /// The obstacles' points within `range` of `at`, nearest first, into `out`; their count.
    /// The world's nearest surface points, or the sensed points themselves.
    fn nearest(
        &self,
        at: &Vector3<f64>,
        range: f64,
        obstacles: Obstacles,
        out: &mut [SurfacePoint; MAX_NEAR],
    ) -> usize {
        let Obstacles::Sensed(sensed) = obstacles else {
            return self.world.nearest_points(at, range, out);
        };
        let mut n = 0;
        for point in sensed {
            let distance = (at - point).norm();
            if distance <= range && n < MAX_NEAR {
                out[n] = SurfacePoint {
                    point: *point,
                    distance,
                };
                n += 1;
            }
        }
        out[..n].sort_by(|a, b| a.distance.total_cmp(&b.distance));
        n
    }

    /// The goal the state seeks.
    pub fn goal(&self, state: &ReferenceState) -> Vector3<f64> {
        self.route[state.waypoint.min(self.route.len() - 1)]
    }

    /// The forces and the filtered acceleration at the state among `obstacles`.
    pub fn command(&self, state: &ReferenceState, obstacles: Obstacles) -> Command {
        let mut near = [SurfacePoint {
            point: Vector3::zeros(),
            distance: 0.0,
        }; MAX_NEAR];
        let range = self.range(obstacles, state.lag);
        let n = self.nearest(&state.position, range, obstacles, &mut near);
        let near = &near[..n];
        let goal = self.goal(state);
        let f = forces(
            &self.gains,
            self.escape,
            state.monitor.escaping,
            &state.position,
            &goal,
            near,
        );
        let s = &self.settings;
        let desired = saturate(f.total(), s.speed_limit);
        let mut a = saturate((desired - state.velocity) / s.response_time, s.accel_limit);
        let mut correction = 0.0;
        if self.safety_filter {
            let (p, flat) = (&state.position, Self::flat(obstacles));
            let sensed = matches!(obstacles, Obstacles::Sensed(_));
            // obstacles beside the reference (their nearest point at its altitude), as points
            // `flat` behind their surface; sensed points as they are (the rays are level with
            // the vehicle, which keeps near the reference's altitude)
            let points = near.iter().filter_map(|o| {
                let offset = p - o.point;
                let planar = offset.xy().norm();
                let outward = if o.distance < 0.0 { -1.0 } else { 1.0 };
                let beside = sensed || offset.z.abs() <= 1e-9 * planar.max(1.0);
                (planar > 1e-9 && beside).then(|| {
                    let n = offset.xy() * (outward / planar);
                    [o.point.x - n.x * flat, o.point.y - n.y * flat]
                })
            });
            let params = SafetyParams {
                radius: s.vehicle_radius + s.safety_margin + state.lag + flat,
                sampling_margin: 0.0,
                rate: s.barrier_rate,
                accel_limit: s.accel_limit,
                delay: 0.0,
            };
            let filtered = filter(
                [a.x, a.y],
                [p.x, p.y],
                [state.velocity.x, state.velocity.y],
                [0.0; 2],
                0.0,
                points,
                range,
                &params,
                true,
            );
            a.x = filtered.acceleration[0];
            a.y = filtered.acceleration[1];
            correction = filtered.correction;
        }
        Command {
            forces: f,
            acceleration: a,
            correction,
            clearance: near.first().map_or(f64::INFINITY, |o| o.distance),
        }
    }

    /// The state at the start: at the vehicle's position and velocity, seeking the first
    /// waypoint, its acceleration the command there.
    pub fn start(&self, position: Vector3<f64>, velocity: Vector3<f64>, obstacles: Obstacles) -> ReferenceState {
        let mut state = ReferenceState {
            position,
            velocity,
            acceleration: Vector3::zeros(),
            waypoint: 0,
            monitor: StallMonitor::CLEAR,
            arrived: false,
            lag: 0.0,
        };
        state.acceleration = self.command(&state, obstacles).acceleration;
        state
    }

    /// One sample: the held acceleration moves the point over the period, then the waypoint,
    /// the stall monitor, the arrival (the vehicle at `vehicle`) and the next acceleration
    /// among `obstacles` (as they are at this sample).
    pub fn step(&self, state: &mut ReferenceState, vehicle: &Vector3<f64>, obstacles: Obstacles) {
        let h = self.period;
        let a = state.acceleration;
        state.position += state.velocity * h + a * (0.5 * h * h);
        state.velocity += a * h;
        // at most lag_margin_max (an overflowing or far vehicle gives the cap, not infinity)
        let s = &self.settings;
        state.lag = (vehicle - state.position).xy().norm().min(s.lag_margin_max);
        let last = self.route.len() - 1;
        if state.waypoint < last && (self.goal(state) - state.position).norm() < s.waypoint_radius {
            state.waypoint += 1;
            state.monitor = StallMonitor::CLEAR;
        }
        let goal = self.goal(state);
        let at_goal = |p: &Vector3<f64>| state.waypoint >= last && (goal - p).norm() < s.arrival_radius;
        let seeking = !at_goal(&state.position);
        state.arrived = state.arrived || (!seeking && at_goal(vehicle));
        let before = self.command(state, obstacles);
        let rule = StallRule {
            speed: s.stall_speed,
            time: s.stall_time,
        };
        let basis = || {
            let mut near = [SurfacePoint {
                point: Vector3::zeros(),
                distance: 0.0,
            }; MAX_NEAR];
            let n = self.nearest(&state.position, self.gains.rho0, obstacles, &mut near);
            side_basis(self.escape, &state.position, &goal, &near[..n])
        };
        let mut monitor = state.monitor;
        monitor.step(
            &rule,
            self.escape,
            (&before.forces, state.velocity.norm(), seeking),
            h,
            || escape_side(&before.forces.total(), basis(), self.gains.k_att),
        );
        let changed = monitor.escaping != state.monitor.escaping;
        state.monitor = monitor;
        state.acceleration = if changed {
            self.command(state, obstacles).acceleration
        } else {
            before.acceleration
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::seed001;

    /// The vehicle never leaves the start (its inputs unwired): the lag grows to the cap and
    /// stays there; the reference still flies the route to its end, lag_margin_max farther
    /// from the obstacles than the margin, instead of being pushed off without bound.
    #[test]
    fn a_vehicle_left_behind_widens_the_margin_only_up_to_its_cap() {
        let world = World::new(seed001::three_obstacles());
        let route: Vec<Vector3<f64>> = world.scene.route.iter().map(|p| Vector3::from(*p)).collect();
        let start = Vector3::from(world.scene.drone.start);
        let navigation = Navigation {
            world,
            route,
            gains: ApfGains::defaults(),
            settings: ReferenceSettings::defaults(),
            escape: Escape::None,
            safety_filter: true,
            period: 0.01,
        };
        let s = navigation.settings;
        let mut state = navigation.start(start, Vector3::zeros(), Obstacles::Scene);
        let mut closest = f64::INFINITY;
        for _ in 0..12_000 {
            navigation.step(&mut state, &start, Obstacles::Scene);
            assert!(state.lag <= s.lag_margin_max, "{}", state.lag);
            closest = closest.min(navigation.world.clearance(&state.position));
        }
        let goal = navigation.route[navigation.route.len() - 1];
        let to_goal = (state.position - goal).norm();
        assert!(
            to_goal < s.arrival_radius,
            "the reference ended {to_goal} m from the goal"
        );
        // the reference kept the widened margin (up to the sampling: 1 cm)
        let widened = s.vehicle_radius + s.safety_margin + s.lag_margin_max;
        assert!(
            closest > widened - 0.01,
            "closest {closest} m, widened margin {widened} m"
        );
    }
}
