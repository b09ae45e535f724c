//! An FMU state blob that was edited and resealed (a valid checksum over changed bytes) is
//! refused with a named reason and changes nothing, unless it describes a state the instance
//! could be in: then it restores exactly to what the legal calls give (a replay checks it).
//! Every field of the format is edited: the header (version, token, interface, mode, last
//! step time, count), every variable's type tag, every value a setter guards (pushed out of
//! its range), and the discrete counters and times of the models that have them.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::panic_in_result_fn,
    clippy::unreachable,
    unsafe_code
)]

mod common;

use common::Fmu3;
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::{Status, fmi3FMUState};
use quadfmu::fmus::by_identifier;
use quadfmu::model::{Kind, checksum};

fn serialize(fmu: &Fmu3) -> Vec<u8> {
    unsafe {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(fmu.handle, &mut state), Status::OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(fmu.handle, state, &mut size), Status::OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(fmu.handle, state, bytes.as_mut_ptr(), size),
            Status::OK
        );
        assert_eq!(fmi3FreeFMUState(fmu.handle, &mut state), Status::OK);
        bytes
    }
}

/// Deserializes and sets `bytes`; Err(the logged reason) when refused.
fn restore(fmu: &Fmu3, bytes: &[u8]) -> Result<(), String> {
    let before = fmu.errors().len();
    unsafe {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        let status = fmi3DeserializeFMUState(fmu.handle, bytes.as_ptr(), bytes.len(), &mut state);
        if status != Status::OK {
            return Err(fmu.errors()[before..].join(" | "));
        }
        let set = fmi3SetFMUState(fmu.handle, state);
        assert_eq!(fmi3FreeFMUState(fmu.handle, &mut state), Status::OK);
        if set != Status::OK {
            return Err(fmu.errors()[before..].join(" | "));
        }
    }
    Ok(())
}

/// The body with its checksum recomputed.
fn reseal(mut body: Vec<u8>) -> Vec<u8> {
    body.truncate(body.len() - 8);
    let sum = checksum(&body);
    body.extend_from_slice(&sum.to_le_bytes());
    body
}

/// Byte offsets of the header fields and of each variable's tag.
struct Layout {
    version: usize,
    token: usize,
    interface: usize,
    mode: usize,
    last_step: usize,
    count: usize,
    tags: Vec<usize>,
}

fn layout(bytes: &[u8]) -> Layout {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let token_len = u32_at(12);
    let interface = 16 + token_len;
    let count = interface + 10;
    let mut at = count + 4;
    let mut tags = Vec::new();
    for _ in 0..u32_at(count) {
        tags.push(at);
        at += 1 + match bytes[at] {
            0 => 8,
            1 => 4,
            2 => 1,
            _ => 4 + u32_at(at + 1),
        };
    }
    Layout {
        version: 8,
        token: 16,
        interface,
        mode: interface + 1,
        last_step: interface + 2,
        count,
        tags,
    }
}

fn edited(bytes: &[u8], at: usize, new: &[u8]) -> Vec<u8> {
    let mut copy = bytes.to_vec();
    copy[at..at + new.len()].copy_from_slice(new);
    reseal(copy)
}

/// An instance of `model` stepped to t = 0.2 s in Co-Simulation.
fn stepped(model: &'static str) -> Fmu3 {
    let fmu = Fmu3::of(model, true);
    fmu.initialize();
    let h = 0.02;
    for k in 0..10 {
        assert_eq!(fmu.step(k as f64 * h, h), Status::OK);
    }
    fmu
}

#[test]
fn every_edited_and_resealed_field_is_refused_or_replays() {
    let mut refused = 0;
    for info in quadfmu::fmus::registry().iter().filter(|m| m.serializable) {
        let fmu = stepped(info.identifier);
        let good = serialize(&fmu);
        let at = layout(&good);
        let mut must_refuse: Vec<(String, Vec<u8>)> = vec![
            ("format version".into(), edited(&good, at.version, &2u32.to_le_bytes())),
            ("token".into(), edited(&good, at.token, b"x")),
            ("interface".into(), edited(&good, at.interface, &[0])),
            (
                "last step time".into(),
                edited(&good, at.last_step, &1e9f64.to_le_bytes()),
            ),
            ("count".into(), edited(&good, at.count, &1u32.to_le_bytes())),
        ];
        // modes a CS instance is never in (ME's two, the FMI 2 error mode, unknown codes)
        for code in [2u8, 3, 6, 7, 255] {
            must_refuse.push((format!("mode code {code}"), edited(&good, at.mode, &[code])));
        }
        let variables = &by_identifier(info.identifier).unwrap().variables;
        for (i, v) in variables.iter().enumerate() {
            let tag = good[at.tags[i]];
            must_refuse.push((format!("{} tag", v.name), edited(&good, at.tags[i], &[(tag + 1) % 4])));
            let value = at.tags[i] + 1;
            match &v.kind {
                Kind::Real { min: Some(min), .. } if v.causality != quadfmu::model::Causality::Output => {
                    let below = if *min > -1e300 { min - 1.0 - min.abs() } else { f64::NAN };
                    must_refuse.push((
                        format!("{} below min", v.name),
                        edited(&good, value, &below.to_le_bytes()),
                    ));
                }
                Kind::Real { max: Some(max), .. } if v.causality != quadfmu::model::Causality::Output => {
                    let above = max + 1.0 + max.abs();
                    must_refuse.push((
                        format!("{} above max", v.name),
                        edited(&good, value, &above.to_le_bytes()),
                    ));
                }
                Kind::Integer { min: Some(min), .. } if *min > i32::MIN => {
                    must_refuse.push((
                        format!("{} below min", v.name),
                        edited(&good, value, &(min - 1).to_le_bytes()),
                    ));
                }
                _ => {}
            }
            let discrete = [
                ("memory_count", 129i32),
                ("memory_count", -1),
                ("trail_head", 128),
                ("trail_count", 129),
            ];
            for (name, n) in discrete.iter().filter(|(name, _)| *name == v.name) {
                must_refuse.push((format!("{name} = {n}"), edited(&good, value, &n.to_le_bytes())));
            }
            let future = ["update_time", "walk_start", "held_sample"];
            if future.contains(&v.name.as_ref()) {
                must_refuse.push((
                    format!("{} in the future", v.name),
                    edited(&good, value, &1e6f64.to_le_bytes()),
                ));
            }
            if v.name == "rho" {
                must_refuse.push(("rho = 0.5".into(), edited(&good, value, &0.5f64.to_le_bytes())));
            }
        }
        if info.identifier == "FollowController" {
            // one live remembered point, seen in the future
            let count = variables.iter().position(|v| v.name == "memory_count").unwrap();
            let seen = variables.iter().position(|v| v.name == "memory_1_seen").unwrap();
            let mut blob = good.clone();
            blob[at.tags[count] + 1..at.tags[count] + 5].copy_from_slice(&1i32.to_le_bytes());
            blob[at.tags[seen] + 1..at.tags[seen] + 9].copy_from_slice(&1e6f64.to_le_bytes());
            must_refuse.push(("memory_1_seen in the future".into(), reseal(blob)));
        }
        if info.identifier == "Quadrotor" {
            // on the ground while in the air (stepped from 1.5 m, flying)
            let on_ground = variables.iter().position(|v| v.name == "on_ground").unwrap();
            let blob = edited(&good, at.tags[on_ground] + 1, &[1]);
            let reason = restore(&fmu, &blob).unwrap_err();
            assert!(reason.contains("on_ground is set"), "{reason}");
            restore(&fmu, &good).unwrap();
            must_refuse.push(("on_ground while in the air".into(), blob));
        }
        for (what, blob) in &must_refuse {
            let before = serialize(&fmu);
            let reason = restore(&fmu, blob)
                .err()
                .unwrap_or_else(|| panic!("{}: {what} was accepted", info.identifier));
            assert!(!reason.is_empty(), "{}: {what}: no reason logged", info.identifier);
            assert_eq!(
                serialize(&fmu),
                before,
                "{}: {what}: a refusal changed the instance",
                info.identifier
            );
            refused += 1;
        }
        // the unedited blob still restores, byte for byte, after all those refusals
        restore(&fmu, &good).unwrap();
        assert_eq!(
            serialize(&fmu),
            good,
            "{}: a round trip changed the state",
            info.identifier
        );
    }
    // Model Exchange: never in step mode, and (FMI 3) never in an error mode
    let me = Fmu3::of("Quadrotor", false);
    let good = serialize(&me);
    let at = layout(&good);
    for code in [4u8, 6] {
        let reason = restore(&me, &edited(&good, at.mode, &[code])).unwrap_err();
        assert!(reason.contains("never in"), "{reason}");
        refused += 1;
    }
    println!("{refused} edited blobs refused");
    assert!(refused > 100, "{refused} edits refused");
}

/// A blob taken before initialization whose parameters were edited to other admissible values
/// restores to exactly the state that setting those values gives.
#[test]
fn an_admissible_edit_before_initialization_replays_through_the_setters() {
    let trackers = common::models().into_iter().filter(|m| m.ends_with("Tracker"));
    for model in ["Quadrotor", "FollowController", "ProximitySensors"]
        .into_iter()
        .chain(trackers)
    {
        let fmu = Fmu3::of(model, true);
        let good = serialize(&fmu);
        let at = layout(&good);
        let variables = &by_identifier(model).unwrap().variables;
        let (index, v) = variables
            .iter()
            .enumerate()
            .find(|(_, v)| {
                v.causality == quadfmu::model::Causality::Parameter
                    && matches!(v.kind, Kind::Real { min: Some(m), max: Some(x), .. } if m < x)
            })
            .unwrap();
        let Kind::Real {
            min: Some(min),
            max: Some(max),
            ..
        } = v.kind
        else {
            unreachable!()
        };
        let value = 0.5 * (min + max.min(min + 10.0));
        let blob = edited(&good, at.tags[index] + 1, &value.to_le_bytes());
        restore(&fmu, &blob).unwrap();
        let replay = Fmu3::of(model, true);
        assert_eq!(replay.set(&v.name, value), Status::OK);
        assert_eq!(serialize(&fmu), serialize(&replay), "{model}: {}", v.name);
    }
}
