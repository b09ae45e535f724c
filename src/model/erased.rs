//! Type erasure: the FMI layer drives every model through `dyn DynModel` (and its static
//! `ModelInfo`), so it is written once and not monomorphized per FMU. This depends on the
//! [`Model`] contract only.

use std::any::Any;

use num_dual::Dual64;

use super::store::Store;
use super::{CoSim, Context, Model, ModelError};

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
    /// See [`Model::sample`].
    fn sample(&self, store: &mut Store);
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

    /// Computes every output of `store` in place: the equations, then the discrete outputs.
    fn evaluate(&self, store: &mut Store) {
        let mut reals = std::mem::take(&mut store.reals);
        self.equations_f64(store, &mut reals);
        store.reals = reals;
        self.discrete_outputs(store);
    }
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
    fn sample(&self, store: &mut Store) {
        Model::sample(self, store);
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
