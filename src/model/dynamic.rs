//! Type erasure: the FMI layer drives every model through `dyn DynModel` and a static
//! [`ModelInfo`], so it is written once and not monomorphized per FMU.

use std::any::Any;
use std::sync::OnceLock;

use num_dual::Dual64;

use super::structure::Structure;
use super::token::interface_token;
use super::variables::{Causality, DefaultExperiment, Variable};
use super::{CoSim, Context, Model, ModelError, Store};

/// The object-safe face of a [`Model`].
pub trait DynModel: Send + Sync {
    /// The equations in `f64`.
    fn equations_f64(&self, store: &Store, reals: &mut [f64]);
    /// See [`Model::derivatives`].
    fn derivatives_f64(&self, store: &Store, reals: &mut [f64]);
    /// The equations in forward-mode dual numbers (one direction per evaluation).
    fn equations_dual(&self, store: &Store, reals: &mut [Dual64]);
    /// See [`Model::check_parameters`].
    fn check_parameters(&self, store: &Store) -> Result<(), ModelError>;
    /// See [`Model::check_discrete_states`].
    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError>;
    /// See [`Model::initialize`].
    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError>;
    /// See [`Model::reload`].
    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError>;
    /// See [`Model::discrete_outputs`].
    fn discrete_outputs(&self, store: &mut Store);
    /// See [`Model::next_event_time`].
    fn next_event_time(&self, store: &Store) -> Option<f64>;
    /// See [`Model::update_discrete_states`].
    fn update_discrete_states(&self, store: &mut Store);
    /// See [`Model::co_simulation`].
    fn co_simulation(&self, store: &Store) -> CoSim;
    /// See [`Model::input_warning`].
    fn input_warning(&self, store: &Store) -> Option<String>;
    /// A boxed copy (FMU state snapshots).
    fn clone_box(&self) -> Box<dyn DynModel>;
    /// Makes this model a copy of `source` in place, reusing its allocations; false (and
    /// nothing changed) when `source` is another model type.
    fn copy_from(&mut self, source: &dyn DynModel) -> bool;
    /// The concrete model, for [`DynModel::copy_from`].
    fn as_any(&self) -> &dyn Any;
    /// The concrete model, for a composite's step ([`super::CompositeStep`]).
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

impl<M: Model> DynModel for M {
    fn equations_f64(&self, store: &Store, reals: &mut [f64]) {
        self.equations(store, reals);
    }
    fn derivatives_f64(&self, store: &Store, reals: &mut [f64]) {
        self.derivatives(store, reals);
    }
    fn equations_dual(&self, store: &Store, reals: &mut [Dual64]) {
        self.equations(store, reals);
    }
    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        Model::check_parameters(self, store)
    }
    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        Model::check_discrete_states(self, store)
    }
    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        Model::initialize(self, store, context)
    }
    fn reload(&mut self, store: &Store, context: &Context) -> Result<(), ModelError> {
        Model::reload(self, store, context)
    }
    fn discrete_outputs(&self, store: &mut Store) {
        Model::discrete_outputs(self, store);
    }
    fn next_event_time(&self, store: &Store) -> Option<f64> {
        Model::next_event_time(self, store)
    }
    fn update_discrete_states(&self, store: &mut Store) {
        Model::update_discrete_states(self, store);
    }
    fn input_warning(&self, store: &Store) -> Option<String> {
        Model::input_warning(self, store)
    }
    fn co_simulation(&self, store: &Store) -> CoSim {
        Model::co_simulation(self, store)
    }
    fn clone_box(&self) -> Box<dyn DynModel> {
        Box::new(self.clone())
    }
    fn copy_from(&mut self, source: &dyn DynModel) -> bool {
        match source.as_any().downcast_ref::<M>() {
            Some(source) => {
                self.clone_from(source);
                true
            }
            None => false,
        }
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// Everything static about one model: its table, token, states and structure.
pub struct ModelInfo {
    pub identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<Variable>,
    pub token: String,
    pub default_experiment: DefaultExperiment,
    /// (state index, derivative index) pairs, in table order of the derivatives.
    pub states: Vec<(usize, usize)>,
    /// Indices of the input variables.
    pub inputs: Vec<usize>,
    /// See [`Model::DIFFERENTIABLE`].
    pub differentiable: bool,
    /// See [`Model::MODEL_EXCHANGE`].
    pub model_exchange: bool,
    /// See [`Model::SERIALIZABLE`].
    pub serializable: bool,
    new_model: fn() -> Box<dyn DynModel>,
    probe_model: fn() -> Box<dyn DynModel>,
    probe_points: fn(&Store) -> Vec<Store>,
    /// See [`Model::dependency_aliases`].
    pub dependency_aliases: Vec<(usize, usize)>,
    /// See [`Model::symmetric_knowns`].
    pub symmetric_knowns: Vec<Vec<usize>>,
    /// See [`Model::symmetric_unknowns`].
    pub symmetric_unknowns: Vec<Vec<usize>>,
    /// See [`Model::parameters_reach_all_outputs`].
    pub parameters_reach_all_outputs: bool,
    /// See [`Model::event_indicators`].
    pub event_indicators: Vec<usize>,
    structure: OnceLock<Structure>,
}

fn boxed_new<M: Model>() -> Box<dyn DynModel> {
    Box::new(M::new())
}

fn boxed_probe<M: Model>() -> Box<dyn DynModel> {
    Box::new(M::probe_model())
}

/// Random admissible points the structure probe adds to each model's own.
const RANDOM_PROBES: usize = 256;

impl ModelInfo {
    /// The static description of model `M`.
    pub fn of<M: Model>() -> Self {
        let variables = M::variables();
        let states = variables
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.derivative_of().map(|state| (state, i)))
            .collect();
        let inputs = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
            .map(|(i, _)| i)
            .collect();
        Self {
            identifier: M::IDENTIFIER,
            description: M::DESCRIPTION,
            token: interface_token(M::IDENTIFIER, &variables),
            variables,
            default_experiment: M::default_experiment(),
            states,
            inputs,
            differentiable: M::DIFFERENTIABLE,
            model_exchange: M::MODEL_EXCHANGE,
            serializable: M::SERIALIZABLE,
            new_model: boxed_new::<M>,
            probe_model: boxed_probe::<M>,
            probe_points: M::probe_points,
            dependency_aliases: M::dependency_aliases(),
            symmetric_knowns: M::symmetric_knowns(),
            symmetric_unknowns: M::symmetric_unknowns(),
            parameters_reach_all_outputs: M::parameters_reach_all_outputs(),
            event_indicators: M::event_indicators(),
            structure: OnceLock::new(),
        }
    }

    /// A fresh model object.
    pub fn new_model(&self) -> Box<dyn DynModel> {
        (self.new_model)()
    }

    /// The model the structure is probed with (e.g. with a scene in which every ray hits).
    pub fn probe_model(&self) -> Box<dyn DynModel> {
        (self.probe_model)()
    }

    /// The start values of every variable.
    pub fn defaults(&self) -> Store {
        Store::from_table(&self.variables)
    }

    /// Computes every output of `store` in place: the equations, then the discrete part.
    pub fn evaluate(&self, model: &dyn DynModel, store: &mut Store) {
        let mut reals = std::mem::take(&mut store.reals);
        model.equations_f64(store, &mut reals);
        store.reals = reals;
        model.discrete_outputs(store);
    }

    /// The model's own probe points (its crafted operating points).
    pub fn probe_bases(&self) -> Vec<Store> {
        (self.probe_points)(&self.defaults())
    }

    /// The dependency structure, probed once from the equations and cached.
    pub fn structure(&self) -> &Structure {
        self.structure.get_or_init(|| {
            // the model's crafted points, and random admissible ones around them: a term that
            // vanishes at the defaults (Ixx = Iyy, an unsaturated mixer) shows somewhere
            let model = self.probe_model();
            let mut points = self.probe_bases();
            let random =
                super::admissible::admissible_points(self, model.as_ref(), &points, RANDOM_PROBES, 0x5eed_57c7);
            points.extend(random);
            Structure::probe(self, model.as_ref(), &points)
        })
    }
}
