//! One FMU instance, version-neutral: values, mode, logging, and every operation the shims
//! forward. Operations validate everything before changing anything, so a rejected call
//! (Error) leaves the instance exactly as it was.

use std::ffi::CString;
use std::path::PathBuf;

use num_dual::Dual64;

use super::logger::{Category, Logger};
use super::sequence::{Mode, Op, is_allowed};
use super::types::{Interface, Status, Version};
use crate::model::stepper::{Rk4, cs_step};
use crate::model::{
    Causality, CoSim, Context, DynModel, Initial, Kind, ModelError, ModelInfo, Store, Value, Variability, Variable,
};

/// The largest sample index a sampled step may reach: below 2^52 consecutive instants
/// k * period stay distinct doubles.
const SAMPLE_INDEX_LIMIT: f64 = 4e15;

/// A rejected call: the message is logged under logStatusError and the call returns Error.
pub type Rejection = String;

/// The outcome of an operation.
pub type Outcome<T = ()> = Result<T, Rejection>;

/// Largest number of internal steps one doStep may take (a bound, so a huge step is an
/// error rather than a hang).
pub const MAX_SUBSTEPS: f64 = 1e7;

/// The tolerance for comparing the importer's time with ours.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// The typed views of variables the FMI getters and setters use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TypeTag {
    Float64,
    Int32,
    Boolean,
    String,
    /// A type none of our variables has (FMI 3 Float32, Int8, ..., Binary, Clock).
    Other(&'static str),
}

impl TypeTag {
    /// The code [`ValueCheck::type_code`] holds for variables of this type.
    fn code(self) -> u8 {
        match self {
            TypeTag::Float64 => 0,
            TypeTag::Int32 => 1,
            TypeTag::Boolean => 2,
            TypeTag::String => 3,
            TypeTag::Other(_) => u8::MAX,
        }
    }

    fn matches(self, kind: &Kind) -> bool {
        matches!(
            (self, kind),
            (TypeTag::Float64, Kind::Real { .. })
                | (TypeTag::Int32, Kind::Integer { .. })
                | (TypeTag::Boolean, Kind::Boolean { .. })
                | (TypeTag::String, Kind::String { .. })
        )
    }
}

/// What the getters and setters check of one variable, packed: the table rows are large, and a
/// get or set of many values should not walk them.
#[derive(Clone, Copy, Debug)]
struct ValueCheck {
    type_code: u8,
    /// A real's limits (infinite when it has none).
    min: f64,
    max: f64,
}

impl ValueCheck {
    fn of(variable: &Variable) -> Self {
        let (type_code, min, max) = match variable.kind {
            Kind::Real { min, max, .. } => (0, min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY)),
            Kind::Integer { .. } => (1, 0.0, 0.0),
            Kind::Boolean { .. } => (2, 0.0, 0.0),
            Kind::String { .. } => (3, 0.0, 0.0),
        };
        Self { type_code, min, max }
    }
}

/// Everything an instance holds.
pub struct Instance {
    pub version: Version,
    pub interface: Interface,
    pub name: String,
    pub info: &'static ModelInfo,
    pub model: Box<dyn DynModel>,
    pub store: Store,
    pub mode: Mode,
    pub logger: Logger,
    pub resources: Option<PathBuf>,
    pub stop_time: Option<f64>,
    /// The time of the last accepted integrator step (ME); time may not go back before it.
    pub last_step_time: f64,
    dirty: bool,
    strings_out: Vec<CString>,
    rk4: Rk4,
    /// The copy a sampled or composite Co-Simulation step is computed on before it is
    /// committed (kept, so a step allocates nothing; continuous models step in place).
    scratch: Store,
    /// The states before an in-place step (see `integrate_in_place`).
    state_backup: Vec<f64>,
    /// The Boolean values before an in-place step of a model with state events (its event
    /// update may set discrete flags such as the plant's `on_ground`).
    flag_backup: Vec<bool>,
    /// [`ValueCheck`] of every variable.
    checks: Vec<ValueCheck>,
    /// [`Instance::may_set`] of every variable in the mode it was computed for.
    settable: (Option<Mode>, Vec<bool>),
    /// A composite model's working copy (see `do_step`), kept between steps.
    scratch_model: Option<Box<dyn DynModel>>,
    /// The addresses of the FMU states this instance handed out and has not freed.
    pub fmu_states: std::collections::HashSet<usize>,
}

impl Instance {
    /// A new instance in Instantiated mode with every start value.
    pub fn new(
        info: &'static ModelInfo,
        version: Version,
        interface: Interface,
        name: &str,
        logger: Logger,
        resources: Option<PathBuf>,
    ) -> Self {
        let store = info.defaults();
        let store_copy = store.clone();
        let rk4 = Rk4::new(info.states.len(), store.reals.len());
        Self {
            version,
            interface,
            name: name.to_owned(),
            info,
            model: info.new_model(),
            store,
            mode: Mode::Instantiated,
            logger,
            resources,
            stop_time: None,
            last_step_time: 0.0,
            dirty: true,
            strings_out: Vec::new(),
            rk4,
            scratch: store_copy,
            state_backup: Vec::with_capacity(info.states.len()),
            flag_backup: Vec::new(),
            checks: info.variables.iter().map(ValueCheck::of).collect(),
            settable: (None, Vec::new()),
            scratch_model: None,
            fmu_states: std::collections::HashSet::new(),
        }
    }

    /// Logs where the resources are (logEvents), or warns when the folder is missing.
    pub fn report_resources(&self) {
        match &self.resources {
            Some(path) if path.is_dir() => self.log(
                Status::OK,
                Category::Events,
                &format!("resources at {}", path.display()),
            ),
            Some(path) => self.log(
                Status::OK,
                Category::Events,
                &format!(
                    "the resource folder {} does not exist (only scenes given by name need it)",
                    path.display()
                ),
            ),
            None => self.log(Status::OK, Category::Events, "no resource location given"),
        }
    }

    /// Logs under `category`.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    /// Rejects `op` outside the modes the standard allows (the caller prefixes the function name).
    pub fn check_sequence(&self, op: Op) -> Outcome {
        if is_allowed(op, self.version, self.interface, self.mode) {
            Ok(())
        } else {
            Err(format!(
                "illegal call sequence: not allowed in {:?} ({:?}); the instance is unchanged",
                self.mode, self.interface
            ))
        }
    }

    /// Moves to `mode`, logging the transition.
    pub fn enter(&mut self, mode: Mode) {
        if mode != self.mode {
            self.log(Status::OK, Category::Events, &format!("{:?} -> {mode:?}", self.mode));
            self.mode = mode;
        }
    }

    /// Puts the instance where the standard sends it after an internal failure.
    pub fn fail(&mut self) {
        self.mode = match self.version {
            Version::Fmi2 => Mode::Error,
            Version::Fmi3 => Mode::Terminated,
        };
    }

    fn variable_name(&self, index: usize) -> &'static str {
        self.info.variables[index].name
    }

    /// The table index of `vr`, typed as `tag`.
    fn lookup(&self, vr: u32, tag: TypeTag) -> Outcome<usize> {
        let index = vr as usize;
        if self.checks.get(index).is_some_and(|c| c.type_code == tag.code()) {
            return Ok(index);
        }
        let Some(variable) = self.info.variables.get(index) else {
            return Err(format!(
                "unknown value reference {vr} ({} has value references 0 to {})",
                self.info.identifier,
                self.info.variables.len() - 1
            ));
        };
        if !tag.matches(&variable.kind) {
            let (fmi3_name, fmi2_name) = variable.type_names();
            let actual = if self.version == Version::Fmi3 {
                fmi3_name
            } else {
                fmi2_name
            };
            return Err(format!(
                "value reference {vr} ({}) is of type {actual}, not {tag:?}",
                variable.name
            ));
        }
        Ok(index)
    }

    /// Recomputes every calculated variable from the current knowns, if anything changed.
    pub fn update(&mut self) {
        if !self.dirty {
            return;
        }
        self.info.evaluate(self.model.as_ref(), &mut self.store);
        self.dirty = false;
    }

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
        self.dirty = true;
        self.update();
        (self.input_status(), states_changed)
    }

    /// OK, or Warning with the model's logged message when it reads the current inputs in a
    /// substituted way (a zero quaternion read as level, for example).
    pub fn input_status(&self) -> Status {
        match self.model.input_warning(&self.store) {
            Some(message) => {
                self.log(Status::Warning, Category::StatusWarning, &message);
                Status::Warning
            }
            None => Status::OK,
        }
    }

    /// ME: the event indicators' values.
    pub fn event_indicators(&mut self) -> Vec<f64> {
        self.update();
        self.info
            .event_indicators
            .iter()
            .map(|&i| self.store.reals[i])
            .collect()
    }

    /// The model's next time event after now (ME event mode), if any.
    pub fn next_event_time(&mut self) -> Option<f64> {
        self.update();
        let now = self.store.time();
        self.model
            .next_event_time(&self.store)
            .filter(|t| *t > now + time_tolerance(now))
    }

    /// What the model needs to know about the importer's side.
    pub fn context(&self) -> Context {
        Context {
            resources: self.resources.clone(),
            co_simulation: self.interface == Interface::CoSimulation,
        }
    }

    /// The table indices of `vrs`, all of type `tag`.
    pub fn indices(&self, vrs: &[u32], tag: TypeTag) -> Outcome<Vec<usize>> {
        vrs.iter().map(|&vr| self.lookup(vr, tag)).collect()
    }

    /// Current values of `vrs` as type `tag`, after recomputing outputs: `emit(k, value)` for
    /// the k-th, once every one is known to be valid (no allocation for numbers).
    pub fn get(&mut self, vrs: &[u32], tag: TypeTag, mut emit: impl FnMut(usize, Value)) -> Outcome {
        for &vr in vrs {
            self.lookup(vr, tag)?;
        }
        if self.mode != Mode::Instantiated {
            self.update();
        }
        if tag == TypeTag::Float64 {
            for &vr in vrs {
                let (index, x) = (vr as usize, self.store.reals[vr as usize]); // index 0 is the time
                if !x.is_finite() {
                    return Err(format!(
                        "{} evaluated to {x}: the model left its valid range (check parameters and inputs)",
                        self.variable_name(index)
                    ));
                }
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            emit(k, self.store.value(&self.info.variables, vr as usize));
        }
        Ok(())
    }

    /// Copies string values into buffers that stay valid until the next GetString.
    pub fn string_buffers(&mut self, values: Vec<Value>) -> &[CString] {
        self.strings_out = values
            .into_iter()
            .map(|v| match v {
                Value::String(s) => super::logger::c_string(&s),
                _ => CString::default(),
            })
            .collect();
        &self.strings_out
    }

    /// Why variable `index` cannot be set now, if it cannot.
    fn settable(&self, index: usize) -> Outcome {
        let known = self.settable.0 == Some(self.mode);
        if (known && self.settable.1[index]) || (!known && self.may_set(index)) {
            return Ok(());
        }
        let v = &self.info.variables[index];
        let what = if self.info.states.iter().any(|&(s, _)| s == index) {
            "a continuous state".to_owned()
        } else {
            format!("causality {:?}, variability {:?}", v.causality, v.variability)
        };
        Err(format!(
            "{} (value reference {index}) cannot be set in {:?}: it is {what}",
            v.name, self.mode
        ))
    }

    /// Whether variable `index` may be set in the current mode (the standard's table).
    fn may_set(&self, index: usize) -> bool {
        self.may_set_in(self.mode, index)
    }

    /// Whether variable `index` may be set in `mode`.
    fn may_set_in(&self, mode: Mode, index: usize) -> bool {
        let v = &self.info.variables[index];
        let input = v.causality == Causality::Input;
        let tunable = v.causality == Causality::Parameter && v.variability == Variability::Tunable;
        let is_state = || self.info.states.iter().any(|&(s, _)| s == index);
        v.variability != Variability::Constant
            && v.causality != Causality::Independent
            && match mode {
                Mode::Instantiated => input || matches!(v.initial, Some(Initial::Exact | Initial::Approx)),
                Mode::InitializationMode => input || v.initial == Some(Initial::Exact),
                Mode::EventMode => input || tunable,
                Mode::ContinuousTimeMode => (input && v.variability == Variability::Continuous) || is_state(),
                Mode::StepMode => input || tunable,
                Mode::Terminated | Mode::Error => false,
            }
    }

    /// Caches [`Instance::may_set`] for every variable in the current mode.
    fn cache_settable(&mut self) {
        if self.settable.0 != Some(self.mode) {
            let mask = (0..self.info.variables.len()).map(|i| self.may_set(i)).collect();
            self.settable = (Some(self.mode), mask);
        }
    }

    /// Checks one value against the variable's type rules and limits.
    fn check_value(&self, index: usize, value: &Value) -> Outcome {
        if let (Value::Real(x), Some(c)) = (value, self.checks.get(index))
            && c.type_code == 0
            && x.is_finite()
            && *x >= c.min
            && *x <= c.max
        {
            return Ok(());
        }
        let v = &self.info.variables[index];
        match (&v.kind, value) {
            (Kind::Real { min, max, unit, .. }, Value::Real(x)) => {
                if !x.is_finite() {
                    return Err(format!("{} = {x:?}: not a finite number", v.name));
                }
                if let Some(min) = min
                    && x < min
                {
                    return Err(format!("{} = {x:?} {unit}: below the minimum {min:?} {unit}", v.name));
                }
                if let Some(max) = max
                    && x > max
                {
                    return Err(format!("{} = {x:?} {unit}: above the maximum {max:?} {unit}", v.name));
                }
                Ok(())
            }
            (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
                if min.is_some_and(|m| *x < m) || max.is_some_and(|m| *x > m) {
                    return Err(format!("{} = {x}: outside [{min:?}, {max:?}]", v.name));
                }
                Ok(())
            }
            (Kind::Boolean { .. }, Value::Boolean(_)) | (Kind::String { .. }, Value::String(_)) => Ok(()),
            _ => Err(format!("{}: value of the wrong type", v.name)),
        }
    }

    /// Sets `vrs` to `convert(values[k])` (all checked first; nothing changes on a rejection).
    pub fn set<T>(&mut self, vrs: &[u32], tag: TypeTag, values: &[T], convert: impl Fn(&T) -> Value) -> Outcome {
        self.cache_settable();
        for (&vr, value) in vrs.iter().zip(values) {
            let index = self.lookup(vr, tag)?;
            self.settable(index)?;
            self.check_value(index, &convert(value))?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            let index = vr as usize; // checked above
            match convert(value) {
                Value::Real(x) => self.store.reals[index] = x,
                Value::Integer(x) => self.store.integers[index] = x,
                Value::Boolean(x) => self.store.booleans[index] = x,
                Value::String(x) => self.store.set_string(index, x),
            }
        }
        self.dirty = true;
        Ok(())
    }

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
        self.dirty = true;
        self.enter(Mode::Instantiated);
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
        self.dirty = true;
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
        self.dirty = true;
        Ok(())
    }

    /// ME: the state derivatives at the current time, states and inputs.
    pub fn derivatives(&mut self) -> Outcome<Vec<f64>> {
        self.update();
        let derivatives: Vec<f64> = self.info.states.iter().map(|&(_, d)| self.store.reals[d]).collect();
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
        let ratio = h / dt;
        if ratio > MAX_SUBSTEPS {
            return Err(format!(
                "communicationStepSize = {h} s needs {ratio:.3e} internal steps of {dt} s; the limit is {MAX_SUBSTEPS:e} per doStep"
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
    /// changes only the states, the time and (with state events, through the event update
    /// after each substep) the Boolean discrete states, so those are kept aside and put back
    /// when the result is not finite (the step is rejected and changes nothing).
    fn step_in_place(&mut self, current: f64, h: f64) -> Outcome {
        let now = self.store.time();
        let states = &self.info.states;
        self.state_backup.clear();
        self.state_backup
            .extend(states.iter().map(|&(state, _)| self.store.reals[state]));
        let events = !self.info.event_indicators.is_empty();
        if events {
            self.flag_backup.clone_from(&self.store.booleans);
        }
        let stepped = cs_step(
            self.model.as_mut(),
            self.info,
            &mut self.store,
            &mut self.rk4,
            current,
            h,
        );
        self.dirty = true;
        let non_finite = states.iter().find(|&&(state, _)| !self.store.reals[state].is_finite());
        if stepped.is_err() || non_finite.is_some() {
            for (&(state, _), &x) in states.iter().zip(&self.state_backup) {
                self.store.reals[state] = x;
            }
            if events {
                self.store.booleans.clone_from(&self.flag_backup);
            }
            self.store.set_time(now);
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
        if let Some(index) = self.scratch.reals.iter().position(|x| !x.is_finite()) {
            return Err(self.non_finite_step(current, h, index, now));
        }
        self.dirty = true;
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
        if let Some(index) = work.reals.iter().position(|x| !x.is_finite()) {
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

    /// J v for the unknowns `unknowns` and the knowns `knowns` with seed `seed`, exactly, by
    /// one forward-mode dual evaluation of the equations.
    pub fn directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Outcome<Vec<f64>> {
        let (unknowns, knowns) = self.derivative_indices(unknowns, knowns)?;
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {}: not a finite number", seed[i]));
        }
        let mut duals: Vec<Dual64> = self.store.reals.iter().map(|&x| Dual64::from(x)).collect();
        for (&k, &s) in knowns.iter().zip(seed) {
            duals[k].eps += s;
        }
        self.model.equations_dual(&self.store, &mut duals);
        Ok(unknowns.iter().map(|&u| duals[u].eps).collect())
    }

    /// v^T J (FMI 3 adjoint derivatives): one dual evaluation per known.
    pub fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Outcome<Vec<f64>> {
        let (unknown_indices, known_indices) = self.derivative_indices(unknowns, knowns)?;
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {}: not a finite number", seed[i]));
        }
        let mut sensitivity = Vec::with_capacity(known_indices.len());
        for &k in &known_indices {
            let mut duals: Vec<Dual64> = self.store.reals.iter().map(|&x| Dual64::from(x)).collect();
            duals[k].eps = 1.0;
            self.model.equations_dual(&self.store, &mut duals);
            sensitivity.push(unknown_indices.iter().zip(seed).map(|(&u, &s)| s * duals[u].eps).sum());
        }
        Ok(sensitivity)
    }

    fn derivative_indices(&self, unknowns: &[u32], knowns: &[u32]) -> Outcome<(Vec<usize>, Vec<usize>)> {
        if !self.info.differentiable {
            return Err(format!(
                "{} does not provide directional derivatives (providesDirectionalDerivative(s) = false)",
                self.info.identifier
            ));
        }
        let unknown_indices = self.indices(unknowns, TypeTag::Float64)?;
        let known_indices = self.indices(knowns, TypeTag::Float64)?;
        for &k in &known_indices {
            let v = &self.info.variables[k];
            let is_state = self.info.states.iter().any(|&(s, _)| s == k);
            if v.is_calculated() || v.causality == Causality::Independent {
                return Err(format!(
                    "{} (value reference {k}) is not a known: directional derivatives are taken with respect to states, inputs and parameters",
                    v.name
                ));
            }
            if !is_state && v.causality == Causality::Local {
                return Err(format!("{} (value reference {k}) is not a known", v.name));
            }
        }
        Ok((unknown_indices, known_indices))
    }

    /// Why a restored store with `mode` and `last_step_time` is not a state this instance
    /// could be in, if it is not: the mode must be reachable for the version and interface;
    /// every value a setter could have written obeys the setters' rules; after
    /// initialization, the cross-parameter checks hold; the discrete states are consistent
    /// (the model's own check); the last step time is not after the time.
    pub fn check_restorable(&self, store: &Store, mode: Mode, last_step_time: f64) -> Outcome {
        if !super::sequence::reachable_modes(self.version, self.interface).contains(&mode) {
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
        self.dirty = true;
        self.enter(mode);
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

    use super::*;
    use crate::fmi::logger::Callback;
    use crate::model::Model;
    use crate::model::testing::{Counter, Impostor};

    fn stepping<M: Model>() -> Instance {
        let info: &'static ModelInfo = Box::leak(Box::new(ModelInfo::of::<M>()));
        let logger = Logger::new(
            Callback::Fmi3 {
                log_message: None,
                environment: std::ptr::null_mut(),
            },
            "test",
            false,
        );
        let mut instance = Instance::new(info, Version::Fmi3, Interface::CoSimulation, "test", logger, None);
        instance.setup_experiment(0.0, None, None).unwrap();
        instance.exit_initialization().unwrap();
        instance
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
