//! Scaling (issue 22 item 5): `cargo bench --bench scaling [-- --quick] [-- --out FILE]`.
//!
//! One process measures the floor (`floor/plant.rs`, the plant's 1 ms RK4 step by hand on f64
//! arrays: the minimum over repetitions of many steps), then the closed loop: the
//! PersonFollowing composite FMU (person, sensors, FollowController with the safety filter,
//! plant) driven through the Rust FMI layer (`Instance`), `doStep(t, 0.1)` (50 exchanges of
//! 2 ms per call, each with two 1 ms plant steps), the person walking its route as a closed
//! loop (`loop_walk`), so that it never arrives.
//!
//! - Against the scenario length: forest-sparse flown 10 s, 60 s, 600 s and 3600 s.
//! - Against the obstacle count: forests of 10 to 10,000 pillars at 0.03 /m² (the field grows
//!   with the count; the person's route is the same 30 m chord through the middle, shorter
//!   only where the field is), each flown 60 s; the scene's parse + hierarchy and the whole
//!   initialization (every unit's scene load and the person's RRT-Connect plan) apart.
//!
//! Every figure is also a ratio to the floor of the same run. The tables go to stdout and to
//! `results/scaling.md` (or `--out FILE`). `--quick` is the smoke run of `tests/scaling.rs`:
//! the same tables from short flights. Other arguments (cargo's `--bench`) are ignored.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "floor/plant.rs"]
mod plant;

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use quadfmu::fmi::instance::{Instance, TypeTag};
use quadfmu::fmi::logger::{Callback, Logger};
use quadfmu::fmi::sequence::Mode;
use quadfmu::fmi::types::{Interface, Version};
use quadfmu::fmus::by_identifier;
use quadfmu::math::rng::SplitMix64;
use quadfmu::model::Value;
use quadfmu::scene::{Bounds, DroneStart, Obstacle, PersonWalk, Scene, World};

/// The exchange step of PersonFollowing and the plant's internal step [s].
pub const EXCHANGE: f64 = 0.002;
pub const PHYSICS_STEP: f64 = 0.001;
/// The communication step of the measured runs [s].
pub const COMMUNICATION_STEP: f64 = 0.1;
/// Pillars per square metre of the obstacle-count forests (forest-sparse's density).
pub const DENSITY: f64 = 0.03;

/// What to run: the full measurement or the smoke run.
#[derive(Clone, Debug)]
pub struct Options {
    pub quick: bool,
    pub out: Option<PathBuf>,
}

impl Options {
    /// From the command line: `--quick`, `--out FILE`; anything else is ignored.
    pub fn parse(args: impl IntoIterator<Item = String>) -> Self {
        let mut options = Self {
            quick: false,
            out: Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("results/scaling.md")),
        };
        let mut args = args.into_iter();
        while let Some(arg) = args.next() {
            match arg.as_str() {
                "--quick" => options.quick = true,
                "--out" => options.out = args.next().map(PathBuf::from),
                _ => {}
            }
        }
        options
    }

    /// Floor: repetitions x steps.
    fn floor_plan(&self) -> (usize, usize) {
        if self.quick { (3, 20_000) } else { (9, 200_000) }
    }

    /// The scenario lengths [s] and the repetitions of each (the minimum is kept).
    fn lengths(&self) -> Vec<(f64, usize)> {
        if self.quick {
            vec![(0.2, 1), (0.5, 1), (1.0, 1), (2.0, 1)]
        } else {
            vec![(10.0, 3), (60.0, 3), (600.0, 2), (3600.0, 1)]
        }
    }

    /// The flight of each obstacle count [s] and its repetitions.
    fn count_flight(&self) -> (f64, usize) {
        if self.quick { (0.5, 1) } else { (60.0, 2) }
    }
}

/// The obstacle counts of the second table.
pub const COUNTS: [usize; 4] = [10, 100, 1_000, 10_000];

/// One closed-loop flight.
#[derive(Clone, Debug)]
pub struct Flight {
    /// Simulated time [s].
    pub simulated: f64,
    /// Wall time of the doStep calls [s] (the minimum over the repetitions).
    pub wall: f64,
    /// Wall time of the initialization (enter .. exitInitializationMode) [s].
    pub init: f64,
    /// Resident memory growth over the stepping [KiB] (of the last repetition; None without /proc).
    pub rss_growth_kib: Option<i64>,
    /// The smallest clearance of the flight [m] and whether the drone met an obstacle.
    pub min_clearance: f64,
    pub collision: bool,
    /// The person's distance from its start at the end [m] (it walks on: not stuck).
    pub person_moved: f64,
}

impl Flight {
    pub fn exchanges(&self) -> f64 {
        (self.simulated / EXCHANGE).round()
    }

    pub fn physics_steps(&self) -> f64 {
        (self.simulated / PHYSICS_STEP).round()
    }

    pub fn us_per_exchange(&self) -> f64 {
        self.wall / self.exchanges() * 1e6
    }

    pub fn steps_per_second(&self) -> f64 {
        self.physics_steps() / self.wall
    }

    pub fn real_time_factor(&self) -> f64 {
        self.simulated / self.wall
    }

    /// The cost of one physics step (the exchange's cost over its two plant steps) against one
    /// floor step.
    pub fn floor_ratio(&self, floor_ns: f64) -> f64 {
        self.wall / self.physics_steps() * 1e9 / floor_ns
    }
}

/// One row of the obstacle-count table.
#[derive(Clone, Debug)]
pub struct CountRow {
    pub pillars: usize,
    /// The field's side [m] and the person's route length [m].
    pub side: f64,
    pub route: f64,
    /// Scene::from_file + World::new (the parse and the hierarchy, once) [s].
    pub parse_and_bvh: f64,
    pub flight: Flight,
}

/// Everything one run measured.
#[derive(Clone, Debug)]
pub struct Report {
    pub quick: bool,
    /// The floor step [ns] (minimum over the repetitions) and how it was taken.
    pub floor_ns: f64,
    pub floor_plan: (usize, usize),
    pub lengths: Vec<Flight>,
    /// 60 s (the quick run: its second length) with doStep(h = 2 ms), as `closed_loop_step`.
    pub small_steps: Flight,
    /// 600 s (quick: its third length) with loop_walk off: the person arrives (about 30 s in
    /// forest-sparse) and stands, the drone holding by it.
    pub arrived: Flight,
    pub counts: Vec<CountRow>,
    pub markdown: String,
}

fn vr(name: &str) -> u32 {
    let info = by_identifier("PersonFollowing").unwrap();
    info.variables.iter().position(|v| v.name == name).unwrap() as u32
}

fn read_real(inst: &mut Instance, name: &str) -> f64 {
    let mut out = f64::NAN;
    inst.get(&[vr(name)], TypeTag::Float64, |_, v| {
        if let Value::Real(x) = v {
            out = x;
        }
    })
    .unwrap();
    out
}

fn read_flag(inst: &mut Instance, name: &str) -> bool {
    let mut out = false;
    inst.get(&[vr(name)], TypeTag::Boolean, |_, v| {
        if let Value::Boolean(x) = v {
            out = x;
        }
    })
    .unwrap();
    out
}

/// This process's resident memory [KiB], from /proc/self/status.
fn rss_kib() -> Option<i64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Flies PersonFollowing in `scene` (a bundled name or a path) for `stop` seconds in doStep
/// calls of `h`, with `loop_walk` (the measured runs: on); the minimum wall time over
/// `repetitions`.
pub fn fly(scene: &str, stop: f64, h: f64, repetitions: usize, loop_walk: bool) -> Flight {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let info = by_identifier("PersonFollowing").unwrap();
    let calls = (stop / h).round() as usize;
    assert!(
        (calls as f64 * h - stop).abs() < 1e-9,
        "{stop} s is not a whole number of {h} s steps"
    );
    let mut best: Option<Flight> = None;
    for _ in 0..repetitions.max(1) {
        let logger = Logger::new(
            Callback::Fmi3 {
                log_message: None,
                environment: std::ptr::null_mut(),
            },
            "PersonFollowing",
            false,
        );
        let mut inst = Instance::new(
            info,
            Version::Fmi3,
            Interface::CoSimulation,
            "scaling",
            logger,
            Some(root.clone()),
        );
        let started = Instant::now();
        inst.setup_experiment(0.0, Some(stop), None).unwrap();
        inst.enter(Mode::InitializationMode);
        inst.set(
            &[vr("scene")],
            TypeTag::String,
            &[Value::String(scene.to_owned())],
            Clone::clone,
        )
        .unwrap();
        inst.set(
            &[vr("loop_walk")],
            TypeTag::Boolean,
            &[Value::Boolean(loop_walk)],
            Clone::clone,
        )
        .unwrap();
        inst.exit_initialization()
            .unwrap_or_else(|e| panic!("PersonFollowing in {scene}: {e}"));
        let init = started.elapsed().as_secs_f64();
        let person_start = (read_real(&mut inst, "person_x"), read_real(&mut inst, "person_y"));
        let rss_before = rss_kib();
        let started = Instant::now();
        for k in 0..calls {
            inst.do_step(k as f64 * h, h).unwrap();
        }
        let wall = started.elapsed().as_secs_f64();
        let rss_growth_kib = rss_kib().zip(rss_before).map(|(after, before)| after - before);
        let person_end = (read_real(&mut inst, "person_x"), read_real(&mut inst, "person_y"));
        let flight = Flight {
            simulated: stop,
            wall,
            init,
            rss_growth_kib,
            min_clearance: read_real(&mut inst, "min_clearance"),
            collision: read_flag(&mut inst, "collision"),
            person_moved: (person_end.0 - person_start.0).hypot(person_end.1 - person_start.1),
        };
        best = Some(match best {
            Some(b) if b.wall <= flight.wall => Flight {
                init: b.init.min(flight.init),
                rss_growth_kib: flight.rss_growth_kib,
                ..b
            },
            Some(b) => Flight {
                init: b.init.min(flight.init),
                ..flight
            },
            None => flight,
        });
    }
    best.unwrap()
}

/// The clear lane along the person's route: no pillar surface within this distance of the
/// line from the drone's start to the goal [m]. Without it the person's RRT-Connect plan, which
/// samples the whole field and tests each sample against every obstacle, passes PersonTarget's
/// 5 s plan_time_limit at 10,000 pillars (34,000 clearance tests of 10,000 obstacles each in a
/// 577 m field); with it the plan is a straight connect, the same few tests at every count.
pub const LANE: f64 = 1.0;

/// A forest of `count` pillars at [`DENSITY`] on a square field (radius 0.3-0.5 m, 4 m high,
/// at least 1.5 m apart: forest-sparse's spec; dart throwing with a hash grid), the person
/// walking a chord of at most 30 m through the middle along x, the drone 1.2 m behind it at
/// 1.5 m, no pillar within 2 m of the three points nor within [`LANE`] of the route. Returns
/// the scene and the route length.
pub fn forest(count: usize, seed: u64) -> (Scene, f64) {
    let (radius, gap, height, keep_out) = ((0.3, 0.5), 1.5, 4.0, 2.0);
    let side = (count as f64 / DENSITY).sqrt();
    let half = side / 2.0;
    let route = (side - 6.0).min(30.0);
    let (start, goal) = ([-route / 2.0, 0.0], [route / 2.0, 0.0]);
    let drone = [start[0] - 1.2, 0.0, 1.5];
    let keep = [start, goal, [drone[0], drone[1]]];
    let cell = 2.0 * radius.1 + gap;
    let cells = (side / cell).ceil() as usize + 1;
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); cells * cells];
    let mut pillars: Vec<(f64, f64, f64)> = Vec::with_capacity(count);
    let mut rng = SplitMix64::new(seed);
    let mut draws = 0usize;
    while pillars.len() < count {
        draws += 1;
        assert!(draws < 1000 * count, "placed only {} of {count} pillars", pillars.len());
        let r = rng.uniform(radius.0, radius.1);
        let (x, y) = (rng.uniform(-half + r, half - r), rng.uniform(-half + r, half - r));
        let (ci, cj) = (((x + half) / cell) as usize, ((y + half) / cell) as usize);
        // distance from the lane's line segment (along x, at y = 0)
        let lane = (x - x.clamp(drone[0], goal[0])).hypot(y);
        let clear_of_keep = keep.iter().all(|k| (x - k[0]).hypot(y - k[1]) >= keep_out + r) && lane >= LANE + r;
        let clear_of_pillars = (ci.saturating_sub(1)..=(ci + 1).min(cells - 1)).all(|i| {
            (cj.saturating_sub(1)..=(cj + 1).min(cells - 1)).all(|j| {
                grid[i * cells + j]
                    .iter()
                    .all(|&k| (x - pillars[k].0).hypot(y - pillars[k].1) - r - pillars[k].2 >= gap)
            })
        });
        if clear_of_keep && clear_of_pillars {
            grid[ci * cells + cj].push(pillars.len());
            pillars.push((x, y, r));
        }
    }
    let scene = Scene {
        name: format!("scaling-forest-{count}"),
        bounds: Bounds {
            min: [-half, -half, 0.0],
            max: [half, half, 6.0],
        },
        obstacles: pillars
            .into_iter()
            .map(|(x, y, r)| Obstacle::Cylinder {
                center: [x, y],
                radius: r,
                height,
            })
            .collect(),
        person: PersonWalk {
            start,
            goal,
            seed: 5678,
            speed: 1.0,
        },
        drone: DroneStart { start: drone, yaw: 0.0 },
        route: Vec::new(),
    };
    scene.validate(&scene.name).unwrap();
    (scene, route)
}

/// The obstacle-count rows: each forest written to a temporary file and flown by path.
fn count_rows(options: &Options) -> Vec<CountRow> {
    let (stop, repetitions) = options.count_flight();
    let directory = std::env::temp_dir().join(format!("quadfmu-scaling-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let rows = COUNTS
        .iter()
        .map(|&count| {
            let (scene, route) = forest(count, 11);
            let side = scene.bounds.max[0] - scene.bounds.min[0];
            let path = directory.join(format!("forest-{count}.json"));
            std::fs::write(&path, scene.to_json()).unwrap();
            let started = Instant::now();
            let world = World::new(Scene::from_file(&path).unwrap());
            let parse_and_bvh = started.elapsed().as_secs_f64();
            drop(black_box(world));
            let flight = fly(path.to_str().unwrap(), stop, COMMUNICATION_STEP, repetitions, true);
            CountRow {
                pillars: count,
                side,
                route,
                parse_and_bvh,
                flight,
            }
        })
        .collect();
    std::fs::remove_dir_all(&directory).ok();
    rows
}

/// Thousands separators: 1234567 -> "1,234,567".
fn grouped(x: f64) -> String {
    let digits = format!("{:.0}", x);
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

fn seconds(x: f64) -> String {
    if x >= 10.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.3}")
    }
}

fn render(r: &Report) -> String {
    let mut s = String::new();
    let (reps, steps) = r.floor_plan;
    writeln!(
        s,
        "# Scaling of the closed loop (`cargo bench --bench scaling`{})\n",
        if r.quick {
            " -- --quick: a smoke run, not a measurement"
        } else {
            ""
        }
    )
    .unwrap();
    writeln!(s, "PersonFollowing through the Rust FMI layer (`Instance`), doStep(h = {COMMUNICATION_STEP} s): {:.0} exchanges of 2 ms per call, two 1 ms plant RK4 steps per exchange; loop_walk on. \
The floor, in the same process: the hand-written f64 RK4 step of the plant (`benches/floor/plant.rs`), the minimum over {reps} runs of {} steps: **{:.1} ns per step**. \
\"x floor\" is the closed loop's cost per physics step (an exchange's cost over its two plant steps) divided by the floor step.\n",
        COMMUNICATION_STEP / EXCHANGE, grouped(steps as f64), r.floor_ns).unwrap();
    writeln!(s, "## Against the scenario length (forest-sparse)\n").unwrap();
    writeln!(s, "| simulated [s] | wall [s] | µs per 2 ms exchange | physics steps/s | real-time factor | x floor | RSS growth [KiB] | min clearance [m] |").unwrap();
    writeln!(s, "|---|---|---|---|---|---|---|---|").unwrap();
    for f in &r.lengths {
        writeln!(
            s,
            "| {} | {} | {:.2} | {} | {} | {:.1} | {} | {:.3}{} |",
            if f.simulated >= 1.0 {
                grouped(f.simulated)
            } else {
                f.simulated.to_string()
            },
            seconds(f.wall),
            f.us_per_exchange(),
            grouped(f.steps_per_second()),
            grouped(f.real_time_factor()),
            f.floor_ratio(r.floor_ns),
            f.rss_growth_kib.map_or("n/a".to_owned(), |k| k.to_string()),
            f.min_clearance,
            if f.collision { " (collision)" } else { "" },
        )
        .unwrap();
    }
    let f = &r.small_steps;
    writeln!(s, "\n- The same {} s with doStep(h = 2 ms), one exchange per call as `closed_loop_step` in benches/fmu.rs: {:.2} µs per exchange, {:.1}x the floor.", f.simulated, f.us_per_exchange(), f.floor_ratio(r.floor_ns)).unwrap();
    let f = &r.arrived;
    writeln!(s, "- The same {} s with loop_walk off: the person arrives (about 30 s in) and stands, the drone holding by it, as in most of `closed_loop_step`'s samples: {:.2} µs per exchange, {:.1}x the floor.\n", f.simulated, f.us_per_exchange(), f.floor_ratio(r.floor_ns)).unwrap();
    writeln!(
        s,
        "## Against the obstacle count (forests at {DENSITY} /m², each flown {} s)\n",
        r.counts.first().map_or(0.0, |c| c.flight.simulated)
    )
    .unwrap();
    writeln!(s, "| pillars | field [m] | route [m] | µs per 2 ms exchange | physics steps/s | x floor | scene parse + hierarchy [ms] | initialization [ms] | min clearance [m] |").unwrap();
    writeln!(s, "|---|---|---|---|---|---|---|---|---|").unwrap();
    for c in &r.counts {
        let f = &c.flight;
        writeln!(
            s,
            "| {} | {:.0} x {:.0} | {:.1} | {:.2} | {} | {:.1} | {:.2} | {:.1} | {:.3}{} |",
            grouped(c.pillars as f64),
            c.side,
            c.side,
            c.route,
            f.us_per_exchange(),
            grouped(f.steps_per_second()),
            f.floor_ratio(r.floor_ns),
            c.parse_and_bvh * 1e3,
            f.init * 1e3,
            f.min_clearance,
            if f.collision { " (collision)" } else { "" },
        )
        .unwrap();
    }
    if let (Some(first), Some(last)) = (r.counts.first(), r.counts.last()) {
        writeln!(
            s,
            "\nPer exchange, {} pillars cost {:.2}x {} pillars. \"initialization\" is enter .. exitInitializationMode: every unit's scene load and hierarchy, and the person's RRT-Connect plan (its clearance tests are linear in the obstacle count).",
            grouped(last.pillars as f64),
            last.flight.us_per_exchange() / first.flight.us_per_exchange(),
            grouped(first.pillars as f64)
        )
        .unwrap();
    }
    s
}

/// Measures everything `options` asks for, in this process.
pub fn run(options: &Options) -> Report {
    let floor_plan = options.floor_plan();
    let floor_ns = plant::floor_ns(floor_plan);
    let lengths: Vec<Flight> = options
        .lengths()
        .into_iter()
        .map(|(stop, repetitions)| fly("forest-sparse", stop, COMMUNICATION_STEP, repetitions, true))
        .collect();
    let (small_stop, small_reps) = options.lengths()[1];
    let small_steps = fly("forest-sparse", small_stop, EXCHANGE, small_reps, true);
    let (arrived_stop, arrived_reps) = options.lengths()[2];
    let arrived = fly("forest-sparse", arrived_stop, COMMUNICATION_STEP, arrived_reps, false);
    let counts = count_rows(options);
    let mut report = Report {
        quick: options.quick,
        floor_ns,
        floor_plan,
        lengths,
        small_steps,
        arrived,
        counts,
        markdown: String::new(),
    };
    report.markdown = render(&report);
    report
}

/// Writes the report's tables to `path` (its folder created).
pub fn write(report: &Report, path: &Path) {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    std::fs::write(path, &report.markdown).unwrap();
}

fn main() {
    let options = Options::parse(std::env::args().skip(1));
    let report = run(&options);
    print!("{}", report.markdown);
    if let Some(out) = &options.out {
        write(&report, out);
        println!("\nwrote {}", out.display());
    }
}
