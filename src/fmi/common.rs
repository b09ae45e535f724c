//! The bodies of the exported functions that FMI 2 and FMI 3 share: each shim in `fmi2.rs` /
//! `fmi3.rs` is a one-line call into here with its own name (for the log) and C types.

use std::ffi::{c_char, c_void};
use std::path::PathBuf;

use super::handle::Handle;
use super::instance::Instance;
use super::logger::{Category, Logger};
use super::sequence::{Mode, Op};
use super::shim::{guarded, out, slice, slice_mut, texts, with_instance};
use super::types::{Interface, Status, Version};
use crate::fmus::by_token;

/// What an instantiate function was given, read from its C arguments.
pub struct Instantiation<'a> {
    /// The function's name, for the log.
    pub function: &'a str,
    pub version: Version,
    /// The instance name (None when NULL or not UTF-8).
    pub name: Option<String>,
    /// The token's argument name (`fmuGUID`, `instantiationToken`) and its value.
    pub token: (&'a str, Option<String>),
    /// The interface asked for, or why the request names none.
    pub interface: Result<Interface, String>,
    /// A problem with the other arguments, refused before anything else.
    pub problem: Option<String>,
    /// A warning about the other arguments, logged once the instance exists.
    pub notice: Option<String>,
}

/// The body the instantiate functions share: the checks in order (the other arguments, the
/// name, the token, the interface), then the instance, its resources (`resources` may warn
/// through the logger) and its handle; NULL and a logged error on any failure.
pub fn instantiate(
    call: Instantiation,
    logger: Logger,
    resources: impl FnOnce(&Logger) -> Option<PathBuf>,
) -> *mut c_void {
    let function = call.function;
    let fail = |message: String| {
        logger.log(Status::Error, Category::StatusError, &format!("{function}: {message}"));
        std::ptr::null_mut()
    };
    if let Some(problem) = call.problem {
        return fail(problem);
    }
    let Some(name) = call.name else {
        return fail("instanceName is NULL or not UTF-8".to_owned());
    };
    let (token_name, token) = call.token;
    let Some(token) = token else {
        return fail(format!("{token_name} is NULL or not UTF-8"));
    };
    let Some(info) = by_token(&token) else {
        return fail(format!(
            "{token_name} {token} matches no model in this library: the modelDescription.xml and the binary are from different builds"
        ));
    };
    let interface = match call.interface {
        Err(message) => return fail(message),
        Ok(Interface::ModelExchange) if !info.model_exchange => {
            return fail(format!(
                "{} is a Co-Simulation FMU: it does not declare Model Exchange",
                info.identifier
            ));
        }
        Ok(interface) => interface,
    };
    let resources = resources(&logger);
    let instance = Instance::new(info, call.version, interface, &name, logger, resources);
    instance.log(
        Status::OK,
        Category::Events,
        &format!("instantiated {} ({interface:?})", info.identifier),
    );
    instance.report_resources();
    if let Some(notice) = call.notice {
        instance.log(
            Status::Warning,
            Category::StatusWarning,
            &format!("{function}: {notice}"),
        );
    }
    Handle::into_raw(instance)
}

/// fmiXFreeInstance: NULL and dead handles are ignored.
///
/// # Safety
/// `handle` must be NULL or a handle from an instantiate function, not used afterwards.
pub unsafe fn free_instance(handle: *mut c_void, function: &str) {
    guarded((), || {
        // SAFETY: forwarded contract.
        if let Some(in_use) = unsafe { Handle::acquire(handle, function) } {
            super::shim::free_all_snapshots(in_use.instance);
            // SAFETY: `in_use` was acquired from `handle`, which the importer no longer uses.
            unsafe { Handle::free(in_use, handle) };
        }
    })
}

/// fmiXSetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` C strings (or be NULL with n = 0).
pub unsafe fn set_debug_logging(
    handle: *mut c_void,
    function: &str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::SetDebugLogging), |inst| {
            let names = texts(categories, n, "categories")?;
            inst.logger.set_debug_logging(on, &names)?;
            Ok(Status::OK)
        })
    }
}

/// A plain mode change (enter initialization, terminate, enter continuous-time mode).
///
/// # Safety
/// `handle` must be NULL or a live handle.
pub unsafe fn enter(handle: *mut c_void, function: &str, op: Op, mode: Mode) -> Status {
    unsafe {
        with_instance(handle, function, Some(op), |inst| {
            inst.enter(mode);
            Ok(Status::OK)
        })
    }
}

/// fmiXEnterEventMode (ME): also fixes the time before which SetTime may not go back.
///
/// # Safety
/// `handle` must be NULL or a live handle.
pub unsafe fn enter_event_mode(handle: *mut c_void, function: &str) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::EnterEventMode), |inst| {
            inst.last_step_time = inst.store.time();
            inst.enter(Mode::EventMode);
            Ok(Status::OK)
        })
    }
}

/// fmiXExitInitializationMode.
///
/// # Safety
/// `handle` must be NULL or a live handle.
pub unsafe fn exit_initialization(handle: *mut c_void, function: &str) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::ExitInitializationMode), |inst| {
            inst.exit_initialization().map(|()| Status::OK)
        })
    }
}

/// fmiXReset.
///
/// # Safety
/// `handle` must be NULL or a live handle.
pub unsafe fn reset(handle: *mut c_void, function: &str) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::Reset), |inst| {
            inst.reset();
            Ok(Status::OK)
        })
    }
}

/// fmiXCompletedIntegratorStep: never asks for an event or termination.
///
/// # Safety
/// The output pointers must be NULL or writable.
pub unsafe fn completed_integrator_step<B: From<bool>>(
    handle: *mut c_void,
    function: &str,
    enter_event_mode: *mut B,
    terminate: *mut B,
) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::CompletedIntegratorStep), |inst| {
            let enter = out(enter_event_mode, "enterEventMode")?;
            let stop = out(terminate, "terminateSimulation")?;
            inst.last_step_time = inst.store.time();
            *enter = B::from(false);
            *stop = B::from(false);
            Ok(Status::OK)
        })
    }
}

/// fmiXSetTime.
///
/// # Safety
/// `handle` must be NULL or a live handle.
pub unsafe fn set_time(handle: *mut c_void, function: &str, time: f64) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::SetTime), |inst| {
            inst.set_time(time).map(|()| Status::OK)
        })
    }
}

/// fmiXSetContinuousStates.
///
/// # Safety
/// `x` must point to `nx` values (or be NULL with nx = 0).
pub unsafe fn set_continuous_states(handle: *mut c_void, function: &str, x: *const f64, nx: usize) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::SetContinuousStates), |inst| {
            inst.set_continuous_states(slice(x, nx, "x")?).map(|()| Status::OK)
        })
    }
}

/// Which state vector a [`read_states`] call fills.
#[derive(Clone, Copy)]
pub enum StateVector {
    Values,
    Derivatives,
    Nominals,
}

/// fmiXGetContinuousStates / GetDerivatives / GetNominalsOfContinuousStates.
///
/// # Safety
/// `target` must point to `nx` writable values (or be NULL with nx = 0).
pub unsafe fn read_states(
    handle: *mut c_void,
    function: &str,
    which: StateVector,
    target: *mut f64,
    nx: usize,
) -> Status {
    let op = if matches!(which, StateVector::Nominals) {
        Op::GetNominals
    } else {
        Op::GetContinuousStateValues
    };
    unsafe {
        with_instance(handle, function, Some(op), |inst| {
            inst.check_state_count(nx, "the number of states")?;
            let values = match which {
                StateVector::Values => inst.continuous_states(),
                StateVector::Derivatives => inst.derivatives()?,
                StateVector::Nominals => inst.nominals(),
            };
            slice_mut(target, nx, "the state array")?.copy_from_slice(&values);
            Ok(Status::OK)
        })
    }
}

/// fmiXGetEventIndicators: there are none.
///
/// # Safety
/// `target` must be NULL or point to `n` writable values.
pub unsafe fn get_event_indicators(handle: *mut c_void, function: &str, target: *mut f64, n: usize) -> Status {
    unsafe {
        with_instance(handle, function, Some(Op::GetContinuousStateValues), |inst| {
            let values = inst.event_indicators()?;
            if n != values.len() {
                return Err(format!(
                    "{n} event indicators requested, but this FMU has {}",
                    values.len()
                ));
            }
            slice_mut(target, n, "eventIndicators")?.copy_from_slice(&values);
            Ok(Status::OK)
        })
    }
}

/// Directional (forward) or adjoint (reverse) derivatives: J seed or seed^T J.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Derivative {
    Directional,
    Adjoint,
}

/// fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative.
///
/// # Safety
/// Every array must point to as many elements as its count (or be NULL with count 0).
pub unsafe fn derivative(
    handle: *mut c_void,
    function: &str,
    kind: Derivative,
    (unknowns, n_unknowns): (*const u32, usize),
    (knowns, n_knowns): (*const u32, usize),
    (seed, n_seed): (*const f64, usize),
    (sensitivity, n_sensitivity): (*mut f64, usize),
) -> Status {
    let (seed_of, result_of) = match kind {
        Derivative::Directional => (("nKnowns", n_knowns), ("nUnknowns", n_unknowns)),
        Derivative::Adjoint => (("nUnknowns", n_unknowns), ("nKnowns", n_knowns)),
    };
    unsafe {
        with_instance(handle, function, Some(Op::DirectionalDerivative), |inst| {
            if n_seed != seed_of.1 || n_sensitivity != result_of.1 {
                return Err(format!(
                    "nSeed = {n_seed} must equal {} = {} and nSensitivity = {n_sensitivity} must equal {} = {} (scalar variables)",
                    seed_of.0, seed_of.1, result_of.0, result_of.1
                ));
            }
            let (u, k, s) = (
                slice(unknowns, n_unknowns, "unknowns")?,
                slice(knowns, n_knowns, "knowns")?,
                slice(seed, n_seed, "seed")?,
            );
            let result = match kind {
                Derivative::Directional => inst.directional_derivative(u, k, s)?,
                Derivative::Adjoint => inst.adjoint_derivative(u, k, s)?,
            };
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?.copy_from_slice(&result);
            Ok(Status::OK)
        })
    }
}
