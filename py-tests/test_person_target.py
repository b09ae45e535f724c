"""PersonTarget through the real FMUs: a clear, smooth walk at constant speed in every bundled
scene, seeded and repeatable, the arrival as a time event, loop and waypoints, bad input."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import INTERFACES, VERSIONS
from quadfmu import fmu_path
from harness import Fmu, expect_error

SCENES = ["open", "forest-sparse", "forest-dense", "corridor", "city"]
OUT = ["x", "y", "vx", "vy", "speed", "yaw", "yaw_rate", "arrived", "arrival_time", "path_length"]


def run(version, interface, stop=45.0, **start):
    return simulate_fmu(str(fmu_path("PersonTarget", version)), fmi_type=interface, stop_time=stop,
                        start_values=start, output=OUT, output_interval=0.01, step_size=0.01)


@pytest.mark.parametrize("scene", SCENES)
@pytest.mark.parametrize("interface", INTERFACES)
def test_the_walk_in_every_bundled_scene(scene, interface):
    r = run("fmi3", interface, scene=scene)
    t, arrival = r["time"], r["arrival_time"][0]
    cruise = (t > 2.0 + 1e-9) & (t < arrival - 2.0)  # the ramps take 2 s at 0.5 m/s^2
    assert cruise.sum() > 1000
    assert np.max(np.abs(r["speed"][cruise] - 1.0)) < 1e-9
    assert np.max(np.abs(np.hypot(r["vx"], r["vy"])[cruise] - 1.0)) < 1e-9
    # the speed agrees with the motion of the position too (central differences over 10 ms)
    dt = np.diff(t)
    steady = cruise[1:] & cruise[:-1] & (dt > 0)  # ME repeats the event instant: skip dt = 0
    moved = np.hypot(np.diff(r["x"])[steady], np.diff(r["y"])[steady]) / dt[steady]
    assert np.max(np.abs(moved - 1.0)) < 1e-3
    # yaw: continuous (no 2 pi jumps); steps bounded by the largest yaw rate times 10 ms
    steps = np.abs(np.diff(r["yaw"]))
    assert np.max(steps) <= np.max(np.abs(r["yaw_rate"])) * 0.01 + 1e-6
    assert np.max(steps) < 0.5
    done = t >= arrival + 1e-9
    assert np.all(r["arrived"][done]) and not np.any(r["arrived"][t < arrival - 1e-9])
    x0, y0, x1, y1 = r["x"][0], r["y"][0], r["x"][-1], r["y"][-1]
    assert r["speed"][-1] == 0.0 and r["path_length"][0] >= math.hypot(x1 - x0, y1 - y0) - 1e-9


@pytest.mark.parametrize("version", VERSIONS)
def test_arrival_is_a_model_exchange_time_event(version):
    r = run(version, "ModelExchange", scene="forest-dense")
    arrival = r["arrival_time"][0]
    at = np.flatnonzero(np.isclose(r["time"], arrival, rtol=0, atol=1e-12))
    assert len(at) >= 1, "the solver stopped at the arrival time"
    assert r["arrived"][at[-1]] and not r["arrived"][at[0] - 1]


@pytest.mark.parametrize("version", VERSIONS)
def test_same_seed_same_walk_another_seed_another_walk(version):
    a = run(version, "CoSimulation", stop=20.0, scene="forest-dense", seed=5678)
    b = run(version, "CoSimulation", stop=20.0, scene="forest-dense", seed=5678)
    c = run(version, "CoSimulation", stop=20.0, scene="forest-dense", seed=99)
    for name in ("x", "y", "yaw"):
        assert np.array_equal(a[name].view(np.uint64), b[name].view(np.uint64))
    assert np.max(np.abs(a["y"] - c["y"])) > 0.1


def test_me_and_cs_give_the_same_walk():
    me = run("fmi2", "ModelExchange", stop=20.0, scene="corridor")
    cs = run("fmi2", "CoSimulation", stop=20.0, scene="corridor")
    grid = np.isin(me["time"], cs["time"])
    assert np.max(np.abs(me["x"][grid][:len(cs)] - cs["x"][:grid.sum()])) < 1e-9


def test_loop_mode_never_arrives_and_keeps_the_yaw_continuous():
    r = run("fmi3", "CoSimulation", stop=150.0, scene="open", loop_walk=True, waypoints="0, 8")
    assert not np.any(r["arrived"])
    assert np.max(np.abs(np.diff(r["yaw"]))) < 0.2
    t = r["time"]
    assert np.max(np.abs(r["speed"][t > 2.0] - 1.0)) < 1e-9, "no stop in a loop"
    lap = r["path_length"][0]
    # legs of 17 + 17 + 30 m; the corners (up to half of each adjacent leg) shorten the lap
    assert 40.0 < lap < 64.0 and t[-1] > lap, "more than one lap"
    near = np.min(np.hypot(r["x"], r["y"] - 8.0))
    # the corner at the waypoint uses 8.5 m of each leg: its apex passes 2 m below (0, 8)
    assert near < 2.1, "the route passes near the waypoint"


@pytest.mark.parametrize("case", [f"{v}-{i}" for v in VERSIONS for i in INTERFACES])
def test_bad_input_names_the_field(case):
    version, interface = case.split("-")
    fmu = Fmu(version, interface, model="PersonTarget")
    expect_error(fmu, lambda: fmu.set(walk_speed=0.0), "walk_speed = 0.0", "minimum")
    expect_error(fmu, lambda: fmu.set(walk_speed=-1.0), "walk_speed = -1.0")
    expect_error(fmu, lambda: fmu.set(person_radius=-0.1), "person_radius = -0.1")
    expect_error(fmu, lambda: fmu.set(budget=0), "budget = 0")
    fmu.set(scene="forest-dense", endpoints_from_scene=False, start_x=-15.0, start_y=0.0, goal_x=25.0, goal_y=0.0)
    fmu.enter_initialization()
    expect_error(fmu, fmu.fmu.exitInitializationMode, "goal", "outside the bounds")
    import json
    from harness import ROOT

    pillar = json.loads((ROOT / "scenes" / "forest-sparse.json").read_text())["obstacles"][0]["center"]
    fmu.set(goal_x=15.0, start_x=pillar[0], start_y=pillar[1], scene="forest-sparse")  # start in a pillar
    expect_error(fmu, fmu.fmu.exitInitializationMode, "start", "inside an obstacle")
    fmu.set(start_x=-15.0, start_y=0.0, waypoints="1, 2; oops")
    expect_error(fmu, fmu.fmu.exitInitializationMode, "waypoints[1]", "oops")
    fmu.set(waypoints="")
    fmu.fmu.exitInitializationMode()  # fixed: it plans
    fmu.free()


def test_an_unreachable_goal_is_an_error_within_the_budget(tmp_path):
    import json
    import time

    walls = [{"type": "box", "center": c, "half_extents": h, "yaw": 0.0} for c, h in [
        ([15.0, 2.0, 1.0], [2.2, 0.2, 1.0]), ([15.0, -2.0, 1.0], [2.2, 0.2, 1.0]),
        ([13.0, 0.0, 1.0], [0.2, 2.2, 1.0]), ([17.0, 0.0, 1.0], [0.2, 2.2, 1.0])]]
    scene = {"name": "caged-goal", "bounds": {"min": [-20.0, -20.0, 0.0], "max": [20.0, 20.0, 6.0]},
             "obstacles": walls, "person": {"start": [-15.0, 0.0], "goal": [15.0, 0.0], "seed": 1, "speed": 1.0},
             "drone": {"start": [-16.2, 0.0, 1.5], "yaw": 0.0}}
    path = tmp_path / "caged.json"
    path.write_text(json.dumps(scene))
    fmu = Fmu("fmi3", "CoSimulation", model="PersonTarget")
    fmu.set(scene=str(path), budget=3000)
    fmu.enter_initialization()
    started = time.monotonic()
    expect_error(fmu, fmu.fmu.exitInitializationMode, "within the budget of 3000 iterations")
    assert time.monotonic() - started < 30.0
    fmu.free()
