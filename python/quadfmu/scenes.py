"""Scene files from Python: the bundled ones in `scenes/`, or any path."""

from __future__ import annotations

import json
import pathlib

from . import ROOT


def scene_data(name_or_path: str) -> dict:
    bundled = ROOT / "scenes" / f"{name_or_path}.json"
    path = bundled if bundled.is_file() else pathlib.Path(name_or_path)
    return json.loads(path.read_text())
