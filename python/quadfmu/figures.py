"""The figures of a recorded run: top view, follow distance, altitude, attitude and thrust,
avoidance forces, clearance, and the safety filter. Every axis is scaled to its data, every
reference line comes from the run's scenario, every title names the scene and the parameters."""

from __future__ import annotations

import pathlib
import textwrap

import numpy as np

from .metrics import clearance_surface, planar_distance
from .top_view import draw_run, stretches


def _shade_blocked(ax, r) -> None:
    t = r["time"]
    for a, b in stretches(r["FollowController.blocked"] > 0.5):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], color="tab:purple", alpha=0.2, lw=0)


def figures(r: np.ndarray, scene: dict, out: pathlib.Path, scenario) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = r["time"]
    label = scenario.label()
    written = []

    def save(fig, name, title):
        fig.suptitle("\n".join([*textwrap.wrap(label, 100), title]), fontsize=10)
        fig.tight_layout()
        path = out / name
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(8, 8))
    draw_run(ax, r, scene, scenario)
    save(fig, "top_view.png", "top view")

    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(t, planar_distance(r), label="planar distance drone-person")
    ax.axhline(scenario.follow_dist, color="k", lw=0.8, ls="--", label=f"reference follow_dist {scenario.follow_dist:g} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("distance [m]")
    ax.legend()
    save(fig, "follow_distance.png", "follow distance")

    fig, ax = plt.subplots(figsize=(9, 3.8))
    reference = scene["bounds"]["min"][2] + scenario.altitude
    ax.plot(t, r["Quadrotor.z"], label="drone z")
    ax.plot(t, r["FollowController.setpoint_z"], color="tab:gray", lw=0.8, label="controller setpoint z")
    ax.axhline(reference, color="k", lw=0.8, ls="--", label=f"reference: floor + altitude {scenario.altitude:g} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("altitude z [m]")
    ax.legend()
    save(fig, "altitude.png", "altitude")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for name in ("roll", "pitch", "yaw"):
        axes[0].plot(t, np.degrees(r[f"Quadrotor.{name}"]), label=name)
    axes[0].set_ylabel("attitude [deg]")
    axes[0].legend()
    axes[1].plot(t, r["Quadrotor.thrust"], label="thrust")
    axes[1].set_ylabel("thrust [N]")
    axes[1].set_xlabel("time [s]")
    save(fig, "attitude_thrust.png", "attitude and thrust")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, np.hypot(r["FollowController.f_rep_x"], r["FollowController.f_rep_y"]), label="|F_rep|")
    axes[0].plot(t, np.hypot(r["FollowController.f_vor_x"], r["FollowController.f_vor_y"]), label="|F_vor|")
    axes[0].plot(t, np.hypot(r["FollowController.force_applied_x"], r["FollowController.force_applied_y"]), label="|F applied|")
    axes[0].set_ylabel("reference shift [m]")
    axes[0].legend()
    axes[1].plot(t, r["FollowController.blend_weight"], label="blend weight w")
    axes[1].step(t, r["FollowController.avoidance_active"], where="post", label="avoidance active")
    axes[1].set_xlabel("time [s]")
    axes[1].legend()
    save(fig, "avoidance.png", "seed 000's avoidance field")

    fig, ax = plt.subplots(figsize=(9, 3.8))
    surface = clearance_surface(r, scenario)
    ax.plot(t, surface, label=f"clearance_surface (from the drone's surface: centre less drone_radius {scenario.drone_radius:g} m)")
    threshold = scenario.clearance_threshold
    ax.axhline(threshold, color="tab:orange", ls="--", label=f"clearance_threshold {threshold:g} m")
    ax.axhline(0.0, color="k", lw=0.8)
    worst = int(np.argmin(surface))
    ax.plot(t[worst], surface[worst], "o", color="red" if surface[worst] < 0 else "k", label=f"minimum {surface[worst]:.3f} m")
    for a, b in stretches(surface < 0):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], color="red", alpha=0.2, lw=0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("clearance [m]")
    ax.legend(fontsize=8)
    save(fig, "clearance.png", "clearance (red: contact; the simulation has no contact, the drone flies on)")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, r["FollowController.barrier"], label="barrier h (remembered points, body radius + margin)")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_ylabel("h [m]")
    axes[1].plot(t, r["FollowController.filter_correction"], color="tab:purple", label="filter correction")
    axes[1].set_ylabel("correction [m/s²]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        _shade_blocked(ax, r)
        ax.legend(loc="upper right")
    save(fig, "safety.png", "safety filter (purple: blocked, holding)")
    return written
