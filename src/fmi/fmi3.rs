//! The FMI 3.0 C API (Model Exchange and Co-Simulation; Scheduled Execution answers Error):
//! null checks, slices, forwarding.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::c_char;

use super::common::{self, Derivative, StateVector};
use super::instance::TypeTag;
use super::logger::{Callback, Category, Logger};
use super::resources::from_fmi3_path;
use super::sequence::{Mode, Op};
use super::shim::{
    self, get_strings, get_values, guarded, out, set_strings, set_values, slice, slice_mut, states, text, with_instance,
};
use super::types::*;
use crate::model::Value;

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Shared body of the instantiate functions.
unsafe fn instantiate(
    function: &str,
    interface: Interface,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    (extra_check, notice): (Option<String>, Option<String>),
) -> fmi3Instance {
    guarded(std::ptr::null_mut(), || {
        // SAFETY: NULL or NUL-terminated strings, per the standard.
        let name = unsafe { text(instanceName, "instanceName") }.ok().flatten();
        let logger = Logger::new(
            Callback::Fmi3 {
                log_message: logMessage,
                environment: instanceEnvironment,
            },
            name.as_deref().unwrap_or("?"),
            loggingOn,
        );
        let call = common::Instantiation {
            function,
            version: Version::Fmi3,
            name,
            // SAFETY: as above.
            token: (
                "instantiationToken",
                unsafe { text(instantiationToken, "instantiationToken") }.ok().flatten(),
            ),
            interface: Ok(interface),
            problem: extra_check,
            notice,
        };
        common::instantiate(call, logger, |_| {
            // SAFETY: as above.
            match unsafe { text(resourcePath, "resourcePath") } {
                Ok(Some(path)) => from_fmi3_path(&path),
                _ => None,
            }
        }) as fmi3Instance
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            (None, None),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let problem = if eventModeUsed {
        Some("eventModeUsed = true, but this FMU declares hasEventMode = false".to_owned())
    } else {
        None
    };
    // FMI 3.0.2 §4.2.1: without providesIntermediateUpdate the FMU never calls intermediateUpdate;
    // a request for intermediate variables is then moot, so it is ignored (as the Reference
    // FMUs do) with a warning rather than refused.
    let notice = (nRequiredIntermediateVariables != 0).then(|| {
        format!(
            "{nRequiredIntermediateVariables} intermediate variables were requested; this FMU declares providesIntermediateUpdate = false, so intermediateUpdate is never called and the request is ignored"
        )
    });
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            (problem, notice),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3PreemptionCallback,
    _unlockPreemption: fmi3PreemptionCallback,
) -> fmi3Instance {
    guarded(std::ptr::null_mut(), || {
        // SAFETY: NULL or a NUL-terminated string.
        let name = unsafe { text(instanceName, "instanceName") }.ok().flatten();
        let logger = Logger::new(
            Callback::Fmi3 {
                log_message: logMessage,
                environment: instanceEnvironment,
            },
            name.as_deref().unwrap_or("?"),
            loggingOn,
        );
        logger.log(Status::Error, Category::StatusError, "fmi3InstantiateScheduledExecution: Scheduled Execution is not declared by this FMU (only Model Exchange and Co-Simulation)");
        std::ptr::null_mut()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    unsafe { common::free_instance(instance, "fmi3FreeInstance") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> Status {
    unsafe { common::set_debug_logging(instance, "fmi3SetDebugLogging", loggingOn, nCategories, categories) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3EnterInitializationMode",
            Some(Op::EnterInitializationMode),
            |inst| {
                inst.setup_experiment(
                    startTime,
                    stopTimeDefined.then_some(stopTime),
                    toleranceDefined.then_some(tolerance),
                )?;
                inst.enter(Mode::InitializationMode);
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> Status {
    unsafe { common::exit_initialization(instance, "fmi3ExitInitializationMode") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> Status {
    unsafe { common::enter_event_mode(instance, "fmi3EnterEventMode") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> Status {
    unsafe { common::enter(instance, "fmi3Terminate", Op::Terminate, Mode::Terminated) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> Status {
    unsafe { common::reset(instance, "fmi3Reset") }
}

/// FMI 3 getters and setters carry nValues; for scalars it must equal nValueReferences.
fn check_n_values(n_vr: usize, n_values: usize) -> Result<(), String> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(format!(
            "nValues = {n_values}, but nValueReferences = {n_vr}: every variable of this FMU is a scalar"
        ))
    }
}

macro_rules! typed_access {
    ($get:ident, $set:ident, $ty:ty, $tag:expr, $to_c:expr, $from_c:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            nValues: usize,
        ) -> Status {
            unsafe {
                with_instance(instance, stringify!($get), Some(Op::Get), |inst| {
                    check_n_values(nvr, nValues)?;
                    get_values(inst, vr, nvr, values, $tag, $to_c)
                })
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            nValues: usize,
        ) -> Status {
            unsafe {
                with_instance(instance, stringify!($set), Some(Op::Set), |inst| {
                    check_n_values(nvr, nValues)?;
                    set_values(inst, vr, nvr, values, $tag, $from_c)
                })
            }
        }
    };
}

typed_access!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    fmi3Float64,
    TypeTag::Float64,
    shim::real,
    Value::Real
);
typed_access!(
    fmi3GetInt32,
    fmi3SetInt32,
    fmi3Int32,
    TypeTag::Int32,
    shim::integer,
    Value::Integer
);
// Booleans cross as bytes: reading a C `bool` the importer filled with another bit pattern
// would be undefined behaviour in Rust.
typed_access!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    u8,
    TypeTag::Boolean,
    |v| u8::from(shim::boolean(v)),
    |b: u8| Value::Boolean(b != 0)
);

/// Types no variable of ours has: any value reference is the wrong type.
macro_rules! absent_type {
    ($get:ident, $set:ident, $ty:ty, $name:literal) => {
        typed_access!(
            $get,
            $set,
            $ty,
            TypeTag::Other($name),
            |_| <$ty>::default(),
            |_| Value::Real(0.0)
        );
    };
}

absent_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
absent_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
absent_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
absent_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
absent_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
absent_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
absent_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
absent_type!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3GetString", Some(Op::Get), |inst| {
            check_n_values(nvr, nValues)?;
            get_strings(inst, vr, nvr, values)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    nValues: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3SetString", Some(Op::Set), |inst| {
            check_n_values(nvr, nValues)?;
            set_strings(inst, vr, nvr, values)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    nValues: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3GetBinary", Some(Op::Get), |inst| {
            check_n_values(nvr, nValues)?;
            inst.indices(slice(vr, nvr, "vr")?, TypeTag::Other("Binary"))?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    nValues: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3SetBinary", Some(Op::Set), |inst| {
            check_n_values(nvr, nValues)?;
            inst.indices(slice(vr, nvr, "vr")?, TypeTag::Other("Binary"))?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *mut fmi3Clock,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3GetClock", Some(Op::Get), |inst| {
            inst.indices(slice(vr, nvr, "vr")?, TypeTag::Other("Clock"))?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *const fmi3Clock,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3SetClock", Some(Op::Set), |inst| {
            inst.indices(slice(vr, nvr, "vr")?, TypeTag::Other("Clock"))?;
            Ok(Status::OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    vr: fmi3ValueReference,
    nDependencies: *mut usize,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3GetNumberOfVariableDependencies",
            Some(Op::VariableDependencies),
            |inst| {
                let n = inst.dependencies(vr)?.len();
                *out(nDependencies, "nDependencies")? = n;
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3GetVariableDependencies",
            Some(Op::VariableDependencies),
            |inst| {
                let knowns = inst.dependencies(dependent)?;
                if knowns.len() != nDependencies {
                    return Err(format!(
                        "nDependencies = {nDependencies}, but {} has {} (ask fmi3GetNumberOfVariableDependencies)",
                        inst.info.variables[dependent as usize].name,
                        knowns.len()
                    ));
                }
                let element_dependent =
                    slice_mut(elementIndicesOfDependent, nDependencies, "elementIndicesOfDependent")?;
                let independent = slice_mut(independents, nDependencies, "independents")?;
                let element_independent = slice_mut(
                    elementIndicesOfIndependents,
                    nDependencies,
                    "elementIndicesOfIndependents",
                )?;
                let kinds = slice_mut(dependencyKinds, nDependencies, "dependencyKinds")?;
                const DEPENDENT: fmi3DependencyKind = 4;
                for (i, &k) in knowns.iter().enumerate() {
                    element_dependent[i] = 0;
                    independent[i] = k as fmi3ValueReference;
                    element_independent[i] = 0;
                    kinds[i] = DEPENDENT;
                }
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Status {
    unsafe {
        with_instance(instance, "fmi3GetFMUState", Some(Op::FmuState), |inst| {
            states::get(inst, FMUState)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> Status {
    unsafe {
        with_instance(instance, "fmi3SetFMUState", Some(Op::FmuState), |inst| {
            states::set(inst, FMUState)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> Status {
    unsafe {
        with_instance(instance, "fmi3FreeFMUState", Some(Op::FmuState), |inst| {
            states::free(inst, FMUState)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3SerializedFMUStateSize", Some(Op::FmuState), |inst| {
            states::size(inst, FMUState, size)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3SerializeFMUState", Some(Op::FmuState), |inst| {
            states::serialize(inst, FMUState, serializedState, size)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3DeserializeFMUState", Some(Op::FmuState), |inst| {
            states::deserialize(inst, serializedState, size, FMUState)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> Status {
    unsafe {
        common::derivative(
            instance,
            "fmi3GetDirectionalDerivative",
            Derivative::Directional,
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed),
            (sensitivity, nSensitivity),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> Status {
    unsafe {
        common::derivative(
            instance,
            "fmi3GetAdjointDerivative",
            Derivative::Adjoint,
            (unknowns, nUnknowns),
            (knowns, nKnowns),
            (seed, nSeed),
            (sensitivity, nSensitivity),
        )
    }
}

fn no_configuration() -> String {
    "this FMU has no structural parameters, so there is no configuration mode".to_owned()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3EnterConfigurationMode",
            None,
            |_| Err(no_configuration()),
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> Status {
    unsafe { with_instance(instance, "fmi3ExitConfigurationMode", None, |_| Err(no_configuration())) }
}

fn no_clocks(function: &str) -> String {
    format!("{function}: this FMU has no clocks")
}

macro_rules! clock_function {
    ($name:ident ( $($arg:ident : $ty:ty),* )) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> Status {
            $(let _ = $arg;)*
            unsafe { with_instance(instance, stringify!($name), None, |_| Err(no_clocks(stringify!($name)))) }
        }
    };
}

clock_function!(fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier));
clock_function!(fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier));
clock_function!(fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64));
clock_function!(fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64));
clock_function!(fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64));
clock_function!(fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));
clock_function!(fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64));
clock_function!(fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64));

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> Status {
    unsafe {
        with_instance(instance, "fmi3EvaluateDiscreteStates", None, |_| {
            Err("providesEvaluateDiscreteStates is false".to_owned())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3UpdateDiscreteStates",
            Some(Op::UpdateDiscreteStates),
            |inst| {
                let flags = [
                    discreteStatesNeedUpdate,
                    terminateSimulation,
                    nominalsOfContinuousStatesChanged,
                    valuesOfContinuousStatesChanged,
                ];
                let names = [
                    "discreteStatesNeedUpdate",
                    "terminateSimulation",
                    "nominalsOfContinuousStatesChanged",
                    "valuesOfContinuousStatesChanged",
                ];
                let defined = out(nextEventTimeDefined as *mut u8, "nextEventTimeDefined")?;
                let time = out(nextEventTime, "nextEventTime")?;
                let mut slots = Vec::with_capacity(flags.len());
                for (flag, name) in flags.into_iter().zip(names) {
                    slots.push(out(flag as *mut u8, name)?);
                }
                for slot in &mut slots {
                    **slot = 0;
                }
                let (status, states_changed) = inst.update_discrete_states();
                if let Some(values_changed) = slots.get_mut(3) {
                    **values_changed = u8::from(states_changed);
                }
                let next = inst.next_event_time();
                *defined = u8::from(next.is_some());
                *time = next.unwrap_or(0.0);
                Ok(status)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> Status {
    unsafe {
        common::enter(
            instance,
            "fmi3EnterContinuousTimeMode",
            Op::EnterContinuousTimeMode,
            Mode::ContinuousTimeMode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> Status {
    unsafe {
        common::completed_integrator_step(
            instance,
            "fmi3CompletedIntegratorStep",
            enterEventMode as *mut u8,
            terminateSimulation as *mut u8,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> Status {
    unsafe { common::set_time(instance, "fmi3SetTime", time) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> Status {
    unsafe { common::set_continuous_states(instance, "fmi3SetContinuousStates", continuousStates, nContinuousStates) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> Status {
    unsafe {
        common::read_states(
            instance,
            "fmi3GetContinuousStateDerivatives",
            StateVector::Derivatives,
            derivatives,
            nContinuousStates,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> Status {
    unsafe { common::get_event_indicators(instance, "fmi3GetEventIndicators", eventIndicators, nEventIndicators) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> Status {
    unsafe {
        common::read_states(
            instance,
            "fmi3GetContinuousStates",
            StateVector::Values,
            continuousStates,
            nContinuousStates,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> Status {
    unsafe {
        common::read_states(
            instance,
            "fmi3GetNominalsOfContinuousStates",
            StateVector::Nominals,
            nominals,
            nContinuousStates,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3GetNumberOfEventIndicators",
            Some(Op::CountStates),
            |inst| {
                *out(nEventIndicators, "nEventIndicators")? = inst.event_indicator_count();
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> Status {
    unsafe {
        with_instance(
            instance,
            "fmi3GetNumberOfContinuousStates",
            Some(Op::CountStates),
            |inst| {
                *out(nContinuousStates, "nContinuousStates")? = inst.state_count();
                Ok(Status::OK)
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> Status {
    unsafe {
        with_instance(instance, "fmi3EnterStepMode", None, |_| {
            Err("illegal call sequence: this FMU has no event mode in Co-Simulation (hasEventMode = false), so it is always in step mode after initialization".to_owned())
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3GetOutputDerivatives", Some(Op::DoStep), |_| {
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
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentCommunicationPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3DoStep", Some(Op::DoStep), |inst| {
            let event = out(eventHandlingNeeded as *mut u8, "eventHandlingNeeded")?;
            let terminate = out(terminateSimulation as *mut u8, "terminateSimulation")?;
            let early = out(earlyReturn as *mut u8, "earlyReturn")?;
            let last = out(lastSuccessfulTime, "lastSuccessfulTime")?;
            let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
            *event = 0;
            *terminate = 0;
            *early = 0;
            *last = inst.store.time();
            result
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> Status {
    unsafe {
        with_instance(instance, "fmi3ActivateModelPartition", None, |_| {
            Err("Scheduled Execution is not declared by this FMU".to_owned())
        })
    }
}
