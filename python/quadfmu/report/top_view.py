"""The top view of a recorded run: the scene, the person's and the drone's paths, where they
started and where the person goes, the stretches where the avoidance or the safety filter acted,
where the controller held (blocked), where the drone's body met an obstacle (contacts, red: the
simulation has no contact, the drone flies on through it), and the drone's radius to scale."""

from __future__ import annotations

import numpy as np

from quadfmu.report.metrics import clearance_surface
from quadfmu.sim.roles import Loop, prefixes
from quadfmu.report.scene_plot import draw_scene


def stretches(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last + 1) index pairs of the runs of True in `mask`."""
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    return list(zip(edges[::2], edges[1::2]))


def acting(r: np.ndarray, loop: Loop | None = None) -> np.ndarray:
    """Where the avoidance field is on or the safety filter changes the command."""
    c = prefixes(loop)[1]
    return (r[c + "avoidance_active"] > 0.5) | (r[c + "filter_correction"] > 0.01)


def data_limits(r: np.ndarray, scene: dict, pad: float = 1.5, least: float = 8.0, loop: Loop | None = None):
    """x and y limits around both paths and the goal (the data), `pad` m wider and each at
    least `least` m wide."""
    p, _, h, _ = prefixes(loop)
    xs = np.r_[r[p + "x"], r[h + "x"], scene["person"]["goal"][0]]
    ys = np.r_[r[p + "y"], r[h + "y"], scene["person"]["goal"][1]]
    limits = []
    for v in (xs, ys):
        middle, half = (v.min() + v.max()) / 2, max((v.max() - v.min()) / 2 + pad, least / 2)
        limits.append((middle - half, middle + half))
    return tuple(limits)


def draw_run(ax, r: np.ndarray, scene: dict, scenario, loop: Loop | None = None) -> None:
    from matplotlib.patches import Circle

    draw_scene(ax, scene)
    (x0, x1), (y0, y1) = data_limits(r, scene, loop=loop)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    p, c, h, _ = prefixes(loop)
    x, y = r[p + "x"], r[p + "y"]
    ax.plot(r[h + "x"], r[h + "y"], color="tab:green", lw=2, label="person")
    ax.plot(x, y, color="tab:blue", lw=1.2, label="drone")
    for k, (a, b) in enumerate(stretches(acting(r, loop))):
        ax.plot(x[a:b], y[a:b], color="tab:orange", lw=3, alpha=0.8, label="avoidance / filter acting" if k == 0 else None)
    for k, (a, b) in enumerate(stretches(r[c + "blocked"] > 0.5)):
        ax.plot(x[a:b], y[a:b], "o", color="tab:purple", ms=3, label="blocked (holding)" if k == 0 else None)
    contact = clearance_surface(r, scenario, loop) < 0.0
    if contact.any():
        ax.plot(x[contact], y[contact], "x", color="red", ms=5, label="contact (body inside an obstacle)")
    radius = scenario.drone_radius
    ax.add_patch(Circle((x[0], y[0]), radius, fill=False, color="tab:blue", lw=1))
    worst = int(np.argmin(clearance_surface(r, scenario, loop)))
    ax.add_patch(Circle((x[worst], y[worst]), radius, fill=False, color="red" if contact.any() else "tab:blue", ls="--",
                        lw=1, label=f"drone radius {radius:g} m (start, closest point)"))
    ax.plot(x[0], y[0], "^", color="tab:blue", ms=9, label="drone start")
    ax.plot(*scene["person"]["start"], "^", color="tab:green", ms=9, label="person start")
    ax.plot(*scene["person"]["goal"], "*", color="k", ms=13, label="goal")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.3), ncol=3, fontsize=7)  # below: never over the paths
