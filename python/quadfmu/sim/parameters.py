"""Every FMU's parameters, read from the checked-in `modelDescription/fmi3/*.xml`: their types,
start values and ranges, and the parsing of ``NAME=VALUE`` settings against them (``--set``)."""

from __future__ import annotations

import difflib
import functools
import math
from dataclasses import dataclass

from quadfmu.sim.model_description import root

TYPES = {"Float64": float, "Int32": int, "Boolean": bool, "String": str}


class ParameterError(ValueError):
    """A --set that names no parameter, an ambiguous one, or a value it cannot take."""


@dataclass(frozen=True)
class Parameter:
    component: str
    name: str
    kind: str  # Float64, Int32, Boolean or String
    start: object
    unit: str
    low: float
    high: float
    description: str

    def parse(self, text: str):
        """The typed value of `text`, checked against the declared range."""
        label = f"{self.component}.{self.name}"
        if self.kind == "Boolean":
            lowered = text.strip().lower()
            if lowered not in ("true", "false", "1", "0"):
                raise ParameterError(f"{label} is a Boolean: give true or false, not {text!r}")
            return lowered in ("true", "1")
        if self.kind == "String":
            return text
        try:
            value = int(text) if self.kind == "Int32" else float(text)
        except ValueError:
            raise ParameterError(f"{label} is {'an integer' if self.kind == 'Int32' else 'a number'} "
                                 f"[{self.unit or '1'}], not {text!r}") from None
        if not (math.isfinite(value) and self.low <= value <= self.high):
            raise ParameterError(f"{label} = {text} is outside its range [{self.low:g}, {self.high:g}] {self.unit}")
        return value


def _typed(kind: str, text: str | None):
    if text is None:
        return None
    if kind == "Boolean":
        return text == "true"
    return TYPES[kind](text)


@functools.cache
def parameters(model: str) -> dict[str, Parameter]:
    """The parameters of `model` (a modelIdentifier), by name."""
    table = {}
    for v in root(model).find("ModelVariables"):
        if v.get("causality") != "parameter" or v.tag not in TYPES:
            continue
        start = v.find("Start").get("value") if v.tag == "String" else v.get("start")
        table[v.get("name")] = Parameter(model, v.get("name"), v.tag, _typed(v.tag, start), v.get("unit", ""),
                                         float(v.get("min", "-inf")), float(v.get("max", "inf")), v.get("description", ""))
    return table


def resolve(tables: dict[str, dict[str, Parameter]], name: str) -> Parameter:
    """The parameter `name` ('follow_dist' or 'FollowController.follow_dist') in `tables`
    (component -> its settable parameters)."""
    components = list(tables)
    if "." in name:
        component, _, short = name.partition(".")
        if component not in tables:
            raise ParameterError(f"{name}: no component {component!r}; the components are {', '.join(components)}")
        if short not in tables[component]:
            close = difflib.get_close_matches(short, list(tables[component]), n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ParameterError(f"{component} has no parameter {short!r} here{hint}")
        return tables[component][short]
    owners = [c for c in components if name in tables[c]]
    if len(owners) == 1:
        return tables[owners[0]][name]
    if owners:
        raise ParameterError(f"{name} is a parameter of {' and '.join(owners)}: write "
                             f"{' or '.join(f'{c}.{name}' for c in owners)}")
    every = sorted({n for c in components for n in tables[c]})
    close = difflib.get_close_matches(name, every, n=3)
    hint = f" (did you mean {', '.join(close)}?)" if close else ""
    raise ParameterError(f"no parameter {name!r} in {', '.join(components)}{hint}")


def parse_settings(items: list[str], tables: dict[str, dict[str, Parameter]]) -> dict[str, dict]:
    """``NAME=VALUE`` strings as typed start values per component."""
    settings: dict[str, dict] = {}
    for item in items:
        name, equals, text = item.partition("=")
        if not equals or not name:
            raise ParameterError(f"--set {item!r}: write NAME=VALUE, e.g. follow_dist=2.0")
        if name.rpartition(".")[2] == "scene":
            raise ParameterError("the scene is chosen with --scene, not --set")
        p = resolve(tables, name.strip())
        settings.setdefault(p.component, {})[p.name] = p.parse(text.strip())
    return settings
