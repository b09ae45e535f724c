//! Seeded scene generators: open field, Poisson forest, corridor, city grid, slalom. Same
//! arguments and seed, same scene, byte for byte. Every generator checks the person's walk.

use super::format::{Bounds, DroneStart, Obstacle, PersonWalk, Scene};
use super::walkable::walkable;
use crate::math::rng::SplitMix64;

/// Person radius used for the walkability check [m] (the planner's default).
pub const PERSON_RADIUS: f64 = 0.3;
/// Grid resolution of the walkability check [m].
const WALK_RESOLUTION: f64 = 0.1;
/// Obstacle-free radius kept around the person's start and goal and the drone's start [m].
const KEEP_OUT: f64 = 2.0;

/// The frame every generator shares: a 40 m x 40 m x 6 m field, the person walking from
/// (-15, 0) to (15, 0) with seed 5678 at 1 m/s, the drone 1.2 m behind at 1.5 m.
fn base(name: &str) -> Scene {
    Scene {
        name: name.to_owned(),
        bounds: Bounds {
            min: [-20.0, -20.0, 0.0],
            max: [20.0, 20.0, 6.0],
        },
        obstacles: Vec::new(),
        person: PersonWalk {
            start: [-15.0, 0.0],
            goal: [15.0, 0.0],
            seed: 5678,
            speed: 1.0,
        },
        drone: DroneStart {
            start: [-16.2, 0.0, 1.5],
            yaw: 0.0,
        },
        route: Vec::new(),
    }
}

fn checked(scene: Scene) -> Result<Scene, String> {
    scene.validate(&scene.name).map_err(|e| e.to_string())?;
    if walkable(&scene, PERSON_RADIUS, WALK_RESOLUTION) {
        Ok(scene)
    } else {
        Err(format!(
            "{}: the person cannot walk from {:?} to {:?}",
            scene.name, scene.person.start, scene.person.goal
        ))
    }
}

/// No obstacles at all.
pub fn open_field() -> Scene {
    base("open")
}

/// A Poisson forest of upright cylinders.
#[derive(Clone, Debug, PartialEq)]
pub struct ForestSpec {
    /// Pillars per square meter of the field.
    pub density: f64,
    /// Radius range [m].
    pub radius: (f64, f64),
    /// Smallest surface-to-surface distance between two pillars [m].
    pub min_gap: f64,
    /// Pillar height [m].
    pub height: f64,
    pub seed: u64,
}

impl ForestSpec {
    /// Like the EGO-Planner random forest: ~0.125 pillars/m^2 of radius 0.5-0.7 m.
    pub const DENSE: Self = Self {
        density: 0.125,
        radius: (0.5, 0.7),
        min_gap: 0.8,
        height: 5.0,
        seed: 2,
    };
    /// A sparse forest: ~0.03 pillars/m^2 of radius 0.3-0.5 m.
    pub const SPARSE: Self = Self {
        density: 0.03,
        radius: (0.3, 0.5),
        min_gap: 1.5,
        height: 4.0,
        seed: 1,
    };
}

/// Dart throwing with a hash grid: draws centers and radii uniformly, keeps those at least
/// `min_gap` from every kept pillar and outside the keep-out disks, until the requested count
/// (density x area) is reached or 400 draws per pillar have failed.
pub fn forest(spec: &ForestSpec, name: &str) -> Result<Scene, String> {
    let mut scene = base(name);
    let (min, max) = (scene.bounds.min, scene.bounds.max);
    let area = (max[0] - min[0]) * (max[1] - min[1]);
    let target = (spec.density * area).round() as usize;
    let mut rng = SplitMix64::new(spec.seed);
    let cell = 2.0 * spec.radius.1 + spec.min_gap;
    let columns = ((max[0] - min[0]) / cell).ceil() as usize + 1;
    let rows = ((max[1] - min[1]) / cell).ceil() as usize + 1;
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); columns * rows];
    let mut pillars: Vec<(f64, f64, f64)> = Vec::with_capacity(target);
    let keep_out = [
        scene.person.start,
        scene.person.goal,
        [scene.drone.start[0], scene.drone.start[1]],
    ];
    let mut failures = 0usize;
    while pillars.len() < target && failures < 400 * target.max(1) {
        let r = rng.uniform(spec.radius.0, spec.radius.1);
        let x = rng.uniform(min[0] + r, max[0] - r);
        let y = rng.uniform(min[1] + r, max[1] - r);
        let (ci, cj) = (((x - min[0]) / cell) as usize, ((y - min[1]) / cell) as usize);
        let clear_of_keep_out = keep_out.iter().all(|k| (x - k[0]).hypot(y - k[1]) >= KEEP_OUT + r);
        let clear_of_pillars = (ci.saturating_sub(1)..=(ci + 1).min(columns - 1)).all(|i| {
            (cj.saturating_sub(1)..=(cj + 1).min(rows - 1)).all(|j| {
                grid[i * rows + j].iter().all(|&k| {
                    let (px, py, pr) = pillars[k];
                    (x - px).hypot(y - py) - r - pr >= spec.min_gap
                })
            })
        });
        if clear_of_keep_out && clear_of_pillars {
            grid[ci * rows + cj].push(pillars.len());
            pillars.push((x, y, r));
        } else {
            failures += 1;
        }
    }
    if (pillars.len() as f64) < 0.95 * target as f64 {
        return Err(format!(
            "{name}: placed only {} of {target} pillars at gap {} m: the density is too high for the gap",
            pillars.len(),
            spec.min_gap
        ));
    }
    tighten_closest_pair(&mut pillars, spec.min_gap);
    scene.obstacles = pillars
        .into_iter()
        .map(|(x, y, r)| Obstacle::Cylinder {
            center: [x, y],
            radius: r,
            height: spec.height,
        })
        .collect();
    checked(scene)
}

/// Makes `min_gap` the forest's actual smallest gap: at low densities dart throwing leaves
/// the closest pair well above the requested gap, so the pair closest to it (trying pairs in
/// order of their gap) is slid together along its center line until its gap equals
/// `min_gap`, provided the moved pillar stays `min_gap` clear of every other pillar.
fn tighten_closest_pair(pillars: &mut [(f64, f64, f64)], min_gap: f64) {
    let gap = |a: (f64, f64, f64), b: (f64, f64, f64)| (a.0 - b.0).hypot(a.1 - b.1) - a.2 - b.2;
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for i in 0..pillars.len() {
        for j in i + 1..pillars.len() {
            pairs.push((gap(pillars[i], pillars[j]), i, j));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (current, i, j) in pairs.into_iter().take(64) {
        if current <= 1.05 * min_gap {
            return;
        }
        let (a, b) = (pillars[i], pillars[j]);
        let distance = (b.0 - a.0).hypot(b.1 - a.1);
        let target = a.2 + b.2 + min_gap * (1.0 + 1e-9);
        let moved = (
            a.0 + (b.0 - a.0) * target / distance,
            a.1 + (b.1 - a.1) * target / distance,
            b.2,
        );
        let clear = pillars
            .iter()
            .enumerate()
            .all(|(k, &p)| k == j || k == i || gap(moved, p) >= min_gap);
        if clear {
            pillars[j] = moved;
            return;
        }
    }
}

/// A straight corridor along x: two walls of box segments `width` apart and `length` long,
/// with seeded boxes jutting alternately from each wall (a free lane of at least half the
/// width remains), and the person walking through it.
pub fn corridor(width: f64, length: f64, seed: u64) -> Result<Scene, String> {
    let mut scene = base("corridor");
    let mut rng = SplitMix64::new(seed);
    let (thickness, segment, height) = (0.3, 2.0, 3.0);
    let segments = (length / segment).round().max(1.0) as usize;
    let x0 = -length / 2.0;
    for side in [-1.0, 1.0] {
        for k in 0..segments {
            let cx = x0 + (k as f64 + 0.5) * segment;
            let cy = side * (width / 2.0 + thickness / 2.0);
            scene.obstacles.push(Obstacle::Box {
                center: [cx, cy, height / 2.0],
                half_extents: [segment / 2.0, thickness / 2.0, height / 2.0],
                yaw: 0.0,
            });
        }
    }
    let mut x = x0 + 4.0;
    let mut side = 1.0;
    while x < length / 2.0 - 4.0 {
        let depth = rng.uniform(0.2, 0.5) * width / 2.0;
        let half_length = rng.uniform(0.3, 0.8);
        let cy = side * (width / 2.0 - depth / 2.0);
        scene.obstacles.push(Obstacle::Box {
            center: [x, cy, height / 2.0],
            half_extents: [half_length, depth / 2.0, height / 2.0],
            yaw: 0.0,
        });
        x += rng.uniform(3.0, 5.0);
        side = -side;
    }
    scene.person.start = [x0 + 1.0, 0.0];
    scene.person.goal = [length / 2.0 - 1.0, 0.0];
    scene.drone.start = [x0 - 0.2, 0.0, 1.5];
    checked(scene)
}

/// A city grid: square blocks of side `block` separated by streets `street` wide, each block
/// one building of seeded height (2.5-5.5 m); the person walks along the central street.
pub fn city(block: f64, street: f64, seed: u64) -> Result<Scene, String> {
    let mut scene = base("city");
    let mut rng = SplitMix64::new(seed);
    let pitch = block + street;
    let count = (36.0 / pitch).floor() as i64;
    let offset = -(count as f64 - 1.0) / 2.0 * pitch;
    for i in 0..count {
        for j in 0..count {
            let (cx, cy) = (offset + i as f64 * pitch, offset + j as f64 * pitch);
            if cy.abs() < pitch / 2.0 {
                continue; // the central street along x stays open
            }
            let height = rng.uniform(2.5, 5.5);
            scene.obstacles.push(Obstacle::Box {
                center: [cx, cy, height / 2.0],
                half_extents: [block / 2.0, block / 2.0, height / 2.0],
                yaw: 0.0,
            });
        }
    }
    checked(scene)
}

/// A slalom: `count` pillars of radius 0.4 m alternating at y = +-`offset` every `spacing` m
/// along the person's line, which the walk has to weave around.
pub fn slalom(count: usize, spacing: f64, offset: f64) -> Result<Scene, String> {
    let mut scene = base("slalom");
    let x0 = -(count as f64 - 1.0) / 2.0 * spacing;
    for k in 0..count {
        let side = if k % 2 == 0 { 1.0 } else { -1.0 };
        scene.obstacles.push(Obstacle::Cylinder {
            center: [x0 + k as f64 * spacing, side * offset],
            radius: 0.4,
            height: 3.0,
        });
    }
    checked(scene)
}

/// The scenes bundled in `scenes/` and in the FMUs' resources.
pub const BUNDLED: [&str; 9] = [
    "open",
    "forest-sparse",
    "forest-dense",
    "corridor",
    "city",
    "seed001-city",
    "seed001-three-obstacles",
    "seed001-local-minimum",
    "seed002-formation",
];

/// The bundled scene `name`, generated.
pub fn bundled(name: &str) -> Result<Scene, String> {
    match name {
        "open" => Ok(open_field()),
        "forest-sparse" => forest(&ForestSpec::SPARSE, name),
        "forest-dense" => forest(&ForestSpec::DENSE, name),
        "corridor" => corridor(3.0, 30.0, 3),
        "city" => city(5.0, 3.0, 4),
        "seed001-city" => checked(super::seed001::city()),
        "seed001-three-obstacles" => checked(super::seed001::three_obstacles()),
        "seed001-local-minimum" => checked(super::seed001::local_minimum()),
        "seed002-formation" => checked(super::seed002::formation()),
        other => Err(format!(
            "no bundled scene \"{other}\" (bundled: {})",
            BUNDLED.join(", ")
        )),
    }
}

/// Measured density [1/m^2] and smallest surface gap [m] of a forest.
pub fn forest_statistics(scene: &Scene) -> (f64, f64) {
    let b = &scene.bounds;
    let area = (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]);
    let pillars: Vec<(f64, f64, f64)> = scene
        .obstacles
        .iter()
        .filter_map(|o| match o {
            Obstacle::Cylinder { center, radius, .. } => Some((center[0], center[1], *radius)),
            _ => None,
        })
        .collect();
    let mut gap = f64::INFINITY;
    for (i, a) in pillars.iter().enumerate() {
        for b in &pillars[i + 1..] {
            gap = gap.min((a.0 - b.0).hypot(a.1 - b.1) - a.2 - b.2);
        }
    }
    (pillars.len() as f64 / area, gap)
}
