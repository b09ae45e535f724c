"""Every call returns in bounded time and memory at the edges of the declared ranges: each
FMU's (every one in dist/manifest.json) default experiment with each bounded parameter at its minimum and at its maximum (FMI 2
and 3, Co-Simulation), every call under a 10 s alarm and the process under a 1 GiB
address-space allowance (py-tests/bounded_worker.py). A value at a bound either runs the whole
experiment with finite outputs or is refused at initialization with a logged reason (a
cross-parameter check, or a scene the value makes impossible)."""

import json
import signal
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from harness import ROOT, manifest

MODELS = [e.identifier for e in manifest()]
WORKER = ROOT / "py-tests" / "bounded_worker.py"


def run_worker(version, model, out):
    done = subprocess.run([sys.executable, str(WORKER), version, model, str(out)], capture_output=True, text=True,
                          timeout=600)
    return done.returncode, done.stderr[-2000:]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bounded")
    jobs = [(version, model, folder / f"{version}-{model}.json") for version in ("fmi2", "fmi3") for model in MODELS]
    with ThreadPoolExecutor(max_workers=2) as pool:
        codes = list(pool.map(lambda job: run_worker(*job), jobs))
    return {(v, m): (code, err, out) for (v, m, out), (code, err) in zip(jobs, codes)}


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("model", MODELS)
def test_every_bound_of_every_parameter_finishes(results, version, model):
    code, stderr, out = results[(version, model)]
    assert code != -signal.SIGALRM, f"a call took longer than 10 s:\n{stderr}"
    assert code == 0, f"the worker failed ({code}):\n{stderr}"
    cases = json.loads(Path(out).read_text())
    assert cases, "no bounded parameters"
    for case in cases:
        outcome = case["outcome"]
        assert outcome == "ran" or (outcome.startswith("error in initialization: ")
                                    and "(nothing logged)" not in outcome), case
    assert any(c["outcome"] == "ran" for c in cases)
