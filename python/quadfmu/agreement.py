"""The default scenario run five ways, and how far the drone trajectories drift apart over 30 s:
our four-FMU master (FMI 2 and FMI 3), the PersonFollowing FMU (FMI 2 and FMI 3), the SSP
package through fmpy's SSP master and the container FMU through fmpy.

    python -m quadfmu.agreement [--stop 30]

Our master and PersonFollowing use the same step (2 ms) and the same Gauss-Seidel order, so they
should agree to round-off; fmpy's SSP master and the container runtime step every FMU with the
previous step's outputs (Jacobi: one extra step of delay on every connection, 2 ms) and start
differently, so they agree only to within that delay's effect.
"""

from __future__ import annotations

import sys

import numpy as np

from . import cli, fmu_path
from .cosim import CoSimulation
from .ssp import DEFAULT_SCENARIO
from .wiring import load

AXES = ("x", "y", "z")


def _trajectory(times, columns) -> dict:
    return {"time": np.round(np.asarray(times, dtype=float), 9), **{a: np.asarray(c, dtype=float) for a, c in zip(AXES, columns)}}


def four_fmus(version: str, stop: float) -> dict:
    sim = CoSimulation(DEFAULT_SCENARIO, version=version)
    r = sim.run(stop, progress=False)
    sim.close()
    return _trajectory(r["time"], [r[f"Quadrotor.{a}"] for a in AXES])


def person_following(version: str, stop: float) -> dict:
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmu_path("PersonFollowing", version)), stop_time=stop, step_size=0.01, output_interval=0.01,
                     start_values={"scene": DEFAULT_SCENARIO.scene}, output=list(AXES))
    return _trajectory(r["time"], [r[a] for a in AXES])


def ssp(stop: float) -> dict:
    from . import ssp as package

    r = package.simulate(package.build(), stop)
    # fmpy's SSP master labels each row with the time at the start of the step it just took
    return _trajectory(r["time"] + load().step, [r[f"Quadrotor.{a}"] for a in AXES])


def container(stop: float) -> dict:
    from fmpy import simulate_fmu

    from . import container as package

    r = simulate_fmu(str(package.build()), stop_time=stop, output_interval=0.01)
    return _trajectory(r["time"], [r[f"Quadrotor.{a}"] for a in AXES])


def gap(a: dict, b: dict) -> float:
    """The largest distance between the two drone positions at their common times."""
    common, ia, ib = np.intersect1d(a["time"], b["time"], return_indices=True)
    if len(common) < 10:
        raise ValueError("the two runs share fewer than 10 output times")
    d = np.sqrt(sum((a[x][ia] - b[x][ib]) ** 2 for x in AXES))
    return float(np.max(d))


def main(argv: list[str] | None = None) -> int:
    parser = cli.parser(__doc__, "python -m quadfmu.agreement")
    parser.add_argument("--stop", type=float, default=30.0, help="simulated time of each run [s]")
    args = parser.parse_args(argv)
    reference = four_fmus("fmi3", args.stop)
    runs = {
        "four FMUs, FMI 2 (our master)": four_fmus("fmi2", args.stop),
        "PersonFollowing, FMI 2": person_following("fmi2", args.stop),
        "PersonFollowing, FMI 3": person_following("fmi3", args.stop),
        "SSP via fmpy's SSP master (FMI 2)": ssp(args.stop),
        "container FMU via fmpy (FMI 3)": container(args.stop),
    }
    print(f"max drone position gap to the four-FMU FMI 3 co-simulation over {args.stop:g} s:")
    for name, run in runs.items():
        print(f"  {name:40s} {gap(reference, run):.3e} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
