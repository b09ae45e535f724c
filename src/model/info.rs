//! The static face of one model ([`ModelInfo`]): its table, token, states and flags, the
//! constructors of its type-erased objects, and its probed structure (cached).

use std::sync::OnceLock;

use super::Model;
use super::admissible::admissible_points;
use super::erased::DynModel;
use super::store::Store;
use super::structure::{ProbeSpec, Structure};
use super::token::interface_token;
use super::variables::{Causality, DefaultExperiment, Kind, Variable};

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
    /// The Boolean variables a model's own update may change (neither parameters nor inputs:
    /// the plant's `on_ground`), kept aside by a Co-Simulation step that may be rejected.
    pub discrete_flags: Vec<usize>,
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
        let discrete_flags = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                matches!(v.kind, Kind::Boolean { .. })
                    && !matches!(v.causality, Causality::Parameter | Causality::Input)
            })
            .map(|(i, _)| i)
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
            discrete_flags,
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

    /// Computes every output of `store` in place (see [`DynModel::evaluate`]).
    pub fn evaluate(&self, model: &dyn DynModel, store: &mut Store) {
        model.evaluate(store);
    }

    /// What the structure probe and the admissible points need to know of the model.
    pub fn probe_spec(&self) -> ProbeSpec<'_> {
        ProbeSpec {
            variables: &self.variables,
            states: &self.states,
            event_indicators: &self.event_indicators,
            differentiable: self.differentiable,
            dependency_aliases: &self.dependency_aliases,
            symmetric_knowns: &self.symmetric_knowns,
            symmetric_unknowns: &self.symmetric_unknowns,
            parameters_reach_all_outputs: self.parameters_reach_all_outputs,
        }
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
            let spec = self.probe_spec();
            let random = admissible_points(&spec, model.as_ref(), &points, RANDOM_PROBES, 0x5eed_57c7);
            points.extend(random);
            Structure::probe(&spec, model.as_ref(), &points)
        })
    }
}
