//! A sampled controller in Co-Simulation updates at k * sample_period only: runs with
//! communication steps of 0.5, 1, 2, 3 and 10 ms hold the same states at their common instants
//! (every 30 ms), bit for bit, and the same outputs to the last bits of the time.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use common::Fmu3;
use quadfmu::fmi::types::Status;
use quadfmu::fmus::by_identifier;
use quadfmu::model::{Causality, Kind, Variability};

/// FollowController with the drone off its setpoint, the person walking, and hits on two rays
/// (so the memory, the trail and the filter all work), stepped with `h` to 90 ms; the values at
/// 30, 60 and 90 ms: (states and discrete states exactly, outputs).
fn run(h: f64) -> Vec<(Vec<u64>, Vec<f64>)> {
    let fmu = Fmu3::of("FollowController", true);
    for (name, value) in [
        ("x", -1.0),
        ("y", 0.4),
        ("z", 1.2),
        ("vx", 0.3),
        ("person_x", 0.5),
        ("person_vx", 1.0),
        ("hit_N_x", -1.0),
        ("hit_N_y", 1.6),
        ("hit_N_z", 1.2),
        ("hit_NE_x", 0.1),
        ("hit_NE_y", 1.5),
        ("hit_NE_z", 1.2),
        ("d_min", 1.2),
    ] {
        assert_eq!(fmu.set(name, value), Status::OK, "{name}");
    }
    for flag in ["hit_N", "hit_NE"] {
        let vr = common::vr_of("FollowController", flag);
        let on = 1u8;
        assert_eq!(
            unsafe { quadfmu::fmi::fmi3::fmi3SetBoolean(fmu.handle, &vr, 1, &on, 1) },
            Status::OK
        );
    }
    fmu.initialize();
    let info = by_identifier("FollowController").unwrap();
    let held: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Local && matches!(v.kind, Kind::Real { .. }))
        .filter(|(_, v)| {
            v.variability == Variability::Discrete || v.name.starts_with("memory") || v.name.starts_with("trail")
        })
        .map(|(i, _)| i)
        .chain(info.states.iter().map(|&(s, _)| s))
        .collect();
    let outputs: Vec<&str> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. }))
        .map(|v| v.name.as_ref())
        .collect();
    let steps_per_mark = (0.03 / h).round() as usize;
    let mut t = 0.0;
    let mut marks = Vec::new();
    for _ in 0..3 {
        for _ in 0..steps_per_mark {
            assert_eq!(fmu.step(t, h), Status::OK);
            t += h;
        }
        let names: Vec<&str> = held.iter().map(|&i| info.variables[i].name.as_ref()).collect();
        marks.push((
            names.iter().map(|n| fmu.get(n).to_bits()).collect(),
            outputs.iter().map(|n| fmu.get(n)).collect(),
        ));
    }
    marks
}

#[test]
fn states_change_at_sample_instants_only_whatever_the_communication_step() {
    let reference = run(0.002);
    for h in [0.0005, 0.001, 0.003, 0.01] {
        let other = run(h);
        for (mark, ((states, outputs), (ref_states, ref_outputs))) in other.iter().zip(&reference).enumerate() {
            assert_eq!(states, ref_states, "h = {h}: states at mark {mark}");
            for (k, (a, b)) in outputs.iter().zip(ref_outputs).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                    "h = {h}: output {k} at mark {mark}: {a} vs {b}"
                );
            }
        }
    }
}

/// Far from t = 0 consecutive sample instants k * period stop being distinct doubles: a step
/// there is refused with a reason instead of looping (the sample count is also capped).
#[test]
fn a_step_beyond_the_sample_grid_is_refused() {
    let fmu = Fmu3::of("FollowController", true);
    unsafe {
        assert_eq!(
            quadfmu::fmi::fmi3::fmi3EnterInitializationMode(fmu.handle, false, 0.0, 1e13, false, 0.0),
            Status::OK
        );
        assert_eq!(quadfmu::fmi::fmi3::fmi3ExitInitializationMode(fmu.handle), Status::OK);
    }
    assert_eq!(fmu.step(1e13, 0.002), Status::Error);
    assert!(
        fmu.errors().iter().any(|m| m.contains("beyond the sample grid")),
        "{:?}",
        fmu.errors()
    );
}
