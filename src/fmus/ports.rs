//! The ports FMUs share: row builders for the vehicle state, the person, the rays (from the
//! one direction list, [`DIRECTIONS`]), the rotor commands and the external wrench, each with
//! typed slots to read the vehicle state, the person and the rays. A table places a port as a
//! block (`name[LEN] = ports::..`, see [`crate::variable_table`]); the names, units and start
//! values are written here once, so where both ends use a builder (the vehicle state, the rays,
//! the rotor commands) the producer's and the consumer's rows cannot drift apart.

use nalgebra::Vector3;

use crate::model::{Real, Variable};
use crate::physics::layout::RotorLayout;
use crate::sensing::DIRECTIONS;

/// Who the FMU is to the port's values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The FMU computes them (its states, or calculated outputs).
    Source,
    /// The FMU reads them as inputs, from the named model's outputs of the same name (the
    /// descriptions say which).
    From(&'static str),
}

/// One quantity of the vehicle state: name, unit, start value, display unit, meaning.
type Quantity = (&'static str, &'static str, f64, Option<&'static str>, &'static str);

const QUATERNION: &str =
    "Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component";

/// The rigid body's state in the order of every table: position, velocity, attitude, rates.
const VEHICLE: [Quantity; VEHICLE_STATE] = [
    ("x", "m", 0.0, None, "Vehicle position, world ENU x (east)"),
    ("y", "m", 0.0, None, "Vehicle position, world ENU y (north)"),
    ("z", "m", 1.5, None, "Vehicle position, world ENU z (up)"),
    ("vx", "m/s", 0.0, None, "Vehicle velocity, world ENU x"),
    ("vy", "m/s", 0.0, None, "Vehicle velocity, world ENU y"),
    ("vz", "m/s", 0.0, None, "Vehicle velocity, world ENU z"),
    ("qw", "1", 1.0, None, "w"),
    ("qx", "1", 0.0, None, "x"),
    ("qy", "1", 0.0, None, "y"),
    ("qz", "1", 0.0, None, "z"),
    (
        "p",
        "rad/s",
        0.0,
        Some("deg/s"),
        "Angular rate about body FLU x (forward, roll rate), in the body frame",
    ),
    (
        "q",
        "rad/s",
        0.0,
        Some("deg/s"),
        "Angular rate about body FLU y (left, pitch rate), in the body frame",
    ),
    (
        "r",
        "rad/s",
        0.0,
        Some("deg/s"),
        "Angular rate about body FLU z (up, yaw rate), in the body frame",
    ),
];

/// Rows of the vehicle state port (position, velocity, attitude quaternion, body rates).
pub const VEHICLE_STATE: usize = 13;
/// Rows of the pose port (position, attitude quaternion).
pub const POSE: usize = 7;
/// Rows of the person port.
pub const PERSON: usize = 7;
/// Rows of the ray returns port: eight hit flags, then eight points (x, y, z).
pub const RAY_RETURNS: usize = 32;
/// Rows of the ray ranges port.
pub const RAY_RANGES: usize = 8;
/// Rows of the rotor port (one per rotor).
pub const ROTORS: usize = 4;
/// Rows of the external wrench port (force, world; torque, body).
pub const WRENCH: usize = 6;

fn meaning(q: &Quantity) -> String {
    if q.1 == "1" {
        format!("{QUATERNION} {}", q.4)
    } else {
        q.4.to_owned()
    }
}

fn vehicle_row(q: &Quantity, role: Role) -> Variable {
    let row = match role {
        Role::Source => Variable::state_output(q.0, q.2, q.1, meaning(q)),
        Role::From(model) => Variable::input(q.0, q.2, q.1, format!("{} ({model}.{})", meaning(q), q.0)),
    };
    match q.3 {
        Some(unit) => row.display(unit),
        None => row,
    }
}

/// The vehicle state: the plant's continuous states (`Source`) or a consumer's inputs.
pub fn vehicle_state(role: Role) -> [Variable; VEHICLE_STATE] {
    VEHICLE.map(|q| vehicle_row(&q, role))
}

/// The derivatives of the vehicle state whose block starts at `state`.
pub fn vehicle_state_derivatives(state: usize) -> [Variable; VEHICLE_STATE] {
    let mut k = 0;
    VEHICLE.map(|(name, unit, ..)| {
        let row = Variable::derivative(
            format!("der({name})"),
            state + k,
            per_second(unit),
            format!("Time derivative of {name}"),
        );
        k += 1;
        row
    })
}

fn per_second(unit: &str) -> &'static str {
    match unit {
        "m" => "m/s",
        "m/s" => "m/s2",
        "rad/s" => "rad/s2",
        _ => "1/s",
    }
}

/// The `scene` parameter of every model that reads a scene (loaded by [`super::load_scene`]):
/// a bundled name, every one listed, or a path; `what_for` says which parts use it.
pub fn scene_parameter(start: &'static str, what_for: &str) -> Variable {
    Variable::text(
        "scene",
        start,
        format!(
            "Scene{what_for}: a bundled name ({}) or a path to a scene JSON file",
            crate::scene::generate::BUNDLED.join(", ")
        ),
    )
}

/// The pose: position and attitude quaternion, as a consumer's inputs.
pub fn pose(role: Role) -> [Variable; POSE] {
    [0, 1, 2, 6, 7, 8, 9].map(|k| vehicle_row(&VEHICLE[k], role))
}

/// Rows of the pose-and-velocity port: the vehicle state without the body rates.
pub const POSE_VELOCITY: usize = 10;

/// The position, velocity and attitude quaternion (the vehicle state's first ten rows, read by
/// [`VehicleSlots`]), as a consumer's inputs.
pub fn pose_and_velocity(role: Role) -> [Variable; POSE_VELOCITY] {
    std::array::from_fn(|k| vehicle_row(&VEHICLE[k], role))
}

/// Slots of a vehicle state block starting at the index given.
#[derive(Clone, Copy, Debug)]
pub struct VehicleSlots(pub usize);

impl VehicleSlots {
    /// The offset of z in the block.
    pub const Z: usize = 2;

    /// The position, world ENU [m].
    pub fn position<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0], v[self.0 + 1], v[self.0 + 2])
    }

    /// The velocity, world ENU [m/s].
    pub fn velocity<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0 + 3], v[self.0 + 4], v[self.0 + 5])
    }

    /// The attitude quaternion as it is stored, (w, x, y, z).
    pub fn quaternion<T: Real>(self, v: &[T]) -> [T; 4] {
        [v[self.0 + 6], v[self.0 + 7], v[self.0 + 8], v[self.0 + 9]]
    }

    /// The body rates (p, q, r) [rad/s].
    pub fn rates<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0 + 10], v[self.0 + 11], v[self.0 + 12])
    }

    /// Writes the position.
    pub fn set_position<T: Real>(self, v: &mut [T], value: &Vector3<T>) {
        v[self.0..self.0 + 3].copy_from_slice(value.as_slice());
    }

    /// Writes the velocity.
    pub fn set_velocity<T: Real>(self, v: &mut [T], value: &Vector3<T>) {
        v[self.0 + 3..self.0 + 6].copy_from_slice(value.as_slice());
    }

    /// Writes the quaternion (w, x, y, z).
    pub fn set_quaternion<T: Real>(self, v: &mut [T], value: [T; 4]) {
        v[self.0 + 6..self.0 + 10].copy_from_slice(&value);
    }

    /// Writes the body rates.
    pub fn set_rates<T: Real>(self, v: &mut [T], value: &Vector3<T>) {
        v[self.0 + 10..self.0 + 13].copy_from_slice(value.as_slice());
    }

    /// The indices of the quaternion's components (w, x, y, z).
    pub fn quaternion_slots(self) -> [usize; 4] {
        [6, 7, 8, 9].map(|k| self.0 + k)
    }
}

/// Slots of a pose block: position (x, y, z), then the quaternion (w, x, y, z).
#[derive(Clone, Copy, Debug)]
pub struct PoseSlots(pub usize);

impl PoseSlots {
    /// The offset of z in the block.
    pub const Z: usize = 2;

    /// The seven values, position then quaternion.
    pub fn values(self, v: &[f64]) -> [f64; POSE] {
        std::array::from_fn(|k| v[self.0 + k])
    }

    /// The indices of the quaternion's components (w, x, y, z).
    pub fn quaternion_slots(self) -> [usize; 4] {
        [3, 4, 5, 6].map(|k| self.0 + k)
    }
}

/// The person, as the controller reads it from PersonTarget (`person_x` = `PersonTarget.x`).
pub fn person(model: &'static str) -> [Variable; PERSON] {
    [
        ("x", 1.2, "m", "Person position, world ENU x"),
        ("y", 0.0, "m", "Person position, world ENU y"),
        ("z", 0.0, "m", "Person ground level"),
        ("vx", 0.0, "m/s", "Person velocity, world ENU x"),
        ("vy", 0.0, "m/s", "Person velocity, world ENU y"),
        (
            "yaw",
            0.0,
            "rad",
            "Person heading, counter-clockwise from world +x (east), unwrapped",
        ),
        ("yaw_rate", 0.0, "rad/s", "Person heading rate"),
    ]
    .map(|(name, start, unit, what)| {
        Variable::input(
            format!("person_{name}"),
            start,
            unit,
            format!("{what} ({model}.{name})"),
        )
    })
}

/// Slots of a person block: position (x, y, ground z), velocity (x, y), heading, its rate.
#[derive(Clone, Copy, Debug)]
pub struct PersonSlots(pub usize);

impl PersonSlots {
    /// The offsets of vx, the heading and its rate in the block.
    pub const VX: usize = 3;
    pub const YAW: usize = 5;
    pub const YAW_RATE: usize = 6;

    /// The position (x, y) and the ground level z under the person [m].
    pub fn position<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0], v[self.0 + 1], v[self.0 + 2])
    }

    /// The planar velocity [m/s].
    pub fn velocity<T: Real>(self, v: &[T]) -> [T; 2] {
        [v[self.0 + 3], v[self.0 + 4]]
    }

    /// The heading, counter-clockwise from east, unwrapped [rad].
    pub fn yaw<T: Real>(self, v: &[T]) -> T {
        v[self.0 + Self::YAW]
    }

    /// The heading rate [rad/s].
    pub fn yaw_rate<T: Real>(self, v: &[T]) -> T {
        v[self.0 + Self::YAW_RATE]
    }
}

/// The eight ranges, as the sensors compute them.
pub fn ray_ranges() -> [Variable; RAY_RANGES] {
    DIRECTIONS.map(|(name, words, _)| {
        Variable::output(
            format!("range_{name}"),
            "m",
            format!("Range of the {words} ray from the vehicle center; max_range when there is no return"),
        )
    })
}

/// The eight returns: `hit_K` flags, then `hit_K_x`, `_y`, `_z` points (world ENU), as the
/// sensors compute them (`Source`) or a consumer reads them.
pub fn ray_returns(role: Role) -> [Variable; RAY_RETURNS] {
    std::array::from_fn(|i| match i {
        0..8 => ray_flag(DIRECTIONS[i], role),
        _ => ray_point(DIRECTIONS[(i - 8) / 3], ["x", "y", "z"][(i - 8) % 3], role),
    })
}

fn ray_flag((name, words, _): (&str, &str, f64), role: Role) -> Variable {
    match role {
        Role::Source => Variable::flag_output(
            format!("hit_{name}"),
            format!("True when the {words} ray detects an obstacle within max_range"),
        ),
        Role::From(model) => Variable::flag_input(
            format!("hit_{name}"),
            format!(
                "Ray {name} has a return ({model}.hit_{name}); false = no return, and hit_{name}_x/y/z are then ignored"
            ),
        ),
    }
}

fn ray_point((name, words, _): (&str, &str, f64), axis: &str, role: Role) -> Variable {
    match role {
        Role::Source => Variable::output(
            format!("hit_{name}_{axis}"),
            "m",
            format!(
                "Detected point of the {words} ray, world ENU {axis} (the ray end at max_range when there is no return)"
            ),
        ),
        Role::From(model) => Variable::input(
            format!("hit_{name}_{axis}"),
            0.0,
            "m",
            format!(
                "Detected point of ray {name}, world ENU {axis}; read only while hit_{name} is true ({model}.hit_{name}_{axis})"
            ),
        ),
    }
}

/// Slots of a ray returns block.
#[derive(Clone, Copy, Debug)]
pub struct RaySlots(pub usize);

impl RaySlots {
    /// The index of ray `k`'s hit flag (a Boolean).
    pub fn flag(self, k: usize) -> usize {
        self.0 + k
    }

    /// The indices of ray `k`'s point (x, y, z).
    pub fn point(self, k: usize) -> [usize; 3] {
        let at = self.0 + 8 + 3 * k;
        [at, at + 1, at + 2]
    }

    /// The eight flags.
    pub fn flags(self, booleans: &[bool]) -> [bool; 8] {
        std::array::from_fn(|k| booleans[self.flag(k)])
    }

    /// The eight points.
    pub fn points<T: Real>(self, v: &[T]) -> [[T; 3]; 8] {
        std::array::from_fn(|k| self.point(k).map(|i| v[i]))
    }
}

/// Slots of a ray ranges block.
#[derive(Clone, Copy, Debug)]
pub struct RangeSlots(pub usize);

impl RangeSlots {
    /// The index of ray `k`'s range.
    pub fn range(self, k: usize) -> usize {
        self.0 + k
    }
}

/// The sentence of rotor `i` (1 to 4), from the one layout table.
fn rotor(i: usize) -> String {
    RotorLayout::rotor_sentence(i)
}

/// The four rotor speed commands as the controller computes them (the plant's layout and
/// spins must match the controller's).
pub fn rotor_command_outputs() -> [Variable; ROTORS] {
    [1, 2, 3, 4].map(|i| {
        Variable::output(
            format!("rotor_speed_cmd_{i}"),
            "rad/s",
            format!(
                "Speed command of rotor {i} ({}; the plant's layout and spins must match this controller's)",
                rotor(i)
            ),
        )
    })
}

/// The four rotor speed commands as the plant reads them from `model`, starting at `start`
/// (hover).
pub fn rotor_command_inputs(model: &'static str, start: f64) -> [Variable; ROTORS] {
    [1, 2, 3, 4].map(|i| {
        Variable::input(
            format!("rotor_speed_cmd_{i}"),
            start,
            "rad/s",
            format!(
                "Speed command of rotor {i} ({}) ({model}.rotor_speed_cmd_{i})",
                rotor(i)
            ),
        )
    })
}

/// The four rotor speeds, the plant's states, starting at `start` (hover).
pub fn rotor_speeds(start: f64) -> [Variable; ROTORS] {
    [1, 2, 3, 4].map(|i| {
        Variable::state_output(
            format!("rotor_speed_{i}"),
            start,
            "rad/s",
            format!("Speed of rotor {i} ({})", rotor(i)),
        )
        .nominal(1000.0)
    })
}

/// The derivatives of the rotor speeds whose block starts at `state`.
pub fn rotor_speed_derivatives(state: usize) -> [Variable; ROTORS] {
    [1, 2, 3, 4].map(|i| {
        Variable::derivative(
            format!("der(rotor_speed_{i})"),
            state + i - 1,
            "rad/s2",
            format!("Time derivative of rotor_speed_{i}"),
        )
    })
}

/// Slots of an external wrench block: the force (world), then the torque (body).
#[derive(Clone, Copy, Debug)]
pub struct WrenchSlots(pub usize);

impl WrenchSlots {
    /// The force, world ENU [N].
    pub fn force<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0], v[self.0 + 1], v[self.0 + 2])
    }

    /// The torque, body FLU [N m].
    pub fn torque<T: Real>(self, v: &[T]) -> Vector3<T> {
        Vector3::new(v[self.0 + 3], v[self.0 + 4], v[self.0 + 5])
    }
}

/// The external wrench on the vehicle: a force in world ENU and a torque in body FLU.
pub fn external_wrench() -> [Variable; WRENCH] {
    [
        ("force_ext_x", "N", "External force on the vehicle, world x (east)"),
        ("force_ext_y", "N", "External force on the vehicle, world y (north)"),
        ("force_ext_z", "N", "External force on the vehicle, world z (up)"),
        ("torque_ext_x", "N.m", "External torque, body x (forward)"),
        ("torque_ext_y", "N.m", "External torque, body y (left)"),
        ("torque_ext_z", "N.m", "External torque, body z (up)"),
    ]
    .map(|(name, unit, what)| Variable::input(name, 0.0, unit, what))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ray_block_follows_the_direction_list() {
        let rows = ray_returns(Role::From("ProximitySensors"));
        let slots = RaySlots(0);
        for (k, (name, _, _)) in DIRECTIONS.iter().enumerate() {
            assert_eq!(rows[slots.flag(k)].name, format!("hit_{name}"));
            for (i, axis) in slots.point(k).iter().zip(["x", "y", "z"]) {
                assert_eq!(rows[*i].name, format!("hit_{name}_{axis}"));
            }
        }
    }

    #[test]
    fn derivatives_point_at_their_states() {
        let states = vehicle_state(Role::Source);
        for (k, d) in vehicle_state_derivatives(20).iter().enumerate() {
            assert_eq!(d.derivative_of(), Some(20 + k));
            assert_eq!(d.name, format!("der({})", states[k].name));
        }
    }
}
