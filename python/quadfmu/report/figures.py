"""The figures of a recorded run: top view, follow distance, altitude, attitude and thrust,
avoidance forces, clearance, and the safety filter. Every axis is scaled to its data, every
reference line comes from the run's scenario, every title names the scene and the parameters.
Each figure is built by its own function (r, scene, scenario) -> matplotlib Figure."""

from __future__ import annotations

import pathlib
import textwrap

import numpy as np

from quadfmu.report.metrics import clearance_surface, planar_distance
from quadfmu.report.top_view import draw_run, stretches
from quadfmu.sim.roles import Loop, prefixes


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _shade(ax, t, mask, color) -> None:
    for a, b in stretches(mask):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], color=color, alpha=0.2, lw=0)


def top_view(r, scene, scenario, loop=None):
    fig, ax = _pyplot().subplots(figsize=(8, 8))
    draw_run(ax, r, scene, scenario, loop)
    return fig


def follow_distance(r, scene, scenario, loop=None):
    fig, ax = _pyplot().subplots(figsize=(9, 3.8))
    ax.plot(r["time"], planar_distance(r, loop), label="planar distance drone-person")
    ax.axhline(scenario.follow_dist, color="k", lw=0.8, ls="--", label=f"reference follow_dist {scenario.follow_dist:g} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("distance [m]")
    ax.legend()
    return fig


def altitude(r, scene, scenario, loop=None):
    p, c, _, _ = prefixes(loop)
    fig, ax = _pyplot().subplots(figsize=(9, 3.8))
    ax.plot(r["time"], r[p + "z"], label="drone z")
    ax.plot(r["time"], r[c + "setpoint_z"], color="tab:gray", lw=0.8, label="controller setpoint z")
    ax.axhline(scene["bounds"]["min"][2] + scenario.altitude, color="k", lw=0.8, ls="--",
               label=f"reference: floor + altitude {scenario.altitude:g} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("altitude z [m]")
    ax.legend()
    return fig


def attitude_thrust(r, scene, scenario, loop=None):
    p = prefixes(loop)[0]
    fig, axes = _pyplot().subplots(2, 1, figsize=(9, 6), sharex=True)
    for name in ("roll", "pitch", "yaw"):
        axes[0].plot(r["time"], np.degrees(r[f"{p}{name}"]), label=name)
    axes[0].set_ylabel("attitude [deg]")
    axes[0].legend()
    axes[1].plot(r["time"], r[p + "thrust"], label="thrust")
    axes[1].set_ylabel("thrust [N]")
    axes[1].set_xlabel("time [s]")
    return fig


def avoidance(r, scene, scenario, loop=None):
    c = prefixes(loop)[1]
    t = r["time"]
    fig, axes = _pyplot().subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, np.hypot(r[c + "f_rep_x"], r[c + "f_rep_y"]), label="|F_rep|")
    axes[0].plot(t, np.hypot(r[c + "f_vor_x"], r[c + "f_vor_y"]), label="|F_vor|")
    axes[0].plot(t, np.hypot(r[c + "force_applied_x"], r[c + "force_applied_y"]), label="|F applied|")
    axes[0].set_ylabel("reference shift [m]")
    axes[0].legend()
    axes[1].plot(t, r[c + "blend_weight"], label="blend weight w")
    axes[1].step(t, r[c + "avoidance_active"], where="post", label="avoidance active")
    axes[1].set_xlabel("time [s]")
    axes[1].legend()
    return fig


def clearance(r, scene, scenario, loop=None):
    t = r["time"]
    surface = clearance_surface(r, scenario, loop)
    fig, ax = _pyplot().subplots(figsize=(9, 3.8))
    ax.plot(t, surface, label=f"clearance_surface (centre's clearance less drone_radius {scenario.drone_radius:g} m)")
    ax.axhline(scenario.clearance_threshold, color="tab:orange", ls="--",
               label=f"clearance_threshold {scenario.clearance_threshold:g} m")
    ax.axhline(0.0, color="k", lw=0.8)
    worst = int(np.argmin(surface))
    ax.plot(t[worst], surface[worst], "o", color="red" if surface[worst] < 0 else "k", label=f"minimum {surface[worst]:.3f} m")
    _shade(ax, t, surface < 0, "red")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("clearance [m]")
    ax.legend(fontsize=8)
    return fig


def safety(r, scene, scenario, loop=None):
    c = prefixes(loop)[1]
    t = r["time"]
    fig, axes = _pyplot().subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, r[c + "barrier"], label="barrier h (remembered points, body radius + margin)")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_ylabel("h [m]")
    axes[1].plot(t, r[c + "filter_correction"], color="tab:purple", label="filter correction")
    axes[1].set_ylabel("correction [m/s²]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        _shade(ax, t, r[c + "blocked"] > 0.5, "tab:purple")
        ax.legend(loc="upper right")
    return fig


#: file -> (builder, title under the scenario line)
FIGURES = {
    "top_view.png": (top_view, "top view"),
    "follow_distance.png": (follow_distance, "follow distance"),
    "altitude.png": (altitude, "altitude"),
    "attitude_thrust.png": (attitude_thrust, "attitude and thrust"),
    "avoidance.png": (avoidance, "seed 000's avoidance field"),
    "clearance.png": (clearance, "clearance (red: contact; the simulation has no contact, the drone flies on)"),
    "safety.png": (safety, "safety filter (purple: blocked, holding)"),
}


def figures(r: np.ndarray, scene: dict, out: pathlib.Path, scenario, loop: Loop | None = None) -> list[pathlib.Path]:
    """Writes every figure of FIGURES into `out`."""
    plt = _pyplot()
    written = []
    for name, (build, title) in FIGURES.items():
        fig = build(r, scene, scenario, loop)
        fig.suptitle("\n".join([*textwrap.wrap(scenario.label(), 100), title]), fontsize=10)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        written.append(out / name)
    return written
