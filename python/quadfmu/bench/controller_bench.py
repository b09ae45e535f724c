"""controller-bench: every tracking-family member x disturbance x wrench estimator off/on over
seed 001's scenarios (hover, three obstacles, city, local minimum, ground/ceiling effect) and the
open-field person following; rows, the Markdown table and the figures. Command line:
`python -m quadfmu.cli.controller_bench`; what each column means: docs/controller-bench.md.

Every APF, hover and ground/ceiling run is the product's own loop `wiring/apf_tracking.json`
(ApfNavigator -> Tracker -> Quadrotor) on the fmpy master (`quadfmu.sim.cosim`), the Tracker
unit's model swapped for the member; a hover is the navigator with one waypoint at the start.
A constant disturbance is the plant's force_ext/torque_ext inputs' start values; the
sinusoidal one is set by the master after every exchange, before each 2 ms step
(`CoSimulation.run(inputs=...)`), so it is a zero-order hold of d(t) at the step. Person following
is the Rust PersonFollowing composite with its `tracker` parameter, every disturbance on its
force_ext/torque_ext inputs and the estimator switched by its `wrench_estimator`.
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil
import time
from dataclasses import dataclass

import numpy as np

from quadfmu import ROOT, fmu_path
from quadfmu.bench.traversable import clearance as planar_clearance
from quadfmu.sim import manifest
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.parameters import parameters
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.scenes import scene_data
from quadfmu.sim.wiring import load

WIRING = ROOT / "wiring" / "apf_tracking.json"
VEHICLE_RADIUS = 0.35  # the navigator's vehicle_radius: the clearance is from the body's surface
SETTLE_BAND = 0.10  # m: settling = the error norm inside this band to the end
EVERY = 10  # record every 10 steps (20 ms)
FORCE = ["force_ext_x", "force_ext_y", "force_ext_z"]
TORQUE = ["torque_ext_x", "torque_ext_y", "torque_ext_z"]

# The seed's disturbance D_x = D_y = 1 N, D_z = -1 N, D_yaw = -0.8 N m is written in NED (world and
# body): world ENU (x, y, z) = (y_ned, x_ned, -z_ned), body yaw torque FLU = -FRD.
SEED_NED = (1.0, 1.0, -1.0, -0.8)
SEED_ENU = (SEED_NED[1], SEED_NED[0], -SEED_NED[2], 0.0, 0.0, -SEED_NED[3])

#: name -> (force_ext x, y, z [N, world ENU], torque_ext x, y, z [N m, body FLU]) or "sine"
DISTURBANCES = {
    "none": (0.0,) * 6,
    "constant": (2.0, 0.0, 0.0, 0.0, 0.0, 0.1),
    "seed": SEED_ENU,
    # the seed's forces without its D_yaw, which is 99 % of the Iris's yaw authority at hover
    # (docs/controller-bench.md, "The seed's yaw disturbance"): what the forces alone do
    "seed-forces": SEED_ENU[:3] + (0.0, 0.0, 0.0),
    "sine": "sine",  # d(t) = sin(0.2 t) N on each force component, no torque
}
SINE_RATE = 0.2  # rad/s


def disturbance_at(name: str, t: float) -> np.ndarray:
    d = DISTURBANCES[name]
    if d == "sine":
        return np.array([math.sin(SINE_RATE * t)] * 3 + [0.0] * 3)
    return np.array(d, dtype=float)


@dataclass(frozen=True)
class Mission:
    """One scenario flown through wiring/apf_tracking.json."""

    scene: str
    start: tuple[float, float, float]
    stop: float  # s (an arrival ends the run `after_arrival` s later)
    navigator: dict = dataclasses.field(default_factory=dict)  # ApfNavigator parameters
    plant: dict = dataclasses.field(default_factory=dict)  # Quadrotor parameters
    goal: bool = True  # a route to reach (not a hold)
    boundary: float | None = None  # m: the seed's boundary zone height (ground/ceiling)
    switched: bool = False  # the seed's switched effect: cancelled outside the zone (see ground_ceiling_force)


# The seed's ground/ceiling constants d = 0.2 m (rotor spacing), rho = 0.15 m (rotor radius),
# ceiling at 10 m; its boundary zones 4 rho = 0.6 m and h - 4 rho = 9.4 m.
RHO, D_SPACING, CEILING = 0.15, 0.2, 10.0
EFFECTS = {"rotor_radius": RHO, "rotor_spacing": D_SPACING, "ceiling_height": CEILING,
           "ground_effect": True, "ceiling_effect": True}
SLOW = {"speed_limit": 0.1, "waypoint_radius": 0.02}  # approaches the boundary at 0.1 m/s
# the reference holds 1 cm inside each zone (from 9 m up, from 1 m down): where the seed saw the
# oscillation, at the boundary
CEILING_HOLD = f"0,0,{CEILING - 4 * RHO + 0.01:.2f}"
GROUND_HOLD = f"0,0,{4 * RHO - 0.01:.2f}"

MISSIONS = {
    "hover": Mission("seed001-three-obstacles", (0.0, 0.0, 7.0), 20.0, {"waypoints": "0,0,7"}, goal=False),
    "three-obstacles": Mission("seed001-three-obstacles", (0.0, 0.0, 7.0), 70.0, {"escape": "none"}),
    "city": Mission("seed001-city", (0.0, 0.0, 7.0), 150.0, {"escape": "none"}),
    "local-minimum": Mission("seed001-local-minimum", (0.0, 0.0, 7.0), 60.0, {"escape": "virtual"}),
    "ceiling": Mission("seed001-three-obstacles", (0.0, 0.0, 9.0), 25.0,
                       {"waypoints": CEILING_HOLD, **SLOW}, EFFECTS, goal=False, boundary=CEILING - 4 * RHO),
    "ceiling-switched": Mission("seed001-three-obstacles", (0.0, 0.0, 9.0), 25.0,
                                {"waypoints": CEILING_HOLD, **SLOW}, EFFECTS, goal=False,
                                boundary=CEILING - 4 * RHO, switched=True),
    "ground": Mission("seed001-three-obstacles", (0.0, 0.0, 1.0), 25.0,
                      {"waypoints": GROUND_HOLD, **SLOW}, EFFECTS, goal=False, boundary=4 * RHO),
    "ground-switched": Mission("seed001-three-obstacles", (0.0, 0.0, 1.0), 25.0,
                               {"waypoints": GROUND_HOLD, **SLOW}, EFFECTS, goal=False, boundary=4 * RHO,
                               switched=True),
}
GROUND_CEILING = [k for k, m in MISSIONS.items() if m.boundary is not None]
FOLLOW = "person-following"
FOLLOW_SCENE, FOLLOW_STOP = "open", 35.0
FOLLOW_STEP = 0.01  # s: the communication step of the person-following runs (PersonFollowing steps 2 ms inside)
AFTER_ARRIVAL = 3.0  # s flown after the navigator's `arrived`

NAVIGATOR = ["arrived", "stalled", "ref_x", "ref_y", "ref_z", "ref_vx", "ref_vy", "ref_vz",
             "f_att_x", "f_att_y", "f_att_z", "f_rep_x", "f_rep_y", "f_rep_z", "f_esc_x", "f_esc_y", "f_esc_z"]
PLANT_EXTRA = ["vz"]  # RECORD has the rest


def members() -> list[str]:
    """The tracking family: dist/manifest.json's identifiers ending with "Tracker"."""
    return [e.identifier for e in manifest.load() if e.identifier.endswith("Tracker")]


class _Starts(Scenario):
    """The host of wiring/apf_tracking.json: each model's start values, the disturbance's
    constant part on the plant's inputs."""

    def __init__(self, scene: str, values: dict[str, dict]):
        super().__init__(scene)
        self.values = values

    def start_values(self) -> dict[str, dict]:
        return self.values


def hover_speed() -> float:
    """The rotor speed that holds the default Quadrotor's weight [rad/s]."""
    q = parameters("Quadrotor")
    return math.sqrt(q["mass"].start * q["g"].start / (4 * q["k_f"].start))


def ground_ceiling_force(sim: CoSimulation, mission: Mission) -> float:
    """The seed's switched effect on a plant whose effect is continuous: outside the boundary
    zone the master cancels the effect's extra thrust with force_ext_z = -(1 - 1/f) T, with the
    factor f = T / (k_f sum w_i^2) read from the plant's outputs (thrust, rotor speeds) at this
    exchange (the vehicle near level: the thrust taken as vertical)."""
    plant = sim.units["Quadrotor"]
    values = plant.get_reals(plant.vrs(["z", "thrust"] + [f"rotor_speed_{i}" for i in range(1, 5)]))
    z, thrust, w = values[0], values[1], np.array(values[2:])
    ideal = parameters("Quadrotor")["k_f"].start * float(np.sum(w**2))
    inside = z < mission.boundary if mission.boundary < CEILING / 2 else z > mission.boundary
    if inside or ideal <= 0:
        return 0.0
    return -(thrust - ideal)


def fly(member: str, scenario: str, disturbance: str, estimator: bool, keep: bool = False,
        version: str = "fmi3") -> dict:
    """One run of wiring/apf_tracking.json; its row (and its record under "record" if `keep`)."""
    mission = MISSIONS[scenario]
    wiring = load(WIRING)
    wiring = dataclasses.replace(wiring, units=[dataclasses.replace(u, model=member) if u.name == "Tracker" else u
                                                for u in wiring.units])
    d0 = disturbance_at(disturbance, 0.0)
    x, y, z = mission.start
    starts = {
        "ApfNavigator": {"scene": mission.scene, **mission.navigator},
        member: {"wrench_estimator": estimator, "x": x, "y": y, "z": z, "ref_x": x, "ref_y": y, "ref_z": z},
        "Quadrotor": {"x": x, "y": y, "z": z, **mission.plant, **dict(zip(FORCE + TORQUE, map(float, d0)))},
    }
    started = time.monotonic()
    sim = CoSimulation(_Starts(mission.scene, starts), version, wiring=wiring,
                       extra={"ApfNavigator": NAVIGATOR, "Quadrotor": PLANT_EXTRA})
    arrived_vr = sim.units["ApfNavigator"].vrs(["arrived"])
    arrival = {"t": None}

    def inputs(s: CoSimulation) -> dict:
        d = disturbance_at(disturbance, s.time)
        if mission.switched:
            d[2] += ground_ceiling_force(s, mission)
        return {"Quadrotor": dict(zip(FORCE + TORQUE, map(float, d)))}

    def until(s: CoSimulation) -> bool:
        if arrival["t"] is None and mission.goal and s.units["ApfNavigator"].fmu.getBoolean(arrived_vr)[0]:
            arrival["t"] = s.time
        return arrival["t"] is not None and s.time >= arrival["t"] + AFTER_ARRIVAL

    varying = DISTURBANCES[disturbance] == "sine" or mission.switched
    try:
        r = sim.run(mission.stop, every=EVERY, progress=False, inputs=inputs if varying else None, until=until)
    finally:
        sim.close()
        shutil.rmtree(sim.directory, ignore_errors=True)
    row = {"law": member, "scenario": scenario, "disturbance": disturbance, "estimator": "on" if estimator else "off",
           **measure(r, mission, disturbance, estimator), "wall_s": time.monotonic() - started}
    if keep:
        row["record"] = r
    return row


def _first_time_to_stay(t: np.ndarray, ok: np.ndarray) -> float:
    """The first time after which `ok` holds to the end (NaN if it fails at the end)."""
    if not ok[-1]:
        return float("nan")
    bad = np.flatnonzero(~ok)
    return float(t[bad[-1] + 1]) if len(bad) else float(t[0])


def crossings(z: np.ndarray, level: float) -> int:
    """How often `z` crosses `level`."""
    side = z > level
    return int(np.count_nonzero(side[1:] != side[:-1]))


def measure(r: np.ndarray, mission: Mission, disturbance: str, estimator: bool) -> dict:
    """The row's measurements (legend: docs/controller-bench.md)."""
    t = r["time"]
    e = np.sqrt(r["Tracker.error_x"] ** 2 + r["Tracker.error_y"] ** 2 + r["Tracker.error_z"] ** 2)
    w = np.stack([r[f"Tracker.rotor_speed_cmd_{i}"] for i in range(1, 5)])
    law = parameters("GeometricTracker")  # the family shares w_min/w_max defaults
    w_min, w_max = law["w_min"].start, law["w_max"].start
    saturated = np.any((w <= w_min + 1e-9) | (w >= w_max - 1e-9), axis=0)
    scene = scene_data(mission.scene)
    clear = np.array([planar_clearance(scene, np.array([a]), np.array([b]), c)[0]
                      for a, b, c in zip(r["Quadrotor.x"], r["Quadrotor.y"], r["Quadrotor.z"])]) - VEHICLE_RADIUS
    arrived = np.flatnonzero(r["ApfNavigator.arrived"] > 0.5)
    row = {
        "duration_s": float(t[-1]),
        "error_rms_m": float(np.sqrt(np.mean(e**2))),
        "error_max_m": float(np.max(e)),
        "tilt_peak_deg": float(np.degrees(max(np.max(np.abs(r["Quadrotor.roll"])), np.max(np.abs(r["Quadrotor.pitch"]))))),
        "effort_rms_rad_s": float(np.sqrt(np.mean((w - hover_speed()) ** 2))),
        "saturation_share": float(np.mean(saturated)),
        "settling_s": _first_time_to_stay(t, e <= SETTLE_BAND),
        "min_clearance_m": float(np.min(clear)) if np.isfinite(clear).any() else float("nan"),
        "collision": int(bool(np.any(clear < 0.0))),
        "reached": int(len(arrived) > 0) if mission.goal else -1,
        "reach_time_s": float(t[arrived[0]]) if mission.goal and len(arrived) else float("nan"),
        "est_force_err_n": float("nan"),
        "est_torque_err_nm": float("nan"),
        "boundary_crossings": crossings(r["Quadrotor.z"], mission.boundary) if mission.boundary else -1,
        "thrust_p2p_hold_n": float("nan"),
    }
    if estimator:
        true = disturbance_at(disturbance, float(t[-1]))
        est = np.array([r[f"Tracker.est_{k}_{a}"][-1] for k in ("force", "torque") for a in "xyz"])
        row["est_force_err_n"] = float(np.linalg.norm(est[:3] - true[:3]))
        row["est_torque_err_nm"] = float(np.linalg.norm(est[3:] - true[3:]))
    if mission.boundary:
        # the thrust's peak-to-peak over the last 5 s, where the reference holds in the zone
        late = t >= t[-1] - 5.0
        row["thrust_p2p_hold_n"] = float(np.ptp(r["Quadrotor.thrust"][late]))
    return row


def follow(member: str, disturbance: str = "none", estimator: bool = False, stop: float = FOLLOW_STOP) -> dict:
    """One open-field person-following run through the PersonFollowing composite (`tracker`), its
    force_ext/torque_ext inputs carrying the disturbance (a constant one as their start values,
    the sine as an input table at the 10 ms communication step, held over each step) and its
    `wrench_estimator` the tracker's switch."""
    from fmpy import simulate_fmu

    started = time.monotonic()
    out = ["roll", "pitch", "setpoint_error", "follow_error", "min_clearance", "saturation_time", "collision", "arrived"]
    start = {"scene": FOLLOW_SCENE, "tracker": member, "wrench_estimator": estimator}
    signal = None
    if DISTURBANCES[disturbance] == "sine":
        times = np.arange(0.0, stop + FOLLOW_STEP, FOLLOW_STEP)
        signal = np.zeros(len(times), dtype=[("time", float)] + [(n, float) for n in FORCE + TORQUE])
        signal["time"] = times
        for name in FORCE:
            signal[name] = np.sin(SINE_RATE * times)
    else:
        start.update(dict(zip(FORCE + TORQUE, DISTURBANCES[disturbance])))
    r = simulate_fmu(str(fmu_path("PersonFollowing", "fmi3")), stop_time=stop, step_size=FOLLOW_STEP,
                     output_interval=0.02, start_values=start, input=signal, output=out)
    t, e = r["time"], r["setpoint_error"]
    min_clear = float(r["min_clearance"][-1])
    return {"law": member, "scenario": FOLLOW, "disturbance": disturbance, "estimator": "on" if estimator else "off",
            "duration_s": float(t[-1]),
            "error_rms_m": float(np.sqrt(np.mean(e**2))), "error_max_m": float(np.max(e)),
            "tilt_peak_deg": float(np.degrees(max(np.max(np.abs(r["roll"])), np.max(np.abs(r["pitch"]))))),
            "effort_rms_rad_s": float("nan"), "saturation_share": float(r["saturation_time"][-1] / t[-1]),
            "settling_s": _first_time_to_stay(t, e <= SETTLE_BAND),
            # the open field has no obstacles (the output is then the bounds' diagonal): nothing to measure
            "min_clearance_m": min_clear if scene_data(FOLLOW_SCENE)["obstacles"] else float("nan"),
            "collision": int(r["collision"][-1] > 0.5), "reached": int(r["arrived"][-1] > 0.5),
            "reach_time_s": float("nan"), "est_force_err_n": float("nan"), "est_torque_err_nm": float("nan"),
            "boundary_crossings": -1, "thrust_p2p_hold_n": float("nan"), "wall_s": time.monotonic() - started}


# ---- the plan --------------------------------------------------------------------------------

REPRESENTATIVE = ("three-obstacles", "seed")  # figures for each law, estimator on and off


def tasks(quick: bool) -> list[dict]:
    """The runs: every member x disturbance x estimator on the APF and hover missions and on the
    person following, every member x estimator on the ground/ceiling ones (undisturbed).
    --quick: two laws hovering with and without the constant wrench, one three-obstacle run,
    the ground-effect pair (continuous, switched) and the person following under the constant
    wrench, estimator off and on."""
    laws = members()
    if quick:
        two = [m for m in ("GeometricTracker", "PassivityTracker") if m in laws]
        plan = [{"kind": "fly", "member": m, "scenario": "hover", "disturbance": d, "estimator": est, "stop": 10.0}
                for m in two for d in ("none", "constant") for est in (False, True)]
        plan += [{"kind": "fly", "member": two[0], "scenario": "three-obstacles", "disturbance": "seed",
                  "estimator": True, "stop": 30.0, "keep": True}]
        plan += [{"kind": "fly", "member": two[0], "scenario": s, "disturbance": "none", "estimator": False,
                  "stop": 15.0, "keep": True} for s in ("ground", "ground-switched")]
        plan += [{"kind": "follow", "member": two[0], "disturbance": "constant", "estimator": est, "stop": 10.0}
                 for est in (False, True)]
        return plan
    plan = []
    for m in laws:
        for s in ("hover", "three-obstacles", "city", "local-minimum"):
            for d in DISTURBANCES:
                for est in (False, True):
                    keep = (s, d) == REPRESENTATIVE or (s == "hover" and d == "sine" and est)
                    plan.append({"kind": "fly", "member": m, "scenario": s, "disturbance": d, "estimator": est,
                                 "keep": keep})
        for s in GROUND_CEILING:
            for est in (False, True):
                plan.append({"kind": "fly", "member": m, "scenario": s, "disturbance": "none", "estimator": est,
                             "keep": not est})
        plan += [{"kind": "follow", "member": m, "disturbance": d, "estimator": est}
                 for d in DISTURBANCES for est in (False, True)]
    return plan


def run_task(task: dict) -> dict:
    if task["kind"] == "follow":
        return follow(task["member"], task.get("disturbance", "none"), task.get("estimator", False),
                      task.get("stop", FOLLOW_STOP))
    if "stop" in task:  # a shortened mission (--quick)
        mission = MISSIONS[task["scenario"]]
        MISSIONS[task["scenario"]] = dataclasses.replace(mission, stop=task["stop"])
        try:
            return fly(task["member"], task["scenario"], task["disturbance"], task["estimator"], task.get("keep", False))
        finally:
            MISSIONS[task["scenario"]] = mission
    return fly(task["member"], task["scenario"], task["disturbance"], task["estimator"], task.get("keep", False))


def run_all(plan: list[dict], workers: int | None = None, report=print) -> list[dict]:
    """Every task's row in plan order, on `workers` processes (default: the cores, at most 2)."""
    workers = workers or min(2, os.cpu_count() or 1)
    started = time.monotonic()
    rows: list[dict] = []
    if workers <= 1:
        for task in plan:
            rows.append(run_task(task))
            report(f"  {len(rows)}/{len(plan)} runs, {time.monotonic() - started:.0f} s")
        return rows
    import multiprocessing

    with multiprocessing.get_context("fork").Pool(workers) as pool:
        for row in pool.imap(run_task, plan):
            rows.append(row)
            if len(rows) % 8 == 0 or len(rows) == len(plan):
                report(f"  {len(rows)}/{len(plan)} runs, {time.monotonic() - started:.0f} s")
    return rows


# ---- the report ------------------------------------------------------------------------------

COLUMNS = ["law", "scenario", "disturbance", "estimator", "duration_s", "error_rms_m", "error_max_m", "tilt_peak_deg",
           "effort_rms_rad_s", "saturation_share", "settling_s", "min_clearance_m", "collision", "reached",
           "reach_time_s", "est_force_err_n", "est_torque_err_nm", "boundary_crossings", "thrust_p2p_hold_n", "wall_s"]
HEADER = ["law", "scenario", "disturbance", "est.", "t [s]", "err RMS [m]", "err max [m]", "tilt peak [deg]",
          "effort RMS [rad/s]", "saturated", "settling [s]", "min clearance [m]", "collision", "reached", "reach [s]",
          "est. force err [N]", "est. torque err [N m]", "boundary crossings", "thrust p2p hold [N]"]


def _cell(value) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, int):
        return "" if value < 0 else str(value)
    if value is None or math.isnan(value):
        return ""
    return f"{value:.3f}" if abs(value) < 100 else f"{value:.0f}"


def table(rows: list[dict]) -> str:
    """Every run as a Markdown table (HEADER's columns; the law without its "Tracker")."""
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    for r in rows:
        cells = [r["law"].removesuffix("Tracker")] + [_cell(r[k]) for k in COLUMNS[1:len(HEADER)]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def verdict(rows: list[dict], scenario: str = "three-obstacles", disturbance: str = "seed") -> str:
    """The laws ranked by tracking error RMS on `scenario` under `disturbance`, estimator off and on."""
    lines = []
    for est in ("off", "on"):
        runs = sorted((r for r in rows if r["scenario"] == scenario and r["disturbance"] == disturbance
                       and r["estimator"] == est), key=lambda r: r["error_rms_m"])
        if runs:
            ranked = ", ".join(f"{r['law'].removesuffix('Tracker')} {r['error_rms_m']:.3f} m" for r in runs)
            lines.append(f"- {scenario}, {disturbance} disturbance, estimator {est}: {ranked} (error RMS, best first)")
    return "\n".join(lines)


def render(rows: list[dict], seconds: float, margins: str) -> str:
    parts = ["# controller-bench", f"{len(rows)} runs in {seconds:.0f} s (legend: docs/controller-bench.md).",
             verdict(rows), verdict(rows, disturbance="seed-forces"), table(rows), "## Margins\n\n" + margins]
    return "\n\n".join(p for p in parts if p) + "\n"


def published_margins() -> str:
    """Each law's loop margins as docs/family-margins.md publishes them (generated by
    `python -m quadfmu.cli.family_margins`), without the file's header."""
    return (ROOT / "docs" / "family-margins.md").read_text().split("\n", 3)[-1].strip()
