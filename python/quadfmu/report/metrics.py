"""The measurements of a recorded four-FMU run (defined in docs/conventions.md, "Metrics"),
with every reference read from the run's scenario: the follow distance and the altitude
(FollowController), the drone's radius and the clearance threshold (PersonFollowing's metric
parameters), the rotor command limits (FollowController). The columns are those of the loop's
units, whichever models play them (`quadfmu.sim.roles`)."""

from __future__ import annotations

import numpy as np

from quadfmu.sim.roles import Loop, prefixes
from quadfmu.sim.scenario import Scenario


def clearance_surface(r: np.ndarray, scenario: Scenario, loop: Loop | None = None) -> np.ndarray:
    """Distance from the drone's surface (its centre's clearance less `drone_radius`) [m]."""
    s = prefixes(loop)[3]
    return r[s + "clearance"] - scenario.drone_radius


def planar_distance(r: np.ndarray, loop: Loop | None = None) -> np.ndarray:
    p, _, h, _ = prefixes(loop)
    return np.hypot(r[p + "x"] - r[h + "x"], r[p + "y"] - r[h + "y"])


def metrics(r: np.ndarray, scenario: Scenario, transient: float = 5.0, chatter_hz: float = 2.0,
            loop: Loop | None = None) -> dict[str, object]:
    p, c, h, _ = prefixes(loop)
    t = r["time"]
    dt = np.diff(t, prepend=t[0])
    late = t >= transient
    threshold = scenario.clearance_threshold
    error = np.abs(planar_distance(r, loop) - scenario.follow_dist)[late]
    altitude_error = np.abs(r[p + "z"] - (scenario.data()["bounds"]["min"][2] + scenario.altitude))[late]
    clearance = clearance_surface(r, scenario, loop)
    w_min, w_max = scenario.rotor_limits
    commands = np.stack([r[f"{c}rotor_speed_cmd_{i}"] for i in range(1, 5)])
    saturated = np.any((commands >= w_max - 1e-9) | (commands <= w_min + 1e-9), axis=0)
    active = r[c + "avoidance_active"]
    # chattering: the share of the roll/pitch command power above chatter_hz
    share = 0.0
    for name in (c + "roll_des", c + "pitch_des"):
        x = r[name] - np.mean(r[name])
        power = np.abs(np.fft.rfft(x)) ** 2
        freq = np.fft.rfftfreq(len(x), d=float(np.median(np.diff(t))))
        total = power[1:].sum()
        share = max(share, float(power[freq > chatter_hz].sum() / total) if total > 0 else 0.0)
    path = np.hypot(np.diff(r[p + "x"]), np.diff(r[p + "y"])).sum()
    person_path = np.hypot(np.diff(r[h + "x"]), np.diff(r[h + "y"])).sum()
    return {
        "follow error mean [m]": float(np.mean(error)),
        "follow error RMS [m]": float(np.sqrt(np.mean(error**2))),
        "follow error max [m]": float(np.max(error)),
        "altitude error RMS [m]": float(np.sqrt(np.mean(altitude_error**2))),
        "altitude error max [m]": float(np.max(altitude_error)),
        "min clearance [m]": float(np.min(clearance)),
        "clearance 5th percentile [m]": float(np.percentile(clearance, 5)),
        f"time below {threshold:g} m clearance [s]": float(np.sum(dt[clearance < threshold])),
        "collision": bool(np.any(clearance < 0.0)),
        "roll peak [deg]": float(np.degrees(np.max(np.abs(r[p + "roll"])))),
        "pitch peak [deg]": float(np.degrees(np.max(np.abs(r[p + "pitch"])))),
        "rotor saturation time [s]": float(np.sum(dt[saturated])),
        "avoidance switches": int(np.sum(np.abs(np.diff(active)))),
        f"roll/pitch power above {chatter_hz:g} Hz [share]": share,
        "path length ratio (drone/person)": float(path / person_path) if person_path > 0 else float("nan"),
        "person arrived": bool(r[h + "arrived"][-1] > 0.5),
        "min barrier [m]": float(np.min(r[c + "barrier"])),
        "safety filter active [share]": float(np.sum(dt[r[c + "filter_correction"] > 0.01]) / max(t[-1] - t[0], 1e-9)),
        "blocked time [s]": float(np.sum(dt[r[c + "blocked"] > 0.5])),
    }


def _text(value) -> str:
    if isinstance(value, bool):
        return f"{'true' if value else 'false':>10}"
    if isinstance(value, int):
        return f"{value:10d}"
    return f"{value:10.4f}"


def table(values: dict[str, object]) -> str:
    width = max(len(k) for k in values)
    return "\n".join(f"  {k:<{width}}  {_text(v)}" for k, v in values.items())
