//! What a master reads in Initialization Mode is the truth: the initial values the FMU starts
//! from (its initialization computed from the values set so far: a sensor's ranges with its
//! scene loaded, a navigator's reference seeded from the vehicle), and the declared
//! InitialUnknowns dependencies hold for them. Every FMU of the registry, FMI 3 and FMI 2,
//! every interface it declares.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use quadfmu::fmi::instance::{Instance, TypeTag};
use quadfmu::fmi::types::{Interface, Version};
use quadfmu::fmus::registry;
use quadfmu::model::{Causality, Kind, ModelInfo, Value, is_initial_known};

fn initializing(info: &'static ModelInfo, version: Version, interface: Interface) -> Instance {
    common::initializing(info, version, interface, "init")
}

/// The interfaces `info` declares.
fn interfaces(info: &ModelInfo) -> Vec<Interface> {
    let mut all = vec![Interface::CoSimulation];
    if info.model_exchange {
        all.push(Interface::ModelExchange);
    }
    all
}

/// The Float64, Int32 and Boolean variables a read returns that are not knowns of the
/// initial problem: the outputs, the calculated locals and the discrete states.
fn calculated(info: &ModelInfo) -> Vec<u32> {
    (1..info.variables.len())
        .filter(|&k| {
            let v = &info.variables[k];
            !matches!(v.kind, Kind::String { .. }) && !is_initial_known(v)
        })
        .map(|k| k as u32)
        .collect()
}

/// Every Float64, Int32 and Boolean variable but the time.
fn every_value(info: &ModelInfo) -> Vec<u32> {
    (1..info.variables.len())
        .filter(|&k| !matches!(info.variables[k].kind, Kind::String { .. }))
        .map(|k| k as u32)
        .collect()
}

/// The values of `vrs` (Float64, Int32 or Boolean variables) as bits, or the read's error.
fn try_read(inst: &mut Instance, vrs: &[u32]) -> Result<Vec<u64>, String> {
    let info = inst.info;
    let mut out = vec![0; vrs.len()];
    for (tag, of_type) in [
        (
            TypeTag::Float64,
            (|k: &Kind| matches!(k, Kind::Real { .. })) as fn(&Kind) -> bool,
        ),
        (TypeTag::Int32, |k| matches!(k, Kind::Integer { .. })),
        (TypeTag::Boolean, |k| matches!(k, Kind::Boolean { .. })),
    ] {
        let slots: Vec<usize> = (0..vrs.len())
            .filter(|&j| of_type(&info.variables[vrs[j] as usize].kind))
            .collect();
        let these: Vec<u32> = slots.iter().map(|&j| vrs[j]).collect();
        inst.get(&these, tag, |i, v| {
            out[slots[i]] = match v {
                Value::Real(x) => x.to_bits(),
                Value::Integer(n) => n as u64,
                Value::Boolean(b) => b as u64,
                Value::String(_) => 0,
            }
        })?;
    }
    Ok(out)
}

fn read(inst: &mut Instance, vrs: &[u32]) -> Vec<u64> {
    try_read(inst, vrs).unwrap_or_else(|e| panic!("{}: {e}", inst.info.identifier))
}

#[test]
fn the_values_read_in_initialization_mode_are_those_the_first_step_starts_from() {
    for info in registry() {
        let outputs = calculated(info);
        for version in [Version::Fmi3, Version::Fmi2] {
            for interface in interfaces(info) {
                let mut inst = initializing(info, version, interface);
                let during = read(&mut inst, &outputs);
                let me = interface == Interface::ModelExchange;
                let vectors =
                    |inst: &mut Instance| me.then(|| (inst.derivatives().unwrap(), inst.event_indicators().unwrap()));
                let vectors_during = vectors(&mut inst);
                inst.exit_initialization().unwrap();
                let after = read(&mut inst, &outputs);
                // Model Exchange's derivative and event-indicator vectors agree too
                assert_eq!(vectors_during, vectors(&mut inst), "{} ({version:?})", info.identifier);
                for (k, &vr) in outputs.iter().enumerate() {
                    assert_eq!(
                        during[k],
                        after[k],
                        "{} ({version:?}, {interface:?}): {} reads {} in Initialization Mode and {} after it",
                        info.identifier,
                        info.variables[vr as usize].name,
                        f64::from_bits(during[k]),
                        f64::from_bits(after[k])
                    );
                }
            }
        }
    }
}

/// Moving one real known of the initial problem (an input, a parameter, an exact start) in
/// Initialization Mode changes only the initial unknowns declared to depend on it: each
/// known by a small and a large step (a large one flips discrete results), at the defaults.
#[test]
fn the_declared_initial_dependencies_hold_in_initialization_mode() {
    for info in registry() {
        let structure = info.structure();
        let unknowns: Vec<u32> = structure.initial_unknowns.iter().map(|d| d.unknown as u32).collect();
        let reals: Vec<usize> = (1..info.variables.len())
            .filter(|&k| {
                let v = &info.variables[k];
                matches!(v.kind, Kind::Real { .. }) && is_initial_known(v) && v.causality != Causality::Independent
            })
            .collect();
        for interface in interfaces(info) {
            let mut inst = initializing(info, Version::Fmi3, interface);
            let base = read(&mut inst, &unknowns);
            let mut checked = 0;
            for &k in &reals {
                let x = inst.store.reals[k];
                for step in [1e-3, -1e-3, 10.0, -10.0] {
                    let moved = x + step * x.abs().max(1.0);
                    if inst
                        .set(&[k as u32], TypeTag::Float64, &[moved], |x| Value::Real(*x))
                        .is_err()
                    {
                        continue; // outside the declared range
                    }
                    // a value the initialization refuses is no dependency (the read says why)
                    if let Ok(now) = try_read(&mut inst, &unknowns) {
                        checked += 1;
                        for (j, d) in structure.initial_unknowns.iter().enumerate() {
                            assert!(
                                now[j] == base[j] || d.knowns.contains(&k),
                                "{}: the initial value of {} moves with {} ({x} -> {moved}), which its InitialUnknown does not list",
                                info.identifier,
                                info.variables[d.unknown].name,
                                info.variables[k].name
                            );
                        }
                    }
                    inst.set(&[k as u32], TypeTag::Float64, &[x], |x| Value::Real(*x))
                        .unwrap();
                }
            }
            assert!(checked > 0, "{}: no known could be moved", info.identifier);
        }
    }
}

/// The instance after exitInitializationMode, every value as bits (or its refusal).
fn exited(mut inst: Instance) -> Result<Vec<u64>, String> {
    inst.exit_initialization()?;
    let all = every_value(inst.info);
    Ok(read(&mut inst, &all))
}

/// Reading in Initialization Mode changes nothing the FMU starts from: an instance read
/// there after every change ends initialization exactly as one never read. Every known is
/// moved in turn (the values it passes through differ from the final ones), and the
/// Quadrotor passes through a start on the ground (its initialization lands it there).
#[test]
fn reading_in_initialization_mode_changes_nothing_the_fmu_starts_from() {
    for info in registry() {
        let unknowns = calculated(info);
        for interface in interfaces(info) {
            let mut read_on_the_way = initializing(info, Version::Fmi3, interface);
            let mut never_read = initializing(info, Version::Fmi3, interface);
            let _ = try_read(&mut read_on_the_way, &unknowns);
            let knowns: Vec<usize> = (1..info.variables.len())
                .filter(|&k| {
                    let v = &info.variables[k];
                    matches!(v.kind, Kind::Real { .. }) && is_initial_known(v)
                })
                .collect();
            let set = |inst: &mut Instance, k: usize, x: f64| {
                inst.set(&[k as u32], TypeTag::Float64, &[x], |x| Value::Real(*x))
                    .is_ok()
            };
            if info.identifier == "Quadrotor" {
                let z = info.variables.iter().position(|v| v.name == "z").unwrap();
                assert!(set(&mut read_on_the_way, z, 0.0));
                let _ = try_read(&mut read_on_the_way, &unknowns);
            }
            for &k in &knowns {
                let x = read_on_the_way.store.reals[k];
                let moved = x + 1e-3 * x.abs().max(1.0);
                if set(&mut read_on_the_way, k, moved + 1.0) {
                    let _ = try_read(&mut read_on_the_way, &unknowns);
                }
                if set(&mut read_on_the_way, k, moved) {
                    let _ = try_read(&mut read_on_the_way, &unknowns);
                    assert!(set(&mut never_read, k, moved));
                } else {
                    assert!(set(&mut read_on_the_way, k, x));
                }
            }
            assert_eq!(
                exited(read_on_the_way),
                exited(never_read),
                "{} ({interface:?}): reads in Initialization Mode changed how it starts",
                info.identifier
            );
        }
    }
}

/// The Jacobian a master takes in Initialization Mode is the one at the initial values (the
/// Quadrotor's quaternion set to twice its norm is normalized by its initialization): every
/// column of d(derivatives, outputs)/d(states, inputs) of every differentiable FMU equals the
/// one after exitInitializationMode, bit for bit.
#[test]
fn directional_derivatives_in_initialization_mode_are_taken_at_the_initial_values() {
    for info in registry().iter().filter(|m| m.differentiable) {
        let knowns: Vec<u32> = info
            .states
            .iter()
            .map(|&(state, _)| state as u32)
            .chain(info.inputs.iter().map(|&k| k as u32))
            .filter(|&k| matches!(info.variables[k as usize].kind, Kind::Real { .. }))
            .collect();
        let unknowns: Vec<u32> = info
            .states
            .iter()
            .map(|&(_, der)| der as u32)
            .chain(
                (0..info.variables.len())
                    .filter(|&u| {
                        info.variables[u].causality == Causality::Output
                            && matches!(info.variables[u].kind, Kind::Real { .. })
                    })
                    .map(|u| u as u32),
            )
            .collect();
        let jacobian = |inst: &mut Instance| -> Vec<Vec<u64>> {
            (0..knowns.len())
                .map(|j| {
                    let seed = [1.0];
                    inst.directional_derivative(&unknowns, &knowns[j..=j], &seed)
                        .unwrap()
                        .iter()
                        .map(|x| x.to_bits())
                        .collect()
                })
                .collect()
        };
        for interface in interfaces(info) {
            let mut inst = initializing(info, Version::Fmi3, interface);
            if let Some(qw) = info.variables.iter().position(|v| v.name == "qw") {
                inst.set(&[qw as u32], TypeTag::Float64, &[2.0], |x| Value::Real(*x))
                    .unwrap();
            }
            let during = jacobian(&mut inst);
            inst.exit_initialization().unwrap();
            let after = jacobian(&mut inst);
            assert_eq!(during, after, "{} ({interface:?})", info.identifier);
        }
    }
}
