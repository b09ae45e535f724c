"""The closed loop as an fmpy container FMU, generated from the wiring (`build`), run by fmpy's
container runtime. Command line: `python -m quadfmu.cli.container`.
"""

from __future__ import annotations

import pathlib
import tempfile

from fmpy import read_model_description
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Configuration, Connection
from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown

from quadfmu import DIST, fmu_path
from quadfmu.sim.parameters import ParameterError
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.ssp import DEFAULT_SCENARIO
from quadfmu.sim.wiring import load, start_values, wiring_for

OUT = DIST / "fmi3" / "PersonFollowingContainer.fmu"
# by model: every instance of it exposes "<instance>.<variable>"
OUTPUTS = {"Quadrotor": ["x", "y", "z", "roll", "pitch", "yaw"], "PersonTarget": ["x", "y"],
           "ProximitySensors": ["clearance"]}
TOKEN = "{6d7c1c55-quadfmu-container-person-following}"


def _variable(name: str, source: ModelVariable, causality: str, start=None) -> ModelVariable:
    v = ModelVariable(name=name, type=source.type, causality=causality,
                      variability="fixed" if causality == "parameter" else source.variability,
                      description=source.description)
    v.unit = source.unit
    if causality == "parameter":
        v.initial = "exact"
        v.start = str(start)
    return v


def configuration(scenario=DEFAULT_SCENARIO, stop: float = 36.0, wiring_file=None) -> Configuration:
    """The container's configuration for the wiring (None: the scenario's closed loop,
    `wiring.wiring_for`)."""
    wiring_file = wiring_file or wiring_for(Scenario.of(scenario).settings.get("FollowController", {}))
    wiring = load(wiring_file)
    components, variables, outputs_of = {}, {}, {}
    for unit in wiring.units:
        path = fmu_path(unit.model, "fmi3")
        md = read_model_description(str(path))
        components[unit.name] = Component(name=unit.name, filename=path, modelDescription=md)
        variables[unit.name] = {v.name: v for v in md.modelVariables}
        outputs_of[unit.name] = OUTPUTS.get(unit.model, [])
    md = ModelDescription(fmiVersion="3.0", modelName="PersonFollowingContainer", instantiationToken=TOKEN,
                          description="The four quadfmu FMUs wired by wiring/person_following.json in fmpy's container",
                          generationTool="quadfmu.sim.container (fmpy.container_fmu)")
    md.coSimulation = CoSimulation(modelIdentifier="container_fmu")
    md.coSimulation.fixedInternalStepSize = wiring.step
    md.defaultExperiment = DefaultExperiment(startTime="0.0", stopTime=str(stop), stepSize=str(wiring.step))
    mappings = {}
    for name, values in start_values(wiring, Scenario.of(scenario).start_values()).items():
        for variable, value in values.items():
            if isinstance(value, str):
                # the container runtime has no String variables: the FMU's own start value is used
                if value != variables[name][variable].start:
                    raise ParameterError(f"fmpy's container runtime cannot set the String {name}.{variable} = "
                                         f"{value!r} (the FMU's start value {variables[name][variable].start!r} is used)")
                continue
            label = f"{name}.{variable}_start" if variable in outputs_of[name] else f"{name}.{variable}"
            container_variable = _variable(label, variables[name][variable], "parameter", value)
            mappings[container_variable] = [(components[name], variables[name][variable])]
    for name in (u.name for model in OUTPUTS for u in wiring.units if u.model == model):
        for variable in outputs_of[name]:
            container_variable = _variable(f"{name}.{variable}", variables[name][variable], "output")
            mappings[container_variable] = [(components[name], variables[name][variable])]
    # the runtime keeps value reference 0 for the time and numbers the mapped variables from 1
    time = ModelVariable(name="time", type="Float64", causality="independent", variability="continuous",
                         description="Simulation time")
    time.unit = "s"
    md.modelVariables = [time, *mappings]
    outputs = [v for v in mappings if v.causality == "output"]
    md.outputs = [Unknown(variable=v) for v in outputs]
    md.initialUnknowns = [Unknown(variable=v) for v in outputs]
    units = {}
    for component in components.values():
        units.update({u.name: u for u in component.modelDescription.unitDefinitions})
    md.unitDefinitions = [units[u] for u in sorted({v.unit for v in md.modelVariables if v.unit})]
    connections = [Connection(startElement=components[c.source], startConnectors=[variables[c.source][c.output]],
                              endElement=components[c.target], endConnectors=[variables[c.target][c.input]])
                   for c in wiring.connections]
    return Configuration(parallelDoStep=False, modelDescription=md, components=[components[n] for n in wiring.order],
                         connections=connections, variableMappings=mappings)


def build(out: pathlib.Path = OUT, scenario=DEFAULT_SCENARIO, wiring_file=None) -> pathlib.Path:
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.exists():
        out.unlink()
    with tempfile.TemporaryDirectory() as work:
        create_container_fmu(configuration(scenario, wiring_file=wiring_file), pathlib.Path(work), out)
    return out
