//! The `NmpcController` FMU: seed 003's NMPC ([`crate::control::nmpc`]) for the
//! TiltingQuadrotor, with the holocopter law as its fallback; the same ports as
//! HolocopterController.
//!
//! Time: the NMPC solves when initialization ends (so that the outputs have a value), again at
//! the start time's sample with the inputs then (CS: the first doStep; ME: the first event
//! update), and at every later sample instant k sample_period (CS: at the samples within each
//! doStep, from the inputs held over it; ME: at its time events; an event at any other instant,
//! or a second one at the same instant, solves nothing). Between samples the commands and the wrench outputs hold the
//! plan's first wrench, allocated: they depend on no input at the same instant (the error
//! outputs do: they are the current errors). A solve that does not converge within
//! nmpc_max_iterations flies the holocopter law's wrench for that sample, counts in
//! nmpc_fallbacks, and makes the calls return Warning until the next converged solve.

use std::sync::Mutex;

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::ports::{self, Role, VehicleSlots};
use super::tilting_ports;
use super::tracking_ports::{self, ReferenceSlots};
use crate::control::holocopter::{Holocopter, HolocopterGains, allocate};
use crate::control::nmpc::{
    DECISIONS, HorizonProblem, INPUTS, NmpcWeights, Prediction, PresentReference, STAGES, Solver, State, horizon,
    reference_plan, shifted,
};
use crate::math::attitude::{quaternion_from_euler, rotation_matrix, zero_attitude_warning};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::airframe::Airframe;
use crate::physics::tilting::{ROTORS, effectiveness_of};
use crate::variable_table;

const AF: Airframe = Airframe::IRIS;

/// The components of a stage's wrench, as the plan's names and units give them.
const COMPONENTS: [(&str, &str); INPUTS] = [
    ("fx", "N"),
    ("fy", "N"),
    ("fz", "N"),
    ("tx", "N.m"),
    ("ty", "N.m"),
    ("tz", "N.m"),
];

fn plan_rows() -> [Variable; DECISIONS] {
    std::array::from_fn(|i| {
        let (k, (name, unit)) = (i / INPUTS, COMPONENTS[i % INPUTS]);
        Variable::discrete_local(
            format!("nmpc_plan_{}_{name}", k + 1),
            unit,
            format!(
                "The plan of the last solve: stage {} of {STAGES}'s virtual wrench, body {name} (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)",
                k + 1
            ),
        )
    })
}

variable_table! {
    pub enum V {
        airframe[tilting_ports::AIRFRAME] = tilting_ports::airframe(),
        drag_x = Variable::parameter("drag_x", AF.drag[0], "N.s/m", "Prediction model: translational drag A_T along body x (TiltingQuadrotor default)").min(0.0).max(1e3),
        drag_y = Variable::parameter("drag_y", AF.drag[1], "N.s/m", "Prediction model: translational drag A_T along body y").min(0.0).max(1e3),
        drag_z = Variable::parameter("drag_z", AF.drag[2], "N.s/m", "Prediction model: translational drag A_T along body z").min(0.0).max(1e3),
        rot_drag_x = Variable::parameter("rot_drag_x", 0.002, "N.m.s", "Prediction model: rotational drag A_R about body x (TiltingQuadrotor default)").min(0.0).max(1e3),
        rot_drag_y = Variable::parameter("rot_drag_y", 0.002, "N.m.s", "Prediction model: rotational drag A_R about body y").min(0.0).max(1e3),
        rot_drag_z = Variable::parameter("rot_drag_z", 0.002, "N.m.s", "Prediction model: rotational drag A_R about body z").min(0.0).max(1e3),
        sample_period = Variable::parameter("sample_period", 0.01, "s", "The NMPC solves every sample_period (CS and ME), which is also its stage length: the horizon is 20 stages").min(1e-3).max(1.0),
        weights[NmpcWeights::ROWS] = NmpcWeights::rows(),
        fallback[HolocopterGains::ROWS] = HolocopterGains::rows(),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_inputs(),
        attitude_reference[tilting_ports::ATTITUDE_REFERENCE] = tilting_ports::attitude_reference(),
        vehicle[ports::VEHICLE_STATE] = ports::vehicle_state(Role::From("TiltingQuadrotor")),
        commands[tilting_ports::COMMANDS] = tilting_ports::commands("; the plan's first wrench allocated, held between samples"),
        force_cmd_x = Variable::output("force_cmd_x", "N", "Virtual force flown, body x (the plan's first stage; before the allocation's limits)"),
        force_cmd_y = Variable::output("force_cmd_y", "N", "Virtual force flown, body y"),
        force_cmd_z = Variable::output("force_cmd_z", "N", "Virtual force flown, body z"),
        torque_cmd_x = Variable::output("torque_cmd_x", "N.m", "Virtual torque flown, body x"),
        torque_cmd_y = Variable::output("torque_cmd_y", "N.m", "Virtual torque flown, body y"),
        torque_cmd_z = Variable::output("torque_cmd_z", "N.m", "Virtual torque flown, body z"),
        error_x = Variable::output("error_x", "m", "Position error ref_x - x"),
        error_y = Variable::output("error_y", "m", "Position error ref_y - y"),
        error_z = Variable::output("error_z", "m", "Position error ref_z - z"),
        attitude_error = Variable::output("attitude_error", "1", "|e_R|, Lee's attitude error (the sine of the angle between the attitude and its reference)"),
        allocation_saturated = Variable::output("allocation_saturated", "1", "1 when the allocation clamped a rotor's speed to [w_min, w_max] or its tilt to [-tilt_max, tilt_max] (rotor by rotor, no redistribution), else 0"),
        nmpc_converged = Variable::flag_output("nmpc_converged", "The last solve met nmpc_tolerance within nmpc_max_iterations (false: the holocopter law's wrench is flown until the next sample, and calls return Warning)"),
        nmpc_iterations = Variable::discrete_counter("nmpc_iterations", "PANOC iterations of the last solve"),
        nmpc_solves = Variable::discrete_counter("nmpc_solves", "Solves so far"),
        nmpc_fallbacks = Variable::discrete_counter("nmpc_fallbacks", "Solves so far that fell back to the holocopter law"),
        nmpc_residual = Variable::discrete_local("nmpc_residual", "1", "Fixed-point residual the last solve reached (scaled decision; -1 when the solve met a non-finite cost)"),
        update_time = Variable::discrete_local("update_time", "s", "Time of the last solve"),
        nmpc_initial = Variable::discrete_flag("nmpc_initial", "The last solve was the one when initialization ended: the start time's sample solves again with the inputs then"),
        plan[DECISIONS] = plan_rows(),
    }
}

const VEHICLE: VehicleSlots = VehicleSlots(V::vehicle.i());
const REFERENCE: ReferenceSlots = ReferenceSlots(V::reference.i());

/// The FMU: its state is in the store (the plan, the counters); the solver's memory is
/// scratch, rebuilt for every solve.
#[derive(Debug, Default)]
pub struct NmpcController {
    solver: Mutex<Solver>,
}

impl Clone for NmpcController {
    fn clone(&self) -> Self {
        Self::default()
    }
}

fn prediction(store: &Store) -> (Prediction, f64) {
    let r = &store.reals;
    let m = tilting_ports::model(store, r, V::airframe.i());
    let b: SMatrix<f64, 6, 8> = effectiveness_of(m.arm_length, m.k_m / m.k_f, m.rotor_1_clockwise);
    let allocation = (b * b.transpose())
        .try_inverse()
        .map_or_else(SMatrix::zeros, |inverse| b.transpose() * inverse);
    let p = Prediction {
        mass: m.mass,
        gravity: m.gravity,
        inertia: m.inertia,
        drag: Vector3::new(r[V::drag_x.i()], r[V::drag_y.i()], r[V::drag_z.i()]),
        rotational_drag: Vector3::new(r[V::rot_drag_x.i()], r[V::rot_drag_y.i()], r[V::rot_drag_z.i()]),
        stage: r[V::sample_period.i()],
        allocation,
        force_max: m.k_f * m.w_max * m.w_max,
        force_min: m.k_f * m.w_min * m.w_min,
        tan_tilt: m.tilt_max.tan(),
    };
    (p, m.arm_length)
}

fn present(r: &[f64]) -> PresentReference {
    let t = tilting_ports::reference(r, REFERENCE, V::attitude_reference.i());
    PresentReference {
        position: t.position,
        velocity: t.velocity,
        acceleration: t.acceleration,
        jerk: REFERENCE.jerk(r),
        eta: t.eta,
        eta_dot: t.eta_dot,
        eta_ddot: t.eta_ddot,
    }
}

/// One sample: the solve from the warm start, or the fallback; the plan and the counters.
fn solve_sample(solver: &mut Solver, store: &mut Store) {
    let (model, arm_length) = prediction(store);
    let r = &store.reals;
    let x = tilting_ports::vehicle(r, VEHICLE);
    let start = State {
        position: x.position,
        velocity: x.velocity,
        rotation: rotation_matrix(&x.attitude),
        rates: x.rates,
    };
    let reference = horizon(&model, &present(r));
    let weights = NmpcWeights::read(r, V::weights.i());
    let plan: [f64; DECISIONS] = std::array::from_fn(|i| r[V::plan.i() + i]);
    let now = store.time();
    let solves = store.integers[V::nmpc_solves.i()];
    let elapsed = ((now - r[V::update_time.i()]) / model.stage).round();
    let mut next =
        if solves <= 0 || !elapsed.is_finite() || elapsed >= STAGES as f64 || plan.iter().any(|v| !v.is_finite()) {
            reference_plan(&reference)
        } else {
            shifted(&plan, elapsed.max(0.0) as usize)
        };
    let problem = HorizonProblem {
        model: &model,
        weights: &weights,
        start: &start,
        reference: &reference,
    };
    let solved = solver.solve(&problem, arm_length, &mut next);
    let (converged, iterations, residual) = match solved {
        Ok(s) if s.residual.is_finite() => (s.converged, s.iterations, s.residual),
        Ok(s) => (false, s.iterations, -1.0),
        Err(_) => {
            next = reference_plan(&reference);
            (false, 0, -1.0)
        }
    };
    if !converged {
        let law = Holocopter {
            gains: HolocopterGains::read(r, V::fallback.i()),
            model: tilting_ports::model(store, r, V::airframe.i()),
        };
        let out = law.command(
            &x,
            &tilting_ports::reference(r, REFERENCE, V::attitude_reference.i()),
            &Vector3::zeros(),
        );
        next[..3].copy_from_slice(out.force.as_slice());
        next[3..INPUTS].copy_from_slice(out.torque.as_slice());
    }
    store.reals[V::plan.i()..][..DECISIONS].copy_from_slice(&next);
    store.reals[V::nmpc_residual.i()] = residual;
    store.reals[V::update_time.i()] = now;
    store.booleans[V::nmpc_converged.i()] = converged;
    let counts = &mut store.integers;
    counts[V::nmpc_iterations.i()] = iterations.min(i32::MAX as usize) as i32;
    counts[V::nmpc_solves.i()] = solves.saturating_add(1);
    if !converged {
        counts[V::nmpc_fallbacks.i()] = counts[V::nmpc_fallbacks.i()].saturating_add(1);
    }
}

/// True when the store's time is a sample instant k period (within the stepper's slack of a
/// millionth of a period) later than the last solve's sample: the last solve was at or after
/// sample j = floor(update_time / period), and k > j. (A solve off the grid, at a start time
/// between samples, is counted with the sample before it, so the next grid sample solves.)
fn is_new_sample(store: &Store) -> bool {
    let (now, period) = (store.time(), store.reals[V::sample_period.i()]);
    let k = (now / period).round();
    let on_grid = (k * period - now).abs() <= 1e-6 * period;
    let last = (store.reals[V::update_time.i()] / period + 1e-6).floor();
    on_grid && k > last
}

impl NmpcController {
    fn sample_now(&self, store: &mut Store) {
        let initial = std::mem::replace(&mut store.booleans[V::nmpc_initial.i()], false);
        if store.integers[V::nmpc_solves.i()] > 0 && !initial && !is_new_sample(store) {
            return;
        }
        let mut solver = self.solver.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        solve_sample(&mut solver, store);
    }
}

impl Model for NmpcController {
    const IDENTIFIER: &'static str = "NmpcController";
    const DESCRIPTION: &'static str = "Seed 003's NMPC for the TiltingQuadrotor: the virtual wrench over a 20-stage horizon of the seed's rigid-body model minimizes the tracking errors (e_R, e_omega as in the tilting law) and the wrench, with the rotor bounds through the pseudo-inverse allocation; PANOC, warm-started; the holocopter law as fallback";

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
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_speed_range(store, V::airframe.i() + 8, V::airframe.i() + 9)
    }

    fn initialize(&mut self, store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        store.integers[V::nmpc_solves.i()] = 0;
        store.integers[V::nmpc_fallbacks.i()] = 0;
        let solver = self.solver.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner);
        solve_sample(solver, store);
        store.booleans[V::nmpc_initial.i()] = true;
        Ok(())
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        for (slot, name) in [
            (V::nmpc_iterations, "nmpc_iterations"),
            (V::nmpc_solves, "nmpc_solves"),
            (V::nmpc_fallbacks, "nmpc_fallbacks"),
        ] {
            let n = store.integers[slot.i()];
            if n < 0 {
                return Err(ModelError::Failed(format!("{name} = {n} cannot be negative")));
            }
        }
        let counts = &store.integers;
        if counts[V::nmpc_fallbacks.i()] > counts[V::nmpc_solves.i()] {
            return Err(ModelError::Failed(format!(
                "nmpc_fallbacks = {} cannot exceed nmpc_solves = {}",
                counts[V::nmpc_fallbacks.i()],
                counts[V::nmpc_solves.i()]
            )));
        }
        let r = &store.reals;
        if let Some(i) = (0..DECISIONS).find(|&i| !r[V::plan.i() + i].is_finite()) {
            return Err(ModelError::invalid("nmpc_plan", r[V::plan.i() + i], "must be finite"));
        }
        let residual = r[V::nmpc_residual.i()];
        if !residual.is_finite() || (residual < 0.0 && residual != -1.0) {
            return Err(ModelError::invalid(
                "nmpc_residual",
                residual,
                "must be finite and not negative, or -1",
            ));
        }
        let updated = r[V::update_time.i()];
        if !updated.is_finite() || updated > store.time() {
            return Err(ModelError::invalid(
                "update_time",
                updated,
                "must be finite and not after the time",
            ));
        }
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let m = tilting_ports::model(store, v, V::airframe.i());
        let (force, torque) = (
            Vector3::new(v[V::plan.i()], v[V::plan.i() + 1], v[V::plan.i() + 2]),
            Vector3::new(v[V::plan.i() + 3], v[V::plan.i() + 4], v[V::plan.i() + 5]),
        );
        let (speeds, tilts, saturated) = allocate(&m, &force, &torque);
        v[V::commands.i()..][..ROTORS].copy_from_slice(&speeds);
        v[V::commands.i() + ROTORS..][..ROTORS].copy_from_slice(&tilts);
        v[V::force_cmd_x.i()..][..3].copy_from_slice(force.as_slice());
        v[V::torque_cmd_x.i()..][..3].copy_from_slice(torque.as_slice());
        let x = tilting_ports::vehicle(v, VEHICLE);
        let r = tilting_ports::reference(v, REFERENCE, V::attitude_reference.i());
        let error = r.position - x.position;
        v[V::error_x.i()..][..3].copy_from_slice(error.as_slice());
        let r_d: Matrix3<T> = rotation_matrix(&quaternion_from_euler(r.eta.x, r.eta.y, r.eta.z));
        let rotation: Matrix3<T> = rotation_matrix(&x.attitude);
        v[V::attitude_error.i()] = crate::control::geometric::attitude_error(&rotation, &r_d).norm();
        v[V::allocation_saturated.i()] = if saturated { T::one() } else { T::zero() };
    }

    fn update_discrete_states(&self, store: &mut Store) {
        self.sample_now(store);
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let [w, x, y, z] = VEHICLE.quaternion(&store.reals);
        if let Some(warning) = zero_attitude_warning(w, x, y, z) {
            return Some(warning);
        }
        (!store.booleans[V::nmpc_converged.i()]).then(|| {
            let w = NmpcWeights::read(&store.reals, V::weights.i());
            format!(
                "NMPC: the solve at t = {} did not converge within nmpc_max_iterations = {} (residual {:.3e}, tolerance {:.1e}; -1: a non-finite cost): the holocopter law's wrench is flown until the next sample",
                store.reals[V::update_time.i()],
                w.nmpc_max_iterations,
                store.reals[V::nmpc_residual.i()],
                w.nmpc_tolerance,
            )
        })
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn next_event_time(&self, store: &Store) -> Option<f64> {
        let period = store.reals[V::sample_period.i()];
        super::next_sample(store.time(), period)
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one allocation computes every speed and tilt from the same wrench
        vec![(0..2 * ROTORS).map(|k| V::commands.i() + k).collect()]
    }

    fn dependency_aliases() -> Vec<(usize, usize)> {
        // the clamp flag is a step function of the allocation, and the converged flag a verdict
        // on the solve that made the commands: each depends on what the commands depend on
        [V::allocation_saturated.i(), V::nmpc_converged.i()]
            .into_iter()
            .flat_map(|flag| (0..2 * ROTORS).map(move |k| (flag, V::commands.i() + k)))
            .collect()
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // tilted, turning, off the reference, both spins
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0033);
        (0..4)
            .map(|k| {
                let mut s = defaults.clone();
                s.booleans[V::airframe.i() + 11] = k % 2 == 0;
                let q = quaternion_from_euler(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0));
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
                s
            })
            .collect()
    }
}
