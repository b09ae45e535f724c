//! The tracking family: one FMU interface for every tracking law of [`crate::control`]. Every
//! member reads the same reference ([`tracking_ports::reference_inputs`]) and vehicle state and
//! writes the same rotor speed commands, commanded wrench, desired attitude and errors, so a
//! reference source or a plant connects to any member unchanged. A member is one file that
//! names its law ([`TrackerLaw`]): its identifier, its gain rows and how to build the law.
//!
//! Table: this file's rows, then the law's gains (at [`V::COUNT`]), then the law's own
//! continuous states (the cascade's altitude integral, the ASMC's bound estimates) and their
//! derivatives.
//!
//! Time: in Co-Simulation the law samples every `sample_period` with its inputs held and steps
//! its states by forward Euler over the period; its outputs are always the law at the current
//! inputs and states (set an input and they follow, between samples too). Model Exchange is the
//! continuous-time law.

use std::fmt::Debug;

use nalgebra::{Vector3, Vector6};

use super::ports::{self, Role, VehicleSlots};
use super::tracking_ports::{self, ReferenceSlots};
use crate::control::airframe_model::AirframeModel;
use crate::control::eso::{EsoGains, EsoStates, ExtendedStateObserver, euler_spectral_radius};
use crate::control::tracking::{ExternalWrench, LAW_STATES, Reference, TrackingLaw, VehicleState, no_law_states};
use crate::control::wrench_estimator::{EstimatorGains, EstimatorStates, EulerState, ORDER, WrenchEstimator};
use crate::math::attitude::{attitude_input, euler_singularity_warning, quaternion_from_euler, zero_attitude_warning};
use crate::math::rng::SplitMix64;
use crate::model::{CoSim, Context, DefaultExperiment, Kind, Model, ModelError, Real, Store, Variable};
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
        wrench_estimator = Variable::flag("wrench_estimator", false, "Seed 001's momentum-based external-wrench estimator (order r = 2): on, the law cancels the estimated force and torque; off, its states hold and the estimates read 0"),
        estimator_gains[EstimatorGains::ROWS] = EstimatorGains::rows(),
        estimator[tracking_ports::ESTIMATOR_STATES] = tracking_ports::estimator_states(),
        der_estimator[tracking_ports::ESTIMATOR_STATES] = tracking_ports::estimator_state_derivatives(V::estimator.i()),
        estimate[tracking_ports::ESTIMATED_WRENCH] = tracking_ports::estimated_wrench_outputs(),
        eso = Variable::flag("eso", false, "Seed 002's extended state observer of the lumped attitude disturbance: on, the law cancels the torque J D_hat (with wrench_estimator on too, the estimator gives the force and the observer the torque); off, its states hold"),
        eso_gains[EsoGains::ROWS] = EsoGains::rows(),
        eso_states[tracking_ports::ESO_STATES] = tracking_ports::eso_states(),
        der_eso[tracking_ports::ESO_STATES] = tracking_ports::eso_state_derivatives(V::eso_states.i()),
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
    /// How many continuous states the law keeps (at most [`LAW_STATES`]; its `states` argument).
    const STATES: usize;
    /// True when the law maps body rates to ZYX Euler-angle rates (Q(eta)^-1, singular at
    /// pitch +-90 deg; its `euler_rates` argument): the FMU warns near the singularity.
    const EULER_RATES: bool;
    /// The default of `est_c0_torque` for this law (its `est_c0_torque` argument).
    const EST_C0_TORQUE: f64;
    /// The law's gains (parameters).
    fn gain_rows() -> Vec<Variable>;
    /// The law's states, then their derivatives (`STATES` of each), the states from table
    /// index `first`.
    fn state_rows(first: usize) -> Vec<Variable>;
    /// The law from its gains (`gains[..Self::GAINS]`) and the airframe model.
    fn law<T: Real>(gains: &[T], airframe: AirframeModel<T>) -> impl TrackingLaw<T>;
}

/// The FMU of law `L`; its state lives in the store.
#[derive(Clone, Debug, Default)]
pub struct Tracker<L: TrackerLaw>(L);

impl<L: TrackerLaw> Tracker<L> {
    /// The slots of the law's first state and of its derivative.
    const STATE_SLOTS: (usize, usize) = {
        // a law keeps at most LAW_STATES states (a member with more fails to compile)
        assert!(L::STATES <= LAW_STATES);
        (GAINS + L::GAINS, GAINS + L::GAINS + L::STATES)
    };

    fn table() -> Vec<Variable> {
        let mut table = variable_table();
        // the member's own torque pole (EstimatorGains' est_c0_torque row)
        let torque_pole = table.iter_mut().find(|v| v.name == "est_c0_torque");
        if let Some(Kind::Real { start, .. }) = torque_pole.map(|v| &mut v.kind) {
            *start = Some(L::EST_C0_TORQUE);
        }
        table.extend(L::gain_rows());
        table.extend(L::state_rows(Self::STATE_SLOTS.0));
        table
    }
}

/// The cascade's one state, the altitude integral, and its derivative.
pub fn altitude_integral_rows(first: usize) -> Vec<Variable> {
    vec![
        Variable::local_state("altitude_integral", 0.0, "m.s", "State: integral of the altitude error"),
        Variable::derivative(
            "der(altitude_integral)",
            first,
            "m",
            "Altitude error (anti-windup applied)",
        ),
    ]
}

/// A law without states.
pub fn no_state_rows(_first: usize) -> Vec<Variable> {
    Vec::new()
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
    let (yaw, yaw_rate) = REFERENCE.yaw(v);
    Reference {
        position: REFERENCE.position(v),
        velocity: REFERENCE.velocity(v),
        acceleration: REFERENCE.acceleration(v),
        jerk: REFERENCE.jerk(v),
        shift: [T::zero(); 2],
        yaw,
        yaw_rate,
        yaw_acceleration: T::zero(),
        compensation: None,
    }
}

fn estimator_states<T: Real>(v: &[T]) -> EstimatorStates<T> {
    EstimatorStates {
        stages: std::array::from_fn(|j| Vector6::from_fn(|k, _| v[V::estimator.i() + 6 * j + k])),
    }
}

fn eso_states<T: Real>(v: &[T]) -> EsoStates<T> {
    let at = V::eso_states.i();
    EsoStates {
        rates: Vector3::new(v[at], v[at + 1], v[at + 2]),
        disturbance: Vector3::new(v[at + 3], v[at + 4], v[at + 5]),
    }
}

fn estimator<T: Real>(v: &[T], airframe: AirframeModel<T>) -> WrenchEstimator<T> {
    WrenchEstimator {
        gains: EstimatorGains::read(v, V::estimator_gains.i()),
        airframe,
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
        AirframeModel::read(&store.reals, V::airframe.i()).check()?;
        // forward Euler at the sample period keeps the estimator's double poles at -c0 stable
        // and without overshoot only while c0 T <= 1
        let period = store.reals[V::sample_period.i()];
        let poles = EstimatorGains::read(&store.reals, V::estimator_gains.i());
        for (name, c0) in [("est_c0", poles.est_c0), ("est_c0_torque", poles.est_c0_torque)] {
            if store.booleans[V::wrench_estimator.i()] && c0 * period > 1.0 {
                return Err(ModelError::invalid(
                    name,
                    c0,
                    format!(
                        "{name} x sample_period = {} must not exceed 1 (the estimator steps by forward Euler at sample_period = {period} s)",
                        c0 * period
                    ),
                ));
            }
        }
        if store.booleans[V::eso.i()] {
            let gains = EsoGains::read(&store.reals, V::eso_gains.i());
            let radius = euler_spectral_radius(&gains, period);
            if radius.is_nan() || radius >= 1.0 {
                return Err(ModelError::invalid(
                    "eso_beta1",
                    gains.eso_beta1,
                    format!(
                        "the extended state observer steps by forward Euler at sample_period = {period} s, and its error poles lie at |z| = {radius} >= 1 with eso_beta1 = {} and eso_beta2 = {}: lower the gains or the period",
                        gains.eso_beta1, gains.eso_beta2
                    ),
                ));
            }
        }
        Ok(())
    }

    fn initialize(&mut self, _store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        // the estimator's states start where they are set (0: the momentum of a vehicle at rest;
        // WrenchEstimator::initial_states gives the momentum of a moving start)
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let airframe = AirframeModel::read(v, V::airframe.i());
        let (x, mut r) = (vehicle_state(v), reference(v));
        let (estimator, states) = (estimator(v, airframe), estimator_states(v));
        let estimating = store.booleans[V::wrench_estimator.i()];
        let euler = estimating.then(|| EulerState::of(&x));
        let estimate = match &euler {
            Some(euler) => WrenchEstimator::estimate(&states, euler),
            None => ExternalWrench::zero(),
        };
        if estimating {
            r.compensation = Some(estimate);
        }
        let observing = store.booleans[V::eso.i()];
        let observer = ExtendedStateObserver {
            gains: EsoGains::read(v, V::eso_gains.i()),
            airframe,
        };
        let observed = eso_states(v);
        if observing {
            let mut compensation = r.compensation_or_zero();
            compensation.torque = observer.compensation(&observed);
            r.compensation = Some(compensation);
        }
        let (state, derivative) = Self::STATE_SLOTS;
        let mut law_states = no_law_states();
        law_states[..L::STATES].copy_from_slice(&v[state..state + L::STATES]);
        let tracked = {
            let law = L::law(&v[GAINS..], airframe);
            let acceleration = law.acceleration(&x, &r, &law_states);
            law.wrench(&x, &r, acceleration, &law_states)
        };
        let wrench = tracked.wrench;
        let rotors = airframe.rotor_craft(rotor_layout(store));
        let mixed = rotors.allocate(&wrench);
        v[V::rotor_commands.i()..][..ports::ROTORS].copy_from_slice(&mixed.commands);
        // the estimator models the wrench the commanded rotor speeds give (the mixer's limits
        // applied; the motor lag is left to the estimate)
        let applied = (estimating || observing).then(|| rotors.forward(&mixed.commands));
        let rates = match (&euler, &applied) {
            (Some(euler), Some(applied)) => estimator.derivatives(&states, &x, euler, applied).stages,
            _ => [Vector6::zeros(); ORDER],
        };
        let observer_rates = match (observing, &applied) {
            (true, Some(applied)) => observer.derivatives(&observed, &x.rates, &applied.torque),
            _ => EsoStates {
                rates: Vector3::zeros(),
                disturbance: Vector3::zeros(),
            },
        };
        v[V::der_eso.i()..][..3].copy_from_slice(observer_rates.rates.as_slice());
        v[V::der_eso.i() + 3..][..3].copy_from_slice(observer_rates.disturbance.as_slice());
        for (j, stage) in rates.iter().enumerate() {
            v[V::der_estimator.i() + 6 * j..][..6].copy_from_slice(stage.as_slice());
        }
        let estimated = [estimate.force, estimate.torque];
        v[V::estimate.i()..][..3].copy_from_slice(estimated[0].as_slice());
        v[V::estimate.i() + 3..][..3].copy_from_slice(estimated[1].as_slice());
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
        v[derivative..derivative + L::STATES].copy_from_slice(&tracked.state_rates[..L::STATES]);
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        let user = if L::EULER_RATES {
            Some(L::IDENTIFIER)
        } else {
            store.booleans[V::wrench_estimator.i()].then_some("the wrench estimator")
        };
        zero_attitude_warning(w, x, y, z).or_else(|| user.and_then(|user| euler_singularity_warning(w, x, y, z, user)))
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one priority mixer computes all four commands from the same thrust and torques
        vec![(0..ports::ROTORS).map(|k| V::rotor_commands.i() + k).collect()]
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the estimator's rates are a function of the rotor commands (the wrench they give),
        // the vehicle state and its own states: they depend on all the commands depend on
        // (the mixer's saturation, which a probe rarely reaches, couples every torque in)
        let estimator = (0..tracking_ports::ESTIMATOR_STATES).map(|k| V::der_estimator.i() + k);
        let observer = (0..tracking_ports::ESO_STATES).map(|k| V::der_eso.i() + k);
        estimator
            .chain(observer)
            .flat_map(|d| (0..ports::ROTORS).map(move |r| (d, V::rotor_commands.i() + r)))
            .collect()
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // tilted, turning, off the reference, in both layouts and spins, so every term of
        // the law and the mixer shows; the last four far below the reference, so the mixer
        // saturates
        let mut rng = SplitMix64::new(0x5eed_0007);
        (0..8)
            .map(|k| {
                let mut s = defaults.clone();
                super::vary_rotor_layout(&mut s, V::mixer.i(), V::mixer.i() + 1, k % 4);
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
                for k in 0..L::STATES {
                    s.reals[Self::STATE_SLOTS.0 + k] = rng.uniform(-0.2, 0.2);
                }
                if k >= 4 {
                    s.reals[V::reference.i() + 2] += 8.0;
                }
                // the estimator on at most points, its states away from 0
                s.booleans[V::wrench_estimator.i()] = k % 4 >= 1;
                for i in V::estimator.i()..V::estimator.i() + tracking_ports::ESTIMATOR_STATES {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                // the observer on at half the points, alone and with the estimator
                s.booleans[V::eso.i()] = k % 2 == 0;
                for i in V::eso_states.i()..V::eso_states.i() + tracking_ports::ESO_STATES {
                    s.reals[i] = rng.uniform(-0.5, 0.5);
                }
                s
            })
            .collect()
    }
}

/// Declares a member of the family: `$fmu`, the FMU of law `$law { gains: $gains, airframe }`.
#[macro_export]
macro_rules! tracker_member {
    ($(#[$doc:meta])* $fmu:ident = $law:ident<$gains:ident> {
        identifier: $identifier:expr,
        description: $description:expr,
        states: $states:expr, $state_rows:path,
        euler_rates: $euler_rates:expr,
        est_c0_torque: $est_c0_torque:expr $(,)?
    }) => {
        $(#[$doc])*
        #[derive(Clone, Debug, Default)]
        pub struct Member;

        impl $crate::fmus::tracker::TrackerLaw for Member {
            const IDENTIFIER: &'static str = $identifier;
            const DESCRIPTION: &'static str = $description;
            const GAINS: usize = $gains::<f64>::ROWS;
            const STATES: usize = $states;
            const EULER_RATES: bool = $euler_rates;
            const EST_C0_TORQUE: f64 = $est_c0_torque;

            fn gain_rows() -> Vec<$crate::model::Variable> {
                $gains::<f64>::rows().to_vec()
            }

            fn state_rows(first: usize) -> Vec<$crate::model::Variable> {
                $state_rows(first)
            }

            fn law<T: $crate::model::Real>(
                gains: &[T],
                airframe: $crate::control::airframe_model::AirframeModel<T>,
            ) -> impl $crate::control::tracking::TrackingLaw<T> {
                $law {
                    gains: $gains::read(gains, 0),
                    airframe,
                }
            }
        }

        /// The FMU.
        pub type $fmu = $crate::fmus::tracker::Tracker<Member>;
    };
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::fmus::geometric_tracker::GeometricTracker;
    use crate::fmus::hierarchical_tracker::HierarchicalTracker;
    use crate::fmus::passivity_tracker::PassivityTracker;

    /// The warning of model `M` with the vehicle pitched `pitch_deg` (and yawed, rolled a
    /// little, so the pitch is read from a general quaternion), the estimator on or off.
    fn warning<M: Model>(pitch_deg: f64, estimator: bool) -> Option<String> {
        let mut store = Store::from_table(&M::variables());
        let q = quaternion_from_euler(0.1, pitch_deg.to_radians(), 0.7);
        // any non-zero norm is a rotation: the warning reads the pitch of the normalized one
        let scaled = [q.w, q.i, q.j, q.k].map(|c| 3.0 * c);
        for (i, value) in VEHICLE.quaternion_slots().into_iter().zip(scaled) {
            store.reals[i] = value;
        }
        store.booleans[V::wrench_estimator.i()] = estimator;
        M::new().input_warning(&store)
    }

    /// The start of `est_c0_torque` in model `M`'s table.
    fn torque_pole<M: Model>() -> Option<f64> {
        M::variables()
            .iter()
            .find(|v| v.name == "est_c0_torque")
            .and_then(|v| match v.kind {
                Kind::Real { start, .. } => start,
                _ => None,
            })
    }

    #[test]
    fn each_member_starts_its_torque_pole_at_its_own_value() {
        // the table finds the row by name: a renamed row would leave every member at 10
        assert_eq!(torque_pole::<crate::fmus::cascade_tracker::CascadeTracker>(), Some(7.0));
        assert_eq!(torque_pole::<GeometricTracker>(), Some(10.0));
        assert_eq!(torque_pole::<HierarchicalTracker>(), Some(10.0));
        assert_eq!(torque_pole::<PassivityTracker>(), Some(10.0));
    }

    #[test]
    fn a_member_that_uses_euler_rates_warns_near_pitch_90_degrees() {
        for pitch in [-85.0, 85.0] {
            for estimator in [false, true] {
                let message = warning::<HierarchicalTracker>(pitch, estimator).unwrap();
                assert!(message.contains(&format!("pitches {pitch:.1} deg")), "{message}");
                assert!(message.contains("HierarchicalTracker"), "{message}");
                assert!(warning::<PassivityTracker>(pitch, estimator).is_some());
            }
            // the geometric law works on SO(3): only its estimator uses Euler-angle rates
            assert_eq!(warning::<GeometricTracker>(pitch, false), None);
            let message = warning::<GeometricTracker>(pitch, true).unwrap();
            assert!(message.contains("the wrench estimator"), "{message}");
        }
        for pitch in [0.0, 45.0, -79.0] {
            assert_eq!(warning::<HierarchicalTracker>(pitch, true), None, "{pitch} deg");
        }
    }
}
