"""Seed 002's learning curves: trains the virtual leader's Q-learning on the seed's grid and scene
with the seed's parameters for each seed (`examples/q_learning_curve.rs`, built in release), writes
its CSVs into OUT and plots the total reward per episode (OUT/learning-curve.png).

    python -m quadfmu.cli.learning_curve                       # seeds 1 2 3 into results/q-learning
    python -m quadfmu.cli.learning_curve --out docs/figures/q-learning --seeds 1 2 3
"""

from __future__ import annotations

import pathlib
import subprocess
import sys

from quadfmu import ROOT
from quadfmu.cli import options
from quadfmu.report.learning_curve import learning_curve_figure


def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.learning_curve")
    p.add_argument("--out", default="results/q-learning", help="the folder for the CSVs and the figure")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3], help="the training seeds")
    args = p.parse_args(argv)
    out = pathlib.Path(args.out).resolve()
    subprocess.run(["cargo", "build", "--quiet", "--release", "--example", "q_learning_curve"], cwd=ROOT, check=True)
    binary = ROOT / "target" / "release" / "examples" / "q_learning_curve"
    subprocess.run([str(binary), str(out), *map(str, args.seeds)], check=True)
    print(learning_curve_figure(out, out / "learning-curve.png", args.seeds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
