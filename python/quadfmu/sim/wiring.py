"""The wiring files (`wiring/*.json`, format in docs/wiring-format.md): named units (FMU
instances), their parameter bindings and the connections, with `{i}` templates for N vehicles.
`wiring/person_following.json` is the one description the Python master, the SSP package, the
container FMU and PersonFollowing all use; `src/fmus/wiring.rs` reads the same files with the
same rules (the variables and their types are checked against the FMUs by `check`)."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

from quadfmu import ROOT

WIRING_FILE = ROOT / "wiring" / "person_following.json"
# the same loop with seed 004's DepthSections camera feeding FollowController's fuzzy-sections avoidance
FUZZY_WIRING_FILE = ROOT / "wiring" / "person_following_fuzzy.json"
MAX_VEHICLES = 64
PLACEHOLDER = "{i}"
_NAME = re.compile(r"[A-Za-z0-9_]+")
_FILE_FIELDS = {"description", "step", "vehicles", "units", "connections"}
_UNIT_FIELDS = {"name", "model", "parameters"}
_CONNECTION_FIELDS = {"from", "to", "variables"}


class WiringError(ValueError):
    """A wiring file that breaks a rule of docs/wiring-format.md."""


@dataclass(frozen=True)
class Connection:
    source: str
    output: str
    target: str
    input: str


@dataclass(frozen=True)
class Literal:
    value: object


@dataclass(frozen=True)
class Host:
    name: str


@dataclass(frozen=True)
class Offset:
    name: str
    add: float


@dataclass(frozen=True)
class Unit:
    name: str
    model: str
    parameters: dict = field(default_factory=dict)  # variable -> Literal | Host | Offset


@dataclass(frozen=True)
class Wiring:
    units: list[Unit]
    step: float
    connections: list[Connection]

    @property
    def order(self) -> list[str]:
        """The unit names in exchange order."""
        return [u.name for u in self.units]

    def unit(self, name: str) -> Unit:
        return next(u for u in self.units if u.name == name)

    def into(self, target: str) -> list[Connection]:
        return [c for c in self.connections if c.target == target]


def _fields(what: str, data, allowed: set, required: set):
    if not isinstance(data, dict):
        raise WiringError(f"wiring: {what} must be an object")
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise WiringError(f"wiring: {what}: unknown field `{unknown[0]}`")
    missing = sorted(required - set(data))
    if missing:
        raise WiringError(f"wiring: {what}: missing field `{missing[0]}`")


def _no_duplicate_keys(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise WiringError(f"wiring: {key} is given twice in one object")
        out[key] = value
    return out


def _name(what: str, name: str):
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise WiringError(f"wiring: {what} {name!r} is not a name (letters, digits and _ only, and {PLACEHOLDER} in a template)")


def _binding(at: str, value):
    if isinstance(value, str):
        return Host(value)
    if isinstance(value, (bool, int, float)):
        return Literal(value)
    if isinstance(value, dict) and set(value) == {"value"} and not isinstance(value["value"], (dict, list)):
        return Literal(value["value"])
    if isinstance(value, dict) and set(value) == {"from", "add"} and isinstance(value["from"], str) \
            and isinstance(value["add"], (int, float)) and not isinstance(value["add"], bool):
        return Offset(value["from"], float(value["add"]))
    raise WiringError(f"{at}: a binding is a host value's name, a literal, {{\"value\": ...}} or {{\"from\": ..., \"add\": ...}}")


def _vehicles(data, entry: str) -> range:
    if data.get("vehicles") is None:
        raise WiringError(f"wiring: {entry} is a {PLACEHOLDER} template, but the file gives no \"vehicles\" count")
    return range(1, data["vehicles"] + 1)


def _endpoint(text: str) -> tuple[str, str]:
    if not isinstance(text, str) or "." not in text:
        raise WiringError(f"wiring: {text!r} is not unit.variable (or give \"variables\" for a bundle between two units)")
    unit, variable = text.split(".", 1)
    return unit, variable


def parse(data: dict) -> Wiring:
    """The wiring of a parsed file: templates expanded, names and endpoints checked (the
    variables themselves by `check`, against the FMUs)."""
    _fields("the file", data, _FILE_FIELDS, _FILE_FIELDS - {"vehicles"})
    step = data["step"]
    if isinstance(step, bool) or not isinstance(step, (int, float)) or not step > 0 or step == float("inf"):
        raise WiringError(f"wiring: step = {step} must be positive")
    n = data.get("vehicles")
    if n is not None and (isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_VEHICLES):
        raise WiringError(f"wiring: vehicles = {n} must be from 1 to {MAX_VEHICLES}")
    units: list[Unit] = []
    for entry in data["units"]:
        _fields("a unit", entry, _UNIT_FIELDS, {"name", "model"})
        name, parameters = entry["name"], entry.get("parameters", {})
        if not isinstance(parameters, dict):
            raise WiringError(f"wiring: unit {name}: parameters must be an object")
        if PLACEHOLDER not in name:
            for key, value in parameters.items():
                if isinstance(value, list):
                    raise WiringError(f"wiring: unit {name}: parameter {key} lists one value per vehicle, "
                                      f"but the unit is not a {PLACEHOLDER} template")
            copies = [(name, parameters)]
        else:
            copies = []
            for i in _vehicles(data, f"unit {name}"):
                picked = {}
                for key, value in parameters.items():
                    if isinstance(value, list):
                        if len(value) != n:
                            raise WiringError(f"wiring: unit {name}: parameter {key} lists {len(value)} values for {n} vehicles")
                        value = value[i - 1]
                    picked[key] = value
                copies.append((name.replace(PLACEHOLDER, str(i)), picked))
        for unit_name, values in copies:
            _name("unit name", unit_name)
            if any(u.name == unit_name for u in units):
                raise WiringError(f"wiring: two units are named {unit_name}")
            bindings = {key: _binding(f"wiring: unit {unit_name}: parameter {key}", value) for key, value in values.items()}
            units.append(Unit(unit_name, entry["model"], bindings))
    names = {u.name for u in units}
    connections: list[Connection] = []
    driven: dict[tuple[str, str], str] = {}
    for entry in data["connections"]:
        _fields("a connection", entry, _CONNECTION_FIELDS, {"from", "to"})
        source, target = entry["from"], entry["to"]
        if PLACEHOLDER in source or PLACEHOLDER in target:
            pairs = [(source.replace(PLACEHOLDER, str(i)), target.replace(PLACEHOLDER, str(i)))
                     for i in _vehicles(data, f"the connection {source} -> {target}")]
        else:
            pairs = [(source, target)]
        for a, b in pairs:
            variables = entry.get("variables")
            if variables is None:
                ends = [(_endpoint(a), _endpoint(b))]
            else:
                if "." in a or "." in b or not variables:
                    raise WiringError(f"wiring: the bundle {a} -> {b} needs two unit names and at least one variable")
                ends = [((a, v), (b, v)) for v in variables]
            for (su, sv), (tu, tv) in ends:
                for unit in (su, tu):
                    if unit not in names:
                        raise WiringError(f"wiring: a connection names the unit {unit}, which is not in the units "
                                          f"({', '.join(u.name for u in units)})")
                if (tu, tv) in driven:
                    raise WiringError(f"wiring: {tu}.{tv} is driven twice (again by {su}.{sv})")
                driven[(tu, tv)] = f"{su}.{sv}"
                connections.append(Connection(su, sv, tu, tv))
    return Wiring(units=units, step=float(step), connections=connections)


def wiring_for(controller: dict):
    """The closed loop's wiring file for FollowController's start values `controller`: the
    DepthSections loop when avoidance_enabled is set and avoidance is fuzzy-sections (the camera
    feeds the law), the four-FMU loop otherwise; PersonFollowing chooses the same way (both trim the name)."""
    fuzzy = bool(controller.get("avoidance_enabled", False)) and str(controller.get("avoidance", "vortex")).strip() == "fuzzy-sections"
    return FUZZY_WIRING_FILE if fuzzy else WIRING_FILE


def load(path=WIRING_FILE) -> Wiring:
    try:
        data = json.loads(path.read_text(), object_pairs_hook=_no_duplicate_keys)
    except json.JSONDecodeError as e:
        raise WiringError(f"wiring: {path}: line {e.lineno}, column {e.colno}: {e.msg}") from None
    return parse(data)


def check(wiring: Wiring, tables: dict[str, dict]) -> None:
    """Checks every endpoint and binding against the FMUs: `tables` gives each unit's
    {name: fmpy ModelVariable}. Sources must be outputs, targets inputs, of one type (Real or
    Boolean; Float64 in FMI 3); bindings only on parameters or exact start values."""
    real = {"Real", "Float64"}
    for c in wiring.connections:
        ends = []
        for unit, name, causality in ((c.source, c.output, "output"), (c.target, c.input, "input")):
            v = tables[unit].get(name)
            if v is None:
                raise WiringError(f"wiring: unit {unit} ({wiring.unit(unit).model}) has no variable {name}")
            if v.causality != causality:
                raise WiringError(f"wiring: {unit}.{name} is not an {causality}")
            ends.append(v.type)
        a, b = ends
        if not ((a in real and b in real) or (a == b == "Boolean")):
            raise WiringError(f"wiring: {c.source}.{c.output} and {c.target}.{c.input} have different types "
                              "(or one a connection cannot carry)")
    for u in wiring.units:
        for name in u.parameters:
            v = tables[u.name].get(name)
            if v is None:
                raise WiringError(f"wiring: unit {u.name} ({u.model}) has no variable {name}")
            if not (v.causality == "parameter" or (v.initial == "exact" and v.causality not in ("input", "independent"))):
                raise WiringError(f"wiring: unit {u.name}: parameter {name} cannot be bound "
                                  "(only parameters and exact start values; inputs come from connections)")


ROTOR_LAYOUT = ("layout", "rotor_1_clockwise")


def check_rotor_layouts(wiring: Wiring, tables: dict[str, dict], starts: dict[str, dict]) -> None:
    """A unit that commands another's rotors (`rotor_speed_cmd_*`) must assume the layout and
    spins the other has (`layout`, `rotor_1_clockwise`, where both units have them): a mixer
    for another layout still flies, cross-coupled, and a reversed spin diverges in yaw."""
    def value(unit: str, name: str):
        given = starts.get(unit, {}).get(name, tables[unit][name].start)
        return str(given).lower()

    for c in wiring.connections:
        if not c.input.startswith("rotor_speed_cmd_"):
            continue
        for name in ROTOR_LAYOUT:
            if name in tables[c.source] and name in tables[c.target]:
                commanding, commanded = value(c.source, name), value(c.target, name)
                if commanding != commanded:
                    raise WiringError(f"wiring: {c.source} mixes for {name} = {commanding}, but the {c.target} it "
                                      f"commands has {name} = {commanded}: set both to the plant's")


def start_values(wiring: Wiring, model_starts: dict[str, dict]) -> dict[str, dict]:
    """Each unit's start values: its model's values in `model_starts` (a Scenario's
    `start_values()`, which already holds what the composite parameters fan out to: the scene,
    the seeds, the start pose, every --set), then the unit's own literal bindings and offsets
    (an offset from the value its model takes in the scenario). A binding to a host value is the
    scenario's value already and adds nothing. Ordered as `model_starts`, each model's units in
    wiring order (then the units of other models)."""
    models = list(model_starts) + [u.model for u in wiring.units if u.model not in model_starts]
    out: dict[str, dict] = {}
    for model in dict.fromkeys(models):
        for unit in (u for u in wiring.units if u.model == model):
            values = dict(model_starts.get(model, {}))
            for name, binding in unit.parameters.items():
                if isinstance(binding, Literal):
                    values[name] = binding.value
                elif isinstance(binding, Offset):
                    if name not in values:
                        raise WiringError(f"wiring: unit {unit.name}: parameter {name}: the scenario gives "
                                          f"{model}.{name} no value to offset")
                    values[name] = values[name] + binding.add
            out[unit.name] = values
    return out
