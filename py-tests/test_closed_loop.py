"""The four FMUs co-simulated by the project's fmpy master (wiring/person_following.json):
open-field following accuracy, repeatability, FMI 2 and FMI 3 agreement."""

import numpy as np
import pytest

from quadfmu.sim.cosim import CoSimulation
from quadfmu.report.metrics import metrics


def run(scene, version="fmi3", stop=12.0, controller=None):
    sim = CoSimulation({"scene": scene, "controller": controller or {}}, version=version)
    r = sim.run(stop, progress=False)
    sim.close()
    return r


def measured(scene, stop=12.0, controller=None):
    sim = CoSimulation({"scene": scene, "controller": controller or {}})
    r = sim.run(stop, progress=False)
    sim.close()
    return metrics(r, sim.scenario)


def test_open_field_following_meets_the_bar():
    m = measured("open")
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


def test_the_safe_default_keeps_clear_in_the_dense_forest():
    m = measured("forest-dense", stop=25.0)
    # the bars: clearance >= 0.03 m, barrier >= -1e-3 m at every output
    assert m["collision"] == 0.0 and m["min clearance [m]"] >= 0.03, m
    assert m["min barrier [m]"] >= -1e-3 and m["safety filter active [share]"] > 0.0, m


SEED_METHOD = {"safety_filter": False, "setpoint_mode": "behind", "avoidance_enabled": True, "yaw_scan": 0.0}


def test_seed_000s_method_stays_reachable_and_its_field_engages():
    m = measured("forest-sparse", stop=20.0, controller=SEED_METHOD)
    assert m["collision"] == 0.0 and m["min clearance [m]"] > 0.3, m
    assert m["avoidance switches"] >= 1 and m["safety filter active [share]"] == 0.0


def person_following(version="fmi3", stop=12.0, **start):
    from fmpy import simulate_fmu
    from quadfmu import fmu_path

    return simulate_fmu(str(fmu_path("PersonFollowing", version)), stop_time=stop, step_size=0.01, output_interval=0.01,
                        start_values=start, output=["x", "y", "z", "follow_error", "min_clearance", "avoidance_switches", "collision"])


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_person_following_validates_and_matches_the_four_fmu_co_simulation(version):
    from fmpy.validation import validate_fmu
    from quadfmu import fmu_path

    assert validate_fmu(str(fmu_path("PersonFollowing", version))) == []
    pf = person_following(version, stop=12.0, scene="forest-dense")
    four = run("forest-dense", version, stop=12.0)
    t4 = np.round(four["time"], 9)
    idx = np.searchsorted(np.round(pf["time"], 9), t4)
    assert np.array_equal(np.round(pf["time"][idx], 9), t4)
    gap = max(np.max(np.abs(four[f"Quadrotor.{n}"] - pf[n][idx])) for n in ("x", "y", "z"))
    assert gap < 0.01, gap  # the bar; measured ~3e-14 m (the same step, order and models)
    assert not pf["collision"][-1] and pf["min_clearance"][-1] >= 0.03


def test_person_following_is_co_simulation_only_and_refuses_to_serialize():
    from quadfmu import fmu_path
    from harness import Fmu, expect_error, read_model_description
    from fmpy.fmi3 import FMU3Model
    from harness import unzipped

    import xml.etree.ElementTree as ET
    import zipfile

    md = read_model_description(str(fmu_path("PersonFollowing", "fmi3")))
    with zipfile.ZipFile(fmu_path("PersonFollowing", "fmi3")) as z:  # fmpy misreads FMI 3's capital-S flags
        cs = ET.fromstring(z.read("modelDescription.xml")).find("CoSimulation")
    assert md.modelExchange is None and cs.get("canSerializeFMUState") == "false" and cs.get("canGetAndSetFMUState") == "true"
    messages = []
    model = FMU3Model(guid=md.guid, unzipDirectory=unzipped(fmu_path("PersonFollowing", "fmi3")),
                      modelIdentifier="PersonFollowing", instanceName="me")
    with pytest.raises(Exception, match="Failed to instantiate"):
        model.instantiate(loggingOn=True, logMessage=lambda env, status, cat, msg: messages.append(msg.decode()))
    assert any("Co-Simulation FMU" in m for m in messages)
    fmu = Fmu("fmi3", "CoSimulation", model="PersonFollowing")
    fmu.initialize()
    fmu.step(0.0, 0.01)
    state = fmu.fmu.getFMUState()
    expect_error(fmu, lambda: fmu.fmu.serializeFMUState(state), "does not serialize")
    fmu.step(0.01, 0.01)
    after = fmu.get("x", "y")
    fmu.fmu.setFMUState(state)  # in-memory get/set works
    fmu.step(0.01, 0.01)
    assert fmu.get("x", "y") == after
    fmu.free()


def test_follow_bench_command_writes_its_csv_and_table(tmp_path):
    from quadfmu.cli import bench

    assert bench.main(["--seeds", "1", "--families", "open,narrow-door", "--stop", "40", "--out", str(tmp_path)]) == 0
    table = (tmp_path / "bench.md").read_text()
    # open: passable, followed, no collision; the narrow door: impassable, blocked, no collision
    assert "| open | filter | 1 | 1 | 0 | 1/1 | 0 / 0 of 0 |" in table, table
    assert "| narrow-door | filter | 1 | 0 | 0 | 0/0 | 0 / 1 of 1 |" in table, table
    assert "| narrow-door | seed | 1 |" in table
    rows = (tmp_path / "bench.csv").read_text().splitlines()
    assert len(rows) == 1 + 4 and rows[0].startswith("family,seed,method")


def test_ssp_package_is_built_from_the_wiring_and_reads_in_fmpy(tmp_path):
    import zipfile

    from fmpy.ssp.ssd import read_ssd
    from quadfmu.sim import ssp
    from quadfmu.sim.wiring import load

    path = ssp.build(tmp_path / "PersonFollowing.ssp")
    ssd = read_ssd(str(path))  # validates SystemStructure.ssd against the SSP 1.0 schema
    assert ssd.name == "PersonFollowing"
    names = zipfile.ZipFile(path).namelist()
    assert {"SystemStructure.ssd", "resources/PersonFollowing.ssv"} <= set(names)
    assert {f"resources/{n}.fmu" for n in load().order} <= set(names)
    text = zipfile.ZipFile(path).read("SystemStructure.ssd").decode()
    assert text.count("<ssd:Connection ") == len(load().connections) == 64


def test_ssp_package_runs_in_fmpys_own_ssp_master_within_5_cm():
    from quadfmu.bench import agreement

    reference = agreement.four_fmus("fmi3", 30.0)
    gap = agreement.gap(reference, agreement.ssp(30.0))
    # the bar is 5 cm; measured 4.5 mm: fmpy's master is Jacobi (every connection one
    # 2 ms step late) and its first step sees all connectors at 0
    assert gap < 0.05, gap
    assert gap > 1e-6  # a different master really ran (not our own Gauss-Seidel loop)


def test_container_fmu_validates_applies_its_parameters_and_agrees_within_5_cm():
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu
    from quadfmu.bench import agreement
    from quadfmu.sim import container

    path = container.build()
    assert validate_fmu(str(path)) == []
    moved = simulate_fmu(str(path), stop_time=0.1, output_interval=0.01, start_values={"Quadrotor.x_start": -10.0})
    assert abs(moved["Quadrotor.x"][0] + 10.0) < 1e-9
    gap = agreement.gap(agreement.four_fmus("fmi3", 30.0), agreement.container(30.0))
    # the issue's bar is 5 cm; measured 0: the container exchanges in the connections' order
    # as our master does. (Its 2.3 mm before came from reading the units' start values in
    # Initialization Mode, where they now read their initial values.) That it ran is shown by
    # the start value it applied above.
    assert gap < 0.05, gap


def test_follow_bench_on_a_dask_local_cluster_gives_the_serial_rows():
    from quadfmu.bench import follow_bench as bench

    tasks = bench.tasks_for(["open", "slalom"], 1, 6.0)
    serial = bench.run_tasks(tasks)
    parallel = bench.run_tasks(tasks, dask="local", workers=2)
    assert len(serial) == len(parallel) == 4
    assert repr(serial) == repr(parallel)  # bit-identical metrics (repr: NaN gaps compare equal), same order
