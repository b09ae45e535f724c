//! One FMU instance, version-neutral: values, mode, logging, and every operation the shims
//! forward. Operations validate everything before changing anything, so a rejected call
//! (Error) leaves the instance exactly as it was. The operations are grouped by job: value
//! access ([`values`]), the lifecycle ([`lifecycle`]), Model Exchange ([`me`]), the
//! Co-Simulation step ([`cs`]) and the derivatives ([`derivatives`]).

mod cs;
mod derivatives;
mod lifecycle;
mod me;
mod values;

use std::ffi::CString;
use std::path::PathBuf;

use super::logger::{Category, Logger};
use super::sequence::{Mode, Op, SequenceTable};
use super::types::{Interface, Status, Version};
use crate::model::stepper::Rk4;
use crate::model::{Context, DynModel, ModelInfo, Store, is_initial_known};
pub use values::TypeTag;
use values::ValueCheck;

/// A rejected call: the message is logged under logStatusError and the call returns Error.
pub type Rejection = String;

/// The outcome of an operation.
pub type Outcome<T = ()> = Result<T, Rejection>;

/// The tolerance for comparing the importer's time with ours.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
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
    /// The call-sequence table of this version and interface type.
    sequence: SequenceTable,
    dirty: bool,
    strings_out: Vec<CString>,
    rk4: Rk4,
    /// The copy a sampled or composite Co-Simulation step is computed on before it is
    /// committed (kept, so a step allocates nothing; continuous models step in place).
    scratch: Store,
    /// The states before an ME event update (to tell whether it changed one).
    state_backup: Vec<f64>,
    /// The values of [`ModelInfo::discrete_flags`] before an in-place step of a model with
    /// state events.
    flag_backup: Vec<bool>,
    /// [`ValueCheck`] of every variable.
    checks: Vec<ValueCheck>,
    /// [`Instance::may_set`] of every variable in the mode it was computed for.
    settable: (Option<Mode>, Vec<bool>),
    /// In Initialization Mode, the initial values a read of a calculated variable sees
    /// ([`Instance::refresh`]); None until the first such read and outside that mode.
    initial_values: Option<Store>,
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
        let rk4 = Rk4::new(&info.states);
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
            sequence: SequenceTable::new(version, interface),
            dirty: true,
            strings_out: Vec::new(),
            rk4,
            scratch: store_copy,
            state_backup: Vec::with_capacity(info.states.len()),
            flag_backup: Vec::with_capacity(info.variables.len()),
            checks: info.variables.iter().map(ValueCheck::of).collect(),
            settable: (None, Vec::new()),
            initial_values: None,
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
                    "the resource folder {} does not exist (a bundled scene given by name is then generated in memory)",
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
        if self.sequence.allows(op, self.mode) {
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

    fn variable_name(&self, index: usize) -> &str {
        &self.info.variables[index].name
    }

    /// Recomputes every calculated variable from the current knowns, if anything changed.
    pub fn update(&mut self) {
        if !self.dirty {
            return;
        }
        self.info.evaluate(self.model.as_ref(), &mut self.store);
        self.dirty = false;
    }

    /// Makes what a read sees current: in Initialization Mode the initial values, which the
    /// model computes on leaving that mode (its initialization from the values set so far,
    /// run on a copy, then its equations), kept apart from the store in
    /// [`Instance::initial_values`] so the store, and so exitInitializationMode, stay exactly
    /// as the importer set them; a master that reads in Initialization Mode sees what the
    /// first step starts from (a sensor's ranges with its scene loaded, a reference seeded
    /// from the vehicle). Otherwise the equations at the current values
    /// ([`Instance::update`]). An error when the values set so far cannot be initialized
    /// (exitInitializationMode would refuse them too).
    pub fn refresh(&mut self) -> Outcome {
        if self.mode != Mode::InitializationMode {
            self.initial_values = None;
            self.update();
            return Ok(());
        }
        if self.initial_values.is_none() {
            let initialized = self
                .initialized()
                .map_err(|e| format!("the initial values cannot be computed from the values set so far: {e}"))?;
            self.initial_values = Some(initialized);
        }
        Ok(())
    }

    /// Marks every calculated value stale: the next read recomputes it.
    fn touch(&mut self) {
        self.dirty = true;
        self.initial_values = None;
    }

    /// The store a read of variable `index` sees: in Initialization Mode a calculated
    /// variable's initial value ([`Instance::refresh`]), else the store (a known reads as set).
    pub fn read_view(&self, index: usize) -> &Store {
        match &self.initial_values {
            Some(initial)
                if self.mode == Mode::InitializationMode && !is_initial_known(&self.info.variables[index]) =>
            {
                initial
            }
            _ => &self.store,
        }
    }

    /// True when reading `vrs` needs [`Instance::refresh`]: outside Initialization Mode
    /// always; in it, only for a calculated variable (a known reads as set, so reading one
    /// never runs the initialization).
    pub fn reads_calculated(&self, vrs: &[u32]) -> bool {
        self.mode != Mode::InitializationMode
            || vrs
                .iter()
                .any(|&vr| !is_initial_known(&self.info.variables[vr as usize]))
    }

    /// The store as exitInitializationMode would leave it (nothing of the instance changed).
    fn initialized(&self) -> Result<Store, crate::model::ModelError> {
        self.model.check_parameters(&self.store)?;
        let mut model = self.model.clone_box();
        let mut store = self.store.clone();
        model.initialize(&mut store, &self.context())?;
        self.info.evaluate(model.as_ref(), &mut store);
        Ok(store)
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

    /// What the model needs to know about the importer's side.
    pub fn context(&self) -> Context {
        Context {
            resources: self.resources.clone(),
            co_simulation: self.interface == Interface::CoSimulation,
        }
    }
}
