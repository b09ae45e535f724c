"""Are two builds the same closed loop? PersonFollowing (FMI 3, Co-Simulation) flown on one
scene of every follow-bench family with each build's FMU, in each setting of `SETTINGS` (the
default safe following, seed 000's method, the "x" layout), every output recorded at every
communication step, and the recordings compared byte for byte. A behaviour-preserving change
must leave them identical."""

from __future__ import annotations

import json
import pathlib
import tempfile

import fmpy
import numpy as np

from quadfmu.bench import families

MODEL = "PersonFollowing"

# the settings compared: each switches on parts of the loop the others leave out
SETTINGS = {
    "default": {},
    "seed 000": {"safety_filter": False, "setpoint_mode": "behind", "avoidance_enabled": True, "yaw_scan": 0.0},
    "x layout": {"layout": "x"},
}


def outputs(fmu: pathlib.Path) -> list[str]:
    """Every output of the FMU, in modelDescription order."""
    return [v.name for v in fmpy.read_model_description(str(fmu)).modelVariables if v.causality == "output"]


def fly(fmu: pathlib.Path, scene: pathlib.Path, stop: float, names: list[str], setting: dict) -> bytes:
    """The outputs `names` at every 2 ms communication step, as the bytes of one float64 array."""
    result = fmpy.simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        stop_time=stop,
        output_interval=2e-3,
        start_values={"scene": str(scene), **setting},
        output=names,
    )
    return np.stack([np.asarray(result[n], dtype=np.float64) for n in ["time", *names]]).tobytes()


def compare(old: pathlib.Path, new: pathlib.Path, seed: int, stop: float) -> dict[str, int | None]:
    """Per family and setting: None when the two recordings are identical, else the first
    differing byte."""
    report: dict[str, int | None] = {}
    names = outputs(old)
    if outputs(new) != names:
        raise ValueError(f"the two builds' {MODEL} outputs differ: {names} and {outputs(new)}")
    with tempfile.TemporaryDirectory() as folder:
        for family in sorted(families.FAMILIES):
            path = pathlib.Path(folder) / f"{family}.json"
            path.write_text(json.dumps(families.scene(family, seed)))
            for label, setting in SETTINGS.items():
                a, b = fly(old, path, stop, names, setting), fly(new, path, stop, names, setting)
                first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), None)
                report[f"{family}, {label}"] = None if a == b else (first if first is not None else min(len(a), len(b)))
    return report
