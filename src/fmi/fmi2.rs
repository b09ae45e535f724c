//! The FMI 2.0 C API (Model Exchange and Co-Simulation): null checks, slices, forwarding.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{c_char, c_int};

use super::common::{self, Derivative, StateVector};
use super::instance::TypeTag;
use super::logger::{Callback, Category, Logger};
use super::resources::from_fmi2_uri;
use super::sequence::{Mode, Op};
use super::shim::{
    self, get_strings, get_values, guarded, out, set_strings, set_values, slice, states, text, with_instance,
};
use super::types::*;
use crate::model::Value;

const FMI2_FALSE: fmi2Boolean = 0;

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    guarded(std::ptr::null_mut(), || {
        // SAFETY: the importer passes NULL or a valid callback struct.
        let Some(functions) = (unsafe { functions.as_ref() }) else {
            return std::ptr::null_mut();
        };
        // SAFETY: NULL or NUL-terminated strings, per the standard.
        let name = unsafe { text(instanceName, "instanceName") }.ok().flatten();
        let logger = Logger::new(
            Callback::Fmi2 {
                logger: functions.logger,
                environment: functions.component_environment,
            },
            name.as_deref().unwrap_or("?"),
            loggingOn != FMI2_FALSE,
        );
        let interface = match fmuType {
            0 => Ok(Interface::ModelExchange),
            1 => Ok(Interface::CoSimulation),
            other => Err(format!(
                "fmuType = {other}: must be 0 (fmi2ModelExchange) or 1 (fmi2CoSimulation)"
            )),
        };
        let call = common::Instantiation {
            function: "fmi2Instantiate",
            version: Version::Fmi2,
            name,
            // SAFETY: as above.
            token: ("fmuGUID", unsafe { text(fmuGUID, "fmuGUID") }.ok().flatten()),
            interface,
            problem: None,
            notice: None,
        };
        common::instantiate(call, logger, |logger| {
            // SAFETY: as above.
            match unsafe { text(fmuResourceLocation, "fmuResourceLocation") } {
                Ok(Some(uri)) => {
                    let path = from_fmi2_uri(&uri);
                    if path.is_none() {
                        logger.log(Status::Warning, Category::StatusWarning, &format!("fmi2Instantiate: fmuResourceLocation \"{uri}\" is not a local file URI; resources are unavailable"));
                    }
                    path
                }
                _ => None,
            }
        }) as fmi2Component
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    unsafe { common::free_instance(c, "fmi2FreeInstance") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> Status {
    unsafe {
        common::set_debug_logging(
            c,
            "fmi2SetDebugLogging",
            loggingOn != FMI2_FALSE,
            nCategories,
            categories,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetupExperiment", Some(Op::SetupExperiment), |inst| {
            inst.setup_experiment(
                startTime,
                (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
                (toleranceDefined != FMI2_FALSE).then_some(tolerance),
            )?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Status {
    unsafe {
        common::enter(
            c,
            "fmi2EnterInitializationMode",
            Op::EnterInitializationMode,
            Mode::InitializationMode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Status {
    unsafe { common::exit_initialization(c, "fmi2ExitInitializationMode") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Status {
    unsafe { common::enter(c, "fmi2Terminate", Op::Terminate, Mode::Terminated) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Status {
    unsafe { common::reset(c, "fmi2Reset") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> Status {
    unsafe {
        with_instance(c, "fmi2GetReal", Some(Op::Get), |inst| {
            get_values(inst, vr, nvr, value, TypeTag::Float64, shim::real)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Status {
    unsafe {
        with_instance(c, "fmi2GetInteger", Some(Op::Get), |inst| {
            get_values(inst, vr, nvr, value, TypeTag::Int32, shim::integer)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Status {
    unsafe {
        with_instance(c, "fmi2GetBoolean", Some(Op::Get), |inst| {
            get_values(inst, vr, nvr, value, TypeTag::Boolean, |v| {
                c_int::from(shim::boolean(v))
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Status {
    unsafe {
        with_instance(c, "fmi2GetString", Some(Op::Get), |inst| {
            get_strings(inst, vr, nvr, value)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetReal", Some(Op::Set), |inst| {
            set_values(inst, vr, nvr, value, TypeTag::Float64, Value::Real)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetInteger", Some(Op::Set), |inst| {
            set_values(inst, vr, nvr, value, TypeTag::Int32, Value::Integer)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetBoolean", Some(Op::Set), |inst| {
            set_values(inst, vr, nvr, value, TypeTag::Boolean, |b| {
                Value::Boolean(b != FMI2_FALSE)
            })
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetString", Some(Op::Set), |inst| {
            set_strings(inst, vr, nvr, value)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> Status {
    unsafe {
        with_instance(c, "fmi2GetFMUstate", Some(Op::FmuState), |inst| {
            states::get(inst, FMUstate)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> Status {
    unsafe {
        with_instance(c, "fmi2SetFMUstate", Some(Op::FmuState), |inst| {
            states::set(inst, FMUstate)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> Status {
    unsafe {
        with_instance(c, "fmi2FreeFMUstate", Some(Op::FmuState), |inst| {
            states::free(inst, FMUstate)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SerializedFMUstateSize", Some(Op::FmuState), |inst| {
            states::size(inst, FMUstate, size)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SerializeFMUstate", Some(Op::FmuState), |inst| {
            states::serialize(inst, FMUstate, serializedState as *mut u8, size)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> Status {
    unsafe {
        with_instance(c, "fmi2DeSerializeFMUstate", Some(Op::FmuState), |inst| {
            states::deserialize(inst, serializedState as *const u8, size, FMUstate)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> Status {
    unsafe {
        common::derivative(
            c,
            "fmi2GetDirectionalDerivative",
            Derivative::Directional,
            (vUnknown_ref, nUnknown),
            (vKnown_ref, nKnown),
            (dvKnown, nKnown),
            (dvUnknown, nUnknown),
        )
    }
}

// ---- Model Exchange ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> Status {
    unsafe { common::enter_event_mode(c, "fmi2EnterEventMode") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> Status {
    unsafe {
        with_instance(c, "fmi2NewDiscreteStates", Some(Op::UpdateDiscreteStates), |inst| {
            let info = out(eventInfo, "fmi2EventInfo")?;
            let (status, states_changed) = inst.update_discrete_states();
            let next = inst.next_event_time();
            info.new_discrete_states_needed = FMI2_FALSE;
            info.terminate_simulation = FMI2_FALSE;
            info.nominals_of_continuous_states_changed = FMI2_FALSE;
            info.values_of_continuous_states_changed = fmi2Boolean::from(states_changed);
            info.next_event_time_defined = fmi2Boolean::from(next.is_some());
            info.next_event_time = next.unwrap_or(0.0);
            Ok(status)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> Status {
    unsafe {
        common::enter(
            c,
            "fmi2EnterContinuousTimeMode",
            Op::EnterContinuousTimeMode,
            Mode::ContinuousTimeMode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> Status {
    unsafe { common::completed_integrator_step(c, "fmi2CompletedIntegratorStep", enterEventMode, terminateSimulation) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> Status {
    unsafe { common::set_time(c, "fmi2SetTime", time) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> Status {
    unsafe { common::set_continuous_states(c, "fmi2SetContinuousStates", x, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> Status {
    unsafe { common::read_states(c, "fmi2GetDerivatives", StateVector::Derivatives, derivatives, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> Status {
    unsafe { common::get_event_indicators(c, "fmi2GetEventIndicators", eventIndicators, ni) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> Status {
    unsafe { common::read_states(c, "fmi2GetContinuousStates", StateVector::Values, x, nx) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> Status {
    unsafe {
        common::read_states(
            c,
            "fmi2GetNominalsOfContinuousStates",
            StateVector::Nominals,
            x_nominal,
            nx,
        )
    }
}

// ---- Co-Simulation ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> Status {
    unsafe {
        with_instance(c, "fmi2SetRealInputDerivatives", Some(Op::DoStep), |_| {
            slice(vr, nvr, "vr")?;
            if nvr == 0 {
                Ok(Status::OK)
            } else {
                Err("input derivatives are not supported (canInterpolateInputs = false)".to_owned())
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> Status {
    unsafe {
        with_instance(c, "fmi2GetRealOutputDerivatives", Some(Op::DoStep), |_| {
            slice(vr, nvr, "vr")?;
            if nvr == 0 {
                Ok(Status::OK)
            } else {
                Err("output derivatives are not provided (maxOutputDerivativeOrder = 0)".to_owned())
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> Status {
    unsafe {
        with_instance(c, "fmi2DoStep", Some(Op::DoStep), |inst| {
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Status {
    unsafe {
        with_instance(c, "fmi2CancelStep", None, |_| {
            Err(
                "illegal call sequence: doStep is synchronous and never pending, so there is no step to cancel"
                    .to_owned(),
            )
        })
    }
}

fn no_status(kind: fmi2StatusKind) -> String {
    format!("status kind {kind} is not available: doStep is synchronous and never returns fmi2Pending")
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, _value: *mut Status) -> Status {
    unsafe { with_instance(c, "fmi2GetStatus", Some(Op::GetStatus), |_| Err(no_status(s))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> Status {
    unsafe {
        with_instance(c, "fmi2GetRealStatus", Some(Op::GetStatus), |inst| {
            const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
            if s != LAST_SUCCESSFUL_TIME {
                return Err(no_status(s));
            }
            *out(value, "value")? = inst.store.time();
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, _value: *mut fmi2Integer) -> Status {
    unsafe { with_instance(c, "fmi2GetIntegerStatus", Some(Op::GetStatus), |_| Err(no_status(s))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> Status {
    unsafe {
        with_instance(c, "fmi2GetBooleanStatus", Some(Op::GetStatus), |_| {
            const TERMINATED: fmi2StatusKind = 3;
            if s != TERMINATED {
                return Err(no_status(s));
            }
            *out(value, "value")? = FMI2_FALSE;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, _value: *mut fmi2String) -> Status {
    unsafe { with_instance(c, "fmi2GetStringStatus", Some(Op::GetStatus), |_| Err(no_status(s))) }
}
