"""Top views of a scene with paths drawn on it. Command line: `python -m quadfmu.cli.scene_plot`.
"""

from __future__ import annotations

import csv
import json
import math
import pathlib


def draw_scene(ax, scene: dict) -> None:
    """Obstacle footprints (cylinders and spheres as circles, boxes as turned rectangles)."""
    from matplotlib.patches import Circle, Polygon

    for o in scene["obstacles"]:
        if o["type"] in ("cylinder", "sphere"):
            ax.add_patch(Circle(o["center"][:2], o["radius"], color="0.55"))
        else:
            (cx, cy, _), (hx, hy, _), yaw = o["center"], o["half_extents"], o["yaw"]
            c, s = math.cos(yaw), math.sin(yaw)
            corners = [(cx + c * u - s * v, cy + s * u + c * v) for u, v in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]
            ax.add_patch(Polygon(corners, color="0.55"))
    b = scene["bounds"]
    ax.set_xlim(b["min"][0], b["max"][0])
    ax.set_ylim(b["min"][1], b["max"][1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (east) [m]")
    ax.set_ylabel("y (north) [m]")


def plot_paths(scene_file: str, path_csv: str, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = json.loads(pathlib.Path(scene_file).read_text())
    paths: dict[str, list[tuple[float, float]]] = {}
    with open(path_csv) as f:
        for row in csv.DictReader(f):
            paths.setdefault(row["path"], []).append((float(row["x"]), float(row["y"])))
    fig, ax = plt.subplots(figsize=(8, 8))
    draw_scene(ax, scene)
    styles = {"raw": dict(color="tab:orange", lw=0.8, marker=".", ms=2, label="raw RRT-Connect"),
              "pruned": dict(color="tab:blue", lw=1.0, ls="--", label="shortcut-pruned"),
              "smoothed": dict(color="tab:green", lw=2.0, label="Bezier-smoothed (walked)")}
    for name, points in paths.items():
        xs, ys = zip(*points)
        ax.plot(xs, ys, **styles.get(name, {}))
    start, goal = scene["person"]["start"], scene["person"]["goal"]
    ax.plot(*start, "k^", label="start")
    ax.plot(*goal, "k*", ms=12, label="goal")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{scene['name']}: the person's path (seed {scene['person']['seed']})")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
