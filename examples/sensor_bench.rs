//! Cost of an 8-ray sensor query and of a clearance query against forests of 10 to 10,000
//! pillars (density 0.03 /m^2, so the field grows with the count and the local clutter seen
//! by a query stays the same): `cargo run --release --example sensor_bench`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;
use std::time::Instant;

use nalgebra::{Quaternion, Vector3};
use quadfmu::math::rng::SplitMix64;
use quadfmu::scene::generate::open_field;
use quadfmu::scene::{Bounds, Obstacle, World};
use quadfmu::sensing::{SensorConfig, SensorFrame, read_sensors};

fn forest(count: usize, seed: u64) -> (World, f64) {
    let side = (count as f64 / 0.03).sqrt();
    let mut rng = SplitMix64::new(seed);
    let mut scene = open_field();
    scene.bounds = Bounds {
        min: [-side / 2.0, -side / 2.0, 0.0],
        max: [side / 2.0, side / 2.0, 6.0],
    };
    scene.obstacles = (0..count)
        .map(|_| Obstacle::Cylinder {
            center: [
                rng.uniform(-side / 2.0 + 1.0, side / 2.0 - 1.0),
                rng.uniform(-side / 2.0 + 1.0, side / 2.0 - 1.0),
            ],
            radius: rng.uniform(0.3, 0.5),
            height: 4.0,
        })
        .collect();
    (World::new(scene), side)
}

fn main() {
    let config = SensorConfig {
        max_range: 5.0,
        body_radius: 0.35,
        frame: SensorFrame::Body,
        noise_std: 0.0,
        dropout: 0.0,
        seed: 0,
    };
    let queries = 20_000;
    let mut first = None;
    println!("{:>8} {:>16} {:>18}", "pillars", "8-ray query [ns]", "clearance [ns]");
    for count in [10, 100, 1_000, 10_000] {
        let (world, side) = forest(count, 11);
        let mut rng = SplitMix64::new(5);
        let poses: Vec<(Vector3<f64>, Quaternion<f64>)> = (0..queries)
            .map(|_| {
                let p = Vector3::new(
                    rng.uniform(-side / 2.0, side / 2.0),
                    rng.uniform(-side / 2.0, side / 2.0),
                    1.5,
                );
                let q = quadfmu::math::attitude::quaternion_from_euler(0.05, -0.05, rng.uniform(-3.0, 3.0));
                (p, q)
            })
            .collect();
        let start = Instant::now();
        for (k, (p, q)) in poses.iter().enumerate() {
            black_box(read_sensors(&world, p, q, &config, k as u64));
        }
        let rays = start.elapsed().as_nanos() as f64 / queries as f64;
        let start = Instant::now();
        for (p, _) in &poses {
            black_box(world.clearance(p));
        }
        let clearance = start.elapsed().as_nanos() as f64 / queries as f64;
        println!("{count:>8} {rays:>16.0} {clearance:>18.0}");
        first.get_or_insert((rays, clearance));
        if count == 10_000
            && let Some((r0, c0)) = first
        {
            println!(
                "ratio 10,000 / 10: rays {:.2}, clearance {:.2}",
                rays / r0,
                clearance / c0
            );
        }
    }
}
