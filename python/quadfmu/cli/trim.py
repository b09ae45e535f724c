"""Operating points of the closed loop (Quadrotor + FollowController, and the ProximitySensors
when there is a scene), found by a Newton solve on the FMUs' own derivatives in Model Exchange.

A trim is a steady motion: hover, straight following at constant speed, or a coordinated turn
(the person walks a circle, everything turns rigidly at the person's yaw rate). The unknowns are
the attitude (the quaternion's vector part), the four rotor speeds, the controller's states (as
its modelDescription lists them) and the drone's position (or, for a point at a given distance
from a wall, the person's lateral position instead of the drone's). The residuals are every
derivative that must vanish in the frame turning with the motion: the acceleration minus the
centripetal one, the body-rate derivatives, the rotor-speed derivatives and the controller's
state derivatives.

    python -m quadfmu.cli.trim
"""

from __future__ import annotations

import sys

from quadfmu.analysis.trim import CONTROLLER_STATES, ROTOR_SPEEDS, following, hover, trim, turn
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    options.parser(__doc__, "python -m quadfmu.cli.trim").parse_args(argv)
    for motion in (hover(), following(), turn()):
        op = trim(motion)
        p = op.plant
        print(f"{motion.name:24s} residual {op.residual:.1e}  position ({p['x']:.4f}, {p['y']:.4f}, {p['z']:.4f}) m  "
              f"rotors {', '.join(f'{p[n]:.2f}' for n in ROTOR_SPEEDS)} rad/s  "
              + "  ".join(f"{n} {op.controller[n]:.4f}" for n in CONTROLLER_STATES))
    return 0


if __name__ == "__main__":
    sys.exit(main())
