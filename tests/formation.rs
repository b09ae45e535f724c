//! Seed 002's formation (wiring/formation.json) on the composite engine: the VirtualLeader's
//! Q-learning path (seed 2024, the seed's 6e5 episodes), the FormationGuide's distributed law and
//! safety filter, three BacksteppingTrackers with the ESO and three Quadrotors, the followers
//! starting up to 0.3 m off their places. The numbers printed go to the report.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;
use std::sync::Arc;

use quadfmu::fmus::by_identifier;
use quadfmu::fmus::wiring::resolve;
use quadfmu::model::composite::{Loop, Tap};
use quadfmu::model::{Context, Value};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The followers' places at t = 0: the seed's start (5, 5, 4) less Delta_i0, plus `shift`.
fn host(name: &str, shift: &[[f64; 3]; 3]) -> Option<Value> {
    let places = [[7.0, 5.0, 4.0], [5.0, 7.0, 4.0], [5.0, 5.0, 5.0]];
    if let Some(rest) = name.strip_prefix("follower") {
        let (k, axis) = rest.split_once('.')?;
        let k: usize = k.parse().ok()?;
        let a = ["x", "y", "z"].iter().position(|&n| n == axis)?;
        return Some(Value::Real(places.get(k - 1)?[a] + shift[k - 1][a]));
    }
    let gains = quadfmu::control::backstepping::BacksteppingGains::defaults();
    Some(match name {
        "scene" => Value::String("seed002-formation".to_owned()),
        "leader_seed" => Value::Integer(2024),
        "leader_episodes" => Value::Integer(600_000),
        "leader_speed" => Value::Real(1.0),
        "graph" => Value::String("complete".to_owned()),
        "safety_filter" => Value::Boolean(true),
        "eso" => Value::Boolean(true),
        "gamma1_xy" => Value::Real(gains.bs_gamma1_xy),
        "gamma1_z" => Value::Real(gains.bs_gamma1_z),
        "gamma2_xy" => Value::Real(gains.bs_gamma2_xy),
        "gamma2_z" => Value::Real(gains.bs_gamma2_z),
        _ => return None,
    })
}

#[test]
fn three_followers_fly_the_seeds_scene_apart_clear_of_the_cylinders_and_back_in_formation() {
    let text = std::fs::read_to_string(root().join("wiring/formation.json")).unwrap();
    let wiring = Arc::new(resolve(&text, by_identifier).unwrap());
    let context = Context {
        resources: Some(root()),
        co_simulation: true,
    };
    let shift = [[0.3, -0.2, 0.1], [-0.25, 0.2, -0.1], [0.1, 0.3, 0.2]];
    let mut l = Loop::build(wiring.clone(), 0.0, &|n| host(n, &shift), &context).unwrap();
    let tap = |unit: &str, name: &str| Tap::resolve(&wiring, unit, name).unwrap();
    let (error, agents, clearance) = (
        tap("guide", "formation_error"),
        tap("guide", "min_agent_distance"),
        tap("guide", "min_obstacle_clearance"),
    );
    let collision = tap("guide", "collision");
    let arrival = tap("leader", "arrival_time").real(&l);
    let h = wiring.step;
    let steps = ((arrival + 10.0) / h).ceil() as usize;
    let (mut min_agents, mut min_clearance, mut collided) = (f64::MAX, f64::MAX, false);
    let (mut last_near, mut worst_after_settle) = (0.0_f64, 0.0_f64);
    let mut errors = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * h;
        l.advance(t, h, &mut ()).unwrap();
        let (e, d, c) = (error.real(&l), agents.real(&l), clearance.real(&l));
        min_agents = min_agents.min(d);
        min_clearance = min_clearance.min(c);
        collided |= collision.flag(&l);
        if c < 3.0 {
            last_near = t + h; // an obstacle within R^p_o of a follower
        }
        if t > 5.0 {
            worst_after_settle = worst_after_settle.max(e);
        }
        errors.push((t + h, e));
    }
    // the first time after the last obstacle within R^p_o from which the error stays <= 0.1 m
    let recovered = errors
        .iter()
        .rev()
        .take_while(|(t, e)| *t > last_near && *e <= 0.1)
        .last()
        .map(|(t, _)| t - last_near);
    let final_error = errors.last().map(|(_, e)| *e).unwrap_or(f64::NAN);
    println!(
        "formation, 3 followers, {:.1} s: min inter-agent distance {min_agents:.3} m, min obstacle clearance \
         {min_clearance:.3} m, collision {collided}, worst formation error after 5 s {worst_after_settle:.3} m, \
         last obstacle within 3 m at {last_near:.2} s, back to <= 0.1 m {recovered:?} s after it, final error {final_error:.4} m",
        steps as f64 * h
    );
    assert!(!collided);
    assert!(min_agents > 0.5, "{min_agents}");
    assert!(min_clearance > 0.35, "{min_clearance}");
    assert!(final_error <= 0.1, "{final_error}");
}
