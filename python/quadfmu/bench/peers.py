"""quadfmu side by side with rotorpy: the same airframe and maneuver in both, timed, and an
open-loop airframe check. Command line: `python -m quadfmu.cli.peers`.
"""

from __future__ import annotations

import copy
import json
import pathlib
import subprocess
import tempfile
import time

import numpy as np
from fmpy import read_model_description

from quadfmu import ROOT, fmu_path

WAYPOINTS = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (0.0, 0.0)]
HOVER = 2.0
SPEED = 1.0
ALTITUDE = 1.5
STEP = 1e-3
G_ROTORPY = 9.81  # rotorpy's gravity is a constant; our plant is given the same
# square pillars (x, y) of 0.4 m, 4 m tall, clear of the path
PILLARS = [(3.2, 0.5), (3.2, 2.5), (-1.2, 1.0), (-1.2, -1.2), (1.0, -1.3), (1.0, 3.3), (3.0, -1.5), (-1.5, 3.0), (3.3, 3.5), (-0.5, -2.5)]
BOUNDS = ((-4.0, -4.0, 0.0), (4.0, 4.0, 4.0))


def plant_parameters() -> dict[str, float]:
    """Our Quadrotor's parameter start values, from its modelDescription.xml."""
    md = read_model_description(str(fmu_path("Quadrotor")))
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type in ("Real", "Float64")}


def hover_speed(p: dict[str, float]) -> float:
    return float(np.sqrt(p["mass"] * G_ROTORPY / (4.0 * p["k_f"])))


def rotorpy_params(p: dict[str, float], drag: bool = True) -> dict:
    """Our airframe as rotorpy's `quad_params`: '+' layout (1 front, 2 left, 3 back, 4 right),
    rotors 1 and 3 turning so their drag torque is +z (our mixer), the same thrust and torque
    coefficients, motor lag and speed limits; the linear drag as rotor drag matched at hover."""
    arm = p["arm_length"]
    w_hover = hover_speed(p)
    k_d = p["drag_x"] / (4.0 * w_hover) if drag else 0.0
    k_z = p["drag_z"] / (4.0 * w_hover) if drag else 0.0
    return {
        "mass": p["mass"],
        "Ixx": p["Ixx"],
        "Iyy": p["Iyy"],
        "Izz": p["Izz"],
        "Ixy": 0.0,
        "Ixz": 0.0,
        "Iyz": 0.0,
        "num_rotors": 4,
        "rotor_pos": {
            "r1": arm * np.array([1.0, 0.0, 0.0]),
            "r2": arm * np.array([0.0, 1.0, 0.0]),
            "r3": arm * np.array([-1.0, 0.0, 0.0]),
            "r4": arm * np.array([0.0, -1.0, 0.0]),
        },
        "rotor_directions": np.array([1, -1, 1, -1]),
        "rI": np.zeros(3),
        "c_Dx": 0.0,
        "c_Dy": 0.0,
        "c_Dz": 0.0,
        "k_eta": p["k_f"],
        "k_m": p["k_m"],
        "k_d": k_d,
        "k_z": k_z,
        "k_h": 0.0,
        "k_flap": 0.0,
        "tau_m": p["tau_motor"],
        "rotor_speed_min": p["w_min"],
        "rotor_speed_max": p["w_max"],
        "motor_noise_std": 0.0,
    }


def reference(t: float) -> tuple[np.ndarray, np.ndarray]:
    """The maneuver's (position, velocity) in the plane at `t`; `examples/maneuver.rs` flies
    the same function."""
    start = HOVER
    for a, b in zip(WAYPOINTS, WAYPOINTS[1:]):
        a, b = np.array(a), np.array(b)
        length = float(np.linalg.norm(b - a))
        duration = length / SPEED
        if t < start + duration and length > 0:
            s = max((t - start) / duration, 0.0)
            velocity = np.zeros(2) if t < start else (b - a) / length * SPEED
            return a + s * (b - a), velocity
        start += duration
    return np.array(WAYPOINTS[-1]), np.zeros(2)


class Reference:
    """The maneuver as rotorpy's flat outputs (a piecewise-linear path, yaw 0)."""

    def update(self, t: float) -> dict:
        position, velocity = reference(t)
        zero = np.zeros(3)
        return {
            "x": np.array([position[0], position[1], ALTITUDE]),
            "x_dot": np.array([velocity[0], velocity[1], 0.0]),
            "x_ddot": zero,
            "x_dddot": zero,
            "x_ddddot": zero,
            "yaw": 0.0,
            "yaw_dot": 0.0,
            "yaw_ddot": 0.0,
        }


def initial_state(w_hover: float) -> dict:
    """Hovering at the first waypoint."""
    x0, y0 = WAYPOINTS[0]
    return {
        "x": np.array([x0, y0, ALTITUDE]),
        "v": np.zeros(3),
        "q": np.array([0.0, 0.0, 0.0, 1.0]),
        "w": np.zeros(3),
        "wind": np.zeros(3),
        "rotor_speeds": np.full(4, w_hover),
    }


def rotorpy_world():
    from rotorpy.world import World

    blocks = [{"extents": [x - 0.2, x + 0.2, y - 0.2, y + 0.2, 0.0, 4.0], "color": [1, 0, 0]} for x, y in PILLARS]
    (x0, y0, z0), (x1, y1, z1) = BOUNDS
    return World({"bounds": {"extents": [x0, x1, y0, y1, z0, z1]}, "blocks": blocks})


def scene_json() -> dict:
    """The same world in our scene format (boxes)."""
    return {
        "name": "peers",
        "bounds": {"min": list(BOUNDS[0]), "max": list(BOUNDS[1])},
        "obstacles": [
            {"type": "box", "center": [x, y, 2.0], "half_extents": [0.2, 0.2, 2.0], "yaw": 0.0} for x, y in PILLARS
        ],
        "person": {"start": [0.0, 0.0], "goal": [2.0, 2.0], "seed": 1, "speed": 1.0},
        "drone": {"start": [WAYPOINTS[0][0], WAYPOINTS[0][1], ALTITUDE], "yaw": 0.0},
    }


def fly_rotorpy(seconds: float, world: bool = False) -> dict:
    """rotorpy's lean loop: trajectory, SE3 controller, vehicle step; with the world, its
    collision check and an 8-ray range sensor every step."""
    from rotorpy.controllers.quadrotor_control import SE3Control
    from rotorpy.vehicles.multirotor import Multirotor

    ours = plant_parameters()
    p = rotorpy_params(ours)
    start = initial_state(hover_speed(ours))
    vehicle = Multirotor(p, initial_state=start, control_abstraction="cmd_motor_speeds", aero=True)
    controller = SE3Control(p)
    trajectory = Reference()
    if world:
        from rotorpy.sensors.range_sensors import TwoDRangeSensor

        scene = rotorpy_world()
        ranger = TwoDRangeSensor(scene, sampling_rate=int(1 / STEP), angular_resolution=45)
    state = copy.deepcopy(start)
    steps = int(round(seconds / STEP))
    errors = np.empty(steps)
    started = time.perf_counter()
    for k in range(steps):
        t = k * STEP
        flat = trajectory.update(t)
        errors[k] = np.linalg.norm(state["x"] - flat["x"])
        control = controller.update(t, state, flat)
        state = vehicle.step(state, control, STEP)
        if world:
            if len(scene.path_collisions(state["x"][None, :], 0.25)) > 0:
                raise RuntimeError(f"rotorpy collided at t = {t:.3f} s")
            ranger.measurement(state, with_noise=False)
    wall = time.perf_counter() - started
    return _result(steps, wall, errors, state["x"])


def fly_rotorpy_simulate(seconds: float) -> dict:
    """The same through rotorpy's own `simulate()` (IMU, mocap, wind and estimator included)."""
    from rotorpy.controllers.quadrotor_control import SE3Control
    from rotorpy.estimators.nullestimator import NullEstimator
    from rotorpy.sensors.external_mocap import MotionCapture
    from rotorpy.sensors.imu import Imu
    from rotorpy.simulate import simulate
    from rotorpy.vehicles.multirotor import Multirotor
    from rotorpy.wind.default_winds import NoWind
    from rotorpy.world import World

    ours = plant_parameters()
    p = rotorpy_params(ours)
    start = initial_state(hover_speed(ours))
    vehicle = Multirotor(p, initial_state=start, control_abstraction="cmd_motor_speeds", aero=True)
    mocap_params = {
        "pos_noise_density": np.zeros(3),
        "vel_noise_density": np.zeros(3),
        "att_noise_density": np.zeros(3),
        "rate_noise_density": np.zeros(3),
        "vel_artifact_max": 0,
        "vel_artifact_prob": 0,
        "rate_artifact_max": 0,
        "rate_artifact_prob": 0,
    }
    (x0, y0, z0), (x1, y1, z1) = BOUNDS
    started = time.perf_counter()
    result = simulate(
        World.empty([x0, x1, y0, y1, z0, z1]),
        copy.deepcopy(start),
        vehicle,
        SE3Control(p),
        Reference(),
        NoWind(),
        Imu(sampling_rate=int(1 / STEP)),
        MotionCapture(sampling_rate=int(1 / STEP), mocap_params=mocap_params),
        NullEstimator(),
        seconds,
        STEP,
        0.25,
        use_mocap=False,
        terminate=False,  # by default it stops once hovering at the trajectory's end (here its start)
    )
    wall = time.perf_counter() - started
    time_s, states, flats = result[0], result[1], result[3]
    errors = np.linalg.norm(states["x"] - flats["x"], axis=1)
    return _result(len(time_s), wall, errors, states["x"][-1])


def _result(steps: int, wall: float, errors: np.ndarray, final) -> dict:
    return {
        "steps": steps,
        "wall_s": wall,
        "steps_per_s": steps / wall,
        "max_error": float(np.max(errors)),
        "rms_error": float(np.sqrt(np.mean(errors**2))),
        "final": [float(v) for v in final],
    }


def maneuver_binary() -> pathlib.Path:
    """Builds and returns `examples/maneuver.rs` (release)."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "--example", "maneuver"], cwd=ROOT, check=True)
    return ROOT / "target" / "release" / "examples" / "maneuver"


def fly_quadfmu(seconds: float, world: bool = False) -> dict:
    """Our FMUs through their C functions, by the native harness; the plant's g is rotorpy's."""
    waypoints = ";".join(f"{x},{y}" for x, y in WAYPOINTS)
    args = [str(maneuver_binary()), str(seconds), str(HOVER), str(SPEED), str(ALTITUDE), waypoints, str(G_ROTORPY)]
    with tempfile.TemporaryDirectory() as tmp:
        if world:
            scene = pathlib.Path(tmp) / "peers.json"
            scene.write_text(json.dumps(scene_json()))
            args.append(str(scene))
        out = subprocess.run(args, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def same_airframe_check(seconds: float = 2.0) -> float:
    """Both plants open loop, drag off, from hover under the same rotor commands (a roll, a
    pitch and a yaw doublet): the largest position gap [m]. rotorpy integrates with RK45 at
    rtol 1e-10, ours with its 1 ms RK4 through fmpy."""
    from fmpy import simulate_fmu
    from rotorpy.vehicles.multirotor import Multirotor

    p = plant_parameters()
    rp = rotorpy_params(p, drag=False)
    w = hover_speed(p)

    def commands(t: float) -> np.ndarray:
        d = 15.0 * np.sign(np.sin(2 * np.pi * t))  # rad/s doublets
        return np.array([w - d, w + d, w - d + 5.0, w + d - 5.0]) + 3.0 * (t > 1.0)

    vehicle = Multirotor(
        rp,
        initial_state=initial_state(w),
        control_abstraction="cmd_motor_speeds",
        aero=False,
        integrator_kwargs={"method": "RK45", "rtol": 1e-10, "atol": 1e-12},
    )
    state = copy.deepcopy(initial_state(w))
    steps = int(round(seconds / STEP))
    times = np.arange(steps) * STEP
    rotorpy_x = []
    for t in times:
        state = vehicle.step(state, {"cmd_motor_speeds": commands(t)}, STEP)
        rotorpy_x.append(state["x"].copy())
    md = read_model_description(str(fmu_path("Quadrotor")))
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    table = np.zeros(steps, dtype=[("time", float)] + [(name, float) for name in inputs])
    table["time"] = times
    for i in range(4):
        table[f"rotor_speed_cmd_{i + 1}"] = [commands(t)[i] for t in times]
    x0, y0 = WAYPOINTS[0]
    start = {"g": G_ROTORPY, "drag_x": 0.0, "drag_y": 0.0, "drag_z": 0.0, "x": x0, "y": y0, "z": ALTITUDE}
    start.update({f"rotor_speed_{i}": w for i in range(1, 5)})
    ours = simulate_fmu(
        str(fmu_path("Quadrotor")),
        start_values=start,
        input=table,
        stop_time=seconds,
        output_interval=STEP,
        output=["x", "y", "z"],
    )
    ours_x = np.stack([ours["x"][1:], ours["y"][1:], ours["z"][1:]], axis=1)
    return float(np.max(np.linalg.norm(np.array(rotorpy_x) - ours_x, axis=1)))


def compare(seconds: float) -> list[dict]:
    """The side-by-side rows: each rotorpy variant against our FMUs on the same task."""
    ours_plain = fly_quadfmu(seconds)
    ours_world = fly_quadfmu(seconds, world=True)
    rows = [
        ("rotorpy lean loop vs our 2 FMUs (C ABI)", fly_rotorpy(seconds), ours_plain),
        ("rotorpy simulate() vs our 2 FMUs (C ABI)", fly_rotorpy_simulate(seconds), ours_plain),
        ("with 10 obstacles + 8-ray range sensor (rotorpy lean loop vs our 3 FMUs)", fly_rotorpy(seconds, world=True), ours_world),
    ]
    return [{"task": task, "rotorpy": theirs, "quadfmu": ours, "ratio": theirs["wall_s"] / theirs["steps"] / (ours["wall_s"] / ours["steps"])} for task, theirs, ours in rows]


def markdown(rows: list[dict], gap: float, seconds: float) -> str:
    lines = [
        f"Maneuver: {seconds:g} s simulated at 1 kHz (physics and controller), airframe Iris (our Quadrotor defaults).",
        f"Same-airframe check (open loop, drag off, 2 s of rotor doublets): largest position gap {gap:.2e} m.",
        "",
        "| task | rotorpy steps/s | quadfmu steps/s | ratio | tracking RMS / max, rotorpy [m] | tracking RMS / max, quadfmu [m] |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        a, b = r["rotorpy"], r["quadfmu"]
        lines.append(
            f"| {r['task']} | {a['steps_per_s']:,.0f} | {b['steps_per_s']:,.0f} | {r['ratio']:,.0f}x "
            f"| {a['rms_error']:.3f} / {a['max_error']:.3f} | {b['rms_error']:.3f} / {b['max_error']:.3f} |"
        )
    return "\n".join(lines) + "\n"


def report(seconds: float) -> str:
    """The markdown report: the airframe check and the side-by-side rows."""
    gap = same_airframe_check()
    return markdown(compare(seconds), gap, seconds)
