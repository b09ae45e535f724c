//! The composite engine: named instances of models (units) closed by a resolved wiring and
//! stepped together as one Co-Simulation. Each step: every unit steps as its own FMU would
//! ([`cs_step`]), then the exchange in unit order (Gauss-Seidel: each unit gets its inputs
//! from the current outputs and recomputes before the next one reads it). It knows nothing of
//! any particular loop: the wiring says which units, which links and which parameter values
//! each unit takes from its host (the composite FMU, or a test).

use std::sync::Arc;

use super::stepper::{Rk4, cs_step};
use super::{Causality, Context, DynModel, Initial, Kind, ModelError, ModelInfo, Store, Value, Variable};

/// One connection by unit and table index; `boolean` for Boolean variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Link {
    pub source: usize,
    pub output: usize,
    pub target: usize,
    pub input: usize,
    pub boolean: bool,
}

/// Where a bound parameter's value comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// A value written in the wiring.
    Literal(Value),
    /// A value the host names (a composite parameter, or one it derives from the scene).
    Host(String),
    /// A Real value the host names, plus a constant.
    Offset { from: String, add: f64 },
}

/// One parameter (or exact start value) of a unit, set before the unit initializes.
#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    pub variable: usize,
    pub source: Source,
}

/// The resolved wiring: the units in exchange order (their instance names, models and
/// bindings), the step and the links.
#[derive(Clone)]
pub struct Wiring {
    pub names: Vec<String>,
    pub units: Vec<&'static ModelInfo>,
    pub bindings: Vec<Vec<Binding>>,
    pub step: f64,
    /// Grouped by target in exchange order (each group in file order).
    pub links: Vec<Link>,
}

impl Wiring {
    /// The links into `target`.
    pub fn links_into(&self, target: usize) -> &[Link] {
        let start = self.links.partition_point(|link| link.target < target);
        let end = self.links.partition_point(|link| link.target <= target);
        &self.links[start..end]
    }

    /// True when the exchange reads `unit`'s outputs before it recomputes them (a link back
    /// to a unit earlier in the order, or to itself): then its outputs must be computed right
    /// after its step. Otherwise they are recomputed in the exchange, with its new inputs,
    /// before anything reads them.
    pub fn read_before_exchanged(&self, unit: usize) -> bool {
        self.links.iter().any(|link| link.source == unit && link.target <= unit)
    }

    /// The unit named `name`.
    pub fn unit(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Checks every host reference of the bindings against the host's values: each must exist
    /// and have the bound variable's type (a Real for an offset).
    pub fn check_host(&self, host: &dyn Fn(&str) -> Option<Value>) -> Result<(), String> {
        for (unit, bindings) in self.bindings.iter().enumerate() {
            for binding in bindings {
                let variable = &self.units[unit].variables[binding.variable];
                let (name, offset) = match &binding.source {
                    Source::Literal(_) => continue,
                    Source::Host(name) => (name, false),
                    Source::Offset { from, .. } => (from, true),
                };
                let at = format!("wiring: unit {}: parameter {}", self.names[unit], variable.name);
                let value = host(name).ok_or_else(|| format!("{at}: the host has no value {name}"))?;
                if offset && !matches!(value, Value::Real(_)) {
                    return Err(format!(
                        "{at}: an offset needs a Real, and {name} is {}",
                        type_name(&value)
                    ));
                }
                if !fits(&variable.kind, &value) {
                    return Err(format!(
                        "{at} is {}, and the host's {name} is {}",
                        kind_name(&variable.kind),
                        type_name(&value)
                    ));
                }
            }
        }
        Ok(())
    }
}

impl std::fmt::Debug for Wiring {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Wiring({:?}, step {}, {} links)",
            self.names,
            self.step,
            self.links.len()
        )
    }
}

/// True when `value` has the type of a variable of `kind`.
pub fn fits(kind: &Kind, value: &Value) -> bool {
    matches!(
        (kind, value),
        (Kind::Real { .. }, Value::Real(_))
            | (Kind::Integer { .. }, Value::Integer(_))
            | (Kind::Boolean { .. }, Value::Boolean(_))
            | (Kind::String { .. }, Value::String(_))
    )
}

/// The FMI type name of a variable kind.
pub fn kind_name(kind: &Kind) -> &'static str {
    match kind {
        Kind::Real { .. } => "a Real",
        Kind::Integer { .. } => "an Integer",
        Kind::Boolean { .. } => "a Boolean",
        Kind::String { .. } => "a String",
    }
}

fn type_name(value: &Value) -> &'static str {
    match value {
        Value::Real(_) => "a Real",
        Value::Integer(_) => "an Integer",
        Value::Boolean(_) => "a Boolean",
        Value::String(_) => "a String",
    }
}

/// True when a wiring may bind `variable` (set it before initialization): a parameter, or a
/// variable with an exact start value that no connection drives (not an input).
pub fn bindable(variable: &Variable) -> bool {
    variable.causality == Causality::Parameter
        || (variable.initial == Some(Initial::Exact)
            && !matches!(variable.causality, Causality::Input | Causality::Independent))
}

/// Writes `value` into slot `index` of `store` (its type checked beforehand).
fn write(store: &mut Store, index: usize, value: Value) {
    match value {
        Value::Real(x) => store.reals[index] = x,
        Value::Integer(n) => store.integers[index] = n,
        Value::Boolean(b) => store.booleans[index] = b,
        Value::String(s) => store.set_string(index, s),
    }
}

/// One sub-model with its values, stepped as its own FMU would be. Its copies copy the model
/// object in place (the models hold their large parts, scenes and plans, behind `Arc`s).
pub struct Unit {
    info: &'static ModelInfo,
    model: Box<dyn DynModel>,
    store: Store,
    rk4: Rk4,
    /// See [`Wiring::read_before_exchanged`]: false skips a dead evaluation per step (for the
    /// sensors, a whole ray query).
    evaluate_after_step: bool,
}

impl Clone for Unit {
    fn clone(&self) -> Self {
        Self {
            info: self.info,
            model: self.model.clone_box(),
            store: self.store.clone(),
            rk4: self.rk4.clone(),
            evaluate_after_step: self.evaluate_after_step,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.info = source.info;
        if !self.model.copy_from(source.model.as_ref()) {
            self.model = source.model.clone_box();
        }
        self.store.clone_from(&source.store);
        self.rk4.clone_from(&source.rk4);
        self.evaluate_after_step = source.evaluate_after_step;
    }
}

impl std::fmt::Debug for Unit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Unit({})", self.info.identifier)
    }
}

/// The closed loop. Its copies (the FMI layer's per-step working copy) reuse their
/// allocations: `clone_from` goes down to the units' stores.
#[derive(Debug)]
pub struct Loop {
    wiring: Arc<Wiring>,
    units: Vec<Unit>,
}

impl Clone for Loop {
    fn clone(&self) -> Self {
        Self {
            wiring: Arc::clone(&self.wiring),
            units: self.units.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.wiring = Arc::clone(&source.wiring);
        self.units.clone_from(&source.units);
    }
}

/// A unit that commands another's rotors (`rotor_speed_cmd_*`) must assume the layout and
/// spins the other has (`layout`, `rotor_1_clockwise`, where both units have them), as the
/// Python master checks too: a mixer for another layout flies cross-coupled, a reversed spin
/// diverges in yaw.
fn check_rotor_layouts(wiring: &Wiring, units: &[Unit]) -> Result<(), ModelError> {
    for link in &wiring.links {
        let (source, target) = (&units[link.source], &units[link.target]);
        if !target.info.variables[link.input].name.starts_with("rotor_speed_cmd_") {
            continue;
        }
        for name in ["layout", "rotor_1_clockwise"] {
            let find = |unit: &Unit| unit.info.variables.iter().position(|v| v.name == name);
            if let (Some(a), Some(b)) = (find(source), find(target)) {
                let (commanding, commanded) = (
                    source.store.value(&source.info.variables, a),
                    target.store.value(&target.info.variables, b),
                );
                if commanding != commanded {
                    return Err(ModelError::Failed(format!(
                        "{} mixes for {name} = {commanding:?}, but the {} it commands has {name} = {commanded:?}: set both to the plant's",
                        wiring.names[link.source], wiring.names[link.target]
                    )));
                }
            }
        }
    }
    Ok(())
}

impl Loop {
    /// Instantiates every unit at `time` with its defaults and its bindings (host values from
    /// `host`), checks and initializes it, then runs the initialization exchange as the
    /// Python master does: exchange, the discrete update, exchange again.
    pub fn build(
        wiring: Arc<Wiring>,
        time: f64,
        host: &dyn Fn(&str) -> Option<Value>,
        context: &Context,
    ) -> Result<Self, ModelError> {
        wiring.check_host(host).map_err(ModelError::Failed)?;
        let mut units = Vec::with_capacity(wiring.units.len());
        for (u, &info) in wiring.units.iter().enumerate() {
            let name = &wiring.names[u];
            let mut store = info.defaults();
            store.set_time(time);
            for binding in &wiring.bindings[u] {
                let value = match &binding.source {
                    Source::Literal(value) => Some(value.clone()),
                    Source::Host(from) => host(from),
                    Source::Offset { from, add } => match host(from) {
                        Some(Value::Real(x)) => Some(Value::Real(x + add)),
                        _ => None,
                    },
                };
                let value = value.ok_or_else(|| {
                    ModelError::Failed(format!(
                        "{name}: no value for {}",
                        info.variables[binding.variable].name
                    ))
                })?;
                write(&mut store, binding.variable, value);
            }
            let mut model = info.new_model();
            model
                .check_parameters(&store)
                .map_err(|e| ModelError::Failed(format!("{name}: {e}")))?;
            let sub_context = Context {
                resources: context.resources.clone(),
                co_simulation: true,
            };
            model
                .initialize(&mut store, &sub_context)
                .map_err(|e| ModelError::Failed(format!("{name}: {e}")))?;
            let rk4 = Rk4::new(&info.states);
            units.push(Unit {
                info,
                model,
                store,
                rk4,
                evaluate_after_step: wiring.read_before_exchanged(u),
            });
        }
        check_rotor_layouts(&wiring, &units)?;
        let mut the_loop = Self { wiring, units };
        the_loop.evaluate_all();
        the_loop.exchange();
        for unit in &mut the_loop.units {
            unit.model.update_discrete_states(&mut unit.store);
        }
        the_loop.evaluate_all();
        the_loop.exchange();
        Ok(the_loop)
    }

    /// The wiring this loop was built from.
    pub fn wiring(&self) -> &Wiring {
        &self.wiring
    }

    /// The values of unit `unit` (an index into the wiring's units).
    pub fn store(&self, unit: usize) -> &Store {
        &self.units[unit].store
    }

    /// Every unit computes its outputs from its store.
    fn evaluate_all(&mut self) {
        for unit in &mut self.units {
            unit.info.evaluate(unit.model.as_ref(), &mut unit.store);
        }
    }

    /// The exchange at the current time, as the Python master does it: in wiring order each
    /// unit gets its inputs and recomputes (so the sensors see the plant's pose, the controller
    /// the fresh readings, the plant the fresh commands). Every unit's outputs must be current
    /// (after `step`, or [`Loop::evaluate_all`]).
    fn exchange(&mut self) {
        for target in 0..self.units.len() {
            for &link in self.wiring.links_into(target) {
                let source = &self.units[link.source].store;
                let (real, boolean) = (source.reals[link.output], source.booleans[link.output]);
                let dest = &mut self.units[link.target].store;
                if link.boolean {
                    dest.booleans[link.input] = boolean;
                } else {
                    dest.reals[link.input] = real;
                }
            }
            let unit = &mut self.units[target];
            unit.info.evaluate(unit.model.as_ref(), &mut unit.store);
        }
    }

    /// Every unit steps from `time` over `h` as its FMU's doStep does (from its own store's
    /// time, set to `time`). The outputs the exchange does not read before recomputing them
    /// are left to the exchange (the results are the same: an evaluation is a function of the
    /// store).
    fn step(&mut self, time: f64, h: f64) -> Result<(), ModelError> {
        for (u, unit) in self.units.iter_mut().enumerate() {
            let (model, info, store) = (unit.model.as_mut(), unit.info, &mut unit.store);
            store.set_time(time);
            cs_step(model, info, store, &mut unit.rk4, time, h)
                .map_err(|e| ModelError::Failed(format!("{}: {e}", self.wiring.names[u])))?;
            if unit.evaluate_after_step {
                info.evaluate(model, store);
            }
        }
        Ok(())
    }

    /// Advances the loop from `start` over `h` in sub-steps of the wiring's step (the last one
    /// shorter when `h` is not a multiple), each a step of every unit and then the exchange,
    /// after which `observer` sees the loop. A unit's failed step (a composite unit's) ends
    /// the advance with its error; the loop is then partly stepped and the caller discards it.
    pub fn advance(&mut self, start: f64, h: f64, observer: &mut impl Observer) -> Result<(), ModelError> {
        let (n, regular, last) = Rk4::substeps(h, self.wiring.step);
        let mut time = start;
        for k in 0..n {
            let dt = if k + 1 == n { last } else { regular };
            // the loop is exchanged already: at initialization and at the end of every sub-step
            self.step(time, dt)?;
            time = if k + 1 == n { start + h } else { time + dt };
            self.exchange();
            observer.exchanged(self, dt, time);
        }
        Ok(())
    }
}

/// What watches a loop as it advances (a composite's metrics): the engine calls it after the
/// exchange that ends every sub-step.
pub trait Observer {
    /// `l` has just been exchanged at `time`, the end of a sub-step of length `dt`.
    fn exchanged(&mut self, l: &Loop, dt: f64, time: f64);
}

/// Nobody watching.
impl Observer for () {
    fn exchanged(&mut self, _l: &Loop, _dt: f64, _time: f64) {}
}

/// A sub-model variable, resolved once by unit instance name and variable name: (unit, slot).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tap(pub usize, pub usize);

impl Tap {
    /// The variable `variable` of the unit named `unit`.
    pub fn resolve(wiring: &Wiring, unit: &str, variable: &str) -> Result<Self, ModelError> {
        let u = wiring
            .unit(unit)
            .ok_or_else(|| ModelError::Failed(format!("the loop has no unit {unit}")))?;
        let info = wiring.units[u];
        let index =
            info.variables.iter().position(|v| v.name == variable).ok_or_else(|| {
                ModelError::Failed(format!("{unit} ({}) has no variable {variable}", info.identifier))
            })?;
        Ok(Self(u, index))
    }

    /// Several variables of one unit.
    pub fn resolve_all<const N: usize>(wiring: &Wiring, unit: &str, names: [&str; N]) -> Result<[Self; N], ModelError> {
        let mut out = [Self(0, 0); N];
        for (slot, name) in out.iter_mut().zip(names) {
            *slot = Self::resolve(wiring, unit, name)?;
        }
        Ok(out)
    }

    /// Its Real value in `l`.
    pub fn real(self, l: &Loop) -> f64 {
        l.units[self.0].store.reals[self.1]
    }

    /// Sets its Real value in `l`: for an input no link drives (the exchange would overwrite
    /// a linked one), which then holds until set again.
    pub fn set_real(self, l: &mut Loop, value: f64) {
        l.units[self.0].store.reals[self.1] = value;
    }

    /// Its Boolean value in `l`.
    pub fn flag(self, l: &Loop) -> bool {
        l.units[self.0].store.booleans[self.1]
    }
}
