"""The Quadrotor's ground contact through fmpy, in every FMI version and interface: with the
rotors stopped it rests on z = 0 for 10 s (|z| <= 1e-6 m), then takes off on command (ME: the
lift-off is a state event that CVode locates); the demo's takeoff flight lands again."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from quadfmu import fmu_path
from quadfmu.cli import demo


def park_then_lift(version: str, interface: str):
    rows = [(0.0, *[0.0] * 4), (10.0, *[0.0] * 4), (10.0, *[1.02 * demo.W0] * 4), (13.0, *[1.02 * demo.W0] * 4)]
    options = dict(relative_tolerance=1e-8) if interface == "ModelExchange" else dict(step_size=1e-3)
    return simulate_fmu(str(fmu_path("Quadrotor", version)), fmi_type=interface, stop_time=13.0,
                        start_values={"z": 0.0, **{f"rotor_speed_{i}": 0.0 for i in range(1, 5)}},
                        input=demo.with_other_inputs_zero(rows), output=["z", "vz", "on_ground"],
                        output_interval=1e-2, **options)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("interface", ["ModelExchange", "CoSimulation"])
def test_rests_ten_seconds_then_takes_off(version, interface):
    result = park_then_lift(version, interface)
    parked = result["time"] <= 10.0
    assert np.max(np.abs(result["z"][parked])) <= 1e-6
    assert result["on_ground"][parked].all()
    # lift-off once the lagging rotors pass w0: 10 + tau ln(51) s; then (1.02^2 - 1) g up
    airborne = ~result["on_ground"].astype(bool)
    liftoff = result["time"][np.argmax(airborne)]
    assert abs(liftoff - (10.0 + demo.TAU * math.log(51.0))) < 0.02, liftoff
    assert 0.5 < result["z"][-1] < 0.5 * (1.02**2 - 1) * demo.G * 3.0**2, result["z"][-1]


def test_the_demo_flight_lands_and_both_interfaces_agree():
    cs = demo.simulate_takeoff("fmi3", "CoSimulation")
    me = demo.simulate_takeoff("fmi2", "ModelExchange")
    for run in (cs, me):
        assert run["on_ground"][-1] and run["z"][-1] == 0.0
        assert np.max(run["z"]) > 1.0
    landed = [run["time"][np.argmax((run["time"] > 4.0) & run["on_ground"].astype(bool))] for run in (cs, me)]
    # one output interval (1 ms) of disagreement at most, from CS's event at the step's end
    assert abs(landed[0] - landed[1]) <= 2e-3, landed
    assert np.max(np.abs(cs["z"] - np.interp(cs["time"], me["time"], me["z"]))) < 1e-3
