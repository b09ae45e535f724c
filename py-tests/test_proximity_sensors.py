"""ProximitySensors through the real FMUs: analytic ranges per shape and frame, misses, the
self-filter, clearance, noise statistics and repeatability, sample-and-hold, bad scenes and
parameters, a scripted sweep in ME and CS."""

import json
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import INTERFACES, VERSIONS
from quadfmu import fmu_path
from harness import Fmu, expect_error

DIRS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"]
CASES = [f"{v}-{i}" for v in VERSIONS for i in INTERFACES]


def scene_file(tmp_path, obstacles, name="test"):
    scene = {
        "name": name,
        "bounds": {"min": [-20.0, -20.0, 0.0], "max": [20.0, 20.0, 6.0]},
        "obstacles": obstacles,
        "person": {"start": [-15.0, 0.0], "goal": [15.0, 0.0], "seed": 5678, "speed": 1.0},
        "drone": {"start": [-16.2, 0.0, 1.5], "yaw": 0.0},
    }
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(scene, indent=1))
    return str(path)


SHAPES = [
    {"type": "cylinder", "center": [3.0, 0.0], "radius": 0.5, "height": 3.0},   # east: surface at x = 2.5
    {"type": "box", "center": [0.0, 4.0, 1.5], "half_extents": [3.0, 0.5, 1.5], "yaw": 0.0},  # north: y = 3.5
    {"type": "sphere", "center": [-3.0, -3.0, 1.5], "radius": 1.0},             # south-west
]


def quaternion(roll, pitch, yaw):
    cr, sr, cp, sp = math.cos(roll / 2), math.sin(roll / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return dict(qw=cr * cp * cy + sr * sp * sy, qx=sr * cp * cy - cr * sp * sy,
                qy=cr * sp * cy + sr * cp * sy, qz=cr * cp * sy - sr * sp * cy)


def sensors(case, scene, **params):
    version, interface = case.split("-")
    fmu = Fmu(version, interface, model="ProximitySensors")
    fmu.initialize(scene=scene, **params)
    return fmu


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("frame", ["world", "level", "body"])
def test_rays_hit_each_shape_at_the_analytic_distance_in_every_frame(case, frame, tmp_path):
    fmu = sensors(case, scene_file(tmp_path, SHAPES), frame=frame, max_range=8.0, x=0.0, y=0.0, z=1.5)
    # yaw +90 deg: in level and body frames the compass turns (E points north)
    fmu.set(**quaternion(0.0, 0.0, math.pi / 2))
    ranges = dict(zip(DIRS, fmu.get(*[f"range_{d}" for d in DIRS])))
    hits = dict(zip(DIRS, fmu.get_bools(*[f"hit_{d}" for d in DIRS])))
    sphere = 3.0 * math.sqrt(2) - 1.0
    if frame == "world":
        expected = {"E": 2.5, "N": 3.5, "SW": sphere}
    else:  # turned by +90 deg: the E ray looks north, S looks east, SE looks north-east...
        expected = {"S": 2.5, "E": 3.5, "NW": sphere}
    for d, r in expected.items():
        assert hits[d] and abs(ranges[d] - r) < 1e-9, (d, ranges[d], r)
    for d in DIRS:
        if d not in expected and not (frame == "world" and d in ("NE", "NW")) and not (frame != "world" and d in ("N", "NE")):
            assert not hits[d] and ranges[d] == 8.0, (d, ranges[d])
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_body_frame_rays_tilt_with_the_airframe(case, tmp_path):
    wall = [{"type": "box", "center": [5.0, 0.0, 3.0], "half_extents": [0.5, 10.0, 3.0], "yaw": 0.0}]
    pitch = math.radians(20.0)  # nose down: the E ray (body +x) points 20 deg below the horizon
    for frame, expected in [("body", 4.5 / math.cos(pitch)), ("level", 4.5)]:
        fmu = sensors(case, scene_file(tmp_path, wall), frame=frame, max_range=8.0, z=3.0, **quaternion(0.0, pitch, 0.0))
        (r_e,) = fmu.get("range_E")
        assert abs(r_e - expected) < 1e-9, (frame, r_e, expected)
        x, z = fmu.get("hit_E_x", "hit_E_z")
        assert abs(x - 4.5) < 1e-9
        assert abs(z - (3.0 - 4.5 * math.tan(pitch) if frame == "body" else 3.0)) < 1e-9
        fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_misses_self_filter_d_min_and_clearance(case, tmp_path):
    obstacles = [
        {"type": "box", "center": [0.2, 0.0, 1.5], "half_extents": [0.02, 0.1, 0.1], "yaw": 0.0},  # thin plate 0.18 m away: the body
        {"type": "cylinder", "center": [3.0, 0.0], "radius": 0.5, "height": 3.0},
    ]
    fmu = sensors(case, scene_file(tmp_path, obstacles), frame="world", max_range=5.0, body_radius=0.35)
    (r_e,) = fmu.get("range_E")
    assert abs(r_e - 2.5) < 1e-9, "the plate inside the body radius is ignored"
    assert fmu.get("d_min", "nearest_x", "nearest_y", "nearest_z") == pytest.approx([2.5, 2.5, 0.0, 1.5], abs=1e-9)
    (clearance,) = fmu.get("clearance")
    assert abs(clearance - 0.18) < 1e-9, "clearance is ground truth: it sees the plate"
    assert fmu.get("range_W") == [5.0] and fmu.get_bools("hit_W") == [False]
    w = fmu.get("hit_W_x", "hit_W_y", "hit_W_z")
    assert w == pytest.approx([-5.0, 0.0, 1.5], abs=1e-12), "no return: the ray end at max_range"
    fmu.free()
    inside = sensors(case, scene_file(tmp_path, obstacles), x=3.2, y=0.0, z=1.0)
    assert inside.get("clearance") == pytest.approx([-0.3], abs=1e-9)
    inside.free()


def noisy_run(version, seed, tmp_path, reads_per_step=1, n=10_000):
    wall = [{"type": "box", "center": [5.0, 0.0, 3.0], "half_extents": [0.5, 19.0, 3.0], "yaw": 0.0}]
    fmu = Fmu(version, "CoSimulation", model="ProximitySensors")
    fmu.initialize(scene=scene_file(tmp_path, wall), frame="world", max_range=8.0, range_noise_std=0.05,
                   dropout_probability=0.1, noise_seed=seed, update_period=0.01)
    ranges, hits = [], []
    for k in range(n):
        fmu.step(k * 0.01, 0.01)
        for _ in range(reads_per_step):
            r, h = fmu.get("range_E")[0], fmu.get_bools("hit_E")[0]
        ranges.append(r)
        hits.append(h)
    fmu.free()
    return np.array(ranges), np.array(hits)


@pytest.mark.parametrize("version", VERSIONS)
def test_noise_statistics_repeatability_and_read_independence(version, tmp_path):
    ranges, hits = noisy_run(version, 7, tmp_path)
    n, sigma, p = len(ranges), 0.05, 0.1
    dropout_rate = 1.0 - hits.mean()
    assert abs(dropout_rate - p) < 3 * math.sqrt(p * (1 - p) / n), dropout_rate
    errors = ranges[hits] - 4.5
    m = len(errors)
    assert abs(errors.mean()) < 3 * sigma / math.sqrt(m), errors.mean()
    assert abs(errors.std(ddof=1) - sigma) < 3 * sigma / math.sqrt(2 * (m - 1)), errors.std(ddof=1)
    assert np.all(ranges[~hits] == 8.0)
    again, again_hits = noisy_run(version, 7, tmp_path, reads_per_step=2)
    assert np.array_equal(ranges.view(np.uint64), again.view(np.uint64)) and np.array_equal(hits, again_hits)
    other, _ = noisy_run(version, 8, tmp_path, n=100)
    assert not np.array_equal(ranges[:100], other)


@pytest.mark.parametrize("version", VERSIONS)
def test_sample_and_hold_holds_the_pose_between_samples(version, tmp_path):
    fmu = Fmu(version, "CoSimulation", model="ProximitySensors")
    fmu.initialize(scene=scene_file(tmp_path, SHAPES), frame="world", max_range=8.0, update_period=0.05)
    seen = []
    for k in range(10):
        fmu.set(x=-0.1 * k)  # moving west: the east range grows 0.1 m per 10 ms step
        fmu.step(k * 0.01, 0.01)
        seen.append(fmu.get("range_E")[0])
    # samples at t = 0.05 and 0.10 (reached at the ends of steps 4 and 9): held in between
    assert len(set(seen[:4])) == 1 and len(set(seen[4:9])) == 1 and seen[4] > seen[0]
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_bad_scenes_fail_initialization_naming_file_and_field(case, tmp_path):
    bad = {
        "missing": (str(tmp_path / "nowhere.json"), ["nowhere.json", "cannot read"]),
        "malformed": (None, ["line 2", "column"]),
        "unknown type": ([{"type": "cone", "center": [1.0, 1.0], "radius": 1.0}], ["unknown variant `cone`"]),
        "negative radius": ([{"type": "sphere", "center": [1.0, 1.0, 1.0], "radius": -1.0}], ["obstacles[0].radius"]),
        "negative extents": ([{"type": "box", "center": [1.0, 1.0, 1.0], "half_extents": [1.0, -1.0, 1.0], "yaw": 0.0}], ["obstacles[0].half_extents[1]"]),
        "outside the bounds": ([{"type": "cylinder", "center": [19.8, 0.0], "radius": 0.5, "height": 1.0}], ["obstacles[0]", "outside the bounds"]),
        "non-finite": ("nonfinite", ["out of range"]),
    }
    for label, (spec, words) in bad.items():
        if spec is None:
            path = tmp_path / "malformed.json"
            path.write_text('{"name": "x",\n  "bounds": [1, 2,\n')
            spec = str(path)
        elif spec == "nonfinite":
            path = tmp_path / "nonfinite.json"
            path.write_text(open(scene_file(tmp_path, SHAPES)).read().replace('"radius": 0.5', '"radius": 1e999'))
            spec = str(path)
        elif isinstance(spec, list):
            spec = scene_file(tmp_path, spec, name=label.replace(" ", "-"))
        version, interface = case.split("-")
        fmu = Fmu(version, interface, model="ProximitySensors")
        fmu.set(scene=spec)
        fmu.enter_initialization()
        text = expect_error(fmu, fmu.fmu.exitInitializationMode, *words)
        assert "scene" in text, text
        fmu.set(scene="open")  # still in initialization mode: a good scene goes through
        fmu.fmu.exitInitializationMode()
        fmu.free()
    ok = sensors(case, scene_file(tmp_path, [], name="empty"))
    assert ok.get("range_N") == [5.0] and ok.get("clearance")[0] > 50.0
    ok.free()


@pytest.mark.parametrize("case", CASES)
def test_bad_parameters(case):
    version, interface = case.split("-")
    fmu = Fmu(version, interface, model="ProximitySensors")
    expect_error(fmu, lambda: fmu.set(max_range=0.0), "max_range = 0.0", "minimum")
    expect_error(fmu, lambda: fmu.set(body_radius=-0.1), "body_radius = -0.1")
    expect_error(fmu, lambda: fmu.set(dropout_probability=1.5), "dropout_probability = 1.5", "maximum")
    expect_error(fmu, lambda: fmu.set(dropout_probability=-0.5), "dropout_probability = -0.5")
    expect_error(fmu, lambda: fmu.set(x=math.nan), "x", "not a finite")
    fmu.set(frame="sideways")
    fmu.enter_initialization()
    expect_error(fmu, fmu.fmu.exitInitializationMode, "frame", "sideways")
    fmu.set(frame="level", update_period=0.1)
    if interface == "ModelExchange":
        expect_error(fmu, fmu.fmu.exitInitializationMode, "update_period", "Co-Simulation")
        fmu.set(update_period=0.0)
    fmu.fmu.exitInitializationMode()
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_scripted_sweep_past_obstacles(version, interface, tmp_path):
    """The vehicle flies along y = 0 from x = -4 to x = 4 past a cylinder at (0, 1.5) of
    radius 0.5: the north range is 1.0 m while it is abeam (|x| < 0.5 - noise free, exact
    circle geometry) and max_range beyond."""
    scene = scene_file(tmp_path, [{"type": "cylinder", "center": [0.0, 1.5], "radius": 0.5, "height": 3.0}])
    t = np.linspace(0.0, 8.0, 801)
    signal = np.zeros(len(t), dtype=[("time", float), ("x", float)] + [(n, float) for n in ("y", "z", "qw", "qx", "qy", "qz")])
    signal["time"], signal["x"], signal["z"], signal["qw"] = t, -4.0 + t, 1.5, 1.0
    result = simulate_fmu(str(fmu_path("ProximitySensors", version)), fmi_type=interface, stop_time=8.0,
                          start_values={"scene": scene, "frame": "world", "max_range": 3.0}, input=signal,
                          output=["x", "range_N", "hit_N", "clearance"], output_interval=0.01, step_size=0.01)
    x = result["x"]
    abeam = np.abs(x) < 0.49
    expected = 1.5 - np.sqrt(0.25 - x[abeam] ** 2)
    assert np.max(np.abs(result["range_N"][abeam] - expected)) < 1e-9
    assert np.all(result["hit_N"][abeam])
    far = np.abs(x) > 0.51
    assert np.all(result["range_N"][far] == 3.0) and not np.any(result["hit_N"][far])
    assert np.max(np.abs(result["clearance"] - (np.hypot(x, 1.5) - 0.5))) < 1e-9


@pytest.mark.parametrize("version", VERSIONS)
def test_serialized_state_restores_the_scene_and_the_held_sample(version, tmp_path):
    scene = scene_file(tmp_path, SHAPES)
    params = dict(scene=scene, frame="body", max_range=8.0, range_noise_std=0.02, dropout_probability=0.2,
                  noise_seed=3, update_period=0.03)
    a = Fmu(version, "CoSimulation", model="ProximitySensors")
    a.initialize(**params)
    for k in range(7):
        a.set(x=0.05 * k, qz=0.1 * k, qw=1.0)
        a.step(k * 0.01, 0.01)
    blob = a.serialize()
    names = [f"range_{d}" for d in DIRS] + ["d_min", "clearance", "held_x"]
    b = Fmu(version, "CoSimulation", model="ProximitySensors")
    b.initialize(scene="open")  # another scene: the state brings its own
    b.restore(blob)
    assert b.get(*names) == a.get(*names)
    for k in range(7, 20):
        for fmu in (a, b):
            fmu.set(x=0.05 * k, qz=0.1 * k, qw=1.0)
            fmu.step(k * 0.01, 0.01)
        assert b.get(*names) == a.get(*names)
        assert b.get_bools(*[f"hit_{d}" for d in DIRS]) == a.get_bools(*[f"hit_{d}" for d in DIRS])
    a.free()
    b.free()
