//! Planning time of the person's walk in every bundled scene (RRT-Connect + pruning +
//! smoothing, seed 5678, as PersonTarget does at initialization):
//! `cargo run --release --example plan_bench`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use quadfmu::fmus::person_target::{PersonTarget, plan_walk};
use quadfmu::model::{Model, Store};
use quadfmu::scene::generate::{BUNDLED, bundled};
use quadfmu::scene::ground_clearance;

fn main() {
    let store = Store::from_table(&PersonTarget::variables());
    println!(
        "{:>14} {:>10} {:>8} {:>8} {:>10} {:>10}",
        "scene", "obstacles", "raw", "pruned", "length [m]", "plan [ms]"
    );
    for name in BUNDLED {
        let scene = bundled(name).unwrap();
        let obstacles = scene.obstacles.len();
        let runs = 5;
        let start = Instant::now();
        let mut plan = None;
        for _ in 0..runs {
            plan = Some(plan_walk(scene.clone(), &store).unwrap());
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / runs as f64;
        let plan = plan.unwrap();
        let clearance = plan
            .walk
            .path
            .sample(0.01)
            .iter()
            .map(|p| ground_clearance(&scene, p[0], p[1]))
            .fold(f64::INFINITY, f64::min);
        println!(
            "{name:>14} {obstacles:>10} {:>8} {:>8} {:>10.2} {ms:>10.2} {clearance:>22.4}",
            plan.route.raw.len(),
            plan.route.pruned.len(),
            plan.walk.path.length()
        );
    }
}
