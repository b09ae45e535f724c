"""The main job's run: the closed loop of the four FMUs (PersonTarget, ProximitySensors,
FollowController, Quadrotor) co-simulated through fmpy by quadfmu's master, in a scene, with
any FMU parameter set from the command line. It prints the metrics and writes run.csv,
metrics.txt, the figures and an animated top view into the output folder.

The drone starts at the scenario's setpoint: follow_dist behind the person, at altitude. The
metrics and figures take follow_dist, altitude, drone_radius and clearance_threshold from the
same settings. The simulation has no contact: a drone that meets an obstacle flies on through
it; the contact is reported (metrics "collision", red in the figures), not simulated.

examples:
  python -m quadfmu.cli.run                                   # forest-sparse, into results/forest-sparse-<time>/
  python -m quadfmu.cli.run --scene corridor --stop 20
  python -m quadfmu.cli.run --set follow_dist=2.0 --set altitude=3 --out results/far
  python -m quadfmu.cli.run --scene my-scene.json --set safety_filter=false --set setpoint_mode=behind
"""

from __future__ import annotations

import sys
import time

import numpy as np

from quadfmu.cli import options
from quadfmu.report.animation import animate
from quadfmu.report.figures import figures
from quadfmu.report.metrics import clearance_surface, metrics, table
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.roles import Loop, loop, prefixes


def write_csv(path, r: np.ndarray, scenario, part: Loop | None = None) -> None:
    """The recorded columns, the clearance named by its reference: clearance_center (from the
    drone's centre, the sensor FMU's output) and clearance_surface (less drone_radius)."""
    renamed = {prefixes(part)[3] + "clearance": "clearance_center"}
    names = [renamed.get(n, n) for n in r.dtype.names] + ["clearance_surface"]
    columns = [r[n] for n in r.dtype.names] + [clearance_surface(r, scenario, part)]
    np.savetxt(path, np.column_stack(columns), delimiter=",", header=",".join(names), comments="")


@options.one_line_errors
def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.run")
    options.add_scenario_options(p)
    p.add_argument("--version", default="fmi3", choices=["fmi2", "fmi3"], help="the FMI version of the four FMUs")
    p.add_argument("--stop", type=float, default=36.0, help="simulated time [s]")
    p.add_argument("--out", default=None, help="output folder; default: results/<scene>-<date>-<time>")
    p.add_argument("--force", action="store_true", help="write into --out even when it already holds files")
    p.add_argument("--no-animation", action="store_true", help="skip the animated top view (its rendering takes the longest)")
    args = p.parse_args(argv)
    scenario = options.scenario(args)
    scene = scenario.data()
    out = options.output_folder(args.out, scene["name"], args.force)
    x, y, z, yaw = scenario.drone_start()
    print(f"scenario {scenario.label()}")
    print(f"  scene {args.scene}, drone start ({x:.2f}, {y:.2f}, {z:.2f}) m, yaw {yaw:.3f} rad; four FMUs "
          f"({args.version}, Co-Simulation), step 2 ms, {args.stop:g} s; output {out}")
    started = time.monotonic()
    sim = CoSimulation(scenario, version=args.version)
    r = sim.run(args.stop)
    sim.close()
    wall = time.monotonic() - started
    part = loop(sim.wiring)
    values = metrics(r, scenario, loop=part)
    print(table(values))
    print(f"  wall time {wall:.1f} s for {args.stop:g} s simulated")
    write_csv(out / "run.csv", r, scenario, part)
    (out / "metrics.txt").write_text(f"scenario {scenario.label()}\n" + table(values) + "\n")
    written = [out / "run.csv", out / "metrics.txt", *figures(r, scene, out, scenario, part)]
    if not args.no_animation:
        written.append(animate(r, scene, out, scenario, loop=part))
    print("wrote", ", ".join(p.name for p in written), "in", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
