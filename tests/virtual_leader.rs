//! Seed 002's virtual leader through the FMI 3 C functions in-process, at the seed's defaults
//! (scene seed002-formation, 6e5 episodes, seed 2024): the reference starts at the seed's start,
//! ends at its goal, keeps >= 0.5 m (R_s) from the cylinders, and a second instance gives the
//! same outputs bit for bit.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::Fmu3;
use quadfmu::fmi::types::Status;

const ROWS: [&str; 6] = ["ref_x", "ref_y", "ref_z", "ref_vx", "ref_vy", "ref_vz"];

fn sample(leader: &Fmu3) -> Vec<u64> {
    ROWS.iter().map(|name| leader.get(name).to_bits()).collect()
}

#[test]
fn the_seeds_leader_flies_start_to_goal_clear_of_the_cylinders_and_the_same_twice() {
    let fly = || {
        let leader = Fmu3::of("VirtualLeader", true);
        leader.initialize();
        let start = [leader.get("ref_x"), leader.get("ref_y"), leader.get("ref_z")];
        let clearance = leader.get("min_clearance");
        let arrival = leader.get("arrival_time");
        let mut samples = vec![sample(&leader)];
        let h = 0.5;
        let mut t = 0.0;
        while t < arrival + 1.0 {
            assert_eq!(leader.step(t, h), Status::OK);
            t += h;
            samples.push(sample(&leader));
        }
        let end = [leader.get("ref_x"), leader.get("ref_y"), leader.get("ref_z")];
        eprintln!(
            "VirtualLeader: clearance {clearance:.3} m, length {:.2} m, arrival {arrival:.2} s",
            leader.get("path_length")
        );
        (start, end, clearance, samples)
    };
    let (start, end, clearance, samples) = fly();
    for (got, want) in start.iter().zip([5.0, 5.0, 4.0]) {
        assert!((got - want).abs() < 1e-9, "{start:?}");
    }
    for (got, want) in end.iter().zip([30.0, 38.0, 11.0]) {
        assert!((got - want).abs() < 1e-9, "{end:?}");
    }
    // sampled every 1 cm: the true minimum is at most 5 mm below
    assert!(clearance >= 0.5 + 0.005, "{clearance}");
    let (.., again) = fly();
    assert!(samples == again);
}

#[test]
fn a_leader_that_cannot_plan_says_why() {
    let leader = Fmu3::of("VirtualLeader", true);
    assert_eq!(leader.set("start_x", 12.0), Status::OK);
    assert_eq!(leader.set("start_y", 15.0), Status::OK);
    assert_eq!(leader.try_initialize(), Status::Error);
    let errors = leader.errors().join("\n");
    assert!(errors.contains("the leader's grid: the start"), "{errors}");
}
