"""The SSP package of the closed loop, generated from `wiring/person_following.json`:
`dist/PersonFollowing.ssp` holds SystemStructure.ssd (a component per unit: the four FMUs, their
connectors and the 64 connections), the four FMI 2 FMUs in resources/, and a parameter-value file with the default
scenario's start values (scene, person seed, the drone's start pose at the scenario's setpoint,
and every --set), bound at the system level with component-qualified names ("Quadrotor.x").

    python -m quadfmu.cli.ssp [--out dist/PersonFollowing.ssp] [--run 30] [--scene S] [--set NAME=VALUE]

`simulate` runs the package through fmpy's own SSP master (`fmpy.ssp.simulation.simulate_ssp`),
which differs from ours: it steps every FMU with the outputs of the previous step (Jacobi), and
it starts every connector at 0 (so the first step sees a zero quaternion, which the sensors and
the controller read as level with a logged Warning).
"""

from __future__ import annotations

import pathlib
import sys

from quadfmu import DIST
from quadfmu.cli import options
from quadfmu.sim.ssp import build, simulate


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.ssp")
    options.add_scenario_options(p)
    p.add_argument("--out", default=str(DIST / "PersonFollowing.ssp"), help="the SSP file to write")
    p.add_argument("--run", type=float, default=0.0, help="also run it through fmpy's SSP master for this long [s] (0: do not)")
    args = p.parse_args(argv)
    scenario = options.scenario(args)
    path = build(pathlib.Path(args.out), scenario)
    print(f"wrote {path} (scenario {scenario.label()})")
    if args.run > 0:
        r = simulate(path, args.run)
        print(f"fmpy's SSP master: {len(r)} rows, drone at t = {r['time'][-1]:.3f} s: "
              f"({r['Quadrotor.x'][-1]:.3f}, {r['Quadrotor.y'][-1]:.3f}, {r['Quadrotor.z'][-1]:.3f}) m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
