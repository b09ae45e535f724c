"""mission-bench (python -m quadfmu.cli.mission_bench): the --quick bench end to end into a
temporary folder (28 flights of 4 s, the CSV, the Markdown table, the figures), and one full
mission against the number the in-process Rust flight publishes."""

import csv
import math

import pytest

from quadfmu.bench import mission_bench as bench
from quadfmu.cli.mission_bench import main
from quadfmu.sim.parameters import parameters

NUMBERS = ["duration_s", "error_rms_m", "error_max_m", "error_final_m", "attitude_rms_deg", "attitude_max_deg",
           "tilt_peak_deg", "thrust_min_n", "thrust_max_n", "rotor_cmd_max_rad_s", "effort_rms_rad_s",
           "saturation_share"]


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("mission-bench")
    assert main(["--quick", "--out", str(out)]) == 0
    with open(out / "mission-bench.csv") as f:
        return out, list(csv.DictReader(f))


def test_the_quick_bench_flies_every_law_on_every_mission_nominal_and_disturbed(quick):
    out, rows = quick
    coplanar, tilting = bench.coplanar_laws(), bench.tilting_laws()
    assert len(coplanar) == 6 and set(tilting) == {"HolocopterController", "NmpcController"}
    expected = {(law, m, d) for a, laws in (("coplanar", coplanar), ("tilting", tilting))
                for law in laws for m in bench.MISSIONS[a] for d in bench.DISTURBANCES}
    assert len(rows) == 32 and {(r["law"], r["mission"], r["disturbance"]) for r in rows} == expected
    for r in rows:
        values = {k: float(r[k]) for k in NUMBERS}
        assert all(math.isfinite(v) for v in values.values()), r
        assert values["duration_s"] == pytest.approx(bench.QUICK_STOP)
        # the ascent's first seconds: bounded errors, a thrust near the weight, no rotor at a limit
        assert values["error_max_m"] < 1.0 and values["attitude_max_deg"] < 5.0, r
        assert 10.0 < values["thrust_min_n"] <= values["thrust_max_n"] < 20.0, r
        assert values["saturation_share"] == 0.0, r
    md = (out / "mission-bench.md").read_text()
    assert md.count("\n| ") == 32 + 1  # the header and one line per flight
    assert len(list((out / "figures").glob("*.png"))) == 10


def test_the_disturbance_adds_error_and_the_nmpc_solves_every_sample_without_fallback(quick):
    _, rows = quick
    by = {(r["law"], r["mission"], r["disturbance"]): r for r in rows}
    for (law, mission, d), r in by.items():
        if d == "nominal":
            assert float(by[(law, mission, "disturbed")]["error_rms_m"]) > float(r["error_rms_m"]), (law, mission)
    # one solve at the end of initialization, then one per sample (tests/tilting_mission.rs: 6001
    # solves in 60 s, no fallback)
    solves = round(bench.QUICK_STOP / parameters("NmpcController")["sample_period"].start) + 1
    for r in rows:
        if r["law"] == "NmpcController":
            assert (int(r["nmpc_solves"]), int(r["nmpc_fallbacks"])) == (solves, 0), r
        else:
            assert int(r["nmpc_solves"]) == -1


def test_a_full_mission_through_fmpy_agrees_with_the_in_process_rust_flight():
    """tests/mission_tracking.rs flies the same FMUs in the same order in-process and publishes
    0.024 m RMS for the hierarchical law on coplanar-square, nominal (docs/tracking-family.md)."""
    row = bench.fly("coplanar", "HierarchicalTracker", "coplanar-square", "nominal")
    assert row["duration_s"] == pytest.approx(40.0)
    assert abs(row["error_rms_m"] - 0.024) < 0.001, row["error_rms_m"]
    assert row["error_final_m"] < 1e-3  # the dead time brings it to the end point (the Rust test's bar)
