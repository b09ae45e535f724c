"""The seed's figures from a recorded run: top view, follow distance, attitude and thrust,
avoidance forces, clearance, and the safety filter (barrier, correction, blocked intervals)."""

from __future__ import annotations

import pathlib

import numpy as np

from .metrics import DRONE_RADIUS, FOLLOW_DIST
from .scene_plot import draw_scene


def figures(r: np.ndarray, scene: dict, out: pathlib.Path, threshold: float = 0.3) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = r["time"]
    written = []

    def save(fig, name):
        path = out / name
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(8, 8))
    draw_scene(ax, scene)
    ax.plot(r["PersonTarget.x"], r["PersonTarget.y"], color="tab:green", lw=2, label="person")
    ax.plot(r["Quadrotor.x"], r["Quadrotor.y"], color="tab:blue", lw=1.2, label="drone")
    held = r["FollowController.blocked"] > 0.5
    if held.any():
        ax.plot(r["Quadrotor.x"][held], r["Quadrotor.y"][held], "o", color="tab:red", ms=3, label="blocked (holding)")
    ax.legend(loc="upper left")
    ax.set_title(f"{scene['name']}: top view")
    save(fig, "top_view.png")

    fig, ax = plt.subplots(figsize=(9, 3.5))
    planar = np.hypot(r["Quadrotor.x"] - r["PersonTarget.x"], r["Quadrotor.y"] - r["PersonTarget.y"])
    ax.plot(t, planar, label="planar distance drone-person")
    ax.axhline(FOLLOW_DIST, color="k", lw=0.8, ls="--", label=f"reference {FOLLOW_DIST} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("distance [m]")
    ax.legend()
    save(fig, "follow_distance.png")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for name, label in (("roll", "roll"), ("pitch", "pitch"), ("yaw", "yaw")):
        axes[0].plot(t, np.degrees(r[f"Quadrotor.{name}"]), label=label)
    axes[0].set_ylabel("attitude [deg]")
    axes[0].legend()
    axes[1].plot(t, r["Quadrotor.thrust"], label="thrust")
    axes[1].set_ylabel("thrust [N]")
    axes[1].set_xlabel("time [s]")
    save(fig, "attitude_thrust.png")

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
    save(fig, "avoidance.png")

    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.plot(t, r["ProximitySensors.clearance"] - DRONE_RADIUS, label="clearance (surface to drone body)")
    ax.axhline(threshold, color="tab:orange", ls="--", label=f"threshold {threshold} m")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylim(-0.5, 5.0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("clearance [m]")
    ax.legend()
    save(fig, "clearance.png")

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, r["FollowController.barrier"], label="barrier h (remembered points, body radius + margin)")
    axes[0].axhline(0.0, color="k", lw=0.8)
    axes[0].set_ylim(-0.1, 2.0)
    axes[0].set_ylabel("h [m]")
    axes[1].plot(t, r["FollowController.filter_correction"], color="tab:purple", label="filter correction")
    axes[1].set_ylabel("correction [m/s²]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        blocked = r["FollowController.blocked"] > 0.5
        edges = np.flatnonzero(np.diff(np.r_[0, blocked.astype(int), 0]))
        for a, b in zip(edges[::2], edges[1::2]):
            ax.axvspan(t[a], t[min(b, len(t) - 1)], color="tab:red", alpha=0.2, lw=0)
        ax.legend(loc="upper right")
    axes[0].set_title("safety filter (red: blocked, holding)")
    save(fig, "safety.png")
    return written
