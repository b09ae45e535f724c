"""quadfmu side by side with rotorpy 3.0.0 (PyPI), in one run on this machine.

    python -m quadfmu.cli.peers [--seconds 10] [--out results/peers.md]

Both simulators fly the same airframe (our Quadrotor's parameters, read from its
modelDescription.xml, given to rotorpy as its `quad_params`) through the same maneuver (hover
2 s at the first waypoint, then the waypoints at 1 m/s at 1.5 m altitude, then hold) with the
physics and the controller at 1 kHz:
- rotorpy: its `Multirotor` (scipy RK45 over each 1 ms step, aero on) and `SE3Control`, in
  the lean hand-written loop (trajectory, controller, vehicle step), and through its own
  `simulate()`; with the obstacle world, its collision check and an 8-ray `TwoDRangeSensor`.
- quadfmu: the Quadrotor, FollowController (and, with the world, ProximitySensors) FMUs driven
  through their FMI 3 C functions by `examples/maneuver.rs` (no Python in the loop).
The ratio is the wall time for equal simulated time. The drag differs by model: ours is
linear in the body frame, rotorpy's is rotor drag proportional to the rotor speed; the rotor
drag coefficients are set so the two agree at hover (k_d = drag / (4 w_hover)).
`same_airframe_check` flies both plants open loop with drag off and compares them.
"""

from __future__ import annotations

import sys

from quadfmu.bench.peers import report
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    return options.report_main(argv, __doc__, 10.0, "peers.md", report)


if __name__ == "__main__":
    sys.exit(main())
