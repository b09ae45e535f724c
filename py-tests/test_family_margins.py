"""The tracking family's stability margins (quadfmu.analysis.family): the issue's bar, GM >= 6 dB
and PM >= 45 deg for every loop, and a stable closed loop, for every member of the manifest
whose identifier ends with "Tracker", at hover and in 1.5 m/s level flight, estimator off and on."""

import warnings

import numpy as np
import pytest

from quadfmu.analysis import family, loops, trim

warnings.filterwarnings("ignore", category=UserWarning)

MEMBERS = family.members()
POINTS = {m.name: m for m in family.points()}


def test_the_family_is_read_from_the_manifest():
    assert MEMBERS and all(m.endswith("Tracker") for m in MEMBERS)
    assert "FollowController" not in MEMBERS


@pytest.fixture(scope="module")
def results():
    return {}


def result(results, member, estimator, point) -> family.Result:
    key = (member, estimator, point)
    if key not in results:
        results[key] = family.analyse_member(member, estimator, POINTS[point])
    return results[key]


#: The measured misses, each reported (docs/margins.md, "The tracking family") and expected to fail
#: (strict: a change that meets the bar fails here until the entry is removed)
KNOWN_MISSES: dict = {}


@pytest.mark.parametrize("point", list(POINTS))
@pytest.mark.parametrize("estimator", [False, True], ids=["estimator off", "estimator on"])
@pytest.mark.parametrize("member", MEMBERS)
def test_every_loop_meets_the_margin_bar_and_the_closed_loop_is_stable(request, results, member, estimator, point):
    if (member, estimator) in KNOWN_MISSES:
        request.applymarker(pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[(member, estimator)]))
    r = result(results, member, estimator, point)
    # a steady point: MINPACK reaches ~1e-11 on these residuals (derivatives in SI units, ~10 at
    # hover); 1e-9 is far below any effect on the margins' printed 0.1 dB / 0.1 deg
    assert r.point.residual < 1e-9, r.point.residual
    assert np.max(np.abs(r.point.acceleration)) < 1e-9
    if point.startswith("flight"):
        assert r.point.plant["vx"] == 1.5 and r.point.controller["ref_vx"] == 1.5
        assert r.point.plant["qy"] > 1e-3  # pitched nose-down against the drag (ENU/FLU: +qy)
    # the cuts and the mixer: 7 loops, the rotor commands exactly M times the wrench (1e-12:
    # round-off of a pseudo-inverse of a 4 x 4, well-conditioned block)
    assert len(r.rows) == 7 and r.model.mixer_residual < 1e-12
    # the estimator's 12 states are in the law's linear model when it is on, out when off
    states = r.model.controller.nstates
    # (AsmcTracker's adaptive bound estimates are frozen: trim.ADAPTIVE_PREFIX; the extended
    # state observer, off here, is left out: trim.OBSERVER_PREFIX, its 6 states in every member)
    adaptive = [s for s in trim.states(member) if s.startswith(trim.ADAPTIVE_PREFIX)]
    observer = [s for s in trim.states(member) if s.startswith(trim.OBSERVER_PREFIX)]
    assert states == len(trim.states(member)) - len(adaptive) - len(observer) - (0 if estimator else 12), states
    assert len(adaptive) == (6 if member == "AsmcTracker" else 0) and len(observer) == 6
    for m in r.rows:
        assert m.gain_margin_db >= family.GAIN_MARGIN_DB and m.phase_margin_deg >= family.PHASE_MARGIN_DEG, m
    assert r.largest_pole < 1.0, r.largest_pole
    assert r.meets_the_bar()


def test_the_cascade_without_estimator_has_follow_controllers_margins(results):
    """CascadeTracker without the estimator is seed 000's cascade, as in FollowController (whose
    avoidance states do nothing in open space): the two paths through the analysis agree. 1e-6
    relative: the trims differ in the unknowns they solve for (13 vs 3 controller states), so
    the points agree to the solver's ~1e-11, not bit for bit."""
    if "CascadeTracker" not in MEMBERS:
        pytest.skip("no CascadeTracker in the manifest")
    cascade = result(results, "CascadeTracker", False, "hover").rows
    _, follow = loops.analyse(trim.trim(trim.hover()))
    for a, b in zip(cascade, follow):
        assert a.loop == b.loop
        for x, y in ((a.gain_margin_db, b.gain_margin_db), (a.phase_margin_deg, b.phase_margin_deg),
                     (a.crossover, b.crossover), (a.disk_margin, b.disk_margin)):
            assert x == pytest.approx(y, rel=1e-6), (a, b)


def test_held_states_must_be_decoupled_to_be_left_out():
    import control

    held = control.ss([[0.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[0.0, 1.0]], [[0.0]], states=["held", "kept"])
    assert loops.held_states_removed(held, ["kept"]).nstates == 1
    read = control.ss([[0.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.0]], states=["held", "kept"])
    with pytest.raises(ValueError, match="not held and unread"):
        loops.held_states_removed(read, ["kept"])
