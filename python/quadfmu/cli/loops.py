"""Stability margins of every loop of the closed loop, from the FMUs' exact linear models.

At each operating point (quadfmu.analysis.trim) the Quadrotor and the FollowController (and the sensors, near
a wall) are linearized from their directional derivatives (quadfmu.analysis.linearize), and interconnected with
`control.interconnect`:

- Sampling: the controller runs at its 2 ms sample period with a zero-order hold, as in
  Co-Simulation. The loop is analysed in discrete time: the plant is discretized exactly
  (`c2d`, zoh) and the controller with forward Euler, which is exactly what its Co-Simulation
  step does (states x[k+1] = x[k] + T f(x[k], u[k]), outputs from the fresh inputs). This is
  exact at the sampling instants; a Pade delay would only approximate the hold.
- Motor lag: inside the plant (the rotor speeds are plant states).
- Loop breaks: at the plant input, in the controller's own wrench coordinates (collective
  thrust, roll, pitch and yaw torque): the rotor commands are M times the wrench, with M the
  controller's linearized mixer (from its Jacobian). Each channel is cut in turn with the others
  closed: L = -(wrench the controller commands) / (wrench injected at the plant). The outer
  position loops are cut at the controller's position measurements x, y, z the same way.

    python -m quadfmu.cli.loops [--out results] [--version fmi3] [--set NAME=VALUE]
"""

from __future__ import annotations

import dataclasses
import pathlib
import sys

from quadfmu import ROOT
from quadfmu.analysis.loops import (CHANNELS, POSITION_LOOPS, analyse, bode_figure, closed_loop_is_stable, default_points,
                                    measurement_break, nyquist_figure, separation, step_figure, table, wrench_break)
from quadfmu.analysis.trim import CONTROLLER, trim
from quadfmu.cli import options
from quadfmu.sim.parameters import parameters, parse_settings


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.loops")
    p.add_argument("--out", default=str(ROOT / "results"), help="folder for margins.md and the figures (added to it)")
    p.add_argument("--version", default="fmi3", choices=["fmi2", "fmi3"], help="the FMI version of the FMUs")
    options.add_set_option(p, f"{CONTROLLER.model}, at every operating point", "--set kp_att=120")
    args = p.parse_args(argv)
    model = CONTROLLER.model
    settings = parse_settings(args.set, {model: parameters(model)}).get(model, {})
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results, separations, models = {}, {}, {}
    for motion in default_points(out):
        motion = dataclasses.replace(motion, controller={**motion.controller, **settings})
        point = trim(motion, args.version)
        model, rows = analyse(point, args.version)
        results[motion.name], separations[motion.name], models[motion.name] = rows, separation(rows), model
        a = point.acceleration
        extra = f", sensors by {model.sensors.method} differences (no directional derivatives)" if model.sensors is not None else ""
        print(f"{motion.name}: trim residual {point.residual:.1e}, horizontal acceleration ({a[0]:.2f}, {a[1]:.2f}) m/s2, "
              f"mixer fit {model.mixer_residual:.1e}, closed loop stable: {closed_loop_is_stable(model)}{extra}")
    text = table(results, separations)
    print(text)
    (out / "margins.md").write_text(text + "\n")
    written = [out / "margins.md"]
    for name in ("hover", "following 1.5 m/s"):
        model = models[name]
        loops = {c: model.loop(wrench_break(c)) for c in CHANNELS}
        loops.update({f"{s} (measurement)": model.loop(measurement_break(s)) for s in POSITION_LOOPS})
        slug = name.split()[0]
        bode_figure(loops, results[name], f"Loop transfer at each break, {name} (2 ms sample-and-hold, motor lag)", out / f"bode_{slug}.png")
        nyquist_figure(loops, f"Nyquist, {name}", out / f"nyquist_{slug}.png")
        written += [out / f"bode_{slug}.png", out / f"nyquist_{slug}.png"]
    step_figure({k: models[k] for k in ("hover", "following 1.5 m/s")}, out / "step_responses.png")
    written.append(out / "step_responses.png")
    print("wrote", ", ".join(str(p) for p in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
