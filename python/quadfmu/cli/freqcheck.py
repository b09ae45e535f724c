"""The linear loop models checked against the nonlinear FMUs: small sinusoids injected at the
same break points in a Co-Simulation of the Quadrotor and FollowController FMUs (fmpy, the
controller's 2 ms step, its sample-and-hold), and the measured loop frequency response
compared with the linear model's.

At each step k the master reads the controller's commands (rotor speeds and wrench c) from
the fresh plant outputs, adds d[k] = a sin(w t_k) to wrench channel i through the linearized
mixer (rotor commands + M e_i d), and steps both FMUs. After the transient, over a whole number
of periods: L(jw) = -C_i(w) / (C_i(w) + D(w)), from the DFT at w.

    python -m quadfmu.cli.freqcheck
"""

from __future__ import annotations

import sys

from quadfmu.analysis.freqcheck import check
from quadfmu.analysis.loops import CHANNELS, loop_model, margins, wrench_break
from quadfmu.analysis.trim import following, hover, trim
from quadfmu.cli import options


def main(argv: list[str] | None = None) -> int:
    options.parser(__doc__, "python -m quadfmu.cli.freqcheck").parse_args(argv)
    for motion in (hover(), following(1.5)):
        model = loop_model(trim(motion))
        print(motion.name)
        for channel in CHANNELS:
            crossover = margins(model.loop(wrench_break(channel)), channel).crossover
            for p in check(model, channel, crossover):
                print(f"  {channel:6s} w = {p.omega:7.3f} rad/s  |L| lin {abs(p.linear):8.4f} meas {abs(p.measured):8.4f}  "
                      f"gain error {p.gain_error_db:+.3f} dB  phase error {p.phase_error_deg:+.2f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
