"""The bad-input corpus's machinery: a `Case` (one bad call, the status it must return, the words
its logged message must contain, whether the instance must still work afterwards), the raw FMI
calls the cases are made of, and `run`, which drives one case through the real shared library.

The cases themselves: `test_every_fmu.py` (the ones every FMU must pass, for every interface it
declares) and `test_bad_input_corpus.py` (the ones about one FMU's own inputs, states and scenes).
"""

from __future__ import annotations

import math
from ctypes import byref, c_bool, c_char_p, c_double, c_uint32
from dataclasses import dataclass
from typing import Callable

from harness import Fmu, FMICallException

OK, WARNING, ERROR = 0, 1, 3
NO_LOG = ()  # a NULL instance has no logger to write to


@dataclass
class Case:
    name: str
    model: str
    version: str
    interface: str
    phase: str  # "instantiated" or "initialized": where the action runs
    action: Callable  # fmu -> status
    status: int
    words: tuple = ()
    usable: bool = True  # the instance still completes the legal calls afterwards
    repair: Callable | None = None  # what a user does to recover first (for example fix the scene)


def call(function, *args) -> int:
    """The status of one raw FMI call (fmpy raises on Error; this returns it)."""
    try:
        result = function(*args)
    except FMICallException as e:
        return e.status
    return int(result) if isinstance(result, int) else OK


def vrs(fmu: Fmu, *names):
    return (c_uint32 * len(names))(*[fmu.vr[n] for n in names])


def reals(n: int):
    return (c_double * n)()


def real_names(fmu: Fmu, causalities=("input", "parameter")):
    return [v.name for v in fmu.md.modelVariables if v.type in ("Real", "Float64") and v.causality in causalities]


def get_real(fmu: Fmu, names, values=None, n=None):
    refs = vrs(fmu, *names)
    values = reals(len(names)) if values is None else values
    if fmu.version == "fmi2":
        return call(fmu.fmu.fmi2GetReal, fmu.fmu.component, refs, len(names), values)
    return call(fmu.fmu.fmi3GetFloat64, fmu.fmu.component, refs, len(names), values, len(names) if n is None else n)


def set_real(fmu: Fmu, name: str, value: float):
    refs = vrs(fmu, name)
    if fmu.version == "fmi2":
        return call(fmu.fmu.fmi2SetReal, fmu.fmu.component, refs, 1, (c_double * 1)(value))
    return call(fmu.fmu.fmi3SetFloat64, fmu.fmu.component, refs, 1, (c_double * 1)(value), 1)


def set_string(fmu: Fmu, name: str, value: str):
    refs = vrs(fmu, name)
    values = (c_char_p * 1)(value.encode())
    if fmu.version == "fmi2":
        return call(fmu.fmu.fmi2SetString, fmu.fmu.component, refs, 1, values)
    return call(fmu.fmu.fmi3SetString, fmu.fmu.component, refs, 1, values, 1)


def do_step(fmu: Fmu, t: float, h: float, component="self"):
    component = fmu.fmu.component if component == "self" else component
    if fmu.version == "fmi2":
        return call(fmu.fmu.fmi2DoStep, component, t, h, 1)
    flags = [c_bool() for _ in range(3)]
    last = c_double()
    return call(fmu.fmu.fmi3DoStep, component, t, h, True, *[byref(f) for f in flags], byref(last))


def still_usable(fmu: Fmu, initialized: bool) -> None:
    if not initialized:
        fmu.initialize()
    if fmu.interface == "CoSimulation":
        time = fmu.get("time")[0]
        assert do_step(fmu, time, 0.01) in (OK, WARNING)
    names = [v.name for v in fmu.md.modelVariables if v.type in ("Real", "Float64") and v.causality == "output"][:5]
    assert all(math.isfinite(v) for v in fmu.get(*names))


def run(case: Case) -> None:
    """Runs `case` on a fresh instance and checks everything it states."""
    fmu = Fmu(case.version, case.interface, case.model)
    if case.phase == "initialized":
        fmu.initialize()
    before = len(fmu.messages)
    status = case.action(fmu)
    assert status == case.status, f"returned {status}, expected {case.status}"
    logged = " | ".join(m for (s, _, m) in fmu.messages[before:] if s >= WARNING)
    if case.status != OK and case.words is not NO_LOG:
        assert logged, "nothing was logged"
        for word in case.words:
            assert word in logged, f"{word!r} not in: {logged}"
    if case.repair is not None:
        case.repair(fmu)
    if case.usable:
        still_usable(fmu, initialized=case.phase == "initialized" or case.repair is not None)
    fmu.free()
