//! Seed 002's learning curves (section 4.1: "the total reward per episode"): Q-learning of the
//! virtual leader on the seed's grid and scene with the seed's parameters, for a few seeds,
//! written as CSV for `python -m quadfmu.cli.learning_curve` to plot:
//! `cargo run --release --example q_learning_curve -- <out-dir> [seed ...]`.
//!
//! Per seed: `curve-<seed>.csv` (per bin of 1000 episodes: mean, min and max total reward,
//! mean moves, the share of episodes with a positive total, each of which reached the goal) and one line in `paths.csv` (the
//! greedy path's nodes and length, the B-spline's clearance, a hash of the Q table: the same
//! seed gives the same table, bit for bit).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::fmt::Write as _;
use std::time::Instant;

use nalgebra::Vector3;
use quadfmu::planning::{BSpline, DEFAULT_INFLATION, QConfig, QEnvironment, QGrid, train};
use quadfmu::scene::{World, seed002};

/// Episodes per row of a curve file.
const BIN: usize = 1000;

/// FNV-1a over the bits of every Q value: equal tables, equal hashes.
fn table_hash(q: &[f64]) -> u64 {
    q.iter().fold(0xcbf2_9ce4_8422_2325, |h, v| {
        v.to_bits()
            .to_le_bytes()
            .iter()
            .fold(h, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
    })
}

fn main() {
    let mut args = std::env::args().skip(1);
    let out = std::path::PathBuf::from(args.next().unwrap_or_else(|| "results/q-learning".to_owned()));
    let mut seeds: Vec<u64> = args
        .map(|a| a.parse().expect("a seed is an unsigned integer"))
        .collect();
    if seeds.is_empty() {
        seeds = vec![1, 2, 3];
    }
    std::fs::create_dir_all(&out).unwrap();
    let world = World::new(seed002::formation());
    let (start, goal) = (Vector3::from(seed002::START), Vector3::from(seed002::GOAL));
    let env = QEnvironment::new(&world, QGrid::seed002(), DEFAULT_INFLATION, &start, &goal).unwrap();
    let mut paths = String::from("seed,episodes,nodes,length_m,bspline_clearance_m,q_hash,train_s\n");
    for &seed in &seeds {
        let clock = Instant::now();
        let training = train(&env, &QConfig::seed002(&env, seed)).unwrap();
        let seconds = clock.elapsed().as_secs_f64();
        let mut csv = String::from("episode_end,mean_reward,min_reward,max_reward,mean_moves,positive_share\n");
        // only the goal's reward is positive: an episode with a positive total reached the goal
        // (a long one that reached it may still total below 0: the share is a lower bound)
        let rewards = training.rewards();
        let steps = training.steps();
        for (k, (r, s)) in rewards.chunks(BIN).zip(steps.chunks(BIN)).enumerate() {
            let n = r.len() as f64;
            let mean = r.iter().sum::<f64>() / n;
            let min = r.iter().copied().fold(f64::INFINITY, f64::min);
            let max = r.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let moves = s.iter().map(|&m| m as f64).sum::<f64>() / n;
            let reached = r.iter().filter(|&&v| v > 0.0).count() as f64 / n;
            writeln!(csv, "{},{mean},{min},{max},{moves},{reached}", k * BIN + r.len()).unwrap();
        }
        std::fs::write(out.join(format!("curve-{seed}.csv")), csv).unwrap();
        let nodes = training.waypoints(env.grid().nodes()).unwrap();
        let length: f64 = nodes.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        let clearance = BSpline::cubic(nodes.clone())
            .unwrap()
            .min_clearance(&world, 0.01)
            .unwrap()
            .clearance;
        writeln!(
            paths,
            "{seed},{},{},{length},{clearance},{:016x},{seconds:.2}",
            rewards.len(),
            nodes.len(),
            table_hash(training.q())
        )
        .unwrap();
        println!(
            "seed {seed}: {} nodes, {length:.2} m, B-spline clearance {clearance:.3} m, Q hash {:016x}, {seconds:.2} s",
            nodes.len(),
            table_hash(training.q())
        );
    }
    std::fs::write(out.join("paths.csv"), paths).unwrap();
}
