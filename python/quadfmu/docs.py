"""Generates docs/interfaces.md, every FMU's interface table (parameters, inputs, outputs), from
the checked-in modelDescription.xml files.

    python -m quadfmu.docs            # rewrite docs/interfaces.md
    python -m quadfmu.docs --check    # exit 1 if docs/interfaces.md is stale
"""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET

from . import ROOT

ORDER = {"parameter": 0, "input": 1, "output": 2}


def interface_table(model: str) -> str:
    root = ET.parse(ROOT / "modelDescription" / "fmi3" / f"{model}.xml").getroot()
    interfaces = [tag for tag in ("ModelExchange", "CoSimulation") if root.find(tag) is not None]
    rows = []
    for v in root.find("ModelVariables"):
        causality = v.get("causality")
        if causality not in ORDER:
            continue
        start = v.get("start", "")
        if v.tag == "Float64" and start:
            start = f"{float(start):.6g}"
        rows.append((ORDER[causality], causality, v.get("name"), v.tag, v.get("unit", ""), start, v.get("description", "")))
    rows.sort(key=lambda r: r[0])
    lines = [
        f"**{model}** ({', '.join(interfaces)}; FMI 2.0 and 3.0): {root.get('description')}",
        "",
        "| causality | name | type | unit | start | description |",
        "|---|---|---|---|---|---|",
    ]
    lines += [f"| {c} | `{n}` | {t} | {u} | {s} | {d} |" for _, c, n, t, u, s, d in rows]
    return "\n".join(lines)


def models() -> list[str]:
    return sorted(p.stem for p in (ROOT / "modelDescription" / "fmi3").glob("*.xml"))


HEADER = """# FMU interfaces

Generated from `modelDescription/fmi3/*.xml` by `python -m quadfmu.docs` (the test command
checks it is current). Local variables (states, the controller's obstacle memory and trail) are
in the modelDescription files, not here.
"""


def render() -> str:
    return HEADER + "\n" + "\n\n".join(interface_table(m) for m in models()) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args(argv)
    path = ROOT / "docs" / "interfaces.md"
    fresh = render()
    if args.check:
        if not path.is_file() or path.read_text() != fresh:
            print("docs/interfaces.md is stale: run python -m quadfmu.docs", file=sys.stderr)
            return 1
        return 0
    path.write_text(fresh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
