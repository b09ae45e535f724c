"""The main job's default scenario: seed 000's setting (follow 1.2 m behind at 1.5 m) through a
bundled cluttered scene, as a four-FMU co-simulation through fmpy; prints the metrics and writes
the CSV and the figures into results/.

    python -m quadfmu.run [--scene forest-sparse] [--version fmi3] [--stop 36] [--out results]
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time

from . import ROOT
from .cosim import CoSimulation
from .figures import figures
from .metrics import metrics, table
from .scenes import scene_data

DEFAULT_SCENE = "forest-sparse"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=DEFAULT_SCENE)
    parser.add_argument("--version", default="fmi3", choices=["fmi2", "fmi3"])
    parser.add_argument("--stop", type=float, default=36.0)
    parser.add_argument("--out", default=str(ROOT / "results"))
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"default scenario: {args.scene}, four FMUs ({args.version}, Co-Simulation), step 2 ms, {args.stop} s")
    started = time.monotonic()
    sim = CoSimulation({"scene": args.scene}, version=args.version)
    r = sim.run(args.stop)
    sim.close()
    wall = time.monotonic() - started
    values = metrics(r)
    print(table(values))
    print(f"  wall time {wall:.1f} s for {args.stop} s simulated")
    import numpy as np

    header = ",".join(r.dtype.names)
    np.savetxt(out / "run.csv", np.column_stack([r[n] for n in r.dtype.names]), delimiter=",", header=header, comments="")
    (out / "metrics.txt").write_text(table(values) + "\n")
    written = figures(r, scene_data(args.scene), out)
    print("wrote", ", ".join(str(p.relative_to(out.parent)) if p.is_relative_to(out.parent) else str(p) for p in [out / "run.csv", out / "metrics.txt", *written]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
