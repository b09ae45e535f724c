//! The PersonFollowing FMU's closed-loop outputs pinned bit for bit: the values below were
//! taken from the FMU as it was before the composite engine moved into the model layer and
//! the fan-out into the wiring file (issue 17), by this same test. Any change in the exchange,
//! the stepping or the parameters the units get shows here as changed bits.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Fmu3, Value};
use quadfmu::fmi::types::Status;

const OUTPUTS: [&str; 8] = [
    "x",
    "y",
    "z",
    "follow_error",
    "min_clearance",
    "barrier",
    "setpoint_x",
    "person_x",
];

/// Runs PersonFollowing on `scene` with `settings` in steps of 10 ms and returns the bits of
/// [`OUTPUTS`] at each of `times` (seconds, multiples of 10 ms).
fn run(scene: &'static str, settings: &[(&str, Value)], times: &[f64]) -> Vec<Vec<u64>> {
    let fmu = Fmu3::of("PersonFollowing", true);
    assert_eq!(fmu.set_value("scene", &Value::Text(scene)), Status::OK);
    for (name, value) in settings {
        assert_eq!(fmu.set_value(name, value), Status::OK, "{name}");
    }
    fmu.initialize();
    let h = 0.01;
    let mut out = Vec::new();
    let mut k = 0usize;
    for &stop in times {
        while (k as f64) * h < stop - 1e-9 {
            assert_eq!(fmu.step(k as f64 * h, h), Status::OK, "{:?}", fmu.errors());
            k += 1;
        }
        out.push(OUTPUTS.iter().map(|n| fmu.get(n).to_bits()).collect());
    }
    out
}

fn check(label: &str, got: &[Vec<u64>], pinned: &[[u64; 8]]) {
    let text = |rows: &[Vec<u64>]| {
        rows.iter()
            .map(|r| r.iter().map(|b| format!("{b:#018x}")).collect::<Vec<_>>().join(", "))
            .collect::<Vec<_>>()
            .join("],\n [")
    };
    let pinned: Vec<Vec<u64>> = pinned.iter().map(|r| r.to_vec()).collect();
    assert_eq!(got, pinned.as_slice(), "{label}: got\n [{}]", text(got));
}

#[test]
fn the_default_loop_in_the_dense_forest_keeps_its_bits() {
    let got = run("forest-dense", &[], &[2.0, 12.0]);
    check("forest-dense", &got, &FOREST_DENSE);
}

#[test]
fn the_rigid_setpoint_with_noise_and_another_walk_keeps_its_bits() {
    // every kind of parameter the wiring hands down: a String, Integers, Reals
    let settings = [
        ("setpoint_mode", Value::Text("behind")),
        ("range_noise_std", Value::Real(0.02)),
        ("dropout_probability", Value::Real(0.05)),
        ("noise_seed", Value::Int(7)),
        ("person_seed", Value::Int(11)),
        ("follow_dist", Value::Real(1.0)),
        ("yaw_scan", Value::Real(0.0)),
        ("cbf_rate", Value::Real(3.0)),
    ];
    let got = run("forest-sparse", &settings, &[8.0]);
    check("rigid setpoint", &got, &RIGID_SETPOINT);
}

/// At 2 s and 12 s.
const FOREST_DENSE: [[u64; 8]; 2] = [
    [
        0xc02ed77f122f21db,
        0x3fac3714efca1574,
        0x3ff7ff7d0b3866be,
        0x3fcc861952b151b0,
        0x400037d634834baa,
        0x4003b8f6f08df66c,
        0xc02e6394e02c5357,
        0xc02c0e179f225f4a,
    ],
    [
        0xc016c47b1cd143e9,
        0x3fdbaa65f23b25ca,
        0x3ff80010467c17cf,
        0x3fd2c341c64373f8,
        0x3fc0546d77eb3cfc,
        0x3fb4365b3e2e19d8,
        0xc01597011e2d7656,
        0xc010cccd7f1c8824,
    ],
];

/// At 8 s.
const RIGID_SETPOINT: [[u64; 8]; 1] = [[
    0xc0222601d53e8835,
    0xbdc2a72fb560b48a,
    0x3ff7fffd0e22be9c,
    0x3fb300ea9f441a80,
    0x3fdb7b98b9885256,
    0x3fe0223664ca057e,
    0xc022000000000000,
    0xc020000000000000,
]];
