"""Exact linear models straight from any Model Exchange FMU (FMI 2 or 3), as python-control
`StateSpace` objects with state, input and output names.

    sys = linearize("dist/fmi3/Quadrotor.fmu", {"z": 1.5, "rotor_speed_1": 538.0, ...})

The operating point sets start values (states, inputs, parameters; Booleans and Strings too).
A, B, C and D are built column by column from `fmi*GetDirectionalDerivative` when the FMU
declares it (FMI 3's `providesDirectionalDerivatives` is read from the XML: fmpy 0.3.32 misreads
it). Otherwise the columns come from central finite differences, each perturbation undone by
restoring the FMU state (get/set FMU state), and `sys.method` says so.
"""

from __future__ import annotations

import pathlib
import tempfile
import zipfile
from dataclasses import dataclass

import control
import numpy as np
from fmpy import extract, read_model_description
from lxml import etree

from quadfmu.sim.values import set_values


@dataclass
class Interface:
    """What one ME FMU offers for linearization, read from its modelDescription.xml."""

    path: pathlib.Path
    version: str  # "fmi2" or "fmi3"
    provides_directional_derivatives: bool
    can_get_and_set_state: bool


def interface(path) -> Interface:
    path = pathlib.Path(path)
    root = etree.fromstring(zipfile.ZipFile(path).read("modelDescription.xml"))
    me = root.find("ModelExchange")
    if me is None:
        raise ValueError(f"{path.name} has no Model Exchange interface")
    version = "fmi3" if root.get("fmiVersion", "").startswith("3") else "fmi2"
    flag = "providesDirectionalDerivatives" if version == "fmi3" else "providesDirectionalDerivative"
    return Interface(path, version, me.get(flag) == "true",
                     me.get("canGetAndSetFMUState" if version == "fmi3" else "canGetAndSetFMUstate") == "true")


class MEInstance:
    """One Model Exchange instance at an operating point, in continuous-time mode."""

    def __init__(self, path, operating_point: dict, name: str = "linearize"):
        from fmpy.fmi2 import FMU2Model
        from fmpy.fmi3 import FMU3Model

        self.info = interface(path)
        self.md = read_model_description(str(path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self._dir = tempfile.mkdtemp(prefix="quadfmu-lin-")
        kwargs = dict(guid=self.md.guid, unzipDirectory=extract(str(path), self._dir),
                      modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName=name)
        self.fmi3 = self.info.version == "fmi3"
        self.fmu = (FMU3Model if self.fmi3 else FMU2Model)(**kwargs)
        self.fmu.instantiate()
        self.states = [d.variable.derivative for d in self.md.derivatives]
        self.derivatives = [d.variable for d in self.md.derivatives]
        state_names = [s.name for s in self.states]
        # continuous states are set after initialization (local ones may not be set before it)
        self.set({k: v for k, v in operating_point.items() if k not in state_names})
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.update_discrete()
        self.fmu.enterContinuousTimeMode()
        if any(k in state_names for k in operating_point):
            x = self.continuous_states()
            for k, v in operating_point.items():
                if k in state_names:
                    x[state_names.index(k)] = float(v)
            self.set_continuous_states(x)

    def update_discrete(self):
        if self.fmi3:
            self.fmu.updateDiscreteStates()
        else:
            self.fmu.newDiscreteStates()

    def vrs(self, names):
        return [self.variables[n].valueReference for n in names]

    def set(self, values: dict):
        """Sets values of any type by name."""
        set_values(self.fmu, self.variables, self.fmi3, values)

    def set_reals(self, names, values):
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(self.vrs(names), list(values))

    def get(self, names) -> np.ndarray:
        return np.array((self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)(self.vrs(names)))

    def continuous_states(self) -> np.ndarray:
        return self.get([s.name for s in self.states])

    def set_continuous_states(self, x) -> None:
        from ctypes import c_double

        buf = (c_double * len(x))(*x)
        self.fmu.setContinuousStates(buf, len(x))

    def state_derivatives(self) -> np.ndarray:
        return self.get([d.name for d in self.derivatives])

    def directional(self, unknowns, knowns, seed) -> np.ndarray:
        return np.array(self.fmu.getDirectionalDerivative(self.vrs(unknowns), self.vrs(knowns), list(seed)))

    def get_state(self):
        return self.fmu.getFMUState() if self.fmi3 else self.fmu.getFMUstate()

    def set_state(self, state):
        (self.fmu.setFMUState if self.fmi3 else self.fmu.setFMUstate)(state)

    def free_state(self, state):
        (self.fmu.freeFMUState if self.fmi3 else self.fmu.freeFMUstate)(state)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _names(md, causality):
    return [v.name for v in md.modelVariables if v.causality == causality and v.type in ("Real", "Float64")]


def jacobian_directional(inst: MEInstance, unknowns, knowns) -> np.ndarray:
    """d unknowns / d knowns, one directional derivative per column."""
    J = np.zeros((len(unknowns), len(knowns)))
    for j in range(len(knowns)):
        seed = np.zeros(len(knowns))
        seed[j] = 1.0
        J[:, j] = inst.directional(unknowns, knowns, seed)
    return J


def jacobian_central(inst: MEInstance, unknowns, knowns, relative_step: float = 1e-6) -> np.ndarray:
    """d unknowns / d knowns by central differences; every perturbation is undone by restoring
    the FMU state saved before it, so the instance ends where it started."""
    state_names = [s.name for s in inst.states]
    J = np.zeros((len(unknowns), len(knowns)))
    saved = inst.get_state()
    base = inst.get(list(knowns))
    for j, name in enumerate(knowns):
        h = relative_step * max(1.0, abs(base[j]))
        columns = []
        for sign in (1.0, -1.0):
            inst.set_state(saved)
            if name in state_names:
                x = inst.continuous_states()
                x[state_names.index(name)] = base[j] + sign * h
                inst.set_continuous_states(x)
            else:
                inst.set_reals([name], [base[j] + sign * h])
            columns.append(inst.get(list(unknowns)))
        J[:, j] = (columns[0] - columns[1]) / (2 * h)
    inst.set_state(saved)
    inst.free_state(saved)
    return J


def linearize(path, operating_point: dict | None = None, inputs: list[str] | None = None,
              outputs: list[str] | None = None, method: str = "auto") -> control.StateSpace:
    """The linear model dx = A dx + B du, dy = C dx + D du of the ME FMU at `path` at the
    operating point; `inputs`/`outputs` default to every Real input/output. `method` is "auto"
    (directional derivatives when provided, else central differences), "directional" or
    "central". The result carries `method`, `x0`, `u0`, `y0` and `xdot0` (the derivatives at the
    point: zero at a trim point)."""
    path = pathlib.Path(path)
    inst = MEInstance(path, operating_point or {})
    try:
        inputs = inputs or _names(inst.md, "input")
        outputs = outputs or _names(inst.md, "output")
        states = [s.name for s in inst.states]
        derivatives = [d.name for d in inst.derivatives]
        if method == "auto":
            method = "directional" if inst.info.provides_directional_derivatives else "central"
        if method == "central" and not inst.info.can_get_and_set_state:
            raise ValueError(f"{path.name} provides neither directional derivatives nor FMU state get/set")
        jac = jacobian_directional if method == "directional" else jacobian_central
        unknowns = derivatives + outputs
        J = jac(inst, unknowns, states + inputs)
        n = len(states)
        A, B, C, D = J[:n, :n], J[:n, n:], J[n:, :n], J[n:, n:]
        sys = control.ss(A, B, C, D, states=states, inputs=inputs, outputs=outputs, name=inst.md.modelName)
        sys.method = method
        sys.x0, sys.u0, sys.y0 = inst.get(states), inst.get(inputs), inst.get(outputs)
        sys.xdot0 = inst.get(derivatives)
        return sys
    finally:
        inst.close()
