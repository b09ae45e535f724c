"""follow-bench: the scene families x seeds, with the safety filter on and, as the ablation,
seed 000's method alone, through PersonFollowing.

    python -m quadfmu.cli.bench [--seeds 50] [--families a,b] [--stop 60] [--out results/bench]
                            [--dask local|ADDRESS] [--workers 2] [--no-ablation]

Families and their layouts: `quadfmu.bench.families` (every layout, route and person speed varies with
the seed). Odd seeds fly with 1 cm range noise and 5 % ray dropout. Each run is labelled
passable or impassable for the drone by `quadfmu.bench.traversable` at body radius + safety margin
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

import csv
import pathlib
import subprocess
import sys
import time

from quadfmu import ROOT
from quadfmu.bench import families
from quadfmu.bench.follow_bench import read_rows, render, run_tasks, tasks_for
from quadfmu.cli import options
from quadfmu.sim.parameters import parameters, parse_settings


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.bench")
    p.add_argument("--seeds", type=int, default=50, help="seeds per family (50: 650 runs per method)")
    p.add_argument("--stop", type=float, default=60.0, help="simulated time per run [s]")
    p.add_argument("--families", default=",".join(families.FAMILIES), help="comma-separated families")
    p.add_argument("--out", default=str(ROOT / "results" / "bench"), help="folder for bench.csv and bench.md")
    p.add_argument("--force", action="store_true", help="write into --out even when it already holds files")
    p.add_argument("--dask", default=None, help='"local" for a LocalCluster, or a scheduler address (default: serial runs)')
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--no-ablation", action="store_true", help="skip the seed-000-method runs")
    options.add_set_option(p, "PersonFollowing (docs/fmus/PersonFollowing.md), for the filter runs",
                       "--set cbf_rate=5 --set follow_dist=2")
    p.add_argument("--from-csv", default=None, metavar="BENCH_CSV",
                   help="no runs: re-render bench.md from a stored bench.csv (rows in their stored order)")
    args = p.parse_args(argv)
    kinds = args.families.split(",")
    unknown = [k for k in kinds if k not in families.FAMILIES]
    if unknown:
        p.error(f"unknown families {unknown}; the families are {', '.join(families.FAMILIES)}")
    overrides = parse_settings(args.set, {"PersonFollowing": parameters("PersonFollowing")}).get("PersonFollowing", {})
    out = options.output_folder(args.out, "bench", args.force)
    if args.from_csv:
        rows = read_rows(pathlib.Path(args.from_csv))
        kinds = [k for k in kinds if any(r["family"] == k for r in rows)]
        (out / "bench.md").write_text(render(rows, kinds))
        print(f"wrote {out / 'bench.md'} from {args.from_csv} ({len(rows)} rows)")
        return 0
    subprocess.run(["cargo", "build", "--release", "-q", "--bin", "scene-gen"], cwd=ROOT, check=True)
    started = time.monotonic()
    rows = run_tasks(tasks_for(kinds, args.seeds, args.stop, not args.no_ablation, overrides), args.dask, args.workers)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(out / "bench.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    text = render(rows, kinds)
    (out / "bench.md").write_text(text)
    print(text)
    print(f"wrote {out / 'bench.csv'} and {out / 'bench.md'} ({time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
