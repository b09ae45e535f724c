//! Minimal composite models for the tests of the Co-Simulation contract: [`Counter`] steps
//! (it counts its steps in `steps`), and [`Impostor`] answers `CoSim::Composite` with
//! `Counter`'s step, which must fail at its first step, not step as a no-op.

use super::variables::{DefaultExperiment, Variable, internal_step_variable, time_variable};
use super::{CoSim, Composite, CompositeStep, Context, Model, ModelError, Real, Store};

/// A composite that counts its steps; with `OWN_STEP` false it hands over `Counter`'s step
/// instead of its own.
#[derive(Clone, Debug, Default)]
pub struct Steps<const OWN_STEP: bool>;

/// The composite that steps by its own step.
pub type Counter = Steps<true>;
/// The composite that answers with another model's step.
pub type Impostor = Steps<false>;

impl<const OWN_STEP: bool> Model for Steps<OWN_STEP> {
    const IDENTIFIER: &'static str = if OWN_STEP { "Counter" } else { "Impostor" };
    const DESCRIPTION: &'static str = "Counts its composite steps";
    const MODEL_EXCHANGE: bool = false;
    fn variables() -> Vec<Variable> {
        vec![
            time_variable(),
            internal_step_variable(),
            Variable::discrete_local("steps", "1", "Composite steps taken"),
        ]
    }
    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.1,
        }
    }
    fn new() -> Self {
        Self
    }
    fn check_parameters(&self, _store: &Store) -> Result<(), ModelError> {
        Ok(())
    }
    fn initialize(&mut self, _store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}
    fn co_simulation(&self, _store: &Store) -> CoSim {
        CoSim::Composite(CompositeStep::of::<Counter>())
    }
    fn probe_points(defaults: &Store) -> Vec<Store> {
        vec![defaults.clone()]
    }
}

impl<const OWN_STEP: bool> Composite for Steps<OWN_STEP> {
    fn step(&mut self, store: &mut Store, _h: f64) -> Result<(), ModelError> {
        store.reals[2] += 1.0;
        Ok(())
    }
}
