"""What `fmu-build` packed, read from `dist/manifest.json`: one entry per model of the Rust
registry (`src/fmus/mod.rs`), with its interfaces per FMI version, whether it provides
directional derivatives, its counts of continuous states and event indicators, its ports and the
paths of its .fmu files. The tests and tools that must cover every FMU iterate over it instead of
keeping a list of model names."""

from __future__ import annotations

import json
import pathlib
from dataclasses import dataclass

from quadfmu import DIST, ROOT

MANIFEST = DIST / "manifest.json"


@dataclass(frozen=True)
class Entry:
    identifier: str
    token: str
    differentiable: bool  # providesDirectionalDerivative(s)
    serializable: bool  # canSerializeFMUstate
    continuous_states: int
    event_indicators: int
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    parameters: tuple[str, ...]
    interfaces: dict  # version ("fmi2", "fmi3") -> ("ModelExchange", "CoSimulation") or a part
    paths: dict  # version -> the .fmu

    @property
    def versions(self) -> list[str]:
        return sorted(self.interfaces)


def load(path: pathlib.Path = MANIFEST) -> list[Entry]:
    """The entries in registry order; a missing manifest says how to make it."""
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: build the FMUs first (cargo run --release -p fmu-build)")
    entries = []
    for m in json.loads(path.read_text())["models"]:
        versions = m["versions"]
        entries.append(Entry(
            identifier=m["identifier"], token=m["token"], differentiable=m["differentiable"],
            serializable=m["serializable"], continuous_states=m["continuous_states"],
            event_indicators=m["event_indicators"], states=tuple(m["states"]), inputs=tuple(m["inputs"]),
            outputs=tuple(m["outputs"]), parameters=tuple(m["parameters"]),
            interfaces={v: tuple(d["interfaces"]) for v, d in versions.items()},
            paths={v: ROOT / d["path"] for v, d in versions.items()}))
    return entries


def cases(path: pathlib.Path = MANIFEST) -> list[tuple[Entry, str, str]]:
    """(entry, version, interface) for every interface of every version of every FMU."""
    return [(e, v, i) for e in load(path) for v in e.versions for i in e.interfaces[v]]
