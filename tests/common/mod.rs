//! Drives the exported FMI 3 functions of the library directly (the same code the .so
//! exports), with a logger that collects messages through the instance environment.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, dead_code, unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::{Status, fmi3Instance};
use quadfmu::fmus::by_identifier;

pub struct Messages(pub Mutex<Vec<(Status, String)>>);

pub unsafe extern "C" fn collect(env: *mut c_void, status: Status, _category: *const c_char, message: *const c_char) {
    let sink = unsafe { &*(env as *const Messages) };
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    sink.0.lock().unwrap().push((status, text));
}

/// One FMI 3 instance of `Quadrotor` plus its log.
pub struct Fmu3 {
    pub handle: fmi3Instance,
    pub log: Box<Messages>,
}

// The handle is used by one thread at a time, as FMI requires.
unsafe impl Send for Fmu3 {}

pub fn vr(name: &str) -> u32 {
    let info = by_identifier("Quadrotor").unwrap();
    info.variables.iter().position(|v| v.name == name).unwrap() as u32
}

impl Fmu3 {
    pub fn new(co_simulation: bool) -> Self {
        let info = by_identifier("Quadrotor").unwrap();
        let log = Box::new(Messages(Mutex::new(Vec::new())));
        let name = CString::new("test").unwrap();
        let token = CString::new(info.token.clone()).unwrap();
        let env = &*log as *const Messages as *mut c_void;
        let handle = unsafe {
            if co_simulation {
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    true,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    env,
                    Some(collect),
                    None,
                )
            } else {
                fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    true,
                    env,
                    Some(collect),
                )
            }
        };
        assert!(!handle.is_null());
        Self { handle, log }
    }

    pub fn set(&self, name: &str, value: f64) -> Status {
        unsafe { fmi3SetFloat64(self.handle, &vr(name), 1, &value, 1) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        assert_eq!(
            unsafe { fmi3GetFloat64(self.handle, &vr(name), 1, &mut value, 1) },
            Status::OK
        );
        value
    }

    pub fn initialize(&self) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.handle, false, 0.0, 0.0, false, 0.0),
                Status::OK
            );
            assert_eq!(fmi3ExitInitializationMode(self.handle), Status::OK);
        }
    }

    pub fn step(&self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        unsafe {
            fmi3DoStep(
                self.handle,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        }
    }

    pub fn errors(&self) -> Vec<String> {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .filter(|(s, _)| *s == Status::Error)
            .map(|(_, m)| m.clone())
            .collect()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.handle) };
    }
}
