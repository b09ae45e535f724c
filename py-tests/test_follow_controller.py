"""FollowController through the real FMUs: ME and CS with recorded inputs, exact
Jacobian against central differences, hysteresis events, bad parameters and inputs."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import INTERFACES, VERSIONS
from quadfmu import fmu_path
from harness import Fmu, expect_error

W0 = math.sqrt(1.5 * 9.80665 / (4 * 5.84e-6))
DIRS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"]
#: seed 000's method alone: its field and hysteresis, the rigid setpoint, no safety filter, no scan
SEED = dict(avoidance_enabled=True, safety_filter=False, setpoint_mode="behind", yaw_scan=0.0)


def recorded_inputs():
    """A recorded approach: the vehicle wobbles 0.1 m about its setpoint (0.5 Hz)
    while a pillar's east-side point comes within range and leaves again."""
    t = np.linspace(0.0, 4.0, 401)
    names = ["x", "y", "z", "vx", "vy", "vz", "qw", "person_x", "d_min", "hit_E_x", "hit_E_y", "hit_E_z"]
    signal = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    signal["time"] = t
    signal["x"] = -1.2 + 0.1 * np.sin(2 * np.pi * 0.5 * t)
    signal["vx"] = 0.1 * np.pi * np.cos(2 * np.pi * 0.5 * t)
    signal["y"] = 0.2 * np.sin(2 * np.pi * 0.25 * t)
    signal["z"], signal["qw"], signal["person_x"] = 1.5, 1.0, 0.0
    signal["d_min"] = 5.0 - 1.0 * t  # a pillar approaching to 1 m at t = 4 s
    signal["hit_E_x"], signal["hit_E_z"] = signal["x"] + signal["d_min"], 1.5
    return signal


def run(version, interface, **start):
    return simulate_fmu(str(fmu_path("FollowController", version)), fmi_type=interface, stop_time=4.0,
                        input=recorded_inputs(), start_values={**SEED, **start}, step_size=0.002, output_interval=0.01,
                        output=["rotor_speed_cmd_1", "rotor_speed_cmd_2", "rotor_speed_cmd_3", "rotor_speed_cmd_4",
                                "thrust_cmd", "pitch_des", "error_x", "altitude_integral", "blend_weight", "avoidance_active",
                                "switching_function"])


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_simulates_with_recorded_inputs(version, interface):
    r = run(version, interface)
    for i in range(1, 5):
        w = r[f"rotor_speed_cmd_{i}"]
        assert np.all(np.isfinite(w)) and np.all(w > 0.5 * W0) and np.all(w < 1.5 * W0)
    # heading 0, no field: pitch_des = (kp_xy e_x + kd_xy (0 - vx)) / g, exactly; in CS the
    # command uses the inputs held at the last 2 ms sample
    vx = np.interp(r["time"], recorded_inputs()["time"], recorded_inputs()["vx"])
    expected = (2.25 * r["error_x"] - 2.7 * vx) / 9.80665
    # (CS outputs at t come from the inputs held since the last sample, up to 10 ms earlier)
    assert np.max(np.abs(r["pitch_des"] - expected)) < (1e-9 if interface == "ModelExchange" else 5e-3)
    # without a hit flag the field is empty, but the weight follows d_min
    assert r["blend_weight"][0] == 0.0 and r["blend_weight"][-1] == 1.0
    if interface == "CoSimulation":
        # sampled: the mode switches at the first sample with d_min < d_on = 1.5 m (t = 3.5 s).
        # (fmpy's ME driver applies inputs at output points without entering event mode, so
        # input-driven switches are tested through the event interface below.)
        on = np.flatnonzero(r["avoidance_active"])
        # (d_min = 1.5 exactly at the 3.5 s point is not below d_on; the next input, one 10 ms
        # communication step later, is, and the output shows after that step)
        assert not r["avoidance_active"][0] and len(on) and 3.5 < r["time"][on[0]] <= 3.52 + 1e-9


def test_model_exchange_and_co_simulation_agree_on_the_recorded_inputs():
    me, cs = run("fmi3", "ModelExchange"), run("fmi3", "CoSimulation")
    early = cs["time"] < 3.4  # before the mode switch (which ME only sees at events)
    for name in ("rotor_speed_cmd_1", "thrust_cmd", "pitch_des"):
        m = np.interp(cs["time"], me["time"], me[name])
        # CS holds the inputs over each 2 ms sample and reports outputs a step later
        assert np.max(np.abs(m - cs[name])[early]) < 0.02 * max(1.0, np.max(np.abs(cs[name]))), name


@pytest.mark.parametrize("version", VERSIONS)
def test_hysteresis_switches_through_model_exchange_events(version):
    from ctypes import c_double

    fmu = Fmu(version, "ModelExchange", model="FollowController")
    fmu.initialize(**SEED)

    def indicator():
        z = (c_double * 1)()
        fmu.fmu.getEventIndicators(z, 1)
        return z[0]

    def event():
        fmu.fmu.enterEventMode()
        (fmu.fmu.newDiscreteStates if version == "fmi2" else fmu.fmu.updateDiscreteStates)()
        fmu.fmu.enterContinuousTimeMode()

    steps = []
    for d in (3.0, 1.6, 1.4, 2.0, 2.19, 2.3, 1.6):
        before = indicator()
        fmu.set(d_min=d)
        if (indicator() < 0) != (before < 0):  # a sign change: the importer handles the event
            event()
        steps.append((d, fmu.get_bools("avoidance_active")[0]))
    # on below d_on = 1.5, held between d_on and d_off = 2.2, off above d_off
    assert steps == [(3.0, False), (1.6, False), (1.4, True), (2.0, True), (2.19, True), (2.3, False), (1.6, False)]
    fmu.free()


def test_jacobian_is_exact_against_central_differences():
    fmu = Fmu("fmi3", "ModelExchange", model="FollowController")
    start = dict(x=-1.0, y=0.3, z=1.4, vx=0.2, vy=-0.1, vz=0.05, qw=math.cos(0.05), qz=math.sin(0.05), p=0.1, q=-0.05,
                 r=0.02, person_x=0.5, person_y=0.2, person_yaw=0.3, person_vx=0.8, person_vy=0.2, person_yaw_rate=0.1,
                 hit_N_x=-1.0, hit_N_y=1.8, hit_N_z=1.4, d_min=1.5)
    fmu.initialize(hit_N=True, **start)
    unknowns = ["rotor_speed_cmd_1", "rotor_speed_cmd_2", "rotor_speed_cmd_3", "rotor_speed_cmd_4", "der(force_x)", "der(altitude_integral)"]
    knowns = ["x", "y", "z", "vx", "vz", "qz", "p", "r", "person_x", "person_yaw", "hit_N_x", "hit_N_y", "d_min"]
    for k in knowns:
        exact = np.array(fmu.directional(unknowns, [k], [1.0]))
        base = fmu.get(k)[0]
        h = 1e-6 * max(1.0, abs(base))
        fmu.set(**{k: base + h})
        plus = np.array(fmu.get(*unknowns))
        fmu.set(**{k: base - h})
        minus = np.array(fmu.get(*unknowns))
        fmu.set(**{k: base})
        numeric = (plus - minus) / (2 * h)
        scale = np.maximum(np.abs(exact), 1e-6 * np.max(np.abs(exact)) + 1e-9)
        assert np.all(np.abs(exact - numeric) <= 1e-5 * scale + 1e-7), (k, exact, numeric)
    fmu.free()


@pytest.mark.parametrize("case", [f"{v}-{i}" for v in VERSIONS for i in INTERFACES])
def test_bad_parameters_and_inputs(case):
    version, interface = case.split("-")
    fmu = Fmu(version, interface, model="FollowController")
    for name in ("kp_z", "kd_att", "k_rep"):
        expect_error(fmu, lambda: fmu.set(**{name: -1.0}), f"{name} = -1.0", "minimum")
    expect_error(fmu, lambda: fmu.set(smoothing_factor=0.0), "smoothing_factor = 0.0")
    expect_error(fmu, lambda: fmu.set(smoothing_factor=1.5), "smoothing_factor = 1.5")
    expect_error(fmu, lambda: fmu.set(sample_period=0.0), "sample_period = 0.0")
    expect_error(fmu, lambda: fmu.set(cbf_rate=0.0), "cbf_rate = 0.0")
    expect_error(fmu, lambda: fmu.set(safety_margin=-0.1), "safety_margin = -0.1")
    fmu.set(d_on=2.0, d_off=1.0, setpoint_mode="sideways")
    fmu.enter_initialization()
    expect_error(fmu, fmu.fmu.exitInitializationMode, "setpoint_mode", "trail", "behind")
    fmu.set(setpoint_mode="behind")
    expect_error(fmu, fmu.fmu.exitInitializationMode, "d_off", "must exceed d_on")
    fmu.set(d_off=2.5)
    fmu.fmu.exitInitializationMode()
    if interface == "ModelExchange":
        (fmu.fmu.newDiscreteStates if version == "fmi2" else fmu.fmu.updateDiscreteStates)()
        fmu.fmu.enterContinuousTimeMode()
    before = fmu.get("rotor_speed_cmd_1")
    expect_error(fmu, lambda: fmu.set(x=math.nan), "x = NaN", "not a finite")
    expect_error(fmu, lambda: fmu.set(d_min=math.inf), "d_min = inf")
    assert fmu.get("rotor_speed_cmd_1") == before, "a refused input leaves the last good command"
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_the_memory_and_the_trail_are_discrete_states_that_serialize(version):
    """A CS run in front of a pillar: the memory fills from the hit inputs, the trail grows with
    the person's walk; a serialized state restored into a fresh instance continues bit for bit,
    and the filter keeps the commanded acceleration off the remembered point."""
    def make():
        fmu = Fmu(version, "CoSimulation", model="FollowController")
        fmu.initialize(x=-1.2, z=1.5, person_x=0.0, d_min=0.9, hit_E=True, hit_E_x=-0.3, hit_E_y=0.0, hit_E_z=1.5)
        return fmu

    fmu = make()
    t = 0.0
    for k in range(50):
        fmu.set(person_x=0.01 * k)  # the person walks east at 5 m/s: a crumb every 0.1 m
        fmu.step(t, 0.002)
        t += 0.002
    assert fmu.get_ints("memory_count")[0] == 1 and fmu.get_ints("trail_count")[0] >= 14
    # the point 0.9 m ahead: barrier 0.9 - 0.4, and the filter cut the pull towards it
    assert abs(fmu.get("barrier")[0] - 0.5) < 1e-12
    blob = fmu.fmu.serializeFMUState(fmu.fmu.getFMUState())
    other = make()
    other.fmu.setFMUState(other.fmu.deserializeFMUState(blob))
    for f in (fmu, other):
        f.set(person_x=1.5)
        f.step(t, 0.01)
    names = ["rotor_speed_cmd_1", "barrier", "accel_cmd_x", "setpoint_x", "trail_1_x", "memory_1_x"]
    assert fmu.get(*names) == other.get(*names)
    fmu.free()
    other.free()
