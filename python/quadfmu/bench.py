"""follow-bench: the scene families x seeds, with the safety filter on and, as the ablation,
seed 000's method alone, through PersonFollowing.

    python -m quadfmu.bench [--seeds 50] [--families a,b] [--stop 60] [--out results/bench]
                            [--dask local|ADDRESS] [--workers 2] [--no-ablation]

Families and their layouts: `quadfmu.families` (every layout, route and person speed varies with
the seed). Odd seeds fly with 1 cm range noise and 5 % ray dropout. Each run is labelled
passable or impassable for the drone by `quadfmu.traversable` at body radius + safety margin
along the person's path. "filter" runs are the default FollowController (trail setpoint, safety
filter, yaw scan, no force field); "seed" runs are seed 000's method alone (rigid setpoint behind
the person, the repulsive + vortex field with its heuristics, no filter, no scan).

Without --dask the runs go one after the other. `--dask local` starts a dask.distributed
LocalCluster (one single-threaded worker process per core, or --workers); `--dask
tcp://host:8786` sends the same tasks to an existing Dask scheduler. Each task carries its
scene as JSON text, so workers need only the quadfmu package and its built FMUs. Rows come
back in the serial order, so the CSV and the table are the same either way.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

from . import ROOT, families, fmu_path, traversable

#: Body radius + safety margin: the drone's size for the passability label and the filter.
RADIUS = 0.35 + 0.05
SEED_METHOD = {"safety_filter": False, "setpoint_mode": "behind", "avoidance_enabled": True, "yaw_scan": 0.0}
OUTPUTS = ["x", "y", "roll", "pitch", "person_x", "person_y", "follow_error", "setpoint_error", "clearance",
           "min_clearance", "barrier", "min_barrier", "blocked", "blocked_time", "filter_active_time",
           "avoidance_switches", "collision", "arrived", "longest_saturation"]
TRANSIENT = 3.0


def run_one(scene_path: pathlib.Path, method: str, stop: float, noisy: bool, seed: int,
            overrides: dict | None = None) -> dict[str, float]:
    from fmpy import simulate_fmu

    start = {"scene": str(scene_path), **(SEED_METHOD if method == "seed" else overrides or {})}
    if noisy:
        start.update(range_noise_std=0.01, dropout_probability=0.05, noise_seed=seed)
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=stop, step_size=0.01, output_interval=0.01,
                     start_values=start, output=OUTPUTS)
    t = r["time"]
    follow_dist = float(start.get("follow_dist", 1.2))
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
        "passable": float(traversable.passable(json.loads(scene_path.read_text()), r["person_x"], r["person_y"], RADIUS)),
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
    """One bench run (a Dask task): the scene JSON is written to a private temporary file."""
    with tempfile.TemporaryDirectory(prefix="follow-bench-task-") as directory:
        path = pathlib.Path(directory) / f"{task['family']}-{task['seed']}.json"
        path.write_text(task["scene_json"])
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


def progress(done: int, total: int, started: float) -> None:
    if sys.stderr.isatty():
        sys.stderr.write(f"\r  follow-bench [{'#' * int(40 * done / total):<40}] {done}/{total}  {time.monotonic() - started:6.1f} s")
    elif done == total or done % max(1, total // 10) == 0:
        sys.stderr.write(f"  follow-bench {done}/{total} runs, {time.monotonic() - started:.0f} s\n")
    sys.stderr.flush()


def run_tasks(tasks: list[dict], dask: str | None = None, workers: int | None = None) -> list[dict]:
    """Every task's row, in task order: serially, or on a Dask cluster (a LocalCluster for
    "local", else the scheduler at that address)."""
    started = time.monotonic()
    if dask is None:
        rows = []
        for task in tasks:
            rows.append(run_task(task))
            progress(len(rows), len(tasks), started)
        if sys.stderr.isatty():
            sys.stderr.write("\n")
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
            progress(n, len(tasks), started)
        if sys.stderr.isatty():
            sys.stderr.write("\n")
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
                f"| {worst('min_clearance', ok, np.nanmin):.3f} / {np.percentile([r['clearance_p5'] for r in ok], 5):.3f} "
                f"| {worst('min_barrier', ok, np.nanmin):.4f} "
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=50, help="seeds per family (default 50: 650 runs per method)")
    parser.add_argument("--stop", type=float, default=60.0, help="simulated seconds per run")
    parser.add_argument("--families", default=",".join(families.FAMILIES), help="comma-separated families")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench"), help="directory for bench.csv and bench.md")
    parser.add_argument("--dask", default=None, help='"local" for a LocalCluster, or a scheduler address')
    parser.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    parser.add_argument("--no-ablation", action="store_true", help="skip the seed-000-method runs")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a PersonFollowing start value for the filter runs (repeatable), e.g. --set cbf_rate=5")
    args = parser.parse_args(argv)
    subprocess.run(["cargo", "build", "--release", "-q", "--bin", "scene-gen"], cwd=ROOT, check=True)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    kinds = args.families.split(",")
    unknown = [k for k in kinds if k not in families.FAMILIES]
    if unknown:
        parser.error(f"unknown families {unknown}; the families are {', '.join(families.FAMILIES)}")
    overrides = {}
    for item in args.set:
        name, _, value = item.partition("=")
        overrides[name] = json.loads(value) if value not in ("trail", "behind") else value
    started = time.monotonic()
    rows = run_tasks(tasks_for(kinds, args.seeds, args.stop, not args.no_ablation, overrides), args.dask, args.workers)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(out / "bench.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    text = summary(rows) + "\n\n" + table(rows, kinds)
    (out / "bench.md").write_text(text + "\n")
    print(text)
    print(f"wrote {out / 'bench.csv'} and {out / 'bench.md'} ({time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
