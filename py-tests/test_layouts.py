"""Rotor layouts in the closed loop: PersonFollowing flies the open scene the same with an "x"
vehicle as with the "+" one (its one `layout` parameter reaches the plant and the mixer), and
the four-FMU master refuses a controller whose mixer assumes another layout or spin than the
plant it commands."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from quadfmu import fmu_path
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.wiring import WiringError


def follow_error(layout: str, clockwise: bool):
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=20.0, step_size=0.01,
                     output_interval=0.01, output=["follow_error", "min_clearance"],
                     start_values={"scene": "open", "layout": layout, "rotor_1_clockwise": clockwise})
    settled = r["time"] >= 5.0
    return r["follow_error"][settled]


def test_an_x_vehicle_follows_like_the_plus_vehicle():
    plus = follow_error("+", True)
    # follow-bench's open family runs both layouts against its open-field bar (the issue note);
    # here the bundled open scene, where "+" settles to a follow-error RMS of 0.074 m
    assert np.sqrt(np.mean(plus**2)) < 0.1
    for layout, clockwise in [("x", True), ("x", False), ("+", False)]:
        other = follow_error(layout, clockwise)
        # the same wrench reaches either layout: the runs differ only while rotor speeds lag,
        # measured 3e-8 m after 5 s
        assert np.max(np.abs(other - plus)) < 1e-4, (layout, clockwise)


@pytest.mark.parametrize("setting", [{"layout": "x"}, {"rotor_1_clockwise": False}])
def test_the_master_refuses_a_mixer_for_another_plant(setting):
    with pytest.raises(WiringError, match="FollowController mixes for"):
        CoSimulation(Scenario("open", {"Quadrotor": setting}))
    # both set alike is fine
    CoSimulation(Scenario("open", {"Quadrotor": setting, "FollowController": dict(setting)})).close()
