//! Instances are independent: two on two threads give what they give one after the other;
//! parameters never leak between instances; NULL and foreign handles are refused safely.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use common::{Fmu3, vr};
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;

fn run(mass: f64, tilt_command: f64) -> Vec<u64> {
    let fmu = Fmu3::new(true);
    assert_eq!(fmu.set("mass", mass), Status::OK);
    assert_eq!(fmu.set("rotor_speed_cmd_2", 800.0 + tilt_command), Status::OK);
    fmu.initialize();
    let mut trace = Vec::new();
    for n in 0..500 {
        assert_eq!(fmu.step(n as f64 * 0.01, 0.01), Status::OK);
        for name in ["x", "y", "z", "roll", "pitch", "yaw"] {
            trace.push(fmu.get(name).to_bits());
        }
    }
    trace
}

#[test]
fn two_instances_on_two_threads_equal_a_sequential_run() {
    let sequential = (run(1.5, 5.0), run(2.0, -3.0));
    let a = std::thread::spawn(|| run(1.5, 5.0));
    let b = std::thread::spawn(|| run(2.0, -3.0));
    let parallel = (a.join().unwrap(), b.join().unwrap());
    assert_eq!(sequential, parallel);
    assert_ne!(
        sequential.0, sequential.1,
        "different parameters must give different runs"
    );
}

#[test]
fn parameters_do_not_leak_between_interleaved_instances() {
    let light = Fmu3::new(true);
    let heavy = Fmu3::new(true);
    assert_eq!(heavy.set("mass", 3.0), Status::OK);
    light.initialize();
    heavy.initialize();
    for n in 0..100 {
        assert_eq!(light.step(n as f64 * 0.01, 0.01), Status::OK);
        assert_eq!(heavy.step(n as f64 * 0.01, 0.01), Status::OK);
    }
    assert!(light.get("z") - 1.5 < 1e-9 && (light.get("z") - 1.5).abs() < 1e-9);
    assert!(
        heavy.get("z") < 1.0,
        "the heavy vehicle sinks at the light one's hover speed"
    );
    assert_eq!(light.get("mass"), 1.5);
}

#[test]
fn null_and_stale_handles_and_arrays_are_refused() {
    unsafe {
        assert_eq!(
            fmi3DoStep(
                std::ptr::null_mut(),
                0.0,
                0.01,
                true,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            Status::Error
        );
        fmi3FreeInstance(std::ptr::null_mut());
        let bogus = [0u64; 64];
        assert_eq!(fmi3Terminate(bogus.as_ptr() as *mut _), Status::Error);
        let null_name = fmi3InstantiateCoSimulation(
            std::ptr::null(),
            std::ptr::null(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(null_name.is_null());
    }
    let fmu = Fmu3::new(true);
    let mut value = 0.0;
    unsafe {
        assert_eq!(
            fmi3GetFloat64(fmu.handle, std::ptr::null(), 1, &mut value, 1),
            Status::Error
        );
        assert_eq!(
            fmi3GetFloat64(fmu.handle, &vr("z"), 1, std::ptr::null_mut(), 1),
            Status::Error
        );
        assert_eq!(
            fmi3GetFloat64(fmu.handle, std::ptr::null(), 0, std::ptr::null_mut(), 0),
            Status::OK
        );
        assert_eq!(fmi3GetFloat64(fmu.handle, &vr("z"), 1, &mut value, 2), Status::Error);
        let mut state = std::ptr::null_mut();
        assert_eq!(fmi3SetFMUState(fmu.handle, state), Status::Error);
        assert_eq!(fmi3FreeFMUState(fmu.handle, &mut state), Status::OK); // freeing NULL is a no-op
        assert_eq!(fmi3GetFMUState(fmu.handle, std::ptr::null_mut()), Status::Error);
    }
    let errors = fmu.errors();
    assert!(errors.iter().any(|e| e.contains("vr is NULL")), "{errors:?}");
    assert!(errors.iter().any(|e| e.contains("values is NULL")), "{errors:?}");
    assert!(errors.iter().any(|e| e.contains("nValues = 2")), "{errors:?}");
    assert!(errors.iter().any(|e| e.contains("FMU state is NULL")), "{errors:?}");
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 0.01), Status::OK);
}

#[test]
fn variable_dependencies_are_reported_per_mode() {
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let mut n = 0usize;
    unsafe {
        assert_eq!(
            fmi3GetNumberOfVariableDependencies(fmu.handle, vr("der(x)"), &mut n),
            Status::OK
        );
        assert_eq!(n, 1);
        let (mut e1, mut independent, mut e2, mut kind) = (0usize, 0u32, 0usize, 0i32);
        assert_eq!(
            fmi3GetVariableDependencies(
                fmu.handle,
                vr("der(x)"),
                &mut e1,
                &mut independent,
                &mut e2,
                &mut kind,
                1
            ),
            Status::OK
        );
        assert_eq!(independent, vr("vx"));
        assert_eq!(
            fmi3GetNumberOfVariableDependencies(fmu.handle, vr("mass"), &mut n),
            Status::Error
        );
    }
}

#[test]
fn a_token_from_another_build_is_refused_with_a_logged_reason() {
    let log = Box::new(common::Messages(std::sync::Mutex::new(Vec::new())));
    let env = &*log as *const common::Messages as *mut std::ffi::c_void;
    let name = std::ffi::CString::new("stale").unwrap();
    let token = std::ffi::CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let handle = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            env,
            Some(common::collect),
        )
    };
    assert!(handle.is_null());
    let messages = log.0.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|(s, m)| *s == Status::Error && m.contains("matches no model") && m.contains("different builds")),
        "{messages:?}"
    );
}

/// A request for intermediate variables is ignored with a warning, not refused: this FMU never
/// calls intermediateUpdate (providesIntermediateUpdate = false), as the Reference FMUs do.
#[test]
fn intermediate_variables_requested_are_ignored_with_a_warning() {
    use quadfmu::fmi::fmi3::*;
    let info = quadfmu::fmus::by_identifier("Quadrotor").unwrap();
    let log = Box::new(common::Messages(std::sync::Mutex::new(Vec::new())));
    let name = std::ffi::CString::new("intermediate").unwrap();
    let token = std::ffi::CString::new(info.token.clone()).unwrap();
    let resources = common::resources();
    let wanted = [common::vr("x"), common::vr("z")];
    let handle = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            resources.as_ptr(),
            false,
            true,
            false,
            false,
            wanted.as_ptr(),
            wanted.len(),
            &*log as *const common::Messages as *mut std::ffi::c_void,
            Some(common::collect),
            None,
        )
    };
    assert!(!handle.is_null());
    let warned = log.0.lock().unwrap().iter().any(|(s, m)| {
        *s == quadfmu::fmi::types::Status::Warning && m.contains("2 intermediate variables were requested")
    });
    assert!(warned);
    let fmu = common::Fmu3 {
        handle,
        log,
        model: "Quadrotor",
    };
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 0.01), quadfmu::fmi::types::Status::OK);
}
