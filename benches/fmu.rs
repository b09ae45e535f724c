//! The benchmarks of BENCHMARKS.md: `cargo bench --bench fmu` (criterion; one core).
//!
//! - `plant_rk4_step`: one 1 ms RK4 step of the Quadrotor: the floor (`floor/plant.rs`, the same
//!   equations written by hand on f64 arrays; `tests/floor.rs` holds them equal), then three ways: the model alone (the
//!   `Rk4` stepper on its store), the FMI layer called from Rust (`Instance::do_step`), and the
//!   C ABI `fmi3DoStep` of the built `libquadfmu.so`, loaded with dlopen like an importer (the
//!   host build `target/release/libquadfmu.so` that `cargo bench` builds, not the glibc 2.17
//!   build that fmu-build packs: same code, linked by the system's cc instead of zig).
//! - `sensor_query/N` and `clearance/N`: an 8-ray query and an exact clearance query at random
//!   poses in a forest of N pillars (density 0.03 /m2: the field grows with N).
//! - `depth_camera/N`: one DepthSections sample (32 x 24 rays, the default camera, reduced to
//!   the six image sections) at the same poses; its floor is `sensor_query/N`'s 8 rays.
//! - `controller_step`: one 2 ms FollowController step (sampled, through `Instance::do_step`).
//! - `safety_filter/full_memory`: one safety-filter evaluation with the obstacle memory full
//!   (128 points 0.45-3 m around the drone, the drone flying towards them), and
//!   `controller_evaluate/{seed,safe}`: the controller's whole evaluation, seed 000's method
//!   alone (the floor) and the default with the full memory.
//! - `closed_loop_step`: one 2 ms PersonFollowing exchange (person, sensors, controller, plant:
//!   two 1 ms plant RK4 steps) in forest-sparse.
//! - `tracker_step/<member>, estimator off|on`: one 2 ms step of each tracking-family member
//!   (sampled, through `Instance::do_step`), at hover on its reference.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

use std::ffi::{CString, c_void};
use std::hint::black_box;
use std::path::PathBuf;

#[path = "floor/plant.rs"]
mod plant;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Quaternion, Vector3};
use quadfmu::fmi::instance::{Instance, TypeTag};
use quadfmu::fmi::logger::{Callback, Logger};
use quadfmu::fmi::sequence::Mode;
use quadfmu::fmi::types::{
    Interface, Status, Version, fmi3Instance, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback, fmi3String,
};
use quadfmu::fmus::by_identifier;
use quadfmu::math::rng::SplitMix64;
use quadfmu::model::stepper::Rk4;
use quadfmu::model::{Context, Value};
use quadfmu::scene::generate::open_field;
use quadfmu::scene::{Bounds, Obstacle, World};
use quadfmu::sensing::depth_camera::{DepthCamera, DepthCameraConfig};
use quadfmu::sensing::{SensorConfig, SensorFrame, read_sensors};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// An initialized Co-Simulation instance of `model`, driven through the Rust FMI layer.
fn instance(model: &str) -> Instance {
    instance_with(model, &[])
}

/// The same, with the Boolean parameters `flags` set before initialization.
fn instance_with(model: &str, flags: &[(&str, bool)]) -> Instance {
    let info = by_identifier(model).unwrap();
    let logger = Logger::new(
        Callback::Fmi3 {
            log_message: None,
            environment: std::ptr::null_mut(),
        },
        model,
        false,
    );
    let mut inst = Instance::new(
        info,
        Version::Fmi3,
        Interface::CoSimulation,
        model,
        logger,
        Some(root()),
    );
    for (name, value) in flags {
        let vr = info.variables.iter().position(|v| v.name == *name).unwrap() as u32;
        inst.set(&[vr], TypeTag::Boolean, &[*value], |b| Value::Boolean(*b))
            .unwrap();
    }
    inst.setup_experiment(0.0, None, None).unwrap();
    inst.enter(Mode::InitializationMode);
    inst.exit_initialization().unwrap();
    inst
}

/// The FMI 3 functions a 1 ms doStep loop needs, by pointer: linked in, or from dlopen.
struct Abi {
    instantiate: unsafe extern "C" fn(
        fmi3String,
        fmi3String,
        fmi3String,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        fmi3LogMessageCallback,
        fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance,
    enter: unsafe extern "C" fn(fmi3Instance, bool, f64, f64, bool, f64) -> Status,
    exit: unsafe extern "C" fn(fmi3Instance) -> Status,
    do_step: unsafe extern "C" fn(fmi3Instance, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> Status,
    free: unsafe extern "C" fn(fmi3Instance),
}

fn bench_abi(group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>, label: &str, abi: &Abi) {
    let info = by_identifier("Quadrotor").unwrap();
    let name = CString::new("bench").unwrap();
    let token = CString::new(info.token.clone()).unwrap();
    unsafe {
        let null = std::ptr::null();
        let handle = (abi.instantiate)(
            name.as_ptr(),
            token.as_ptr(),
            null,
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!handle.is_null());
        assert_eq!((abi.enter)(handle, false, 0.0, 0.0, false, 0.0), Status::OK);
        assert_eq!((abi.exit)(handle), Status::OK);
        let mut t = 0.0;
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        group.bench_function(label, |b| {
            b.iter(|| {
                let s = (abi.do_step)(handle, t, 0.001, true, &mut e, &mut term, &mut early, &mut last);
                t += 0.001;
                black_box(s)
            })
        });
        (abi.free)(handle);
    }
}

fn plant_rk4_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("plant_rk4_step");
    let info = by_identifier("Quadrotor").unwrap();
    // the floor: the same step written by hand
    let a = quadfmu::physics::airframe::Airframe::IRIS;
    let floor = plant::FloorPlant::iris();
    let hover = a.hover_speed(quadfmu::physics::airframe::STANDARD_GRAVITY);
    let mut state: plant::State = [0.0; 17];
    state[2] = 1.5;
    state[6] = 1.0;
    state[13..].fill(hover);
    group.bench_function("floor (hand-written f64 RK4)", |b| {
        b.iter(|| {
            plant::rk4_step(&floor, &mut state, black_box(&[hover; 4]), 0.001);
            black_box(state[2])
        })
    });
    // the model alone
    let mut model = info.new_model();
    let mut store = info.defaults();
    model.initialize(&mut store, &Context::default()).unwrap();
    let mut rk4 = Rk4::new(&info.states);
    group.bench_function("model alone (Rk4 on the store)", |b| {
        b.iter(|| {
            // the states only (and the ground-contact check, as doStep does): the FMI layer
            // too leaves the outputs to the next read
            rk4.integrate(model.as_ref(), &mut store, (0.001, 0.001), true);
            black_box(store.reals[2])
        })
    });
    // the FMI layer from Rust
    let mut inst = instance("Quadrotor");
    let mut t = 0.0;
    group.bench_function("Instance::do_step (Rust)", |b| {
        b.iter(|| {
            inst.do_step(t, 0.001).unwrap();
            t += 0.001;
        })
    });
    // the C ABI linked into this binary (isolates the shim from the dynamic loading)
    {
        use quadfmu::fmi::fmi3::*;
        let linked = Abi {
            instantiate: fmi3InstantiateCoSimulation,
            enter: fmi3EnterInitializationMode,
            exit: fmi3ExitInitializationMode,
            do_step: fmi3DoStep,
            free: fmi3FreeInstance,
        };
        bench_abi(&mut group, "fmi3DoStep (C ABI, linked)", &linked);
    }
    // the C ABI of the built library, loaded like an importer loads it
    let path = root().join("target/release/libquadfmu.so");
    if path.is_file() {
        let library = unsafe { libloading::Library::new(&path) }.unwrap();
        let loaded = unsafe {
            Abi {
                instantiate: *library.get(b"fmi3InstantiateCoSimulation").unwrap(),
                enter: *library.get(b"fmi3EnterInitializationMode").unwrap(),
                exit: *library.get(b"fmi3ExitInitializationMode").unwrap(),
                do_step: *library.get(b"fmi3DoStep").unwrap(),
                free: *library.get(b"fmi3FreeInstance").unwrap(),
            }
        };
        bench_abi(&mut group, "fmi3DoStep (C ABI, dlopen)", &loaded);
    } else {
        eprintln!(
            "{} is missing: run `cargo build --release --lib` for the C ABI benchmark",
            path.display()
        );
    }
    group.finish();
}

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

type Pose = (Vector3<f64>, Quaternion<f64>);

fn sensor_queries(c: &mut Criterion) {
    let config = SensorConfig {
        max_range: 5.0,
        body_radius: 0.35,
        frame: SensorFrame::Body,
        noise_std: 0.0,
        dropout: 0.0,
        seed: 0,
    };
    let mut rays = c.benchmark_group("sensor_query");
    let worlds: Vec<(usize, World, Vec<Pose>)> = [10, 100, 1_000, 10_000]
        .into_iter()
        .map(|count| {
            let (world, side) = forest(count, 11);
            let mut rng = SplitMix64::new(5);
            let poses = (0..1024)
                .map(|_| {
                    let p = Vector3::new(
                        rng.uniform(-side / 2.0, side / 2.0),
                        rng.uniform(-side / 2.0, side / 2.0),
                        1.5,
                    );
                    (
                        p,
                        quadfmu::math::attitude::quaternion_from_euler(0.05, -0.05, rng.uniform(-3.0, 3.0)),
                    )
                })
                .collect();
            (count, world, poses)
        })
        .collect();
    for (count, world, poses) in &worlds {
        let mut k = 0;
        rays.bench_with_input(BenchmarkId::from_parameter(count), count, |b, _| {
            b.iter(|| {
                let (p, q) = &poses[k % poses.len()];
                k += 1;
                black_box(read_sensors(world, p, q, &config, k as u64))
            })
        });
    }
    rays.finish();
    let mut clearance = c.benchmark_group("clearance");
    for (count, world, poses) in &worlds {
        let mut k = 0;
        clearance.bench_with_input(BenchmarkId::from_parameter(count), count, |b, _| {
            b.iter(|| {
                let (p, _) = &poses[k % poses.len()];
                k += 1;
                black_box(world.clearance(p))
            })
        });
    }
    clearance.finish();
    // DepthSections' sample: 32 x 24 = 768 rays at the same poses, moving at 1 m/s along the
    // heading (the camera looks along the course), reduced to six sections
    let camera = DepthCamera::new(DepthCameraConfig::default()).unwrap();
    let mut depth = c.benchmark_group("depth_camera");
    for (count, world, poses) in &worlds {
        let mut k = 0;
        depth.bench_with_input(BenchmarkId::from_parameter(count), count, |b, _| {
            b.iter(|| {
                let (p, q) = &poses[k % poses.len()];
                k += 1;
                let yaw = quadfmu::math::attitude::euler_zyx(q).z;
                black_box(camera.sample(world, p, q, &Vector3::new(yaw.cos(), yaw.sin(), 0.0)))
            })
        });
    }
    depth.finish();
}

fn safety_filter(c: &mut Criterion) {
    use quadfmu::control::follow::{Discrete, Inputs, Options, Params, SectionInputs, evaluate};
    use quadfmu::control::memory::{MEMORY_CAPACITY, Remembered};
    use quadfmu::control::safety::filter;

    let p = Params::defaults();
    let mut rng = SplitMix64::new(17);
    let points: Vec<[f64; 2]> = (0..MEMORY_CAPACITY)
        .map(|_| {
            let (angle, range) = (rng.uniform(-0.8, 0.8), rng.uniform(0.45, 3.0));
            [range * f64::cos(angle), range * f64::sin(angle)]
        })
        .collect();
    let mut group = c.benchmark_group("safety_filter");
    group.bench_function("full_memory", |b| {
        b.iter(|| {
            black_box(filter(
                black_box([2.0, 0.5]),
                [0.0, 0.0],
                [1.2, 0.1],
                [0.3, 0.0],
                0.05,
                points.iter().copied(),
                4.6,
                &p.safety,
                true,
            ))
        })
    });
    group.finish();
    let mut discrete = Discrete::new(0.0);
    for (slot, point) in discrete.memory.iter_mut().zip(&points) {
        *slot = Remembered {
            x: point[0],
            y: point[1],
            seen: 0.0,
        };
    }
    discrete.memory_count = MEMORY_CAPACITY;
    let x = Inputs {
        time: 0.0,
        position: Vector3::new(0.0, 0.0, 1.5),
        velocity: Vector3::new(1.2, 0.1, 0.0),
        attitude: Quaternion::identity(),
        rates: Vector3::zeros(),
        person: Vector3::new(3.0, 0.0, 0.0),
        person_velocity: [1.2, 0.0],
        person_yaw: 0.0,
        person_yaw_rate: 0.0,
        hits: [[0.0; 3]; 8],
        hit: [false; 8],
        d_min: 5.0,
        sections: SectionInputs::FREE,
        climb: 0.0,
    };
    let mut group = c.benchmark_group("controller_evaluate");
    for (label, options) in [("seed", Options::SEED), ("safe", Options::SAFE)] {
        group.bench_function(label, |b| {
            b.iter(|| black_box(evaluate(&p, &options, black_box(&x), 0.0, [0.0; 2], &discrete, 0.1)))
        });
    }
    group.finish();
}

fn controller_and_closed_loop(c: &mut Criterion) {
    let mut controller = instance("FollowController");
    let mut t = 0.0;
    c.bench_function("controller_step", |b| {
        b.iter(|| {
            controller.do_step(t, 0.002).unwrap();
            t += 0.002;
        })
    });
    let mut closed = instance("PersonFollowing");
    let mut t = 0.0;
    c.bench_function("closed_loop_step", |b| {
        b.iter(|| {
            closed.do_step(t, 0.002).unwrap();
            t += 0.002;
        })
    });
}

/// Every tracking-family member's 2 ms sampled step (one evaluation of the law, the mixer and
/// the estimator, one Euler step) through the Rust FMI layer, at hover on its reference, the
/// estimator off and on; the bar is 1 us. The plant floor of the same run is the ratio's
/// denominator (benches/floor/plant.rs).
fn tracker_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("tracker_step");
    let members = quadfmu::fmus::registry()
        .iter()
        .map(|m| m.identifier)
        .filter(|m| m.ends_with("Tracker"));
    for member in members {
        for estimator in [false, true] {
            let mut law = instance_with(member, &[("wrench_estimator", estimator)]);
            let mut t = 0.0;
            let label = format!("{member}, estimator {}", if estimator { "on" } else { "off" });
            group.bench_function(label, |b| {
                b.iter(|| {
                    law.do_step(t, 0.002).unwrap();
                    t += 0.002;
                })
            });
        }
    }
    group.finish();
}

/// Seed 003's FMUs, one 2 ms Co-Simulation step each through the Rust FMI layer at their start
/// values: the mission (a polynomial evaluation), the holocopter law (its allocation solves a 6 x 6
/// system) and the tilting plant (RK4 at its internal step over the 2 ms).
fn seed003_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("seed003_step");
    for model in ["MissionTrajectory", "HolocopterController", "TiltingQuadrotor"] {
        let mut inst = instance_with(model, &[]);
        let mut t = 0.0;
        group.bench_function(model, |b| {
            b.iter(|| {
                inst.do_step(t, 0.002).unwrap();
                t += 0.002;
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    tracker_step,
    seed003_step,
    plant_rk4_step,
    sensor_queries,
    safety_filter,
    controller_and_closed_loop
);
criterion_main!(benches);
