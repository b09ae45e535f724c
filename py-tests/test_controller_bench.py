"""controller-bench --quick (python -m quadfmu.cli.controller_bench; docs/controller-bench.md): the
files it writes, the table's shape and the behaviour the seed reports: the wrench estimator
removes the constant-wrench offset at hover, nothing collides, and the seed's switched ground
effect oscillates at its boundary zone where the product's continuous one does not."""

from __future__ import annotations

import csv
import math
import subprocess
import sys

import pytest

from quadfmu import ROOT
from quadfmu.bench import controller_bench as bench


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("controller-bench")
    subprocess.run([sys.executable, "-m", "quadfmu.cli.controller_bench", "--quick", "--out", str(out)],
                   cwd=ROOT, check=True, timeout=120)  # --quick is meant to take under 60 s
    with open(out / "controller-bench.csv") as f:
        rows = list(csv.DictReader(f))
    return out, rows


def run(rows, law, scenario, disturbance, estimator):
    found = [r for r in rows if (r["law"], r["scenario"], r["disturbance"], r["estimator"]) ==
             (law, scenario, disturbance, estimator)]
    assert len(found) == 1, (law, scenario, disturbance, estimator)
    return {k: (v if k in ("law", "scenario", "disturbance", "estimator") else float(v) if v else float("nan"))
            for k, v in found[0].items()}  # the CSV writes nan as "nan"


def test_the_files_and_the_tables_shape(quick):
    out, rows = quick
    plan = bench.tasks(quick=True)
    assert len(rows) == len(plan) and list(rows[0]) == bench.COLUMNS
    text = (out / "controller-bench.md").read_text()
    table = [line for line in text.splitlines() if line.startswith("| ") and "---" not in line]
    body = [line for line in table if line.split("|")[2].strip() in {r["scenario"] for r in rows}]
    assert len(body) == len(rows)  # one Markdown row per run
    assert all(line.count("|") == len(bench.HEADER) + 1 for line in body)
    assert "## Margins" in text and "GM [dB]" in text
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert "laws-three-obstacles-seed.png" in figures
    assert any(name.endswith("-wrench.png") for name in figures) and any(name.endswith("-height.png") for name in figures)


@pytest.mark.parametrize("law", ["GeometricTracker", "PassivityTracker"])
def test_the_estimator_removes_the_constant_wrench_offset_at_hover(quick, law):
    _, rows = quick
    off = run(rows, law, "hover", "constant", "off")
    on = run(rows, law, "hover", "constant", "on")
    calm = run(rows, law, "hover", "none", "off")
    # undisturbed, the hover starts on its reference and stays there (measured: 0 to 1e-6 m)
    assert calm["error_max_m"] < 1e-3, calm
    # off: 2 N on a proportional law leaves an offset F / (m k_x) (Geometric: 2 / (1.5 x 2.25) =
    # 0.59 m), never inside the 0.1 m band; on: the estimate (5 % in 0.47 s) cancels it, the error is
    # the transient of the first second (measured 0.07-0.09 m RMS over 10 s against 0.56-0.81 m)
    assert off["error_rms_m"] > 0.3 and math.isnan(off["settling_s"]), off
    assert on["error_rms_m"] < off["error_rms_m"] / 4, (on, off)
    assert on["settling_s"] < 5.0, on
    # the estimate has converged at the end: a constant wrench is estimated exactly
    assert on["est_force_err_n"] < 0.05 and on["est_torque_err_nm"] < 0.01, on


def test_no_run_collides(quick):
    _, rows = quick
    for r in rows:
        assert r["collision"] == "0", r
        clearance = float(r["min_clearance_m"])  # nan: a scene without obstacles
        assert math.isnan(clearance) or clearance > 0.0, r


def test_the_switched_ground_effect_oscillates_at_the_boundary_and_the_continuous_one_does_not(quick):
    _, rows = quick
    law = bench.tasks(quick=True)[0]["member"]
    smooth = run(rows, law, "ground", "none", "off")
    switched = run(rows, law, "ground-switched", "none", "off")
    # the reference holds 1 cm inside the seed's zone (0.59 m): the continuous effect lifts the
    # vehicle 1.6 cm, past 0.6 m, and it stays there (one or two crossings); switched, the effect
    # goes off above 0.6 m and the vehicle chatters across it (measured: hundreds of crossings)
    assert smooth["boundary_crossings"] <= 2, smooth
    assert switched["boundary_crossings"] >= 20, switched


def test_person_following_carries_the_disturbance_and_the_estimator_cancels_it(quick):
    _, rows = quick
    law = bench.tasks(quick=True)[0]["member"]
    off = run(rows, law, bench.FOLLOW, "constant", "off")
    on = run(rows, law, bench.FOLLOW, "constant", "on")
    # PersonFollowing's force_ext/torque_ext reach its plant and its wrench_estimator the tracker:
    # 2 N off leaves the law's offset (0.59 m along x) in the setpoint error; on, the estimate
    # cancels it after its first second (tests/person_following_wrench.rs: 0.52 m against 0.0002 m
    # averaged over the last 5 s of 15 s)
    assert off["error_rms_m"] > 0.3, off
    assert on["error_rms_m"] < off["error_rms_m"] / 3, (on, off)
    assert on["collision"] == 0 and off["collision"] == 0
