//! The scene file format, parsed strictly: unknown keys and missing fields are errors, and
//! every number is checked after parsing (finite, positive sizes, inside the bounds).
//!
//! Limits, so that loading and every computation on a scene stay bounded and finite: a scene
//! file is a regular file of at most [`MAX_SCENE_BYTES`], with at most [`MAX_OBSTACLES`]
//! obstacles; every coordinate is within [`MAX_COORDINATE`] of the origin and every size is
//! between [`MIN_SIZE`] and [`MAX_COORDINATE`].

use serde::{Deserialize, Serialize};

use super::error::SceneError;

/// The largest scene file read [bytes] (64 MiB).
pub const MAX_SCENE_BYTES: u64 = 64 << 20;
/// The most obstacles a scene may hold.
pub const MAX_OBSTACLES: usize = 100_000;
/// The largest coordinate magnitude and size [m]: differences of coordinates stay finite and
/// keep a resolution far below a millimetre.
pub const MAX_COORDINATE: f64 = 1e6;
/// The smallest obstacle size (radius, height, half extent) [m].
pub const MIN_SIZE: f64 = 1e-6;
/// The most waypoints a scene's route may hold.
pub const MAX_ROUTE: usize = 10_000;

/// The axis-aligned region the scene lives in [m].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

/// One static obstacle. Cylinders stand upright on z = 0 (center is x, y); box and sphere
/// centers are 3-D; a box turns by `yaw` about z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum Obstacle {
    Cylinder {
        center: [f64; 2],
        radius: f64,
        height: f64,
    },
    Box {
        center: [f64; 3],
        half_extents: [f64; 3],
        yaw: f64,
    },
    Sphere {
        center: [f64; 3],
        radius: f64,
    },
}

/// The person's walk: start and goal on the ground, planner seed, walking speed [m/s].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonWalk {
    pub start: [f64; 2],
    pub goal: [f64; 2],
    pub seed: u64,
    pub speed: f64,
}

/// The drone's start: position [m] and yaw [rad].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DroneStart {
    pub start: [f64; 3],
    pub yaw: f64,
}

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub name: String,
    pub bounds: Bounds,
    pub obstacles: Vec<Obstacle>,
    pub person: PersonWalk,
    pub drone: DroneStart,
    /// Optional: waypoints for a navigator (ApfNavigator), in order [m]; absent when empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub route: Vec<[f64; 3]>,
}

impl Obstacle {
    /// The lowest and highest z the obstacle occupies.
    pub fn z_range(&self) -> (f64, f64) {
        match self {
            Obstacle::Cylinder { height, .. } => (0.0, *height),
            Obstacle::Box {
                center, half_extents, ..
            } => (center[2] - half_extents[2], center[2] + half_extents[2]),
            Obstacle::Sphere { center, radius } => (center[2] - radius, center[2] + radius),
        }
    }

    /// The corners of an axis-aligned box around the obstacle.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        match self {
            Obstacle::Cylinder { center, radius, height } => (
                [center[0] - radius, center[1] - radius, 0.0],
                [center[0] + radius, center[1] + radius, *height],
            ),
            Obstacle::Box {
                center,
                half_extents,
                yaw,
            } => {
                let (s, c) = yaw.sin_cos();
                let ex = (c * half_extents[0]).abs() + (s * half_extents[1]).abs();
                let ey = (s * half_extents[0]).abs() + (c * half_extents[1]).abs();
                (
                    [center[0] - ex, center[1] - ey, center[2] - half_extents[2]],
                    [center[0] + ex, center[1] + ey, center[2] + half_extents[2]],
                )
            }
            Obstacle::Sphere { center, radius } => (center.map(|c| c - radius), center.map(|c| c + radius)),
        }
    }
}

fn invalid(file: &str, field: impl Into<String>, reason: impl Into<String>) -> SceneError {
    SceneError::Invalid {
        file: file.to_owned(),
        field: field.into(),
        reason: reason.into(),
    }
}

/// Every value finite and within MAX_COORDINATE of zero.
fn finite(file: &str, field: &str, values: &[f64]) -> Result<(), SceneError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(invalid(
            file,
            format!("{field}[{i}]"),
            format!("{} is not a finite number", values[i]),
        )),
        None => match values.iter().position(|v| v.abs() > MAX_COORDINATE) {
            Some(i) => Err(invalid(
                file,
                format!("{field}[{i}]"),
                format!(
                    "{:e} m is farther than the limit of {MAX_COORDINATE:e} m from the origin",
                    values[i]
                ),
            )),
            None => Ok(()),
        },
    }
}

/// A size in [MIN_SIZE, MAX_COORDINATE].
fn positive(file: &str, field: &str, value: f64) -> Result<(), SceneError> {
    if value.is_finite() && (MIN_SIZE..=MAX_COORDINATE).contains(&value) {
        Ok(())
    } else {
        Err(invalid(
            file,
            field,
            format!("{value:e} must be a finite size between {MIN_SIZE:e} m and {MAX_COORDINATE:e} m"),
        ))
    }
}

/// What kind of file system entry this is, in words.
fn describe(kind: &std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if kind.is_dir() {
        "directory"
    } else if kind.is_fifo() {
        "named pipe"
    } else if kind.is_char_device() {
        "character device"
    } else if kind.is_block_device() {
        "block device"
    } else if kind.is_socket() {
        "socket"
    } else {
        "special file"
    }
}

impl Scene {
    /// Parses and validates scene JSON; `file` names the source in every message.
    pub fn from_json(text: &str, file: &str) -> Result<Self, SceneError> {
        let scene: Scene = serde_json::from_str(text).map_err(|e| SceneError::Syntax {
            file: file.to_owned(),
            line: e.line(),
            column: e.column(),
            reason: e.to_string(),
        })?;
        scene.validate(file)?;
        Ok(scene)
    }

    /// Reads, parses and validates a scene file. Only a regular file of at most
    /// MAX_SCENE_BYTES is read: a named pipe, a device or a directory is refused before it is
    /// opened, so that loading never blocks and never reads without end.
    pub fn from_file(path: &std::path::Path) -> Result<Self, SceneError> {
        use std::io::Read;
        let file = path.display().to_string();
        let unreadable = |reason: String| SceneError::Unreadable {
            file: file.clone(),
            reason,
        };
        let regular = |meta: &std::fs::Metadata| -> Result<(), SceneError> {
            if !meta.is_file() {
                return Err(unreadable(format!(
                    "not a regular file (a {}); a scene must be a JSON file",
                    describe(&meta.file_type())
                )));
            }
            if meta.len() > MAX_SCENE_BYTES {
                return Err(unreadable(format!(
                    "{} bytes is larger than the limit of {MAX_SCENE_BYTES} bytes (64 MiB)",
                    meta.len()
                )));
            }
            Ok(())
        };
        regular(&std::fs::metadata(path).map_err(|e| unreadable(e.to_string()))?)?;
        // non-blocking, so that a path swapped for a named pipe after the check cannot block
        // in open(); fstat below refuses it (the flag changes nothing for a regular file)
        let handle = {
            use std::os::unix::fs::OpenOptionsExt;
            std::fs::OpenOptions::new()
                .read(true)
                .custom_flags(libc::O_NONBLOCK)
                .open(path)
                .map_err(|e| unreadable(e.to_string()))?
        };
        regular(&handle.metadata().map_err(|e| unreadable(e.to_string()))?)?;
        let mut bytes = Vec::new();
        handle
            .take(MAX_SCENE_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| unreadable(e.to_string()))?;
        if bytes.len() as u64 > MAX_SCENE_BYTES {
            return Err(unreadable(format!(
                "it grew past the limit of {MAX_SCENE_BYTES} bytes while it was read"
            )));
        }
        let text = String::from_utf8(bytes).map_err(|e| unreadable(format!("not UTF-8 text: {e}")))?;
        Self::from_json(&text, &file)
    }

    /// The scene as pretty JSON (the format generators write).
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Checks every number and every obstacle against the bounds.
    pub fn validate(&self, file: &str) -> Result<(), SceneError> {
        let b = &self.bounds;
        finite(file, "bounds.min", &b.min)?;
        finite(file, "bounds.max", &b.max)?;
        for axis in 0..3 {
            if b.max[axis] <= b.min[axis] {
                return Err(invalid(
                    file,
                    format!("bounds.max[{axis}]"),
                    format!("{} must exceed bounds.min[{axis}] = {}", b.max[axis], b.min[axis]),
                ));
            }
        }
        if self.obstacles.len() > MAX_OBSTACLES {
            return Err(invalid(
                file,
                "obstacles",
                format!(
                    "{} obstacles is more than the limit of {MAX_OBSTACLES}",
                    self.obstacles.len()
                ),
            ));
        }
        let inside = |p: [f64; 3]| (0..3).all(|a| p[a] >= b.min[a] && p[a] <= b.max[a]);
        for (i, obstacle) in self.obstacles.iter().enumerate() {
            let field = |name: &str| format!("obstacles[{i}].{name}");
            match obstacle {
                Obstacle::Cylinder { center, radius, height } => {
                    finite(file, &field("center"), center)?;
                    positive(file, &field("radius"), *radius)?;
                    positive(file, &field("height"), *height)?;
                }
                Obstacle::Box {
                    center,
                    half_extents,
                    yaw,
                } => {
                    finite(file, &field("center"), center)?;
                    for (axis, h) in half_extents.iter().enumerate() {
                        positive(file, &field(&format!("half_extents[{axis}]")), *h)?;
                    }
                    finite(file, &field("yaw"), &[*yaw])?;
                }
                Obstacle::Sphere { center, radius } => {
                    finite(file, &field("center"), center)?;
                    positive(file, &field("radius"), *radius)?;
                }
            }
            let (low, high) = obstacle.aabb();
            if !inside(low) || !inside(high) {
                return Err(invalid(
                    file,
                    format!("obstacles[{i}]"),
                    format!(
                        "extends from {low:?} to {high:?}, outside the bounds {:?} to {:?}",
                        b.min, b.max
                    ),
                ));
            }
        }
        let p = &self.person;
        finite(file, "person.start", &p.start)?;
        finite(file, "person.goal", &p.goal)?;
        positive(file, "person.speed", p.speed)?;
        for (name, xy) in [("person.start", p.start), ("person.goal", p.goal)] {
            if !inside([xy[0], xy[1], b.min[2].max(0.0)]) {
                return Err(invalid(file, name, format!("{xy:?} is outside the bounds")));
            }
        }
        finite(file, "drone.start", &self.drone.start)?;
        finite(file, "drone.yaw", &[self.drone.yaw])?;
        if !inside(self.drone.start) {
            return Err(invalid(
                file,
                "drone.start",
                format!("{:?} is outside the bounds", self.drone.start),
            ));
        }
        if self.route.len() > MAX_ROUTE {
            let reason = format!("{} waypoints is more than the limit of {MAX_ROUTE}", self.route.len());
            return Err(invalid(file, "route", reason));
        }
        for (i, point) in self.route.iter().enumerate() {
            finite(file, &format!("route[{i}]"), point)?;
            if !inside(*point) {
                return Err(invalid(
                    file,
                    format!("route[{i}]"),
                    format!("{point:?} is outside the bounds"),
                ));
            }
        }
        Ok(())
    }
}
