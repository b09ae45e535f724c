//! The `Quadrotor` FMU: the plant of docs/conventions.md (rigid body, four rotors with
//! first-order motor lag in a "+" or "x" layout, gravity, linear drag against the wind, ground
//! contact, optional ground and ceiling effect, external wrench). Equations:
//! [`crate::physics::quadrotor`], [`crate::physics::layout`], [`crate::physics::ground`].

use nalgebra::{Quaternion, Vector3};

use super::ports::{self, Role, VehicleSlots, WrenchSlots};
use crate::math::attitude::euler_zyx;
use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::airframe::{Airframe, STANDARD_GRAVITY};
use crate::physics::ground::{contact_indicator, hold_on_ground, touchdown, touches_down};
use crate::physics::layout::RotorLayout;
use crate::physics::quadrotor::{QuadrotorInputs, QuadrotorParams, QuadrotorState, quadrotor_response};
use crate::variable_table;

const AF: Airframe = Airframe::IRIS;
const G: f64 = STANDARD_GRAVITY;

/// Hover rotor speed of the default airframe, the default command and rotor speed start.
fn hover() -> f64 {
    AF.hover_speed(G)
}

variable_table! {
    pub enum V {
        mass = Variable::parameter("mass", AF.mass, "kg", "Vehicle mass (Iris, PX4 iris.sdf)").min(1e-3).max(1e3),
        Ixx = Variable::parameter("Ixx", AF.inertia[0], "kg.m2", "Moment of inertia about body x (Iris, PX4 iris.sdf)").min(1e-9).max(1e3),
        Iyy = Variable::parameter("Iyy", AF.inertia[1], "kg.m2", "Moment of inertia about body y (Iris, PX4 iris.sdf)").min(1e-9).max(1e3),
        Izz = Variable::parameter("Izz", AF.inertia[2], "kg.m2", "Moment of inertia about body z (Iris, PX4 iris.sdf)").min(1e-9).max(1e3),
        arm_length = Variable::parameter("arm_length", AF.arm_length, "m", "Distance l from the center to each rotor axis").min(1e-3).max(10.0),
        k_f = Variable::parameter("k_f", AF.k_f, "N.s2/rad2", "Rotor thrust coefficient, T_i = k_f w_i^2 (PX4 motorConstant)").min(1e-12).max(1.0),
        k_m = Variable::parameter("k_m", AF.k_m, "N.m.s2/rad2", "Rotor drag-torque coefficient, tau_i = k_m w_i^2 (PX4 momentConstant x k_f)").min(0.0).max(1.0),
        tau_motor = Variable::parameter("tau_motor", AF.tau_motor, "s", "Motor time constant of the first-order speed lag (PX4 timeConstantUp)").min(1e-4).max(10.0),
        w_min = Variable::parameter("w_min", AF.w_min, "rad/s", "Minimum rotor speed").min(0.0).max(1e5),
        w_max = Variable::parameter("w_max", AF.w_max, "rad/s", "Maximum rotor speed (PX4 maxRotVelocity); must exceed w_min").min(0.0).max(1e5),
        drag_x = Variable::parameter("drag_x", AF.drag[0], "N.s/m", "Linear air drag along body x (assumed value)").min(0.0).max(1e3),
        drag_y = Variable::parameter("drag_y", AF.drag[1], "N.s/m", "Linear air drag along body y (assumed value)").min(0.0).max(1e3),
        drag_z = Variable::parameter("drag_z", AF.drag[2], "N.s/m", "Linear air drag along body z (assumed value)").min(0.0).max(1e3),
        g = Variable::parameter("g", G, "m/s2", "Gravitational acceleration (standard gravity)").min(0.0).max(100.0),
        ground_effect = Variable::flag("ground_effect", false, "Apply seed 001's multirotor ground effect to the thrust"),
        ceiling_effect = Variable::flag("ceiling_effect", false, "Apply seed 001's ceiling effect to the thrust"),
        rotor_radius = Variable::parameter("rotor_radius", AF.rotor_radius, "m", "Rotor radius rho for ground/ceiling effect (10-inch propeller)").min(1e-3).max(5.0),
        rotor_spacing = Variable::parameter("rotor_spacing", AF.rotor_spacing, "m", "Distance d between adjacent rotor centers for the ground effect").min(1e-3).max(10.0),
        ceiling_height = Variable::parameter("ceiling_height", 10.0, "m", "Height of the ceiling for the ceiling effect (seed 001: 10 m)").min(0.0).max(1e4),
        ceiling_k1 = Variable::parameter("ceiling_k1", 6.924, "1", "Ceiling-effect constant k1 (seed 001, Sanchez-Cuevas 2017)").min(1e-3).max(1e3),
        ceiling_k2 = Variable::parameter("ceiling_k2", 3.782, "m", "Ceiling-effect constant k2 (seed 001, Sanchez-Cuevas 2017)").min(1e-3).max(1e3),
        k_norm = Variable::parameter("k_norm", 1.0, "1/s", "Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q").min(0.0).max(1e3),
        rotor_commands[ports::ROTORS] = ports::rotor_command_inputs("FollowController", hover()),
        wrench[ports::WRENCH] = ports::external_wrench(),
        wind_x = Variable::input("wind_x", 0.0, "m/s", "Wind velocity, world x"),
        wind_y = Variable::input("wind_y", 0.0, "m/s", "Wind velocity, world y"),
        wind_z = Variable::input("wind_z", 0.0, "m/s", "Wind velocity, world z"),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::Source),
        rotor_speeds[ports::ROTORS] = ports::rotor_speeds(hover()),
        vehicle_derivatives[ports::VEHICLE_STATE] = ports::vehicle_state_derivatives(V::vehicle.i()),
        rotor_speed_derivatives[ports::ROTORS] = ports::rotor_speed_derivatives(V::rotor_speeds.i()),
        roll = Variable::output("roll", "rad", "Roll angle phi (ZYX Euler)").display("deg"),
        pitch = Variable::output("pitch", "rad", "Pitch angle theta (ZYX Euler)").display("deg"),
        yaw = Variable::output("yaw", "rad", "Yaw angle psi (ZYX Euler), in (-pi, pi]").display("deg"),
        thrust = Variable::output("thrust", "N", "Total rotor thrust, including ground/ceiling effect"),
        ax = Variable::output("ax", "m/s2", "Acceleration, world x"),
        ay = Variable::output("ay", "m/s2", "Acceleration, world y"),
        az = Variable::output("az", "m/s2", "Acceleration, world z"),
        layout = Variable::text("layout", "+", "Rotor layout: '+' (rotor 1 on the nose, seed 000) or 'x' (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above, at arm_length from the center"),
        ground_contact = Variable::flag("ground_contact", true, "The ground z = 0 holds the vehicle: it rests there level while the net force points down and lifts off when the free vertical acceleration becomes positive; a landing and a takeoff are state events (ME) or are checked after every internal step (CS). Off: nothing stops a fall"),
        on_ground = Variable::discrete_flag("on_ground", "The vehicle rests on the ground (set by a touchdown, cleared by a takeoff)"),
        contact_indicator = Variable::local("contact_indicator", "1", "Event indicator of the ground contact: the height z [m] in flight, the free vertical acceleration [m/s2] on the ground; a landing and a takeoff are its sign changes (1 with ground_contact off)"),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Rotors 1 and 3 spin clockwise seen from above (their drag torque on the body is about +z), rotors 2 and 4 counter-clockwise; false: the other way round"),
    }
}

/// The plant model. All its data lives in the variable store.
#[derive(Clone, Debug, Default)]
pub struct Quadrotor;

const STATE: VehicleSlots = VehicleSlots(V::vehicle.i());
const DERIVATIVE: VehicleSlots = VehicleSlots(V::vehicle_derivatives.i());
const WRENCH: WrenchSlots = WrenchSlots(V::wrench.i());

fn vec3<T: Real>(v: &[T], at: usize) -> Vector3<T> {
    Vector3::new(v[at], v[at + 1], v[at + 2])
}

fn write3<T: Real>(v: &mut [T], at: usize, value: &Vector3<T>) {
    v[at..at + 3].copy_from_slice(value.as_slice());
}

impl Quadrotor {
    /// The plant's right-hand side at `v`: the state derivatives and, with `OUTPUTS`, the
    /// acceleration, the thrust and the contact indicator (everything but the Euler angles;
    /// an integrator stage needs the derivatives only).
    fn right_hand_side<T: Real, const OUTPUTS: bool>(store: &Store, v: &mut [T; V::COUNT]) {
        let params = Self::params(store, v);
        let response = quadrotor_response(&params, &Self::state(v), &Self::inputs(v));
        let mut d = response.derivative;
        let contact = store.booleans[V::ground_contact.i()];
        let on_ground = contact && store.booleans[V::on_ground.i()];
        if OUTPUTS {
            v[V::contact_indicator.i()] = if contact {
                contact_indicator(on_ground, STATE.position(v).z, d.velocity.z)
            } else {
                T::one()
            };
            v[V::thrust.i()] = response.thrust;
        }
        if on_ground {
            hold_on_ground(&mut d);
        }
        DERIVATIVE.set_position(v, &d.position);
        DERIVATIVE.set_velocity(v, &d.velocity);
        if OUTPUTS {
            write3(v, V::ax.i(), &d.velocity);
        }
        DERIVATIVE.set_quaternion(v, [d.attitude.w, d.attitude.i, d.attitude.j, d.attitude.k]);
        DERIVATIVE.set_rates(v, &d.body_rates);
        v[V::rotor_speed_derivatives.i()..][..ports::ROTORS].copy_from_slice(&d.rotor_speeds);
    }

    fn params<T: Real>(store: &Store, v: &[T]) -> QuadrotorParams<T> {
        QuadrotorParams {
            mass: v[V::mass.i()],
            inertia: vec3(v, V::Ixx.i()),
            arm_length: v[V::arm_length.i()],
            rotors: RotorLayout::from_parameters(
                &store.strings[V::layout.i()],
                store.booleans[V::rotor_1_clockwise.i()],
            ),
            k_f: v[V::k_f.i()],
            k_m: v[V::k_m.i()],
            tau_motor: v[V::tau_motor.i()],
            w_min: v[V::w_min.i()],
            w_max: v[V::w_max.i()],
            drag: vec3(v, V::drag_x.i()),
            gravity: v[V::g.i()],
            ground_effect: store.booleans[V::ground_effect.i()],
            ceiling_effect: store.booleans[V::ceiling_effect.i()],
            rotor_radius: v[V::rotor_radius.i()],
            rotor_spacing: v[V::rotor_spacing.i()],
            ceiling_height: v[V::ceiling_height.i()],
            ceiling_k1: v[V::ceiling_k1.i()],
            ceiling_k2: v[V::ceiling_k2.i()],
            k_norm: v[V::k_norm.i()],
        }
    }

    fn state<T: Real>(v: &[T]) -> QuadrotorState<T> {
        QuadrotorState {
            position: STATE.position(v),
            velocity: STATE.velocity(v),
            attitude: {
                let [w, x, y, z] = STATE.quaternion(v);
                Quaternion::new(w, x, y, z)
            },
            body_rates: STATE.rates(v),
            rotor_speeds: std::array::from_fn(|k| v[V::rotor_speeds.i() + k]),
        }
    }

    fn write_state(v: &mut [f64], x: &QuadrotorState<f64>) {
        STATE.set_position(v, &x.position);
        STATE.set_velocity(v, &x.velocity);
        STATE.set_quaternion(v, [x.attitude.w, x.attitude.i, x.attitude.j, x.attitude.k]);
        STATE.set_rates(v, &x.body_rates);
        v[V::rotor_speeds.i()..][..ports::ROTORS].copy_from_slice(&x.rotor_speeds);
    }

    fn inputs<T: Real>(v: &[T]) -> QuadrotorInputs<T> {
        QuadrotorInputs {
            rotor_speed_cmd: std::array::from_fn(|k| v[V::rotor_commands.i() + k]),
            force_ext: WRENCH.force(v),
            torque_ext: WRENCH.torque(v),
            wind: vec3(v, V::wind_x.i()),
        }
    }
}

impl Model for Quadrotor {
    const IDENTIFIER: &'static str = "Quadrotor";
    const DESCRIPTION: &'static str = "Quadrotor plant: rigid body, four rotors with first-order motor lag ('+' or 'x' layout), drag, wind, ground contact, optional ground/ceiling effect";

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
        super::check_layout(&store.strings[V::layout.i()])?;
        super::check_speed_range(store, V::w_min.i(), V::w_max.i())
    }

    fn initialize(&mut self, store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        super::normalize_quaternion(store, STATE.quaternion_slots())?;
        // a vehicle that starts on (or under) the ground rests there from the start
        self.update_discrete_states(store);
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        // the store has one slot per row: as a fixed-size array the slots need no bounds checks
        if let Some(v) = v.first_chunk_mut::<{ V::COUNT }>() {
            Self::right_hand_side::<T, true>(store, v);
            let angles = euler_zyx(&Self::state(v).attitude);
            write3(v, V::roll.i(), &angles);
        }
    }

    fn derivatives(&self, store: &Store, v: &mut [f64]) {
        if let Some(v) = v.first_chunk_mut::<{ V::COUNT }>() {
            Self::right_hand_side::<f64, false>(store, v);
        }
    }

    fn event_indicators() -> Vec<usize> {
        vec![V::contact_indicator.i()]
    }

    /// The ground contact's discrete update: a touchdown rests the vehicle on the ground
    /// (see [`crate::physics::ground`]) unless it would lift off at once; a vehicle on the
    /// ground lifts off when its free vertical acceleration is positive.
    fn update_discrete_states(&self, store: &mut Store) {
        if !store.booleans[V::ground_contact.i()] {
            return;
        }
        let on_ground = store.booleans[V::on_ground.i()];
        let (position, velocity) = (STATE.position(&store.reals), STATE.velocity(&store.reals));
        if !on_ground && !touches_down(position.z, velocity.z) {
            return;
        }
        if !on_ground {
            let landed = touchdown(&Self::state(&store.reals));
            Self::write_state(&mut store.reals, &landed);
        }
        let params = Self::params(store, &store.reals);
        let free = quadrotor_response(&params, &Self::state(&store.reals), &Self::inputs(&store.reals));
        // lift-off once the free acceleration is positive: the indicator's sign change from
        // <= 0 to > 0 is the ME event, so CS uses the same rule
        store.booleans[V::on_ground.i()] = free.derivative.velocity.z <= 0.0;
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        let r = &store.reals;
        let (z, velocity, rates) = (STATE.position(r).z, STATE.velocity(r), STATE.rates(r));
        if store.booleans[V::on_ground.i()]
            && (z != 0.0 || velocity.iter().chain(rates.iter()).any(|&value| value != 0.0))
        {
            return Err(ModelError::Failed(format!(
                "on_ground is set, but the vehicle is at z = {z} m moving at ({}, {}, {}) m/s, rates ({}, {}, {}) rad/s: a vehicle on the ground is at z = 0 and at rest",
                velocity.x, velocity.y, velocity.z, rates.x, rates.y, rates.z
            )));
        }
        Ok(())
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0001);
        (0..4)
            .map(|k| {
                let mut s = defaults.clone();
                super::vary_rotor_layout(&mut s, V::layout.i(), V::rotor_1_clockwise.i(), k);
                s.booleans[V::ground_effect.i()] = true;
                s.booleans[V::ceiling_effect.i()] = true;
                let r = &mut s.reals;
                let state = V::vehicle.i();
                let wind = V::wind_x.i();
                for slot in [0, 1, 3, 4, 5, 10, 11, 12]
                    .map(|k| state + k)
                    .into_iter()
                    .chain([wind, wind + 1, wind + 2])
                    .chain((0..ports::WRENCH).map(|k| V::wrench.i() + k))
                {
                    r[slot] = rng.uniform(-2.0, 2.0);
                }
                r[state + VehicleSlots::Z] = rng.uniform(0.3, 2.0);
                for slot in STATE.quaternion_slots() {
                    r[slot] = rng.uniform(-1.0, 1.0);
                }
                for i in 0..ports::ROTORS {
                    r[V::rotor_speeds.i() + i] = rng.uniform(200.0, 1000.0);
                    r[V::rotor_commands.i() + i] = rng.uniform(200.0, 1000.0);
                }
                if k == 3 {
                    // on the ground: the contact indicator is the free vertical acceleration
                    s.booleans[V::on_ground.i()] = true;
                }
                s
            })
            .collect()
    }
}
