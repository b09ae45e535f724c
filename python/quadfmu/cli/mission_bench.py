"""mission-bench: seed 003's inspection missions, every co-planar law (the tracking family) on
coplanar-square and coplanar-circle, every tilting law (holocopter, NMPC) on tilting-square and
tilting-circle, nominal and under d(t) = sin(0.2 t) N on each force axis
(quadfmu.bench.mission_bench; docs/mission-bench.md).

    python -m quadfmu.cli.mission_bench [--out results/mission-bench] [--version fmi3] [--quick]
                                        [--workers 1] [--force]

Writes <out>/mission-bench.csv, <out>/mission-bench.md (the table, with seed 003's stated orders
of magnitude beside ours) and <out>/figures/*.png (errors, thrust, inputs, attitude). --quick flies
the first 4 s of each mission (a smoke test, well under a minute).
"""

from __future__ import annotations

import csv
import sys
import time

from quadfmu import ROOT
from quadfmu.bench import mission_bench as bench
from quadfmu.cli import options
from quadfmu.report.mission_figures import mission_figures


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.mission_bench")
    p.add_argument("--out", default=str(ROOT / "results" / "mission-bench"), help="output folder")
    p.add_argument("--version", choices=("fmi2", "fmi3"), default="fmi3", help="the FMI version of the FMUs flown")
    p.add_argument("--quick", action="store_true", help=f"fly the first {bench.QUICK_STOP:g} s of each mission")
    p.add_argument("--workers", type=int, default=1, help="processes")
    p.add_argument("--force", action="store_true", help="write into --out even when it already holds files")
    args = p.parse_args(argv)
    out = options.output_folder(args.out, "mission-bench", args.force)
    started = time.monotonic()
    tasks = bench.plan(args.quick)
    print(f"mission-bench: {len(tasks)} flights ({args.version})", file=sys.stderr)
    rows = bench.run_all(tasks, args.version, args.workers, report=lambda s: print(s, file=sys.stderr))
    seconds = time.monotonic() - started
    with open(out / "mission-bench.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=bench.COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    written = mission_figures(rows, figures, bench.MISSIONS["coplanar"], bench.MISSIONS["tilting"],
                              bench.coplanar_laws()[:2], bench.tilting_laws())
    (out / "mission-bench.md").write_text(bench.render(rows, seconds, args.quick, [w.name for w in written]))
    print(bench.findings(rows))
    print(bench.table(rows))
    print(f"wrote {out / 'mission-bench.csv'}, {out / 'mission-bench.md'} and {len(written)} figures "
          f"({time.monotonic() - started:.0f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
