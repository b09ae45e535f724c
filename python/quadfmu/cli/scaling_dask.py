"""The Dask sweep's scaling (issue 22 item 5): a follow-bench task list serially, then on fresh
LocalClusters of 1 and 2 single-threaded workers (speed-up, start-up, the rows checked equal to
the serial rows), the per-task overhead of each cluster from trivial tasks, and an Amdahl-style
estimate for a 64-core cluster from those figures.

    python -m quadfmu.cli.scaling_dask [--families open,forest-sparse,slalom,door,corridor]
        [--seeds 13] [--stop 60] [--workers 1,2] [--trivial 2000] [--cores 64]
        [--out results/scaling_dask.md] [--quick]

The default task list takes about a minute serially. `--quick` is the smoke run of
py-tests/test_scaling_dask.py (one family, one seed, 4 s runs, 100 trivial tasks): the same
tables, not a measurement.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys

from quadfmu import ROOT
from quadfmu.bench import families
from quadfmu.bench.follow_bench import tasks_for
from quadfmu.bench.scaling_dask import measure, render
from quadfmu.cli import options

DEFAULT_FAMILIES = "open,forest-sparse,slalom,door,corridor"
#: follow-bench's defaults (python -m quadfmu.cli.bench): every family, 50 seeds, both methods, 60 s
FULL_SEEDS, FULL_STOP = 50, 60.0


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.scaling_dask")
    p.add_argument("--families", default=DEFAULT_FAMILIES, help="comma-separated follow-bench families")
    p.add_argument("--seeds", type=int, default=13, help="seeds per family (both methods each)")
    p.add_argument("--stop", type=float, default=60.0, help="simulated time per run [s]")
    p.add_argument("--workers", default="1,2", help="comma-separated LocalCluster sizes")
    p.add_argument("--trivial", type=int, default=2000, help="trivial tasks per batch for the overhead")
    p.add_argument("--cores", type=int, default=64, help="the cluster size of the estimate")
    p.add_argument("--out", default=str(ROOT / "results" / "scaling_dask.md"), help="the Markdown file")
    p.add_argument("--quick", action="store_true", help="a smoke run: open, 1 seed, 4 s, 100 trivial tasks")
    args = p.parse_args(argv)
    if args.quick:
        args.families, args.seeds, args.stop, args.trivial = "open", 1, 4.0, 100
    kinds = args.families.split(",")
    unknown = [k for k in kinds if k not in families.FAMILIES]
    if unknown:
        p.error(f"unknown families {unknown}; the families are {', '.join(families.FAMILIES)}")
    workers = [int(w) for w in args.workers.split(",")]
    if not (ROOT / "target" / "release" / "scene-gen").is_file():
        subprocess.run(["cargo", "build", "--release", "-q", "--bin", "scene-gen"], cwd=ROOT, check=True)
    tasks = tasks_for(kinds, args.seeds, args.stop)
    m = measure(tasks, workers, args.trivial)
    m.families, m.seeds, m.stop = kinds, args.seeds, args.stop
    full = len(families.FAMILIES) * FULL_SEEDS * 2
    text = render(m, [
        (f"this task list ({args.stop:g} s runs)", m.tasks, m.per_task),
        (f"follow-bench's defaults ({len(families.FAMILIES)} families x {FULL_SEEDS} seeds x 2 methods, "
         f"{FULL_STOP:g} s; c scaled by {FULL_STOP:g} / {args.stop:g})", full, m.per_task * FULL_STOP / args.stop),
    ], args.cores)
    if args.quick:
        text = "(--quick: a smoke run, not a measurement)\n\n" + text
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    print(text)
    print(f"wrote {out}")
    return 0 if all(r.identical for r in m.clusters) else 1


if __name__ == "__main__":
    sys.exit(main())
