//! No FMU allocates in a Co-Simulation step, nor when an importer reads its numeric values
//! after the step: a counting global allocator (per thread) counts every allocation while a
//! window of doSteps runs, after a warm-up in which the working buffers grow once.
//!
//! Covered, each in FMI 3 and FMI 2 at the default experiment's step size: every FMU of the
//! registry with its default parameters (200 steps); PersonFollowing in the dense forest
//! (12 s, 6000 steps: the safety filter acts, the blocked logic runs at every sample); and
//! FollowController fed a cluttered field of hits every step (200 steps: the memory full and
//! replacing points, a door narrower than the drone on the trail ahead, so it blocks). The
//! reads are every Float64, Int32 and Boolean variable; strings are not read (a string
//! getter copies the value out, by design).
//!
//! The one exception: NmpcController's solver allocates one workspace per solve (see the test).
//!
//! To see where an allocation comes from: `ALLOCATION_BACKTRACE=1 cargo test --release --test
//! allocations -- --nocapture` prints a backtrace of each counted allocation.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::backtrace::Backtrace;
use std::cell::Cell;

use quadfmu::control::memory::MEMORY_CAPACITY;
use quadfmu::fmi::instance::{Instance, TypeTag};
use quadfmu::fmi::types::{Interface, Version};
use quadfmu::fmus::{by_identifier, registry};
use quadfmu::model::{Causality, Kind, ModelInfo, Value};

/// The system allocator, counting the allocations of the threads that ask it to.
struct Counting;

thread_local! {
    /// Whether this thread counts its allocations now.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// The allocations counted on this thread.
    static COUNT: Cell<usize> = const { Cell::new(0) };
    /// Print a backtrace of each counted allocation.
    static TRACE: Cell<bool> = const { Cell::new(false) };
    /// Inside the allocator's own work (a backtrace allocates): not counted.
    static INSIDE: Cell<bool> = const { Cell::new(false) };
}

/// Counts one allocation if this thread is counting (and prints where it came from when asked).
fn note() {
    let counting = COUNTING.try_with(Cell::get).unwrap_or(false) && !INSIDE.try_with(Cell::get).unwrap_or(true);
    if !counting {
        return;
    }
    COUNT.with(|c| c.set(c.get() + 1));
    if TRACE.with(Cell::get) {
        INSIDE.with(|inside| inside.set(true));
        eprintln!("allocation:\n{}", Backtrace::force_capture());
        INSIDE.with(|inside| inside.set(false));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    TRACE.with(|t| t.set(std::env::var_os("ALLOCATION_BACKTRACE").is_some()));
    let before = COUNT.with(Cell::get);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(Cell::get) - before
}

/// Steps of the warm-up, in which buffers may grow once.
const WARM_UP: usize = 10;
/// Steps counted.
const COUNTED: usize = 200;

/// A Co-Simulation instance of `info` in `version`, with `settings` applied, initialized and
/// in step mode, logging off; the repository root is its resources folder.
fn instance(info: &'static ModelInfo, version: Version, settings: &[(&str, Value)]) -> Instance {
    let mut inst = common::initializing(info, version, Interface::CoSimulation, "alloc");
    for (name, value) in settings {
        let vr = vr(info, name);
        let tag = match value {
            Value::Real(_) => TypeTag::Float64,
            Value::Integer(_) => TypeTag::Int32,
            Value::Boolean(_) => TypeTag::Boolean,
            Value::String(_) => TypeTag::String,
        };
        inst.set(&[vr], tag, std::slice::from_ref(value), Clone::clone).unwrap();
    }
    inst.exit_initialization().unwrap();
    inst
}

/// The value reference of `name` in `info`.
fn vr(info: &ModelInfo, name: &str) -> u32 {
    let index = info.variables.iter().position(|v| v.name == name);
    index.unwrap_or_else(|| panic!("{} has no variable {name}", info.identifier)) as u32
}

/// The value references of every output, parameter and local of `info` of type `tag`: what an
/// importer reads after a step (plotting, recording).
fn readable(info: &ModelInfo, tag: TypeTag) -> Vec<u32> {
    let of_type = |kind: &Kind| match tag {
        TypeTag::Float64 => matches!(kind, Kind::Real { .. }),
        TypeTag::Int32 => matches!(kind, Kind::Integer { .. }),
        TypeTag::Boolean => matches!(kind, Kind::Boolean { .. }),
        _ => false,
    };
    (0..info.variables.len())
        .filter(|&k| of_type(&info.variables[k].kind) && info.variables[k].causality != Causality::Independent)
        .map(|k| k as u32)
        .collect()
}

/// The numeric values an importer reads every step, each into its own buffer.
struct Reads {
    reals: (Vec<u32>, Vec<f64>),
    integers: (Vec<u32>, Vec<i32>),
    booleans: (Vec<u32>, Vec<bool>),
}

impl Reads {
    fn of(info: &ModelInfo) -> Self {
        let buffer = |tag| {
            let vrs = readable(info, tag);
            let n = vrs.len();
            (vrs, n)
        };
        let ((r, nr), (i, ni), (b, nb)) = (
            buffer(TypeTag::Float64),
            buffer(TypeTag::Int32),
            buffer(TypeTag::Boolean),
        );
        Self {
            reals: (r, vec![0.0; nr]),
            integers: (i, vec![0; ni]),
            booleans: (b, vec![false; nb]),
        }
    }

    /// Reads every value, as fmi3GetFloat64 / GetInt32 / GetBoolean do.
    fn read(&mut self, inst: &mut Instance) {
        let (vrs, out) = &mut self.reals;
        inst.get(vrs, TypeTag::Float64, |k, v| {
            if let Value::Real(x) = v {
                out[k] = x;
            }
        })
        .unwrap();
        let (vrs, out) = &mut self.integers;
        inst.get(vrs, TypeTag::Int32, |k, v| {
            if let Value::Integer(x) = v {
                out[k] = x;
            }
        })
        .unwrap();
        let (vrs, out) = &mut self.booleans;
        inst.get(vrs, TypeTag::Boolean, |k, v| {
            if let Value::Boolean(x) = v {
                out[k] = x;
            }
        })
        .unwrap();
    }
}

/// What an importer sets before each step.
trait Importer {
    fn set_inputs(&mut self, _inst: &mut Instance, _step: usize) {}
}

/// The inputs keep their start values.
struct Held;
impl Importer for Held {}

/// The allocations of a run: in the doSteps, in the reads, in the setting of inputs.
#[derive(Debug, Default, PartialEq)]
struct Counts {
    steps: usize,
    reads: usize,
    inputs: usize,
}

/// Warms `inst` up ([`WARM_UP`] steps), then counts the allocations of `counted` steps of `h`.
fn run(inst: &mut Instance, h: f64, counted: usize, importer: &mut dyn Importer) -> Counts {
    run_after(inst, h, counted, importer, &mut |_| {})
}

/// [`run`], calling `warmed` on the instance between the warm-up and the counted steps.
fn run_after(
    inst: &mut Instance,
    h: f64,
    counted: usize,
    importer: &mut dyn Importer,
    warmed: &mut dyn FnMut(&Instance),
) -> Counts {
    let mut reads = Reads::of(inst.info);
    let mut t = inst.store.time();
    let mut step = |inst: &mut Instance, k: usize, counts: &mut Counts| {
        counts.inputs += allocations(|| importer.set_inputs(inst, k));
        counts.steps += allocations(|| {
            inst.do_step(t, h).unwrap();
        });
        counts.reads += allocations(|| reads.read(inst));
        t += h;
    };
    let mut warm = Counts::default();
    for k in 0..WARM_UP {
        step(inst, k, &mut warm);
    }
    warmed(inst);
    let mut counts = Counts::default();
    for k in WARM_UP..WARM_UP + counted {
        step(inst, k, &mut counts);
    }
    counts
}

/// Both versions, FMI 3 first.
const VERSIONS: [Version; 2] = [Version::Fmi3, Version::Fmi2];

#[test]
fn no_fmu_allocates_in_a_step_or_a_read_with_its_default_parameters() {
    for info in registry() {
        for version in VERSIONS {
            let mut inst = instance(info, version, &[]);
            let h = info.default_experiment.step_size;
            let solves = info.variables.iter().position(|v| v.name == "nmpc_solves");
            let mut before = None;
            let counts = run_after(&mut inst, h, COUNTED, &mut Held, &mut |inst| {
                before = solves.map(|i| inst.store.integers[i]);
            });
            // NmpcController: optimization_engine's PANOC allocates one workspace per solve
            // (its Lipschitz estimate at start-up, DECISIONS f64, freed before the solve
            // returns), so at most one per solve of the counted steps; nothing else. Every
            // other FMU: nothing.
            let allowed = match (solves, before) {
                (Some(i), Some(before)) => (inst.store.integers[i] - before) as usize,
                _ => 0,
            };
            let within = Counts {
                steps: counts.steps.min(allowed),
                ..Counts::default()
            };
            assert_eq!(
                counts, within,
                "{} ({version:?}): allocations in {COUNTED} steps of {h} s ({allowed} allowed: one per solve)",
                info.identifier
            );
            assert!(
                solves.is_none() || allowed >= 40,
                "{}: {allowed} solves",
                info.identifier
            );
        }
    }
}

#[test]
fn the_closed_loop_in_the_dense_forest_allocates_nothing() {
    let info = by_identifier("PersonFollowing").unwrap();
    let h = info.default_experiment.step_size;
    let counted = (12.0 / h) as usize;
    for version in VERSIONS {
        let mut inst = instance(info, version, &[("scene", Value::String("forest-dense".to_owned()))]);
        let counts = run(&mut inst, h, counted, &mut Held);
        assert_eq!(
            counts,
            Counts::default(),
            "PersonFollowing ({version:?}) in forest-dense"
        );
        // the safety filter acted in the window (3.8 s of the 12)
        let active = inst.store.reals[vr(info, "filter_active_time") as usize];
        assert!(active > 1.0, "the filter acted for only {active} s ({version:?})");
    }
}

/// FollowController in clutter: the drone at (-0.8, 0) behind the person at (1.2, 0), a door
/// 0.6 m wide (posts at (-0.4, +-0.3)) on the trail ahead, and six rays reporting a new point
/// 1 to 4 m away each step, so the memory fills and then replaces its farthest points.
struct Clutter {
    flags: Vec<u32>,
    points: Vec<u32>,
    values: Vec<f64>,
}

impl Clutter {
    const DRONE: [f64; 2] = [-0.8, 0.0];
    const DOOR: [[f64; 2]; 2] = [[-0.4, 0.3], [-0.4, -0.3]];

    fn new(inst: &mut Instance) -> Self {
        let info = inst.info;
        let rays = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
        let flags: Vec<u32> = rays.iter().map(|r| vr(info, &format!("hit_{r}"))).collect();
        let points = rays
            .iter()
            .flat_map(|r| ["x", "y", "z"].map(|axis| vr(info, &format!("hit_{r}_{axis}"))))
            .collect();
        let drone = [vr(info, "x"), vr(info, "y")];
        inst.set(&drone, TypeTag::Float64, &Self::DRONE, |x| Value::Real(*x))
            .unwrap();
        inst.set(&flags, TypeTag::Boolean, &[true; 8], |b| Value::Boolean(*b))
            .unwrap();
        Self {
            flags,
            points,
            values: vec![0.0; 24],
        }
    }
}

impl Importer for Clutter {
    fn set_inputs(&mut self, inst: &mut Instance, step: usize) {
        for ray in 0..8 {
            let point = match ray {
                0 | 1 => Self::DOOR[ray],
                _ => {
                    let k = (step * 6 + ray) as f64;
                    let angle = k * 2.399_963_229_728_653; // the golden angle: no two alike
                    let r = 1.0 + 3.0 * (k * 0.618_033_988_749_895).fract();
                    [Self::DRONE[0] + r * angle.cos(), Self::DRONE[1] + r * angle.sin()]
                }
            };
            self.values[3 * ray..3 * ray + 3].copy_from_slice(&[point[0], point[1], 1.5]);
        }
        inst.set(&self.points, TypeTag::Float64, &self.values, |x| Value::Real(*x))
            .unwrap();
        inst.set(&self.flags, TypeTag::Boolean, &[true; 8], |b| Value::Boolean(*b))
            .unwrap();
    }
}

#[test]
fn the_controller_in_clutter_allocates_nothing() {
    let info = by_identifier("FollowController").unwrap();
    for version in VERSIONS {
        let mut inst = instance(info, version, &[]);
        let mut clutter = Clutter::new(&mut inst);
        let h = info.default_experiment.step_size;
        let counts = run(&mut inst, h, COUNTED, &mut clutter);
        assert_eq!(counts, Counts::default(), "FollowController ({version:?}) in clutter");
        let count = inst.store.integers[vr(info, "memory_count") as usize];
        assert_eq!(count as usize, MEMORY_CAPACITY, "the memory is full ({version:?})");
        assert!(
            inst.store.booleans[vr(info, "blocked") as usize],
            "the door blocks ({version:?})"
        );
    }
}
