//! Rough speed of the Quadrotor FMU through its FMI 3 C functions, called in-process (the same
//! code the .so exports): `cargo run --release --example step_rate`. Prints 1 ms doSteps per
//! wall second (one RK4 substep each) and the real-time factor. Benchmarks proper come later.
#![allow(clippy::unwrap_used, clippy::expect_used, unsafe_code)]

use std::ffi::CString;
use std::time::Instant;

use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;
use quadfmu::fmus::by_identifier;

fn main() {
    let info = by_identifier("Quadrotor").unwrap();
    let name = CString::new("bench").unwrap();
    let token = CString::new(info.token.clone()).unwrap();
    let null = std::ptr::null_mut();
    unsafe {
        let fmu = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            null,
            None,
            None,
        );
        assert_eq!(
            fmi3EnterInitializationMode(fmu, false, 0.0, 0.0, false, 0.0),
            Status::OK
        );
        assert_eq!(fmi3ExitInitializationMode(fmu), Status::OK);
        let (mut e, mut t, mut r, mut last) = (false, false, false, 0.0);
        let steps = 1_000_000;
        let start = Instant::now();
        for n in 0..steps {
            assert_eq!(
                fmi3DoStep(fmu, n as f64 * 1e-3, 1e-3, true, &mut e, &mut t, &mut r, &mut last),
                Status::OK
            );
        }
        let seconds = start.elapsed().as_secs_f64();
        println!(
            "{steps} doSteps of 1 ms in {seconds:.3} s: {:.0} steps/s, real-time factor {:.0}",
            steps as f64 / seconds,
            steps as f64 * 1e-3 / seconds
        );
        fmi3FreeInstance(fmu);
    }
}
