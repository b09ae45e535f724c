"""FMU state: serialize at t = 2 s, restore in a second process, run to 5 s: bit-identical;
in-process get/set state rewinds; foreign, truncated and corrupted blobs are refused."""

import subprocess
import sys
import pathlib

import numpy as np
import pytest

from conftest import INTERFACES, VERSIONS
from harness import Fmu, expect_error

WORKER = pathlib.Path(__file__).with_name("state_worker.py")


@pytest.mark.parametrize("version", VERSIONS)
def test_state_restored_in_a_new_process_continues_bit_identically(version, tmp_path):
    state, a, b = tmp_path / "state.bin", tmp_path / "a.npy", tmp_path / "b.npy"
    subprocess.run([sys.executable, WORKER, version, "uninterrupted", state, a], check=True)
    subprocess.run([sys.executable, WORKER, version, "restored", state, b], check=True)
    uninterrupted, restored = np.load(a), np.load(b)
    assert uninterrupted.shape == restored.shape == (300, 16)
    assert np.array_equal(uninterrupted.view(np.uint64), restored.view(np.uint64))
    assert np.max(np.abs(uninterrupted[:, 0] - uninterrupted[0, 0])) > 0.5, "the vehicle must move"


@pytest.mark.parametrize("version", VERSIONS)
def test_get_and_set_state_rewinds_in_process(version):
    fmu = Fmu(version, "CoSimulation")
    fmu.initialize(vx=1.0, r=0.5)
    for n in range(50):
        fmu.step(n * 0.01, 0.01)
    blob = fmu.serialize()
    for n in range(50, 100):
        fmu.step(n * 0.01, 0.01)
    later = fmu.get("x", "yaw")
    fmu.restore(blob)
    assert fmu.get("time")[0] == pytest.approx(0.5)
    for n in range(50, 100):
        fmu.step(n * 0.01, 0.01)
    assert fmu.get("x", "yaw") == later
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("interface", INTERFACES)
def test_bad_state_blobs_are_refused_and_leave_the_instance_usable(version, interface):
    fmu = Fmu(version, interface)
    fmu.initialize()
    blob = fmu.serialize()
    deserialize = fmu.fmu.deSerializeFMUstate if version == "fmi2" else fmu.fmu.deserializeFMUState
    expect_error(fmu, lambda: deserialize(blob[:-9]), "checksum")
    expect_error(fmu, lambda: deserialize(blob[:10]), "FMU state")
    corrupted = bytearray(blob)
    corrupted[len(blob) // 2] ^= 0x40
    expect_error(fmu, lambda: deserialize(bytes(corrupted)), "checksum")
    expect_error(fmu, lambda: deserialize(b"garbage" * 20), "magic")
    expect_error(fmu, lambda: deserialize(b""), "too short")
    other = Fmu(version, "CoSimulation" if interface == "ModelExchange" else "ModelExchange")
    other.initialize()
    foreign = other.serialize()
    other.free()
    expect_error(fmu, lambda: fmu.restore(foreign), "instance")
    fmu.restore(blob)  # a good blob still works
    assert fmu.get("z") == [1.5]
    fmu.free()
