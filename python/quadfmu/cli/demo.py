"""The main job for now: a takeoff and a hover-then-step demo of the Quadrotor plant through fmpy.

Takeoff: the plant rests on the ground (z = 0, rotors stopped) for 1 s; at t = 1 s the four
rotor commands jump to 1.02 w0, it lifts off once the lagging rotors pass w0 and climbs; at
t = 4 s they drop to 0.98 w0 and it comes down and lands (a state event in Model Exchange).

The plant hovers at 1.5 m on the rotor speed w0 = sqrt(m g / (4 k_f)); at t = 2 s the four
rotor commands step up by 1 % for one second (collective step: the vehicle climbs), and at
t = 4 s rotors 2 and 4 get a +-0.5 % differential for 0.3 s (roll torque: the vehicle tilts and
drifts sideways). It runs as FMI 3 Co-Simulation and as FMI 2 Model Exchange (CVode), prints
the measured response next to the first-principles prediction, and writes a CSV and a plot.
"""

from __future__ import annotations

import math
import pathlib
import sys

import numpy as np

from quadfmu import ROOT, fmu_path
from quadfmu.cli import options

MASS, K_F, G, TAU = 1.5, 5.84e-6, 9.80665, 0.0125
W0 = math.sqrt(MASS * G / (4 * K_F))
OUTPUTS = ["x", "y", "z", "vz", "roll", "pitch", "yaw", "thrust", "az",
           "rotor_speed_1", "rotor_speed_2", "rotor_speed_3", "rotor_speed_4"]


def command_signal(stop: float = 6.0) -> np.ndarray:
    """Piecewise-constant rotor commands, with duplicated time points at each step so fmpy
    treats the steps as discontinuities."""
    edges = [(0.0, [W0] * 4), (2.0, [1.01 * W0] * 4), (3.0, [W0] * 4),
             (4.0, [W0, 1.005 * W0, W0, 0.995 * W0]), (4.3, [W0] * 4)]
    rows = []
    for k, (t, value) in enumerate(edges):
        if k > 0:
            rows.append((t, *edges[k - 1][1]))
        rows.append((t, *value))
    rows.append((stop, *edges[-1][1]))
    return with_other_inputs_zero(rows)


def with_other_inputs_zero(rows: list[tuple]) -> np.ndarray:
    """(time, four rotor commands) rows as an fmpy input signal, with the other inputs
    (external wrench, wind) given explicitly as zero."""
    dtype = [("time", float)] + [(f"rotor_speed_cmd_{i}", float) for i in range(1, 5)]
    commands = np.array(rows, dtype=dtype)
    others = [f"{kind}_{axis}" for kind in ("force_ext", "torque_ext", "wind") for axis in "xyz"]
    signal = np.zeros(len(commands), dtype=dtype + [(name, float) for name in others])
    for name in commands.dtype.names:
        signal[name] = commands[name]
    return signal


TAKEOFF_STOP = 12.0


def takeoff_signal(stop: float = TAKEOFF_STOP) -> np.ndarray:
    """The takeoff flight's rotor commands: 0 until 1 s, 1.02 w0 until 4 s, then 0.98 w0."""
    edges = [(0.0, 0.0), (1.0, 1.02 * W0), (4.0, 0.98 * W0)]
    rows = []
    for k, (t, value) in enumerate(edges):
        if k > 0:
            rows.append((t, *[edges[k - 1][1]] * 4))
        rows.append((t, *[value] * 4))
    rows.append((stop, *[edges[-1][1]] * 4))
    return with_other_inputs_zero(rows)


def simulate_takeoff(version: str, interface: str, stop: float = TAKEOFF_STOP):
    from fmpy import simulate_fmu

    start = {"z": 0.0, **{f"rotor_speed_{i}": 0.0 for i in range(1, 5)}}
    options = dict(relative_tolerance=1e-8) if interface == "ModelExchange" else dict(step_size=1e-3)
    return simulate_fmu(str(fmu_path("Quadrotor", version)), fmi_type=interface, stop_time=stop,
                        start_values=start, input=takeoff_signal(stop), output=OUTPUTS + ["on_ground"],
                        output_interval=1e-3, **options)


def takeoff_report(cs, me) -> list[str]:
    t = cs["time"]
    # the rotors lag from 0 towards 1.02 w0 and carry the weight once they pass w0
    predicted_liftoff = 1.0 + TAU * math.log(1.0 / (1.0 - 1.0 / 1.02))
    lines = ["quadfmu takeoff demo (Quadrotor FMU on the ground, ground_contact on)"]
    for name, run in (("FMI 3 CS (RK4 1 ms)", cs), ("FMI 2 ME (CVode 1e-8)", me)):
        airborne = ~run["on_ground"].astype(bool)
        liftoff = run["time"][np.argmax(airborne)] if airborne.any() else float("nan")
        after = run["time"] > 4.0
        landed = after & run["on_ground"].astype(bool)
        touchdown = run["time"][np.argmax(landed)] if landed.any() else float("nan")
        lines += [
            f"  {name}: parked max |z| (t < 1 s) {np.max(np.abs(run['z'][run['time'] < 1.0])):.1e} m,"
            f" lift-off at {liftoff:.3f} s (first-order lag predicts {predicted_liftoff:.3f} s),"
            f" top {np.max(run['z']):.3f} m, touchdown at {touchdown:.3f} s, final z {run['z'][-1]:.1e} m",
        ]
    climb = (t > 1.5) & (t < 2.0)
    lines.append(f"  climb acceleration, predicted ((1.02^2 - 1) g before drag) {(1.02**2 - 1) * G:.4f} m/s^2,"
                 f" measured (t = 1.5-2 s) {np.max(cs['az'][climb]):.4f} m/s^2")
    return lines


def simulate(version: str, interface: str, stop: float = 6.0):
    from fmpy import simulate_fmu

    start = {"z": 1.5, **{f"rotor_speed_{i}": W0 for i in range(1, 5)}}
    options = dict(relative_tolerance=1e-8) if interface == "ModelExchange" else dict(step_size=1e-3)
    return simulate_fmu(str(fmu_path("Quadrotor", version)), fmi_type=interface, stop_time=stop,
                        start_values=start, input=command_signal(stop), output=OUTPUTS,
                        output_interval=1e-3, **options)


def gap(cs, me, name: str) -> float:
    """Largest difference of `name` between the runs, ME interpolated onto the CS grid (ME
    results carry extra rows at the input discontinuities)."""
    return float(np.max(np.abs(cs[name] - np.interp(cs["time"], me["time"], me[name]))))


def report(cs, me) -> list[str]:
    t = cs["time"]
    climb = (t > 2.3) & (t < 3.0)
    predicted_az = (1.01**2 - 1.0) * G  # extra thrust 2.01 % of the weight, before drag
    lag = int(np.searchsorted(t, 2.0 + TAU))
    lines = [
        "quadfmu hover-then-step demo (Quadrotor FMU, Iris airframe)",
        f"  hover rotor speed w0 = sqrt(m g / 4 k_f)        {W0:10.3f} rad/s",
        f"  hover drift before the step (max |z - 1.5|)    {np.max(np.abs(cs['z'][t < 2.0] - 1.5)):10.3e} m",
        f"  climb acceleration, predicted (0.0201 g)        {predicted_az:10.4f} m/s^2",
        f"  climb acceleration, measured (t = 2.3-3.0 s)    {np.max(cs['az'][climb]):10.4f} m/s^2",
        f"  motor lag: rotor 1 at t = {t[lag]:.3f} s                {cs['rotor_speed_1'][lag]:10.3f} rad/s"
        f"  (first-order lag predicts {W0 * (1 + 0.01 * (1 - math.exp(-(t[lag] - 2.0) / TAU))):.3f})",
        f"  height gained by t = 4 s                        {cs['z'][np.searchsorted(t, 4.0)] - 1.5:10.4f} m",
        f"  peak roll after the differential step           {math.degrees(np.max(np.abs(cs['roll']))):10.3f} deg",
        f"  lateral drift at t = 6 s (y)                    {cs['y'][-1]:10.4f} m",
        f"  FMI 3 CS (RK4 1 ms) vs FMI 2 ME (CVode 1e-8): max |dz| {gap(cs, me, 'z'):.2e} m,"
        f" max |dy| {gap(cs, me, 'y'):.2e} m",
    ]
    return lines


def plot(cs, me, path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = cs["time"]
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    axes[0].plot(t, cs["z"], label="z, FMI 3 CS")
    axes[0].plot(me["time"], me["z"], "--", label="z, FMI 2 ME")
    axes[0].plot(t, cs["y"], label="y, FMI 3 CS")
    axes[0].set_ylabel("position [m]")
    axes[1].plot(t, np.degrees(cs["roll"]), label="roll")
    axes[1].plot(t, np.degrees(cs["pitch"]), label="pitch")
    axes[1].set_ylabel("attitude [deg]")
    for i in range(1, 5):
        axes[2].plot(t, cs[f"rotor_speed_{i}"], label=f"rotor {i}")
    axes[2].set_ylabel("rotor speed [rad/s]")
    axes[3].plot(t, cs["thrust"], label="total thrust")
    axes[3].axhline(MASS * G, color="k", lw=0.5, label="weight")
    axes[3].set_ylabel("thrust [N]")
    axes[3].set_xlabel("time [s]")
    finish(fig, axes, "Quadrotor FMU: hover, collective step at 2 s, roll step at 4 s", path)


def finish(fig, axes, title: str, path: pathlib.Path) -> None:
    """Grid, legends and title on every panel, then the file."""
    import matplotlib.pyplot as plt

    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_takeoff(cs, me, path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(cs["time"], cs["z"], label="z, FMI 3 CS")
    axes[0].plot(me["time"], me["z"], "--", label="z, FMI 2 ME")
    axes[0].set_ylabel("height [m]")
    axes[1].plot(cs["time"], cs["rotor_speed_1"], label="rotor speed (all four)")
    axes[1].axhline(W0, color="k", lw=0.5, label="hover speed w0")
    axes[1].set_ylabel("rotor speed [rad/s]")
    axes[1].set_xlabel("time [s]")
    finish(fig, axes, "Quadrotor FMU: parked on the ground, takeoff at 1 s, landing after 4 s", path)


def main(argv: list[str] | None = None) -> int:
    parser = options.parser(__doc__, "python -m quadfmu.cli.demo")
    parser.add_argument("--out", default=str(ROOT / "results"), help="folder for hover_step.csv, .png, .txt and takeoff.csv, .png (added to it)")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    takeoff_cs = simulate_takeoff("fmi3", "CoSimulation")
    takeoff_me = simulate_takeoff("fmi2", "ModelExchange")
    cs = simulate("fmi3", "CoSimulation")
    me = simulate("fmi2", "ModelExchange")
    lines = takeoff_report(takeoff_cs, takeoff_me) + report(cs, me)
    print("\n".join(lines))
    from fmpy.util import write_csv

    write_csv(str(out / "hover_step.csv"), cs)
    write_csv(str(out / "takeoff.csv"), takeoff_cs)
    plot(cs, me, out / "hover_step.png")
    plot_takeoff(takeoff_cs, takeoff_me, out / "takeoff.png")
    (out / "hover_step.txt").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'hover_step.csv'}, {out / 'hover_step.png'}, {out / 'hover_step.txt'},"
          f" {out / 'takeoff.csv'}, {out / 'takeoff.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
