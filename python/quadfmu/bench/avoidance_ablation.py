"""follow-bench's avoidance-method ablation (issue 20, item 6): FollowController's three
avoidance methods (vortex, fuzzy-sections, apf), each with the safety filter on and off, on
follow-bench's scene families, through PersonFollowing (with avoidance = fuzzy-sections it runs
wiring/person_following_fuzzy.json, a DepthSections camera in the loop). The rest of the
controller is the default (trail setpoint, yaw scan). Command line:
`python -m quadfmu.cli.avoidance_bench`; not part of the default test run.
"""

from __future__ import annotations

import json

import numpy as np

from quadfmu.bench import families, traversable
from quadfmu.bench.follow_bench import worst

METHODS = ("vortex", "fuzzy-sections", "apf")
FAMILIES = ("open", "forest-sparse")


def configurations() -> list[tuple[str, dict]]:
    """(label, PersonFollowing start values) of the six ablation arms."""
    return [(f"{m}, filter {'on' if f else 'off'}", {"avoidance_enabled": True, "avoidance": m, "safety_filter": f})
            for m in METHODS for f in (True, False)]


def tasks_for(kinds: list[str], seeds: int, stop: float) -> list[dict]:
    """follow-bench tasks (`follow_bench.run_task`), one per family, seed and arm."""
    tasks = []
    for kind in kinds:
        for seed in range(1, seeds + 1):
            scene = families.scene(kind, seed)
            text = json.dumps(scene)
            for label, start in configurations():
                tasks.append({"family": kind, "seed": seed, "method": label, "stop": stop, "scene_json": text,
                              "overrides": start, "density": traversable.density(scene),
                              "min_gap": traversable.min_gap(scene)})
    return tasks


HEADER = ("| family | avoidance, filter | runs | collisions | collision rate | min clearance [m] | followed (passable) "
          "| setpoint error p95 / max [m] | filter share | roll/pitch peak [deg] |")


def table(rows: list[dict], kinds: list[str]) -> str:
    """The ablation table: per family and arm."""
    lines = [HEADER, "|" + "---|" * (HEADER.count("|") - 1)]
    for kind in kinds:
        for label, _ in configurations():
            runs = [r for r in rows if r["family"] == kind and r["method"] == label]
            ok = [r for r in runs if "error" not in r]
            if not ok:
                if runs:
                    lines.append(f"| {kind} | {label} | {len(runs)} | failed: {runs[0]['error']} |")
                continue
            failed = len(runs) - len(ok)
            passable = [r for r in ok if r["passable"]]
            collisions = sum(r["collision"] for r in ok)
            clearance = ("no obstacles" if all(r["density"] == 0.0 for r in ok)
                         else f"{worst('min_clearance', ok, np.nanmin):.3f}")
            lines.append(
                f"| {kind} | {label} | {len(ok)}{f' (+{failed} failed)' if failed else ''} | {collisions:.0f} "
                f"| {collisions / len(ok):.2f} | {clearance} "
                f"| {sum(r['followed'] for r in passable):.0f}/{len(passable)} "
                f"| {worst('setpoint_error_p95', ok):.2f} / {worst('setpoint_error_max', ok):.2f} "
                f"| {np.mean([r['filter_share'] for r in ok]):.2f} | {worst('roll_pitch_peak_deg', ok):.1f} |")
    return "\n".join(lines)


LEGEND = """Legend: one run is one seed of a family flown for --stop seconds by one arm (avoidance_enabled,
the avoidance named, the safety filter on or off; trail setpoint and yaw scan as by default); odd
seeds fly with 1 cm range noise and 5 % ray dropout, as in follow-bench. collisions: runs whose
exact clearance (centre less drone_radius 0.35 m) went below 0; collision rate: their share;
followed (passable): passable runs where the person arrived, the drone ended unblocked within
follow_dist + 2 m and never collided; setpoint error: the worst run's p95 / max of the planar
distance to the setpoint after 3 s, outside blocked episodes; filter share: the mean share of time
with the filter's correction above 0.01 m/s2 (0 with the filter off)."""


def render(rows: list[dict], kinds: list[str]) -> str:
    return table(rows, kinds) + "\n\n" + LEGEND + "\n"
