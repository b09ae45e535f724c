//! The tracking family: one FMU interface for every tracking law of [`crate::control`]. Every
//! member reads the same reference ([`tracking_ports::reference_inputs`]) and vehicle state and
//! writes the same rotor speed commands, commanded wrench, desired attitude and errors, so a
//! reference source or a plant connects to any member unchanged. A member is one file that
//! names its law ([`TrackerLaw`]): its identifier, its gain rows and how to build the law.
//!
//! Table: this file's rows, then the law's gains (at [`V::COUNT`]), then the law's integral
//! state and its derivative when it has one.
//!
//! Time: in Co-Simulation the law samples every `sample_period` with its inputs held and steps
//! its states by forward Euler over the period; its outputs are always the law at the current
//! inputs and states (set an input and they follow, between samples too). Model Exchange is the
//! continuous-time law.

use std::fmt::Debug;

use super::ports::{self, Role, VehicleSlots};
use super::tracking_ports::{self, ReferenceSlots};
use crate::control::airframe_model::AirframeModel;
use crate::control::tracking::{Reference, TrackingLaw, VehicleState};
use crate::math::attitude::{attitude_input, quaternion_from_euler, zero_attitude_warning};
use crate::math::rng::SplitMix64;
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::layout::RotorLayout;
use crate::physics::vehicle::Vehicle;
use crate::variable_table;

variable_table! {
    pub enum V {
        airframe[AirframeModel::ROWS] = AirframeModel::rows(),
        sample_period = Variable::parameter("sample_period", 0.002, "s", "Co-Simulation: the law samples its inputs and steps its states (forward Euler) every sample_period; the outputs always follow the current inputs. Model Exchange: continuous").min(1e-5).max(1.0),
        mixer[tracking_ports::MIXER] = tracking_ports::mixer_layout(),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_inputs(),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::From("Quadrotor")),
        rotor_commands[ports::ROTORS] = ports::rotor_command_outputs(),
        wrench[tracking_ports::WRENCH_COMMAND] = tracking_ports::wrench_command_outputs(),
        roll_des = Variable::output("roll_des", "rad", "Desired roll (ZYX) of the law's attitude command").display("deg"),
        pitch_des = Variable::output("pitch_des", "rad", "Desired pitch (ZYX) of the law's attitude command").display("deg"),
        yaw_des = Variable::output("yaw_des", "rad", "Desired yaw (ZYX) of the law's attitude command").display("deg"),
        error_x = Variable::output("error_x", "m", "Position error ref_x - x"),
        error_y = Variable::output("error_y", "m", "Position error ref_y - y"),
        error_z = Variable::output("error_z", "m", "Position error ref_z - z"),
    }
}

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());
const REFERENCE: ReferenceSlots = ReferenceSlots(V::reference.i());
/// Where the law's gains start.
const GAINS: usize = V::COUNT;

/// One member of the family: a tracking law of [`crate::control`] and its FMU name.
pub trait TrackerLaw: Clone + Debug + Default + Send + Sync + 'static {
    /// The FMU's `modelIdentifier`.
    const IDENTIFIER: &'static str;
    /// One sentence for the modelDescription.
    const DESCRIPTION: &'static str;
    /// How many gain rows [`TrackerLaw::gain_rows`] returns.
    const GAINS: usize;
    /// True when the law has an altitude integral state (its `integral` argument).
    const INTEGRAL: bool;
    /// The law's gains (parameters).
    fn gain_rows() -> Vec<Variable>;
    /// The law from its gains (`gains[..Self::GAINS]`) and the airframe model.
    fn law<T: Real>(gains: &[T], airframe: AirframeModel<T>) -> impl TrackingLaw<T>;
}

/// The FMU of law `L`; its state lives in the store.
#[derive(Clone, Debug, Default)]
pub struct Tracker<L: TrackerLaw>(L);

impl<L: TrackerLaw> Tracker<L> {
    /// The slot of the integral state (a law with one), and of its derivative.
    const INTEGRAL_SLOTS: (usize, usize) = (GAINS + L::GAINS, GAINS + L::GAINS + 1);

    fn table() -> Vec<Variable> {
        let mut table = variable_table();
        table.extend(L::gain_rows());
        if L::INTEGRAL {
            let (state, _) = Self::INTEGRAL_SLOTS;
            table.push(Variable::local_state(
                "altitude_integral",
                0.0,
                "m.s",
                "State: integral of the altitude error",
            ));
            table.push(Variable::derivative(
                "der(altitude_integral)",
                state,
                "m",
                "Altitude error (anti-windup applied)",
            ));
        }
        table
    }
}

fn rotor_layout(store: &Store) -> RotorLayout {
    RotorLayout::from_parameters(&store.strings[V::mixer.i()], store.booleans[V::mixer.i() + 1])
}

fn vehicle_state<T: Real>(v: &[T]) -> VehicleState<T> {
    let [w, x, y, z] = VEHICLE.quaternion(v);
    VehicleState {
        position: VEHICLE.position(v),
        velocity: VEHICLE.velocity(v),
        attitude: attitude_input(w, x, y, z),
        rates: VEHICLE.rates(v),
    }
}

fn reference<T: Real>(v: &[T]) -> Reference<T> {
    let velocity = REFERENCE.velocity(v);
    let (yaw, yaw_rate) = REFERENCE.yaw(v);
    Reference {
        position: REFERENCE.position(v),
        velocity: [velocity.x, velocity.y],
        shift: [T::zero(); 2],
        yaw,
        yaw_rate,
    }
}

impl<L: TrackerLaw> Model for Tracker<L> {
    const IDENTIFIER: &'static str = L::IDENTIFIER;
    const DESCRIPTION: &'static str = L::DESCRIPTION;

    fn variables() -> Vec<Variable> {
        Self::table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-8,
            step_size: 0.002,
        }
    }

    fn new() -> Self {
        Self(L::default())
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_layout(&store.strings[V::mixer.i()])?;
        AirframeModel::read(&store.reals, V::airframe.i()).check()
    }

    fn initialize(&mut self, _store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let airframe = AirframeModel::read(v, V::airframe.i());
        let (x, r) = (vehicle_state(v), reference(v));
        let (state, derivative) = Self::INTEGRAL_SLOTS;
        let integral = if L::INTEGRAL { v[state] } else { T::zero() };
        let tracked = {
            let law = L::law(&v[GAINS..], airframe);
            let acceleration = law.acceleration(&x, &r);
            law.wrench(&x, &r, acceleration, integral)
        };
        let wrench = tracked.wrench;
        let mixed = airframe.rotor_craft(rotor_layout(store)).allocate(&wrench);
        v[V::rotor_commands.i()..][..ports::ROTORS].copy_from_slice(&mixed.commands);
        let error = r.position - x.position;
        let outputs = [
            (V::wrench.i(), wrench.thrust),
            (V::wrench.i() + 1, wrench.torque.x),
            (V::wrench.i() + 2, wrench.torque.y),
            (V::wrench.i() + 3, wrench.torque.z),
            (V::roll_des.i(), tracked.roll_des),
            (V::pitch_des.i(), tracked.pitch_des),
            (V::yaw_des.i(), tracked.yaw_des),
            (V::error_x.i(), error.x),
            (V::error_y.i(), error.y),
            (V::error_z.i(), error.z),
        ];
        for (slot, value) in outputs {
            v[slot] = value;
        }
        if L::INTEGRAL {
            v[derivative] = tracked.integral_rate;
        }
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        zero_attitude_warning(w, x, y, z)
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one priority mixer computes all four commands from the same thrust and torques
        vec![(0..ports::ROTORS).map(|k| V::rotor_commands.i() + k).collect()]
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // tilted, turning, off the reference, in both layouts and spins, so every term of
        // the law and the mixer shows
        let mut rng = SplitMix64::new(0x5eed_0007);
        (0..4)
            .map(|k| {
                let mut s = defaults.clone();
                super::vary_rotor_layout(&mut s, V::mixer.i(), V::mixer.i() + 1, k);
                let q = quaternion_from_euler(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-1.0, 1.0));
                for (i, value) in VEHICLE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[i] = value;
                }
                let vehicle = V::vehicle.i();
                for i in [0, 1, 3, 4, 5, 10, 11, 12].map(|k| vehicle + k) {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                for i in V::reference.i()..V::reference.i() + tracking_ports::REFERENCE {
                    s.reals[i] += rng.uniform(-0.5, 0.5);
                }
                if L::INTEGRAL {
                    s.reals[Self::INTEGRAL_SLOTS.0] = rng.uniform(-0.2, 0.2);
                }
                s
            })
            .collect()
    }
}
