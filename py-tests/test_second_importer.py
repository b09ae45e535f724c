"""A second, independent importer: rust-fmi's fmi-sim 0.7.0 (installed into .tools/ by
scripts/setup-test-tools.sh). test_every_fmu.py simulates every FMU through every interface it
declares with it, FMI 2 and FMI 3; here a Co-Simulation run gives the same trajectory as fmpy's
with the same step (harness.importable says how the FMI 3 FMUs are adapted to its parser)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from quadfmu import fmu_path
from harness import FMI_SIM, fmi_sim, importable


def test_fmi_sim_is_installed():
    assert FMI_SIM.is_file(), f"{FMI_SIM} is missing: run scripts/setup-test-tools.sh"


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_fmi_sim_and_fmpy_agree_on_a_co_simulation_run(version, tmp_path):
    rows = fmi_sim(importable(version, "Quadrotor", tmp_path), "co-simulation", tmp_path / "out.csv",
                   "--step", "0.01", "--init-values", "rotor_speed_cmd_1=800")
    fmpy = simulate_fmu(str(fmu_path("Quadrotor", version)), fmi_type="CoSimulation", stop_time=float(rows[-1]["time"]),
                        step_size=0.01, output_interval=0.01, start_values={"rotor_speed_cmd_1": 800.0},
                        output=["z", "roll", "rotor_speed_1"])
    times = np.array([float(r["time"]) for r in rows])
    for name in ("z", "roll", "rotor_speed_1"):
        theirs = np.array([float(r[name]) for r in rows])
        ours = np.interp(times, fmpy["time"], fmpy[name])
        on_grid = np.isclose(times, np.round(times / 0.01) * 0.01, atol=1e-9)
        assert on_grid.sum() > 100
        assert np.max(np.abs(theirs[on_grid] - ours[on_grid])) < 1e-9 * max(1.0, np.max(np.abs(ours))), name
