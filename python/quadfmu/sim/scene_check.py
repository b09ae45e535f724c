"""Checking a scene file before any FMU sees it: the JSON syntax, the structure against
`docs/scene.schema.json`, and the checks a schema cannot state (the same as the Rust parser's
`Scene::validate`: bounds.max above bounds.min, every obstacle, the person's start and goal and
the drone's start inside the bounds). Every problem is one `SceneError` naming the file, the
line and the field, e.g. ``scenes/my.json:14: obstacles[2].radius: -0.3 is not greater than 0``.
"""

from __future__ import annotations

import json
import math
import pathlib
import re

from quadfmu import ROOT

SCHEMA_FILE = ROOT / "docs" / "scene.schema.json"


class SceneError(ValueError):
    """A scene that cannot be used; str() is the one-line message."""

    def __init__(self, file: str, line: int | None, field: str, reason: str):
        self.file, self.line, self.field, self.reason = file, line, field, reason
        where = f"{file}:{line}" if line is not None else file
        super().__init__(f"{where}: {field}: {reason}" if field else f"{where}: {reason}")


def field_name(path) -> str:
    """A JSON path as the Rust parser names fields: obstacles[2].half_extents[0]."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text


_NUMBER = re.compile(r"-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][-+]?\d+)?")


def value_lines(text: str) -> dict[tuple, int]:
    """The line (1-based) at which each value of a well-formed JSON text starts, by its path."""
    lines: dict[tuple, int] = {}
    decoder = json.JSONDecoder()

    def skip(i: int) -> int:
        while i < len(text) and text[i] in " \t\r\n":
            i += 1
        return i

    def value(i: int, path: tuple) -> int:
        i = skip(i)
        lines[path] = text.count("\n", 0, i) + 1
        if text[i] == "{":
            i = skip(i + 1)
            while text[i] != "}":
                key, i = json.decoder.scanstring(text, skip(i) + 1)
                i = value(skip(i) + 1, path + (key,))  # past the ':'
                i = skip(i)
                i = skip(i + 1) if text[i] == "," else i
            return i + 1
        if text[i] == "[":
            i, k = skip(i + 1), 0
            while text[i] != "]":
                i = skip(value(i, path + (k,)))
                i = skip(i + 1) if text[i] == "," else i
                k += 1
            return i + 1
        number = _NUMBER.match(text, i)
        if number:
            return number.end()
        return decoder.raw_decode(text, i)[1]

    value(0, ())
    return lines


def _line(lines: dict[tuple, int], path) -> int | None:
    path = tuple(path)
    while path not in lines and path:
        path = path[:-1]
    return lines.get(path)


def _reject_constant(name: str):
    raise ValueError(f"{name} is not a finite number (JSON has no {name})")


def parse(text: str, file: str) -> dict:
    """The JSON of a scene file; a syntax error (a truncated file) names the file and line."""
    try:
        return json.loads(text, parse_constant=_reject_constant)
    except json.JSONDecodeError as error:
        hint = " (the file ends early: truncated?)" if error.pos >= len(text.rstrip()) else ""
        raise SceneError(file, error.lineno, "", f"column {error.colno}: not valid JSON: {error.msg}{hint}") from None
    except ValueError as error:
        raise SceneError(file, None, "", str(error)) from None


def schema() -> dict:
    return json.loads(SCHEMA_FILE.read_text())


def _schema_errors(data: dict) -> list[tuple[tuple, str]]:
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    found = []
    for e in errors:
        # an if/then on the obstacle type reports through the branch; name the leaf field
        leaf = min([e, *e.context], key=lambda x: -len(x.absolute_path)) if e.context else e
        message = leaf.message
        if leaf.validator == "additionalProperties":
            message = message.replace("Additional properties are not allowed", "unknown field")
        found.append((tuple(leaf.absolute_path), message))
    return found


def _aabb(o: dict) -> tuple[list[float], list[float]]:
    """The corners of an axis-aligned box around an obstacle (as Obstacle::aabb in Rust)."""
    if o["type"] == "cylinder":
        (x, y), r = o["center"], o["radius"]
        return [x - r, y - r, 0.0], [x + r, y + r, o["height"]]
    if o["type"] == "sphere":
        return [c - o["radius"] for c in o["center"]], [c + o["radius"] for c in o["center"]]
    (cx, cy, cz), (hx, hy, hz), yaw = o["center"], o["half_extents"], o["yaw"]
    s, c = math.sin(yaw), math.cos(yaw)
    ex, ey = abs(c * hx) + abs(s * hy), abs(s * hx) + abs(c * hy)
    return [cx - ex, cy - ey, cz - hz], [cx + ex, cy + ey, cz + hz]


def _range_errors(data: dict) -> list[tuple[tuple, str]]:
    low, high = data["bounds"]["min"], data["bounds"]["max"]
    for axis in range(3):
        if high[axis] <= low[axis]:
            return [(("bounds", "max", axis), f"{high[axis]} must exceed bounds.min[{axis}] = {low[axis]}")]

    def inside(p) -> bool:
        return all(low[a] <= p[a] <= high[a] for a in range(3))

    errors = []
    for i, o in enumerate(data["obstacles"]):
        a, b = _aabb(o)
        if not (inside(a) and inside(b)):
            errors.append((("obstacles", i), f"extends from {a} to {b}, outside the bounds {low} to {high}"))
    for key in ("start", "goal"):
        xy = data["person"][key]
        if not inside([xy[0], xy[1], max(low[2], 0.0)]):
            errors.append((("person", key), f"{xy} is outside the bounds"))
    if not inside(data["drone"]["start"]):
        errors.append((("drone", "start"), f"{data['drone']['start']} is outside the bounds"))
    for i, point in enumerate(data.get("route", [])):
        if not inside(point):
            errors.append((("route", i), f"{point} is outside the bounds"))
    return errors


def check(data: dict, text: str, file: str) -> None:
    """Raises the first problem of the parsed scene `data` (from `text`) as a SceneError."""
    errors = _schema_errors(data) or _range_errors(data)
    if errors:
        path, reason = errors[0]
        raise SceneError(file, _line(value_lines(text), path), field_name(path), reason)


def load(path: pathlib.Path) -> dict:
    """A checked scene file."""
    file = str(path)
    try:
        text = pathlib.Path(path).read_text()
    except OSError as error:
        raise SceneError(file, None, "", f"cannot read the scene: {error.strerror}") from None
    data = parse(text, file)
    check(data, text, file)
    return data
