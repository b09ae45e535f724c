//! The Co-Simulation solver: classic fixed-step RK4 over any model's continuous states,
//! inputs held constant over the communication step (zero-order hold).

use super::{CoSim, DynModel, ModelError, ModelInfo, Store};

/// The RK4 integrator of one model's continuous states, with reusable buffers (no
/// allocation per step). Besides the workspace it remembers one thing about its last
/// [`Rk4::integrate`]: where that started ([`Rk4::restore_start`]) and whether it ended finite
/// ([`Rk4::states_finite`]), read by the caller right after it. A copy starts with no such
/// memory (only the same states and buffer sizes).
#[derive(Debug)]
pub struct Rk4 {
    /// (state index, derivative index) pairs, as in [`ModelInfo::states`].
    states: Vec<(usize, usize)>,
    /// (first state, first derivative) when the states and their derivatives each fill
    /// consecutive slots in the same order (the plant's do): the stages then run on slices.
    runs: Option<(usize, usize)>,
    x0: Vec<f64>,
    /// The stages' derivatives (on the runs path the last one is read where it was written).
    k: [Vec<f64>; 4],
    /// The states at the start of the last [`Rk4::integrate`] when it took several substeps
    /// (with one, `x0` holds them already).
    start: Vec<f64>,
    /// The last `integrate` took several substeps (its start is in `start`, not `x0`).
    substepped: bool,
    /// Every state was finite at the end of the last step.
    finite: bool,
}

impl Clone for Rk4 {
    fn clone(&self) -> Self {
        Self::new(&self.states)
    }

    /// Takes `source`'s states, reusing this workspace's allocations (between copies of one
    /// model nothing changes).
    fn clone_from(&mut self, source: &Self) {
        self.states.clone_from(&source.states);
        self.runs = source.runs;
        let n = source.states.len();
        self.x0.resize(n, 0.0);
        for k in &mut self.k {
            k.resize(n, 0.0);
        }
        self.start.resize(n, 0.0);
        self.substepped = false;
        self.finite = true;
    }
}

/// The first slots of `pairs`' states and derivatives when each is a run of consecutive slots
/// (and the two runs do not overlap).
fn runs(pairs: &[(usize, usize)]) -> Option<(usize, usize)> {
    let &(state, derivative) = pairs.first()?;
    let n = pairs.len();
    let consecutive = pairs
        .iter()
        .enumerate()
        .all(|(i, &(s, d))| s == state + i && d == derivative + i);
    let apart = state + n <= derivative || derivative + n <= state;
    (consecutive && apart).then_some((state, derivative))
}

/// The states (mutable) and their derivatives in `reals`, two non-overlapping runs of `n`
/// slots starting at `(state, derivative)`.
#[inline]
fn run_slices(reals: &mut [f64], (state, derivative): (usize, usize), n: usize) -> (&mut [f64], &[f64]) {
    if state < derivative {
        let (head, tail) = reals.split_at_mut(derivative);
        (&mut head[state..][..n], &tail[..n])
    } else {
        let (head, tail) = reals.split_at_mut(state);
        (&mut tail[..n], &head[derivative..][..n])
    }
}

impl Rk4 {
    /// An integrator of the continuous states `states` ((state, derivative) index pairs).
    pub fn new(states: &[(usize, usize)]) -> Self {
        let n = states.len();
        Self {
            states: states.to_vec(),
            runs: runs(states),
            x0: vec![0.0; n],
            k: std::array::from_fn(|_| vec![0.0; n]),
            start: vec![0.0; n],
            substepped: false,
            finite: true,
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

    /// Copies the states of `reals` into `x0`.
    fn save_states(&mut self, reals: &[f64]) {
        match self.runs {
            Some((state, _)) => {
                let n = self.x0.len();
                self.x0.copy_from_slice(&reals[state..][..n]);
            }
            None => {
                for (x, &(s, _)) in self.x0.iter_mut().zip(&self.states) {
                    *x = reals[s];
                }
            }
        }
    }

    /// After stage `j`'s derivatives were evaluated into `reals`: k[j] takes them and the
    /// states move to x0 + a k[j], the next stage's point.
    fn next_stage(&mut self, reals: &mut [f64], j: usize, a: f64) {
        let Self {
            states, runs, x0, k, ..
        } = self;
        let k = &mut k[j];
        match *runs {
            Some(runs) => {
                let (x, dx) = run_slices(reals, runs, x0.len());
                for (((x, &dx), k), &x0) in x.iter_mut().zip(dx).zip(k.iter_mut()).zip(x0.iter()) {
                    *k = dx;
                    *x = x0 + a * dx;
                }
            }
            None => {
                // all derivatives first: a derivative may be another state (der(x) = v)
                for (k, &(_, d)) in k.iter_mut().zip(states.iter()) {
                    *k = reals[d];
                }
                for (i, &(s, _)) in states.iter().enumerate() {
                    reals[s] = x0[i] + a * k[i];
                }
            }
        }
    }

    /// After the last stage's derivatives (k3) were evaluated into `reals`: the states take
    /// the RK4 combination x0 + h/6 (k0 + 2 k1 + 2 k2 + k3). True when all are finite (checked
    /// as they are written).
    fn finish(&mut self, reals: &mut [f64], h: f64) -> bool {
        let [k0, k1, k2, k3] = &mut self.k;
        let mut finite = true;
        match self.runs {
            Some(runs) => {
                let (x, k3) = run_slices(reals, runs, self.x0.len());
                let ks = k0.iter().zip(k1.iter()).zip(k2.iter()).zip(k3);
                for ((x, &x0), (((&k0, &k1), &k2), &k3)) in x.iter_mut().zip(&self.x0).zip(ks) {
                    *x = x0 + h / 6.0 * (k0 + 2.0 * k1 + 2.0 * k2 + k3);
                    finite &= x.is_finite();
                }
            }
            None => {
                for (k, &(_, d)) in k3.iter_mut().zip(&self.states) {
                    *k = reals[d];
                }
                for (i, &(s, _)) in self.states.iter().enumerate() {
                    reals[s] = self.x0[i] + h / 6.0 * (k0[i] + 2.0 * k1[i] + 2.0 * k2[i] + k3[i]);
                    finite &= reals[s].is_finite();
                }
            }
        }
        finite
    }

    /// One RK4 step of length `h` on `store` (states and time advance in place). The stages
    /// are evaluated in the store itself, so its derivatives and calculated outputs are left
    /// as the last stage wrote them: the callers recompute the outputs before anyone reads
    /// them (they are a function of the store).
    pub fn step(&mut self, model: &dyn DynModel, store: &mut Store, h: f64) {
        let t = store.time();
        if self.states.is_empty() {
            // nothing to integrate (the equations have no side effects)
            self.finite = true;
            store.set_time(t + h);
            return;
        }
        // the equations read the reals from their argument only, so the store lends them
        let mut reals = std::mem::take(&mut store.reals);
        self.save_states(&reals);
        model.derivatives_f64(store, &mut reals);
        reals[0] = t + 0.5 * h;
        self.next_stage(&mut reals, 0, 0.5 * h);
        model.derivatives_f64(store, &mut reals);
        self.next_stage(&mut reals, 1, 0.5 * h);
        model.derivatives_f64(store, &mut reals);
        reals[0] = t + h;
        self.next_stage(&mut reals, 2, h);
        model.derivatives_f64(store, &mut reals);
        self.finite = self.finish(&mut reals, h);
        store.reals = reals;
        store.set_time(t + h);
    }

    /// Integrates over `h` with internal step `dt`. With `events` (a model with state events,
    /// such as the plant's ground contact), the discrete update runs after every substep:
    /// an event is handled at the end of the substep in which it happened.
    /// The states are kept aside at the start (see [`Rk4::restore_start`]), in the first
    /// substep's workspace when there is only one.
    pub fn integrate(&mut self, model: &dyn DynModel, store: &mut Store, (h, dt): (f64, f64), events: bool) {
        let (n, regular, last) = if h == dt { (1, h, h) } else { Self::substeps(h, dt) };
        self.substepped = n > 1;
        if self.substepped {
            let Self { states, start, .. } = self;
            for (x, &(s, _)) in start.iter_mut().zip(states.iter()) {
                *x = store.reals[s];
            }
        }
        for i in 0..n {
            let step = if i + 1 == n { last } else { regular };
            self.step(model, store, step);
            if events {
                model.update_discrete_states(store);
            }
        }
    }
}

impl Rk4 {
    /// True when every state was finite at the end of the last step (checked as the last
    /// stage wrote them, before that substep's event update, which only moves a state to a
    /// finite value such as a touchdown's).
    pub fn states_finite(&self) -> bool {
        self.finite
    }

    /// Puts the states the last [`Rk4::integrate`] started from back into `reals` (a rejected
    /// step changes nothing). Only meaningful right after that `integrate`, on the store it
    /// integrated.
    pub fn restore_start(&self, reals: &mut [f64]) {
        let start = if self.substepped { &self.start } else { &self.x0 };
        for (&x, &(s, _)) in start.iter().zip(&self.states) {
            reals[s] = x;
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
        model.sample(store);
        let reals = &mut store.reals;
        for &(state, derivative) in states {
            reals[state] += period * reals[derivative];
        }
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
            rk4.integrate(model, store, (h, dt), events);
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
        let mut rk4 = Rk4::new(&[]);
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

    /// The general path (a derivative that is another state) gives classic RK4 on x'' = -x,
    /// written out by hand.
    #[test]
    fn a_state_that_is_another_states_derivative_integrates_as_rk4() {
        let info = ModelInfo::of::<super::super::testing::Oscillator>();
        assert_eq!(info.states, vec![(2, 3), (3, 4)]);
        let model = info.new_model();
        let mut store = info.defaults();
        let mut rk4 = Rk4::new(&info.states);
        assert_eq!(rk4.runs, None);
        let h = 0.1;
        let f = |[x, v]: [f64; 2]| [v, -x];
        let mut expected = [1.0, 0.0];
        for _ in 0..10 {
            let at = |s: [f64; 2], k: [f64; 2], a: f64| [s[0] + a * k[0], s[1] + a * k[1]];
            let k0 = f(expected);
            let k1 = f(at(expected, k0, 0.5 * h));
            let k2 = f(at(expected, k1, 0.5 * h));
            let k3 = f(at(expected, k2, h));
            expected = std::array::from_fn(|i| expected[i] + h / 6.0 * (k0[i] + 2.0 * k1[i] + 2.0 * k2[i] + k3[i]));
            rk4.integrate(model.as_ref(), &mut store, (h, h), false);
            assert_eq!([store.reals[2], store.reals[3]], expected);
        }
        assert!((store.reals[2] - 1.0_f64.cos()).abs() < 1e-6);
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
