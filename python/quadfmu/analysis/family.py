"""Stability margins of the tracking family (docs/tracking-family.md): every member listed in
dist/manifest.json whose identifier ends with "Tracker", around the Quadrotor, at hover and in
straight level flight at 1.5 m/s, with its wrench estimator off and on. The same trim
(quadfmu.analysis.trim, `tracker`) and loop analysis (quadfmu.analysis.loops) as FollowController's:
2 ms sample-and-hold, motor lag in the plant, the cuts at the plant input in the law's wrench
coordinates and at the position measurements. Command line: `python -m quadfmu.cli.family_margins`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from quadfmu.analysis.loops import LoopModel, Margins, analyse, closed_loop_poles, margin_table
from quadfmu.analysis.trim import Motion, OperatingPoint, hover, level_flight, tracker, trim
from quadfmu.sim import manifest

SUFFIX = "Tracker"
#: The issue's bar, per loop
GAIN_MARGIN_DB, PHASE_MARGIN_DEG = 6.0, 45.0
COLUMNS = ["GM [dB]", "lower GM [dB]", "PM [deg]", "disk margin", "crossover [rad/s]", "Ms"]


def members() -> list[str]:
    """The family as fmu-build packed it, in registry order."""
    return [e.identifier for e in manifest.load() if e.identifier.endswith(SUFFIX)]


def points() -> list[Motion]:
    return [hover(), level_flight(1.5)]


@dataclass
class Result:
    member: str
    estimator: bool
    point: OperatingPoint
    model: LoopModel
    rows: list[Margins]
    largest_pole: float  # the largest closed-loop pole magnitude (per 2 ms sample)

    @property
    def label(self) -> str:
        return f"{self.point.motion.name}, estimator {'on' if self.estimator else 'off'}"

    def meets_the_bar(self) -> bool:
        return self.largest_pole < 1.0 and all(r.gain_margin_db >= GAIN_MARGIN_DB and r.phase_margin_deg >= PHASE_MARGIN_DEG
                                               for r in self.rows)


def analyse_member(member: str, estimator: bool, motion: Motion, version: str = "fmi3") -> Result:
    point = trim(motion, version, spec=tracker(member, estimator))
    model, rows = analyse(point, version)
    return Result(member, estimator, point, model, rows, float(np.max(np.abs(closed_loop_poles(model)))))


def report(results: list[Result]) -> str:
    """A table per member: every loop at every point, estimator off and on."""
    text = []
    for member in dict.fromkeys(r.member for r in results):
        mine = [r for r in results if r.member == member]
        text += [f"### {member}", ""]
        text += margin_table({r.label: r.rows for r in mine}, COLUMNS, first="point")
        text += ["", "Closed-loop poles: largest |z| " + ", ".join(f"{r.largest_pole:.6f} ({r.label})" for r in mine)
                 + f". Meets GM >= {GAIN_MARGIN_DB:g} dB, PM >= {PHASE_MARGIN_DEG:g} deg and stability everywhere: "
                 + ("yes" if all(r.meets_the_bar() for r in mine) else
                    "no (" + "; ".join(f"{r.label}: " + ", ".join(x.loop for x in r.rows if x.gain_margin_db < GAIN_MARGIN_DB
                                                                 or x.phase_margin_deg < PHASE_MARGIN_DEG)
                                      for r in mine if not r.meets_the_bar()) + ")"), ""]
    return "\n".join(text)
