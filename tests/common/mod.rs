//! Drives the exported FMI 3 functions of the library directly (the same code the .so
//! exports), with a logger that collects messages through the instance environment.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, dead_code, unsafe_code)]

pub mod tilting;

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

/// One FMI 3 instance of a model (`Quadrotor` unless told) plus its log.
pub struct Fmu3 {
    pub handle: fmi3Instance,
    pub log: Box<Messages>,
    pub model: &'static str,
}

/// The Quadrotor's state outputs, which a tracking-family member reads under the same names.
pub const VEHICLE_STATE: [&str; 13] = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"];

/// The tracking family's reference port: a source's outputs, a member's inputs.
pub const REFERENCE: [&str; 14] = [
    "ref_x",
    "ref_y",
    "ref_z",
    "ref_vx",
    "ref_vy",
    "ref_vz",
    "ref_ax",
    "ref_ay",
    "ref_az",
    "ref_jx",
    "ref_jy",
    "ref_jz",
    "ref_yaw",
    "ref_yaw_rate",
];

/// Every FMU's model identifier, from the library's registry.
pub fn models() -> Vec<&'static str> {
    quadfmu::fmus::registry().iter().map(|m| m.identifier).collect()
}

/// A value to set by name.
#[derive(Clone, Debug)]
pub enum Value {
    Real(f64),
    Int(i32),
    Text(&'static str),
}

/// The repository root: it holds `scenes/` and `airframes/` as an FMU's resources folder does.
pub fn resources() -> CString {
    CString::new(env!("CARGO_MANIFEST_DIR")).unwrap()
}

// The handle is used by one thread at a time, as FMI requires.
unsafe impl Send for Fmu3 {}

pub fn vr(name: &str) -> u32 {
    vr_of("Quadrotor", name)
}

pub fn vr_of(model: &str, name: &str) -> u32 {
    let info = by_identifier(model).unwrap();
    info.variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("{model} has no variable {name}")) as u32
}

impl Fmu3 {
    pub fn new(co_simulation: bool) -> Self {
        Self::of("Quadrotor", co_simulation)
    }

    /// An instance of `model` with the repository root as its resources folder.
    pub fn of(model: &'static str, co_simulation: bool) -> Self {
        let info = by_identifier(model).unwrap();
        let log = Box::new(Messages(Mutex::new(Vec::new())));
        let name = CString::new("test").unwrap();
        let token = CString::new(info.token.clone()).unwrap();
        let env = &*log as *const Messages as *mut c_void;
        let resources = resources();
        let handle = unsafe {
            if co_simulation {
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
                    resources.as_ptr(),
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
                    resources.as_ptr(),
                    false,
                    true,
                    env,
                    Some(collect),
                )
            }
        };
        assert!(!handle.is_null());
        Self { handle, log, model }
    }

    pub fn set(&self, name: &str, value: f64) -> Status {
        unsafe { fmi3SetFloat64(self.handle, &vr_of(self.model, name), 1, &value, 1) }
    }

    pub fn set_value(&self, name: &str, value: &Value) -> Status {
        let vr = vr_of(self.model, name);
        match value {
            Value::Real(x) => self.set(name, *x),
            Value::Int(i) => unsafe { fmi3SetInt32(self.handle, &vr, 1, i, 1) },
            Value::Text(t) => {
                let text = CString::new(*t).unwrap();
                let ptr = text.as_ptr();
                unsafe { fmi3SetString(self.handle, &vr, 1, &ptr, 1) }
            }
        }
    }

    pub fn set_flag(&self, name: &str, value: bool) -> Status {
        let byte = u8::from(value);
        unsafe { fmi3SetBoolean(self.handle, &vr_of(self.model, name), 1, &byte, 1) }
    }

    pub fn get_flag(&self, name: &str) -> bool {
        let mut value = 0u8;
        assert_eq!(
            unsafe { fmi3GetBoolean(self.handle, &vr_of(self.model, name), 1, &mut value, 1) },
            Status::OK
        );
        value != 0
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        assert_eq!(
            unsafe { fmi3GetFloat64(self.handle, &vr_of(self.model, name), 1, &mut value, 1) },
            Status::OK
        );
        value
    }

    pub fn get_integer(&self, name: &str) -> i32 {
        let mut value = 0i32;
        assert_eq!(
            unsafe { fmi3GetInt32(self.handle, &vr_of(self.model, name), 1, &mut value, 1) },
            Status::OK
        );
        value
    }

    /// Enters and leaves initialization mode; the status of leaving it.
    pub fn try_initialize(&self) -> Status {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.handle, false, 0.0, 0.0, false, 0.0),
                Status::OK
            );
            fmi3ExitInitializationMode(self.handle)
        }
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

/// An in-process instance of `info` (the Rust API the exports call), logging nowhere, the
/// repository root as its resources folder, set up at t = 0 and in Initialization Mode.
pub fn initializing(
    info: &'static quadfmu::model::ModelInfo,
    version: quadfmu::fmi::types::Version,
    interface: quadfmu::fmi::types::Interface,
    name: &str,
) -> quadfmu::fmi::instance::Instance {
    use quadfmu::fmi::logger::{Callback, Logger};
    use quadfmu::fmi::types::Version;
    let callback = match version {
        Version::Fmi2 => Callback::Fmi2 {
            logger: None,
            environment: std::ptr::null_mut(),
        },
        Version::Fmi3 => Callback::Fmi3 {
            log_message: None,
            environment: std::ptr::null_mut(),
        },
    };
    let logger = Logger::new(callback, info.identifier, false);
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut inst = quadfmu::fmi::instance::Instance::new(info, version, interface, name, logger, Some(root));
    inst.setup_experiment(0.0, None, None).unwrap();
    inst.enter(quadfmu::fmi::sequence::Mode::InitializationMode);
    inst
}

/// The external wrench on the plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Disturbance {
    None,
    /// Seed 003's d(t) = sin(0.2 t) N on each force component.
    Sine,
    /// The constant-wrench case: 1 N on each force component and 0.02 N m about each body axis.
    Constant,
}

impl Disturbance {
    pub const ALL: [Disturbance; 3] = [Disturbance::None, Disturbance::Sine, Disturbance::Constant];

    /// Sets the plant's external force and torque inputs (force_ext_*, torque_ext_*) for time t.
    pub fn apply(self, plant: &Fmu3, t: f64) {
        let (push, twist) = self.at(t);
        for axis in ["x", "y", "z"] {
            assert_eq!(plant.set(&format!("force_ext_{axis}"), push), Status::OK);
            assert_eq!(plant.set(&format!("torque_ext_{axis}"), twist), Status::OK);
        }
    }

    /// The force per axis [N] and torque per axis [N m] at time t.
    pub fn at(self, t: f64) -> (f64, f64) {
        match self {
            Disturbance::None => (0.0, 0.0),
            Disturbance::Sine => ((0.2 * t).sin(), 0.0),
            Disturbance::Constant => (1.0, 0.02),
        }
    }
}
