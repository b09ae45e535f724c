//! The `HolocopterController` FMU: seed 003's holocopter control and allocation
//! ([`crate::control::holocopter`]) for the TiltingQuadrotor: the tracking family's reference
//! port plus the roll and pitch reference in, rotor speed and tilt commands out.
//!
//! Time: in Co-Simulation the law samples every `sample_period` with its inputs held (it has
//! no states); its outputs are always the law at the current inputs. Model Exchange: continuous.

use nalgebra::{Quaternion, Vector3};

use super::ports::{self, Role, VehicleSlots};
use super::tilting_ports;
use super::tracking_ports::{self, ReferenceSlots};
use crate::control::holocopter::{Holocopter, HolocopterGains};
use crate::math::attitude::{quaternion_from_euler, zero_attitude_warning};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::tilting::ROTORS;
use crate::variable_table;

variable_table! {
    pub enum V {
        airframe[tilting_ports::AIRFRAME] = tilting_ports::airframe(),
        sample_period = Variable::parameter("sample_period", 0.002, "s", "Co-Simulation: the law samples its inputs every sample_period; the outputs always follow the current inputs. Model Exchange: continuous").min(1e-5).max(1.0),
        gains[HolocopterGains::ROWS] = HolocopterGains::rows(),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_inputs(),
        attitude_reference[tilting_ports::ATTITUDE_REFERENCE] = tilting_ports::attitude_reference(),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::From("TiltingQuadrotor")),
        commands[tilting_ports::COMMANDS] = tilting_ports::commands(""),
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
        super::check_speed_range(store, V::airframe.i() + 8, V::airframe.i() + 9)
    }

    fn initialize(&mut self, _store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let law = Holocopter {
            gains: HolocopterGains::read(v, V::gains.i()),
            model: tilting_ports::model(store, v, V::airframe.i()),
        };
        let x = tilting_ports::vehicle(v, VEHICLE);
        let r = tilting_ports::reference(v, REFERENCE, V::attitude_reference.i());
        let out = law.command(&x, &r, &Vector3::zeros());
        v[V::commands.i()..][..ROTORS].copy_from_slice(&out.rotor_speeds);
        v[V::commands.i() + ROTORS..][..ROTORS].copy_from_slice(&out.tilts);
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
        vec![(0..2 * ROTORS).map(|k| V::commands.i() + k).collect()]
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the clamp flag is a step function of the allocation (zero slope, so a probe by dual
        // numbers sees no dependency): it depends on all the commands depend on
        (0..2 * ROTORS)
            .map(|k| (V::allocation_saturated.i(), V::commands.i() + k))
            .collect()
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // tilted, turning, off the reference, both spins; the last far below the reference
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0032);
        (0..6)
            .map(|k| {
                let mut s = defaults.clone();
                s.booleans[V::airframe.i() + 11] = k % 2 == 0;
                let q: Quaternion<f64> =
                    quaternion_from_euler(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0));
                for (i, value) in VEHICLE.quaternion_slots().into_iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[i] = value;
                }
                for i in [0, 1, 2, 3, 4, 5, 10, 11, 12].map(|k| V::vehicle.i() + k) {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                for i in (V::reference.i()..V::reference.i() + tracking_ports::REFERENCE)
                    .chain(V::attitude_reference.i()..V::attitude_reference.i() + tilting_ports::ATTITUDE_REFERENCE)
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
