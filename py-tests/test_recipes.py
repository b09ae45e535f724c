"""The README's recipes, run from the README itself: each fenced block after a
`<!-- recipe: NAME -->` marker. Python blocks run in one namespace per test from the repository's
root; `.venv/bin/python -m quadfmu.cli.run ARGS` lines run its main with ARGS, their output
redirected into a temporary folder (and the animation skipped, for time)."""

import re
import shlex

import numpy as np
import pytest

from quadfmu import ROOT
from quadfmu.cli import run

README = (ROOT / "README.md").read_text()


def recipe(name: str) -> str:
    match = re.search(rf"<!-- recipe: {re.escape(name)} -->\n```\w+\n(.*?)```", README, re.S)
    assert match, f"README has no recipe {name!r}"
    return match.group(1)


def run_lines(name: str, out) -> list:
    """Runs each command line of a shell recipe; returns the output folders, in order."""
    folders = []
    for k, line in enumerate(l for l in recipe(name).splitlines() if l.strip()):
        words = shlex.split(line.split("#")[0])
        assert words[:3] == [".venv/bin/python", "-m", "quadfmu.cli.run"], line
        args = words[3:]
        folder = out / f"{k}"
        if "--out" in args:
            args[args.index("--out") + 1] = str(folder)
        else:
            args += ["--out", str(folder)]
        assert run.main(args + ["--no-animation"]) == 0, line
        folders.append(folder)
    return folders


def metrics_of(folder) -> dict[str, str]:
    lines = (folder / "metrics.txt").read_text().splitlines()[1:]
    return {line[:-10].strip(): line[-10:].strip() for line in lines}


def test_run_another_scene_and_change_the_follow_distance(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    corridor, far = run_lines("follow-distance", tmp_path)
    assert (corridor / "metrics.txt").read_text().startswith("scenario corridor: follow 1.2 m at 1.5 m")
    m = metrics_of(far)
    # the README's claims: follow error RMS about 0.08 m against 2.0 m, altitude error below 0.01 m
    assert float(m["follow error RMS [m]"]) <= 0.10 and float(m["altitude error max [m]"]) < 0.01, m
    assert (far / "metrics.txt").read_text().startswith("scenario open: follow 2 m at 3 m")


def test_fly_your_own_scene(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "scenes").symlink_to(ROOT / "scenes")
    exec(recipe("own-scene"), {})
    (folder,) = run_lines("own-scene-run", tmp_path)
    assert (folder / "metrics.txt").read_text().startswith("scenario my-scene: follow 1.2 m at 1.5 m")
    r = np.genfromtxt(folder / "run.csv", delimiter=",", names=True)
    # the pillar stands 0.6 m beside the person's straight walk: the drone passes it, seen and measured
    assert 0.0 < np.min(r["clearance_surface"]) < 0.5


def test_linearize_the_quadrotor_at_hover(monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(recipe("hover-statespace"), namespace)
    hover = namespace["hover"]
    assert hover.nstates == 17 and hover.state_labels[6:10] == ["qw", "qx", "qy", "qz"]
    poles = np.sort(hover.poles().real)
    expected = [-80.0] * 4 + [-2.0, -0.30 / 1.5] + [-0.25 / 1.5] * 2 + [0.0] * 9
    assert np.allclose(poles, expected, atol=1e-9), poles
    # the -2 pole is the quaternion's norm mode: its eigenvector is qw alone, and it is -2 k_norm
    values, vectors = np.linalg.eig(hover.A)
    k = int(np.argmin(np.abs(values + 2.0)))
    assert np.argmax(np.abs(vectors[:, k])) == hover.state_labels.index("qw")
    assert np.allclose(np.delete(vectors[:, k], 6), 0.0, atol=1e-12)
    from quadfmu.analysis.linearize import linearize

    doubled = linearize(str(ROOT / "dist/fmi3/Quadrotor.fmu"), {"z": 1.5, "k_norm": 3.0})
    assert np.min(np.abs(doubled.poles() + 6.0)) < 1e-9


def test_the_roll_margins_and_the_control_margin_trap(monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(recipe("roll-margins"), namespace)
    roll = namespace["roll"]
    assert roll.gain_margin_db == pytest.approx(33.3, abs=0.05) and roll.phase_margin_deg == pytest.approx(53.3, abs=0.05)
    assert roll.crossover == pytest.approx(19.8, abs=0.05)
    exec(recipe("margin-trap"), namespace)
    import control

    L = namespace["L"]
    with pytest.warns(UserWarning, match="Falling back to 'frd'"):
        gm, pm, _, wcp = control.margin(L)
    # what the README warns of: python-control reports a loop on the edge (|GM| < 1 dB, PM < 1 deg)
    # at a "crossover" where |L| is far from 1. Where exactly is rounding noise of the triple pole
    # at z = 1: 1.08 rad/s on one machine, 8.39 rad/s on another with the same packages
    assert abs(20 * np.log10(gm)) < 1.0 and abs(pm) < 1.0, (gm, pm, wcp)
    # and no crossover is there: |L| is far from 1 (345 and 2.7 on those machines)
    assert abs(abs(L.frequency_response([wcp]).complex.ravel()[0]) - 1.0) > 0.5
    assert np.sum(np.abs(L.poles() - 1.0) < 1e-6) == 3  # the triple pole at z = 1
    gm_dense, pm_dense, _, _, wcp_dense, _ = control.stability_margins(namespace["dense"])
    assert pm_dense == pytest.approx(roll.phase_margin_deg, abs=0.05) and wcp_dense == pytest.approx(roll.crossover, rel=1e-3)
    assert 20 * np.log10(gm_dense) == pytest.approx(roll.lower_gain_margin_db, abs=0.05)
    right = namespace["loops"].margins(L, "roll")
    assert right.gain_margin_db == roll.gain_margin_db and right.phase_margin_deg == roll.phase_margin_deg
