"""follow-bench: the scene-family x seed tasks through PersonFollowing, serial or on Dask, and
bench.md rendered from their rows. Command line: `python -m quadfmu.cli.bench`.
"""

from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import tempfile
import time

import numpy as np

from quadfmu import fmu_path
from quadfmu.bench import families, traversable
from quadfmu.sim.parameters import parameters
from quadfmu.sim.progress import Progress
from quadfmu.sim.scenario import setpoint_start

SEED_METHOD = {"safety_filter": False, "setpoint_mode": "behind", "avoidance_enabled": True, "yaw_scan": 0.0}
OUTPUTS = ["x", "y", "roll", "pitch", "person_x", "person_y", "follow_error", "setpoint_error", "clearance",
           "min_clearance", "barrier", "min_barrier", "blocked", "blocked_time", "filter_active_time",
           "avoidance_switches", "collision", "arrived", "longest_saturation"]
TRANSIENT = 3.0


def value(start: dict, name: str):
    """A PersonFollowing parameter as a run sets it: its start value, or the FMU's default."""
    return start[name] if name in start else parameters("PersonFollowing")[name].start


def passable_radius(start: dict) -> float:
    """The drone's size for the passability label: drone_radius + safety_margin (0.40 m)."""
    return float(value(start, "drone_radius")) + float(value(start, "safety_margin"))


def start_values(method: str, overrides: dict | None) -> dict:
    """PersonFollowing's start values for a method (the seed method ignores the overrides)."""
    return dict(SEED_METHOD) if method == "seed" else dict(overrides or {})


def with_setpoint_start(scene: dict, start: dict) -> dict:
    """The scene with the drone starting at the run's setpoint: follow_dist behind the person's
    start along the scene's yaw, at altitude (the families' own start at 1.2 m and 1.5 m)."""
    x, y, z, yaw = setpoint_start(scene, float(value(start, "follow_dist")), float(value(start, "altitude")))
    return {**scene, "drone": {"start": [x, y, z], "yaw": yaw}}


def run_one(scene_path: pathlib.Path, method: str, stop: float, noisy: bool, seed: int,
            overrides: dict | None = None) -> dict[str, float]:
    from fmpy import simulate_fmu

    start = {"scene": str(scene_path), **start_values(method, overrides)}
    if noisy:
        start.update(range_noise_std=0.01, dropout_probability=0.05, noise_seed=seed)
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=stop, step_size=0.01, output_interval=0.01,
                     start_values=start, output=OUTPUTS)
    t = r["time"]
    follow_dist = float(value(start, "follow_dist"))
    blocked = r["blocked"].astype(bool)
    speed = np.hypot(np.gradient(r["x"], t), np.gradient(r["y"], t))
    late = t >= TRANSIENT
    # outside blocked episodes: not blocked, and 2 s after a blocked interval ends
    after_block = np.zeros_like(blocked)
    ends = np.flatnonzero(blocked[:-1] & ~blocked[1:])
    for e in ends:
        after_block |= (t > t[e]) & (t <= t[e] + 2.0)
    free = late & ~blocked & ~after_block
    se = r["setpoint_error"][free] if free.any() else np.array([np.nan])
    fe = r["follow_error"][late]
    end = math.hypot(r["x"][-1] - r["person_x"][-1], r["y"][-1] - r["person_y"][-1])
    row = {
        "passable": float(traversable.passable(json.loads(scene_path.read_text()), r["person_x"], r["person_y"],
                                                 passable_radius(start))),
        "collision": float(r["collision"][-1]),
        "arrived": float(r["arrived"][-1]),
        "blocked_at_end": float(blocked[-1]),
        "end_distance": end,
        "min_clearance": float(r["min_clearance"][-1]),
        "clearance_p5": float(np.percentile(r["clearance"], 5)),
        "min_barrier": float(r["min_barrier"][-1]),
        "blocked_time": float(r["blocked_time"][-1]),
        "filter_share": float(r["filter_active_time"][-1] / stop),
        "setpoint_error_p95": float(np.percentile(se, 95)),
        "setpoint_error_max": float(np.max(se)),
        "follow_error_rms": float(np.sqrt(np.mean(fe**2))),
        "follow_error_max": float(np.max(fe)),
        "roll_pitch_peak_deg": float(np.degrees(max(np.max(np.abs(r["roll"])), np.max(np.abs(r["pitch"]))))),
        "longest_saturation_s": float(r["longest_saturation"][-1]),
        "switches_per_2s": float(r["avoidance_switches"][-1] / stop * 2.0),
        "block_delay_s": float("nan"),
        "hold_deviation": float("nan"),
    }
    if blocked.any():
        # the delay from stopping (speed below 0.1 m/s for good) to blocked, and how far the
        # drone moves from where it stopped while the first episode lasts
        first = int(np.argmax(blocked))
        episode = blocked[first:]
        last = first + (int(np.argmin(episode)) if not episode.all() else len(episode))
        moving = np.flatnonzero(speed[:first] >= 0.1)
        stop_index = moving[-1] + 1 if len(moving) else 0
        # raised before the drone stopped: the delay is 0 (then the hold counts from the stop)
        row["block_delay_s"] = float(max(0.0, t[first] - t[min(stop_index, len(t) - 1)]))
        if stop_index >= first:
            after = np.flatnonzero(speed[first:last] < 0.1)
            stop_index = first + (after[0] if len(after) else last - first)
        held = slice(max(first, stop_index), last)
        if held.stop > held.start:
            x0, y0 = r["x"][held.start], r["y"][held.start]
            row["hold_deviation"] = float(np.max(np.hypot(r["x"][held] - x0, r["y"][held] - y0)))
    row["followed"] = float(row["arrived"] and not row["blocked_at_end"] and end < 2.0 + follow_dist and not row["collision"])
    return row


def run_task(task: dict) -> dict:
    """One bench run (a Dask task): the scene JSON, with the drone at the run's setpoint, is
    written to a private temporary file."""
    scene = with_setpoint_start(json.loads(task["scene_json"]), start_values(task["method"], task.get("overrides")))
    with tempfile.TemporaryDirectory(prefix="follow-bench-task-") as directory:
        path = pathlib.Path(directory) / f"{task['family']}-{task['seed']}.json"
        path.write_text(json.dumps(scene))
        try:
            m = run_one(path, task["method"], task["stop"], task["seed"] % 2 == 1, task["seed"], task.get("overrides"))
        except Exception as error:  # an FMU error (e.g. no walk for this seed) is a failed run
            m = {"error": str(error)[:120]}
    return {"family": task["family"], "seed": task["seed"], "method": task["method"], "density": task["density"],
            "min_gap": task["min_gap"], **m}


def tasks_for(kinds: list[str], seeds: int, stop: float, ablation: bool = True, overrides: dict | None = None) -> list[dict]:
    tasks = []
    for kind in kinds:
        for seed in range(1, seeds + 1):
            scene = families.scene(kind, seed)
            text = json.dumps(scene)
            for method in ("filter", "seed") if ablation else ("filter",):
                tasks.append({"family": kind, "seed": seed, "method": method, "stop": stop, "scene_json": text,
                              "overrides": overrides or {},
                              "density": traversable.density(scene), "min_gap": traversable.min_gap(scene)})
    return tasks


def run_tasks(tasks: list[dict], dask: str | None = None, workers: int | None = None) -> list[dict]:
    """Every task's row, in task order: serially, or on a Dask cluster (a LocalCluster for
    "local", else the scheduler at that address)."""
    started = time.monotonic()
    bar = Progress("follow-bench", len(tasks))

    def progress(done: int) -> None:
        bar.update(done, f"{done}/{len(tasks)} runs, {time.monotonic() - started:.0f} s")

    if dask is None:
        rows = []
        for task in tasks:
            rows.append(run_task(task))
            progress(len(rows))
        return rows
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None) if dask == "local" else None
    client = Client(cluster if cluster is not None else dask)
    try:
        futures = client.map(run_task, tasks, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        rows: list[dict | None] = [None] * len(tasks)
        for n, future in enumerate(as_completed(futures), 1):
            rows[index[future.key]] = future.result()
            progress(n)
        return [r for r in rows if r is not None]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def worst(key: str, group: list[dict], f=np.nanmax) -> float:
    """f over the non-NaN values of `key` in `group` (NaN when there are none)."""
    values = [r[key] for r in group if not math.isnan(r[key])]
    return f(values) if values else float("nan")


HEADER = ("| family | method | runs | passable | collisions | followed (passable) | blocked: false (passable) / raised "
          "(impassable) | block delay max [s] | hold max [m] | min clearance / p5 [m] | min barrier [m] | setpoint error "
          "p95 / max [m] | filter share | roll/pitch peak [deg] | longest saturation [s] | switches per 2 s | density "
          "[1/m²] | min gap [m] |")


def clearance_cells(ok: list[dict]) -> str:
    """The min clearance / p5 and min barrier cells; "no obstacles" where the scenes have none
    (the clearance output is then the bounds' diagonal, the barrier the sensors' range)."""
    if all(r["density"] == 0.0 for r in ok):
        return "no obstacles | no obstacles"
    return (f"{worst('min_clearance', ok, np.nanmin):.3f} / {np.percentile([r['clearance_p5'] for r in ok], 5):.3f} "
            f"| {worst('min_barrier', ok, np.nanmin):.4f}")


LEGEND = """Legend (both tables; a "run" is one seed of a family flown for --stop seconds with one method):
- **method**: `filter` = the default FollowController (trail setpoint, safety filter, yaw scan, no
  force field); `seed` = seed 000's method alone (rigid setpoint behind, repulsive + vortex field,
  no filter, no scan).
- **runs**: runs flown; "(+n failed)" = runs whose FMU reported an error (e.g. the person's planner
  found no walk), not counted anywhere else.
- **passable**: runs whose free space at drone_radius + safety_margin (0.40 m) within 1 m of the
  person's path connects the drone's start to the person's end (`quadfmu.bench.traversable`).
- **collisions**: runs whose clearance went below 0 at any output (the body met an obstacle; the
  simulation has no contact, so the drone flew on through it).
- **followed (passable)**: passable runs in which the person arrived, the drone was not blocked at
  the end, ended within follow_dist + 2 m of the person, and never collided.
- **blocked: false (passable) / raised (impassable)**: passable runs in which `blocked` was ever
  raised (false alarms) / impassable runs in which it was (correct holds), of the impassable runs.
- **block delay max [s]**: over impassable runs, the longest time from the drone stopping (speed
  below 0.1 m/s for good) to `blocked` (0: raised before it stopped).
- **hold max [m]**: over impassable runs, the farthest the drone moved from where it stopped while
  its first blocked episode lasted.
- **min clearance / p5 [m]**: the smallest clearance of any run (distance from the drone's surface,
  its centre less drone_radius 0.35 m, to the nearest obstacle) / the 5th percentile over the runs
  of each run's 5th-percentile clearance ("worst run's clearance p5": the smallest of those).
  "no obstacles": the scenes have none, so there is nothing to measure.
- **min barrier [m]**: the smallest safety barrier h (distance to the nearest remembered obstacle
  point less body radius and margin; below 0 the filter's certificate is violated).
- **setpoint error p95 / max [m]**: the worst run's 95th percentile / maximum of the planar distance
  from the drone to the controller's setpoint, after a 3 s transient, outside blocked episodes
  and the 2 s after each (passable runs when there are any; "cluttered": every family but open).
- **filter share**: the mean share of the run time with the filter's correction above 0.01 m/s².
- **roll/pitch peak [deg]**: the largest |roll| or |pitch| of any run.
- **longest saturation [s]**: the longest stretch of any run with a rotor command at its limit.
- **switches per 2 s**: the most avoidance on/off switches per 2 s of any run (seed 000's field;
  0 for the filter, whose field is off).
- **density [1/m²]**: obstacles per square metre of the scene's bounds (the family's first seed).
- **nan**: nothing to measure (e.g. block delay and hold when no run was blocked).
- **min gap [m]**: the mean over the seeds of the narrowest surface-to-surface gap between two
  upright cylinders (nan: fewer than two cylinders, as in walls and boxes).
"""


def table(rows: list[dict], kinds: list[str]) -> str:
    lines = [HEADER, "|" + "---|" * (HEADER.count("|") - 1)]
    for kind in kinds:
        for method in ("filter", "seed"):
            runs = [r for r in rows if r["family"] == kind and r["method"] == method]
            if not runs:
                continue
            ok = [r for r in runs if "error" not in r]
            if not ok:
                lines.append(f"| {kind} | {method} | {len(runs)} | failed: {runs[0]['error']} |")
                continue
            passable = [r for r in ok if r["passable"]]
            impassable = [r for r in ok if not r["passable"]]
            quality = passable if passable else ok

            lines.append(
                f"| {kind} | {method} | {len(ok)}{'' if len(ok) == len(runs) else f' (+{len(runs) - len(ok)} failed)'} "
                f"| {len(passable)} | {sum(r['collision'] for r in ok):.0f} "
                f"| {sum(r['followed'] for r in passable):.0f}/{len(passable)} "
                f"| {sum(r['blocked_time'] > 0 for r in passable)} / {sum(r['blocked_time'] > 0 for r in impassable)} of {len(impassable)} "
                f"| {worst('block_delay_s', impassable):.2f} | {worst('hold_deviation', impassable):.3f} "
                f"| {clearance_cells(ok)} "
                f"| {worst('setpoint_error_p95', quality):.2f} / {worst('setpoint_error_max', quality):.2f} "
                f"| {np.mean([r['filter_share'] for r in ok]):.2f} | {worst('roll_pitch_peak_deg', ok):.1f} "
                f"| {worst('longest_saturation_s', ok):.3f} | {worst('switches_per_2s', ok):.2f} "
                f"| {ok[0]['density']:.4f} | {np.nanmean([r['min_gap'] for r in ok]) if any(not math.isnan(r['min_gap']) for r in ok) else float('nan'):.2f} |")
    return "\n".join(lines)


def summary(rows: list[dict]) -> str:
    """The issue's bars over every run of each method (cluttered = every family but open)."""
    lines = ["| method | runs | collisions | min clearance [m] | worst run's clearance p5 [m] | min barrier [m] "
             "| passable followed | blocked falsely (passable) | impassable blocked | block delay max [s] | hold max [m] "
             "| cluttered passable setpoint error p95 / max [m] | roll/pitch peak [deg] | longest saturation [s] "
             "| switches per 2 s max |", "|" + "---|" * 15]
    for method in ("filter", "seed"):
        ok = [r for r in rows if r["method"] == method and "error" not in r]
        if not ok:
            continue
        failed = sum(1 for r in rows if r["method"] == method and "error" in r)
        passable = [r for r in ok if r["passable"]]
        impassable = [r for r in ok if not r["passable"]]
        cluttered = [r for r in passable if r["family"] != "open"]

        lines.append(
            f"| {method} | {len(ok)}{f' (+{failed} failed)' if failed else ''} | {sum(r['collision'] for r in ok):.0f} "
            f"| {worst('min_clearance', ok, np.nanmin):.3f} | {worst('clearance_p5', ok, np.nanmin):.3f} "
            f"| {worst('min_barrier', ok, np.nanmin):.4f} "
            f"| {sum(r['followed'] for r in passable):.0f}/{len(passable)} "
            f"| {sum(r['blocked_time'] > 0 for r in passable)}/{len(passable)} "
            f"| {sum(r['blocked_time'] > 0 for r in impassable)}/{len(impassable)} "
            f"| {worst('block_delay_s', impassable):.2f} | {worst('hold_deviation', impassable):.3f} "
            f"| {worst('setpoint_error_p95', cluttered):.2f} / {worst('setpoint_error_max', cluttered):.2f} "
            f"| {worst('roll_pitch_peak_deg', ok):.1f} | {worst('longest_saturation_s', ok):.3f} "
            f"| {worst('switches_per_2s', ok):.2f} |")
    return "\n".join(lines)


def read_rows(path: pathlib.Path) -> list[dict]:
    """The rows of a stored bench.csv, typed as run_task returns them."""
    rows = []
    with open(path, newline="") as f:
        for record in csv.DictReader(f):
            row = {"family": record.pop("family"), "seed": int(record.pop("seed")), "method": record.pop("method")}
            error = record.pop("error", "")
            row.update({k: float(v) for k, v in record.items() if v != ""})
            if error:
                row["error"] = error
            rows.append(row)
    return rows


def render(rows: list[dict], kinds: list[str]) -> str:
    """bench.md: the bars, the per-family table and the legend."""
    return summary(rows) + "\n\n" + table(rows, kinds) + "\n\n" + LEGEND
