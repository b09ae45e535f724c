//! The values of one instance's variables, indexed like the variable table.

use std::sync::Arc;

use super::variables::{Kind, Variable};

/// A value of any FMI type we use.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// Every variable's current value. Each vector has one slot per table row; a slot is only
/// meaningful for the row's own type. `reals[0]` is the time. The strings (set by the
/// importer, never by a step) are shared between copies until one of them is written
/// ([`Store::set_string`]), so a per-step copy costs the numbers only.
#[derive(Debug, PartialEq)]
pub struct Store {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Arc<Vec<String>>,
}

impl Clone for Store {
    fn clone(&self) -> Self {
        Self {
            reals: self.reals.clone(),
            integers: self.integers.clone(),
            booleans: self.booleans.clone(),
            strings: Arc::clone(&self.strings),
        }
    }

    /// Field by field, reusing this store's allocations: a per-step working copy costs
    /// copies, not allocations.
    fn clone_from(&mut self, source: &Self) {
        self.reals.clone_from(&source.reals);
        self.integers.clone_from(&source.integers);
        self.booleans.clone_from(&source.booleans);
        self.strings = Arc::clone(&source.strings);
    }
}

impl Store {
    /// A store holding every variable's start value (zero where no start is given).
    pub fn from_table(table: &[Variable]) -> Self {
        let n = table.len();
        let mut store = Self {
            reals: vec![0.0; n],
            integers: vec![0; n],
            booleans: vec![false; n],
            strings: Arc::new(vec![String::new(); n]),
        };
        for (i, variable) in table.iter().enumerate() {
            match variable.kind {
                Kind::Real { start, .. } => store.reals[i] = start.unwrap_or(0.0),
                Kind::Integer { start, .. } => store.integers[i] = start.unwrap_or(0),
                Kind::Boolean { start } => store.booleans[i] = start.unwrap_or(false),
                Kind::String { start } => store.set_string(i, start.unwrap_or("").to_owned()),
            }
        }
        store
    }

    /// Sets the string at table index `index` (this store's strings stop being shared).
    pub fn set_string(&mut self, index: usize, value: String) {
        Arc::make_mut(&mut self.strings)[index] = value;
    }

    /// The current time.
    pub fn time(&self) -> f64 {
        self.reals[0]
    }

    /// Sets the current time.
    pub fn set_time(&mut self, time: f64) {
        self.reals[0] = time;
    }

    /// The value at table index `index`, typed by the table.
    pub fn value(&self, table: &[Variable], index: usize) -> Value {
        match table[index].kind {
            Kind::Real { .. } => Value::Real(self.reals[index]),
            Kind::Integer { .. } => Value::Integer(self.integers[index]),
            Kind::Boolean { .. } => Value::Boolean(self.booleans[index]),
            Kind::String { .. } => Value::String(self.strings[index].clone()),
        }
    }
}
