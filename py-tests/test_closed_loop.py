"""The four FMUs co-simulated by the project's fmpy master (wiring/person_following.json):
open-field following accuracy, repeatability, FMI 2 and FMI 3 agreement."""

import numpy as np
import pytest

from quadfmu.cosim import CoSimulation
from quadfmu.metrics import metrics


def run(scene, version="fmi3", stop=12.0):
    sim = CoSimulation({"scene": scene}, version=version)
    r = sim.run(stop, progress=False)
    sim.close()
    return r


def test_open_field_following_meets_the_bar():
    m = metrics(run("open"))
    # the bar after a 5 s transient: RMS <= 0.10 m, max <= 0.25 m
    assert m["follow error RMS [m]"] <= 0.10, m
    assert m["follow error max [m]"] <= 0.25, m
    assert m["rotor saturation time [s]"] == 0.0 and m["avoidance switches"] == 0


def test_two_runs_are_bit_identical():
    a, b = run("forest-sparse", stop=8.0), run("forest-sparse", stop=8.0)
    for name in a.dtype.names:
        assert np.array_equal(a[name].view(np.uint64), b[name].view(np.uint64)), name


def test_fmi2_and_fmi3_give_the_same_trajectory():
    a, b = run("forest-sparse", "fmi2", stop=8.0), run("forest-sparse", "fmi3", stop=8.0)
    gap = max(np.max(np.abs(a[f"Quadrotor.{n}"] - b[f"Quadrotor.{n}"])) for n in ("x", "y", "z"))
    assert gap < 0.01, gap


def test_avoidance_keeps_clear_in_the_sparse_forest():
    m = metrics(run("forest-sparse", stop=20.0))
    assert m["collision"] == 0.0 and m["min clearance [m]"] > 0.3, m
    assert m["avoidance switches"] >= 1
