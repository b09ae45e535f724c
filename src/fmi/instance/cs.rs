//! The Co-Simulation step: the checks of doStep's arguments, then the model's stepping rule
//! ([`cs_step`]) on the store itself (integrated models) or on copies that are committed
//! only when the step succeeds (sampled models, composites).

use super::{Instance, Outcome, Rejection, time_tolerance};
use crate::fmi::types::Status;
use crate::model::stepper::cs_step;
use crate::model::{CoSim, ModelError};

/// The largest sample index a sampled step may reach: below 2^52 consecutive instants
/// k * period stay distinct doubles.
const SAMPLE_INDEX_LIMIT: f64 = 4e15;

/// Largest number of internal steps one doStep may take (a bound, so a huge step is an
/// error rather than a hang).
pub const MAX_SUBSTEPS: f64 = 1e7;

/// The index of the first value of `reals` that is not finite. The common answer (none) is
/// one pass without a branch per value, which vectorizes; only a failure searches.
fn first_non_finite(reals: &[f64]) -> Option<usize> {
    let finite = reals.chunks(8).fold(true, |all, chunk| {
        all & chunk.iter().fold(true, |c, x| c & x.is_finite())
    });
    if finite {
        None
    } else {
        reals.iter().position(|x| !x.is_finite())
    }
}

impl Instance {
    /// CS: one communication step from `current` over `h`, by the model's stepping rule
    /// ([`cs_step`], as a composite's units step). A rejected step changes nothing. Warning
    /// when the model read some input in a substituted way (see [`Instance::input_status`]).
    pub fn do_step(&mut self, current: f64, h: f64) -> Outcome<Status> {
        let now = self.store.time();
        if !(current.is_finite() && h.is_finite()) {
            return Err(format!(
                "doStep(currentCommunicationPoint = {current}, communicationStepSize = {h}): not finite"
            ));
        }
        if h <= 0.0 {
            return Err(format!("communicationStepSize = {h}: must be positive"));
        }
        if current < now - time_tolerance(now) {
            return Err(format!(
                "currentCommunicationPoint = {current} goes backwards: the FMU is at time {now}"
            ));
        }
        if current > now + time_tolerance(now) {
            return Err(format!(
                "currentCommunicationPoint = {current} skips ahead: the FMU is at time {now}"
            ));
        }
        if let Some(stop) = self.stop_time
            && current + h > stop + time_tolerance(stop)
        {
            return Err(format!(
                "a step to {} passes the stop time {stop} set at initialization",
                current + h
            ));
        }
        let co_simulation = self.model.co_simulation(&self.store);
        if let CoSim::Sampled(period) = co_simulation
            && (current + h).abs() / period > SAMPLE_INDEX_LIMIT
        {
            return Err(format!(
                "a step to t = {} s is beyond the sample grid of period {period} s (at most {SAMPLE_INDEX_LIMIT:e} periods from t = 0, where the sample instants stay distinct)",
                current + h
            ));
        }
        let dt = match co_simulation {
            CoSim::Sampled(period) => period,
            CoSim::Integrate | CoSim::Composite(_) => self.store.reals[1],
        };
        // h / dt > MAX_SUBSTEPS, without a division on the common path
        if h > MAX_SUBSTEPS * dt {
            return Err(format!(
                "communicationStepSize = {h} s needs {:.3e} internal steps of {dt} s; the limit is {MAX_SUBSTEPS:e} per doStep",
                h / dt
            ));
        }
        let status = self.input_status();
        match co_simulation {
            CoSim::Integrate => self.step_in_place(current, h),
            CoSim::Sampled(_) => self.step_on_copy(current, h),
            CoSim::Composite(_) => self.step_composite(current, h),
        }
        .map(|()| status)
    }

    /// A continuous model's Co-Simulation step: RK4 on the store itself. An integration
    /// changes the states, the time, the calculated values its stages wrote and (with state
    /// events, through the event update after each substep) the discrete Boolean variables,
    /// so a rejected step (a result that is not finite) puts the states back from the
    /// integrator's own copy of its start and the flags from a copy of the few the event
    /// update may set, then recomputes the calculated values. (An integrated model's event
    /// update may change only its states and Boolean discrete variables, as the plant's does.)
    fn step_in_place(&mut self, current: f64, h: f64) -> Outcome {
        let now = self.store.time();
        let events = !self.info.event_indicators.is_empty();
        if events {
            self.flag_backup.clear();
            self.flag_backup
                .extend(self.info.discrete_flags.iter().map(|&i| self.store.booleans[i]));
        }
        let stepped = cs_step(
            self.model.as_mut(),
            self.info,
            &mut self.store,
            &mut self.rk4,
            current,
            h,
        );
        self.touch();
        // the integrator checked the states as it wrote them; only a failure looks for which
        let non_finite = if self.rk4.states_finite() {
            None
        } else {
            self.info
                .states
                .iter()
                .find(|&&(state, _)| !self.store.reals[state].is_finite())
        };
        if stepped.is_err() || non_finite.is_some() {
            self.rk4.restore_start(&mut self.store.reals);
            if events {
                for (&i, &flag) in self.info.discrete_flags.iter().zip(&self.flag_backup) {
                    self.store.booleans[i] = flag;
                }
            }
            self.store.set_time(now);
            // the stages wrote into the store's derivatives and outputs: recompute them at the
            // restored start, so what a later read or FMU-state capture sees is the start's
            self.update();
        }
        stepped.map_err(|e| self.failed_step(current, h, &e, now))?;
        match non_finite {
            Some(&(index, _)) => Err(self.non_finite_step(current, h, index, now)),
            None => Ok(()),
        }
    }

    /// A sampled model's Co-Simulation step, computed on a copy of the store (its discrete
    /// update may change any value) and committed only if every value stays finite. The
    /// outputs at the new time are computed when they are read (most importers set new
    /// inputs first, which would make them stale).
    fn step_on_copy(&mut self, current: f64, h: f64) -> Outcome {
        let now = self.store.time();
        let work = &mut self.scratch;
        work.clone_from(&self.store);
        cs_step(self.model.as_mut(), self.info, work, &mut self.rk4, current, h)
            .map_err(|e| self.failed_step(current, h, &e, now))?;
        if let Some(index) = first_non_finite(&self.scratch.reals) {
            return Err(self.non_finite_step(current, h, index, now));
        }
        self.touch();
        std::mem::swap(&mut self.store, &mut self.scratch);
        Ok(())
    }

    /// A composite's Co-Simulation step: it advances its own state (sub-models and their
    /// stores), so it steps a working copy of itself and of the store, kept between steps so
    /// the copies reuse their allocations, and commits both only if the step succeeded and
    /// every value stayed finite. Its outputs are its own record of the step.
    fn step_composite(&mut self, current: f64, h: f64) -> Outcome {
        let now = self.store.time();
        let mut copy = match self.scratch_model.take() {
            Some(mut copy) => {
                if !copy.copy_from(self.model.as_ref()) {
                    copy = self.model.clone_box();
                }
                copy
            }
            None => self.model.clone_box(),
        };
        let work = &mut self.scratch;
        work.clone_from(&self.store);
        let stepped = cs_step(copy.as_mut(), self.info, work, &mut self.rk4, current, h);
        if let Err(e) = stepped {
            self.scratch_model = Some(copy);
            return Err(self.failed_step(current, h, &e, now));
        }
        self.info.evaluate(copy.as_ref(), work);
        if let Some(index) = first_non_finite(&work.reals) {
            self.scratch_model = Some(copy);
            return Err(self.non_finite_step(current, h, index, now));
        }
        self.dirty = false;
        self.scratch_model = Some(std::mem::replace(&mut self.model, copy));
        std::mem::swap(&mut self.store, &mut self.scratch);
        Ok(())
    }

    /// The rejection of a step the model reported as failed.
    fn failed_step(&self, current: f64, h: f64, error: &ModelError, now: f64) -> Rejection {
        format!("the step from t = {current} over {h} s failed: {error}; the instance keeps its state at t = {now}")
    }

    /// The rejection of a step that made variable `index` non-finite.
    fn non_finite_step(&self, current: f64, h: f64, index: usize, now: f64) -> Rejection {
        format!(
            "the step from t = {current} over {h} s made {} non-finite; the instance keeps its state at t = {now}",
            self.variable_name(index)
        )
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

    use super::*;
    use crate::fmi::logger::{Callback, Logger};
    use crate::fmi::types::{Interface, Version};
    use crate::model::testing::{Counter, Impostor};

    use crate::model::{Model, ModelInfo};

    #[test]
    fn the_first_non_finite_value_is_found_wherever_it_is() {
        assert_eq!(first_non_finite(&[]), None);
        for n in [1, 7, 8, 9, 100] {
            let mut reals = vec![1.5; n];
            assert_eq!(first_non_finite(&reals), None);
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for at in [0, n / 2, n - 1] {
                    reals[at] = bad;
                    assert_eq!(first_non_finite(&reals), Some(at), "{bad} at {at} of {n}");
                    reals[n - 1] = f64::NAN;
                    assert_eq!(first_non_finite(&reals), Some(at), "the first of two");
                    reals.fill(1.5);
                }
            }
        }
    }

    fn stepping<M: Model>() -> Instance {
        initialized(Box::leak(Box::new(ModelInfo::of::<M>())))
    }

    /// A Co-Simulation instance of `info`, initialized, with logging off.
    fn initialized(info: &'static ModelInfo) -> Instance {
        stepping_with(info, |_| {})
    }

    /// The same, with `set` applied to the start values before the initialization ends.
    fn stepping_with(info: &'static ModelInfo, set: impl FnOnce(&mut crate::model::Store)) -> Instance {
        let logger = Logger::new(
            Callback::Fmi3 {
                log_message: None,
                environment: std::ptr::null_mut(),
            },
            "test",
            false,
        );
        let mut instance = Instance::new(info, Version::Fmi3, Interface::CoSimulation, "test", logger, None);
        set(&mut instance.store);
        instance.setup_experiment(0.0, None, None).unwrap();
        instance.exit_initialization().unwrap();
        instance
    }

    /// A plant whose force overflows to infinity in its first stage: every step is rejected
    /// and leaves the states, the time and the ground-contact flag as they were, with one
    /// substep (the integrator's own start copy) and with several.
    #[test]
    fn a_step_that_overflows_is_rejected_and_changes_nothing() {
        let info = crate::fmus::by_identifier("Quadrotor").unwrap();
        let index = |name: &str| info.variables.iter().position(|v| v.name == name).unwrap();
        let mut instance = initialized(info);
        assert_eq!(instance.do_step(0.0, 0.001), Ok(Status::OK));
        let before = instance.store.clone();
        // drag against a wind of 1.7e308 m/s plus an external force of 1.7e308 N: +inf
        instance.store.reals[index("wind_x")] = 1.7e308;
        instance.store.reals[index("force_ext_x")] = 1.7e308;
        let inputs = instance.store.reals.clone();
        for h in [0.001, 0.003] {
            let refused = instance.do_step(0.001, h).unwrap_err();
            assert!(refused.contains("non-finite"), "{refused}");
            assert_eq!(instance.store.time(), 0.001);
            for &(state, _) in &info.states {
                assert_eq!(
                    instance.store.reals[state], before.reals[state],
                    "{}",
                    info.variables[state].name
                );
            }
            assert_eq!(instance.store.booleans, before.booleans);
            for (i, (&now, &set)) in instance.store.reals.iter().zip(&inputs).enumerate() {
                if info.variables[i].causality == crate::model::Causality::Input {
                    assert_eq!(now, set);
                }
            }
        }
    }

    /// A plant resting on the ground with its rotors stopped and commanded to full speed, at
    /// an internal step of 0.1 s (unstable for the motor lag and a drag of 1000 N s/m): it
    /// lifts off in the first substep, and a long step then overflows. The rejected step puts
    /// back the states, the on-ground flag, and every calculated value as evaluated at the start.
    #[test]
    fn a_rejected_step_puts_back_the_flags_and_the_calculated_values() {
        let info = crate::fmus::by_identifier("Quadrotor").unwrap();
        let index = |name: &str| info.variables.iter().position(|v| v.name == name).unwrap();
        let grounded = || {
            let mut instance = stepping_with(info, |store| {
                store.reals[1] = 0.1;
                store.reals[index("drag_x")] = 1e3;
                store.reals[index("z")] = 0.0;
                for k in 1..=4 {
                    store.reals[index(&format!("rotor_speed_{k}"))] = 0.0;
                    store.reals[index(&format!("rotor_speed_cmd_{k}"))] = 1100.0;
                }
            });
            instance.store.reals[index("wind_x")] = 10.0;
            instance
        };
        let on_ground = index("on_ground");
        let mut short = grounded();
        assert!(short.store.booleans[on_ground], "it starts on the ground");
        assert_eq!(short.do_step(0.0, 0.1), Ok(Status::OK));
        assert!(!short.store.booleans[on_ground], "one substep lifts it off");
        let mut long = grounded();
        let mut expected = long.store.clone();
        info.evaluate(long.model.as_ref(), &mut expected);
        let refused = long.do_step(0.0, 10.0).unwrap_err();
        assert!(refused.contains("non-finite"), "{refused}");
        assert!(long.store.booleans[on_ground]);
        assert!(long.store.reals.iter().all(|x| x.is_finite()));
        assert_eq!(long.store.reals, expected.reals);
    }

    #[test]
    fn a_composite_instance_steps_by_the_composites_step() {
        let mut instance = stepping::<Counter>();
        assert_eq!(instance.do_step(0.0, 0.1), Ok(Status::OK));
        assert_eq!(instance.do_step(0.1, 0.1), Ok(Status::OK));
        assert_eq!(instance.store.reals[2], 2.0);
    }

    #[test]
    fn a_composite_instance_without_its_own_step_is_refused_at_the_first_step() {
        let mut instance = stepping::<Impostor>();
        let refused = instance.do_step(0.0, 0.1).unwrap_err();
        assert!(refused.contains("the step of Counter"), "{refused}");
        assert_eq!((instance.store.time(), instance.store.reals[2]), (0.0, 0.0));
    }
}
