//! The call-sequence state machine, as a table: for each operation, the modes in which the
//! standard allows it (FMI 2.0.5 §3.2.3 / §4.2.4 tables, FMI 3.0.2 state machines). An
//! operation outside its modes is rejected with a logged Error and changes nothing.

use super::types::{Interface, Version};

/// The mode of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
    /// FMI 2's error state (after an internal failure); FMI 3 uses Terminated instead.
    Error,
}

impl Mode {
    /// A stable code for serialized FMU states.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The mode of a serialized code.
    pub fn from_code(code: u8) -> Option<Self> {
        use Mode::*;
        [
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            StepMode,
            Terminated,
            Error,
        ]
        .get(usize::from(code))
        .copied()
    }
}

/// The version-neutral operations the shims forward.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DirectionalDerivative,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateValues,
    GetNominals,
    CountStates,
    DoStep,
    GetStatus,
    VariableDependencies,
}

use Mode::*;

const ALL: &[Mode] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
    Error,
];
const ALL_BUT_ERROR: &[Mode] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
];
const INITIALIZED_AND_AFTER: &[Mode] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated,
    Error,
];
const INITIALIZED_AND_AFTER_3: &[Mode] = &[InitializationMode, EventMode, ContinuousTimeMode, StepMode, Terminated];
const NONE: &[Mode] = &[];

/// The modes in which `op` is legal for this version and interface type.
pub fn allowed_modes(op: Op, version: Version, interface: Interface) -> &'static [Mode] {
    use Interface::{CoSimulation as Cs, ModelExchange as Me};
    use Version::{Fmi2, Fmi3};
    match (op, version, interface) {
        (Op::SetDebugLogging | Op::Reset | Op::FmuState, Fmi2, _) => ALL,
        (Op::SetDebugLogging | Op::Reset | Op::FmuState, Fmi3, _) => ALL_BUT_ERROR,
        (Op::SetupExperiment, Fmi2, _) | (Op::EnterInitializationMode, _, _) => &[Instantiated],
        (Op::ExitInitializationMode, _, _) => &[InitializationMode],
        (Op::EnterEventMode, Fmi2, Me) => &[EventMode, ContinuousTimeMode],
        (Op::EnterEventMode, Fmi3, Me) => &[ContinuousTimeMode],
        (Op::Terminate, _, Me) => &[EventMode, ContinuousTimeMode],
        (Op::Terminate, _, Cs) => &[StepMode],
        (Op::Get | Op::DirectionalDerivative, Fmi2, _) => INITIALIZED_AND_AFTER,
        (Op::Get, Fmi3, _) => ALL_BUT_ERROR,
        (Op::DirectionalDerivative, Fmi3, _) => INITIALIZED_AND_AFTER_3,
        (Op::Set, _, Me) => &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode],
        (Op::Set, _, Cs) => &[Instantiated, InitializationMode, StepMode],
        (Op::UpdateDiscreteStates | Op::EnterContinuousTimeMode, _, Me) => &[EventMode],
        (Op::CompletedIntegratorStep | Op::SetTime | Op::SetContinuousStates, _, Me) => &[ContinuousTimeMode],
        (Op::GetContinuousStateValues, Fmi2, Me) => {
            &[InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error]
        }
        (Op::GetContinuousStateValues, Fmi3, Me) => &[InitializationMode, EventMode, ContinuousTimeMode, Terminated],
        (Op::GetNominals, Fmi2, Me) => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
        (Op::GetNominals, Fmi3, Me) => &[InitializationMode, EventMode, ContinuousTimeMode, Terminated],
        (Op::CountStates, Fmi3, Me) => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ],
        (Op::DoStep, _, Cs) => &[StepMode],
        (Op::GetStatus, Fmi2, Cs) => &[StepMode, Terminated],
        (Op::VariableDependencies, Fmi3, _) => ALL_BUT_ERROR,
        _ => NONE,
    }
}

/// The modes an instance of this version and interface type can be in (so the modes a
/// restored FMU state may carry): FMI 3 has no error mode, ME no step mode, CS no event or
/// continuous-time mode (this FMU declares no event mode in Co-Simulation).
pub fn reachable_modes(version: Version, interface: Interface) -> &'static [Mode] {
    use Interface::{CoSimulation as Cs, ModelExchange as Me};
    use Version::{Fmi2, Fmi3};
    match (version, interface) {
        (Fmi2, Me) => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ],
        (Fmi3, Me) => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ],
        (Fmi2, Cs) => &[Instantiated, InitializationMode, StepMode, Terminated, Error],
        (Fmi3, Cs) => &[Instantiated, InitializationMode, StepMode, Terminated],
    }
}

/// True when `op` is legal in `mode`.
pub fn is_allowed(op: Op, version: Version, interface: Interface, mode: Mode) -> bool {
    allowed_modes(op, version, interface).contains(&mode)
}

impl Op {
    /// Every operation, in declaration order (the index of [`SequenceTable`]).
    pub const ALL: [Op; 22] = [
        Op::SetDebugLogging,
        Op::SetupExperiment,
        Op::EnterInitializationMode,
        Op::ExitInitializationMode,
        Op::EnterEventMode,
        Op::Terminate,
        Op::Reset,
        Op::Get,
        Op::Set,
        Op::FmuState,
        Op::DirectionalDerivative,
        Op::UpdateDiscreteStates,
        Op::EnterContinuousTimeMode,
        Op::CompletedIntegratorStep,
        Op::SetTime,
        Op::SetContinuousStates,
        Op::GetContinuousStateValues,
        Op::GetNominals,
        Op::CountStates,
        Op::DoStep,
        Op::GetStatus,
        Op::VariableDependencies,
    ];
}

// one bit per mode in a u8
const _: () = assert!(ALL.len() <= 8);

/// [`allowed_modes`] for one version and interface type, as one bit per mode for each
/// operation: an instance's call-sequence check is one table lookup.
#[derive(Clone, Copy, Debug)]
pub struct SequenceTable([u8; Op::ALL.len()]);

impl SequenceTable {
    /// The table of `version` and `interface`.
    pub fn new(version: Version, interface: Interface) -> Self {
        Self(Op::ALL.map(|op| {
            allowed_modes(op, version, interface)
                .iter()
                .fold(0, |modes, &mode| modes | 1 << mode.code())
        }))
    }

    /// True when the standard allows `op` in `mode` (false for an operation missing from
    /// [`Op::ALL`]: a new operation is listed there too).
    pub fn allows(&self, op: Op, mode: Mode) -> bool {
        self.0
            .get(op as usize)
            .is_some_and(|modes| modes & 1 << mode.code() != 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn me_and_cs_have_disjoint_solver_calls() {
        let (me, cs) = (Interface::ModelExchange, Interface::CoSimulation);
        assert!(is_allowed(Op::DoStep, Version::Fmi2, cs, StepMode));
        assert!(!is_allowed(Op::DoStep, Version::Fmi2, me, ContinuousTimeMode));
        assert!(!is_allowed(Op::SetContinuousStates, Version::Fmi3, cs, StepMode));
        assert!(!is_allowed(Op::DoStep, Version::Fmi3, cs, InitializationMode));
        assert!(!is_allowed(Op::Get, Version::Fmi2, cs, Instantiated));
        assert!(is_allowed(Op::Get, Version::Fmi3, cs, Instantiated));
    }

    #[test]
    fn the_table_is_the_list_of_modes() {
        for (k, op) in Op::ALL.into_iter().enumerate() {
            assert_eq!(op as usize, k, "Op::ALL is in declaration order");
        }
        for version in [Version::Fmi2, Version::Fmi3] {
            for interface in [Interface::ModelExchange, Interface::CoSimulation] {
                let table = SequenceTable::new(version, interface);
                for op in Op::ALL {
                    for &mode in ALL {
                        assert_eq!(table.allows(op, mode), is_allowed(op, version, interface, mode));
                    }
                }
            }
        }
    }

    #[test]
    fn mode_codes_round_trip() {
        for mode in ALL {
            assert_eq!(Mode::from_code(mode.code()), Some(*mode));
        }
        assert_eq!(Mode::from_code(200), None);
    }
}
