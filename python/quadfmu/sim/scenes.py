"""Scene files from Python: a bundled name (the files in `scenes/`, which every FMU also carries
in its resources) or a path to a JSON file, checked by `scene_check` before use."""

from __future__ import annotations

import difflib
import pathlib

from quadfmu import ROOT
from quadfmu.sim.scene_check import SceneError, load

SCENE_DIR = ROOT / "scenes"


def bundled() -> list[str]:
    """The names of the bundled scenes."""
    return sorted(p.stem for p in SCENE_DIR.glob("*.json"))


def scene_file(name_or_path: str) -> pathlib.Path:
    """The file a scene name or path means; an unknown name lists the bundled ones."""
    path = SCENE_DIR / f"{name_or_path}.json"
    if path.is_file():
        return path
    path = pathlib.Path(name_or_path)
    if path.is_file():
        return path.resolve()
    names = bundled()
    close = difflib.get_close_matches(name_or_path, names, n=1)
    hint = f"did you mean {close[0]}? " if close else ""
    raise SceneError(name_or_path, None, "", f"no such scene: {hint}the bundled scenes are {', '.join(names)} "
                     "(or give the path of a scene JSON file)")


def fmu_scene(name_or_path: str) -> str:
    """The value of the FMUs' `scene` parameter: the bundled name, or the file's absolute path."""
    path = scene_file(name_or_path)
    return path.stem if path.parent == SCENE_DIR else str(path)


def scene_data(name_or_path: str) -> dict:
    """The checked scene (raises SceneError with file, line and field)."""
    return load(scene_file(name_or_path))
