"""The scene families of follow-bench: each is a function of a seed that returns a scene (the
JSON format of `docs/scene-format.md`), every layout, person speed and route varying with it.

    forests at three densities (scene-gen), the straight corridor and the city (scene-gen, with
    seeded sizes), an L-corridor and a zigzag corridor (45-90 degree turns), a U-trap open towards
    the start, a slalom of 0.3 m pillars, a 1.6 m door, a narrow door (0.70-0.78 m: the person
    fits, the drone does not), yawed box clutter, and the open field.

Walls are boxes 0.3 m thick and 3 m high; the drone starts 1.2 m behind the person at 1.5 m,
facing the way the person starts to walk. The person walks at 0.8-1.6 m/s.
"""

from __future__ import annotations

import json
import math
import subprocess

import numpy as np

from quadfmu import ROOT

WALL = 0.3
HEIGHT = 3.0


def _base(name: str, start, goal, speed: float, yaw: float | None = None) -> dict:
    """A scene frame; the drone starts 1.2 m behind the person along `yaw` (default: towards
    the goal)."""
    yaw = math.atan2(goal[1] - start[1], goal[0] - start[0]) if yaw is None else yaw
    return {
        "name": name,
        "bounds": {"min": [-20.0, -20.0, 0.0], "max": [20.0, 20.0, 6.0]},
        "obstacles": [],
        "person": {"start": [float(start[0]), float(start[1])], "goal": [float(goal[0]), float(goal[1])],
                   "seed": 5678, "speed": speed},
        "drone": {"start": [float(start[0] - 1.2 * math.cos(yaw)), float(start[1] - 1.2 * math.sin(yaw)), 1.5],
                  "yaw": yaw},
    }


def _wall(a, b, thickness: float = WALL) -> dict:
    """A box wall along the segment a-b (centre line), `thickness` thick."""
    (ax, ay), (bx, by) = a, b
    length = math.hypot(bx - ax, by - ay)
    return {"type": "box", "center": [(ax + bx) / 2, (ay + by) / 2, HEIGHT / 2],
            "half_extents": [length / 2, thickness / 2, HEIGHT / 2], "yaw": math.atan2(by - ay, bx - ax)}


def _polyline_corridor(points: list, width: float) -> list[dict]:
    """Walls on both sides of a corridor along the polyline `points` (its centre line), `width`
    wide: each leg's walls are offset by width/2 + WALL/2 and end where the neighbouring leg's
    wall on the same side begins (outer walls overlap, inner walls stop at the corner)."""
    offset = width / 2 + WALL / 2
    walls = []
    legs = list(zip(points[:-1], points[1:]))
    for side in (-1.0, 1.0):
        lines = []
        for a, b in legs:
            u = np.subtract(b, a) / math.dist(a, b)
            n = np.array([-u[1], u[0]]) * side
            lines.append((np.add(a, offset * n), np.add(b, offset * n), u))
        for k, (a, b, u) in enumerate(lines):
            start, end = np.array(a, float), np.array(b, float)
            for j, sign in ((k - 1, -1), (k + 1, 1)):
                if 0 <= j < len(lines):
                    (c, _, v) = lines[j]
                    # intersection of this wall line with the neighbour's
                    m = np.array([u, -v]).T
                    if abs(np.linalg.det(m)) > 1e-9:
                        t = np.linalg.solve(m, np.subtract(c, a))[0]
                        corner = np.add(a, t * u)
                        # the outer wall goes past the corner by a wall thickness, the inner stops
                        beyond = corner + sign * u * WALL / 2
                        if sign < 0:
                            start = beyond
                        else:
                            end = beyond
            walls.append(_wall(start, end))
    return walls


def _scene_gen(args: list[str]) -> dict:
    text = subprocess.run([str(ROOT / "target" / "release" / "scene-gen"), *args], check=True, capture_output=True,
                          text=True).stdout
    return json.loads(text)


def open_field(seed: int, rng) -> dict:
    return _base("open", (-15, rng.uniform(-4, 4)), (15, rng.uniform(-4, 4)), rng.uniform(0.8, 1.6))


def _forest(name: str, density: float, gap: float, r_min: float, r_max: float):
    def make(seed: int, rng) -> dict:
        scene = _scene_gen(["forest", str(density), str(gap), str(r_min), str(r_max), str(seed)])
        scene["name"] = name
        scene["person"]["speed"] = rng.uniform(0.8, 1.6)
        return scene
    return make


forest_sparse = _forest("forest-sparse", 0.03, 1.5, 0.3, 0.5)
forest_medium = _forest("forest-medium", 0.07, 1.0, 0.2, 0.4)
forest_dense = _forest("forest-dense", 0.125, 0.7, 0.3, 0.5)


def corridor(seed: int, rng) -> dict:
    scene = _scene_gen(["corridor", f"{rng.uniform(1.8, 2.4):.3f}", "30", str(seed)])
    scene["person"]["speed"] = rng.uniform(0.8, 1.6)
    return scene


def city(seed: int, rng) -> dict:
    scene = _scene_gen(["city", f"{rng.uniform(4.0, 7.0):.3f}", f"{rng.uniform(2.5, 4.0):.3f}", str(seed)])
    scene["person"]["speed"] = rng.uniform(0.8, 1.6)
    return scene


def _turning(name: str, turns: int):
    def make(seed: int, rng) -> dict:
        width = rng.uniform(1.8, 2.4)
        heading, point = 0.0, np.array([-14.0, rng.uniform(-3, 3)])
        points = [point - [4.0, 0.0], point]
        side = rng.choice([-1.0, 1.0])
        for k in range(turns + 1):
            length = rng.uniform(6.0, 9.0) if k < turns else 8.0
            point = point + length * np.array([math.cos(heading), math.sin(heading)])
            points.append(point)
            heading += side * math.radians(rng.uniform(45, 90))
            side = -side if name == "zigzag" else side
        points = [np.clip(p, -18.0, 18.0) for p in points]
        scene = _base(name, points[1], points[-1] - 1.5 * (points[-1] - points[-2]) / math.dist(points[-1], points[-2]),
                      rng.uniform(0.8, 1.6), yaw=0.0)
        scene["obstacles"] = _polyline_corridor([tuple(p) for p in points], width)
        return scene
    return make


l_corridor = _turning("l-corridor", 1)
zigzag = _turning("zigzag", 3)


def u_trap(seed: int, rng) -> dict:
    """A U of three walls opening towards the start: the person walks round it; a rigid point
    behind the person (or a force field pulled straight at it) ends up inside."""
    inner, depth, cy = rng.uniform(3.0, 4.5), rng.uniform(3.0, 4.5), rng.uniform(-1.0, 1.0)
    x0 = rng.uniform(-4.0, 0.0)
    scene = _base("u-trap", (-15, cy + rng.uniform(-0.5, 0.5)), (15, cy + rng.uniform(-0.5, 0.5)), rng.uniform(0.8, 1.6))
    half = inner / 2 + WALL / 2
    scene["obstacles"] = [_wall((x0, cy - half), (x0 + depth, cy - half)), _wall((x0, cy + half), (x0 + depth, cy + half)),
                          _wall((x0 + depth, cy - half - WALL / 2), (x0 + depth, cy + half + WALL / 2))]
    return scene


def slalom(seed: int, rng) -> dict:
    """0.3 m pillars alternating either side of the person's straight line."""
    spacing, offset, count = rng.uniform(2.0, 3.0), rng.uniform(0.3, 0.6), 8
    y = rng.uniform(-2, 2)
    scene = _base("slalom", (-15, y), (15, y), rng.uniform(0.8, 1.6))
    x0 = rng.uniform(-8, -4)
    scene["obstacles"] = [{"type": "cylinder", "center": [x0 + k * spacing, y + (offset if k % 2 == 0 else -offset)],
                           "radius": 0.15, "height": HEIGHT} for k in range(count)]
    return scene


def _door(name: str, low: float, high: float):
    def make(seed: int, rng) -> dict:
        width, cy, x = rng.uniform(low, high), rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)
        scene = _base(name, (-15, cy + rng.uniform(-3, 3)), (15, cy + rng.uniform(-3, 3)), rng.uniform(0.8, 1.6))
        scene["obstacles"] = [_wall((x, -19.5), (x, cy - width / 2)), _wall((x, cy + width / 2), (x, 19.5))]
        return scene
    return make


door = _door("door", 1.6, 1.6)
narrow_door = _door("narrow-door", 0.7, 0.78)


def boxes(seed: int, rng) -> dict:
    """Yawed boxes 0.4-1.2 m wide scattered between start and goal (kept 2.5 m from both and from
    the drone's start)."""
    scene = _base("boxes", (-15, rng.uniform(-3, 3)), (15, rng.uniform(-3, 3)), rng.uniform(0.8, 1.6))
    keep = [scene["person"]["start"], scene["person"]["goal"], scene["drone"]["start"][:2]]
    obstacles = []
    while len(obstacles) < 45:
        c = (rng.uniform(-11, 11), rng.uniform(-6, 6))
        if any(math.dist(c, k) < 2.5 for k in keep):
            continue
        obstacles.append({"type": "box", "center": [c[0], c[1], HEIGHT / 2],
                          "half_extents": [rng.uniform(0.2, 0.6), rng.uniform(0.2, 0.6), HEIGHT / 2],
                          "yaw": rng.uniform(-math.pi, math.pi)})
    scene["obstacles"] = obstacles
    return scene


FAMILIES = {
    "open": open_field,
    "forest-sparse": forest_sparse,
    "forest-medium": forest_medium,
    "forest-dense": forest_dense,
    "corridor": corridor,
    "city": city,
    "l-corridor": l_corridor,
    "zigzag": zigzag,
    "u-trap": u_trap,
    "slalom": slalom,
    "door": door,
    "narrow-door": narrow_door,
    "boxes": boxes,
}


def scene(family: str, seed: int) -> dict:
    """The scene of `family` for `seed` (the same seed, the same scene)."""
    rng = np.random.default_rng([seed, sorted(FAMILIES).index(family)])
    return FAMILIES[family](seed, rng)
