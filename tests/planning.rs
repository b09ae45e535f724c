//! The person's path: clear of obstacles by the person radius (every 1 cm), a continuous
//! tangent, constant speed between the ramps, no yaw jumps, seeded and repeatable, and a
//! bounded failure on an unreachable goal.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use quadfmu::planning::{Effort, PlanError, PlanRequest, Walk, plan_route, smooth};
use quadfmu::scene::generate::{self, BUNDLED};
use quadfmu::scene::{Obstacle, Scene, ground_clearance};

fn request(scene: &Scene, seed: u64) -> PlanRequest {
    PlanRequest {
        route: vec![scene.person.start, scene.person.goal],
        person_radius: 0.3,
        seed,
        budget: 20_000,
        shortcut: true,
        time_limit: 8.0,
    }
}

fn walk_of(scene: &Scene, seed: u64) -> Walk {
    let effort = Effort::new(8.0);
    let pruned = plan_route(scene, &request(scene, seed), &effort).unwrap().pruned;
    Walk {
        path: smooth(scene, &pruned, 0.3, (true, false), &effort).unwrap(),
        speed: 1.0,
        acceleration: 0.5,
    }
}

#[test]
fn paths_in_every_bundled_scene_are_clear_smooth_and_walked_at_constant_speed() {
    for name in BUNDLED {
        let scene = generate::bundled(name).unwrap();
        let walk = walk_of(&scene, 5678);
        let path = &walk.path;
        let min_clearance = path
            .sample(0.01)
            .iter()
            .map(|p| ground_clearance(&scene, p[0], p[1]))
            .fold(f64::INFINITY, f64::min);
        assert!(min_clearance >= 0.3, "{name}: clearance {min_clearance}");
        // tangent continuity: the heading changes by at most curvature x step between samples
        let (mut previous, mut worst) = (path.at(0.0), 0.0f64);
        let n = (path.length() / 0.001) as usize;
        for k in 1..=n {
            let p = path.at(path.length() * k as f64 / n as f64);
            let step = path.length() / n as f64;
            let jump = (p.heading - previous.heading).abs() - step * p.curvature.abs().max(previous.curvature.abs());
            worst = worst.max(jump);
            previous = p;
        }
        assert!(worst < 1e-6, "{name}: heading jump {worst}");
        // speed between the ramps (1 s ramp at 0.5 m/s^2 for 1 m/s) and the yaw
        let arrival = walk.arrival_time();
        let mut previous_yaw = walk.at(0.0).yaw;
        let mut t = 0.0;
        while t < arrival + 1.0 {
            let s = walk.at(t);
            if t > 2.0 + 1e-9 && t < arrival - 2.0 {
                assert!(
                    (s.speed - 1.0).abs() < 1e-12 && (s.velocity[0].hypot(s.velocity[1]) - 1.0).abs() < 1e-12,
                    "{name} at {t}"
                );
            }
            assert!(
                (s.yaw - previous_yaw).abs() < 0.02 * 3.0 + 1e-9,
                "{name}: yaw jump at {t}"
            );
            previous_yaw = s.yaw;
            t += 0.01;
        }
        assert!(walk.at(arrival + 0.5).arrived && !walk.at(arrival - 0.5).arrived);
        let goal = walk.at(arrival + 1.0).position;
        assert!(
            (goal[0] - scene.person.goal[0]).hypot(goal[1] - scene.person.goal[1]) < 1e-9,
            "{name}"
        );
    }
}

#[test]
fn the_seed_decides_the_path() {
    let scene = generate::bundled("forest-dense").unwrap();
    let a = plan_route(&scene, &request(&scene, 5678), &Effort::new(8.0)).unwrap();
    let b = plan_route(&scene, &request(&scene, 5678), &Effort::new(8.0)).unwrap();
    assert!(
        a.raw
            .iter()
            .flatten()
            .zip(b.raw.iter().flatten())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
    assert_eq!(a.raw.len(), b.raw.len());
    let c = plan_route(&scene, &request(&scene, 1234), &Effort::new(8.0)).unwrap();
    assert_ne!(a.raw, c.raw);
}

/// The open field with a closed ring of boxes around (15, 0).
fn walled_goal() -> Scene {
    let mut scene = generate::open_field();
    for (cx, cy, hx, hy) in [
        (15.0, 2.0, 2.2, 0.2),
        (15.0, -2.0, 2.2, 0.2),
        (13.0, 0.0, 0.2, 2.2),
        (17.0, 0.0, 0.2, 2.2),
    ] {
        scene.obstacles.push(Obstacle::Box {
            center: [cx, cy, 1.0],
            half_extents: [hx, hy, 1.0],
            yaw: 0.0,
        });
    }
    scene
}

#[test]
fn an_unreachable_goal_fails_within_the_budget() {
    let scene = walled_goal();
    let mut r = request(&scene, 1);
    r.budget = 2_000;
    let started = std::time::Instant::now();
    let error = plan_route(&scene, &r, &Effort::new(8.0)).unwrap_err();
    assert!(matches!(error, PlanError::Exhausted { budget: 2_000, .. }), "{error}");
    assert!(started.elapsed().as_secs() < 60, "bounded by the budget");
    r.route[1] = [13.0, 0.0];
    assert!(
        plan_route(&scene, &r, &Effort::new(8.0))
            .unwrap_err()
            .to_string()
            .contains("goal")
    );
    r.route[1] = [25.0, 0.0];
    assert!(
        plan_route(&scene, &r, &Effort::new(8.0))
            .unwrap_err()
            .to_string()
            .contains("outside the bounds")
    );
}

/// In a scene 2,000 km wide the connect phase would take 2e7 steps per iteration, and the
/// largest budget with a walled-in goal far more: the plan stops at its wall-clock limit
/// (and its test cap) with an error that names the limit, instead of running for minutes.
#[test]
fn huge_scenes_and_the_largest_budget_stop_at_the_work_limit() {
    let mut scene = walled_goal();
    scene.bounds.min = [-1e6, -1e6, 0.0];
    scene.bounds.max = [1e6, 1e6, 10.0];
    let mut r = request(&scene, 1);
    r.route[1] = [15.0, 0.0];
    r.budget = 1_000_000;
    let effort = Effort::new(0.5);
    let error = plan_route(&scene, &r, &effort).unwrap_err();
    // the clock stops it here; on a much faster machine the test cap could come first
    assert!(matches!(&error, PlanError::TooMuchWork { .. }), "{error}");
    assert!(error.to_string().contains("plan_time_limit = 0.5 s"), "{error}");
    // the declared maximum budget finishes in the bundled scene size: it runs out as a
    // budget, inside the clearance-test cap (1.5e6 of 3e6 tests measured)
    let effort = Effort::new(1e6);
    let small = walled_goal();
    let mut r = request(&small, 1);
    r.budget = 1_000_000;
    r.route[1] = [15.0, 0.0];
    let error = plan_route(&small, &r, &effort).unwrap_err();
    assert!(matches!(error, PlanError::Exhausted { .. }), "{error}");
    assert!(effort.tests() < quadfmu::planning::MAX_CLEARANCE_TESTS, "{error}");
}
