//! The `HolocopterController` FMU: seed 003's holocopter control and allocation
//! ([`crate::control::holocopter`]) for the TiltingQuadrotor: the tracking family's reference
//! port plus the roll and pitch reference in, rotor speed and tilt commands out.
//!
//! Time: in Co-Simulation the law samples every `sample_period` with its inputs held (it has
//! no states); its outputs are always the law at the current inputs. Model Exchange: continuous.

use nalgebra::{Quaternion, Vector3};

use super::ports::{self, Role, VehicleSlots};
use super::tracking_ports::{self, ReferenceSlots};
use crate::control::holocopter::{Holocopter, HolocopterGains, TiltingModel, TiltingReference, TiltingVehicle};
use crate::math::attitude::{attitude_input, quaternion_from_euler, zero_attitude_warning};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::airframe::{Airframe, STANDARD_GRAVITY};
use crate::physics::tilting::{ROTOR_SENTENCES, ROTORS};
use crate::variable_table;

const AF: Airframe = Airframe::IRIS;

fn attitude_inputs(name: &'static str) -> [Variable; 3] {
    [
        Variable::input(
            format!("ref_{name}"),
            0.0,
            "rad",
            format!("Reference {name} (ZYX, world ENU to body FLU); from MissionTrajectory.ref_{name}"),
        )
        .display("deg"),
        Variable::input(format!("ref_{name}_rate"), 0.0, "rad/s", format!("Rate of ref_{name}")).display("deg/s"),
        Variable::input(
            format!("ref_{name}_acc"),
            0.0,
            "rad/s2",
            format!("Second derivative of ref_{name}"),
        )
        .display("deg/s2"),
    ]
}

fn commands(name: &'static str, unit: &'static str, what: &'static str) -> [Variable; ROTORS] {
    std::array::from_fn(|k| {
        Variable::output(
            format!("{name}_{}", k + 1),
            unit,
            format!(
                "{what} of {} (the TiltingQuadrotor's rotor numbering)",
                ROTOR_SENTENCES[k]
            ),
        )
    })
}

variable_table! {
    pub enum V {
        mass = Variable::parameter("mass", AF.mass, "kg", "Vehicle mass (TiltingQuadrotor default)").min(0.001).max(1000.0),
        g = Variable::parameter("g", STANDARD_GRAVITY, "m/s2", "Gravitational acceleration").min(0.0).max(100.0),
        Ixx = Variable::parameter("Ixx", AF.inertia[0], "kg.m2", "Inertia about body x (TiltingQuadrotor default)").min(1e-09).max(1000.0),
        Iyy = Variable::parameter("Iyy", AF.inertia[1], "kg.m2", "Inertia about body y (TiltingQuadrotor default)").min(1e-09).max(1000.0),
        Izz = Variable::parameter("Izz", AF.inertia[2], "kg.m2", "Inertia about body z (TiltingQuadrotor default)").min(1e-09).max(1000.0),
        arm_length = Variable::parameter("arm_length", AF.arm_length, "m", "Arm length l (TiltingQuadrotor default)").min(0.001).max(10.0),
        k_f = Variable::parameter("k_f", AF.k_f, "N.s2/rad2", "Rotor thrust coefficient (TiltingQuadrotor default)").min(1e-12).max(1.0),
        k_m = Variable::parameter("k_m", AF.k_m, "N.m.s2/rad2", "Rotor drag-torque coefficient (TiltingQuadrotor default)").min(0.0).max(1.0),
        w_min = Variable::parameter("w_min", AF.w_min, "rad/s", "Minimum rotor speed command (TiltingQuadrotor default)").min(0.0).max(100000.0),
        w_max = Variable::parameter("w_max", AF.w_max, "rad/s", "Maximum rotor speed command (TiltingQuadrotor default); must exceed w_min").min(0.0).max(100000.0),
        tilt_max = Variable::parameter("tilt_max", std::f64::consts::FRAC_PI_4, "rad", "Tilt command bound (TiltingQuadrotor default)").min(0.0).max(1.5).display("deg"),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Rotors 1 and 2 spin clockwise seen from above, 3 and 4 counter-clockwise; false: the other way round; must be the plant's"),
        sample_period = Variable::parameter("sample_period", 0.002, "s", "Co-Simulation: the law samples its inputs every sample_period; the outputs always follow the current inputs. Model Exchange: continuous").min(1e-5).max(1.0),
        gains[HolocopterGains::ROWS] = HolocopterGains::rows(),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_inputs(),
        ref_yaw_acc = Variable::input("ref_yaw_acc", 0.0, "rad/s2", "Second derivative of ref_yaw; from MissionTrajectory.ref_yaw_acc (0 when the source has none)").display("deg/s2"),
        roll_reference[3] = attitude_inputs("roll"),
        pitch_reference[3] = attitude_inputs("pitch"),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::From("TiltingQuadrotor")),
        rotor_commands[ROTORS] = commands("rotor_speed_cmd", "rad/s", "Speed command"),
        tilt_commands[ROTORS] = commands("tilt_cmd", "rad", "Tilt command"),
        force_cmd_x = Variable::output("force_cmd_x", "N", "Virtual force, body x (before the allocation's limits)"),
        force_cmd_y = Variable::output("force_cmd_y", "N", "Virtual force, body y"),
        force_cmd_z = Variable::output("force_cmd_z", "N", "Virtual force, body z"),
        torque_cmd_x = Variable::output("torque_cmd_x", "N.m", "Virtual torque, body x"),
        torque_cmd_y = Variable::output("torque_cmd_y", "N.m", "Virtual torque, body y"),
        torque_cmd_z = Variable::output("torque_cmd_z", "N.m", "Virtual torque, body z"),
        error_x = Variable::output("error_x", "m", "Position error ref_x - x"),
        error_y = Variable::output("error_y", "m", "Position error ref_y - y"),
        error_z = Variable::output("error_z", "m", "Position error ref_z - z"),
        attitude_error = Variable::output("attitude_error", "1", "|e_R|, Lee's attitude error (the sine of the angle between the attitude and its reference)"),
        allocation_saturated = Variable::output("allocation_saturated", "1", "1 when the allocation clamped a rotor's speed to [w_min, w_max] or its tilt to [-tilt_max, tilt_max] (rotor by rotor, no redistribution), else 0"),
    }
}

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());
const REFERENCE: ReferenceSlots = ReferenceSlots(V::reference.i());

/// The FMU; it has no state of its own.
#[derive(Clone, Debug, Default)]
pub struct HolocopterController;

fn vec3<T: Real>(v: &[T], at: usize) -> Vector3<T> {
    Vector3::new(v[at], v[at + 1], v[at + 2])
}

fn model<T: Real>(store: &Store, v: &[T]) -> TiltingModel<T> {
    TiltingModel {
        mass: v[V::mass.i()],
        gravity: v[V::g.i()],
        inertia: vec3(v, V::Ixx.i()),
        arm_length: v[V::arm_length.i()],
        k_f: v[V::k_f.i()],
        k_m: v[V::k_m.i()],
        w_min: v[V::w_min.i()],
        w_max: v[V::w_max.i()],
        tilt_max: v[V::tilt_max.i()],
        rotor_1_clockwise: store.booleans[V::rotor_1_clockwise.i()],
    }
}

fn reference<T: Real>(v: &[T]) -> TiltingReference<T> {
    let (yaw, yaw_rate) = REFERENCE.yaw(v);
    let (roll, pitch) = (V::roll_reference.i(), V::pitch_reference.i());
    TiltingReference {
        position: REFERENCE.position(v),
        velocity: REFERENCE.velocity(v),
        acceleration: REFERENCE.acceleration(v),
        eta: Vector3::new(v[roll], v[pitch], yaw),
        eta_dot: Vector3::new(v[roll + 1], v[pitch + 1], yaw_rate),
        eta_ddot: Vector3::new(v[roll + 2], v[pitch + 2], v[V::ref_yaw_acc.i()]),
    }
}

fn vehicle<T: Real>(v: &[T]) -> TiltingVehicle<T> {
    let [w, x, y, z] = VEHICLE.quaternion(v);
    TiltingVehicle {
        position: VEHICLE.position(v),
        velocity: VEHICLE.velocity(v),
        attitude: attitude_input(w, x, y, z),
        rates: VEHICLE.rates(v),
    }
}

impl Model for HolocopterController {
    const IDENTIFIER: &'static str = "HolocopterController";
    const DESCRIPTION: &'static str = "Seed 003's holocopter control for the TiltingQuadrotor: a virtual wrench from the position and full-attitude errors (Lee's SO(3) law), the seed's pseudo-inverse allocation to rotor speeds and tilts, clamped and flagged";

    fn variables() -> Vec<Variable> {
        variable_table()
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
        Self
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_speed_range(store, V::w_min.i(), V::w_max.i())
    }

    fn initialize(&mut self, _store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let law = Holocopter {
            gains: HolocopterGains::read(v, V::gains.i()),
            model: model(store, v),
        };
        let (x, r) = (vehicle(v), reference(v));
        let out = law.command(&x, &r, &Vector3::zeros());
        v[V::rotor_commands.i()..][..ROTORS].copy_from_slice(&out.rotor_speeds);
        v[V::tilt_commands.i()..][..ROTORS].copy_from_slice(&out.tilts);
        v[V::force_cmd_x.i()..][..3].copy_from_slice(out.force.as_slice());
        v[V::torque_cmd_x.i()..][..3].copy_from_slice(out.torque.as_slice());
        let error = r.position - x.position;
        v[V::error_x.i()..][..3].copy_from_slice(error.as_slice());
        v[V::attitude_error.i()] = out.attitude_error.norm();
        v[V::allocation_saturated.i()] = if out.saturated { T::one() } else { T::zero() };
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        zero_attitude_warning(w, x, y, z)
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one allocation computes every speed and tilt from the same wrench
        vec![(0..2 * ROTORS).map(|k| V::rotor_commands.i() + k).collect()]
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the clamp flag is a step function of the allocation (zero slope, so a probe by dual
        // numbers sees no dependency): it depends on all the commands depend on
        (0..2 * ROTORS)
            .map(|k| (V::allocation_saturated.i(), V::rotor_commands.i() + k))
            .collect()
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // tilted, turning, off the reference, both spins; the last far below the reference
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0032);
        (0..6)
            .map(|k| {
                let mut s = defaults.clone();
                s.booleans[V::rotor_1_clockwise.i()] = k % 2 == 0;
                let q: Quaternion<f64> =
                    quaternion_from_euler(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0));
                for (i, value) in VEHICLE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[i] = value;
                }
                for i in [0, 1, 2, 3, 4, 5, 10, 11, 12].map(|k| V::vehicle.i() + k) {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                for i in (V::reference.i()..V::reference.i() + tracking_ports::REFERENCE)
                    .chain(V::ref_yaw_acc.i()..V::pitch_reference.i() + 3)
                {
                    s.reals[i] += rng.uniform(-0.3, 0.3);
                }
                if k == 5 {
                    s.reals[V::reference.i() + 2] += 30.0;
                }
                s
            })
            .collect()
    }
}
