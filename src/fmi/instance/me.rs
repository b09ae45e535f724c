//! Model Exchange: the time, the continuous states and their derivatives, event indicators
//! and the discrete-state update.

use super::{Instance, Outcome, time_tolerance};
use crate::fmi::types::Status;
use crate::model::Kind;

impl Instance {
    /// ME event mode: the discrete-state update (hysteresis and the like); Warning when the
    /// model read some input in a substituted way (see [`Instance::input_status`]).
    /// The second value is true when the update changed a continuous state (a touchdown).
    pub fn update_discrete_states(&mut self) -> (Status, bool) {
        self.update();
        self.state_backup.clear();
        self.state_backup
            .extend(self.info.states.iter().map(|&(state, _)| self.store.reals[state]));
        self.model.update_discrete_states(&mut self.store);
        let states_changed = self
            .info
            .states
            .iter()
            .zip(&self.state_backup)
            .any(|(&(state, _), &before)| self.store.reals[state].to_bits() != before.to_bits());
        self.touch();
        self.update();
        (self.input_status(), states_changed)
    }

    /// ME: the event indicators' values (in Initialization Mode, the initial ones: see
    /// [`Instance::refresh`]).
    pub fn event_indicators(&mut self) -> Outcome<Vec<f64>> {
        self.refresh()?;
        Ok(self
            .info
            .event_indicators
            .iter()
            .map(|&i| self.read_view(i).reals[i])
            .collect())
    }

    /// The model's next time event after now (ME event mode), if any.
    pub fn next_event_time(&mut self) -> Option<f64> {
        self.update();
        let now = self.store.time();
        self.model
            .next_event_time(&self.store)
            .filter(|t| *t > now + time_tolerance(now))
    }

    /// The number of event indicators (the model's, as the XML lists them).
    pub fn event_indicator_count(&self) -> usize {
        self.info.event_indicators.len()
    }

    /// The number of continuous states.
    pub fn state_count(&self) -> usize {
        self.info.states.len()
    }

    /// Checks a state-vector length given by the importer.
    pub fn check_state_count(&self, n: usize, what: &str) -> Outcome {
        if n == self.state_count() {
            Ok(())
        } else {
            Err(format!(
                "{what} = {n}, but {} has {} continuous states",
                self.info.identifier,
                self.state_count()
            ))
        }
    }

    /// ME: sets the time (not before the last completed integrator step).
    pub fn set_time(&mut self, time: f64) -> Outcome {
        if !time.is_finite() {
            return Err(format!("time = {time}: not a finite number"));
        }
        if time < self.last_step_time - time_tolerance(self.last_step_time) {
            return Err(format!(
                "time = {time} goes backwards past the last completed step at {}",
                self.last_step_time
            ));
        }
        self.store.set_time(time);
        self.touch();
        Ok(())
    }

    /// ME: the continuous state vector.
    pub fn continuous_states(&self) -> Vec<f64> {
        self.info.states.iter().map(|&(s, _)| self.store.reals[s]).collect()
    }

    /// ME: sets the continuous state vector (all finite, else nothing changes).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        self.check_state_count(x.len(), "nx")?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "x[{i}] ({}) = {}: not a finite number",
                self.variable_name(self.info.states[i].0),
                x[i]
            ));
        }
        for (&(s, _), &value) in self.info.states.iter().zip(x) {
            self.store.reals[s] = value;
        }
        self.touch();
        Ok(())
    }

    /// ME: the state derivatives at the current time, states and inputs (in Initialization
    /// Mode, the initial ones: see [`Instance::refresh`]).
    pub fn derivatives(&mut self) -> Outcome<Vec<f64>> {
        self.refresh()?;
        let derivatives: Vec<f64> = self
            .info
            .states
            .iter()
            .map(|&(_, d)| self.read_view(d).reals[d])
            .collect();
        if let Some(i) = derivatives.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{} evaluated to {}: the state left the model's valid range",
                self.variable_name(self.info.states[i].1),
                derivatives[i]
            ));
        }
        Ok(derivatives)
    }

    /// ME: nominal values of the continuous states.
    pub fn nominals(&self) -> Vec<f64> {
        self.info
            .states
            .iter()
            .map(|&(s, _)| match self.info.variables[s].kind {
                Kind::Real { nominal: Some(n), .. } => n,
                _ => 1.0,
            })
            .collect()
    }
}
