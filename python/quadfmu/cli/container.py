"""The closed loop as an fmpy container FMU, generated from `wiring/person_following.json`:
`dist/fmi3/PersonFollowingContainer.fmu` nests the four FMI 3 FMUs and runs them with fmpy's
container runtime (`fmpy.container_fmu`), which orders the exchange its own way: at each step it
copies every connection from the previous step's outputs and then steps the FMUs in the wiring
order (Jacobi), unlike our Gauss-Seidel master.

The container exposes the scenario's start values as parameters (the drone's start pose at the
scenario's setpoint, the person's seed, every --set), and, as outputs, the drone's pose, the
person's position and the clearance. The runtime cannot set Strings, so the scene and any String
setting must be the FMUs' start values (forest-sparse); another one is refused.

    python -m quadfmu.cli.container [--out dist/fmi3/PersonFollowingContainer.fmu] [--set NAME=VALUE]
"""

from __future__ import annotations

import pathlib
import sys

from quadfmu.cli import options
from quadfmu.sim.container import OUT, build


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.container")
    options.add_scenario_options(p)
    p.add_argument("--out", default=str(OUT), help="the container FMU to write")
    args = p.parse_args(argv)
    scenario = options.scenario(args)
    print(f"wrote {build(pathlib.Path(args.out), scenario)} (scenario {scenario.label()})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
