//! The Co-Simulation solver: classic fixed-step RK4 over any model's continuous states,
//! inputs held constant over the communication step (zero-order hold).

use super::{CoSim, DynModel, ModelError, ModelInfo, Store};

/// Reusable RK4 buffers (no allocation per step). They are a workspace, not state: every
/// step overwrites them before reading them, so a copy only needs buffers of the same sizes.
#[derive(Debug)]
pub struct Rk4 {
    x0: Vec<f64>,
    k: [Vec<f64>; 4],
    reals: Vec<f64>,
}

impl Clone for Rk4 {
    fn clone(&self) -> Self {
        Self::new(self.x0.len(), self.reals.len())
    }

    /// Resizes this workspace to `source`'s sizes (a no-op between copies of one model).
    fn clone_from(&mut self, source: &Self) {
        self.x0.resize(source.x0.len(), 0.0);
        for k in &mut self.k {
            k.resize(source.x0.len(), 0.0);
        }
        self.reals.resize(source.reals.len(), 0.0);
    }
}

impl Rk4 {
    /// Buffers for `n_states` states and `n_vars` variables.
    pub fn new(n_states: usize, n_vars: usize) -> Self {
        Self {
            x0: vec![0.0; n_states],
            k: std::array::from_fn(|_| vec![0.0; n_states]),
            reals: vec![0.0; n_vars],
        }
    }

    /// The number of substeps and their length for a communication step `h` with internal
    /// step `dt`: equal substeps when h is a multiple of dt (within 1e-9), otherwise full
    /// steps of dt and a shorter last one.
    pub fn substeps(h: f64, dt: f64) -> (usize, f64, f64) {
        let ratio = h / dt;
        let nearest = ratio.round();
        if nearest >= 1.0 && (ratio - nearest).abs() < 1e-9 * nearest {
            let n = nearest as usize;
            (n, h / nearest, h / nearest)
        } else {
            let full = ratio.floor();
            let last = h - full * dt;
            (full as usize + 1, dt, last)
        }
    }

    /// Evaluates the derivatives of the states in `self.reals` into `k[stage]`.
    fn stage(&mut self, model: &dyn DynModel, store: &Store, states: &[(usize, usize)], stage: usize) {
        model.derivatives_f64(store, &mut self.reals);
        for (slot, &(_, der)) in self.k[stage].iter_mut().zip(states) {
            *slot = self.reals[der];
        }
    }

    fn set_states(&mut self, states: &[(usize, usize)], stage: Option<(usize, f64)>) {
        for (i, &(s, _)) in states.iter().enumerate() {
            self.reals[s] = match stage {
                Some((k, a)) => self.x0[i] + a * self.k[k][i],
                None => self.x0[i],
            };
        }
    }

    /// One RK4 step of length `h` on `store` (states and time advance in place).
    pub fn step(&mut self, model: &dyn DynModel, store: &mut Store, states: &[(usize, usize)], h: f64) {
        let t = store.time();
        if states.is_empty() {
            // nothing to integrate (the equations have no side effects)
            store.set_time(t + h);
            return;
        }
        self.reals.copy_from_slice(&store.reals);
        for (i, &(s, _)) in states.iter().enumerate() {
            self.x0[i] = store.reals[s];
        }
        self.stage(model, store, states, 0);
        self.reals[0] = t + 0.5 * h;
        self.set_states(states, Some((0, 0.5 * h)));
        self.stage(model, store, states, 1);
        self.set_states(states, Some((1, 0.5 * h)));
        self.stage(model, store, states, 2);
        self.reals[0] = t + h;
        self.set_states(states, Some((2, h)));
        self.stage(model, store, states, 3);
        for (i, &(s, _)) in states.iter().enumerate() {
            let k = &self.k;
            store.reals[s] = self.x0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
        }
        store.set_time(t + h);
    }

    /// Integrates over `h` with internal step `dt`. With `events` (a model with state events,
    /// such as the plant's ground contact), the discrete update runs after every substep:
    /// an event is handled at the end of the substep in which it happened.
    pub fn integrate(
        &mut self,
        model: &dyn DynModel,
        store: &mut Store,
        states: &[(usize, usize)],
        (h, dt): (f64, f64),
        events: bool,
    ) {
        let (n, regular, last) = Self::substeps(h, dt);
        for i in 0..n {
            let step = if i + 1 == n { last } else { regular };
            self.step(model, store, states, step);
            if events {
                model.update_discrete_states(store);
            }
        }
    }
}

/// The most samples one sampled step may run (the instance refuses longer steps first).
pub const MAX_SAMPLES: f64 = 1e7;

/// A sampled model's step from the store's time to `end`. Its samples are the instants
/// k * `period` (k an integer) in [t, end): at each, with the inputs held, the discrete update
/// runs and the continuous states take one forward-Euler step over the whole period. The
/// states therefore change only at sample instants, whatever the communication steps: shorter
/// than the period, longer, not a multiple of it, or variable. A sample at `end` belongs to
/// the next step, so consecutive steps (each starting where the last ended) handle every
/// sample exactly once. The sample count is fixed before the loop and at most MAX_SAMPLES.
/// The time ends at `end`.
pub fn sampled_euler(model: &dyn DynModel, store: &mut Store, states: &[(usize, usize)], end: f64, period: f64) {
    let start = store.time();
    // a communication point within a millionth of a period of a sample is at that sample
    let slack = 1e-6 * period;
    let first = ((start - slack) / period).ceil();
    let count = (((end - slack) / period).ceil() - first).clamp(0.0, MAX_SAMPLES) as u64;
    for i in 0..count {
        store.set_time((first + i as f64) * period);
        model.update_discrete_states(store);
        let mut reals = std::mem::take(&mut store.reals);
        model.equations_f64(store, &mut reals);
        for &(state, derivative) in states {
            reals[state] += period * reals[derivative];
        }
        store.reals = reals;
    }
    store.set_time(end);
}

/// One Co-Simulation step of a model from `current` over `h`, as its FMU's doStep advances
/// it and as a composite's units step: the one place the stepping rule ([`CoSim`]) is
/// applied. An integrated model takes RK4 substeps of the store's internal step
/// (`reals[1]`) from `current`; a sampled model runs [`sampled_euler`] over the samples of
/// [the store's own time, `current + h`) (the caller's time and the store's agree within the
/// importer's rounding, and consecutive steps then cover the time without gap or overlap); a
/// composite runs its [`Composite`](super::Composite) step from `current`. The time ends at
/// `current + h`; the outputs are left to the caller (they are a function of the store). A
/// composite's step may fail; then the store and the model are partly stepped and the caller
/// discards them.
pub fn cs_step(
    model: &mut dyn DynModel,
    info: &ModelInfo,
    store: &mut Store,
    rk4: &mut Rk4,
    current: f64,
    h: f64,
) -> Result<(), ModelError> {
    match model.co_simulation(store) {
        CoSim::Integrate => {
            store.set_time(current);
            let dt = store.reals[1];
            let events = !info.event_indicators.is_empty();
            rk4.integrate(model, store, &info.states, (h, dt), events);
        }
        CoSim::Sampled(period) => sampled_euler(model, store, &info.states, current + h, period),
        CoSim::Composite(step) => {
            store.set_time(current);
            step.run(model.as_any_mut(), store, h)?;
        }
    }
    store.set_time(current + h);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step_once(info: &ModelInfo) -> (Result<(), ModelError>, Store) {
        let mut model = info.new_model();
        let mut store = info.defaults();
        let mut rk4 = Rk4::new(0, store.reals.len());
        let result = cs_step(model.as_mut(), info, &mut store, &mut rk4, 0.0, 0.1);
        (result, store)
    }

    #[test]
    fn a_composite_steps_by_its_own_step() {
        let (result, store) = step_once(&ModelInfo::of::<super::super::testing::Counter>());
        assert_eq!(result, Ok(()));
        assert_eq!(store.reals[2], 1.0);
        assert_eq!(store.time(), 0.1);
    }

    #[test]
    fn a_composite_with_another_models_step_fails_instead_of_doing_nothing() {
        let (result, store) = step_once(&ModelInfo::of::<super::super::testing::Impostor>());
        assert!(
            matches!(&result, Err(ModelError::Failed(m)) if m.contains("the step of Counter")),
            "{result:?}"
        );
        assert_eq!(store.reals[2], 0.0);
    }

    #[test]
    fn substeps_split_exactly() {
        assert_eq!(Rk4::substeps(0.01, 0.001).0, 10);
        let (n, regular, last) = Rk4::substeps(0.0105, 0.001);
        assert_eq!(n, 11);
        assert_eq!(regular, 0.001);
        assert!((last - 0.0005).abs() < 1e-15);
        let (n, _, last) = Rk4::substeps(0.0004, 0.001);
        assert_eq!(n, 1);
        assert!((last - 0.0004).abs() < 1e-18);
    }
}
