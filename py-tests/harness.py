"""A uniform, low-level driver over fmpy's FMU2*/FMU3* classes for the tests.

It talks to the real shared library inside the built .fmu, records every log message, and
hides the small API differences between FMI 2 and FMI 3 so one test covers both.
"""

from __future__ import annotations

import csv
import functools
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import zipfile
from ctypes import byref

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3LogMessageCallback
from fmpy.logging import addLoggerProxy
from quadfmu import fmu_path

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
MANIFEST = DIST / "manifest.json"
#: rust-fmi's fmi-sim 0.7.0, the second importer (installed into .tools/ by scripts/setup-test-tools.sh)
FMI_SIM = pathlib.Path(os.environ.get("QUADFMU_FMI_SIM", ROOT / ".tools" / "bin" / "fmi-sim"))

_extracted: dict[pathlib.Path, str] = {}


@functools.cache
def manifest():
    """The entries of dist/manifest.json (fmu-build writes one per model of the Rust registry)."""
    from quadfmu.sim.manifest import load

    return tuple(load(MANIFEST))


def importable(version: str, model: str, directory: pathlib.Path) -> pathlib.Path:
    """The FMU as fmi-sim 0.7.0 can read it. Its FMI 3 parser rejects the `unit`, `displayUnit`
    and `nominal` attributes of Float64 variables (valid in FMI 3.0), so an FMI 3 FMU is run from
    a copy whose modelDescription.xml has those three attributes removed; the binaries and the
    instantiationToken are untouched."""
    path = fmu_path(model, version)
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
    """Runs fmi-sim on `fmu` through `interface` ("model-exchange" or "co-simulation"); its rows."""
    result = subprocess.run([str(FMI_SIM), "--model", str(fmu), "-o", str(out), interface, *options],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    with out.open() as f:
        return list(csv.DictReader(f))


def unzipped(path: pathlib.Path) -> str:
    """Extracts each FMU once per test process."""
    if path not in _extracted:
        _extracted[path] = extract(str(path), tempfile.mkdtemp(prefix="quadfmu-test-"))
    return _extracted[path]


def cleanup() -> None:
    for directory in _extracted.values():
        shutil.rmtree(directory, ignore_errors=True)
    _extracted.clear()


# fmpy's FMI 2 logger proxy is process-global (it keeps the last registered logger), so all
# FMI 2 instances share one callback struct that dispatches on the instance name.
_fmi2_sinks: dict[str, list] = {}
_fmi2_shared = None
_counter = 0


def _fmi2_log(env, instance, status, category, message):
    sink = _fmi2_sinks.get(instance.decode(errors="replace"))
    if sink is not None:
        sink.append((status, category.decode(), message.decode()))


def _fmi2_callbacks():
    global _fmi2_shared
    if _fmi2_shared is None:
        from ctypes import CDLL
        from ctypes.util import find_library

        libc = CDLL(find_library("c"))
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(_fmi2_log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)
        addLoggerProxy(byref(callbacks))
        _fmi2_shared = callbacks
    return _fmi2_shared


class Fmu:
    """One instance of one FMU through one interface."""

    def __init__(self, version: str, interface: str, model: str = "Quadrotor", name: str | None = None):
        global _counter
        _counter += 1
        self.instance_name = name or f"{model}-{interface}-{_counter}"
        self.version = version
        self.interface = interface
        self.path = fmu_path(model, version)
        self.md = read_model_description(str(self.path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        directory = unzipped(self.path)
        me = interface == "ModelExchange"
        identifier = (self.md.modelExchange if me else self.md.coSimulation).modelIdentifier
        kwargs = dict(guid=self.md.guid, unzipDirectory=directory, modelIdentifier=identifier, instanceName=self.instance_name)
        if version == "fmi2":
            self.fmu = (FMU2Model if me else FMU2Slave)(**kwargs)
            _fmi2_sinks[self.instance_name] = self.messages
            self.fmu.instantiate(callbacks=_fmi2_callbacks(), loggingOn=True)
        else:
            self.fmu = (FMU3Model if me else FMU3Slave)(**kwargs)

            def log3(env, status, category, message):
                self.messages.append((status, category.decode(), message.decode()))

            self._log3 = log3
            self.fmu.instantiate(loggingOn=True, logMessage=log3)
        self.nx = len(self.md.derivatives)

    # -- values ---------------------------------------------------------------
    def set(self, **values) -> None:
        texts = {k: v for k, v in values.items() if isinstance(v, str)}
        ints = {k: v for k, v in values.items() if isinstance(v, int) and not isinstance(v, bool)
                and self.types[k] in ("Integer", "Int32")}
        bools = {k: v for k, v in values.items() if isinstance(v, bool)}
        reals = {k: v for k, v in values.items() if k not in texts and k not in ints and k not in bools}
        if texts:
            self._set_strings(texts)
        if ints:
            refs, vals = [self.vr[k] for k in ints], list(ints.values())
            (self.fmu.setInteger if self.version == "fmi2" else self.fmu.setInt32)(refs, vals)
        if reals:
            refs, vals = [self.vr[k] for k in reals], [float(v) for v in reals.values()]
            (self.fmu.setReal if self.version == "fmi2" else self.fmu.setFloat64)(refs, vals)
        if bools:
            refs, vals = [self.vr[k] for k in bools], list(bools.values())
            self.fmu.setBoolean(refs, vals)

    def _set_strings(self, texts: dict) -> None:
        self.fmu.setString([self.vr[k] for k in texts], list(texts.values()))

    def get_bools(self, *names: str) -> list[bool]:
        return [bool(b) for b in self.fmu.getBoolean([self.vr[n] for n in names])]

    def get_ints(self, *names: str) -> list[int]:
        refs = [self.vr[n] for n in names]
        return list((self.fmu.getInteger if self.version == "fmi2" else self.fmu.getInt32)(refs))

    def get(self, *names: str) -> list[float]:
        refs = [self.vr[n] for n in names]
        return list((self.fmu.getReal if self.version == "fmi2" else self.fmu.getFloat64)(refs))

    # -- lifecycle --------------------------------------------------------------
    def enter_initialization(self, start: float = 0.0, stop: float | None = None) -> None:
        if self.version == "fmi2":
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)

    def initialize(self, start: float = 0.0, stop: float | None = None, **values) -> None:
        self.set(**values)
        self.enter_initialization(start, stop)
        self.fmu.exitInitializationMode()
        if self.interface == "ModelExchange":
            if self.version == "fmi2":
                self.fmu.newDiscreteStates()
            else:
                self.fmu.updateDiscreteStates()
            self.fmu.enterContinuousTimeMode()

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self) -> None:
        self.fmu.freeInstance()

    # -- Model Exchange ---------------------------------------------------------
    def states(self):
        import numpy as np
        from ctypes import c_double

        buf = (c_double * self.nx)()
        self.fmu.getContinuousStates(buf, self.nx)
        return np.array(buf[:])

    def set_states(self, x) -> None:
        from ctypes import c_double

        buf = (c_double * self.nx)(*x)
        self.fmu.setContinuousStates(buf, self.nx)

    def derivatives(self):
        import numpy as np
        from ctypes import c_double

        buf = (c_double * self.nx)()
        if self.version == "fmi2":
            self.fmu.getDerivatives(buf, self.nx)
        else:
            self.fmu.getContinuousStateDerivatives(buf, self.nx)
        return np.array(buf[:])

    # -- derivatives and states -------------------------------------------------
    def directional(self, unknowns: list[str], knowns: list[str], seed: list[float]) -> list[float]:
        u = [self.vr[n] for n in unknowns]
        k = [self.vr[n] for n in knowns]
        return list(self.fmu.getDirectionalDerivative(u, k, seed))

    def serialize(self) -> bytes:
        if self.version == "fmi2":
            state = self.fmu.getFMUstate()
            data = self.fmu.serializeFMUstate(state)
            self.fmu.freeFMUstate(state)
        else:
            state = self.fmu.getFMUState()
            data = self.fmu.serializeFMUState(state)
            self.fmu.freeFMUState(state)
        return bytes(data)

    def restore(self, data: bytes) -> None:
        if self.version == "fmi2":
            state = self.fmu.deSerializeFMUstate(data)
            self.fmu.setFMUstate(state)
            self.fmu.freeFMUstate(state)
        else:
            state = self.fmu.deserializeFMUState(data)
            self.fmu.setFMUState(state)
            self.fmu.freeFMUState(state)

    def errors(self) -> list[str]:
        return [m for (status, _, m) in self.messages if status >= 3]


def expect_error(fmu: Fmu, call, *words: str) -> str:
    """Runs `call`, requires it to return Error (3), and a new logged error naming `words`."""
    before = len(fmu.errors())
    try:
        call()
    except FMICallException as e:
        assert e.status == 3, f"{e.function} returned {e.status}, expected 3 (Error)"
    else:
        raise AssertionError("the call succeeded but should have returned Error")
    new = fmu.errors()[before:]
    assert new, "no error was logged"
    text = " | ".join(new)
    for w in words:
        assert w in text, f"{w!r} not in the logged error: {text}"
    return text
