"""Serialize at 100 random times, restore each in another process: the continuation is bit
identical to the uninterrupted run, for every FMU that declares canSerializeFMUstate, FMI 2 and
FMI 3 (the sensors with noise and dropout, so the random streams are part of the state)."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

from harness import manifest

WORKER = str(pathlib.Path(__file__).resolve().parent / "state_sweep_worker.py")


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("model", [e.identifier for e in manifest() if e.serializable])
def test_hundred_random_restores_in_another_process_are_bit_identical(version, model, tmp_path):
    subprocess.run([sys.executable, WORKER, version, model, "record", str(tmp_path)], check=True)
    subprocess.run([sys.executable, WORKER, version, model, "restore", str(tmp_path)], check=True)
    assert len(list(tmp_path.glob("state-*.bin"))) == 100
    assert (tmp_path / "mismatches.txt").read_text() == ""
    recorded = np.load(tmp_path / "recorded.npy")
    assert np.ptp(recorded, axis=0).max() > 0.1, "the outputs must change over the run"
