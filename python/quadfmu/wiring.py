"""The closed loop's wiring, read from `wiring/person_following.json` (the one description
the Python master, the SSP package, the container FMU and PersonFollowing all use)."""

from __future__ import annotations

import json
from dataclasses import dataclass

from . import ROOT

WIRING_FILE = ROOT / "wiring" / "person_following.json"


@dataclass(frozen=True)
class Connection:
    source: str
    output: str
    target: str
    input: str


@dataclass(frozen=True)
class Wiring:
    order: list[str]
    step: float
    connections: list[Connection]

    def into(self, target: str) -> list[Connection]:
        return [c for c in self.connections if c.target == target]


def load(path=WIRING_FILE) -> Wiring:
    data = json.loads(path.read_text())
    connections = [Connection(c["from"][0], c["from"][1], c["to"][0], c["to"][1]) for c in data["connections"]]
    return Wiring(order=list(data["order"]), step=float(data["step"]), connections=connections)
