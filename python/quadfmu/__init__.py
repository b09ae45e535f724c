"""quadfmu's Python side, by role: `sim` (the co-simulation master over fmpy, the wiring, scenes,
scenarios, SSP and container packaging), `analysis` (linearization, trim, loop margins),
`report` (metrics, figures, the FMU docs), `bench` (follow-bench and the timing comparisons) and
`cli` (every command line: `python -m quadfmu.cli.<command>`). Imports go one way: cli -> bench,
report, analysis -> sim -> this module.

The FMUs are built into ``dist/fmi2`` and ``dist/fmi3`` by ``cargo run --release -p fmu-build``.
"""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"


def fmu_path(model: str = "Quadrotor", version: str = "fmi3") -> pathlib.Path:
    """The built FMU of `model` for FMI `version` ('fmi2' or 'fmi3')."""
    return DIST / version / f"{model}.fmu"
