//! The Quadrotor's ground contact through the exported FMI 3 functions: with the rotors
//! stopped it rests on z = 0 for 10 s (|z| <= 1e-6 m; it is exactly 0), takes off when
//! commanded above hover, and lands again, in Co-Simulation and in Model Exchange (an explicit
//! Euler driver that handles the state events as an importer does).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use common::Fmu3;
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;
use quadfmu::physics::airframe::Airframe;

const ROTORS: [&str; 4] = [
    "rotor_speed_cmd_1",
    "rotor_speed_cmd_2",
    "rotor_speed_cmd_3",
    "rotor_speed_cmd_4",
];

fn hover() -> f64 {
    Airframe::IRIS.hover_speed(9.80665)
}

fn command(fmu: &Fmu3, speed: f64) {
    for name in ROTORS {
        assert_eq!(fmu.set(name, speed), Status::OK);
    }
}

fn on_ground(fmu: &Fmu3) -> bool {
    let vr = common::vr("on_ground");
    let mut value = 0u8;
    assert_eq!(unsafe { fmi3GetBoolean(fmu.handle, &vr, 1, &mut value, 1) }, Status::OK);
    value != 0
}

/// A Quadrotor on the ground (z = 0) with the rotors stopped.
fn parked(co_simulation: bool) -> Fmu3 {
    let fmu = Fmu3::new(co_simulation);
    assert_eq!(fmu.set("z", 0.0), Status::OK);
    for i in 1..=4 {
        assert_eq!(fmu.set(&format!("rotor_speed_{i}"), 0.0), Status::OK);
    }
    command(&fmu, 0.0);
    fmu.initialize();
    fmu
}

/// The flight of the tests: 10 s parked, 2 s at 1.1 x hover (up to about 8 m), then 0.9 x
/// hover until 25 s (down again by about 17 s).
fn schedule(t: f64) -> f64 {
    if t < 10.0 {
        0.0
    } else if t < 12.0 {
        1.1 * hover()
    } else {
        0.9 * hover()
    }
}

/// What a flight showed: the largest |z| while parked, the top height, and the final state.
#[derive(Debug)]
struct Flight {
    parked_max_z: f64,
    top: f64,
    final_z: f64,
    final_on_ground: bool,
    landed_at: Option<f64>,
}

#[test]
fn co_simulation_rests_takes_off_and_lands() {
    let fmu = parked(true);
    assert!(
        on_ground(&fmu),
        "a vehicle started at z = 0 with the rotors stopped rests"
    );
    let h = 0.01;
    let mut flight = Flight::new();
    for k in 0..2500 {
        let t = k as f64 * h;
        command(&fmu, schedule(t));
        assert_eq!(fmu.step(t, h), Status::OK);
        flight.record(&fmu, t + h);
    }
    println!("{flight:?}");
    check(&flight);
}

impl Flight {
    fn new() -> Self {
        Self {
            parked_max_z: 0.0,
            top: 0.0,
            final_z: f64::NAN,
            final_on_ground: false,
            landed_at: None,
        }
    }

    /// Records the instance's height and contact at the end of a step to `t`.
    fn record(&mut self, fmu: &Fmu3, t: f64) {
        let z = fmu.get("z");
        if t <= 10.0 {
            self.parked_max_z = self.parked_max_z.max(z.abs());
        }
        self.top = self.top.max(z);
        if t > 12.0 && self.landed_at.is_none() && on_ground(fmu) {
            self.landed_at = Some(t);
        }
        self.final_z = z;
        self.final_on_ground = on_ground(fmu);
    }
}

fn check(flight: &Flight) {
    assert!(flight.parked_max_z <= 1e-6, "{flight:?}");
    assert!(flight.top > 0.5, "took off: {flight:?}");
    assert!(flight.landed_at.is_some() && flight.final_on_ground, "{flight:?}");
    assert_eq!(flight.final_z, 0.0, "rests on the ground after landing: {flight:?}");
}

/// An explicit-Euler Model Exchange importer: event indicators checked after every step,
/// event mode on a sign change, the states re-read when the FMU says they changed.
#[test]
fn model_exchange_rests_takes_off_and_lands_through_state_events() {
    let fmu = parked(false);
    let n = quadfmu::fmus::by_identifier("Quadrotor").unwrap().states.len();
    let mut nz = 0usize;
    unsafe {
        assert_eq!(fmi3GetNumberOfEventIndicators(fmu.handle, &mut nz), Status::OK);
    }
    assert_eq!(nz, 1);
    let update = |fmu: &Fmu3| -> bool {
        let (mut need, mut terminate, mut nominals, mut values, mut defined, mut next) =
            (false, false, false, false, false, 0.0);
        let status = unsafe {
            fmi3UpdateDiscreteStates(
                fmu.handle,
                &mut need,
                &mut terminate,
                &mut nominals,
                &mut values,
                &mut defined,
                &mut next,
            )
        };
        assert_eq!(status, Status::OK);
        values
    };
    update(&fmu);
    unsafe { assert_eq!(fmi3EnterContinuousTimeMode(fmu.handle), Status::OK) };
    let (mut x, mut dx, mut z, mut z_before) = (vec![0.0; n], vec![0.0; n], [0.0], [0.0]);
    let h = 1e-3;
    let mut flight = Flight::new();
    let mut changes = 0;
    unsafe {
        fmi3GetContinuousStates(fmu.handle, x.as_mut_ptr(), n);
        fmi3GetEventIndicators(fmu.handle, z_before.as_mut_ptr(), 1);
        for k in 0..25_000 {
            let t = k as f64 * h;
            command(&fmu, schedule(t));
            fmi3GetContinuousStateDerivatives(fmu.handle, dx.as_mut_ptr(), n);
            for i in 0..n {
                x[i] += h * dx[i];
            }
            assert_eq!(fmi3SetTime(fmu.handle, t + h), Status::OK);
            assert_eq!(fmi3SetContinuousStates(fmu.handle, x.as_ptr(), n), Status::OK);
            fmi3GetEventIndicators(fmu.handle, z.as_mut_ptr(), 1);
            if (z[0] > 0.0) != (z_before[0] > 0.0) {
                assert_eq!(fmi3EnterEventMode(fmu.handle), Status::OK);
                if update(&fmu) {
                    changes += 1;
                    fmi3GetContinuousStates(fmu.handle, x.as_mut_ptr(), n);
                }
                assert_eq!(fmi3EnterContinuousTimeMode(fmu.handle), Status::OK);
                fmi3GetEventIndicators(fmu.handle, z.as_mut_ptr(), 1);
            }
            z_before = z;
            flight.record(&fmu, t + h);
        }
    }
    println!("{flight:?}, {changes} events changed the states");
    check(&flight);
    assert_eq!(changes, 1, "the touchdown resets the states once");
}

#[test]
fn without_ground_contact_the_vehicle_falls_through() {
    let fmu = Fmu3::new(true);
    let vr = common::vr("ground_contact");
    let off = 0u8;
    assert_eq!(unsafe { fmi3SetBoolean(fmu.handle, &vr, 1, &off, 1) }, Status::OK);
    assert_eq!(fmu.set("z", 0.0), Status::OK);
    for i in 1..=4 {
        assert_eq!(fmu.set(&format!("rotor_speed_{i}"), 0.0), Status::OK);
    }
    command(&fmu, 0.0);
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 1.0), Status::OK);
    assert!(fmu.get("z") < -4.0, "{}", fmu.get("z"));
}
