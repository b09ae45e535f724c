"""What our FMUs add on top of fmpy: the co-simulation master over fmpy (`quadfmu.sim.cosim`) on the
default scenario, against the same loop over trivial FMUs; for the default loop and the tracked one
(FollowController guiding a CascadeTracker).

    python -m quadfmu.cli.floor [--seconds 5] [--out results/floor.md]

The trivial FMU (`benches/fmpy_floor/trivial.c`, compiled here with the FMI 3 headers that
fmpy ships) keeps what is set and returns it, and its doStep computes nothing. Each of our four
FMUs gets a twin: the same .fmu with its binary replaced by the trivial one, so the master
makes exactly the same calls with the same value references. The difference between the two
wall times is what our FMUs cost inside fmpy's loop.
"""

from __future__ import annotations

import sys

from quadfmu.bench.floor import report
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    return options.report_main(argv, __doc__, 5.0, "floor.md", report)


if __name__ == "__main__":
    sys.exit(main())
