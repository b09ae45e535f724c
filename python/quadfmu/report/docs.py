"""docs/fmus/<Model>.md, each FMU's interface table, rendered from modelDescription/fmi3/*.xml,
and the check that they are current. Command line: `python -m quadfmu.cli.docs`.
"""

from __future__ import annotations


from quadfmu import ROOT
from quadfmu.sim.model_description import root as description

ORDER = {"parameter": 0, "input": 1, "output": 2}


def interface_table(model: str) -> str:
    root = description(model)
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


FOLDER = ROOT / "docs" / "fmus"

HEADER = """# {model}: interface

Generated from `modelDescription/fmi3/{model}.xml` by `python -m quadfmu.cli.docs` (the test command
checks it is current). Local variables (states, the controller's obstacle memory and trail) are
in the modelDescription file, not here. Any parameter can be set from the command line with
`--set NAME=VALUE` (README, "Recipes").
"""


def render() -> dict[str, str]:
    """File name -> text, one per FMU."""
    return {f"{m}.md": HEADER.format(model=m) + "\n" + interface_table(m) + "\n" for m in models()}


def stale() -> list[str]:
    """The files of docs/fmus/ that differ from a fresh render, are missing, or are extra."""
    fresh = render()
    present = {p.name for p in FOLDER.glob("*.md")} if FOLDER.is_dir() else set()
    wrong = [n for n, text in fresh.items() if n not in present or (FOLDER / n).read_text() != text]
    return sorted(wrong + list(present - set(fresh)))
