"""A fixed-step co-simulation master over fmpy for the FMU instances of a wiring file (the four
FMUs of the closed loop by default, `wiring/person_following.json`; any other file, such as
`wiring/two_drones.json`, with `wiring=`).

Order and step: every `wiring.step` (2 ms, the controller's sample period) the master sets
each FMU's inputs in the wiring order PersonTarget, ProximitySensors, FollowController,
Quadrotor, reading the outputs it needs just before: the sensors get the plant's pose (a
function of its state), the controller gets the plant, the person and the fresh sensor
readings, and the plant gets the fresh rotor commands. Then all four FMUs step from t to t + h.
With several instances of a model the order is the wiring's unit order.
This is Gauss-Seidel through the direct-feedthrough chain sensors -> controller -> plant
input at the same instant: a sampled controller with a zero-order hold and no extra delay.
Jacobi (everyone reads the previous step's outputs) would add a step of delay per link.
"""

from __future__ import annotations

import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from quadfmu import fmu_path
from quadfmu.sim.progress import Progress
from quadfmu.sim.roles import loops
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.values import set_values
from quadfmu.sim.wiring import Wiring, check, check_rotor_layouts, load, start_values, wiring_for

RECORD = {  # by part of the loop (quadfmu.sim.roles): every unit playing it is recorded as "<instance>.<variable>"
    # (for the plant, the variables its model has: the TiltingQuadrotor has no "thrust")
    "plant": ["x", "y", "z", "vx", "vy", "roll", "pitch", "yaw", "thrust",
              "rotor_speed_1", "rotor_speed_2", "rotor_speed_3", "rotor_speed_4"],
    "person": ["x", "y", "yaw", "speed", "arrived"],
    "sensors": ["clearance", "d_min"],
    "controller": None,  # every output its modelDescription lists, in that order
}


class Unit:
    """One FMU instance with typed value references: instance `name` of `model` (by default
    the FMU named like the instance)."""

    def __init__(self, name: str, version: str, directory: str, path=None, model: str | None = None):
        self.model = model or name
        path = path or fmu_path(self.model, version)
        self.md = read_model_description(str(path))
        self.version = version
        self.var = {v.name: v for v in self.md.modelVariables}
        cls = FMU2Slave if version == "fmi2" else FMU3Slave
        self.fmu = cls(guid=self.md.guid, unzipDirectory=extract(str(path), directory),
                       modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def vrs(self, names):
        return [self.var[n].valueReference for n in names]

    def is_bool(self, name):
        return self.var[name].type == "Boolean"

    def get_reals(self, vrs):
        return (self.fmu.getReal if self.version == "fmi2" else self.fmu.getFloat64)(vrs)

    def set_reals(self, vrs, values):
        (self.fmu.setReal if self.version == "fmi2" else self.fmu.setFloat64)(vrs, values)

    def outputs(self) -> list[str]:
        """Every output the modelDescription lists, in its order."""
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    def set_start(self, values: dict):
        set_values(self.fmu, self.var, self.version == "fmi3", values)


class CoSimulation:
    """The FMU instances of a wiring file (`wiring/person_following.json` unless told),
    stepped by a fixed-step master."""

    def __init__(self, scenario, version: str = "fmi3", fmus: dict | None = None, wiring=None,
                 extra: dict[str, list[str]] | None = None):
        """`scenario`: a Scenario or its dict form; `fmus` may name other .fmu files for some
        units (the fmpy floor benchmark); `wiring`: a wiring file or a loaded Wiring (None: the
        scenario's closed loop, `wiring.wiring_for` its FollowController settings); `extra`:
        more variables to record, unit -> names (after RECORD's). Each unit starts from its
        model's start values in the scenario and its own literal bindings and offsets
        (`wiring.start_values`)."""
        self.scenario = Scenario.of(scenario)
        self.extra = dict(extra or {})
        if wiring is None:
            wiring = wiring_for(self.scenario.settings.get("FollowController", {}))
        self.wiring = wiring if isinstance(wiring, Wiring) else load(wiring)
        self.step = self.wiring.step
        self.directory = tempfile.mkdtemp(prefix="quadfmu-cosim-")
        # checks the scene and the start before any FMU loads
        starts = start_values(self.wiring, self.scenario.start_values())
        fmus = fmus or {}
        self.units = {u.name: Unit(u.name, version, f"{self.directory}/{u.name}", fmus.get(u.name), u.model)
                      for u in self.wiring.units}
        check(self.wiring, {name: unit.var for name, unit in self.units.items()})
        check_rotor_layouts(self.wiring, {name: unit.var for name, unit in self.units.items()}, starts)
        for name, unit in self.units.items():
            unit.set_start(starts.get(name, {}))
            if version == "fmi2":
                unit.fmu.setupExperiment(startTime=0.0)
                unit.fmu.enterInitializationMode()
            else:
                unit.fmu.enterInitializationMode(startTime=0.0)
        # exchange once inside initialization so every FMU starts from consistent inputs
        self._exchange()
        for unit in self.units.values():
            unit.fmu.exitInitializationMode()
        self.time = 0.0
        self._exchange()  # the person's plan exists only after initialization

    def _exchange(self):
        """Steps 1-4 of the module docstring at the current time."""
        for target in self.wiring.order:
            links = self.wiring.into(target)
            if not links:
                continue
            dst = self.units[target]
            by_source: dict[str, list] = {}
            for c in links:
                by_source.setdefault(c.source, []).append(c)
            for source, cs in by_source.items():
                src = self.units[source]
                reals = [c for c in cs if not src.is_bool(c.output)]
                bools = [c for c in cs if src.is_bool(c.output)]
                if reals:
                    dst.set_reals(dst.vrs([c.input for c in reals]), src.get_reals(src.vrs([c.output for c in reals])))
                if bools:
                    dst.fmu.setBoolean(dst.vrs([c.input for c in bools]), src.fmu.getBoolean(src.vrs([c.output for c in bools])))

    def record_row(self) -> list[float]:
        row = [self.time]
        for name, names in self._recorded():
            unit = self.units[name]
            reals = [n for n in names if not unit.is_bool(n)]
            bools = [n for n in names if unit.is_bool(n)]
            values = dict(zip(reals, unit.get_reals(unit.vrs(reals))))
            values.update(zip(bools, (float(b) for b in unit.fmu.getBoolean(unit.vrs(bools))) if bools else []))
            row.extend(values[n] for n in names)
        return row

    def _recorded(self) -> list[tuple[str, list[str]]]:
        """(instance, variables) in RECORD's part order, each part's instances in unit order."""
        found = loops(self.wiring)
        recorded = []
        for part, names in RECORD.items():
            playing = {getattr(loop, part).name for loop in found if getattr(loop, part) is not None}
            for u in self.wiring.units:
                if u.name in playing:
                    unit = self.units[u.name]
                    kept = [n for n in names if n in unit.var] if names and part == "plant" else names
                    recorded.append((u.name, kept or unit.outputs()))
        return recorded + list(self.extra.items())

    def columns(self) -> list[str]:
        return ["time"] + [f"{unit}.{n}" for unit, names in self._recorded() for n in names]

    def set_inputs(self, values: dict[str, dict[str, float]]) -> None:
        """Sets Real inputs that no connection drives, unit -> {input: value}."""
        for name, inputs in values.items():
            unit = self.units[name]
            unit.set_reals(unit.vrs(list(inputs)), list(inputs.values()))

    def run(self, stop: float, every: int = 5, progress: bool = True, inputs=None, until=None) -> np.ndarray:
        """Runs to `stop`, recording every `every` steps; returns a structured array.
        `inputs(self)`, if given, returns unconnected inputs to set (`set_inputs`) after each
        exchange, before the step (a time-varying disturbance); `until(self)`, checked at each
        recorded row, ends the run early when true."""
        n = int(round(stop / self.step))
        rows = [self.record_row()]
        bar = Progress("co-simulation", n) if progress else None
        for k in range(n):
            self._exchange()
            if inputs is not None:
                self.set_inputs(inputs(self))
            for unit in self.units.values():
                unit.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=self.step)
            self.time = (k + 1) * self.step
            if (k + 1) % every == 0:
                self._exchange()
                rows.append(self.record_row())
                if until is not None and until(self):
                    break
            if bar is not None and (k % max(1, n // 50) == 0 or k + 1 == n):
                bar.update(k + 1, f"t = {self.time:6.2f} s")
        return np.array([tuple(r) for r in rows], dtype=[(c, float) for c in self.columns()])

    def close(self):
        for unit in self.units.values():
            unit.fmu.terminate()
            unit.fmu.freeInstance()
