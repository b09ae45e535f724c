"""The measurements of ../shared/design/system.md, made exact, from a recorded run."""

from __future__ import annotations

import numpy as np

DRONE_RADIUS = 0.35
FOLLOW_DIST = 1.2


def metrics(r: np.ndarray, transient: float = 5.0, threshold: float = 0.3, chatter_hz: float = 2.0,
            w_limits: tuple[float, float] = (0.0, 1100.0)) -> dict[str, float]:
    t = r["time"]
    dt = np.diff(t, prepend=t[0])
    late = t >= transient
    planar = np.hypot(r["Quadrotor.x"] - r["PersonTarget.x"], r["Quadrotor.y"] - r["PersonTarget.y"])
    error = np.abs(planar - FOLLOW_DIST)[late]
    clearance = r["ProximitySensors.clearance"] - DRONE_RADIUS
    commands = np.stack([r[f"FollowController.rotor_speed_cmd_{i}"] for i in range(1, 5)])
    saturated = np.any((commands >= w_limits[1] - 1e-9) | (commands <= w_limits[0] + 1e-9), axis=0)
    active = r["FollowController.avoidance_active"]
    # chattering: the share of the roll/pitch command power above chatter_hz
    share = 0.0
    for name in ("FollowController.roll_des", "FollowController.pitch_des"):
        x = r[name] - np.mean(r[name])
        power = np.abs(np.fft.rfft(x)) ** 2
        freq = np.fft.rfftfreq(len(x), d=float(np.median(np.diff(t))))
        total = power[1:].sum()
        share = max(share, float(power[freq > chatter_hz].sum() / total) if total > 0 else 0.0)
    path = np.hypot(np.diff(r["Quadrotor.x"]), np.diff(r["Quadrotor.y"])).sum()
    person_path = np.hypot(np.diff(r["PersonTarget.x"]), np.diff(r["PersonTarget.y"])).sum()
    return {
        "follow error mean [m]": float(np.mean(error)),
        "follow error RMS [m]": float(np.sqrt(np.mean(error**2))),
        "follow error max [m]": float(np.max(error)),
        "min clearance [m]": float(np.min(clearance)),
        "clearance 5th percentile [m]": float(np.percentile(clearance, 5)),
        f"time below {threshold} m clearance [s]": float(np.sum(dt[clearance < threshold])),
        "collision": float(np.any(clearance < 0.0)),
        "roll peak [deg]": float(np.degrees(np.max(np.abs(r["Quadrotor.roll"])))),
        "pitch peak [deg]": float(np.degrees(np.max(np.abs(r["Quadrotor.pitch"])))),
        "rotor saturation time [s]": float(np.sum(dt[saturated])),
        "avoidance switches": float(np.sum(np.abs(np.diff(active)))),
        f"roll/pitch power above {chatter_hz} Hz [share]": share,
        "path length ratio (drone/person)": float(path / person_path) if person_path > 0 else float("nan"),
        "person arrived": float(r["PersonTarget.arrived"][-1]),
        "min barrier [m]": float(np.min(r["FollowController.barrier"])),
        "safety filter active [share]": float(np.sum(dt[r["FollowController.filter_correction"] > 0.01]) / max(t[-1] - t[0], 1e-9)),
        "blocked time [s]": float(np.sum(dt[r["FollowController.blocked"] > 0.5])),
    }


def table(values: dict[str, float]) -> str:
    width = max(len(k) for k in values)
    return "\n".join(f"  {k:<{width}}  {v:10.4f}" for k, v in values.items())
