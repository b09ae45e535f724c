"""Seed 003's tilting airframe at hover (quadfmu.analysis.tilting): both laws' closed loops are
stable and every loop meets the tracking family's bar (GM >= 6 dB, PM >= 45 deg) and a disk
margin of 2/3, the smallest balanced disk that still guarantees those 6 dB, loop at a time and
for all 8 plant inputs at once; the NMPC's finite-difference gain agrees between two steps; the
linear loops match the FMUs in Co-Simulation; and the pieces (the delayed hold, the multi-loop
disk margin) on systems whose answers are known."""

import math
import warnings

import numpy as np
import pytest

from quadfmu.analysis import family, loops, tilting

warnings.filterwarnings("ignore", category=UserWarning)


@pytest.fixture(scope="module")
def result():
    return tilting.analyse()


def laws(result):
    return {"holocopter": result.holocopter, "nmpc": result.nmpc}


def test_the_hover_point_is_a_trim_point(result):
    # the plant at the holocopter law's commands: the FMU's derivatives in SI units, ~10 at hover
    assert result.point.residual < 1e-9, result.point.residual
    assert np.allclose(result.point.commands[4:], 0.0, atol=1e-12)  # level hover needs no tilt
    # the NMPC flies the same hover: to 1e-5 of the rotor speed, far below any change of the
    # Jacobians (they vary on the scale of the hover speed itself). Measured 2e-6: each solve that
    # converges at once keeps PANOC's Lipschitz probe step, +1e-6 of the warm start
    # (optimization_engine 0.12 does not undo it), so the thrust creeps by 1e-6 per such solve
    speeds = slice(0, 4)
    assert np.max(np.abs(result.nmpc_gain.commands[speeds] / result.point.commands[speeds] - 1.0)) < 1e-5
    assert np.max(np.abs(result.nmpc_gain.commands[4:])) < 1e-9


@pytest.mark.parametrize("law", ["holocopter", "nmpc"])
def test_the_closed_loop_is_stable_at_hover(result, law):
    r = laws(result)[law]
    assert r.largest_pole < 1.0, r.largest_pole
    # without the quaternion's decoupled norm mode (loop_poles checks it is decoupled)
    assert r.largest_loop_pole < 1.0, r.largest_loop_pole
    # that mode is the norm stabilization's -2 k_norm (k_norm = 1 1/s)
    assert r.largest_pole == pytest.approx(max(r.largest_loop_pole, math.exp(-2.0 * r.loop.period)), rel=1e-9)


@pytest.mark.parametrize("law", ["holocopter", "nmpc"])
def test_every_loop_meets_the_margin_bar(result, law):
    r = laws(result)[law]
    assert [m.loop.split()[0] for m in r.rows] == tilting.COMMANDS + list(tilting.MEASUREMENT_LOOPS)
    for m in r.rows:
        assert m.gain_margin_db >= family.GAIN_MARGIN_DB, m
        assert m.phase_margin_deg >= family.PHASE_MARGIN_DEG, m
        assert m.disk_margin >= tilting.DISK_MARGIN, m
        assert math.isfinite(m.crossover), m  # every cut is a loop that crosses over
    assert r.multiloop_disk_margin >= tilting.DISK_MARGIN, r.multiloop_disk_margin
    # the multi-loop margin is at most the loop-at-a-time ones, and what it guarantees for all 8
    # inputs at once is at most what one common perturbation of them takes
    assert r.multiloop_disk_margin <= min(m.disk_margin for m in r.rows[:8])
    assert tilting.disk_gain_margin_db(r.multiloop_disk_margin) <= r.common[0]
    assert tilting.disk_phase_margin_deg(r.multiloop_disk_margin) <= r.common[1]
    assert not r.misses()


def test_the_nmpc_gain_agrees_between_two_steps(result):
    """K at eps = 3e-3 and 1e-3: central differences are exact to eps^2 here, so what differs is
    the solver's error over eps. The bar: K within 1 % of each command's largest entry, and the
    margins from the two within 0.5 dB and 1 deg, which cannot change the verdict (every margin
    clears the bar by more than 7 dB and 10 deg). Measured at nmpc_tolerance 1e-7: 5.3e-4, 0.08 dB
    and 0.4 deg; at 1e-6, K (eps 1e-3) is 0.6 % off and its margins 0.6 dB and 3 deg."""
    g = result.nmpc_gain
    assert g.eps == tilting.NMPC_EPS and g.tolerance in tilting.NMPC_TOLERANCES
    assert g.agreement < 1e-2, g.agreement
    gm, pm = tilting.largest_margin_change(result.nmpc.rows, result.nmpc_check_rows)
    assert gm < 0.5 and pm < 1.0, (gm, pm)
    # the scalar part of the quaternion: no first-order effect at hover
    assert np.max(np.abs(g.K[:, tilting.STATE.index("qw")])) < 1e-6 * np.max(np.abs(g.K))


def test_the_nmpc_gain_refuses_a_solve_that_fell_back(result):
    """With one iteration the solves cannot converge: their commands are the holocopter law's,
    and the finite differences would measure that law instead."""
    with pytest.raises(tilting.NotConverged, match="did not converge"):
        tilting.nmpc_gain(result.point, tolerance=tilting.NMPC_TOLERANCES[-1], max_iterations=1.0)


def test_the_linear_loops_match_the_fmus(result):
    """0.5 s of Co-Simulation (2 ms exchange) from 1 cm, 5 mm and 0.57 deg of yaw off hover
    against the linear loops' responses. Measured: 1.6e-4 (holocopter) and 1.4e-3 (NMPC) of the
    offsets; 5e-3 leaves room for the offsets' second-order effects. The NMPC's 2 ms exchange
    delay is part of the model: without it the linear loop is off by 1.3e-2."""
    assert result.holocopter.nonlinear_error < 5e-3, result.holocopter.nonlinear_error
    assert result.nmpc.nonlinear_error < 5e-3, result.nmpc.nonlinear_error
    assert result.nmpc_no_delay.nonlinear_error > 5.0 * result.nmpc.nonlinear_error


def test_the_delayed_hold_of_an_integrator_is_exact():
    """x' = u under a hold of period T whose command arrives d late: x+ = x + d u_(k-1) + (T - d) u_k."""
    import control

    plant = control.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], states=["x"])
    loop = tilting.sampled(plant, np.array([[-2.0]]), 0.01, 0.002)
    assert np.allclose(loop.F, [[1.0, 0.002], [0.0, 0.0]], atol=1e-15)
    assert np.allclose(loop.G, [[0.008], [1.0]], atol=1e-15)
    plain = tilting.sampled(plant, np.array([[-2.0]]), 0.01)
    assert np.allclose(plain.F, [[1.0]]) and np.allclose(plain.G, [[0.01]])
    with pytest.raises(ValueError):
        tilting.sampled(plant, np.array([[-2.0]]), 0.01, 0.01)


def test_the_multiloop_disk_margin_of_decoupled_loops_is_the_smallest_of_theirs():
    """Three decoupled first-order loops L_i = k_i T / (z - 1) (integrators under a hold): mu of
    a diagonal matrix is its largest entry, so the multi-loop margin is the smallest loop's."""
    import control

    gains = np.array([5.0, 40.0, 120.0])
    plant = control.ss(np.zeros((3, 3)), np.eye(3), np.eye(3), np.zeros((3, 3)), states=["a", "b", "c"])
    loop = tilting.sampled(plant, -np.diag(gains), 0.01)
    single = []
    for i in range(3):
        L = loop.input_loop(i)
        single.append(loops.disk_margins(loops.frequency_response(L, loops.frequency_grid(L.dt)))[0])
    assert tilting.multiloop_input_disk_margin(loop) == pytest.approx(min(single), rel=1e-3)
    # coupled: a 2 x 2 loop with a strong cross term has a smaller multi-loop margin than either loop's
    coupled = tilting.sampled(control.ss(np.zeros((2, 2)), np.eye(2), np.eye(2), np.zeros((2, 2)), states=["a", "b"]),
                              -np.array([[20.0, 60.0], [-60.0, 20.0]]), 0.01)
    loop_at_a_time = [loops.margins(coupled.input_loop(i), "").disk_margin for i in range(2)]
    assert tilting.multiloop_input_disk_margin(coupled) < min(loop_at_a_time)
