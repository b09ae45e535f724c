"""Is a run passable for the drone? The walkability check at the drone's radius along the
person's path.

A 5 cm grid over the person's path (plus 3 m) marks the cells whose exact planar clearance at
the flight altitude is at least `radius` (the body radius plus the safety filter's margin).
The run is passable when the free cells within `tube` of the person's path connect the
drone's start to the person's final position (to a free cell within 1.2 m of it). So a gap the
person walked through that is narrower than 2 radius makes the run impassable, and a detour
wider than `tube` does not count.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

CELL = 0.05


def clearance(scene: dict, x: np.ndarray, y: np.ndarray, z: float = 1.5) -> np.ndarray:
    """Exact planar distance from (x, y) at height z to the nearest obstacle surface."""
    d = np.full(x.shape, np.inf)
    for o in scene["obstacles"]:
        if o["type"] == "cylinder":
            if o["height"] >= z:
                d = np.minimum(d, np.hypot(x - o["center"][0], y - o["center"][1]) - o["radius"])
        elif o["type"] == "sphere":
            dz = z - o["center"][2]
            if abs(dz) < o["radius"]:
                d = np.minimum(d, np.hypot(x - o["center"][0], y - o["center"][1]) - math.sqrt(o["radius"] ** 2 - dz**2))
        else:
            cx, cy, cz = o["center"]
            hx, hy, hz = o["half_extents"]
            if abs(z - cz) > hz:
                continue
            c, s = math.cos(o["yaw"]), math.sin(o["yaw"])
            u, v = c * (x - cx) + s * (y - cy), -s * (x - cx) + c * (y - cy)
            qx, qy = np.abs(u) - hx, np.abs(v) - hy
            outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0))
            d = np.minimum(d, outside + np.minimum(np.maximum(qx, qy), 0))
    return d


def passable(scene: dict, path_x: np.ndarray, path_y: np.ndarray, radius: float, tube: float = 1.0) -> bool:
    """See the module docstring; `path_x`, `path_y` is the person's walked path."""
    sx, sy = scene["drone"]["start"][:2]
    lo = np.array([min(path_x.min(), sx), min(path_y.min(), sy)]) - 3.0
    hi = np.array([max(path_x.max(), sx), max(path_y.max(), sy)]) + 3.0
    xs = np.arange(lo[0], hi[0], CELL)
    ys = np.arange(lo[1], hi[1], CELL)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    free = clearance(scene, gx, gy) >= radius
    on_path = np.zeros(free.shape, bool)
    step = max(1, len(path_x) // 4000)
    for px, py in zip(path_x[::step], path_y[::step]):
        on_path[int((px - lo[0]) / CELL), int((py - lo[1]) / CELL)] = True
    on_path[int((sx - lo[0]) / CELL), int((sy - lo[1]) / CELL)] = True
    near_path = ndimage.distance_transform_edt(~on_path) * CELL <= tube
    labels, _ = ndimage.label(free & near_path)
    start = labels[int((sx - lo[0]) / CELL), int((sy - lo[1]) / CELL)]
    if start == 0:
        return False
    end = np.hypot(gx - path_x[-1], gy - path_y[-1]) <= 1.2
    return bool(np.any(labels[end] == start))


def min_gap(scene: dict) -> float:
    """The smallest surface-to-surface distance between two upright cylinders (NaN if fewer
    than two): the forests' gap statistic."""
    pillars = [(o["center"][0], o["center"][1], o["radius"]) for o in scene["obstacles"] if o["type"] == "cylinder"]
    gaps = [math.hypot(a[0] - b[0], a[1] - b[1]) - a[2] - b[2] for i, a in enumerate(pillars) for b in pillars[i + 1:]]
    return min(gaps) if gaps else float("nan")


def density(scene: dict) -> float:
    """Obstacles per square metre of the scene's bounds."""
    b = scene["bounds"]
    return len(scene["obstacles"]) / ((b["max"][0] - b["min"][0]) * (b["max"][1] - b["min"][1]))
