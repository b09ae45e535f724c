//! The call-sequence conformance matrix: every FMI 3 function below is called, through the C
//! ABI, on a fresh instance in every state an importer can reach (Instantiated,
//! InitializationMode, EventMode and ContinuousTimeMode for Model Exchange, StepMode for
//! Co-Simulation, Terminated), for every FMU and interface it declares. A call must be refused
//! with "illegal call sequence" exactly where the FMI 3.0 state machine forbids it, and never
//! otherwise; each function is exercised in at least one state where it is allowed and, where
//! the standard forbids it anywhere reachable, in one where it is not.
//!
//! The expected states are written here from the FMI 3.0.2 state machines (section 3.2 for
//! Model Exchange, 4.2 for Co-Simulation), independently of the table in src/fmi/sequence.rs.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use common::Fmu3;
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::{Status, fmi3Instance};
use quadfmu::fmus::by_identifier;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Event,
    ContinuousTime,
    Step,
    Terminated,
}
use State::*;

const ME_STATES: [State; 5] = [Instantiated, Initialization, Event, ContinuousTime, Terminated];
const CS_STATES: [State; 4] = [Instantiated, Initialization, Step, Terminated];

const ME_ONLY: [&str; 5] = [
    "fmi3GetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3SetContinuousStates",
];

type Call = unsafe fn(fmi3Instance, usize) -> Status;

/// (function, the states FMI 3.0 allows it in (both interfaces' states listed), the call).
fn functions() -> Vec<(&'static str, &'static [State], Call)> {
    const ANY: &[State] = &[Instantiated, Initialization, Event, ContinuousTime, Step, Terminated];
    const AFTER_INSTANTIATED: &[State] = &[Initialization, Event, ContinuousTime, Step, Terminated];
    const SETTABLE: &[State] = &[Instantiated, Initialization, Event, ContinuousTime, Step];
    vec![
        ("fmi3GetFloat64", ANY, |h, _| unsafe {
            fmi3GetFloat64(h, std::ptr::null(), 0, std::ptr::null_mut(), 0)
        }),
        ("fmi3SetFloat64", SETTABLE, |h, _| unsafe {
            fmi3SetFloat64(h, std::ptr::null(), 0, std::ptr::null(), 0)
        }),
        ("fmi3GetBoolean", ANY, |h, _| unsafe {
            fmi3GetBoolean(h, std::ptr::null(), 0, std::ptr::null_mut(), 0)
        }),
        ("fmi3SetBoolean", SETTABLE, |h, _| unsafe {
            fmi3SetBoolean(h, std::ptr::null(), 0, std::ptr::null(), 0)
        }),
        ("fmi3GetInt32", ANY, |h, _| unsafe {
            fmi3GetInt32(h, std::ptr::null(), 0, std::ptr::null_mut(), 0)
        }),
        ("fmi3SetInt32", SETTABLE, |h, _| unsafe {
            fmi3SetInt32(h, std::ptr::null(), 0, std::ptr::null(), 0)
        }),
        ("fmi3GetString", ANY, |h, _| unsafe {
            fmi3GetString(h, std::ptr::null(), 0, std::ptr::null_mut(), 0)
        }),
        ("fmi3SetString", SETTABLE, |h, _| unsafe {
            fmi3SetString(h, std::ptr::null(), 0, std::ptr::null(), 0)
        }),
        ("fmi3EnterInitializationMode", &[Instantiated], |h, _| unsafe {
            fmi3EnterInitializationMode(h, false, 0.0, 0.0, false, 0.0)
        }),
        ("fmi3ExitInitializationMode", &[Initialization], |h, _| unsafe {
            fmi3ExitInitializationMode(h)
        }),
        ("fmi3EnterEventMode", &[ContinuousTime], |h, _| unsafe {
            fmi3EnterEventMode(h)
        }),
        ("fmi3Terminate", &[Event, ContinuousTime, Step], |h, _| unsafe {
            fmi3Terminate(h)
        }),
        ("fmi3Reset", ANY, |h, _| unsafe { fmi3Reset(h) }),
        ("fmi3GetFMUState", ANY, |h, _| unsafe {
            let mut s = std::ptr::null_mut();
            fmi3GetFMUState(h, &mut s)
        }),
        ("fmi3FreeFMUState", ANY, |h, _| unsafe {
            let mut s = std::ptr::null_mut();
            fmi3FreeFMUState(h, &mut s)
        }),
        ("fmi3GetDirectionalDerivative", AFTER_INSTANTIATED, |h, _| unsafe {
            fmi3GetDirectionalDerivative(
                h,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                0,
            )
        }),
        ("fmi3UpdateDiscreteStates", &[Event], |h, _| unsafe {
            let mut f = [false; 5];
            let mut next = 0.0;
            let [a, b, c, d, e] = &mut f;
            fmi3UpdateDiscreteStates(h, a, b, c, d, e, &mut next)
        }),
        ("fmi3EnterContinuousTimeMode", &[Event], |h, _| unsafe {
            fmi3EnterContinuousTimeMode(h)
        }),
        ("fmi3CompletedIntegratorStep", &[ContinuousTime], |h, _| unsafe {
            let (mut enter, mut terminate) = (false, false);
            fmi3CompletedIntegratorStep(h, true, &mut enter, &mut terminate)
        }),
        ("fmi3SetTime", &[ContinuousTime], |h, _| unsafe { fmi3SetTime(h, 0.0) }),
        ("fmi3SetContinuousStates", &[ContinuousTime], |h, n| unsafe {
            let mut x = vec![0.0; n];
            fmi3GetContinuousStates(h, x.as_mut_ptr(), n);
            fmi3SetContinuousStates(h, x.as_ptr(), n)
        }),
        (
            "fmi3GetContinuousStates",
            &[Initialization, Event, ContinuousTime, Terminated],
            |h, n| unsafe {
                let mut x = vec![0.0; n];
                fmi3GetContinuousStates(h, x.as_mut_ptr(), n)
            },
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            &[Initialization, Event, ContinuousTime, Terminated],
            |h, n| unsafe {
                let mut x = vec![0.0; n];
                fmi3GetContinuousStateDerivatives(h, x.as_mut_ptr(), n)
            },
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            &[Initialization, Event, ContinuousTime, Terminated],
            |h, n| unsafe {
                let mut x = vec![0.0; n];
                fmi3GetNominalsOfContinuousStates(h, x.as_mut_ptr(), n)
            },
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            &[Instantiated, Initialization, Event, ContinuousTime, Terminated],
            |h, _| unsafe {
                let mut n = 0;
                fmi3GetNumberOfContinuousStates(h, &mut n)
            },
        ),
        ("fmi3DoStep", &[Step], |h, _| unsafe {
            let (mut e, mut t, mut early, mut last) = (false, false, false, 0.0);
            fmi3DoStep(h, 0.0, 0.002, true, &mut e, &mut t, &mut early, &mut last)
        }),
    ]
}

/// A fresh instance driven into `state`.
fn in_state(model: &'static str, co_simulation: bool, state: State) -> Fmu3 {
    let fmu = Fmu3::of(model, co_simulation);
    let h = fmu.handle;
    unsafe {
        if state != Instantiated {
            assert_eq!(fmi3EnterInitializationMode(h, false, 0.0, 0.0, false, 0.0), Status::OK);
        }
        if matches!(state, Event | ContinuousTime | Step | Terminated) {
            assert_eq!(fmi3ExitInitializationMode(h), Status::OK);
        }
        if !co_simulation && matches!(state, ContinuousTime | Terminated) {
            let mut f = [false; 5];
            let mut next = 0.0;
            let [a, b, c, d, e] = &mut f;
            assert!(matches!(
                fmi3UpdateDiscreteStates(h, a, b, c, d, e, &mut next),
                Status::OK | Status::Warning
            ));
            assert_eq!(fmi3EnterContinuousTimeMode(h), Status::OK);
        }
        if state == Terminated {
            assert_eq!(fmi3Terminate(h), Status::OK);
        }
    }
    fmu
}

#[test]
fn every_function_is_refused_exactly_where_the_state_machine_forbids_it() {
    let mut checked = 0;
    for model in common::models() {
        let info = by_identifier(model).unwrap();
        for co_simulation in [false, true] {
            if !co_simulation && !info.model_exchange {
                continue;
            }
            let states: &[State] = if co_simulation { &CS_STATES } else { &ME_STATES };
            for (name, allowed, call) in functions() {
                // the Model Exchange functions (continuous states, time, integrator steps) are
                // not part of a Co-Simulation instance's interface: refused in every state
                let me_only = ME_ONLY.contains(&name);
                let allowed: &[State] = if co_simulation && me_only { &[] } else { allowed };
                let (mut allowed_seen, mut refused_seen) = (false, false);
                for &state in states {
                    let fmu = in_state(model, co_simulation, state);
                    let before = fmu.log.0.lock().unwrap().len();
                    let status = unsafe { call(fmu.handle, info.states.len()) };
                    let log = fmu.log.0.lock().unwrap();
                    let refused = log[before..]
                        .iter()
                        .any(|(s, m)| *s == Status::Error && m.contains("illegal call sequence"));
                    let expected_refused = !allowed.contains(&state);
                    assert_eq!(
                        refused,
                        expected_refused,
                        "{model} {} {name} in {state:?}: refused = {refused}, status {status:?}, log {:?}",
                        if co_simulation { "CS" } else { "ME" },
                        &log[before..]
                    );
                    if refused {
                        assert_eq!(status, Status::Error);
                    }
                    allowed_seen |= !expected_refused;
                    refused_seen |= expected_refused;
                    checked += 1;
                }
                let forbidden_somewhere = states.iter().any(|s| !allowed.contains(s));
                assert!(allowed_seen || !states.iter().any(|s| allowed.contains(s)), "{name}");
                assert_eq!(refused_seen, forbidden_somewhere, "{name}");
            }
        }
    }
    println!("{checked} calls checked");
    assert!(checked > 800, "{checked} calls");
}
