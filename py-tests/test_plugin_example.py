"""The README's plug-in guide, tested: our FollowController FMU closed around a quadrotor plant
written here in plain numpy (not our Quadrotor FMU), following a person who walks east.

Everything the plant needs comes from the guide: world ENU and body FLU, the quaternion scalar
first (w, x, y, z) rotating body vectors into the world, the rotor table ("+": 1 front
clockwise, 2 left counter-clockwise, 3 back clockwise, 4 right counter-clockwise, seen from
above), "no return" as hit_K = false and d_min = max_range, and the call order: set the inputs
at t, read the rotor commands, doStep(t, h), then advance the plant over [t, t + h].
The airframe's numbers are read from the Quadrotor FMU's modelDescription (its defaults)."""

import numpy as np
from fmpy import read_model_description

from quadfmu import fmu_path
from harness import Fmu

H = 0.002


def airframe() -> dict:
    md = read_model_description(str(fmu_path("Quadrotor", "fmi3")))
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Float64"}


def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class NumpyQuadrotor:
    """A rigid body with four "+" rotors, first-order motors and linear body drag."""

    def __init__(self, a: dict, position):
        self.a = a
        hover = np.sqrt(a["mass"] * a["g"] / (4 * a["k_f"]))
        # state: position, velocity (world), quaternion (w, x, y, z), body rates, rotor speeds
        self.x = np.concatenate([position, np.zeros(3), [1.0, 0, 0, 0], np.zeros(3), np.full(4, hover)])

    def derivative(self, x, command):
        a = self.a
        v, q, omega, w = x[3:6], x[6:10], x[10:13], x[13:17]
        thrust = a["k_f"] * w ** 2
        R = rotation(q)
        l = a["arm_length"]
        torque = np.array([l * (thrust[1] - thrust[3]), l * (thrust[2] - thrust[0]),
                           a["k_m"] * (w[0] ** 2 - w[1] ** 2 + w[2] ** 2 - w[3] ** 2)])
        inertia = np.array([a["Ixx"], a["Iyy"], a["Izz"]])
        drag = np.array([a["drag_x"], a["drag_y"], a["drag_z"]])
        force = R @ (np.array([0, 0, thrust.sum()]) - drag * (R.T @ v)) - np.array([0, 0, a["mass"] * a["g"]])
        qw, qv = q[0], q[1:]
        dq = 0.5 * np.concatenate([[-qv @ omega], qw * omega + np.cross(qv, omega)])
        domega = (torque - np.cross(omega, inertia * omega)) / inertia
        dw = (np.clip(command, a["w_min"], a["w_max"]) - w) / a["tau_motor"]
        return np.concatenate([v, force / a["mass"], dq, domega, dw])

    def advance(self, command, h):
        f, x = self.derivative, self.x
        k1 = f(x, command)
        k2 = f(x + 0.5 * h * k1, command)
        k3 = f(x + 0.5 * h * k2, command)
        k4 = f(x + h * k3, command)
        self.x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.x[6:10] /= np.linalg.norm(self.x[6:10])

    def outputs(self) -> dict:
        names = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"]
        return dict(zip(names, self.x[:13]))


def fly(rotor_order=(0, 1, 2, 3), seconds=12.0):
    """The closed loop; `rotor_order` maps the controller's commands onto the plant's rotors.
    Returns the plant's final state and the setpoint errors after 8 s."""
    controller = Fmu("fmi3", "CoSimulation", "FollowController")
    plant = NumpyQuadrotor(airframe(), position=[-1.2, 0.0, 1.5])
    # no obstacles: every ray without a return, d_min at the sensors' range
    no_return = {f"hit_{ray}": False for ray in ["N", "NE", "E", "SE", "S", "SW", "W", "NW"]}
    controller.initialize(d_min=5.0, **no_return, **plant.outputs())
    commands = [f"rotor_speed_cmd_{i}" for i in range(1, 5)]
    errors, t, speed = [], 0.0, 0.8
    for k in range(int(seconds / H)):
        t = k * H
        person = {"person_x": speed * max(t - 2.0, 0.0), "person_vx": speed if t > 2.0 else 0.0}
        controller.set(**plant.outputs(), **person)
        command = np.array(controller.get(*commands))[list(rotor_order)]
        controller.step(t, H)
        plant.advance(command, H)
        if t > 8.0:
            setpoint = np.array([person["person_x"] - 1.2, 0.0, 1.5])
            errors.append(np.linalg.norm(plant.x[:3] - setpoint))
    controller.free()
    return plant.x, errors


def test_follow_controller_flies_a_numpy_plant_behind_a_walking_person():
    state, errors = fly()
    # the drone follows 1.2 m behind at 1.5 m: the steady error of seed 000's cascade on a
    # walking target is a few centimetres (our own Quadrotor: 0.08 m RMS in the open scene)
    print(f"setpoint error after 8 s: max {max(errors):.3f} m, RMS {np.sqrt(np.mean(np.square(errors))):.3f} m")
    assert np.isfinite(state).all()
    assert max(errors) < 0.15, max(errors)  # measured 0.058 m
    assert np.sqrt(np.mean(np.square(errors))) < 0.1


def test_a_wrong_rotor_table_is_caught():
    """The guide's rotor table is load-bearing: rotors 2 and 4 swapped (a plant that numbers
    them the other way round) loses the vehicle within seconds."""
    state, errors = fly(rotor_order=(0, 3, 2, 1), seconds=10.0)
    assert not np.isfinite(state).all() or max(errors) > 5.0
