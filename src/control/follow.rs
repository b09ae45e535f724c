//! The follow controller, assembled from its stages: the reference (seed 000's setpoint and
//! avoidance field, [`super::reference`]), the tracking law (seed 000's cascade,
//! [`super::cascade`], split at the commanded acceleration) and the allocation
//! ([`crate::physics::mixer`]). Continuous states: the altitude integral and the smoothed
//! avoidance force. Discrete state: the avoidance mode (hysteresis) and the vortex direction
//! rho, changed only at samples (CS) or events (ME) by [`discrete_update`].

use nalgebra::{Quaternion, Vector3};

use super::avoidance::{avoidance_state, vortex_direction};
use super::cascade::Cascade;
use super::reference::avoidance_field;
pub use super::reference::{FieldParams, Heuristics};
use super::setpoint::virtual_setpoint;
use super::tracking::{Reference, TrackingLaw, VehicleState};
use crate::model::Real;
use crate::physics::mixer::mix;

/// The guidance parameters, the tracking law's gains and the allocation's airframe constants.
#[derive(Clone, Copy, Debug)]
pub struct Params<T> {
    pub follow_dist: T,
    pub lateral_offset: T,
    pub altitude: T,
    pub field: FieldParams<T>,
    pub cascade: Cascade<T>,
    pub arm_length: T,
    pub k_m: T,
}

/// What the controller sees.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<T> {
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
}

/// Discrete state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub active: bool,
    pub rho: f64,
}

/// Everything one evaluation produces.
#[derive(Clone, Copy, Debug)]
pub struct Output<T> {
    pub rotor_speeds: [T; 4],
    pub setpoint: Vector3<T>,
    pub roll_des: T,
    pub pitch_des: T,
    pub yaw_des: T,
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
}

fn setpoint_velocity<T: Real>(p: &Params<T>, x: &Inputs<T>) -> [T; 2] {
    // d/dt of the setpoint: the person's velocity plus the turn of the offset vector
    let (s, c) = (x.person_yaw.sin(), x.person_yaw.cos());
    let w = x.person_yaw_rate;
    [
        x.person_velocity[0] + p.follow_dist * w * s - p.lateral_offset * w * c,
        x.person_velocity[1] - p.follow_dist * w * c - p.lateral_offset * w * s,
    ]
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
/// smoothed force) and discrete mode: reference, tracking law, allocation.
pub fn evaluate<T: Real>(
    p: &Params<T>,
    h: &Heuristics,
    x: &Inputs<T>,
    integral: T,
    smoothed: [T; 2],
    mode: &Mode,
) -> Output<T> {
    let setpoint = virtual_setpoint(&x.person, x.person_yaw, p.follow_dist, p.lateral_offset, p.altitude);
    let vehicle = [x.position.x, x.position.y];
    let field = avoidance_field(
        &p.field,
        h,
        vehicle,
        &x.hits,
        &x.hit,
        x.d_min,
        smoothed,
        mode.active,
        mode.rho,
    );
    let reference = Reference {
        position: setpoint,
        velocity: setpoint_velocity(p, x),
        shift: field.applied,
        yaw: x.person_yaw,
        yaw_rate: x.person_yaw_rate,
    };
    let state = x.vehicle();
    let law = &p.cascade;
    let acceleration = law.acceleration(&state, &reference);
    let tracked = law.wrench(&state, &reference, acceleration, integral);
    let wrench = tracked.wrench;
    let c = &p.cascade;
    let mixed = mix(
        wrench.thrust,
        [wrench.torque.x, wrench.torque.y, wrench.torque.z],
        p.arm_length,
        c.k_f,
        p.k_m,
        (c.w_min, c.w_max),
    );
    Output {
        rotor_speeds: mixed.speeds,
        setpoint,
        roll_des: tracked.roll_des,
        pitch_des: tracked.pitch_des,
        yaw_des: tracked.yaw_des,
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
        integral_rate: tracked.integral_rate,
        force_rate: field.force_rate,
        saturated: mixed.saturated || tracked.thrust_unclamped != wrench.thrust,
    }
}

/// The discrete update at a sample (CS) or an event (ME): hysteresis on d_min, and rho chosen
/// when avoidance engages and held while it stays on (see [`vortex_direction`]).
pub fn discrete_update(p: &Params<f64>, h: &Heuristics, x: &Inputs<f64>, mode: &Mode) -> Mode {
    let active = h.avoidance && avoidance_state(mode.active, x.d_min, p.field.d_on, p.field.d_off, h.hysteresis);
    let mut rho = mode.rho;
    if active && !mode.active {
        let vehicle = [x.position.x, x.position.y];
        let nearest = x
            .hits
            .iter()
            .zip(&x.hit)
            .filter(|(_, hit)| **hit)
            .map(|(point, _)| [point[0], point[1]])
            .min_by(|a, b| {
                (a[0] - vehicle[0])
                    .hypot(a[1] - vehicle[1])
                    .total_cmp(&(b[0] - vehicle[0]).hypot(b[1] - vehicle[1]))
            });
        if let Some(nearest) = nearest {
            let setpoint = virtual_setpoint(&x.person, x.person_yaw, p.follow_dist, p.lateral_offset, p.altitude);
            rho = vortex_direction(vehicle, nearest, [setpoint.x, setpoint.y]);
        }
    }
    Mode { active, rho }
}

impl Params<f64> {
    /// Defaults for the Iris airframe of the Quadrotor FMU (reasoning in the FMU's README
    /// section and in each variable's description).
    pub fn iris() -> Self {
        let a = crate::physics::airframe::Airframe::IRIS;
        Self {
            follow_dist: 1.2,
            lateral_offset: 0.0,
            altitude: 1.5,
            field: FieldParams {
                k_rep: 3.0,
                k_vor: 1.5,
                d_influence: 2.5,
                d_full: 0.8,
                d_on: 1.5,
                d_off: 2.2,
                d_soft: 0.2,
                smoothing_factor: 0.02,
                sample_period: 0.002,
                f_max: 2.5,
            },
            cascade: Cascade {
                kp_z: 9.0,
                ki_z: 2.0,
                kd_z: 5.4,
                integral_limit: 2.0,
                kp_xy: 2.25,
                kd_xy: 2.7,
                max_tilt: 0.35,
                error_max: 2.0,
                kp_att: 150.0,
                kd_att: 20.0,
                kp_yaw: 9.0,
                kd_yaw: 6.0,
                mass: a.mass,
                gravity: 9.80665,
                inertia: Vector3::new(a.inertia[0], a.inertia[1], a.inertia[2]),
                k_f: a.k_f,
                w_min: a.w_min,
                w_max: a.w_max,
            },
            arm_length: a.arm_length,
            k_m: a.k_m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hovering_with_a_hit(point: [f64; 3], d_min: f64) -> Inputs<f64> {
        let mut hit = [false; 8];
        hit[2] = true;
        let mut hits = [[0.0; 3]; 8];
        hits[2] = point;
        Inputs {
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
        }
    }

    #[test]
    fn smoothing_step_response_is_the_seeds_filter() {
        // Euler at the sample period on dF/dt = (F_raw - F) / (T / a) is F_k = (1-a) F_k-1 + a F_raw,
        // so the step response after k samples is F_raw (1 - (1 - a)^k)
        let p = Params::iris();
        let x = hovering_with_a_hit([-0.2, 0.0, 1.5], 1.0);
        let mode = Mode { active: true, rho: 1.0 };
        let h = Heuristics::ALL;
        let raw = evaluate(&p, &h, &x, 0.0, [0.0; 2], &mode);
        let target = [
            raw.weight * (raw.f_rep[0] + raw.f_vor[0]),
            raw.weight * (raw.f_rep[1] + raw.f_vor[1]),
        ];
        assert!(target[0] < 0.0, "the repulsion points away from the obstacle (east)");
        let mut force = [0.0; 2];
        for k in 1..=100 {
            let out = evaluate(&p, &h, &x, 0.0, force, &mode);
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
        let p = Params::iris();
        let x = hovering_with_a_hit([-0.9, 0.0, 1.5], 0.3);
        let off = evaluate(
            &p,
            &Heuristics::ALL,
            &x,
            0.0,
            [0.0; 2],
            &Mode {
                active: false,
                rho: 1.0,
            },
        );
        assert_eq!(off.f_rep, [0.0; 2]);
        let h = Heuristics {
            smoothing: false,
            ..Heuristics::ALL
        };
        let on = evaluate(&p, &h, &x, 0.0, [0.0; 2], &Mode { active: true, rho: 1.0 });
        let applied = on.applied_force[0].hypot(on.applied_force[1]);
        let raw = (on.f_rep[0] + on.f_vor[0]).hypot(on.f_rep[1] + on.f_vor[1]);
        assert!(
            raw > p.field.f_max && (applied - p.field.f_max).abs() < 1e-12,
            "{raw} {applied}"
        );
        let unbounded = evaluate(
            &p,
            &Heuristics { saturation: false, ..h },
            &x,
            0.0,
            [0.0; 2],
            &Mode { active: true, rho: 1.0 },
        );
        assert!((unbounded.applied_force[0].hypot(unbounded.applied_force[1]) - raw).abs() < 1e-12);
    }

    #[test]
    fn rho_is_chosen_on_engagement_and_held() {
        let p = Params::iris();
        let h = Heuristics::ALL;
        // obstacle east of the vehicle, setpoint (-1.2, 0) ... vehicle at (-3, 0.5): setpoint to
        // the east-south-east, obstacle due east: the setpoint lies to the right -> rho = -1
        let mut x = hovering_with_a_hit([-1.8, 0.5, 1.5], 1.2);
        x.position = Vector3::new(-3.0, 0.5, 1.5);
        let engaged = discrete_update(
            &p,
            &h,
            &x,
            &Mode {
                active: false,
                rho: 1.0,
            },
        );
        assert!(engaged.active && engaged.rho == -1.0);
        // still inside d_off with the geometry mirrored: rho is held
        x.position.y = -0.5;
        x.d_min = 2.0;
        let held = discrete_update(&p, &h, &x, &engaged);
        assert!(held.active && held.rho == -1.0);
        x.d_min = 2.3;
        assert!(!discrete_update(&p, &h, &x, &held).active);
    }
}
