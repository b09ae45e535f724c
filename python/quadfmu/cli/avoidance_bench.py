"""follow-bench's avoidance-method ablation: vortex / fuzzy-sections / apf, each with the safety
filter on and off, on follow-bench's families (open and forest-sparse by default), through
PersonFollowing (docs/follow-bench.md, "Avoidance-method ablation").

    python -m quadfmu.cli.avoidance_bench [--seeds 50] [--families open,forest-sparse] [--stop 60]
                                          [--out results/avoidance-bench] [--dask local|ADDRESS] [--workers 2]

Writes avoidance.csv and avoidance.md into --out. Not part of the default test run.
"""

from __future__ import annotations

import csv
import subprocess
import sys
import time

from quadfmu import ROOT
from quadfmu.bench import avoidance_ablation, families
from quadfmu.bench.follow_bench import run_tasks
from quadfmu.cli import options


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.avoidance_bench")
    p.add_argument("--seeds", type=int, default=50, help="seeds per family")
    p.add_argument("--stop", type=float, default=60.0, help="simulated time per run [s]")
    p.add_argument("--families", default=",".join(avoidance_ablation.FAMILIES), help="comma-separated families")
    p.add_argument("--out", default=str(ROOT / "results" / "avoidance-bench"), help="folder for avoidance.csv and .md")
    p.add_argument("--force", action="store_true", help="write into --out even when it already holds files")
    p.add_argument("--dask", default=None, help='"local" for a LocalCluster, or a scheduler address (default: serial)')
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    args = p.parse_args(argv)
    kinds = args.families.split(",")
    unknown = [k for k in kinds if k not in families.FAMILIES]
    if unknown:
        p.error(f"unknown families {unknown}; the families are {', '.join(families.FAMILIES)}")
    out = options.output_folder(args.out, "avoidance-bench", args.force)
    subprocess.run(["cargo", "build", "--release", "-q", "--bin", "scene-gen"], cwd=ROOT, check=True)
    started = time.monotonic()
    rows = run_tasks(avoidance_ablation.tasks_for(kinds, args.seeds, args.stop), args.dask, args.workers)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(out / "avoidance.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    text = avoidance_ablation.render(rows, kinds)
    (out / "avoidance.md").write_text(text)
    print(text)
    print(f"wrote {out / 'avoidance.csv'} and {out / 'avoidance.md'} ({time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
