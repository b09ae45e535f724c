"""A second, independent importer: rust-fmi's fmi-sim 0.7.0 (installed into .tools/ by
scripts/setup-test-tools.sh) simulates every FMU through every interface it declares, FMI 2
and FMI 3, and a Co-Simulation run gives the same trajectory as fmpy's with the same step.

fmi-sim 0.7.0's FMI 3 parser rejects the `unit`, `displayUnit` and `nominal` attributes of
Float64 variables (valid in FMI 3.0), so the FMI 3 FMUs are run from a copy whose
modelDescription.xml has those three attributes removed; the binaries and the
instantiationToken are untouched."""

import csv
import math
import os
import pathlib
import re
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

from harness import ROOT, fmu_path

FMI_SIM = pathlib.Path(os.environ.get("QUADFMU_FMI_SIM", ROOT / ".tools" / "bin" / "fmi-sim"))
MODELS = ["Quadrotor", "ProximitySensors", "PersonTarget", "FollowController", "PersonFollowing"]
CASES = [(m, v, i) for m in MODELS for v in ("fmi2", "fmi3")
         for i in (["co-simulation"] if m == "PersonFollowing" else ["model-exchange", "co-simulation"])]


def importable(version: str, model: str, directory: pathlib.Path) -> pathlib.Path:
    path = fmu_path(version, model)
    if version == "fmi2":
        return path
    copy = directory / f"{model}.fmu"
    with zipfile.ZipFile(path) as source, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = re.sub(rb' (unit|displayUnit|nominal)="[^"]*"', b"", data)
            target.writestr(item, data)
    return copy


def fmi_sim(fmu: pathlib.Path, interface: str, out: pathlib.Path, *options: str) -> list[dict]:
    result = subprocess.run([str(FMI_SIM), "--model", str(fmu), "-o", str(out), interface, *options],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    with out.open() as f:
        return list(csv.DictReader(f))


def test_fmi_sim_is_installed():
    assert FMI_SIM.is_file(), f"{FMI_SIM} is missing: run scripts/setup-test-tools.sh"


@pytest.mark.parametrize("model, version, interface", CASES, ids=[f"{m}-{v}-{i}" for m, v, i in CASES])
def test_fmi_sim_simulates_every_declared_interface(model, version, interface, tmp_path):
    rows = fmi_sim(importable(version, model, tmp_path), interface, tmp_path / "out.csv", "--step", "0.01")
    assert len(rows) > 100
    stop = float(rows[-1]["time"])
    assert stop > 5.0
    for row in rows:
        for name, text in row.items():
            if text not in ("true", "false"):
                assert math.isfinite(float(text)), (name, row["time"])


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_fmi_sim_and_fmpy_agree_on_a_co_simulation_run(version, tmp_path):
    rows = fmi_sim(importable(version, "Quadrotor", tmp_path), "co-simulation", tmp_path / "out.csv",
                   "--step", "0.01", "--init-values", "rotor_speed_cmd_1=800")
    fmpy = simulate_fmu(str(fmu_path(version, "Quadrotor")), fmi_type="CoSimulation", stop_time=float(rows[-1]["time"]),
                        step_size=0.01, output_interval=0.01, start_values={"rotor_speed_cmd_1": 800.0},
                        output=["z", "roll", "rotor_speed_1"])
    times = np.array([float(r["time"]) for r in rows])
    for name in ("z", "roll", "rotor_speed_1"):
        theirs = np.array([float(r[name]) for r in rows])
        ours = np.interp(times, fmpy["time"], fmpy[name])
        on_grid = np.isclose(times, np.round(times / 0.01) * 0.01, atol=1e-9)
        assert on_grid.sum() > 100
        assert np.max(np.abs(theirs[on_grid] - ours[on_grid])) < 1e-9 * max(1.0, np.max(np.abs(ours))), name
