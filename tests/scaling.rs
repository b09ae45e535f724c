//! The smoke run of `cargo bench --bench scaling -- --quick` (benches/scaling.rs), so the
//! scaling benchmark cannot rot: every table row is there, every figure finite and positive,
//! the flights fly (the person walks on, the drone meets nothing), and the Markdown file is
//! written. No wall-time thresholds.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[allow(dead_code)]
#[path = "../benches/scaling.rs"]
mod scaling;

fn positive(what: &str, x: f64) {
    assert!(x.is_finite() && x > 0.0, "{what} = {x}");
}

fn check_flight(what: &str, f: &scaling::Flight, floor_ns: f64) {
    for (name, x) in [
        ("wall", f.wall),
        ("init", f.init),
        ("µs per exchange", f.us_per_exchange()),
        ("steps/s", f.steps_per_second()),
        ("real-time factor", f.real_time_factor()),
        ("x floor", f.floor_ratio(floor_ns)),
        ("person moved", f.person_moved),
    ] {
        positive(&format!("{what}: {name}"), x);
    }
    assert!(!f.collision, "{what}: collision");
    assert!(f.min_clearance.is_finite(), "{what}: min clearance {}", f.min_clearance);
}

#[test]
fn quick_scaling_run_fills_both_tables() {
    let out = std::env::temp_dir().join(format!("quadfmu-scaling-test-{}.md", std::process::id()));
    let options = scaling::Options::parse(["--bench", "--quick", "--out", out.to_str().unwrap()].map(String::from));
    assert!(options.quick);
    let report = scaling::run(&options);
    positive("floor", report.floor_ns);
    let lengths: Vec<f64> = report.lengths.iter().map(|f| f.simulated).collect();
    assert_eq!(lengths, [0.2, 0.5, 1.0, 2.0]);
    for f in &report.lengths {
        check_flight(&format!("{} s", f.simulated), f, report.floor_ns);
    }
    check_flight("2 ms steps", &report.small_steps, report.floor_ns);
    check_flight("loop_walk off", &report.arrived, report.floor_ns);
    let counts: Vec<usize> = report.counts.iter().map(|c| c.pillars).collect();
    assert_eq!(counts, scaling::COUNTS);
    for c in &report.counts {
        check_flight(&format!("{} pillars", c.pillars), &c.flight, report.floor_ns);
        positive("parse + hierarchy", c.parse_and_bvh);
        positive("route", c.route);
    }
    scaling::write(&report, &out);
    let text = std::fs::read_to_string(&out).unwrap();
    std::fs::remove_file(&out).ok();
    assert_eq!(text, report.markdown);
    // a header, a rule and one line per row in each table
    let rows = |header: &str| {
        text.lines()
            .skip_while(|l| !l.starts_with(header))
            .skip(2)
            .take_while(|l| l.starts_with('|'))
            .count()
    };
    assert_eq!(rows("| simulated [s]"), 4);
    assert_eq!(rows("| pillars"), 4);
}

#[test]
fn obstacle_count_forests_have_the_count_and_density() {
    for count in scaling::COUNTS {
        let (scene, route) = scaling::forest(count, 11);
        assert_eq!(scene.obstacles.len(), count);
        let b = &scene.bounds;
        let area = (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]);
        assert!((count as f64 / area - scaling::DENSITY).abs() < 1e-9);
        assert!(route > 10.0 && route <= 30.0, "route {route}");
        assert!(quadfmu::scene::walkable(&scene, 0.3, 0.25), "{count}: not walkable");
    }
}
