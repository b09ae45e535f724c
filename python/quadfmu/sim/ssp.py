"""The SSP package of the closed loop, generated from the wiring (`build`), and its run through
fmpy's SSP master (`simulate`). Command line: `python -m quadfmu.cli.ssp`.
"""

from __future__ import annotations

import pathlib
import zipfile
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

from quadfmu import DIST, fmu_path
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.wiring import WIRING_FILE, load, start_values, wiring_for

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
DEFAULT_SCENARIO = Scenario()
SSV_RESOURCE = "resources/PersonFollowing.ssv"


def _ssp_type(value) -> str:
    if isinstance(value, bool):
        return "Boolean"
    if isinstance(value, int):
        return "Integer"
    if isinstance(value, float):
        return "Real"
    return "String"


def _literal(value) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else repr(value) if isinstance(value, float) else str(value)


def system_structure(scenario=DEFAULT_SCENARIO, stop: float = 36.0, wiring_file=None) -> tuple[str, str]:
    """The SystemStructure.ssd and the .ssv texts: one component per unit of the wiring (None:
    the scenario's closed loop, `wiring.wiring_for`), named as the unit, its source the unit's
    model's FMU."""
    wiring_file = wiring_file or wiring_for(Scenario.of(scenario).settings.get("FollowController", {}))
    wiring = load(wiring_file)
    starts = start_values(wiring, Scenario.of(scenario).start_values())
    used: dict[str, dict[str, str]] = {name: {} for name in wiring.order}
    for name, values in starts.items():
        for variable in values:
            used[name][variable] = "parameter"
    for c in wiring.connections:
        used[c.source][c.output] = "output"
        used[c.target][c.input] = "input"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD}" xmlns:ssc="{SSC}" version="1.0" name="PersonFollowing">',
             '  <ssd:System name="PersonFollowing">',
             f'    <ssd:ParameterBindings><ssd:ParameterBinding source="{SSV_RESOURCE}"/></ssd:ParameterBindings>',
             '    <ssd:Elements>']
    for unit in wiring.units:
        name = unit.name
        md = read_model_description(str(fmu_path(unit.model, "fmi2")))
        types = {v.name: v.type for v in md.modelVariables}
        lines.append(f'      <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary" source="resources/{unit.model}.fmu">')
        lines.append("        <ssd:Connectors>")
        for variable, kind in used[name].items():
            lines.append(f"          <ssd:Connector name={quoteattr(variable)} kind=\"{kind}\"><ssc:{types[variable]}/></ssd:Connector>")
        lines.append("        </ssd:Connectors>")
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for c in wiring.connections:
        lines.append(f'      <ssd:Connection startElement="{c.source}" startConnector="{c.output}" endElement="{c.target}" endConnector="{c.input}"/>')
    lines += ["    </ssd:Connections>", "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop}"/>', "</ssd:SystemStructureDescription>", ""]
    parameters = [
        f'    <ssv:Parameter name={quoteattr(f"{name}.{variable}")}><ssv:{_ssp_type(value)} value={quoteattr(_literal(value))}/></ssv:Parameter>'
        for name, values in starts.items() for variable, value in values.items()]
    ssv = "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssv:ParameterSet xmlns:ssv="{SSV}" version="1.0" name="PersonFollowing">',
        "  <ssv:Parameters>", *parameters, "  </ssv:Parameters>",
        "</ssv:ParameterSet>", ""])
    return "\n".join(lines), ssv


def build(out: pathlib.Path = DIST / "PersonFollowing.ssp", scenario=DEFAULT_SCENARIO, wiring_file=None) -> pathlib.Path:
    wiring_file = wiring_file or wiring_for(Scenario.of(scenario).settings.get("FollowController", {}))
    ssd, ssv = system_structure(scenario, wiring_file=wiring_file)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.writestr(SSV_RESOURCE, ssv)
        for model in dict.fromkeys(u.model for u in load(wiring_file).units):
            z.write(fmu_path(model, "fmi2"), f"resources/{model}.fmu")
    return out


def simulate(path: pathlib.Path = DIST / "PersonFollowing.ssp", stop: float = 30.0, wiring_file=WIRING_FILE):
    """Runs the package through fmpy's SSP master with the package's own parameter set.

    fmpy's master can set Real, Integer and Boolean values but not Strings, so the String
    parameters (the scene) are left to the FMUs' start values; this checks that those agree with
    the package instead of running a different scene silently."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv

    parameters = read_ssv(str(path), resource=SSV_RESOURCE)
    wiring = load(wiring_file)
    strings = [p for p in parameters.parameters if p.type == "String"]
    parameters.parameters = [p for p in parameters.parameters if p.type != "String"]
    for p in strings:
        component, variable = p.name.split(".", 1)
        md = read_model_description(str(fmu_path(wiring.unit(component).model, "fmi2")))
        start = next(v.start for v in md.modelVariables if v.name == variable)
        if start != p.value:
            raise ValueError(f"fmpy's SSP master cannot set the String {p.name} = {p.value!r}; the FMU's start value is {start!r}")
    return simulate_ssp(str(path), stop_time=stop, step_size=wiring.step, parameter_set=parameters)
