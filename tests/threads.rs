//! 16 instances of every FMU, stepped on four threads, give bit for bit what the same 16 give
//! one after the other; each instance keeps its own parameters and its own scene.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use common::{Fmu3, Value};
use quadfmu::fmi::types::Status;

const INSTANCES: usize = 16;
const THREADS: usize = 4;

/// Per model: the parameters that make instance `k` differ, the outputs to compare, the steps.
struct Plan {
    model: &'static str,
    settings: fn(usize) -> Vec<(&'static str, Value)>,
    outputs: &'static [&'static str],
    steps: usize,
    h: f64,
}

fn scene(k: usize) -> Value {
    Value::Text(["forest-sparse", "forest-dense", "corridor", "city"][k % 4])
}

const PLANS: [Plan; 5] = [
    Plan {
        model: "Quadrotor",
        settings: |k| {
            vec![
                ("rotor_speed_cmd_2", Value::Real(790.0 + k as f64)),
                ("mass", Value::Real(1.4 + 0.01 * k as f64)),
            ]
        },
        outputs: &["x", "y", "z", "roll", "pitch", "yaw"],
        steps: 300,
        h: 0.01,
    },
    Plan {
        model: "ProximitySensors",
        settings: |k| {
            vec![
                ("scene", scene(k)),
                ("x", Value::Real(-10.0 + 0.7 * k as f64)),
                ("y", Value::Real(0.3 * k as f64)),
                ("range_noise_std", Value::Real(0.01)),
                ("noise_seed", Value::Int(k as i32)),
            ]
        },
        outputs: &["range_N", "range_E", "range_S", "range_W", "d_min", "clearance"],
        steps: 50,
        h: 0.02,
    },
    Plan {
        model: "PersonTarget",
        settings: |k| {
            vec![
                ("scene", scene(k)),
                ("seed", Value::Int(100 + k as i32)),
                ("walk_speed", Value::Real(1.0 + 0.02 * k as f64)),
            ]
        },
        outputs: &["x", "y", "yaw", "speed"],
        steps: 200,
        h: 0.05,
    },
    Plan {
        model: "FollowController",
        settings: |k| {
            vec![
                ("person_x", Value::Real(1.0 + 0.1 * k as f64)),
                ("kp_xy", Value::Real(2.0 + 0.05 * k as f64)),
            ]
        },
        outputs: &[
            "rotor_speed_cmd_1",
            "rotor_speed_cmd_2",
            "roll_des",
            "pitch_des",
            "thrust_cmd",
        ],
        steps: 300,
        h: 0.002,
    },
    Plan {
        model: "PersonFollowing",
        settings: |k| vec![("scene", scene(k)), ("follow_dist", Value::Real(1.0 + 0.05 * k as f64))],
        outputs: &["x", "y", "z", "follow_error", "min_clearance"],
        steps: 100,
        h: 0.02,
    },
];

fn run(plan: &Plan, k: usize) -> Vec<u64> {
    let fmu = Fmu3::of(plan.model, true);
    for (name, value) in (plan.settings)(k) {
        assert_eq!(fmu.set_value(name, &value), Status::OK, "{} {name}", plan.model);
    }
    fmu.initialize();
    let mut trace = Vec::new();
    for n in 0..plan.steps {
        assert_eq!(fmu.step(n as f64 * plan.h, plan.h), Status::OK, "{}", plan.model);
        trace.extend(plan.outputs.iter().map(|o| fmu.get(o).to_bits()));
    }
    trace
}

#[test]
fn sixteen_instances_of_every_fmu_on_four_threads_equal_a_sequential_run() {
    for plan in &PLANS {
        let sequential: Vec<Vec<u64>> = (0..INSTANCES).map(|k| run(plan, k)).collect();
        let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..THREADS)
                .map(|t| {
                    scope.spawn(move || {
                        (t..INSTANCES)
                            .step_by(THREADS)
                            .map(|k| (k, run(plan, k)))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            let mut all: Vec<(usize, Vec<u64>)> = handles.into_iter().flat_map(|h| h.join().unwrap()).collect();
            all.sort_by_key(|(k, _)| *k);
            all.into_iter().map(|(_, trace)| trace).collect()
        });
        assert!(
            sequential == parallel,
            "{}: a threaded run differs from the sequential one",
            plan.model
        );
        // every instance kept its own parameters (and scene): no two traces are the same
        for a in 0..INSTANCES {
            for b in a + 1..INSTANCES {
                assert!(
                    sequential[a] != sequential[b],
                    "{}: instances {a} and {b} gave the same trace",
                    plan.model
                );
            }
        }
    }
}

/// Two threads calling into one instance at once is forbidden by the standard; it used to be
/// a data race (one crash in two tries). Each call now either runs alone or is refused with
/// Error and a logged reason, and the instance works normally afterwards.
#[test]
fn concurrent_calls_into_one_instance_are_refused_not_raced() {
    let fmu = Fmu3::new(true);
    let handle = fmu.handle as usize;
    let mass = common::vr("mass");
    let table = &quadfmu::fmus::by_identifier("Quadrotor").unwrap().variables;
    let all: Vec<u32> = (0..table.len() as u32)
        .filter(|&v| matches!(table[v as usize].kind, quadfmu::model::Kind::Real { .. }))
        .collect();
    let start = std::sync::Barrier::new(2);
    let statuses: Vec<Vec<Status>> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..2)
            .map(|k| {
                let (all, start) = (&all, &start);
                scope.spawn(move || {
                    let h = handle as quadfmu::fmi::types::fmi3Instance;
                    let mut values = vec![0.0; all.len()];
                    start.wait();
                    (0..20_000)
                        .map(|i| unsafe {
                            if (i + k) % 2 == 0 {
                                let value = 1.4 + 1e-6 * i as f64;
                                quadfmu::fmi::fmi3::fmi3SetFloat64(h, &mass, 1, &value, 1)
                            } else {
                                quadfmu::fmi::fmi3::fmi3GetFloat64(
                                    h,
                                    all.as_ptr(),
                                    all.len(),
                                    values.as_mut_ptr(),
                                    values.len(),
                                )
                            }
                        })
                        .collect()
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect()
    });
    let refused = statuses.iter().flatten().filter(|s| **s == Status::Error).count();
    assert!(
        statuses
            .iter()
            .flatten()
            .all(|s| matches!(s, Status::OK | Status::Error))
    );
    let errors = fmu.errors();
    assert_eq!(errors.len(), refused, "one logged reason per refused call");
    let other: Vec<&String> = errors
        .iter()
        .filter(|m| !m.contains("another call into this instance is running"))
        .take(3)
        .collect();
    assert!(other.is_empty(), "{other:?}");
    println!("{refused} of 40000 concurrent calls refused");
    fmu.initialize();
    assert_eq!(fmu.step(0.0, 0.01), Status::OK);
    assert!(fmu.get("z").is_finite());
}
