"""The Quadrotor through fmpy's simulate_fmu, every interface of both versions: hover, free fall,
ME against CS, the unit quaternion, the Crazyflie parameters, variable communication steps
(fmpy's validation of every FMU is in test_every_fmu.py)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import INTERFACES, VERSIONS
from quadfmu import fmu_path

G = 9.80665


def hover_speed(mass=1.5, k_f=5.84e-6, g=G):
    return math.sqrt(mass * g / (4 * k_f))


def hover_start(w):
    return {**{f"rotor_speed_cmd_{i}": w for i in range(1, 5)}, **{f"rotor_speed_{i}": w for i in range(1, 5)}}


def simulate(version, interface, stop, start_values, **kw):
    options = dict(relative_tolerance=1e-8) if interface == "ModelExchange" else dict(step_size=1e-3)
    options.update(kw)
    return simulate_fmu(
        str(fmu_path("Quadrotor", version)), fmi_type=interface, stop_time=stop, start_values=start_values,
        output=["x", "y", "z", "vz", "roll", "pitch", "yaw", "qw", "qx", "qy", "qz"], **options)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_hover_drifts_less_than_1e_9_m_in_10_s(version, interface):
    result = simulate(version, interface, 10.0, {"x": 0.0, "y": 0.0, "z": 1.5, **hover_start(hover_speed())})
    drift = np.max(np.sqrt(result["x"] ** 2 + result["y"] ** 2 + (result["z"] - 1.5) ** 2))
    assert drift < 1e-9, drift
    assert result["time"][-1] == pytest.approx(10.0)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_free_fall_with_stopped_rotors_matches_g_t2_over_2(version, interface):
    start = {"z": 100.0, "drag_x": 0.0, "drag_y": 0.0, "drag_z": 0.0,
             **{f"rotor_speed_cmd_{i}": 0.0 for i in range(1, 5)}, **{f"rotor_speed_{i}": 0.0 for i in range(1, 5)}}
    result = simulate(version, interface, 3.0, start)
    t = result["time"]
    error = np.max(np.abs(result["z"] - (100.0 - 0.5 * G * t**2)))
    if interface == "CoSimulation":
        # RK4 integrates a quadratic exactly: only round-off of the 100 m offset remains
        assert error < 1e-10
    else:
        # CVode at relative tolerance 1e-8 on |z| <= 100 m: allow 10 x rtol x |z|
        assert error < 10 * 1e-8 * 100.0


def maneuver_start(w):
    """A 5 s maneuver from start values alone (constant inputs, so ME and CS see the same
    signal): rotors spin up from hover towards unequal commands (collective, roll, pitch and
    yaw torque at once) from a moving, rotating start; the vehicle tilts, turns and drifts,
    and falls about 10 m: free flight, so the ground contact is off (test_ground_contact.py
    covers it)."""
    return {
        "z": 1.5, "vx": 1.0, "vy": -0.5, "r": 0.3, "ground_contact": False,
        **{f"rotor_speed_{i}": w for i in range(1, 5)},
        "rotor_speed_cmd_1": w + 4.0, "rotor_speed_cmd_2": w + 6.0,
        "rotor_speed_cmd_3": w + 2.0, "rotor_speed_cmd_4": w - 1.0,
    }


@pytest.mark.parametrize("version", VERSIONS)
def test_model_exchange_and_co_simulation_agree_within_1e_5_m_over_a_5_s_maneuver(version):
    start = maneuver_start(hover_speed())
    me = simulate(version, "ModelExchange", 5.0, start, output_interval=0.01)
    cs = simulate(version, "CoSimulation", 5.0, start, output_interval=0.01, step_size=0.01)
    assert np.allclose(me["time"], cs["time"])
    assert np.max(np.abs(cs["roll"])) > 0.1 and np.max(np.abs(cs["pitch"])) > 0.1, "the maneuver must tilt"
    assert np.max(np.hypot(cs["x"], cs["y"])) > 1.0, "the maneuver must move the vehicle"
    for axis in "xyz":
        assert np.max(np.abs(me[axis] - cs[axis])) < 1e-5, axis


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_quaternion_stays_unit_norm_while_tumbling(version, interface):
    start = {"p": 3.0, "q": -2.0, "r": 5.0, **hover_start(hover_speed())}
    result = simulate(version, interface, 5.0, start)
    norm = np.sqrt(result["qw"] ** 2 + result["qx"] ** 2 + result["qy"] ** 2 + result["qz"] ** 2)
    # CS: RK4 at 1 ms on |omega| ~ 6 rad/s leaves ~1e-12 per step, pulled back by k_norm;
    # ME: CVode's local error control at rtol 1e-8 bounds the drift at about 10 x rtol
    bound = 1e-9 if interface == "CoSimulation" else 1e-7
    assert np.max(np.abs(norm - 1.0)) < bound


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("preset", ["crazyflie2.json", "seed004-f450.json"])
def test_airframe_preset_files_hover(version, preset):
    import json
    from harness import ROOT

    params = json.loads((ROOT / "airframes" / preset).read_text())
    w = hover_speed(params["mass"], params["k_f"])
    assert params["w_min"] < w < params["w_max"]
    result = simulate(version, "CoSimulation", 2.0, {**params, "z": 1.0, **hover_start(w)})
    assert np.max(np.abs(result["z"] - 1.0)) < 1e-9


@pytest.mark.parametrize("version", VERSIONS)
def test_seed004_rotor_limits_hold_1200_to_8000_rpm(version):
    """Seed 004's preset clamps every command into 1200-8000 rpm: a command of 0 spins the
    rotors down to 1200 rpm and no further, one of 20000 rpm up to 8000 rpm (the motor lag's
    0.0136 s leaves e^-73 of the step after 1 s)."""
    import json
    from harness import ROOT

    params = json.loads((ROOT / "airframes" / "seed004-f450.json").read_text())
    rpm = 2 * math.pi / 60
    assert params["w_min"] == pytest.approx(1200 * rpm, rel=1e-9) and params["w_max"] == pytest.approx(8000 * rpm, rel=1e-9)
    w = hover_speed(params["mass"], params["k_f"])
    for command, limit in ((0.0, params["w_min"]), (20000 * rpm, params["w_max"])):
        start = {**params, "z": 50.0, **hover_start(w), **{f"rotor_speed_cmd_{i}": command for i in range(1, 5)}}
        result = simulate_fmu(str(fmu_path("Quadrotor", version)), fmi_type="CoSimulation", stop_time=1.0,
                              start_values=start, step_size=1e-3, output=["rotor_speed_1", "rotor_speed_3"])
        for name in ("rotor_speed_1", "rotor_speed_3"):
            assert result[name][-1] == pytest.approx(limit, rel=1e-9)
            assert np.all(result[name] >= params["w_min"] * (1 - 1e-12))
            assert np.all(result[name] <= params["w_max"] * (1 + 1e-12))


@pytest.mark.parametrize("version", VERSIONS)
def test_variable_communication_steps_not_multiples_of_the_internal_step(version):
    """canHandleVariableCommunicationStepSize: irregular steps (shorter last substeps) land
    on the same trajectory as regular ones, to the RK4 accuracy at 1 ms (~1e-12 m here)."""
    from harness import Fmu

    start = maneuver_start(hover_speed())
    steps = [0.0105, 0.003, 0.02, 0.0001, 0.0437, 0.001, 0.0217]
    regular, irregular = Fmu(version, "CoSimulation"), Fmu(version, "CoSimulation")
    regular.initialize(**start)
    irregular.initialize(**start)
    t = 0.0
    while t < 2.0 - 1e-12:
        h = min(steps[int(t * 1e4) % len(steps)], 2.0 - t)
        irregular.step(t, h)
        t += h
    for n in range(200):
        regular.step(n * 0.01, 0.01)
    a, b = regular.get("time", "x", "y", "z", "roll"), irregular.get("time", "x", "y", "z", "roll")
    assert a[0] == pytest.approx(2.0) and b[0] == pytest.approx(2.0, abs=1e-12)
    assert np.max(np.abs(np.array(a[1:]) - np.array(b[1:]))) < 1e-9
    regular.free()
    irregular.free()
