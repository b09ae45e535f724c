//! The lifecycle: setting up the experiment, leaving initialization, reset, and restoring
//! an FMU state (checked first).

use super::{Instance, Outcome, time_tolerance};
use crate::fmi::sequence::Mode;
use crate::fmi::types::Interface;
use crate::model::{DynModel, Kind, Store, Value};

impl Instance {
    /// fmi2SetupExperiment / the arguments of fmi3EnterInitializationMode. A defined tolerance
    /// must be finite and not negative (the fixed-step models do not use it otherwise).
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>, tolerance: Option<f64>) -> Outcome {
        if let Some(tolerance) = tolerance
            && !(tolerance.is_finite() && tolerance >= 0.0)
        {
            return Err(format!(
                "tolerance = {tolerance}: must be a finite number, not negative"
            ));
        }
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time}: not a finite number"));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(format!(
                "stopTime = {stop}: must be finite and not before startTime = {start_time}"
            ));
        }
        self.store.set_time(start_time);
        self.last_step_time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    /// Leaves initialization mode: cross-parameter checks, model initialization, a first
    /// evaluation that must be finite. On failure the instance stays in initialization mode.
    pub fn exit_initialization(&mut self) -> Outcome {
        self.model.check_parameters(&self.store).map_err(|e| e.to_string())?;
        let mut model = self.model.clone_box();
        let mut store = self.store.clone();
        model
            .initialize(&mut store, &self.context())
            .map_err(|e| e.to_string())?;
        self.info.evaluate(model.as_ref(), &mut store);
        if let Some(index) = store.reals.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "{} is {} at the initial point: check the parameters",
                self.variable_name(index),
                store.reals[index]
            ));
        }
        self.model = model;
        self.store = store;
        self.dirty = false;
        self.last_step_time = self.store.time();
        self.enter(match self.interface {
            Interface::ModelExchange => Mode::EventMode,
            Interface::CoSimulation => Mode::StepMode,
        });
        Ok(())
    }

    /// fmiXReset: back to Instantiated with every start value.
    pub fn reset(&mut self) {
        self.store = self.info.defaults();
        self.model = self.info.new_model();
        self.stop_time = None;
        self.last_step_time = 0.0;
        self.touch();
        self.enter(Mode::Instantiated);
    }

    /// Why a restored store with `mode` and `last_step_time` is not a state this instance
    /// could be in, if it is not: the mode must be reachable for the version and interface;
    /// every value a setter could have written obeys the setters' rules; after
    /// initialization, the cross-parameter checks hold; the discrete states are consistent
    /// (the model's own check); the last step time is not after the time.
    pub fn check_restorable(&self, store: &Store, mode: Mode, last_step_time: f64) -> Outcome {
        if !crate::fmi::sequence::reachable_modes(self.version, self.interface).contains(&mode) {
            return Err(format!(
                "the FMU state is in {mode:?}, which a {:?} {:?} instance is never in",
                self.version, self.interface
            ));
        }
        for (index, v) in self.info.variables.iter().enumerate() {
            if !self.may_set_in(Mode::Instantiated, index) {
                continue;
            }
            let value = match v.kind {
                Kind::Real { .. } => Value::Real(store.reals[index]),
                Kind::Integer { .. } => Value::Integer(store.integers[index]),
                _ => continue,
            };
            self.check_value(index, &value)
                .map_err(|e| format!("the FMU state holds a value no setter accepts: {e}"))?;
        }
        // before initialization the parameters may still disagree (exit checks them) and the
        // discrete states are start values that initialization replaces
        if !matches!(mode, Mode::Instantiated | Mode::InitializationMode) {
            self.model
                .check_parameters(store)
                .map_err(|e| format!("the FMU state's parameters fail their checks: {e}"))?;
            self.model
                .check_discrete_states(store)
                .map_err(|e| format!("the FMU state's discrete states are inconsistent: {e}"))?;
        }
        let now = store.time();
        if !last_step_time.is_finite() || last_step_time > now + time_tolerance(now) {
            return Err(format!(
                "the FMU state's last step time {last_step_time} is after its time {now}"
            ));
        }
        Ok(())
    }

    /// Replaces the values and model state (FMU state restore).
    pub fn restore(&mut self, store: Store, model: Box<dyn DynModel>, mode: Mode, last_step_time: f64) {
        self.store = store;
        self.model = model;
        self.last_step_time = last_step_time;
        self.touch();
        self.enter(mode);
    }
}
