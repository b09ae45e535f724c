//! The ModelStructure, derived from the equations themselves rather than written by hand.
//!
//! For every known (state, input, or start value / parameter for the initial unknowns) the
//! equations are evaluated with a dual seed on that known at several operating points; a real
//! unknown depends on the known when its derivative part is non-zero at any point. Booleans
//! and integers are probed by flipping / bumping them, and every known also by perturbing it
//! (+-1e-3 and +-10 relative), which catches discrete outputs and, for models that are not
//! differentiable, the real ones. Strings are assumed to reach every initial unknown. Probing
//! at generic points (see [`super::Model::probe_points`]) makes an accidental zero
//! practically impossible.

use num_dual::Dual64;

use super::Context;
use super::erased::DynModel;
use super::store::Store;
use super::variables::{Causality, Initial, Kind, Variable};

/// What the probe needs to know of a model besides its equations (`ModelInfo::probe_spec`
/// gives a model's).
#[derive(Clone, Copy, Debug)]
pub struct ProbeSpec<'a> {
    /// The variable table.
    pub variables: &'a [Variable],
    /// (state index, derivative index) pairs.
    pub states: &'a [(usize, usize)],
    /// See [`super::Model::event_indicators`].
    pub event_indicators: &'a [usize],
    /// See [`super::Model::DIFFERENTIABLE`].
    pub differentiable: bool,
    /// See [`super::Model::dependency_aliases`].
    pub dependency_aliases: &'a [(usize, usize)],
    /// See [`super::Model::symmetric_knowns`].
    pub symmetric_knowns: &'a [Vec<usize>],
    /// See [`super::Model::symmetric_unknowns`].
    pub symmetric_unknowns: &'a [Vec<usize>],
    /// See [`super::Model::parameters_reach_all_outputs`].
    pub parameters_reach_all_outputs: bool,
}

/// One unknown and the table indices of the knowns it depends on (ascending).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dependencies {
    pub unknown: usize,
    pub knowns: Vec<usize>,
}

/// The three lists of a ModelStructure, each in ascending table order.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Structure {
    pub outputs: Vec<Dependencies>,
    pub derivatives: Vec<Dependencies>,
    pub initial_unknowns: Vec<Dependencies>,
    /// FMI 3 `EventIndicator`s (FMI 2 only counts them).
    pub event_indicators: Vec<Dependencies>,
}

/// True for a known of the initial-unknown problem: inputs and variables with an exact start.
pub fn is_initial_known(v: &Variable) -> bool {
    v.causality == Causality::Input || (v.initial == Some(Initial::Exact) && v.causality != Causality::Independent)
}

/// True for a variable that belongs in `InitialUnknowns`: calculated/approx outputs and every
/// state derivative (the states of our models all have exact starts).
fn is_initial_unknown(v: &Variable) -> bool {
    let approx_or_calculated = matches!(v.initial, Some(Initial::Approx | Initial::Calculated));
    (v.causality == Causality::Output && approx_or_calculated) || v.derivative_of().is_some()
}

/// Adds to `depends` what the model declares beyond its probe: every parameter for every
/// initial unknown ([`super::Model::parameters_reach_all_outputs`]), the dependencies an
/// alias inherits, and the groups of knowns and unknowns that go together.
fn close_over_declarations(info: &ProbeSpec, depends: &mut [Vec<bool>]) {
    let table = info.variables;
    let n = table.len();
    if info.parameters_reach_all_outputs {
        for (u, row) in depends.iter_mut().enumerate() {
            if is_initial_unknown(&table[u]) {
                for (k, mark) in row.iter_mut().enumerate() {
                    *mark |= table[k].causality == Causality::Parameter;
                }
            }
        }
    }
    for &(alias, source) in info.dependency_aliases {
        let inherited = depends[source].clone();
        for (mark, from) in depends[alias].iter_mut().zip(inherited) {
            *mark |= from;
        }
    }
    for group in info.symmetric_knowns {
        for row in depends.iter_mut() {
            if group.iter().any(|&k| row[k]) {
                for &k in group {
                    row[k] = true;
                }
            }
        }
    }
    for group in info.symmetric_unknowns {
        let union: Vec<bool> = (0..n).map(|k| group.iter().any(|&u| depends[u][k])).collect();
        for &u in group {
            depends[u].clone_from(&union);
        }
    }
}

/// How many of the probe points (the model's own first) the initialization is probed at.
const INITIALIZED_PROBES: usize = 32;

/// The store `model`'s initialization (for Model Exchange or Co-Simulation, without a
/// resource folder: the probe gives the same answer in any process) and then its equations
/// give from `point` (what a read in Initialization Mode sees, `Instance::refresh`), or None
/// when it refuses the point.
fn initialized(model: &dyn DynModel, point: &Store, co_simulation: bool) -> Option<Store> {
    model.check_parameters(point).ok()?;
    let mut copy = model.clone_box();
    let mut store = point.clone();
    let context = Context {
        resources: None,
        co_simulation,
    };
    copy.initialize(&mut store, &context).ok()?;
    copy.evaluate(&mut store);
    Some(store)
}

/// The probe's perturbations of known `k` at `point`: a Real by +-1e-3 and +-10 times its
/// scale (small steps see smooth dependencies; large ones flip discrete outputs, as a ray
/// that stops hitting when the vehicle moves away), a Boolean flipped, an Integer bumped by
/// one; a String none (strings are assumed to reach every unknown).
fn perturbations(table: &[Variable], point: &Store, k: usize) -> Vec<Store> {
    match table[k].kind {
        Kind::Real { .. } => {
            let x = point.reals[k];
            let scale = x.abs().max(1.0);
            [1e-3, -1e-3, 10.0, -10.0]
                .iter()
                .map(|&d| {
                    let mut bumped = point.clone();
                    bumped.reals[k] = x + d * scale;
                    bumped
                })
                .collect()
        }
        Kind::Boolean { .. } | Kind::Integer { .. } => {
            let mut bumped = point.clone();
            bumped.booleans[k] = !bumped.booleans[k];
            bumped.integers[k] = bumped.integers[k].wrapping_add(1);
            vec![bumped]
        }
        Kind::String { .. } => Vec::new(),
    }
}

/// Whether unknown `u` (of kind `kind`) differs between `a` and `b`: bit for bit for a Real.
fn differs(kind: &Kind, a: &Store, b: &Store, u: usize) -> bool {
    match kind {
        Kind::Real { .. } => a.reals[u].to_bits() != b.reals[u].to_bits(),
        Kind::Integer { .. } => a.integers[u] != b.integers[u],
        Kind::Boolean { .. } => a.booleans[u] != b.booleans[u],
        Kind::String { .. } => a.strings[u] != b.strings[u],
    }
}

/// depends[u][k]: initial unknown u changes through the model's initialization when the
/// known k of the initial problem is perturbed (as [`Structure::probe`] perturbs), at any of
/// `points`. A perturbation the initialization refuses says nothing (the point is outside
/// the model's domain). Parameters are skipped when they reach every output anyway,
/// strings always (they are assumed to reach every initial unknown).
fn initialization_dependencies(info: &ProbeSpec, model: &dyn DynModel, points: &[Store]) -> Vec<Vec<bool>> {
    let table = info.variables;
    let n = table.len();
    let mut depends = vec![vec![false; n]; n];
    let unknowns: Vec<usize> = (0..n).filter(|&u| is_initial_unknown(&table[u])).collect();
    let probed = |v: &Variable| {
        is_initial_known(v)
            && !matches!(v.kind, Kind::String { .. })
            && !(info.parameters_reach_all_outputs && v.causality == Causality::Parameter)
    };
    for (point, co_simulation) in points.iter().flat_map(|p| [(p, false), (p, true)]) {
        let Some(base) = initialized(model, point, co_simulation) else {
            continue;
        };
        for k in (0..n).filter(|&k| probed(&table[k])) {
            for other in perturbations(table, point, k)
                .iter()
                .filter_map(|bumped| initialized(model, bumped, co_simulation))
            {
                for &u in &unknowns {
                    depends[u][k] |= differs(&table[u].kind, &other, &base, u);
                }
            }
        }
    }
    depends
}

impl Structure {
    /// Probes the structure of `model` at `points`.
    pub fn probe(info: &ProbeSpec, model: &dyn DynModel, points: &[Store]) -> Self {
        let table = info.variables;
        let n = table.len();
        let state_of_index: Vec<bool> = {
            let mut is_state = vec![false; n];
            for &(state, _) in info.states {
                is_state[state] = true;
            }
            is_state
        };
        // depends[u][k]: unknown u depends on known k somewhere.
        let mut depends = vec![vec![false; n]; n];
        let evaluated = |store: &Store| {
            let mut store = store.clone();
            model.evaluate(&mut store);
            store
        };
        for point in points {
            let base = evaluated(point);
            // marks every unknown whose value differs between `base` and `other`
            let mark_changes = |depends: &mut Vec<Vec<bool>>, other: &Store, k: usize| {
                for u in (0..n).filter(|&u| differs(&table[u].kind, other, &base, u)) {
                    depends[u][k] = true;
                }
            };
            for k in 0..n {
                let v = &table[k];
                let is_known = state_of_index[k] || v.causality == Causality::Input || is_initial_known(v);
                if !is_known {
                    continue;
                }
                for bumped in perturbations(table, point, k) {
                    mark_changes(&mut depends, &evaluated(&bumped), k);
                }
                match v.kind {
                    Kind::Real { .. } if info.differentiable => {
                        let mut duals: Vec<Dual64> = point.reals.iter().map(|&x| Dual64::from(x)).collect();
                        duals[k].eps = 1.0;
                        model.equations_dual(point, &mut duals);
                        // a NaN derivative part (sqrt at 0, say) says nothing: the random
                        // points decide those entries
                        for (u, d) in duals.iter().enumerate() {
                            if d.eps != 0.0 && d.eps.is_finite() {
                                depends[u][k] = true;
                            }
                        }
                    }
                    Kind::String { .. } => {
                        for row in depends.iter_mut() {
                            row[k] = true;
                        }
                    }
                    _ => {}
                }
            }
        }
        // the initial unknowns: what the equations show, and what the initialization adds
        let mut initial = initialization_dependencies(info, model, &points[..points.len().min(INITIALIZED_PROBES)]);
        for (row, equations) in initial.iter_mut().zip(&depends) {
            for (mark, &from) in row.iter_mut().zip(equations) {
                *mark |= from;
            }
        }
        close_over_declarations(info, &mut depends);
        close_over_declarations(info, &mut initial);
        let knowns_of = |u: usize, accept: &dyn Fn(usize) -> bool| Dependencies {
            unknown: u,
            knowns: (0..n).filter(|&k| depends[u][k] && accept(k)).collect(),
        };
        let run_known = |k: usize| state_of_index[k] || table[k].causality == Causality::Input;
        let init_known = |k: usize| is_initial_known(&table[k]);
        Self {
            outputs: (0..n)
                .filter(|&u| table[u].causality == Causality::Output)
                .map(|u| knowns_of(u, &run_known))
                .collect(),
            derivatives: info.states.iter().map(|&(_, der)| knowns_of(der, &run_known)).collect(),
            initial_unknowns: (0..n)
                .filter(|&u| is_initial_unknown(&table[u]))
                .map(|u| Dependencies {
                    unknown: u,
                    knowns: (0..n).filter(|&k| initial[u][k] && init_known(k)).collect(),
                })
                .collect(),
            event_indicators: info
                .event_indicators
                .iter()
                .map(|&u| knowns_of(u, &run_known))
                .collect(),
        }
    }

    /// The knowns of unknown `index` in the current mode's problem (FMI 3's
    /// `fmi3GetVariableDependencies`): initial unknowns during initialization, else outputs
    /// and derivatives. `None` when the variable is not an unknown there.
    pub fn dependencies_of(&self, index: usize, initialization: bool) -> Option<&Dependencies> {
        let lists: [&Vec<Dependencies>; 2] = if initialization {
            [&self.initial_unknowns, &self.initial_unknowns]
        } else {
            [&self.outputs, &self.derivatives]
        };
        lists.iter().flat_map(|l| l.iter()).find(|d| d.unknown == index)
    }
}
