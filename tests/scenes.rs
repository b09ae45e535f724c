//! Scenes: strict parsing with located errors, exact ray casts and clearance for every shape,
//! deterministic generators that meet their density and gap, bundled files that match.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::Vector3;
use quadfmu::scene::generate::{self, ForestSpec, forest_statistics};
use quadfmu::scene::{Obstacle, Scene, SceneError, World, walkable};

fn scene_with(obstacles: Vec<Obstacle>) -> Scene {
    let mut scene = generate::open_field();
    scene.obstacles = obstacles;
    scene
}

fn assert_close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() < 1e-9, "{what}: {a} vs {b}");
}

#[test]
fn rays_hit_every_shape_at_the_analytic_distance() {
    let world = World::new(scene_with(vec![
        Obstacle::Cylinder {
            center: [5.0, 0.0],
            radius: 0.5,
            height: 3.0,
        },
        Obstacle::Box {
            center: [0.0, 6.0, 1.0],
            half_extents: [2.0, 0.25, 1.0],
            yaw: 0.0,
        },
        Obstacle::Sphere {
            center: [-4.0, -4.0, 1.5],
            radius: 1.0,
        },
        Obstacle::Box {
            center: [0.0, -8.0, 1.0],
            half_extents: [1.0, 1.0, 1.0],
            yaw: std::f64::consts::FRAC_PI_4,
        },
    ]));
    let o = Vector3::new(0.0, 0.0, 1.5);
    let east = world.cast_ray(&o, &Vector3::x(), 20.0).unwrap();
    assert_close(east.distance, 4.5, "cylinder");
    assert_close(
        (east.normal - Vector3::new(-1.0, 0.0, 0.0)).norm(),
        0.0,
        "cylinder normal",
    );
    let north = world
        .cast_ray(&Vector3::new(0.0, 0.0, 1.0), &Vector3::y(), 20.0)
        .unwrap();
    assert_close(north.distance, 5.75, "box");
    let diagonal = Vector3::new(-1.0, -1.0, 0.0).normalize();
    let sw = world.cast_ray(&o, &diagonal, 20.0).unwrap();
    assert_close(sw.distance, 4.0 * 2f64.sqrt() - 1.0, "sphere");
    assert_close(
        (sw.point - Vector3::new(-4.0, -4.0, 1.5)).norm(),
        1.0,
        "sphere hit point on the surface",
    );
    // a box turned by 45 degrees shows its corner: the corner is at y = -8 + sqrt(2)
    let south = world
        .cast_ray(&Vector3::new(0.0, 0.0, 1.0), &(-Vector3::y()), 20.0)
        .unwrap();
    assert_close(south.distance, 8.0 - 2f64.sqrt(), "turned box");
    assert!(
        world
            .cast_ray(&o, &Vector3::new(1.0, -1.0, 0.0).normalize(), 20.0)
            .is_none()
    );
    assert!(
        world.cast_ray(&o, &Vector3::x(), 4.0).is_none(),
        "beyond max distance is a miss"
    );
    assert!(
        world
            .cast_ray(&Vector3::new(0.0, 0.0, 3.5), &Vector3::x(), 20.0)
            .is_none(),
        "over the cylinder"
    );
}

#[test]
fn clearance_is_exact_and_negative_inside() {
    let world = World::new(scene_with(vec![
        Obstacle::Cylinder {
            center: [5.0, 0.0],
            radius: 0.5,
            height: 3.0,
        },
        Obstacle::Box {
            center: [0.0, 6.0, 1.0],
            half_extents: [2.0, 0.25, 1.0],
            yaw: 0.3,
        },
        Obstacle::Sphere {
            center: [-4.0, -4.0, 1.5],
            radius: 1.0,
        },
    ]));
    assert_close(world.clearance(&Vector3::new(2.0, 0.0, 1.0)), 2.5, "cylinder side");
    assert_close(world.clearance(&Vector3::new(5.0, 0.0, 4.0)), 1.0, "cylinder top");
    assert_close(
        world.clearance(&Vector3::new(5.2, 0.0, 1.0)),
        -0.3,
        "inside the cylinder",
    );
    assert_close(world.clearance(&Vector3::new(-4.0, -2.0, 1.5)), 1.0, "sphere");
    assert_close(
        world.clearance(&Vector3::new(-4.0, -4.0, 1.8)),
        -0.7,
        "inside the sphere",
    );
    // the turned box: 0.5 m off its face along the face normal
    let normal = Vector3::new(-(0.3f64).sin(), 0.3f64.cos(), 0.0);
    assert_close(
        world.clearance(&(Vector3::new(0.0, 6.0, 1.0) + normal * 0.75)),
        0.5,
        "turned box face",
    );
    assert_eq!(
        World::new(scene_with(vec![])).clearance(&Vector3::zeros()),
        f64::INFINITY
    );
}

fn parse_error(json: &str) -> SceneError {
    Scene::from_json(json, "test.json").unwrap_err()
}

const GOOD: &str = r#"{
  "name": "t",
  "bounds": {"min": [-20.0, -20.0, 0.0], "max": [20.0, 20.0, 6.0]},
  "obstacles": [{"type": "cylinder", "center": [3.0, 4.0], "radius": 0.3, "height": 3.0}],
  "person": {"start": [-15.0, 0.0], "goal": [15.0, 0.0], "seed": 5678, "speed": 1.0},
  "drone": {"start": [-16.2, 0.0, 1.5], "yaw": 0.0}
}"#;

#[test]
fn malformed_scenes_name_the_file_and_the_field() {
    assert!(Scene::from_json(GOOD, "good.json").is_ok());
    assert!(
        Scene::from_json(
            &GOOD.replace(
                r#"{"type": "cylinder", "center": [3.0, 4.0], "radius": 0.3, "height": 3.0}"#,
                ""
            ),
            "empty.json"
        )
        .is_ok()
    );
    let cases = [
        (
            GOOD.replace("\"height\": 3.0}", "\"height\": 3.0, \"colour\": 1}"),
            "line 4",
            "unknown field `colour`",
        ),
        (GOOD.replace("cylinder", "cone"), "line 4", "unknown variant `cone`"),
        (
            GOOD.replace("\"radius\": 0.3", "\"radius\": -0.3"),
            "obstacles[0].radius",
            "size between",
        ),
        (
            GOOD.replace("\"radius\": 0.3", "\"radius\": 1e-9"),
            "obstacles[0].radius",
            "size between",
        ),
        (
            GOOD.replace("\"min\": [-20.0, -20.0, 0.0]", "\"min\": [-1e308, -20.0, 0.0]"),
            "bounds.min[0]",
            "farther than the limit",
        ),
        (
            GOOD.replace("[3.0, 4.0]", "[3.0, 2e6]"),
            "obstacles[0].center[1]",
            "farther than the limit",
        ),
        (
            GOOD.replace("\"radius\": 0.3", "\"radius\": 1e999"),
            "line 4",
            "out of range",
        ),
        (
            GOOD.replace("[3.0, 4.0]", "[30.0, 4.0]"),
            "obstacles[0]",
            "outside the bounds",
        ),
        (
            GOOD.replace("\"speed\": 1.0", "\"speed\": 0.0"),
            "person.speed",
            "size between",
        ),
        (
            GOOD.replace("\"yaw\": 0.0", "\"yaw\": 0.0, \"pitch\": 0.0"),
            "line 6",
            "unknown field `pitch`",
        ),
        (GOOD.replace(", \"seed\": 5678", ""), "line 5", "missing field `seed`"),
        (
            GOOD.replace("\"max\": [20.0, 20.0, 6.0]", "\"max\": [20.0, -30.0, 6.0]"),
            "bounds.max[1]",
            "must exceed",
        ),
        ("{\"name\": \"t\",".to_owned(), "line 1", "EOF"),
    ];
    for (json, place, reason) in cases {
        let message = parse_error(&json).to_string();
        assert!(message.starts_with("test.json: "), "{message}");
        assert!(
            message.contains(place) && message.contains(reason),
            "{message} lacks {place} / {reason}"
        );
    }
    let missing = Scene::from_file(std::path::Path::new("/nonexistent/scene.json"))
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("/nonexistent/scene.json") && missing.contains("cannot read"),
        "{missing}"
    );
}

/// Reads, parses and validates are bounded: only regular files of at most 64 MiB are read
/// (a named pipe would block in open() and /dev/zero would read without end), and a scene
/// holds at most MAX_OBSTACLES obstacles.
#[test]
fn only_bounded_regular_files_are_read() {
    use quadfmu::scene::{MAX_OBSTACLES, MAX_SCENE_BYTES};
    let dir = std::env::temp_dir().join(format!("quadfmu-scenes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let pipe = dir.join("pipe.json");
    let made = std::process::Command::new("mkfifo").arg(&pipe).status().unwrap();
    assert!(made.success());
    let big = dir.join("big.json");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(MAX_SCENE_BYTES + 1)
        .unwrap();
    for (path, words) in [
        (pipe.as_path(), "named pipe"),
        (std::path::Path::new("/dev/zero"), "character device"),
        (dir.as_path(), "directory"),
        (big.as_path(), "larger than the limit"),
    ] {
        let message = Scene::from_file(path).unwrap_err().to_string();
        assert!(
            message.contains(&path.display().to_string()) && message.contains(words),
            "{message} lacks {words}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
    let one = r#"{"type": "sphere", "center": [0.0, 0.0, 3.0], "radius": 0.1}"#;
    let many = vec![one; MAX_OBSTACLES + 1].join(", ");
    let message = parse_error(&GOOD.replace(
        r#"{"type": "cylinder", "center": [3.0, 4.0], "radius": 0.3, "height": 3.0}"#,
        &many,
    ))
    .to_string();
    assert!(message.contains("obstacles: 100001 obstacles"), "{message}");
}

#[test]
fn generators_are_deterministic_and_meet_density_and_gap() {
    for spec in [ForestSpec::DENSE, ForestSpec::SPARSE] {
        let a = generate::forest(&spec, "f").unwrap();
        assert_eq!(a.to_json(), generate::forest(&spec, "f").unwrap().to_json());
        let (density, gap) = forest_statistics(&a);
        assert!(
            (density / spec.density - 1.0).abs() <= 0.05,
            "density {density} for {}",
            spec.density
        );
        assert!(
            gap >= spec.min_gap && gap <= 1.05 * spec.min_gap,
            "gap {gap} for {}",
            spec.min_gap
        );
        assert_ne!(
            a.to_json(),
            generate::forest(
                &ForestSpec {
                    seed: spec.seed + 1,
                    ..spec.clone()
                },
                "f"
            )
            .unwrap()
            .to_json()
        );
    }
    for name in ["corridor", "city"] {
        assert_eq!(generate::bundled(name).unwrap(), generate::bundled(name).unwrap());
    }
    assert!(generate::slalom(8, 3.0, 1.0).is_ok());
    assert!(
        generate::forest(
            &ForestSpec {
                density: 0.5,
                ..ForestSpec::DENSE
            },
            "f"
        )
        .unwrap_err()
        .contains("too high")
    );
}

#[test]
fn walkability_rejects_a_wall_across_the_field() {
    let mut scene = generate::open_field();
    assert!(walkable(&scene, 0.3, 0.1));
    scene.obstacles.push(Obstacle::Box {
        center: [0.0, 0.0, 1.0],
        half_extents: [0.2, 20.0, 1.0],
        yaw: 0.0,
    });
    assert!(!walkable(&scene, 0.3, 0.1));
    // a wall floating above the person's head does not block the walk
    scene.obstacles[0] = Obstacle::Box {
        center: [0.0, 0.0, 4.0],
        half_extents: [0.2, 20.0, 1.0],
        yaw: 0.0,
    };
    assert!(walkable(&scene, 0.3, 0.1));
}

#[test]
fn bundled_scene_files_match_the_generators() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    for name in generate::BUNDLED {
        let on_disk = std::fs::read_to_string(root.join(format!("{name}.json"))).unwrap();
        assert!(
            on_disk == generate::bundled(name).unwrap().to_json(),
            "scenes/{name}.json is stale: run `cargo run --release --bin scene-gen -- bundled`"
        );
        let parsed = Scene::from_file(&root.join(format!("{name}.json"))).unwrap();
        assert!(walkable(&parsed, 0.3, 0.1), "{name}");
    }
}
