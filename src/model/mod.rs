//! The contract between an FMU's equations and the generic FMI layer.
//!
//! A model is a variable table ([`Variable`]) plus an implementation of [`Model`]: the
//! equations are written once, generic over [`Real`], and evaluated with `f64` for
//! simulation and with dual numbers for exact directional derivatives.
#![forbid(unsafe_code)]

pub mod admissible;
pub mod composite;
mod erased;
mod info;
pub mod parameter_set;
pub mod stepper;
mod store;
mod structure;
#[cfg(test)]
pub(crate) mod testing;
mod token;
mod variables;

pub use erased::DynModel;
pub use info::ModelInfo;
pub use store::{Store, Value};
pub use structure::{Dependencies, ProbeSpec, Structure, is_initial_known};
pub use token::{checksum, interface_token};
pub use variables::{
    Causality, DefaultExperiment, Initial, Kind, Text, Variability, Variable, internal_step_variable, time_variable,
};

use nalgebra::RealField;
use num_dual::DualNum;

/// The scalar type the equations are written in: `f64`, or a dual number over `f64`.
pub trait Real: DualNum<Primitive = f64> + RealField + Copy {}
impl<T: DualNum<Primitive = f64> + RealField + Copy> Real for T {}

/// What the importer told the FMU about its surroundings.
#[derive(Clone, Debug, Default)]
pub struct Context {
    /// The FMU's unpacked `resources/` folder, if the importer gave one.
    pub resources: Option<std::path::PathBuf>,
    /// True for a Co-Simulation instance, false for Model Exchange.
    pub co_simulation: bool,
}

/// A failure reported by a model, turned into one logged error by the FMI layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A variable holds a value the model cannot work with.
    #[error("{name} = {value}: {reason}")]
    InvalidValue {
        name: &'static str,
        value: String,
        reason: String,
    },
    /// Any other failure, described in full.
    #[error("{0}")]
    Failed(String),
}

impl ModelError {
    /// An invalid real value, naming the variable.
    pub fn invalid(name: &'static str, value: f64, reason: impl Into<String>) -> Self {
        Self::InvalidValue {
            name,
            value: format!("{value:?}"),
            reason: reason.into(),
        }
    }
}

/// How one Co-Simulation step (doStep, or a composite's sub-step) advances a model. The one
/// place that acts on it is [`stepper::cs_step`].
#[derive(Clone, Copy, Debug)]
pub enum CoSim {
    /// RK4 over the continuous states at the store's `internal_step`, the inputs held; with
    /// event indicators, the discrete-state update after every substep.
    Integrate,
    /// A sampled model with this period: at every sample instant the discrete-state update,
    /// then one forward-Euler step of the continuous states over the period (see
    /// [`stepper::sampled_euler`]).
    Sampled(f64),
    /// A composite that steps its own sub-models: its [`Composite::step`], reached through
    /// the handle, which only a model implementing [`Composite`] can make.
    Composite(CompositeStep),
}

/// A model that advances itself in Co-Simulation (it runs sub-models of its own). Its
/// [`Model::co_simulation`] answers `CoSim::Composite(CompositeStep::of::<Self>())`; a model
/// that does not implement this trait cannot make that answer:
///
/// ```compile_fail
/// use quadfmu::model::{CoSim, CompositeStep};
/// struct NotAComposite;
/// let _ = CoSim::Composite(CompositeStep::of::<NotAComposite>());
/// ```
pub trait Composite: Model {
    /// One Co-Simulation step from the store's time over `h`: the sub-models step and the
    /// store's outputs are this model's record of them.
    fn step(&mut self, store: &mut Store, h: f64) -> Result<(), ModelError>;
}

/// The step of a [`Composite`] model `M`, as a value [`CoSim::Composite`] carries (so the
/// type-erased layers can call it without knowing `M`).
#[derive(Clone, Copy)]
pub struct CompositeStep {
    identifier: &'static str,
    step: StepFn,
}

/// A composite's step on its type-erased self.
type StepFn = fn(&mut dyn std::any::Any, &mut Store, f64) -> Result<(), ModelError>;

impl CompositeStep {
    /// The step of `M`.
    pub fn of<M: Composite>() -> Self {
        fn step<M: Composite>(model: &mut dyn std::any::Any, store: &mut Store, h: f64) -> Result<(), ModelError> {
            match model.downcast_mut::<M>() {
                Some(model) => model.step(store, h),
                None => Err(ModelError::Failed(format!(
                    "the model answered CoSim::Composite with the step of {}, which it is not",
                    M::IDENTIFIER
                ))),
            }
        }
        Self {
            identifier: M::IDENTIFIER,
            step: step::<M>,
        }
    }

    /// Steps `model` from the store's time over `h`. It must be the `M` of
    /// [`CompositeStep::of`]: another model is an error, not a step.
    pub fn run(self, model: &mut dyn std::any::Any, store: &mut Store, h: f64) -> Result<(), ModelError> {
        (self.step)(model, store, h)
    }
}

impl std::fmt::Debug for CompositeStep {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CompositeStep({})", self.identifier)
    }
}

/// One FMU's behaviour. The variable table lives beside it in the same file (see
/// `crate::fmus`); the FMI layer owns the values (a [`Store`]) and calls these functions.
pub trait Model: Clone + Send + Sync + 'static {
    /// The FMU's `modelIdentifier` (also the name of the shared library inside it).
    const IDENTIFIER: &'static str;
    /// True when `equations` carry every dependency, so dual numbers give exact directional
    /// derivatives (declared in the XML). False for models whose outputs come from
    /// [`Model::discrete_outputs`]: no derivatives are declared and the structure is probed by
    /// perturbation.
    const DIFFERENTIABLE: bool = true;
    /// False for a Co-Simulation-only FMU (no ModelExchange element, ME instantiation refused).
    const MODEL_EXCHANGE: bool = true;
    /// False when the FMU state cannot be serialized (internal state outside the store);
    /// in-memory get/set still works.
    const SERIALIZABLE: bool = true;
    /// One sentence for the modelDescription.
    const DESCRIPTION: &'static str;

    /// The variable table: index = value reference; index 0 is `time`, index 1 `internal_step`.
    fn variables() -> Vec<Variable>;

    /// The default experiment written into the modelDescription.
    fn default_experiment() -> DefaultExperiment;

    /// A fresh model (internal, non-variable state only; values live in the [`Store`]).
    fn new() -> Self;

    /// Checks relations between parameters that a per-variable min/max cannot express.
    /// Called on leaving initialization mode; an error keeps the instance in that mode.
    fn check_parameters(&self, store: &Store) -> Result<(), ModelError>;

    /// Prepares the model after the checks passed (e.g. normalizes a quaternion start, loads
    /// a scene from the resources).
    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError>;

    /// Checks that the discrete states of a restored FMU state are ones the model can hold
    /// (counts within their capacity, timers not negative, sample and update times not after
    /// the store's time). The default has no discrete state to check.
    fn check_discrete_states(&self, _store: &Store) -> Result<(), ModelError> {
        Ok(())
    }

    /// Rebuilds what the model derives from its parameters (a loaded scene, ...) after a
    /// serialized FMU state was restored into a fresh model. The default has nothing to do.
    fn reload(&mut self, _store: &Store, _context: &Context) -> Result<(), ModelError> {
        Ok(())
    }

    /// Evaluates the equations: reads parameters, inputs and states from `reals` (indexed like
    /// the variable table; non-real and discrete values come from `store`) and writes every
    /// derivative and every calculated output/local back into `reals`.
    fn equations<T: Real>(&self, store: &Store, reals: &mut [T]);

    /// What an integrator stage needs: at least every derivative, as [`Model::equations`]
    /// writes it (other slots may be left as they are). A model whose outputs cost more than
    /// its right-hand side (the plant's Euler angles) computes only the derivatives here.
    fn derivatives(&self, store: &Store, reals: &mut [f64]) {
        self.equations(store, reals);
    }

    /// The part of the model that is not a differentiable equation: Boolean and integer
    /// outputs, sample-and-hold, ray casts. Called after [`Model::equations`] every time the
    /// outputs are computed; it must be a function of the store (reading twice changes nothing).
    fn discrete_outputs(&self, _store: &mut Store) {}

    /// The discrete-state update: at every sample in Co-Simulation (see
    /// [`CoSim::Sampled`]), at every event in Model Exchange, and once when
    /// initialization ends. The default has no discrete state.
    fn update_discrete_states(&self, _store: &mut Store) {}

    /// One sample of a sampled model ([`CoSim::Sampled`]): the discrete update, then the
    /// equations at the updated store (the Euler step reads the derivatives they write). The
    /// default is exactly that. A model whose update already evaluated its equations on the
    /// very values they then read may write that evaluation instead (the store ends the same).
    fn sample(&self, store: &mut Store) {
        self.update_discrete_states(store);
        let mut reals = std::mem::take(&mut store.reals);
        self.equations(store, &mut reals);
        store.reals = reals;
    }

    /// Table indices of the variables that are ME event indicators (written by the equations;
    /// a sign change is a state event that calls [`Model::update_discrete_states`]).
    fn event_indicators() -> Vec<usize> {
        Vec::new()
    }

    /// A warning about the current inputs, when the model reads some of them in a substituted
    /// way (for example a zero quaternion read as level). The FMI layer logs it and the step
    /// returns Warning.
    fn input_warning(&self, _store: &Store) -> Option<String> {
        None
    }

    /// How a Co-Simulation step advances this model (see [`CoSim`]). The default integrates
    /// the continuous states by RK4 at `internal_step`.
    fn co_simulation(&self, _store: &Store) -> CoSim {
        CoSim::Integrate
    }

    /// The next time event after the store's time (Model Exchange asks for it in event mode),
    /// e.g. the instant a discrete output changes. The default has none.
    fn next_event_time(&self, _store: &Store) -> Option<f64> {
        None
    }

    /// True when every initial unknown depends on every parameter (a model that plans from
    /// its parameters at initialization, which the structure probe cannot re-run).
    fn parameters_reach_all_outputs() -> bool {
        false
    }

    /// Pairs (a, b) of table indices where unknown `a` is a function of unknown `b` (a hit
    /// flag of its range): `a` gets every dependency probed for `b`, since a discrete flag
    /// rarely flips under the probe's perturbations.
    fn dependency_aliases() -> Vec<(usize, usize)> {
        Vec::new()
    }

    /// Groups of interchangeable knowns (the same law applied to each, as the eight rays'
    /// hit points): an unknown that depends on one member depends on all of them, so the
    /// structure is symmetric even where a probe saw only some members act.
    fn symmetric_knowns() -> Vec<Vec<usize>> {
        Vec::new()
    }

    /// Groups of unknowns computed by one law from the same quantities (the four rotor
    /// commands of one mixer): each gets the union of the group's dependencies.
    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        Vec::new()
    }

    /// The model used to probe the structure (e.g. with a scene in which every ray hits).
    fn probe_model() -> Self {
        Self::new()
    }

    /// Operating points at which the dependency structure is probed: every optional effect
    /// that adds a dependency must be switched on in at least one of them.
    fn probe_points(defaults: &Store) -> Vec<Store>;
}
