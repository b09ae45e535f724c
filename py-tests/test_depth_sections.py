"""DepthSections (seed 004's camera as a depth camera) through the real FMUs: the exact depth of
a wall on the optical axis, the sections an obstacle to one side occupies, no return, the
camera following the course, sample-and-hold between samples, and bad parameters."""

import math

import pytest

from conftest import INTERFACES, VERSIONS
from harness import Fmu, expect_error
from test_proximity_sensors import quaternion, scene_file

CASES = [f"{v}-{i}" for v in VERSIONS for i in INTERFACES]
SECTIONS = ["I", "II", "III", "IV", "V", "VI"]
# a wall across the flight direction: its face at x = 4 (the box spans x 4 .. 5)
WALL = {"type": "box", "center": [4.5, 0.0, 1.5], "half_extents": [0.5, 10.0, 1.5], "yaw": 0.0}
# a post left of the optical axis (camera +y is left when it looks along +x)
LEFT_POST = {"type": "cylinder", "center": [2.5, 1.6], "radius": 0.4, "height": 4.0}  # 33 deg left, 2.57 m


def camera(case, scene, **params):
    version, interface = case.split("-")
    fmu = Fmu(version, interface, model="DepthSections")
    # odd counts put a ray on the optical axis
    fmu.initialize(scene=scene, columns=33, rows=25, x=0.0, y=0.0, z=1.5, **params)
    return fmu


def reading(fmu):
    depth = dict(zip(SECTIONS, fmu.get(*[f"min_depth_{s}" for s in SECTIONS])))
    occupied = dict(zip(SECTIONS, fmu.get(*[f"occupied_{s}" for s in SECTIONS])))
    return depth, occupied


@pytest.mark.parametrize("case", CASES)
def test_a_wall_on_the_optical_axis_reads_its_distance_in_section_v(case, tmp_path):
    fmu = camera(case, scene_file(tmp_path, [WALL]), pointing="heading", occupancy_distance=5.0)
    depth, occupied = reading(fmu)
    # the axis ray hits the face at 4 m (the near clip is measured along the ray)
    assert depth["V"] == pytest.approx(4.0, abs=1e-9)
    assert fmu.get("nearest_depth")[0] == pytest.approx(4.0, abs=1e-9)
    # the wall (z 0 .. 3) fills most of V: the rays that pass below its foot (the ground is no
    # obstacle) or return beyond 5 m are free; the scene is symmetric about the axis
    assert 0.5 < occupied["V"] < 1.0
    assert occupied["IV"] == occupied["VI"] and depth["IV"] == depth["VI"]
    assert occupied["I"] == occupied["III"]
    for s in SECTIONS:
        assert 4.0 <= depth[s] <= 8.0
    assert fmu.get("camera_azimuth")[0] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("case", CASES)
def test_an_obstacle_left_of_the_axis_occupies_iv_and_not_vi(case, tmp_path):
    fmu = camera(case, scene_file(tmp_path, [LEFT_POST]), pointing="heading")
    depth, occupied = reading(fmu)
    assert occupied["IV"] > 0.0 and depth["IV"] < 3.0
    assert occupied["VI"] == 0.0 and depth["VI"] == 8.0
    assert occupied["V"] == 0.0
    # yawed by 180 deg the camera looks west: nothing there
    fmu.set(**quaternion(0.0, 0.0, math.pi))
    if fmu.interface == "CoSimulation":
        fmu.step(0.0, 0.01)
    depth, occupied = reading(fmu)
    assert all(o == 0.0 for o in occupied.values()) and all(d == 8.0 for d in depth.values())


@pytest.mark.parametrize("case", CASES)
def test_no_return_reads_range_max_and_free(case, tmp_path):
    fmu = camera(case, scene_file(tmp_path, []), range_max=6.5)
    depth, occupied = reading(fmu)
    assert all(d == 6.5 for d in depth.values()) and all(o == 0.0 for o in occupied.values())
    assert fmu.get("nearest_depth")[0] == 6.5


@pytest.mark.parametrize("case", CASES)
def test_the_camera_looks_along_the_course(case, tmp_path):
    # heading north (yaw 90 deg), flying east at 1 m/s: the course camera sees the wall east
    fmu = camera(case, scene_file(tmp_path, [WALL]), pointing="course", vx=1.0, **quaternion(0.0, 0.0, math.pi / 2))
    assert reading(fmu)[0]["V"] == pytest.approx(4.0, abs=1e-9)
    assert fmu.get("camera_azimuth")[0] == pytest.approx(0.0, abs=1e-12)
    # below course_min_speed it looks along the heading (north): free
    fmu.set(vx=0.1)
    if fmu.interface == "CoSimulation":
        fmu.step(0.0, 0.01)
    assert reading(fmu)[0]["V"] == 8.0
    assert fmu.get("camera_azimuth")[0] == pytest.approx(math.pi / 2, abs=1e-12)


@pytest.mark.parametrize("version", VERSIONS)
def test_sample_and_hold_holds_between_samples(version, tmp_path):
    fmu = Fmu(version, "CoSimulation", model="DepthSections")
    fmu.initialize(scene=scene_file(tmp_path, [WALL]), columns=33, rows=25, pointing="heading", update_period=0.1,
                   x=0.0, y=0.0, z=1.5)
    assert reading(fmu)[0]["V"] == pytest.approx(4.0, abs=1e-9)
    t, h = 0.0, 0.02
    seen = []
    for n in range(12):
        fmu.set(x=0.1 * (n + 1))  # the vehicle approaches 0.1 m per step
        fmu.step(t, h)
        t += h
        seen.append(reading(fmu)[0]["V"])
    # samples at 0.1 and 0.2 s: the x set before the step that reaches them is read there
    # (x = 0.5 at t = 0.1, x = 1.0 at t = 0.2); between them the reading holds
    assert seen[:4] == [pytest.approx(4.0, abs=1e-9)] * 4
    assert seen[4:9] == [pytest.approx(3.5, abs=1e-9)] * 5
    assert seen[9] == pytest.approx(3.0, abs=1e-9)


@pytest.mark.parametrize("version", VERSIONS)
def test_bad_parameters_are_clear_errors(version, tmp_path):
    scene = scene_file(tmp_path, [])
    me = Fmu(version, "ModelExchange", model="DepthSections")
    me.set(scene=scene, update_period=0.1)
    expect_error(me, lambda: me.enter_initialization() or me.fmu.exitInitializationMode(), "update_period",
                 "Model Exchange")
    bad = Fmu(version, "CoSimulation", model="DepthSections")
    bad.set(scene=scene, pointing="sideways")
    expect_error(bad, lambda: bad.enter_initialization() or bad.fmu.exitInitializationMode(), "pointing",
                 "course, heading or body")
    clip = Fmu(version, "CoSimulation", model="DepthSections")
    clip.set(scene=scene, near_clip=9.0)
    expect_error(clip, lambda: clip.enter_initialization() or clip.fmu.exitInitializationMode(), "near_clip")
