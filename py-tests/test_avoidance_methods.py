"""FollowController's avoidance choice in the closed loops: the fuzzy-sections method brings a
DepthSections camera into the loop (PersonFollowing and the Python master pick
wiring/person_following_fuzzy.json alike), and every method flies PersonFollowing."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from quadfmu import ROOT, fmu_path
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.wiring import FUZZY_WIRING_FILE, WIRING_FILE, wiring_for


def test_the_fuzzy_loop_is_chosen_only_for_fuzzy_sections_switched_on():
    assert wiring_for({}) == WIRING_FILE
    assert wiring_for({"avoidance": "fuzzy-sections"}) == WIRING_FILE  # avoidance off
    assert wiring_for({"avoidance_enabled": True}) == WIRING_FILE  # vortex
    assert wiring_for({"avoidance_enabled": True, "avoidance": "apf"}) == WIRING_FILE
    assert wiring_for({"avoidance_enabled": True, "avoidance": "fuzzy-sections"}) == FUZZY_WIRING_FILE
    assert FUZZY_WIRING_FILE.parent == ROOT / "wiring"


def test_the_python_master_wires_the_camera_into_the_fuzzy_loop():
    settings = {"FollowController": {"avoidance_enabled": True, "avoidance": "fuzzy-sections"}}
    sim = CoSimulation(Scenario("forest-sparse", settings))
    try:
        assert "DepthSections" in sim.units
        sim.run(0.5, progress=False)
        # the camera's reading reached the controller: its input is DepthSections' output
        camera, controller = sim.units["DepthSections"], sim.units["FollowController"]
        for name in ("occupied_V", "min_depth_V", "camera_azimuth"):
            ours = controller.get_reals(controller.vrs([name]))[0]
            theirs = camera.get_reals(camera.vrs([name]))[0]
            assert ours == theirs, name
    finally:
        sim.close()


@pytest.mark.parametrize("method", ["vortex", "fuzzy-sections", "apf"])
def test_every_method_flies_person_following_without_a_collision_in_the_sparse_forest(method):
    # 12 s of the default scene with the filter on: the drone follows, nothing is touched
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=12.0, step_size=0.01, output_interval=0.1,
                     start_values={"avoidance_enabled": True, "avoidance": method},
                     output=["collision", "min_clearance", "follow_error"])
    assert not r["collision"][-1], method
    assert r["min_clearance"][-1] > 0.0, method
    # following: within 1 m of follow_dist after the 3 s transient
    assert np.max(r["follow_error"][r["time"] >= 3.0]) < 1.0, method


def test_an_unknown_method_is_refused():
    from fmpy.fmi1 import FMICallException

    messages = []

    def log(environment, status, category, message):  # FMI 3's logMessage
        messages.append(message.decode() if isinstance(message, bytes) else message)

    with pytest.raises(FMICallException, match="fmi3ExitInitializationMode"):
        simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=0.1, step_size=0.01,
                     start_values={"avoidance": "potential"}, logger=log)
    assert any('avoidance = "potential": must be one of' in m for m in messages), messages


def test_the_ssp_package_of_the_fuzzy_scenario_carries_the_camera_and_the_container_refuses_it():
    from quadfmu.sim import container, ssp
    from quadfmu.sim.parameters import ParameterError

    scenario = Scenario("forest-sparse", {"FollowController": {"avoidance_enabled": True,
                                                               "avoidance": "fuzzy-sections"}})
    ssd, _ = ssp.system_structure(scenario)
    assert 'name="DepthSections"' in ssd
    assert 'name="DepthSections"' not in ssp.system_structure(Scenario("forest-sparse"))[0]
    # fmpy's container runtime cannot set a String parameter such as avoidance: a clear refusal
    with pytest.raises(ParameterError, match="avoidance"):
        container.configuration(scenario)
