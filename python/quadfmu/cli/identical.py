"""Compare two builds' closed loops byte for byte: PersonFollowing (FMI 3, CS) on one scene of
every follow-bench family in three settings (default, seed 000's method, "x" layout), every
output at every 2 ms step.

    python -m quadfmu.cli.identical OLD_DIST NEW_DIST [--seed 0] [--stop 20]

OLD_DIST and NEW_DIST are `dist/` folders (e.g. a clean clone of the previous commit, built
with `cargo run --release -p fmu-build`). Exit status 1 when any family differs.
"""

from __future__ import annotations

import pathlib
import sys

from quadfmu.bench.identical import MODEL, compare
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    parser = options.parser(__doc__, "python -m quadfmu.cli.identical")
    parser.add_argument("old", type=pathlib.Path, help="the reference build's dist/ folder")
    parser.add_argument("new", type=pathlib.Path, help="the build to check, its dist/ folder")
    parser.add_argument("--seed", type=int, default=0, help="scene seed of every family")
    parser.add_argument("--stop", type=float, default=20.0, help="simulated time of each run [s]")
    args = parser.parse_args(argv)
    fmus = [folder / "fmi3" / f"{MODEL}.fmu" for folder in (args.old, args.new)]
    report = compare(*fmus, args.seed, args.stop)
    for family, first in report.items():
        print(f"  {family:26s} {'identical' if first is None else f'DIFFERS from byte {first}'}")
    same = sum(first is None for first in report.values())
    print(f"{same} of {len(report)} runs (family, setting) bit-identical over {args.stop:g} s")
    return 0 if same == len(report) else 1


if __name__ == "__main__":
    sys.exit(main())
