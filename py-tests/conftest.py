import sys
import pathlib

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import harness  # noqa: E402

VERSIONS = ["fmi2", "fmi3"]
INTERFACES = ["ModelExchange", "CoSimulation"]


def pytest_sessionstart(session):
    if not harness.MANIFEST.is_file():
        raise pytest.UsageError(f"{harness.MANIFEST} is missing: build the FMUs first (cargo run --release -p fmu-build)")


def pytest_sessionfinish(session, exitstatus):
    harness.cleanup()
