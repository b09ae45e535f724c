"""follow-bench: the bundled scene kinds x seeds x heuristics on/off through PersonFollowing.

    python -m quadfmu.bench [--seeds 20] [--stop 40] [--out results/bench] [--dask local|ADDRESS] [--workers 2]

Without --dask the runs go one after the other. `--dask local` starts a dask.distributed
LocalCluster (one single-threaded worker process per core, or --workers); `--dask
tcp://host:8786` sends the same tasks to an existing Dask scheduler. Each task carries its
scene as JSON text, so workers need only the quadfmu package and its built FMUs (the same
checkout), not this machine's temporary files. The rows come back in the serial order, so the
CSV and the table are the same either way.

The seed varies the person's start and goal (shifted by up to 4 m north/south) and, for the
forests, the layout (scene-gen with that seed). Each run records the PersonFollowing outputs
and reduces them to the metrics; the table has one row per scene and heuristics setting.
Success = no collision, the person arrived, and the drone ends within 2 m of the person.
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

from . import ROOT, fmu_path

SCENES = ["open", "forest-sparse", "forest-dense", "corridor", "city"]
GENERATOR = {"forest-sparse": ["forest", "0.03", "1.5", "0.3", "0.5"], "forest-dense": ["forest", "0.125", "0.8", "0.5", "0.7"]}


def scene_for(kind: str, seed: int, directory: pathlib.Path) -> pathlib.Path:
    """The scene of one bench run, written to `directory`."""
    if kind in GENERATOR:
        text = subprocess.run([str(ROOT / "target" / "release" / "scene-gen"), *GENERATOR[kind], str(seed)],
                              check=True, capture_output=True, text=True).stdout
        scene = json.loads(text)
        scene["name"] = kind
    else:
        scene = json.loads((ROOT / "scenes" / f"{kind}.json").read_text())
    rng = np.random.default_rng(seed)

    def clear(x, y, margin=1.0):
        return all(math.hypot(x - o["center"][0], y - o["center"][1]) - o["radius"] >= margin
                   for o in scene["obstacles"] if o["type"] == "cylinder")

    shift = [0.0, 0.0]
    if kind in ("open", "forest-sparse", "forest-dense"):
        # draw shifts until start, drone start and goal are 1 m clear (20 tries, else no shift)
        for _ in range(20):
            a, b = float(rng.uniform(-4, 4)), float(rng.uniform(-4, 4))
            (sx, sy), (gx, gy) = scene["person"]["start"], scene["person"]["goal"]
            if clear(sx, sy + a) and clear(scene["drone"]["start"][0], scene["drone"]["start"][1] + a) and clear(gx, gy + b):
                shift = [a, b]
                break
    scene["person"]["start"][1] += shift[0]
    scene["person"]["goal"][1] += shift[1]
    scene["drone"]["start"][1] += shift[0]
    path = directory / f"{kind}-{seed}.json"
    path.write_text(json.dumps(scene))
    return path


def density_and_gap(scene: dict) -> tuple[float, float]:
    b = scene["bounds"]
    area = (b["max"][0] - b["min"][0]) * (b["max"][1] - b["min"][1])
    pillars = [(o["center"][0], o["center"][1], o["radius"]) for o in scene["obstacles"] if o["type"] == "cylinder"]
    gaps = [math.hypot(a[0] - c[0], a[1] - c[1]) - a[2] - c[2] for i, a in enumerate(pillars) for c in pillars[i + 1:]]
    return len(scene["obstacles"]) / area, (min(gaps) if gaps else float("nan"))


def run_one(scene_path: pathlib.Path, heuristics: bool, stop: float) -> dict[str, float]:
    from fmpy import simulate_fmu

    flags = {name: heuristics for name in ("blending", "hysteresis", "smoothing", "saturation")}
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=stop, step_size=0.01, output_interval=0.01,
                     start_values={"scene": str(scene_path), "person_seed": 5678, **flags},
                     output=["x", "y", "roll", "pitch", "person_x", "person_y", "follow_error", "clearance",
                             "min_clearance", "time_below_threshold", "avoidance_switches", "collision", "arrived",
                             "longest_saturation", "last_avoidance_time"])
    late = r["time"] >= 5.0
    e = r["follow_error"][late]
    c = r["clearance"]
    end = math.hypot(r["x"][-1] - r["person_x"][-1], r["y"][-1] - r["person_y"][-1])
    # recovery: from the last avoidance activity until the follow error stays below 0.1 m
    last = r["last_avoidance_time"][-1]
    after = r["time"] >= last
    settled = np.flatnonzero(after & (r["follow_error"] >= 0.1))
    recovery = 0.0 if last < 0 or not len(settled) else float(r["time"][settled[-1]] - last)
    drone_path = np.hypot(np.diff(r["x"]), np.diff(r["y"])).sum()
    person_path = np.hypot(np.diff(r["person_x"]), np.diff(r["person_y"])).sum()
    return {
        "success": float(not r["collision"][-1] and r["arrived"][-1] and end < 2.0),
        "collision": float(r["collision"][-1]),
        "follow_error_mean": float(np.mean(e)),
        "follow_error_rms": float(np.sqrt(np.mean(e**2))),
        "follow_error_max": float(np.max(e)),
        "min_clearance": float(r["min_clearance"][-1]),
        "clearance_p5": float(np.percentile(c, 5)),
        "time_below_threshold": float(r["time_below_threshold"][-1]),
        "roll_pitch_peak_deg": float(np.degrees(max(np.max(np.abs(r["roll"])), np.max(np.abs(r["pitch"]))))),
        "avoidance_switches": float(r["avoidance_switches"][-1]),
        "path_length_ratio": float(drone_path / person_path) if person_path > 0 else float("nan"),
        "recovery_s": recovery,
        "longest_saturation_s": float(r["longest_saturation"][-1]),
    }


def run_task(task: dict) -> dict:
    """One bench run (a Dask task): the scene JSON is written to a private temporary file."""
    with tempfile.TemporaryDirectory(prefix="follow-bench-task-") as directory:
        path = pathlib.Path(directory) / f"{task['scene']}-{task['seed']}.json"
        path.write_text(task["scene_json"])
        try:
            m = run_one(path, task["heuristics"], task["stop"])
        except Exception as error:  # an FMU error (e.g. no path for this seed) is a failed run
            m = {"success": 0.0, "error": str(error)[:80]}
    return {"scene": task["scene"], "seed": task["seed"], "heuristics": "on" if task["heuristics"] else "off",
            "density": task["density"], "min_gap": task["min_gap"], **m}


def tasks_for(kinds: list[str], seeds: int, stop: float) -> list[dict]:
    directory = pathlib.Path(tempfile.mkdtemp(prefix="follow-bench-"))
    tasks = []
    for kind in kinds:
        for seed in range(1, seeds + 1):
            path = scene_for(kind, seed, directory)
            text = path.read_text()
            density, gap = density_and_gap(json.loads(text))
            for heuristics in (True, False):
                tasks.append({"scene": kind, "seed": seed, "heuristics": heuristics, "stop": stop,
                              "scene_json": text, "density": density, "min_gap": gap})
    return tasks


def progress(done: int, total: int, started: float) -> None:
    sys.stderr.write(f"\r  follow-bench [{'#' * int(40 * done / total):<40}] {done}/{total}  {time.monotonic() - started:6.1f} s")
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
        sys.stderr.write("\n")
        return [r for r in rows if r is not None]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--stop", type=float, default=40.0)
    parser.add_argument("--scenes", default=",".join(SCENES))
    parser.add_argument("--out", default=str(ROOT / "results" / "bench"))
    parser.add_argument("--dask", default=None, help='"local" for a LocalCluster, or a scheduler address')
    parser.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    args = parser.parse_args(argv)
    subprocess.run(["cargo", "build", "--release", "-q", "--bin", "scene-gen"], cwd=ROOT, check=True)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    kinds = args.scenes.split(",")
    started = time.monotonic()
    rows = run_tasks(tasks_for(kinds, args.seeds, args.stop), args.dask, args.workers)
    keys = sorted({k for r in rows for k in r}, key=lambda k: list(rows[0]).index(k) if k in rows[0] else 99)
    with open(out / "bench.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    lines = ["| scene | heuristics | runs | success | collisions | follow error mean / RMS / max [m] | min clearance min / 5th pct [m] | time below 0.3 m [s] | roll/pitch peak [deg] | switches | path ratio | recovery max [s] | longest saturation [s] | density [1/m²] | min gap [m] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for kind in kinds:
        for h in ("on", "off"):
            group = [r for r in rows if r["scene"] == kind and r["heuristics"] == h and "follow_error_mean" in r]
            runs = [r for r in rows if r["scene"] == kind and r["heuristics"] == h]
            if not group:
                lines.append(f"| {kind} | {h} | {len(runs)} | 0 | - | - | - | - | - | - | - | - | - | - | - |")
                continue
            mean = lambda k: float(np.mean([r[k] for r in group]))  # noqa: E731
            worst = lambda k: float(np.max([r[k] for r in group]))  # noqa: E731
            lines.append(
                f"| {kind} | {h} | {len(runs)} | {sum(r['success'] for r in runs):.0f} | {sum(r['collision'] for r in group):.0f} "
                f"| {mean('follow_error_mean'):.3f} / {mean('follow_error_rms'):.3f} / {worst('follow_error_max'):.3f} "
                f"| {min(r['min_clearance'] for r in group):.3f} / {np.percentile([r['clearance_p5'] for r in group], 5):.3f} "
                f"| {mean('time_below_threshold'):.2f} | {worst('roll_pitch_peak_deg'):.1f} | {mean('avoidance_switches'):.1f} "
                f"| {mean('path_length_ratio'):.3f} | {worst('recovery_s'):.2f} | {worst('longest_saturation_s'):.3f} "
                f"| {group[0]['density']:.4f} | {mean('min_gap'):.2f} |")
    table = "\n".join(lines)
    (out / "bench.md").write_text(table + "\n")
    print(table)
    print(f"wrote {out / 'bench.csv'} and {out / 'bench.md'} ({time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
