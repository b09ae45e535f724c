"""Stability margins of every tracking-family member, from the linearized FMUs.

Each member of dist/manifest.json whose identifier ends with "Tracker" is trimmed around the
Quadrotor (quadfmu.analysis.trim.tracker) at hover (the reference at the vehicle's position, at
rest) and in straight level flight at 1.5 m/s along x (in the frame moving with the reference;
the plant's drag trimmed by a tilt), with its wrench estimator off and on (on, its 12 states
are part of the law's linear model; off, they hold and are left out). Then the loops are
analysed as `python -m quadfmu.cli.loops` does for FollowController (quadfmu.analysis.loops):
2 ms sample-and-hold, motor lag, cuts at the plant input in the law's wrench coordinates and
at the position measurements x, y, z. Writes <out>/family-margins.md and prints it.

    python -m quadfmu.cli.family_margins [--out results] [--version fmi3]
"""

from __future__ import annotations

import pathlib
import sys
import time

from quadfmu import ROOT
from quadfmu.analysis.family import analyse_member, members, points, report
from quadfmu.cli import options


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.family_margins")
    p.add_argument("--out", default=str(ROOT / "results"), help="folder for family-margins.md")
    p.add_argument("--version", default="fmi3", choices=["fmi2", "fmi3"], help="the FMI version of the FMUs")
    args = p.parse_args(argv)
    start = time.monotonic()
    results = []
    for member in members():
        for estimator in (False, True):
            for motion in points():
                r = analyse_member(member, estimator, motion, args.version)
                print(f"{member}, {r.label}: trim residual {r.point.residual:.1e}, mixer fit {r.model.mixer_residual:.1e}, "
                      f"largest closed-loop pole {r.largest_pole:.6f}", file=sys.stderr)
                results.append(r)
    text = report(results)
    print(text)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "family-margins.md").write_text(text + "\n")
    print(f"wrote {out / 'family-margins.md'} in {time.monotonic() - start:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
