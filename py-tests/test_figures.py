"""The figures show what happened: a colliding run (seed 000's method in the dense forest) keeps
its worst clearance on the axis and its contacts red on the top view; the references are the
scenario's; the animated top view has a frame per 0.2 s."""

import numpy as np
import pytest
from matplotlib.colors import to_rgba

from quadfmu.report import figures
from quadfmu.report.animation import animate
from quadfmu.sim.cosim import CoSimulation
from quadfmu.report.metrics import clearance_surface
from quadfmu.sim.scenario import Scenario

SEED_METHOD = {"safety_filter": False, "setpoint_mode": "behind", "avoidance_enabled": True, "yaw_scan": 0.0}


def fly(scenario, stop):
    sim = CoSimulation(scenario)
    r = sim.run(stop, progress=False)
    sim.close()
    return r


@pytest.fixture(scope="module")
def colliding():
    scenario = Scenario("forest-dense", {"FollowController": SEED_METHOD})
    return fly(scenario, 25.0), scenario


def test_the_clearance_axis_holds_the_worst_point_of_a_colliding_run(colliding):
    r, scenario = colliding
    worst = float(np.min(clearance_surface(r, scenario)))
    assert worst < -0.5  # measured -0.80 m at t = 24.0 s: below the old fixed -0.5 m floor
    fig = figures.clearance(r, scenario.data(), scenario)
    low, high = fig.axes[0].get_ylim()
    assert low <= worst and high >= float(np.max(clearance_surface(r, scenario)))
    for name, (build, _) in figures.FIGURES.items():  # no axis clips its curves
        fig = build(r, scenario.data(), scenario)
        for ax in fig.axes:
            for line in ax.lines:
                y = np.asarray(line.get_ydata(), dtype=float)
                if y.size > 2:
                    assert ax.get_ylim()[0] <= np.nanmin(y) and np.nanmax(y) <= ax.get_ylim()[1], (name, line.get_label())


def test_the_top_view_marks_contacts_red_and_the_start_and_goal(colliding):
    r, scenario = colliding
    ax = figures.top_view(r, scenario.data(), scenario).axes[0]
    labels = {line.get_label(): line for line in ax.lines}
    contact = labels["contact (body inside an obstacle)"]
    assert to_rgba(contact.get_color()) == to_rgba("red")
    assert len(contact.get_xdata()) == int(np.sum(clearance_surface(r, scenario) < 0))
    assert {"drone start", "person start", "goal", "avoidance / filter acting"} <= set(labels)
    radius = [p for p in ax.patches if p.get_label().startswith("drone radius")]
    assert radius and radius[0].get_radius() == scenario.drone_radius


def test_the_references_are_the_scenarios():
    scenario = Scenario("open", {"FollowController": {"follow_dist": 2.0, "altitude": 3.0}})
    r = fly(scenario, 2.0)
    assert (r["Quadrotor.x"][0], r["Quadrotor.z"][0]) == (-17.0, 3.0)
    scene = scenario.data()
    for build, label, value in ((figures.follow_distance, "reference follow_dist 2 m", 2.0),
                                (figures.altitude, "reference: floor + altitude 3 m", 3.0)):
        lines = {line.get_label(): line for line in build(r, scene, scenario).axes[0].lines}
        assert list(lines[label].get_ydata()) == [value, value]


def test_the_animation_has_a_frame_per_0_2_s(tmp_path):
    scenario = Scenario("forest-sparse")
    r = fly(scenario, 3.0)
    path = animate(r, scenario.data(), tmp_path, scenario)
    if path.suffix == ".gif":
        from PIL import Image

        with Image.open(path) as movie:
            assert movie.n_frames == 16  # t = 0, 0.2, ..., 3.0
    else:
        assert path.suffix == ".mp4" and path.read_bytes()[4:8] == b"ftyp"
