//! Minimal models for the tests of the Co-Simulation contract: [`Counter`] steps (it counts
//! its steps in `steps`), [`Impostor`] answers `CoSim::Composite` with `Counter`'s step, which
//! must fail at its first step, not step as a no-op, and [`Oscillator`] has a state that is
//! another state's derivative (der(x) = v), as FMI 3 allows.

use super::variables::{DefaultExperiment, Variable, internal_step_variable, time_variable};
use super::{CoSim, Composite, CompositeStep, Context, Model, ModelError, Real, Store};

/// The parts of [`Model`] the test models leave trivial: a default experiment of 1 s in steps
/// of 0.1 s, construction, no parameter checks, nothing to initialize.
macro_rules! trivial_setup {
    () => {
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
    };
}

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
    trivial_setup!();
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

/// x'' = -x with der(x) = v itself a state: the integrator's general path (the states and
/// their derivatives overlap, so they are not two separate runs of slots).
#[derive(Clone, Debug, Default)]
pub struct Oscillator;

impl Model for Oscillator {
    const IDENTIFIER: &'static str = "Oscillator";
    const DESCRIPTION: &'static str = "A harmonic oscillator, der(x) = v";
    fn variables() -> Vec<Variable> {
        let mut v = Variable::state_output("v", 0.0, "m/s", "Velocity, der(x)");
        if let super::Kind::Real { derivative_of, .. } = &mut v.kind {
            *derivative_of = Some(2);
        }
        vec![
            time_variable(),
            internal_step_variable(),
            Variable::state_output("x", 1.0, "m", "Position"),
            v,
            Variable::derivative("der(v)", 3, "m/s2", "Acceleration, -x"),
        ]
    }
    trivial_setup!();
    fn equations<T: Real>(&self, _store: &Store, reals: &mut [T]) {
        reals[4] = -reals[2];
    }
    fn probe_points(defaults: &Store) -> Vec<Store> {
        vec![defaults.clone()]
    }
}
