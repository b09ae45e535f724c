//! The NMPC's solve time (issue 19): `cargo bench --bench nmpc`.
//!
//! NmpcController flies seed 003's tilting missions (square and circle: nominal, under
//! d(t) = sin(0.2 t) N and under a constant wrench) against the TiltingQuadrotor, through the
//! FMI 3 C functions in-process (`tests/common/tilting.rs`, the flight of
//! tests/tilting_mission.rs). Every doStep of the
//! controller is timed; a step in which a solve ran (nmpc_solves grew: every 5th step, the
//! 10 ms sample in 2 ms steps) is a solve step. Per flight: the median, 99th percentile and
//! largest solve-step time, the PANOC iterations (median, largest) and the fallbacks; the
//! median as a ratio to the floor (`floor/plant.rs`, one 1 ms RK4 step of the Quadrotor by
//! hand) measured in the same run. One core; the figures include the doStep around the solve.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "floor/plant.rs"]
mod plant;

use std::time::Instant;

use common::Disturbance;
use common::tilting::{H, fly};

fn percentile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

fn main() {
    let floor_ns = plant::floor_ns((9, 200_000));
    println!("floor: {floor_ns:.1} ns per 1 ms plant RK4 step\n");
    println!("| flight | solves | fallbacks | median | p99 | max | median / floor | iterations median / max |");
    println!("|---|---|---|---|---|---|---|---|");
    for mission in ["tilting-square", "tilting-circle"] {
        for disturbance in Disturbance::ALL {
            let (mut times, mut iterations, mut solves) = (Vec::new(), Vec::new(), 0);
            let flight = fly("NmpcController", mission, disturbance, &mut |law, t| {
                let started = Instant::now();
                let status = law.step(t, H);
                let elapsed = started.elapsed().as_secs_f64();
                let now = law.get_integer("nmpc_solves");
                if now > solves {
                    solves = now;
                    times.push(elapsed * 1e6);
                    iterations.push(law.get_integer("nmpc_iterations"));
                }
                status
            });
            times.sort_by(f64::total_cmp);
            iterations.sort_unstable();
            let median = percentile(&times, 0.5);
            println!(
                "| {mission}{} | {} | {} | {median:.0} µs | {:.0} µs | {:.0} µs | {:.0} | {} / {} |",
                match disturbance {
                    Disturbance::None => "",
                    Disturbance::Sine => ", d(t)",
                    Disturbance::Constant => ", constant wrench",
                },
                flight.solves,
                (flight.fallback_share * flight.solves as f64).round(),
                percentile(&times, 0.99),
                times.last().copied().unwrap_or(f64::NAN),
                median * 1e3 / floor_ns,
                iterations[iterations.len() / 2],
                iterations.last().copied().unwrap_or(0),
            );
        }
    }
}
