"""Runs in its own process for test_bounded_calls: every bounded parameter of one FMU at its
declared minimum and at its maximum, each through the FMU's default experiment in
Co-Simulation, with every FMI call under a 10 s alarm (SIGALRM's default action ends the process,
so a call that hangs is a failed test, not a hung one) and the address space limited to 1 GiB
above what the process held after its first instance."""

import json
import math
import pathlib
import resource
import signal
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from harness import Fmu, FMICallException  # noqa: E402

CALL_LIMIT_S = 10
MEMORY_LIMIT = 1 << 30


def address_space() -> int:
    for line in pathlib.Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmSize:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmSize")


class Timer:
    """Times each call; the alarm ends the process if one passes CALL_LIMIT_S."""

    def __init__(self):
        self.longest = 0.0

    def __call__(self, function, *args, **kwargs):
        signal.setitimer(signal.ITIMER_REAL, CALL_LIMIT_S)
        started = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            self.longest = max(self.longest, time.perf_counter() - started)
            signal.setitimer(signal.ITIMER_REAL, 0)


def bounded_parameters(fmu: Fmu):
    for v in fmu.md.modelVariables:
        if v.causality != "parameter" or v.type not in ("Real", "Float64", "Integer", "Int32"):
            continue
        for bound in ("min", "max"):
            value = getattr(v, bound)
            if value is not None:
                yield v.name, bound, (int(value) if v.type in ("Integer", "Int32") else float(value))


def run_case(version, model, name, value, timer):
    fmu = timer(Fmu, version, "CoSimulation", model)
    experiment = fmu.md.defaultExperiment
    stop, h = float(experiment.stopTime), float(experiment.stepSize)
    phase = "initialization"
    try:
        timer(fmu.set, **{name: value})
        timer(fmu.initialize, stop=stop)
        phase = "simulation"
        steps = round(stop / h)
        for k in range(steps):
            timer(fmu.step, k * h, h)
        outputs = [v.name for v in fmu.md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]
        values = timer(fmu.get, *outputs)
        finite = all(math.isfinite(x) for x in values)
        outcome = "ran" if finite else "non-finite output"
    except FMICallException:
        errors = [m for (s, _, m) in fmu.messages if s >= 3]
        outcome = f"error in {phase}: " + (errors[-1] if errors else "(nothing logged)")
    timer(fmu.free)
    return outcome


def main(version, model, out_file):
    timer = Timer()
    cases = list(bounded_parameters(Fmu(version, "CoSimulation", model)))
    resource.setrlimit(resource.RLIMIT_AS, (address_space() + MEMORY_LIMIT, resource.RLIM_INFINITY))
    results = []
    for name, bound, value in cases:
        before = timer.longest
        timer.longest = 0.0
        outcome = run_case(version, model, name, value, timer)
        results.append({"parameter": name, "bound": bound, "value": value, "outcome": outcome,
                        "longest_call_s": timer.longest})
        timer.longest = max(before, timer.longest)
    pathlib.Path(out_file).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:4])
