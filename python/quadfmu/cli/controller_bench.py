"""controller-bench: every tracking-family member x disturbance x wrench estimator off/on over seed
001's scenarios and the open-field person following (quadfmu.bench.controller_bench; the columns:
docs/controller-bench.md).

    python -m quadfmu.cli.controller_bench [--quick] [--out results/controller-bench] [--workers 2]
                                           [--compute-margins]

Writes <out>/controller-bench.csv, <out>/controller-bench.md and <out>/figures/*.png, and prints
each law's margins (docs/family-margins.md's tables, or --compute-margins to run
quadfmu.analysis.family again, several minutes). --quick flies a small subset (under a minute).
"""

from __future__ import annotations

import csv
import sys
import time

from quadfmu import ROOT
from quadfmu.bench import controller_bench as bench
from quadfmu.cli import options
from quadfmu.report import controller_figures as figs


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.controller_bench")
    p.add_argument("--quick", action="store_true", help="a small subset of the runs (under a minute)")
    p.add_argument("--out", default=str(ROOT / "results" / "controller-bench"), help="output folder")
    p.add_argument("--force", action="store_true", help="write into --out even when it already holds files")
    p.add_argument("--workers", type=int, default=None, help="processes (default: the cores, at most 2)")
    p.add_argument("--compute-margins", action="store_true", help="run the margin analysis instead of reading docs/family-margins.md")
    args = p.parse_args(argv)
    out = options.output_folder(args.out, "controller-bench", args.force)
    started = time.monotonic()
    plan = bench.tasks(args.quick)
    print(f"controller-bench: {len(plan)} runs", file=sys.stderr)
    rows = bench.run_all(plan, args.workers, report=lambda s: print(s, file=sys.stderr))
    seconds = time.monotonic() - started
    with open(out / "controller-bench.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=bench.COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    written = figs.comparison_figure(rows, figures, bench.REPRESENTATIVE)
    for row in rows:
        if "record" in row:
            mission = bench.MISSIONS[row["scenario"]]
            written += figs.run_figures(row, figures, bool(mission.goal), mission.boundary,
                                        lambda t, d=row["disturbance"]: bench.disturbance_at(d, t))
    if args.compute_margins:
        from quadfmu.analysis.family import analyse_member, members, points, report

        margins = report([analyse_member(m, est, motion) for m in members() for est in (False, True) for motion in points()])
    else:
        margins = bench.published_margins()
    (out / "controller-bench.md").write_text(bench.render(rows, seconds, margins))
    print(bench.verdict(rows))
    print(bench.table(rows))
    print("\n" + margins)
    print(f"wrote {out / 'controller-bench.csv'}, {out / 'controller-bench.md'} and {len(written)} figures "
          f"({time.monotonic() - started:.0f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
