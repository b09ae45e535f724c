//! The floor of the plant benchmark (issue 22): one RK4 step of the Quadrotor's equations,
//! written by hand on plain f64 arrays for the default plant ("+" layout, rotor 1 clockwise,
//! no ground or ceiling effect, no wind, no external wrench, no ground contact): rigid body,
//! rotor thrust and drag torque, linear body drag, first-order motor lag and the quaternion
//! norm stabilization, the same equations as `physics::quadrotor_response`.
//! `tests/floor.rs` holds it equal to the model at random states.

/// The airframe constants the floor uses: the airframe preset itself, gravity and the
/// quaternion norm gain.
#[derive(Clone, Copy, Debug)]
pub struct FloorPlant {
    pub airframe: quadfmu::physics::airframe::Airframe,
    pub gravity: f64,
    pub k_norm: f64,
}

impl FloorPlant {
    /// The Quadrotor FMU's default airframe (the Iris, standard gravity, k_norm = 1).
    pub fn iris() -> Self {
        Self {
            airframe: quadfmu::physics::airframe::Airframe::IRIS,
            gravity: quadfmu::physics::airframe::STANDARD_GRAVITY,
            k_norm: 1.0,
        }
    }
}

/// The state: position, velocity (world), quaternion (w, x, y, z), body rates, rotor speeds.
pub type State = [f64; 17];

/// The right-hand side.
pub fn derivative(p: &FloorPlant, s: &State, command: &[f64; 4]) -> State {
    let af = &p.airframe;
    let [_, _, _, vx, vy, vz, qw, qx, qy, qz, wx, wy, wz, w1, w2, w3, w4] = *s;
    // rotation body -> world from the normalized quaternion
    let n = (qw * qw + qx * qx + qy * qy + qz * qz).sqrt();
    let (a, b, c, d) = (qw / n, qx / n, qy / n, qz / n);
    let r = [
        [
            1.0 - 2.0 * (c * c + d * d),
            2.0 * (b * c - a * d),
            2.0 * (b * d + a * c),
        ],
        [
            2.0 * (b * c + a * d),
            1.0 - 2.0 * (b * b + d * d),
            2.0 * (c * d - a * b),
        ],
        [
            2.0 * (b * d - a * c),
            2.0 * (c * d + a * b),
            1.0 - 2.0 * (b * b + c * c),
        ],
    ];
    let thrusts = [w1, w2, w3, w4].map(|w| af.k_f * w * w);
    let thrust = thrusts[0] + thrusts[1] + thrusts[2] + thrusts[3];
    let torque = [
        af.arm_length * (thrusts[1] - thrusts[3]),
        af.arm_length * (thrusts[2] - thrusts[0]),
        af.k_m * (w1 * w1 - w2 * w2 + w3 * w3 - w4 * w4),
    ];
    // linear drag in the body frame: F = -R (drag .* (R^T v))
    let v = [vx, vy, vz];
    let body: [f64; 3] = std::array::from_fn(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2]);
    let drag_body: [f64; 3] = std::array::from_fn(|j| body[j] * af.drag[j]);
    let force: [f64; 3] =
        std::array::from_fn(|i| -(r[i][0] * drag_body[0] + r[i][1] * drag_body[1] + r[i][2] * drag_body[2]));
    let accel: [f64; 3] = std::array::from_fn(|i| (r[i][2] * thrust + force[i]) / af.mass);
    // Euler: J w_dot = tau - w x J w
    let j = af.inertia;
    let h = [j[0] * wx, j[1] * wy, j[2] * wz];
    let gyro = [wy * h[2] - wz * h[1], wz * h[0] - wx * h[2], wx * h[1] - wy * h[0]];
    // q_dot = q (0, w) / 2 + k_norm (1 - |q|^2) q
    let k = p.k_norm * (1.0 - (qw * qw + qx * qx + qy * qy + qz * qz));
    let lag = |w: f64, cmd: f64| (cmd.max(af.w_min).min(af.w_max) - w) / af.tau_motor;
    [
        vx,
        vy,
        vz,
        accel[0],
        accel[1],
        accel[2] - p.gravity,
        0.5 * (-qx * wx - qy * wy - qz * wz) + k * qw,
        0.5 * (qw * wx + qy * wz - qz * wy) + k * qx,
        0.5 * (qw * wy - qx * wz + qz * wx) + k * qy,
        0.5 * (qw * wz + qx * wy - qy * wx) + k * qz,
        (torque[0] - gyro[0]) / j[0],
        (torque[1] - gyro[1]) / j[1],
        (torque[2] - gyro[2]) / j[2],
        lag(w1, command[0]),
        lag(w2, command[1]),
        lag(w3, command[2]),
        lag(w4, command[3]),
    ]
}

/// One classic RK4 step of length `h`, in place.
pub fn rk4_step(p: &FloorPlant, s: &mut State, command: &[f64; 4], h: f64) {
    let k1 = derivative(p, s, command);
    let k2 = derivative(p, &std::array::from_fn(|i| s[i] + 0.5 * h * k1[i]), command);
    let k3 = derivative(p, &std::array::from_fn(|i| s[i] + 0.5 * h * k2[i]), command);
    let k4 = derivative(p, &std::array::from_fn(|i| s[i] + h * k3[i]), command);
    for i in 0..17 {
        s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// The floor step [ns]: the minimum over `repetitions` of `steps` hand-written 1 ms RK4 steps.
#[allow(dead_code)] // benches/scaling.rs and benches/nmpc.rs use it; tests/floor.rs and benches/fmu.rs do not
pub fn floor_ns((repetitions, steps): (usize, usize)) -> f64 {
    use std::hint::black_box;
    use std::time::Instant;
    let floor = FloorPlant::iris();
    let hover = quadfmu::physics::airframe::Airframe::IRIS.hover_speed(quadfmu::physics::airframe::STANDARD_GRAVITY);
    (0..repetitions)
        .map(|_| {
            let mut state: State = [0.0; 17];
            state[2] = 1.5;
            state[6] = 1.0;
            state[13..].fill(hover);
            let started = Instant::now();
            for _ in 0..steps {
                rk4_step(&floor, &mut state, black_box(&[hover; 4]), 0.001);
            }
            black_box(state[2]);
            started.elapsed().as_secs_f64() * 1e9 / steps as f64
        })
        .fold(f64::INFINITY, f64::min)
}
