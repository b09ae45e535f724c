"""The SSP package of the closed loop, generated from `wiring/person_following.json`:
`dist/PersonFollowing.ssp` holds SystemStructure.ssd (the four FMUs, their connectors and the
64 connections), the four FMI 2 FMUs in resources/, and a parameter-value file (the scene).

    python -m quadfmu.ssp [--out dist/PersonFollowing.ssp]
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import zipfile
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

from . import DIST, fmu_path
from .wiring import load

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"


def system_structure(scene: str = "forest-sparse", stop: float = 36.0) -> tuple[str, str]:
    """The SystemStructure.ssd and the .ssv texts."""
    wiring = load()
    used: dict[str, dict[str, str]] = {name: {} for name in wiring.order}
    for c in wiring.connections:
        used[c.source][c.output] = "output"
        used[c.target][c.input] = "input"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD}" xmlns:ssc="{SSC}" version="1.0" name="PersonFollowing">',
             '  <ssd:System name="PersonFollowing">', '    <ssd:Elements>']
    for name in wiring.order:
        md = read_model_description(str(fmu_path(name, "fmi2")))
        types = {v.name: v.type for v in md.modelVariables}
        lines.append(f'      <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary" source="resources/{name}.fmu">')
        lines.append("        <ssd:Connectors>")
        for variable, kind in used[name].items():
            lines.append(f"          <ssd:Connector name={quoteattr(variable)} kind=\"{kind}\"><ssc:{types[variable]}/></ssd:Connector>")
        lines.append("        </ssd:Connectors>")
        if name in ("ProximitySensors", "PersonTarget"):
            lines.append('        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/PersonFollowing.ssv"/></ssd:ParameterBindings>')
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for c in wiring.connections:
        lines.append(f'      <ssd:Connection startElement="{c.source}" startConnector="{c.output}" endElement="{c.target}" endConnector="{c.input}"/>')
    lines += ["    </ssd:Connections>", "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop}"/>', "</ssd:SystemStructureDescription>", ""]
    ssv = "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssv:ParameterSet xmlns:ssv="{SSV}" version="1.0" name="PersonFollowing">',
        "  <ssv:Parameters>",
        f'    <ssv:Parameter name="scene"><ssv:String value={quoteattr(scene)}/></ssv:Parameter>',
        "  </ssv:Parameters>",
        "</ssv:ParameterSet>", ""])
    return "\n".join(lines), ssv


def build(out: pathlib.Path = DIST / "PersonFollowing.ssp") -> pathlib.Path:
    ssd, ssv = system_structure()
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.writestr("resources/PersonFollowing.ssv", ssv)
        for name in load().order:
            z.write(fmu_path(name, "fmi2"), f"resources/{name}.fmu")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(DIST / "PersonFollowing.ssp"))
    args = parser.parse_args(argv)
    print("wrote", build(pathlib.Path(args.out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
