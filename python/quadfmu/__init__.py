"""quadfmu's Python side: the co-simulation master and runners, SSP and container packaging,
metrics and figures, follow-bench, linearization, trim and loop margins, demos and doc helpers.

The FMUs are built into ``dist/fmi2`` and ``dist/fmi3`` by ``cargo run --release -p fmu-build``.
"""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"


def fmu_path(model: str = "Quadrotor", version: str = "fmi3") -> pathlib.Path:
    """The built FMU of `model` for FMI `version` ('fmi2' or 'fmi3')."""
    return DIST / version / f"{model}.fmu"
