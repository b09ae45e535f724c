//! Instantiate, simulate and free every FMU many times through its FMI 3 C functions (the code
//! the .so exports), for a memory checker:
//!
//!     cargo build --release --example lifecycle
//!     valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 \
//!         target/release/examples/lifecycle 1000
//!
//! Each cycle and FMU: a Co-Simulation instance with its scene from the repository's resources,
//! a rejected call (its error is logged), initialization, five steps, an FMU state taken,
//! serialized, deserialized, restored and freed (one left for FreeInstance to free), terminate,
//! free; and a Model Exchange instance through initialization and one derivative evaluation.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code, dead_code)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::{Fmu3, vr_of as vr};
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;
use quadfmu::fmus::by_identifier;

fn check(status: Status, what: &str) {
    assert!(matches!(status, Status::OK | Status::Warning), "{what}: {status:?}");
}

unsafe fn co_simulation_cycle(model: &'static str) {
    unsafe {
        let instance = Fmu3::of(model, true);
        let fmu = instance.handle;
        let bad = f64::NAN;
        assert_eq!(
            fmi3SetFloat64(fmu, &vr(model, "internal_step"), 1, &bad, 1),
            Status::Error
        );
        check(fmi3EnterInitializationMode(fmu, false, 0.0, 0.0, false, 0.0), "enter");
        check(fmi3ExitInitializationMode(fmu), "exit");
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        for n in 0..5 {
            let t = n as f64 * 0.01;
            check(
                fmi3DoStep(fmu, t, 0.01, true, &mut event, &mut terminate, &mut early, &mut last),
                "doStep",
            );
        }
        let mut state = std::ptr::null_mut();
        check(fmi3GetFMUState(fmu, &mut state), "get state");
        if by_identifier(model).unwrap().serializable {
            let mut size = 0;
            check(fmi3SerializedFMUStateSize(fmu, state, &mut size), "size");
            let mut bytes = vec![0u8; size];
            check(fmi3SerializeFMUState(fmu, state, bytes.as_mut_ptr(), size), "serialize");
            let mut copy = std::ptr::null_mut();
            check(
                fmi3DeserializeFMUState(fmu, bytes.as_ptr(), size, &mut copy),
                "deserialize",
            );
            check(fmi3SetFMUState(fmu, copy), "set state");
            check(fmi3FreeFMUState(fmu, &mut copy), "free state");
        }
        let mut kept = std::ptr::null_mut();
        check(fmi3GetFMUState(fmu, &mut kept), "get a state left for FreeInstance");
        check(fmi3SetFMUState(fmu, state), "rewind");
        check(fmi3FreeFMUState(fmu, &mut state), "free state");
        let mut value = 0.0;
        check(fmi3GetFloat64(fmu, &vr(model, "time"), 1, &mut value, 1), "get");
        check(fmi3Terminate(fmu), "terminate");
        drop(instance); // fmi3FreeInstance, which also frees the state kept above
    }
}

unsafe fn model_exchange_cycle(model: &'static str) {
    unsafe {
        let instance = Fmu3::of(model, false);
        let fmu = instance.handle;
        check(fmi3EnterInitializationMode(fmu, false, 0.0, 0.0, false, 0.0), "enter");
        check(fmi3ExitInitializationMode(fmu), "exit");
        let mut flags = [false; 5];
        let mut next = 0.0;
        let [a, b, c, d, e] = &mut flags;
        check(fmi3UpdateDiscreteStates(fmu, a, b, c, d, e, &mut next), "update");
        check(fmi3EnterContinuousTimeMode(fmu), "continuous");
        check(fmi3SetTime(fmu, 0.01), "time");
        let n = by_identifier(model).unwrap().states.len();
        let mut derivatives = vec![0.0; n];
        check(
            fmi3GetContinuousStateDerivatives(fmu, derivatives.as_mut_ptr(), n),
            "derivatives",
        );
        check(fmi3Terminate(fmu), "terminate");
        drop(instance);
    }
}

fn main() {
    let cycles: usize = std::env::args().nth(1).map_or(1000, |a| a.parse().unwrap());
    for model in common::models() {
        for _ in 0..cycles {
            unsafe { co_simulation_cycle(model) };
            if by_identifier(model).unwrap().model_exchange {
                unsafe { model_exchange_cycle(model) };
            }
        }
        println!("{model}: {cycles} cycles");
    }
}
