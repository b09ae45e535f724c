//! The `TiltingQuadrotor` FMU: seed 003's fully actuated quadrotor, four rotors each tilting
//! about its arm, with motor lag, tilt servos (lag, rate limit, bounds), translational and
//! rotational drag and an external wrench. Equations: [`crate::physics::tilting`]. No ground
//! contact: the missions fly from 1 m up.

use nalgebra::{Quaternion, Vector3};

use super::ports::{self, Role, VehicleSlots, WrenchSlots};
use crate::math::attitude::euler_zyx;
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::airframe::{Airframe, STANDARD_GRAVITY};
use crate::physics::tilting::{ROTOR_SENTENCES, ROTORS, TiltingInputs, TiltingParams, TiltingState, tilting_response};
use crate::variable_table;

const AF: Airframe = Airframe::IRIS;
const G: f64 = STANDARD_GRAVITY;

fn hover() -> f64 {
    AF.hover_speed(G)
}

fn rotor_rows(name: &'static str, make: impl Fn(String, String) -> Variable, what: &'static str) -> [Variable; ROTORS] {
    std::array::from_fn(|k| make(format!("{name}_{}", k + 1), format!("{what} of {}", ROTOR_SENTENCES[k])))
}

fn speed_commands() -> [Variable; ROTORS] {
    rotor_rows(
        "rotor_speed_cmd",
        |n, d| Variable::input(n, hover(), "rad/s", format!("{d}; clamped to [w_min, w_max]")),
        "Speed command",
    )
}

fn tilt_commands() -> [Variable; ROTORS] {
    rotor_rows(
        "tilt_cmd",
        |n, d| Variable::input(n, 0.0, "rad", format!("{d}; clamped to [-tilt_max, tilt_max]")).display("deg"),
        "Tilt command",
    )
}

fn speeds() -> [Variable; ROTORS] {
    rotor_rows(
        "rotor_speed",
        |n, d| Variable::state_output(n, hover(), "rad/s", d).nominal(1000.0),
        "Speed",
    )
}

fn tilts() -> [Variable; ROTORS] {
    rotor_rows(
        "tilt",
        |n, d| Variable::state_output(n, 0.0, "rad", d).display("deg"),
        "Tilt angle",
    )
}

fn derivatives(state: usize, name: &'static str, unit: &'static str) -> [Variable; ROTORS] {
    std::array::from_fn(|k| {
        Variable::derivative(
            format!("der({name}_{})", k + 1),
            state + k,
            unit,
            format!("Time derivative of {name}_{}", k + 1),
        )
    })
}

variable_table! {
    pub enum V {
        mass = Variable::parameter("mass", AF.mass, "kg", "Vehicle mass (the Iris's: seed 003 gives none)").min(1e-3).max(1e3),
        Ixx = Variable::parameter("Ixx", AF.inertia[0], "kg.m2", "Moment of inertia about body x (the Iris's)").min(1e-9).max(1e3),
        Iyy = Variable::parameter("Iyy", AF.inertia[1], "kg.m2", "Moment of inertia about body y (the Iris's)").min(1e-9).max(1e3),
        Izz = Variable::parameter("Izz", AF.inertia[2], "kg.m2", "Moment of inertia about body z (the Iris's)").min(1e-9).max(1e3),
        arm_length = Variable::parameter("arm_length", AF.arm_length, "m", "Distance l from the center to each rotor (the Iris's)").min(1e-3).max(10.0),
        k_f = Variable::parameter("k_f", AF.k_f, "N.s2/rad2", "Rotor thrust coefficient c_f, f_i = k_f w_i^2 along the rotor's tilted axis").min(1e-12).max(1.0),
        k_m = Variable::parameter("k_m", AF.k_m, "N.m.s2/rad2", "Rotor drag-torque coefficient c_m, k_m w_i^2 along the rotor's tilted axis").min(0.0).max(1.0),
        tau_motor = Variable::parameter("tau_motor", AF.tau_motor, "s", "Motor time constant of the first-order speed lag").min(1e-4).max(10.0),
        w_min = Variable::parameter("w_min", AF.w_min, "rad/s", "Minimum rotor speed").min(0.0).max(1e5),
        w_max = Variable::parameter("w_max", AF.w_max, "rad/s", "Maximum rotor speed; must exceed w_min").min(0.0).max(1e5),
        tau_servo = Variable::parameter("tau_servo", 0.03, "s", "Tilt servo time constant of the first-order lag (assumed: a fast hobby servo)").min(1e-4).max(10.0),
        tilt_rate_max = Variable::parameter("tilt_rate_max", 10.0, "rad/s", "Tilt servo rate limit (assumed: 0.1 s per 60 deg)").min(1e-3).max(1e4),
        tilt_max = Variable::parameter("tilt_max", std::f64::consts::FRAC_PI_4, "rad", "Tilt bound: each tilt command is clamped to [-tilt_max, tilt_max] (45 deg)").min(0.0).max(1.5).display("deg"),
        drag_x = Variable::parameter("drag_x", AF.drag[0], "N.s/m", "Translational drag A_T along body x, on the body-frame velocity").min(0.0).max(1e3),
        drag_y = Variable::parameter("drag_y", AF.drag[1], "N.s/m", "Translational drag A_T along body y").min(0.0).max(1e3),
        drag_z = Variable::parameter("drag_z", AF.drag[2], "N.s/m", "Translational drag A_T along body z").min(0.0).max(1e3),
        rot_drag_x = Variable::parameter("rot_drag_x", 0.002, "N.m.s", "Rotational drag A_R about body x (assumed)").min(0.0).max(1e3),
        rot_drag_y = Variable::parameter("rot_drag_y", 0.002, "N.m.s", "Rotational drag A_R about body y (assumed)").min(0.0).max(1e3),
        rot_drag_z = Variable::parameter("rot_drag_z", 0.002, "N.m.s", "Rotational drag A_R about body z (assumed)").min(0.0).max(1e3),
        g = Variable::parameter("g", G, "m/s2", "Gravitational acceleration (standard gravity)").min(0.0).max(100.0),
        k_norm = Variable::parameter("k_norm", 1.0, "1/s", "Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q").min(0.0).max(1e3),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Rotors 1 and 2 spin clockwise seen from above (their drag torque on the body along +their axis), rotors 3 and 4 counter-clockwise; false: the other way round"),
        rotor_commands[ROTORS] = speed_commands(),
        tilt_commands[ROTORS] = tilt_commands(),
        wrench[ports::WRENCH] = ports::external_wrench(),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::Source),
        rotor_speeds[ROTORS] = speeds(),
        tilts[ROTORS] = tilts(),
        vehicle_derivatives[ports::VEHICLE_STATE] = ports::vehicle_state_derivatives(V::vehicle.i()),
        rotor_speed_derivatives[ROTORS] = derivatives(V::rotor_speeds.i(), "rotor_speed", "rad/s2"),
        tilt_derivatives[ROTORS] = derivatives(V::tilts.i(), "tilt", "rad/s"),
        roll = Variable::output("roll", "rad", "Roll angle phi (ZYX Euler)").display("deg"),
        pitch = Variable::output("pitch", "rad", "Pitch angle theta (ZYX Euler)").display("deg"),
        yaw = Variable::output("yaw", "rad", "Yaw angle psi (ZYX Euler), in (-pi, pi]").display("deg"),
        force_x = Variable::output("force_x", "N", "Rotor force, body x"),
        force_y = Variable::output("force_y", "N", "Rotor force, body y"),
        force_z = Variable::output("force_z", "N", "Rotor force, body z"),
    }
}

/// The plant model. All its data lives in the variable store.
#[derive(Clone, Debug, Default)]
pub struct TiltingQuadrotor;

const STATE: VehicleSlots = VehicleSlots(V::vehicle.i());
const DERIVATIVE: VehicleSlots = VehicleSlots(V::vehicle_derivatives.i());
const WRENCH: WrenchSlots = WrenchSlots(V::wrench.i());

fn vec3<T: Real>(v: &[T], at: usize) -> Vector3<T> {
    Vector3::new(v[at], v[at + 1], v[at + 2])
}

fn four<T: Real>(v: &[T], at: usize) -> [T; ROTORS] {
    std::array::from_fn(|k| v[at + k])
}

fn params<T: Real>(store: &Store, v: &[T]) -> TiltingParams<T> {
    TiltingParams {
        mass: v[V::mass.i()],
        inertia: vec3(v, V::Ixx.i()),
        arm_length: v[V::arm_length.i()],
        k_f: v[V::k_f.i()],
        k_m: v[V::k_m.i()],
        tau_motor: v[V::tau_motor.i()],
        w_min: v[V::w_min.i()],
        w_max: v[V::w_max.i()],
        tau_servo: v[V::tau_servo.i()],
        tilt_rate_max: v[V::tilt_rate_max.i()],
        tilt_max: v[V::tilt_max.i()],
        drag: vec3(v, V::drag_x.i()),
        rotational_drag: vec3(v, V::rot_drag_x.i()),
        gravity: v[V::g.i()],
        rotor_1_clockwise: store.booleans[V::rotor_1_clockwise.i()],
        k_norm: v[V::k_norm.i()],
    }
}

fn state<T: Real>(v: &[T]) -> TiltingState<T> {
    let [w, x, y, z] = STATE.quaternion(v);
    TiltingState {
        position: STATE.position(v),
        velocity: STATE.velocity(v),
        attitude: Quaternion::new(w, x, y, z),
        body_rates: STATE.rates(v),
        rotor_speeds: four(v, V::rotor_speeds.i()),
        tilts: four(v, V::tilts.i()),
    }
}

fn inputs<T: Real>(v: &[T]) -> TiltingInputs<T> {
    TiltingInputs {
        rotor_speed_cmd: four(v, V::rotor_commands.i()),
        tilt_cmd: four(v, V::tilt_commands.i()),
        force_ext: WRENCH.force(v),
        torque_ext: WRENCH.torque(v),
    }
}

impl Model for TiltingQuadrotor {
    const IDENTIFIER: &'static str = "TiltingQuadrotor";
    const DESCRIPTION: &'static str = "Seed 003's tilting (fully actuated) quadrotor: rigid body, four rotors each tilting about its arm, motor lag, tilt servos with lag, rate limit and bounds, translational and rotational drag, external wrench";

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-8,
            step_size: 1e-3,
        }
    }

    fn new() -> Self {
        Self
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_speed_range(store, V::w_min.i(), V::w_max.i())
    }

    fn initialize(&mut self, store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        super::normalize_quaternion(store, STATE.quaternion_slots())?;
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let x = state(v);
        let (d, force) = tilting_response(&params(store, v), &x, &inputs(v));
        DERIVATIVE.set_position(v, &d.position);
        DERIVATIVE.set_velocity(v, &d.velocity);
        DERIVATIVE.set_quaternion(v, [d.attitude.w, d.attitude.i, d.attitude.j, d.attitude.k]);
        DERIVATIVE.set_rates(v, &d.body_rates);
        v[V::rotor_speed_derivatives.i()..][..ROTORS].copy_from_slice(&d.rotor_speeds);
        v[V::tilt_derivatives.i()..][..ROTORS].copy_from_slice(&d.tilts);
        let angles = euler_zyx(&x.attitude);
        v[V::roll.i()..][..3].copy_from_slice(angles.as_slice());
        v[V::force_x.i()..][..3].copy_from_slice(force.as_slice());
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0031);
        (0..4)
            .map(|k| {
                let mut s = defaults.clone();
                s.booleans[V::rotor_1_clockwise.i()] = k % 2 == 0;
                let r = &mut s.reals;
                let state = V::vehicle.i();
                for slot in [0, 1, 2, 3, 4, 5, 10, 11, 12]
                    .map(|k| state + k)
                    .into_iter()
                    .chain((0..ports::WRENCH).map(|k| V::wrench.i() + k))
                {
                    r[slot] = rng.uniform(-2.0, 2.0);
                }
                for slot in STATE.quaternion_slots() {
                    r[slot] = rng.uniform(-1.0, 1.0);
                }
                for i in 0..ROTORS {
                    r[V::rotor_speeds.i() + i] = rng.uniform(200.0, 1000.0);
                    r[V::rotor_commands.i() + i] = rng.uniform(200.0, 1000.0);
                    r[V::tilts.i() + i] = rng.uniform(-0.5, 0.5);
                    // inside the rate limit at some points, beyond it at others
                    r[V::tilt_commands.i() + i] = r[V::tilts.i() + i] + rng.uniform(-0.2, 0.2) * (1 + 2 * k) as f64;
                }
                s
            })
            .collect()
    }
}
