//! The variable table: one row per FMI variable, from which the modelDescription.xml files,
//! the value-reference checks and the interface token are all derived.

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI `initial` attribute (absent for inputs and the independent variable).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type of a variable with its type-specific attributes.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Real {
        start: Option<f64>,
        unit: &'static str,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
        /// For a state derivative: the table index of the state it is the derivative of.
        derivative_of: Option<usize>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<&'static str>,
    },
}

/// A name or a description: a literal, or generated (the rays' rows from their direction list).
pub type Text = std::borrow::Cow<'static, str>;

/// One row of a model's variable table. Its value reference is its index in the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: Text,
    pub description: Text,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind,
}

/// The default experiment of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

fn real(start: Option<f64>, unit: &'static str) -> Kind {
    Kind::Real {
        start,
        unit,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        derivative_of: None,
    }
}

impl Variable {
    /// A fixed real parameter with a start value and a unit.
    pub fn parameter(name: impl Into<Text>, start: f64, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: real(Some(start), unit),
        }
    }

    /// A fixed Boolean parameter.
    pub fn flag(name: impl Into<Text>, start: bool, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Boolean { start: Some(start) },
        }
    }

    /// A continuous real input.
    pub fn input(name: impl Into<Text>, start: f64, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: real(Some(start), unit),
        }
    }

    /// A continuous state that is also an output, with an exact start value.
    pub fn state_output(name: impl Into<Text>, start: f64, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Exact),
            kind: real(Some(start), unit),
        }
    }

    /// The time derivative of the state at table index `state`.
    pub fn derivative(name: impl Into<Text>, state: usize, unit: &'static str, description: impl Into<Text>) -> Self {
        let mut kind = real(None, unit);
        if let Kind::Real { derivative_of, .. } = &mut kind {
            *derivative_of = Some(state);
        }
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind,
        }
    }

    /// A calculated continuous real output.
    pub fn output(name: impl Into<Text>, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: real(None, unit),
        }
    }

    /// A fixed string parameter (a scene name or path, a mode name).
    pub fn text(name: impl Into<Text>, start: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::String { start: Some(start) },
        }
    }

    /// A fixed integer parameter.
    pub fn integer(name: impl Into<Text>, start: i32, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Integer {
                start: Some(start),
                min: None,
                max: None,
            },
        }
    }

    /// A discrete Boolean input.
    pub fn flag_input(name: impl Into<Text>, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Input,
            variability: Variability::Discrete,
            initial: None,
            kind: Kind::Boolean { start: Some(false) },
        }
    }

    /// A continuous state that is not an output (local), with an exact start value.
    pub fn local_state(name: impl Into<Text>, start: f64, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Exact),
            kind: real(Some(start), unit),
        }
    }

    /// A calculated continuous local real (an event indicator, an intermediate value).
    pub fn local(name: impl Into<Text>, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: real(None, unit),
        }
    }

    /// A calculated Boolean output (discrete).
    pub fn flag_output(name: impl Into<Text>, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Boolean { start: None },
        }
    }

    /// A calculated discrete local real (held samples and other internal discrete state; it
    /// is part of the FMU state and visible for debugging).
    pub fn discrete_local(name: impl Into<Text>, unit: &'static str, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: real(None, unit),
        }
    }

    /// A calculated discrete local integer (a count or an index of the model's discrete state).
    pub fn discrete_counter(name: impl Into<Text>, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Integer {
                start: None,
                min: None,
                max: None,
            },
        }
    }

    /// A calculated discrete local Boolean (a flag of the model's discrete state).
    pub fn discrete_flag(name: impl Into<Text>, description: impl Into<Text>) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Local,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            kind: Kind::Boolean { start: None },
        }
    }

    /// Sets the inclusive lower limit of a real or integer variable.
    pub fn min(mut self, limit: f64) -> Self {
        match &mut self.kind {
            Kind::Real { min, .. } => *min = Some(limit),
            Kind::Integer { min, .. } => *min = Some(limit as i32),
            _ => {}
        }
        self
    }

    /// Sets the inclusive upper limit of a real or integer variable.
    pub fn max(mut self, limit: f64) -> Self {
        match &mut self.kind {
            Kind::Real { max, .. } => *max = Some(limit),
            Kind::Integer { max, .. } => *max = Some(limit as i32),
            _ => {}
        }
        self
    }

    /// Sets the display unit of a real variable (it must be defined in `description::units`).
    pub fn display(mut self, unit: &'static str) -> Self {
        if let Kind::Real { display_unit, .. } = &mut self.kind {
            *display_unit = Some(unit);
        }
        self
    }

    /// Sets the nominal value of a real variable (used for state scaling).
    pub fn nominal(mut self, value: f64) -> Self {
        if let Kind::Real { nominal, .. } = &mut self.kind {
            *nominal = Some(value);
        }
        self
    }

    /// The start value of a real variable.
    pub fn real_start(&self) -> Option<f64> {
        match self.kind {
            Kind::Real { start, .. } => start,
            _ => None,
        }
    }

    /// True for a real variable.
    pub fn is_real(&self) -> bool {
        matches!(self.kind, Kind::Real { .. })
    }

    /// The table index of the state this variable is the derivative of, if any.
    pub fn derivative_of(&self) -> Option<usize> {
        match self.kind {
            Kind::Real { derivative_of, .. } => derivative_of,
            _ => None,
        }
    }

    /// The unit of a real variable ("" when dimensionless or not real).
    pub fn unit(&self) -> &'static str {
        match self.kind {
            Kind::Real { unit, .. } => unit,
            _ => "",
        }
    }

    /// True when the FMI layer computes this variable (derivatives, calculated outputs/locals).
    pub fn is_calculated(&self) -> bool {
        self.initial == Some(Initial::Calculated)
    }

    /// The name of the variable's type in FMI 3 and FMI 2 spelling.
    pub fn type_names(&self) -> (&'static str, &'static str) {
        match self.kind {
            Kind::Real { .. } => ("Float64", "Real"),
            Kind::Integer { .. } => ("Int32", "Integer"),
            Kind::Boolean { .. } => ("Boolean", "Boolean"),
            Kind::String { .. } => ("String", "String"),
        }
    }
}

/// Row 0 of every table: the independent variable.
pub fn time_variable() -> Variable {
    Variable {
        name: Text::Borrowed("time"),
        description: Text::Borrowed("Simulation time"),
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        kind: real(None, "s"),
    }
}

/// Row 1 of every table: the fixed internal step of the Co-Simulation RK4 solver.
pub fn internal_step_variable() -> Variable {
    Variable::parameter(
        "internal_step",
        1e-3,
        "s",
        "Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)",
    )
    .min(1e-6)
    .max(0.1)
}

/// Declares a model's variable table and a matching index enum in one place, so value
/// references, slots and the generated XML can never drift apart. `time` (vr 0) and
/// `internal_step` (vr 1) come first in every table. A row is `name = Variable::..`; a block
/// of rows from a shared builder (a port, a parameter set) is `name[LEN] = builder`, where the
/// builder returns `[Variable; LEN]` and `V::name` is the block's first index. An optional
/// `then ROWS` appends generated rows after the table, from index `COUNT` on.
#[macro_export]
macro_rules! variable_table {
    ($vis:vis enum $enum_name:ident { $($body:tt)* } $(then $extra:expr)?) => {
        $crate::variable_table!(@row [$vis $enum_name] [$($extra)?] [2usize] [] [] $($body)*);
    };
    (@row $head:tt $extra:tt [$($at:tt)*] [$($variants:tt)*] [$($rows:tt)*]
        $id:ident = $def:expr $(, $($rest:tt)*)?) => {
        $crate::variable_table!(@row $head $extra [$($at)* + 1] [$($variants)* $id = $($at)*,]
            [$($rows)* ([$def])] $($($rest)*)?);
    };
    (@row $head:tt $extra:tt [$($at:tt)*] [$($variants:tt)*] [$($rows:tt)*]
        $id:ident [$len:expr] = $def:expr $(, $($rest:tt)*)?) => {
        $crate::variable_table!(@row $head $extra [$($at)* + $len] [$($variants)* $id = $($at)*,]
            [$($rows)* ({ let block: [$crate::model::Variable; $len] = $def; block })]
            $($($rest)*)?);
    };
    (@row [$vis:vis $enum_name:ident] [$($extra:expr)?] [$($at:tt)*] [$($variants:tt)*] [$($rows:tt)*]) => {
        /// Table index (= value reference) of each variable of this model (of a block: its
        /// first row).
        #[allow(non_camel_case_types, dead_code)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(usize)]
        $vis enum $enum_name { time = 0, internal_step = 1, $($variants)* }

        #[allow(dead_code)]
        impl $enum_name {
            /// The number of declared rows (generated rows start here).
            pub const COUNT: usize = $($at)*;

            /// The table index, also the value reference.
            #[inline]
            pub const fn i(self) -> usize {
                self as usize
            }
        }

        /// The variable table, in the order of the enum above, then any generated rows.
        fn variable_table() -> Vec<$crate::model::Variable> {
            let mut table = vec![$crate::model::time_variable(), $crate::model::internal_step_variable()];
            $(table.extend($rows);)*
            $(table.extend($extra);)?
            table
        }
    };
}
