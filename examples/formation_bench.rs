//! Seed 002's formation bar (issue 20): wiring/formation.json with 3 and 5 followers, each run
//! with the followers' starts perturbed (uniform, up to `--spread` m per axis, SplitMix64 seeded
//! by the run), the leader's Q-learning seed 2024 (6e5 episodes), the safety filter on, the ESO on.
//! Per run: min inter-agent distance, min obstacle clearance, collision flag, the time the
//! formation error takes to return to <= 0.1 m (and stay) after the last time an obstacle was
//! within R^p_o = 3 m of a follower, and the flight's speed as a multiple of real time (the
//! leader's training at initialization excluded; the guide's exact scene queries are the
//! followers' obstacle sensing, there are no ProximitySensors units in this loop).
//!
//! `cargo run --release --example formation_bench -- [--runs 100] [--spread 0.3] [--filter on|off]`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use quadfmu::control::backstepping::BacksteppingGains;
use quadfmu::fmus::by_identifier;
use quadfmu::fmus::wiring::resolve;
use quadfmu::math::rng::SplitMix64;
use quadfmu::model::composite::{Loop, Tap};
use quadfmu::model::{Context, Value};

/// The followers' places at t = 0: the seed's start (5, 5, 4) less the guide's default offsets.
const PLACES: [[f64; 3]; 5] = [
    [7.0, 5.0, 4.0],
    [5.0, 7.0, 4.0],
    [5.0, 5.0, 5.0],
    [3.0, 5.0, 4.0],
    [5.0, 3.0, 4.0],
];

/// wiring/formation.json for `n` followers.
fn wiring_for(n: usize) -> String {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("wiring/formation.json")).unwrap();
    let mut file: serde_json::Value = serde_json::from_str(&text).unwrap();
    file["vehicles"] = n.into();
    for unit in file["units"].as_array_mut().unwrap() {
        if unit["name"] == "guide" {
            unit["parameters"]["followers"] = n.into();
        }
        if unit["name"] == "drone{i}" {
            for axis in ["x", "y", "z"] {
                let names: Vec<String> = (1..=n).map(|k| format!("follower{k}.{axis}")).collect();
                unit["parameters"][axis] = names.into();
            }
        }
    }
    file.to_string()
}

fn host(name: &str, starts: &[[f64; 3]], filter: bool) -> Option<Value> {
    if let Some(rest) = name.strip_prefix("follower") {
        let (k, axis) = rest.split_once('.')?;
        let k: usize = k.parse().ok()?;
        let a = ["x", "y", "z"].iter().position(|&n| n == axis)?;
        return Some(Value::Real(starts.get(k - 1)?[a]));
    }
    let gains = BacksteppingGains::defaults();
    Some(match name {
        "scene" => Value::String("seed002-formation".to_owned()),
        "leader_seed" => Value::Integer(2024),
        "leader_episodes" => Value::Integer(600_000),
        "leader_speed" => Value::Real(1.0),
        "graph" => Value::String("complete".to_owned()),
        "safety_filter" => Value::Boolean(filter),
        "eso" => Value::Boolean(true),
        "gamma1_xy" => Value::Real(gains.bs_gamma1_xy),
        "gamma1_z" => Value::Real(gains.bs_gamma1_z),
        "gamma2_xy" => Value::Real(gains.bs_gamma2_xy),
        "gamma2_z" => Value::Real(gains.bs_gamma2_z),
        _ => return None,
    })
}

struct Outcome {
    min_agents: f64,
    min_clearance: f64,
    collided: bool,
    /// None: the error never settled at <= 0.1 m after the last obstacle.
    recovery: Option<f64>,
    final_error: f64,
    realtime: f64,
}

fn fly(text: &str, starts: &[[f64; 3]], filter: bool) -> Outcome {
    let wiring = Arc::new(resolve(text, by_identifier).unwrap());
    let context = Context {
        resources: Some(PathBuf::from(env!("CARGO_MANIFEST_DIR"))),
        co_simulation: true,
    };
    let mut l = Loop::build(wiring.clone(), 0.0, &|n| host(n, starts, filter), &context).unwrap();
    let tap = |name: &str| Tap::resolve(&wiring, "guide", name).unwrap();
    let (error, agents, clearance, collision) = (
        tap("formation_error"),
        tap("min_agent_distance"),
        tap("min_obstacle_clearance"),
        tap("collision"),
    );
    let arrival = Tap::resolve(&wiring, "leader", "arrival_time").unwrap().real(&l);
    let h = wiring.step;
    let steps = ((arrival + 10.0) / h).ceil() as usize;
    let mut out = Outcome {
        min_agents: f64::MAX,
        min_clearance: f64::MAX,
        collided: false,
        recovery: None,
        final_error: f64::NAN,
        realtime: 0.0,
    };
    let (mut last_near, mut settled_since) = (0.0_f64, None::<f64>);
    let started = Instant::now();
    for k in 0..steps {
        let t = (k + 1) as f64 * h;
        l.advance(t - h, h, &mut ()).unwrap();
        let (e, c) = (error.real(&l), clearance.real(&l));
        out.min_agents = out.min_agents.min(agents.real(&l));
        out.min_clearance = out.min_clearance.min(c);
        out.collided |= collision.flag(&l);
        if c < 3.0 {
            last_near = t;
            settled_since = None;
        } else if e > 0.1 {
            settled_since = None;
        } else if settled_since.is_none() {
            settled_since = Some(t);
        }
        out.final_error = e;
    }
    out.realtime = steps as f64 * h / started.elapsed().as_secs_f64();
    out.recovery = settled_since.map(|t| t - last_near);
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |flag: &str, default: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
            .unwrap_or_else(|| default.to_owned())
    };
    let runs: u64 = arg("--runs", "100").parse().unwrap();
    let spread: f64 = arg("--spread", "0.3").parse().unwrap();
    let filter = arg("--filter", "on") == "on";
    for n in [3usize, 5] {
        let text = wiring_for(n);
        let (mut min_agents, mut min_clearance, mut collisions) = (f64::MAX, f64::MAX, 0);
        let (mut recoveries, mut unrecovered, mut within_3s) = (Vec::new(), 0, 0);
        let (mut worst_final, mut speeds) = (0.0_f64, Vec::new());
        for run in 0..runs {
            let mut rng = SplitMix64::new(1000 * n as u64 + run);
            let starts: Vec<[f64; 3]> = PLACES[..n]
                .iter()
                .map(|p| p.map(|c| c + rng.uniform(-spread, spread)))
                .collect();
            let o = fly(&text, &starts, filter);
            min_agents = min_agents.min(o.min_agents);
            min_clearance = min_clearance.min(o.min_clearance);
            collisions += usize::from(o.collided);
            match o.recovery {
                Some(r) => {
                    within_3s += usize::from(r <= 3.0);
                    recoveries.push(r);
                }
                None => unrecovered += 1,
            }
            worst_final = worst_final.max(o.final_error);
            speeds.push(o.realtime);
        }
        recoveries.sort_by(f64::total_cmp);
        speeds.sort_by(f64::total_cmp);
        let median = |v: &[f64]| v.get(v.len() / 2).copied().unwrap_or(f64::NAN);
        println!(
            "{n} followers, {runs} runs, spread {spread} m, filter {}: min inter-agent distance {min_agents:.3} m, \
             min obstacle clearance {min_clearance:.3} m, runs with a collision {collisions}; formation error <= 0.1 m \
             within 3 s after the last obstacle in {within_3s}/{runs} runs (recovery median {:.2} s, max {:.2} s, \
             never {unrecovered}); worst final error {worst_final:.4} m; speed median {:.1}x real time (min {:.1}x)",
            if filter { "on" } else { "off" },
            median(&recoveries),
            recoveries.last().copied().unwrap_or(f64::NAN),
            median(&speeds),
            speeds.first().copied().unwrap_or(f64::NAN),
        );
    }
}
