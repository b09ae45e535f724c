//! Value access: value references checked by type, get and set with the standard's rules
//! for what may be set in which mode, and each value checked against its limits.

use std::ffi::CString;

use super::{Instance, Outcome};
use crate::fmi::sequence::Mode;
use crate::fmi::types::Version;
use crate::model::{Causality, Initial, Kind, Value, Variability, Variable};

/// The typed views of variables the FMI getters and setters use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TypeTag {
    Float64,
    Int32,
    Boolean,
    String,
    /// A type none of our variables has (FMI 3 Float32, Int8, ..., Binary, Clock).
    Other(&'static str),
}

impl TypeTag {
    /// The code [`ValueCheck::type_code`] holds for variables of this type.
    fn code(self) -> u8 {
        match self {
            TypeTag::Float64 => 0,
            TypeTag::Int32 => 1,
            TypeTag::Boolean => 2,
            TypeTag::String => 3,
            TypeTag::Other(_) => u8::MAX,
        }
    }

    fn matches(self, kind: &Kind) -> bool {
        matches!(
            (self, kind),
            (TypeTag::Float64, Kind::Real { .. })
                | (TypeTag::Int32, Kind::Integer { .. })
                | (TypeTag::Boolean, Kind::Boolean { .. })
                | (TypeTag::String, Kind::String { .. })
        )
    }
}

/// What the getters and setters check of one variable, packed: the table rows are large, and a
/// get or set of many values should not walk them.
#[derive(Clone, Copy, Debug)]
pub(super) struct ValueCheck {
    type_code: u8,
    /// A real's limits (infinite when it has none).
    min: f64,
    max: f64,
}

impl ValueCheck {
    pub(super) fn of(variable: &Variable) -> Self {
        let (type_code, min, max) = match variable.kind {
            Kind::Real { min, max, .. } => (0, min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY)),
            Kind::Integer { .. } => (1, 0.0, 0.0),
            Kind::Boolean { .. } => (2, 0.0, 0.0),
            Kind::String { .. } => (3, 0.0, 0.0),
        };
        Self { type_code, min, max }
    }
}

impl Instance {
    /// The table index of `vr`, typed as `tag`.
    fn lookup(&self, vr: u32, tag: TypeTag) -> Outcome<usize> {
        let index = vr as usize;
        if self.checks.get(index).is_some_and(|c| c.type_code == tag.code()) {
            return Ok(index);
        }
        let Some(variable) = self.info.variables.get(index) else {
            return Err(format!(
                "unknown value reference {vr} ({} has value references 0 to {})",
                self.info.identifier,
                self.info.variables.len() - 1
            ));
        };
        if !tag.matches(&variable.kind) {
            let (fmi3_name, fmi2_name) = variable.type_names();
            let actual = if self.version == Version::Fmi3 {
                fmi3_name
            } else {
                fmi2_name
            };
            return Err(format!(
                "value reference {vr} ({}) is of type {actual}, not {tag:?}",
                variable.name
            ));
        }
        Ok(index)
    }

    /// The table indices of `vrs`, all of type `tag`.
    pub fn indices(&self, vrs: &[u32], tag: TypeTag) -> Outcome<Vec<usize>> {
        vrs.iter().map(|&vr| self.lookup(vr, tag)).collect()
    }

    /// Current values of `vrs` as type `tag`, after recomputing outputs: `emit(k, value)` for
    /// the k-th, once every one is known to be valid (no allocation for numbers).
    pub fn get(&mut self, vrs: &[u32], tag: TypeTag, mut emit: impl FnMut(usize, Value)) -> Outcome {
        for &vr in vrs {
            self.lookup(vr, tag)?;
        }
        if self.mode != Mode::Instantiated && self.reads_calculated(vrs) {
            self.refresh()?;
        }
        if tag == TypeTag::Float64 {
            for &vr in vrs {
                let index = vr as usize; // index 0 is the time
                let x = self.read_view(index).reals[index];
                if !x.is_finite() {
                    return Err(format!(
                        "{} evaluated to {x}: the model left its valid range (check parameters and inputs)",
                        self.variable_name(index)
                    ));
                }
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let index = vr as usize;
            emit(k, self.read_view(index).value(&self.info.variables, index));
        }
        Ok(())
    }

    /// Copies string values into buffers that stay valid until the next GetString.
    pub fn string_buffers(&mut self, values: Vec<Value>) -> &[CString] {
        self.strings_out = values
            .into_iter()
            .map(|v| match v {
                Value::String(s) => crate::fmi::logger::c_string(&s),
                _ => CString::default(),
            })
            .collect();
        &self.strings_out
    }

    /// Why variable `index` cannot be set now, if it cannot.
    fn settable(&self, index: usize) -> Outcome {
        let known = self.settable.0 == Some(self.mode);
        if (known && self.settable.1[index]) || (!known && self.may_set(index)) {
            return Ok(());
        }
        let v = &self.info.variables[index];
        let what = if self.info.states.iter().any(|&(s, _)| s == index) {
            "a continuous state".to_owned()
        } else {
            format!("causality {:?}, variability {:?}", v.causality, v.variability)
        };
        Err(format!(
            "{} (value reference {index}) cannot be set in {:?}: it is {what}",
            v.name, self.mode
        ))
    }

    /// Whether variable `index` may be set in the current mode (the standard's table).
    fn may_set(&self, index: usize) -> bool {
        self.may_set_in(self.mode, index)
    }

    /// Whether variable `index` may be set in `mode`.
    pub(super) fn may_set_in(&self, mode: Mode, index: usize) -> bool {
        let v = &self.info.variables[index];
        let input = v.causality == Causality::Input;
        let tunable = v.causality == Causality::Parameter && v.variability == Variability::Tunable;
        let is_state = || self.info.states.iter().any(|&(s, _)| s == index);
        v.variability != Variability::Constant
            && v.causality != Causality::Independent
            && match mode {
                Mode::Instantiated => input || matches!(v.initial, Some(Initial::Exact | Initial::Approx)),
                Mode::InitializationMode => input || v.initial == Some(Initial::Exact),
                Mode::EventMode => input || tunable,
                Mode::ContinuousTimeMode => (input && v.variability == Variability::Continuous) || is_state(),
                Mode::StepMode => input || tunable,
                Mode::Terminated | Mode::Error => false,
            }
    }

    /// Caches [`Instance::may_set`] for every variable in the current mode.
    fn cache_settable(&mut self) {
        if self.settable.0 != Some(self.mode) {
            let mask = (0..self.info.variables.len()).map(|i| self.may_set(i)).collect();
            self.settable = (Some(self.mode), mask);
        }
    }

    /// Checks one value against the variable's type rules and limits.
    pub(super) fn check_value(&self, index: usize, value: &Value) -> Outcome {
        if let (Value::Real(x), Some(c)) = (value, self.checks.get(index))
            && c.type_code == 0
            && x.is_finite()
            && *x >= c.min
            && *x <= c.max
        {
            return Ok(());
        }
        let v = &self.info.variables[index];
        match (&v.kind, value) {
            (Kind::Real { min, max, unit, .. }, Value::Real(x)) => {
                if !x.is_finite() {
                    return Err(format!("{} = {x:?}: not a finite number", v.name));
                }
                if let Some(min) = min
                    && x < min
                {
                    return Err(format!("{} = {x:?} {unit}: below the minimum {min:?} {unit}", v.name));
                }
                if let Some(max) = max
                    && x > max
                {
                    return Err(format!("{} = {x:?} {unit}: above the maximum {max:?} {unit}", v.name));
                }
                Ok(())
            }
            (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
                if min.is_some_and(|m| *x < m) || max.is_some_and(|m| *x > m) {
                    return Err(format!("{} = {x}: outside [{min:?}, {max:?}]", v.name));
                }
                Ok(())
            }
            (Kind::Boolean { .. }, Value::Boolean(_)) | (Kind::String { .. }, Value::String(_)) => Ok(()),
            _ => Err(format!("{}: value of the wrong type", v.name)),
        }
    }

    /// Sets `vrs` to `convert(values[k])` (all checked first; nothing changes on a rejection).
    pub fn set<T>(&mut self, vrs: &[u32], tag: TypeTag, values: &[T], convert: impl Fn(&T) -> Value) -> Outcome {
        self.cache_settable();
        for (&vr, value) in vrs.iter().zip(values) {
            let index = self.lookup(vr, tag)?;
            self.settable(index)?;
            self.check_value(index, &convert(value))?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            let index = vr as usize; // checked above
            match convert(value) {
                Value::Real(x) => self.store.reals[index] = x,
                Value::Integer(x) => self.store.integers[index] = x,
                Value::Boolean(x) => self.store.booleans[index] = x,
                Value::String(x) => self.store.set_string(index, x),
            }
        }
        self.touch();
        Ok(())
    }
}
