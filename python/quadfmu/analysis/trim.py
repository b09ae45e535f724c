"""Operating points of the closed loop (hover, straight following, a coordinated turn, near a
wall), found by a Newton solve on the FMUs' own Model Exchange derivatives.
Command line: `python -m quadfmu.cli.trim`.

The controller is the default wiring's FollowController unless a `ControllerSpec` says
otherwise: `tracker(model, estimator)` is a member of the tracking family (docs/tracking-family.md)
flying a reference, with the same plant and the same residuals.
"""

from __future__ import annotations

import json
import math
import pathlib
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import root
from scipy.spatial.transform import Rotation

from quadfmu import fmu_path
from quadfmu.analysis.linearize import MEInstance
from quadfmu.sim.model_description import states
from quadfmu.sim.parameters import parameters
from quadfmu.sim.roles import loop as loop_of
from quadfmu.sim.wiring import load


def wired(source: str, target: str) -> list[str]:
    """The variables `wiring/person_following.json` connects from `source` into `target`, in
    its order. The loop here uses one name for both ends, so a connection that renames is refused."""
    links = [c for c in load().into(target) if c.source == source]
    renamed = [f"{c.source}.{c.output} -> {c.target}.{c.input}" for c in links if c.output != c.input]
    if renamed or not links:
        raise ValueError(f"trim needs same-named connections from {source} into {target}: "
                         + (", ".join(renamed) if renamed else "there are none"))
    return [c.input for c in links]


#: The units playing plant, controller and sensors in the default wiring (quadfmu.sim.roles)
PARTS = loop_of()
PLANT, CONTROLLER, SENSORS = PARTS.plant, PARTS.controller, PARTS.sensors
PLANT_OUTPUTS = wired(PLANT.name, CONTROLLER.name)  # what the controller measures
ROTOR_COMMANDS = wired(CONTROLLER.name, PLANT.name)
ROTOR_SPEEDS = [f"rotor_speed_{i}" for i in range(1, 5)]
WRENCH = ["thrust_cmd", "torque_x", "torque_y", "torque_z"]
CONTROLLER_STATES = states(CONTROLLER.model)  # in the order of its state vector
POSE = wired(PLANT.name, SENSORS.name)  # what the sensors read
#: The controller's settings in every trim and linear model: the yaw scan is a reference signal
#: (a sinusoid added to the heading), not part of the loops, so the loops are analysed without it.
ANALYSIS = {"yaw_scan": 0.0}
PERSON = ["person_x", "person_y", "person_z", "person_vx", "person_vy", "person_yaw", "person_yaw_rate"]
PERSON_POSITION = PERSON[:3]


@dataclass
class Motion:
    """A steady motion: the person's position, velocity and yaw at t = 0 and its yaw rate; the
    drone turns about `center` at the yaw rate (0 for straight motion). For a tracker the person
    is the reference it flies (position, velocity, yaw and yaw rate; see `tracker`)."""

    name: str
    person: tuple[float, float] = (1.2, 0.0)
    person_velocity: tuple[float, float] = (0.0, 0.0)
    person_yaw: float = 0.0
    yaw_rate: float = 0.0
    center: tuple[float, float] = (0.0, 0.0)
    scene: str | None = None  # a scene file: the sensors join the loop
    frozen_at: tuple[float, float] | None = None  # pin the drone's x, y: a frozen (not steady) point
    controller: dict = field(default_factory=dict)  # controller parameter overrides


def hover() -> Motion:
    return Motion("hover")


def following(speed: float = 1.5) -> Motion:
    return Motion(f"following {speed:g} m/s", person_velocity=(speed, 0.0))


def level_flight(speed: float = 1.5) -> Motion:
    """A tracker's straight level flight: the reference moves at `speed` along x."""
    return Motion(f"flight {speed:g} m/s", person_velocity=(speed, 0.0))


def turn(speed: float = 1.5, radius: float = 6.0) -> Motion:
    """The person walks a circle of `radius` counter-clockwise at `speed`, seen at angle 0."""
    return Motion(f"turn {speed:g} m/s, R = {radius:g} m", person=(radius, 0.0), person_velocity=(0.0, speed),
                  person_yaw=math.pi / 2, yaw_rate=speed / radius)


def wall_scene(distance: float, directory) -> pathlib.Path:
    """A scene with one long wall along x whose face is `distance` to the left (+y) of the
    origin: the drone is pinned at y = 0 beside it."""
    thickness = 0.2
    scene = {"name": f"wall-{distance:g}", "bounds": {"min": [-30.0, -30.0, 0.0], "max": [30.0, 30.0, 6.0]},
             "obstacles": [{"type": "box", "center": [0.0, distance + thickness / 2, 1.5],
                            "half_extents": [25.0, thickness / 2, 1.5], "yaw": 0.0}],
             "person": {"start": [-15.0, 0.0], "goal": [15.0, 0.0], "seed": 1, "speed": 1.0},
             "drone": {"start": [-16.2, 0.0, 1.5], "yaw": 0.0}}
    path = pathlib.Path(directory) / f"wall-{distance:g}.json"
    path.write_text(json.dumps(scene, indent=1))
    return path


def near_wall(distance: float, directory) -> Motion:
    """At the setpoint with a wall `distance` away (face to drone center). Inside the field's
    full-strength range the avoidance force (bounded by f_max = 2.5) outweighs any bounded
    setpoint error (error_max = 2 m), by design, so there is no hover equilibrium there: the
    point is frozen. The drone is pinned at the setpoint; attitude, rotors, altitude and the
    controller's states are trimmed; the horizontal acceleration the field causes is left over
    (and reported). The linear model is the local (frozen-time) one at that point."""
    return Motion(f"wall at {distance:g} m (frozen)", scene=str(wall_scene(distance, directory)), frozen_at=(0.0, 0.0))


def wall_following(gap: float, speed: float, directory) -> Motion:
    """Following a person who walks parallel to a wall, `speed` m/s along it, with the wall face
    `gap` from the drone's centre (just beyond the safety filter's body radius + margin) and the
    setpoint 0.3 m from the face, inside that radius: the filter's constraint on the nearest
    remembered wall point is active, and the lateral loop closes through it (the barrier
    dynamics h'' + 2 lambda h' + lambda^2 h = 0 replace the position PD across the wall). The
    drone is pinned beside the wall (a frozen point: the constraint holds it, so the residual
    lateral acceleration is the constraint's); the memory holds the rays' hits there."""
    person = (1.2, gap - 0.3)
    return Motion(f"wall following at {gap:g} m, {speed:g} m/s (constraint active, frozen)",
                  person=person, person_velocity=(speed, 0.0), scene=str(wall_scene(gap, directory)),
                  frozen_at=(0.0, 0.0))


@dataclass(frozen=True)
class ControllerSpec:
    """The controller of a loop: its FMU, the states the trim solves for (and the linear model
    keeps), the reference inputs that drive the closed loop's positions, settings held at every
    point, the reference inputs of a motion at t = 0 and a guess of the drone's position."""

    model: str
    states: list[str]
    reference_position: list[str]
    settings: dict
    reference: Callable[[Motion], dict]
    position_guess: Callable[[Motion, dict], list[float]]  # (motion, the controller's parameters)


def _person(motion: Motion) -> dict:
    return dict(zip(PERSON, [*motion.person, 0.0, *motion.person_velocity, motion.person_yaw, motion.yaw_rate]))


def _behind_the_person(motion: Motion, setting: dict) -> list[float]:
    d, yaw = setting["follow_dist"], motion.person_yaw
    return [motion.person[0] - d * math.cos(yaw), motion.person[1] - d * math.sin(yaw), setting["altitude"]]


#: FollowController following the person
FOLLOW = ControllerSpec(CONTROLLER.model, CONTROLLER_STATES, PERSON_POSITION, ANALYSIS, _person, _behind_the_person)

#: The tracking family's reference inputs (docs/tracking-family.md), and the altitude it is flown at
REFERENCE = ["ref_x", "ref_y", "ref_z", "ref_vx", "ref_vy", "ref_vz", "ref_ax", "ref_ay", "ref_az",
             "ref_jx", "ref_jy", "ref_jz", "ref_yaw", "ref_yaw_rate"]
TRACKING_ALTITUDE = 1.5
#: The wrench estimator's states in every member (`est_momentum_*`, `est_gamma2_*`)
ESTIMATOR_PREFIX = "est_"
#: Seed 002's extended state observer's states in every member (`eso_rate_*`, `eso_disturbance_*`):
#: the analysis runs with the observer off, so they hold and nothing reads them
OBSERVER_PREFIX = "eso_"
#: AsmcTracker's adaptive bound estimates (`asmc_theta_*`). The analysis freezes them at their start
#: (0), the frozen-parameter linearization of an adaptive law: the loop at the bounds it has. They are
#: no equilibrium states where a sliding surface stays off 0 (in 1.5 m/s flight the drag, which the
#: law does not model, leaves S_L ~ 0.1 m/s, and the bound grows at Gamma |S| ~ 1e-4 m/s^2 per
#: second, 1e4 times slower than the loops), so they are left out of the trim and the linear model.
ADAPTIVE_PREFIX = "asmc_theta_"


def _track(motion: Motion) -> dict:
    if motion.yaw_rate != 0.0:
        raise ValueError(f"{motion.name}: a tracker's reference here is straight (a turn needs its acceleration and jerk)")
    return dict(zip(REFERENCE, [*motion.person, TRACKING_ALTITUDE, *motion.person_velocity, *[0.0] * 7, motion.person_yaw, 0.0]))


def tracker(model: str, estimator: bool = False) -> ControllerSpec:
    """A member of the tracking family flying the motion's reference (level, at
    TRACKING_ALTITUDE), its wrench estimator on or off. Off, the estimator's states hold and no
    output reads them: they are left out of the trim (held at their start) and of the linear
    model (`quadfmu.analysis.loops.loop_model` checks that they are decoupled). Adaptive bound
    estimates are frozen the same way (ADAPTIVE_PREFIX)."""
    kept = [s for s in states(model)
            if (estimator or not s.startswith(ESTIMATOR_PREFIX)) and not s.startswith((ADAPTIVE_PREFIX, OBSERVER_PREFIX))]
    return ControllerSpec(model, kept, REFERENCE[:3], {"wrench_estimator": estimator}, _track,
                          lambda motion, _: [*motion.person, TRACKING_ALTITUDE])


@dataclass
class OperatingPoint:
    motion: Motion
    plant: dict  # Quadrotor states and inputs
    controller: dict  # FollowController inputs (Reals and Booleans) and states
    sensors: dict  # ProximitySensors inputs (empty without a scene)
    residual: float  # the largest trim residual
    acceleration: np.ndarray  # the drone's acceleration there (zero at a steady point but centripetal)
    spec: ControllerSpec = FOLLOW


class Loop:
    """Quadrotor, the controller (FollowController unless `spec` says otherwise) and (with a
    scene) ProximitySensors in Model Exchange, wired by `wiring/person_following.json`,
    evaluated at a given state."""

    def __init__(self, motion: Motion, version: str = "fmi3", spec: ControllerSpec = FOLLOW):
        self.motion, self.spec = motion, spec
        self.plant = MEInstance(fmu_path(PLANT.model, version), {}, "trim-plant")
        self.controller = MEInstance(fmu_path(spec.model, version), {**spec.settings, **motion.controller},
                                     "trim-controller")
        self.sensors = None
        links = load().into(CONTROLLER.name)
        self.sensor_links = [c for c in links if c.source == SENSORS.name]
        if motion.scene is not None:
            self.sensors = MEInstance(fmu_path(SENSORS.model, version), {"scene": str(motion.scene)}, "trim-sensors")

    def sensor_readings(self, pose: dict) -> tuple[dict, dict]:
        """Sensor outputs for the controller at a pose: (Reals, Booleans) by controller input."""
        if self.sensors is None:
            return {}, {}
        self.sensors.set_reals(POSE, [pose[n] for n in POSE])
        reals, bools = {}, {}
        for c in self.sensor_links:
            v = self.sensors.variables[c.output]
            if v.type == "Boolean":
                bools[c.input] = bool(self.sensors.fmu.getBoolean([v.valueReference])[0])
            else:
                reals[c.input] = float(self.sensors.get([c.output])[0])
        return reals, bools

    def set_controller_states(self, values) -> None:
        """The controller's states of the spec (the others, held, keep theirs)."""
        x = self.controller.continuous_states()
        names = [s.name for s in self.controller.states]
        for name, value in zip(self.spec.states, values):
            x[names.index(name)] = value
        self.controller.set_continuous_states(x)

    def close(self):
        for unit in (self.plant, self.controller, self.sensors):
            if unit is not None:
                unit.close()


def _quaternion(vector_part) -> np.ndarray:
    v = np.asarray(vector_part, dtype=float)
    return np.concatenate([[math.sqrt(max(0.0, 1.0 - v @ v))], v])


def _position_index(spec: ControllerSpec) -> int:
    """Where the position starts in the unknowns: after the quaternion's vector part, the four
    rotor speeds and the controller's states."""
    return 7 + len(spec.states)


def _unpack(motion: Motion, z, spec: ControllerSpec = FOLLOW) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
    """(plant state, controller state, position, reference inputs) from the unknowns."""
    q = _quaternion(z[0:3])
    at = _position_index(spec)
    rotors, controller = z[3:7], z[7:at]
    position = np.array([*motion.frozen_at, z[at]]) if motion.frozen_at is not None else np.array(z[at:])
    omega = motion.yaw_rate
    offset = position[:2] - np.array(motion.center)
    velocity = np.array([*motion.person_velocity, 0.0]) if omega == 0 else np.array([-omega * offset[1], omega * offset[0], 0.0])
    rates = Rotation.from_quat([*q[1:], q[0]]).inv().apply([0.0, 0.0, omega])  # R^T (0, 0, omega)
    plant = np.concatenate([position, velocity, q, rates, rotors])
    return plant, np.array(controller), position, spec.reference(motion)


def _evaluate(loop: Loop, z) -> tuple[np.ndarray, dict]:
    motion = loop.motion
    plant_x, controller_x, _, person = _unpack(motion, z, loop.spec)
    loop.plant.set_continuous_states(plant_x)
    measured = dict(zip(PLANT_OUTPUTS, loop.plant.get(PLANT_OUTPUTS)))
    readings, _ = loop.sensor_readings(measured)
    inputs = {**measured, **person, **readings}
    loop.controller.set_reals(list(inputs), list(inputs.values()))
    loop.set_controller_states(controller_x)
    commands = loop.controller.get(ROTOR_COMMANDS)
    loop.plant.set_reals(ROTOR_COMMANDS, commands)
    plant_dot = loop.plant.state_derivatives()
    controller_dot = loop.controller.state_derivatives()[[s.name in loop.spec.states for s in loop.controller.states]]
    omega = np.array([0.0, 0.0, motion.yaw_rate])
    centripetal = np.cross(omega, plant_x[3:6])
    translational = (plant_dot[3:6] - centripetal)[2:] if motion.frozen_at is not None else plant_dot[3:6] - centripetal
    residual = np.concatenate([translational, plant_dot[10:13], plant_dot[13:17], controller_dot])
    values = {"acceleration": plant_dot[3:6], "plant": {**dict(zip([s.name for s in loop.plant.states], plant_x)), **dict(zip(ROTOR_COMMANDS, commands))},
              "controller": {**inputs, **dict(zip(loop.spec.states, controller_x))},
              "sensors": {n: measured[n] for n in POSE} if loop.sensors else {}}
    return residual, values


def trim(motion: Motion, version: str = "fmi3", guess: OperatingPoint | None = None,
         spec: ControllerSpec = FOLLOW) -> OperatingPoint:
    """The operating point of `motion` with the controller of `spec`: Newton (MINPACK hybrd) on
    the FMUs' derivatives."""
    setting = {**{n: p.start for n, p in parameters(spec.model).items()}, **motion.controller}
    yaw = motion.person_yaw
    z0 = np.array([0.0, 0.0, math.sin(yaw / 2), *[793.5] * 4, *[0.0] * len(spec.states), *spec.position_guess(motion, setting)])
    at = _position_index(spec)
    if motion.frozen_at is not None:
        z0 = np.concatenate([z0[:at], z0[at + 2:]])
    loop = Loop(motion, version, spec)
    try:
        if loop.sensors is not None:
            # the hit flags are discrete inputs: fix them at the start pose (a flat wall keeps them)
            _, values = _evaluate(loop, z0)
            _, flags = loop.sensor_readings(values["sensors"])
            loop.controller.close()
            loop.controller = MEInstance(fmu_path(spec.model, version), {**spec.settings, **motion.controller, **flags,
                                         **{k: v for k, v in values["controller"].items() if k not in spec.states}},
                                         "trim-controller")
            if {"force_x", "force_y"} <= set(spec.states):
                # start the smoothed force at the field there: the hybrid Newton stalls from zero
                _evaluate(loop, z0)
                f_rep_x, f_rep_y, f_vor_x, f_vor_y, weight = loop.controller.get(["f_rep_x", "f_rep_y", "f_vor_x", "f_vor_y", "blend_weight"])
                z0[7 + spec.states.index("force_x")] = weight * (f_rep_x + f_vor_x)
                z0[7 + spec.states.index("force_y")] = weight * (f_rep_y + f_vor_y)
        solution = root(lambda z: _evaluate(loop, z)[0], z0, method="hybr", tol=1e-13)
        residual, values = _evaluate(loop, solution.x)
        values["controller"].update(loop.sensor_readings(values["sensors"])[1])
        values["controller"].update({**spec.settings, **motion.controller})
        return OperatingPoint(motion, values["plant"], values["controller"], values["sensors"], float(np.max(np.abs(residual))),
                              values["acceleration"], spec)
    finally:
        loop.close()
