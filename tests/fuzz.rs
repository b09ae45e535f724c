//! Fuzzing with proptest: random call sequences and arguments through the exported FMI 3 C
//! functions of every FMU, random and mutated scene files into the parser, random and mutated
//! state blobs into the deserializer. Nothing may panic (a panic caught at the C ABI is logged
//! as "internal error", which fails the run), every value read back is finite, and every status
//! is OK, Warning or Error.
//!
//! CI runs the default case count; a long local run:
//! `PROPTEST_CASES=200000 cargo test --release --test fuzz`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use std::ffi::CString;

use common::Fmu3;
use proptest::prelude::*;
use quadfmu::fmi::fmi3::*;
use quadfmu::fmi::types::Status;
use quadfmu::fmus::by_identifier;
use quadfmu::scene::Scene;

const TEXTS: [&str; 6] = [
    "open",
    "forest-sparse",
    "no-such-scene",
    "",
    "/nonexistent/scene.json",
    "body",
];

#[derive(Clone, Debug)]
enum Call {
    SetReal(usize, f64),
    SetText(usize, usize),
    SetBool(usize, bool),
    GetReal(u32),
    Enter(f64, Option<f64>),
    Exit,
    Step(f64),
    StepAt(f64, f64),
    UpdateDiscrete,
    EnterContinuous,
    EnterEvent,
    SetTime(f64),
    SetStates(Vec<f64>),
    Derivatives,
    Directional(usize, usize, f64),
    GetState,
    SetState(usize),
    FreeState(usize),
    Serialize(usize),
    Deserialize(usize, u8),
    Terminate,
    Reset,
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(1e300),
        Just(-1e300),
        Just(1e-300),
        -2.0..2.0f64,
        -1e4..1e4f64,
        any::<f64>(),
    ]
}

/// Step sizes: the special values, and legal steps up to 1 s (a legal 1e4 s step takes ten
/// million substeps: correct, but it would make the fuzzer a benchmark).
fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(0.0),
        Just(-0.01),
        Just(1e300),
        Just(1e-300),
        0.0..1.0f64,
        Just(0.002),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        (0..200usize, number()).prop_map(|(v, x)| Call::SetReal(v, x)),
        (0..200usize, 0..TEXTS.len()).prop_map(|(v, t)| Call::SetText(v, t)),
        (0..200usize, any::<bool>()).prop_map(|(v, b)| Call::SetBool(v, b)),
        (0..220u32).prop_map(Call::GetReal),
        (number(), proptest::option::of(number())).prop_map(|(a, b)| Call::Enter(a, b)),
        Just(Call::Exit),
        step_size().prop_map(Call::Step),
        (0.0..0.5f64, step_size()).prop_map(|(t, h)| Call::StepAt(t, h)),
        Just(Call::UpdateDiscrete),
        Just(Call::EnterContinuous),
        Just(Call::EnterEvent),
        number().prop_map(Call::SetTime),
        proptest::collection::vec(number(), 0..20).prop_map(Call::SetStates),
        Just(Call::Derivatives),
        (0..200usize, 0..200usize, number()).prop_map(|(u, k, s)| Call::Directional(u, k, s)),
        Just(Call::GetState),
        (0..8usize).prop_map(Call::SetState),
        (0..8usize).prop_map(Call::FreeState),
        (0..8usize).prop_map(Call::Serialize),
        (0..4096usize, any::<u8>()).prop_map(|(i, b)| Call::Deserialize(i, b)),
        Just(Call::Terminate),
        Just(Call::Reset),
    ]
}

/// Runs one sequence; returns Err with a description when an invariant breaks.
fn run(model: &'static str, co_simulation: bool, calls: &[Call]) -> Result<(), String> {
    let info = by_identifier(model).unwrap();
    let n_vars = info.variables.len();
    let fmu = Fmu3::of(model, co_simulation);
    let h = fmu.handle;
    let mut states: Vec<*mut std::ffi::c_void> = Vec::new();
    let mut blob: Vec<u8> = Vec::new();
    let mut now = 0.0;
    for c in calls {
        let status = unsafe {
            match c {
                Call::SetReal(v, x) => fmi3SetFloat64(h, &((v % n_vars) as u32), 1, x, 1),
                Call::SetText(v, t) => {
                    let text = CString::new(TEXTS[*t]).unwrap();
                    let p = text.as_ptr();
                    fmi3SetString(h, &((v % n_vars) as u32), 1, &p, 1)
                }
                Call::SetBool(v, b) => fmi3SetBoolean(h, &((v % n_vars) as u32), 1, &u8::from(*b), 1),
                Call::GetReal(vr) => {
                    let mut x = 0.0;
                    let s = fmi3GetFloat64(h, vr, 1, &mut x, 1);
                    if s == Status::OK && !x.is_finite() {
                        return Err(format!("GetFloat64({vr}) gave {x}"));
                    }
                    s
                }
                Call::Enter(start, stop) => {
                    fmi3EnterInitializationMode(h, false, 0.0, *start, stop.is_some(), stop.unwrap_or(0.0))
                }
                Call::Exit => fmi3ExitInitializationMode(h),
                Call::Step(dt) | Call::StepAt(_, dt) => {
                    let t = if let Call::StepAt(t, _) = c { *t } else { now };
                    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let s = fmi3DoStep(h, t, *dt, true, &mut e, &mut term, &mut early, &mut last);
                    if s == Status::OK {
                        now = last;
                    }
                    s
                }
                Call::UpdateDiscrete => {
                    let mut f = [false; 5];
                    let mut next = 0.0;
                    let [a, b, cc, d, e] = &mut f;
                    fmi3UpdateDiscreteStates(h, a, b, cc, d, e, &mut next)
                }
                Call::EnterContinuous => fmi3EnterContinuousTimeMode(h),
                Call::EnterEvent => fmi3EnterEventMode(h),
                Call::SetTime(t) => fmi3SetTime(h, *t),
                Call::SetStates(x) => fmi3SetContinuousStates(h, x.as_ptr(), x.len()),
                Call::Derivatives => {
                    let n = info.states.len();
                    let mut d = vec![0.0; n];
                    let s = fmi3GetContinuousStateDerivatives(h, d.as_mut_ptr(), n);
                    if s == Status::OK && d.iter().any(|x| !x.is_finite()) {
                        return Err(format!("derivatives {d:?}"));
                    }
                    s
                }
                Call::Directional(u, k, seed) => {
                    let (u, k) = ((u % n_vars) as u32, (k % n_vars) as u32);
                    let mut out = 0.0;
                    fmi3GetDirectionalDerivative(h, &u, 1, &k, 1, seed, 1, &mut out, 1)
                }
                Call::GetState => {
                    let mut s = std::ptr::null_mut();
                    let status = fmi3GetFMUState(h, &mut s);
                    if status == Status::OK {
                        states.push(s);
                    }
                    status
                }
                Call::SetState(i) => match states.get(*i % states.len().max(1)) {
                    Some(&s) => fmi3SetFMUState(h, s),
                    None => fmi3SetFMUState(h, std::ptr::null_mut()),
                },
                Call::FreeState(i) => {
                    // the importer keeps its copy of the pointer: later uses are stale
                    let mut s = states
                        .get(*i % states.len().max(1))
                        .copied()
                        .unwrap_or(std::ptr::null_mut());
                    fmi3FreeFMUState(h, &mut s)
                }
                Call::Serialize(i) => {
                    let s = states
                        .get(*i % states.len().max(1))
                        .copied()
                        .unwrap_or(std::ptr::null_mut());
                    let mut size = 0;
                    let status = fmi3SerializedFMUStateSize(h, s, &mut size);
                    if status == Status::OK {
                        blob = vec![0; size];
                        fmi3SerializeFMUState(h, s, blob.as_mut_ptr(), size)
                    } else {
                        status
                    }
                }
                Call::Deserialize(i, b) => {
                    let mut data = blob.clone();
                    if !data.is_empty() {
                        let at = i % data.len();
                        data[at] ^= b;
                        if b % 3 == 0 {
                            data.truncate(at);
                        }
                    }
                    let mut s = std::ptr::null_mut();
                    let status = fmi3DeserializeFMUState(h, data.as_ptr(), data.len(), &mut s);
                    if status == Status::OK {
                        states.push(s);
                    }
                    status
                }
                Call::Terminate => fmi3Terminate(h),
                Call::Reset => fmi3Reset(h),
            }
        };
        if !matches!(status, Status::OK | Status::Warning | Status::Error) {
            return Err(format!("{c:?} returned {status:?}"));
        }
        let log = fmu.log.0.lock().unwrap();
        if let Some((_, m)) = log.iter().find(|(_, m)| m.contains("internal error")) {
            return Err(format!("{c:?}: a panic reached the C ABI: {m}"));
        }
    }
    Ok(())
}

/// Magnitudes at and past every limit of the scene format (1e-6 .. 1e6 m), and the finite
/// extremes that overflowed max - min inside the old path search.
fn magnitude() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(1e-300),
        Just(1e-9),
        Just(1e-6),
        Just(0.3),
        Just(30.0),
        Just(1e6),
        Just(1.0000001e6),
        Just(1e7),
        Just(1e308),
        0.0..1e3f64,
    ]
}

/// A scene file's text with extreme but finite geometry.
fn extreme_scene() -> impl Strategy<Value = String> {
    let obstacle = (0..3usize, -1.0..1.0f64, -1.0..1.0f64, magnitude(), magnitude(), magnitude()).prop_map(
        |(kind, u, v, scale, size, height)| match kind {
            0 => format!(
                r#"{{"type": "cylinder", "center": [{:e}, {:e}], "radius": {size:e}, "height": {height:e}}}"#,
                u * scale,
                v * scale
            ),
            1 => format!(
                r#"{{"type": "box", "center": [{:e}, {:e}, 1.0], "half_extents": [{size:e}, {height:e}, 1.0], "yaw": {u:e}}}"#,
                u * scale,
                v * scale
            ),
            _ => format!(
                r#"{{"type": "sphere", "center": [{:e}, {:e}, 2.0], "radius": {size:e}}}"#,
                u * scale,
                v * scale
            ),
        },
    );
    (
        magnitude(),
        proptest::collection::vec(obstacle, 0..6),
        -1.0..1.0f64,
        magnitude(),
    )
        .prop_map(|(half, obstacles, at, reach)| {
            let (start, goal) = (-(at.abs() * reach).min(half * 0.9), (at.abs() * reach).min(half * 0.9));
            format!(
                r#"{{"name": "fuzz", "bounds": {{"min": [{:e}, {:e}, 0.0], "max": [{half:e}, {half:e}, 10.0]}},
"obstacles": [{}], "person": {{"start": [{start:e}, 0.0], "goal": [{goal:e}, 0.0], "seed": 1, "speed": 1.0}},
"drone": {{"start": [{start:e}, 0.0, 1.5], "yaw": 0.0}}}}"#,
                -half,
                -half,
                obstacles.join(", ")
            )
        })
}

/// Loads `scene` into `model` with the settings, initializes and steps; Err when a panic was
/// caught at the C ABI (the log says "internal error") or a status is not OK/Warning/Error.
fn run_scene(model: &'static str, scene: &str, settings: &[(usize, f64)]) -> Result<(), String> {
    let path = std::env::temp_dir().join(format!("quadfmu-fuzz-{}-{model}.json", std::process::id()));
    std::fs::write(&path, scene).unwrap();
    let fmu = Fmu3::of(model, true);
    let reals: Vec<usize> = by_identifier(model)
        .unwrap()
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            matches!(v.kind, quadfmu::model::Kind::Real { .. }) && v.causality == quadfmu::model::Causality::Parameter
        })
        .map(|(i, _)| i)
        .collect();
    fmu.set_value(
        "scene",
        &common::Value::Text(Box::leak(path.display().to_string().into_boxed_str())),
    );
    if model == "PersonTarget" {
        fmu.set("plan_time_limit", 0.2);
    }
    let mut statuses = Vec::new();
    for &(k, x) in settings {
        let vr = reals[k % reals.len()] as u32;
        statuses.push(unsafe { fmi3SetFloat64(fmu.handle, &vr, 1, &x, 1) });
    }
    unsafe {
        statuses.push(fmi3EnterInitializationMode(fmu.handle, false, 0.0, 0.0, false, 0.0));
        statuses.push(fmi3ExitInitializationMode(fmu.handle));
    }
    for k in 0..5 {
        statuses.push(fmu.step(k as f64 * 0.02, 0.02));
    }
    if let Some(s) = statuses
        .iter()
        .find(|s| !matches!(s, Status::OK | Status::Warning | Status::Error))
    {
        return Err(format!("status {s:?}"));
    }
    let log = fmu.log.0.lock().unwrap();
    match log.iter().find(|(_, m)| m.contains("internal error")) {
        Some((_, m)) => Err(format!("a panic was caught at the C ABI: {m}")),
        None => Ok(()),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { max_shrink_iters: 2000, ..ProptestConfig::default() })]

    /// Scene files and parameters: no dependency ever panics (each caught panic is logged as
    /// "internal error"; the count must be 0).
    #[test]
    fn extreme_scenes_and_parameters_never_panic(
        model in 0..3usize,
        scene in extreme_scene(),
        settings in proptest::collection::vec((0..100usize, number()), 0..6),
    ) {
        let model = ["PersonTarget", "ProximitySensors", "PersonFollowing"][model];
        prop_assert_eq!(run_scene(model, &scene, &settings), Ok(()));
    }

    #[test]
    fn random_call_sequences_never_panic_or_return_garbage(
        model in 0..60usize,
        co_simulation in any::<bool>(),
        calls in proptest::collection::vec(call(), 1..40),
    ) {
        let models = common::models();
        let model = models[model % models.len()];
        let co_simulation = co_simulation || !by_identifier(model).unwrap().model_exchange;
        prop_assert_eq!(run(model, co_simulation, &calls), Ok(()));
    }

    #[test]
    fn sequences_that_initialize_first_reach_deep_states(
        model in 0..60usize,
        calls in proptest::collection::vec(call(), 1..40),
    ) {
        let mut all = vec![Call::Enter(0.0, None), Call::Exit];
        all.extend(calls);
        let models = common::models();
        prop_assert_eq!(run(models[model % models.len()], true, &all), Ok(()));
    }

    #[test]
    fn random_text_never_panics_the_scene_parser(text in "\\PC{0,400}") {
        let _ = Scene::from_json(&text, "fuzz.json");
    }

    #[test]
    fn mutated_scenes_never_panic_the_scene_parser(at in 0..4000usize, with in "\\PC{0,8}", cut in any::<bool>()) {
        let original = include_str!("../scenes/forest-sparse.json");
        let at = (0..=at.min(original.len())).rev().find(|&i| original.is_char_boundary(i)).unwrap_or(0);
        let (head, tail) = (original.get(..at).unwrap_or(""), original.get(at..).unwrap_or(""));
        let text = if cut { head.to_owned() } else { format!("{head}{with}{tail}") };
        let _ = Scene::from_json(&text, "fuzz.json");
    }

    #[test]
    fn random_bytes_are_refused_by_the_state_deserializer(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        let fmu = Fmu3::of("Quadrotor", true);
        fmu.initialize();
        let mut s = std::ptr::null_mut();
        let status = unsafe { fmi3DeserializeFMUState(fmu.handle, bytes.as_ptr(), bytes.len(), &mut s) };
        prop_assert_eq!(status, Status::Error);
        prop_assert!(s.is_null());
    }
}
