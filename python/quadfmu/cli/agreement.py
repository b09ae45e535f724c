"""The default scenario run five ways, and how far the drone trajectories drift apart over 30 s:
our four-FMU master (FMI 2 and FMI 3), the PersonFollowing FMU (FMI 2 and FMI 3), the SSP
package through fmpy's SSP master and the container FMU through fmpy.

    python -m quadfmu.cli.agreement [--stop 30]

Our master and PersonFollowing use the same step (2 ms) and the same Gauss-Seidel order, so they
should agree to round-off; fmpy's SSP master and the container runtime step every FMU with the
previous step's outputs (Jacobi: one extra step of delay on every connection, 2 ms) and start
differently, so they agree only to within that delay's effect.
"""

from __future__ import annotations

import sys

from quadfmu.bench.agreement import container, four_fmus, gap, person_following, ssp
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    parser = options.parser(__doc__, "python -m quadfmu.cli.agreement")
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
