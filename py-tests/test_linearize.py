"""Linear models from the FMUs (linearize.py), trim points (trim.py), loop margins (loops.py)
and the check of the linear loops against the nonlinear FMUs (freqcheck.py)."""

import warnings

import numpy as np
import pytest

from quadfmu import fmu_path
from quadfmu.analysis import freqcheck, loops, trim
from quadfmu.analysis.linearize import interface, linearize

warnings.filterwarnings("ignore", category=UserWarning)


@pytest.fixture(scope="module")
def points():
    return {m.name: trim.trim(m) for m in (trim.hover(), trim.following(1.5))}


@pytest.fixture(scope="module")
def hover_model(points):
    return loops.loop_model(points["hover"])


def test_trim_points_are_steady(points):
    for name, point in points.items():
        assert point.residual < 1e-9, (name, point.residual)
        assert np.max(np.abs(point.acceleration)) < 1e-9
    follow = points["following 1.5 m/s"]
    assert abs(follow.plant["vx"] - 1.5) < 1e-12 and follow.plant["x"] < 0.0  # lags the setpoint against the drag


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("model", ["Quadrotor", "FollowController"])
def test_directional_derivatives_match_central_differences(points, version, model):
    """The issue's bar: 1e-6 relative. Entries below 1e-6 of the largest entry in their row are
    compared absolutely against that floor (central differences with a 1e-6 relative step have
    truncation ~h^2 f'''/6 ~ 1e-12 and round-off ~1e-16 |f| / h, so ~1e-7 of the row's scale)."""
    for point in points.values():
        op = point.plant if model == "Quadrotor" else point.controller
        exact = linearize(fmu_path(model, version), op, method="directional")
        fd = linearize(fmu_path(model, version), op, method="central")
        assert exact.method == "directional" and fd.method == "central"
        for a, b in ((exact.A, fd.A), (exact.B, fd.B), (exact.C, fd.C), (exact.D, fd.D)):
            scale = np.maximum(np.max(np.abs(np.hstack([exact.A, exact.B]) if a.shape[0] == exact.A.shape[0]
                                                 else np.hstack([exact.C, exact.D])), axis=1, keepdims=True), 1e-300)
            significant = np.abs(a) > 1e-6 * scale
            assert np.all(np.abs(a - b)[significant] <= 1e-6 * np.abs(a)[significant]), np.max((np.abs(a - b) / np.abs(a))[significant])
            assert np.all(np.abs(a - b)[~significant] <= 1e-6 * np.broadcast_to(scale, a.shape)[~significant])


def test_linearize_reads_fmi3_capabilities_from_the_xml_and_falls_back_to_central_differences(tmp_path):
    assert interface(fmu_path("Quadrotor", "fmi3")).provides_directional_derivatives
    assert not interface(fmu_path("ProximitySensors", "fmi3")).provides_directional_derivatives
    scene = trim.wall_scene(0.8, tmp_path)  # a wall whose face is at y = 0.8
    sensors = linearize(fmu_path("ProximitySensors", "fmi3"), {"scene": str(scene), "x": 0.0, "y": 0.0, "z": 1.5},
                        inputs=["x", "y", "z"], outputs=["clearance"])
    assert sensors.method == "central" and sensors.nstates == 0
    # the clearance is 0.8 - y beside the wall: d/dy = -1, d/dx = d/dz = 0
    assert abs(sensors.D[0, 1] + 1.0) < 1e-6 and abs(sensors.D[0, 0]) < 1e-6 and abs(sensors.D[0, 2]) < 1e-6
    assert list(sensors.input_labels) == ["x", "y", "z"] and list(sensors.output_labels) == ["clearance"]


def test_mixer_is_recovered_exactly_from_the_controller_jacobian(hover_model):
    assert hover_model.mixer_residual < 1e-12
    assert np.linalg.cond(hover_model.mixer) < 1e6


@pytest.mark.parametrize("name", ["hover", "following 1.5 m/s"])
def test_every_loop_meets_the_margin_bar(points, name):
    model, rows = loops.analyse(points[name])
    assert loops.closed_loop_is_stable(model)
    assert len(rows) == 7
    for r in rows:
        assert r.gain_margin_db >= 6.0 and r.phase_margin_deg >= 45.0, r
        assert 0.0 < r.disk_margin and r.peak_sensitivity < 2.0, r
    separation = loops.separation(rows)
    assert min(separation.values()) >= 5.0, separation


def test_linear_loops_match_the_nonlinear_fmus_up_to_crossover(hover_model):
    """The issue's bar: within 1 dB and 5 degrees at >= 5 frequencies up to crossover."""
    for channel in loops.CHANNELS:
        crossover = loops.margins(hover_model.loop(loops.wrench_break(channel)), channel).crossover
        points = freqcheck.check(hover_model, channel, crossover)
        assert len(points) >= 5 and max(p.omega for p in points) >= 0.99 * crossover
        for p in points:
            assert abs(p.gain_error_db) < 1.0 and abs(p.phase_error_deg) < 5.0, p


def test_the_wall_following_point_closes_through_the_active_constraint_and_meets_the_margin_bar(tmp_path):
    from quadfmu.analysis.linearize import MEInstance

    point = trim.trim(trim.wall_following(0.42, 1.0, tmp_path))
    controller = MEInstance(fmu_path("FollowController", "fmi3"), point.controller, "wall-following")
    correction, barrier = controller.get(["filter_correction", "barrier"])
    controller.close()
    # the filter is active there (the setpoint lies inside the body radius + margin of the wall)
    assert correction > 0.1 and 0.0 < barrier < 0.05, (correction, barrier)
    model, rows = loops.analyse(point)
    for r in rows:
        assert r.gain_margin_db >= 6.0 and r.phase_margin_deg >= 45.0, r
        assert 0.0 < r.disk_margin and r.peak_sensitivity < 2.0, r
    # measured: the frozen-time closed loop has one slow real mode outside the unit circle
    # (|z| = 1.0007 per 2 ms, +0.34 rad/s): the point is not an equilibrium (the wall points the
    # constraint acts on stay fixed while the drone flies past them), so the frozen model is
    # only local; docs/margins.md reports it
    eigenvalues = np.abs(np.linalg.eigvals(model.closed(loops.PERSON_POSITION, trim.PLANT_OUTPUTS).A))
    assert np.sort(eigenvalues)[-2] < 1.0 and eigenvalues.max() < 1.002, np.sort(eigenvalues)[-3:]
