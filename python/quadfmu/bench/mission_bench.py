"""mission-bench: seed 003's inspection missions (issue 19, item 7). Every co-planar law (the
tracking family: dist/manifest.json's identifiers ending in "Tracker") flies coplanar-square and
coplanar-circle on the Quadrotor through `wiring/mission_tracking.json`, and every tilting law
(the models that command `tilt_cmd_1`: HolocopterController, NmpcController) flies tilting-square
and tilting-circle on the TiltingQuadrotor through `wiring/mission_tilting.json`, each nominal and
under seed 003's d(t) = sin(0.2 t) N on each of the plant's force_ext_x/y/z inputs, to the
mission's `mission_end`. Command line: `python -m quadfmu.cli.mission_bench`.

Each flight is the wiring on the fmpy master (`quadfmu.sim.cosim`: 2 ms Gauss-Seidel exchange in
unit order MissionTrajectory, law, plant), the law unit's model swapped for the law; d(t) is set
after every exchange, before each step (a zero-order hold at the step), as tests/mission_tracking.rs
and tests/common/tilting.rs do in-process. The statistics are taken at every exchange.
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil
import time

import numpy as np

from quadfmu import ROOT
from quadfmu.sim import manifest
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.parameters import parameters
from quadfmu.sim.roles import loop
from quadfmu.sim.scenario import Scenario
from quadfmu.sim.wiring import load

WIRINGS = {"coplanar": ROOT / "wiring" / "mission_tracking.json", "tilting": ROOT / "wiring" / "mission_tilting.json"}
MISSIONS = {"coplanar": ("coplanar-square", "coplanar-circle"), "tilting": ("tilting-square", "tilting-circle")}
DISTURBANCES = ("nominal", "disturbed")
SINE_RATE = 0.2  # rad/s: d(t) = sin(0.2 t) N on each force component
FORCE = ("force_ext_x", "force_ext_y", "force_ext_z")
START_Z = 1.0  # m: every mission starts at rest 1 m up at the origin
QUICK_STOP = 4.0  # s: the prefix --quick flies (inside the 10 s ascent)
KEEP_EVERY = 5  # the kept record (for the figures) has every 5th exchange: 10 ms
SOURCE = "MissionTrajectory"
REFERENCE = ["ref_x", "ref_y", "ref_z", "ref_yaw", "ref_roll", "ref_pitch", "mission_end"]
PLANT_EXTRA = {"coplanar": ["vz"], "tilting": ["vz", "tilt_1", "tilt_2", "tilt_3", "tilt_4"]}

#: Seed 003's stated orders of magnitude (its own ideal, wrench-driven models and gains):
#: (law, mission, disturbance) -> (position error [m], attitude error [rad] or None, note).
#: Under d(t) the seed shows the co-planar circle only ("the behavior observed in the square
#: trajectory is essentially equivalent") and the tilting square only.
SEED = {
    ("HierarchicalTracker", "coplanar-square", "nominal"): (1e-4, 1e-4, "Figs. 1-2"),
    ("HierarchicalTracker", "coplanar-circle", "nominal"): (1e-5, 1e-5, "Figs. 3-4"),
    ("HierarchicalTracker", "coplanar-square", "disturbed"): (1e-1, None, "circle's Fig. 15, 'essentially equivalent'"),
    ("HierarchicalTracker", "coplanar-circle", "disturbed"): (1e-1, None, "Fig. 15"),
    ("AsmcTracker", "coplanar-square", "nominal"): (1e-6, 1e-3, "Figs. 9-10"),
    ("AsmcTracker", "coplanar-circle", "nominal"): (1e-6, 1e-3, "Figs. 11-12"),
    ("AsmcTracker", "coplanar-square", "disturbed"): (1e-3, None, "circle's Fig. 16, 'essentially equivalent'"),
    ("AsmcTracker", "coplanar-circle", "disturbed"): (1e-3, None, "Fig. 16"),
    ("HolocopterController", "tilting-square", "nominal"): (1e-4, 1e-3, "Figs. 17-18; yaw 1e-2"),
    ("HolocopterController", "tilting-circle", "nominal"): (1e-4, 1e-2, "Figs. 19-20"),
    ("HolocopterController", "tilting-square", "disturbed"): (1e-3, None, "Fig. 27"),
    ("NmpcController", "tilting-square", "nominal"): (1e-3, 1e-2, "Figs. 21-22; yaw 1e-1 (0.17 rad steady)"),
    ("NmpcController", "tilting-circle", "nominal"): (1e-3, 1e-2, "Figs. 23-24; yaw 1e-1 (0.17 rad steady)"),
    ("NmpcController", "tilting-square", "disturbed"): (1e-3, None, "Fig. 28, 'same order as nominal'"),
}


def coplanar_laws() -> list[str]:
    """The tracking family, seed 003's two laws (Hierarchical, ASMC) first, then the others in
    manifest order."""
    family = [e.identifier for e in manifest.load() if e.identifier.endswith("Tracker")]
    first = [m for m in ("HierarchicalTracker", "AsmcTracker") if m in family]
    return first + [m for m in family if m not in first]


def tilting_laws() -> list[str]:
    """The models that command the TiltingQuadrotor's tilts (manifest order)."""
    return [e.identifier for e in manifest.load() if "tilt_cmd_1" in e.outputs]


def plan(quick: bool = False) -> list[dict]:
    """The 32 flights (with the default registry): every law x its airframe's missions x
    nominal/disturbed; --quick flies the first QUICK_STOP s of each."""
    laws = {"coplanar": coplanar_laws(), "tilting": tilting_laws()}
    return [{"airframe": a, "law": law, "mission": m, "disturbance": d, "stop": QUICK_STOP if quick else None}
            for a in ("coplanar", "tilting") for law in laws[a] for m in MISSIONS[a] for d in DISTURBANCES]


class _Starts(Scenario):
    """The host of the mission wirings: each model's start values (no scene is read)."""

    def __init__(self, values: dict[str, dict]):
        super().__init__("open")
        self.values = values

    def start_values(self) -> dict[str, dict]:
        return self.values


def disturbance(t: float, disturbed: bool) -> float:
    """d(t) [N] on each force axis."""
    return math.sin(SINE_RATE * t) if disturbed else 0.0


def fly(airframe: str, law: str, mission: str, disturbance_name: str, stop: float | None = None,
        version: str = "fmi3") -> dict:
    """One flight to the mission's end (or to `stop`); its row, with the record under "record"
    (every KEEP_EVERY-th exchange)."""
    wiring = load(WIRINGS[airframe])
    unit = loop(wiring).controller.name
    wiring = dataclasses.replace(wiring, units=[dataclasses.replace(u, model=law) if u.name == unit else u
                                                for u in wiring.units])
    parts = loop(wiring)
    plant = parts.plant.name
    disturbed = disturbance_name == "disturbed"
    started = time.monotonic()
    sim = CoSimulation(_Starts({SOURCE: {"mission": mission}, law: {"z": START_Z}}), version, wiring=wiring,
                       extra={SOURCE: REFERENCE, plant: PLANT_EXTRA[airframe]})
    try:
        src = sim.units[SOURCE]
        end = src.get_reals(src.vrs(["mission_end"]))[0]
        r = sim.run(min(end, stop) if stop else end, every=1, progress=False,
                    inputs=(lambda s: {plant: dict.fromkeys(FORCE, disturbance(s.time, True))}) if disturbed else None)
        counters = {}
        if "nmpc_solves" in sim.units[unit].var:
            u = sim.units[unit]
            get = u.fmu.getInt32 if version == "fmi3" else u.fmu.getInteger
            counters = dict(zip(("nmpc_solves", "nmpc_fallbacks"), get(u.vrs(["nmpc_solves", "nmpc_fallbacks"]))))
    finally:
        sim.close()
        shutil.rmtree(sim.directory, ignore_errors=True)
    seed = SEED.get((law, mission, disturbance_name), (math.nan, math.nan, ""))
    row = {"airframe": airframe, "law": law, "mission": mission, "disturbance": disturbance_name,
           **measure(r, airframe, unit, plant, law, parts.plant.model), "nmpc_solves": counters.get("nmpc_solves", -1),
           "nmpc_fallbacks": counters.get("nmpc_fallbacks", -1),
           "seed_position_order_m": seed[0], "seed_attitude_order_rad": math.nan if seed[1] is None else seed[1],
           "seed_note": seed[2], "wall_s": time.monotonic() - started}
    row["record"] = r[::KEEP_EVERY]
    row["units"] = {"law": unit, "plant": plant}
    return row


def rotation(roll, pitch, yaw) -> np.ndarray:
    """ZYX rotation matrices (n, 3, 3), body to world, of arrays of angles [rad]."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.stack([np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
                     np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
                     np.stack([-sp, cp * sr, cp * cr], -1)], -2)


def attitude_error(r: np.ndarray, airframe: str, law_unit: str, plant: str) -> np.ndarray:
    """The angle [rad] between the plant's attitude and the attitude to hold: the mission's
    reference (roll, pitch, yaw) on the tilting airframe; the law's own command (roll_des,
    pitch_des, yaw_des, from its position loop) on the co-planar one, whose reference carries
    the yaw alone."""
    if airframe == "tilting":
        want = rotation(r[f"{SOURCE}.ref_roll"], r[f"{SOURCE}.ref_pitch"], r[f"{SOURCE}.ref_yaw"])
    else:
        want = rotation(r[f"{law_unit}.roll_des"], r[f"{law_unit}.pitch_des"], r[f"{law_unit}.yaw_des"])
    have = rotation(r[f"{plant}.roll"], r[f"{plant}.pitch"], r[f"{plant}.yaw"])
    cos = (np.einsum("nji,nji->n", want, have) - 1.0) / 2.0  # trace(want^T have) = 1 + 2 cos(angle)
    return np.arccos(np.clip(cos, -1.0, 1.0))


def thrust(r: np.ndarray, airframe: str, law_unit: str) -> np.ndarray:
    """The law's commanded total thrust [N]: thrust_cmd, or the norm of the tilting law's body
    force command."""
    if airframe == "tilting":
        return np.sqrt(sum(r[f"{law_unit}.force_cmd_{a}"] ** 2 for a in "xyz"))
    return r[f"{law_unit}.thrust_cmd"]


def measure(r: np.ndarray, airframe: str, law_unit: str, plant: str, law: str, plant_model: str) -> dict:
    """A flight's row: position error (mission reference - plant position) RMS, max and at the end;
    attitude error RMS and max; the largest body roll or pitch; the commanded thrust's range; the
    rotor speed commands (largest, RMS deviation from hover, share of exchanges at a limit or,
    tilting, with the allocation clamped); the largest tilt command."""
    e = np.sqrt(sum((r[f"{SOURCE}.ref_{a}"] - r[f"{plant}.{a}"]) ** 2 for a in "xyz"))
    att = np.degrees(attitude_error(r, airframe, law_unit, plant))
    w = np.stack([r[f"{law_unit}.rotor_speed_cmd_{i}"] for i in range(1, 5)])
    p, gains = parameters(plant_model), parameters(law)
    hover = math.sqrt(p["mass"].start * p["g"].start / (4 * p["k_f"].start))
    if airframe == "tilting":
        saturated = r[f"{law_unit}.allocation_saturated"] > 0.5
        tilt_cmd = float(np.degrees(np.max(np.abs([r[f"{law_unit}.tilt_cmd_{i}"] for i in range(1, 5)]))))
    else:
        w_min, w_max = gains["w_min"].start, gains["w_max"].start
        saturated = np.any((w <= w_min + 1e-9) | (w >= w_max - 1e-9), axis=0)
        tilt_cmd = math.nan
    f = thrust(r, airframe, law_unit)
    return {
        "duration_s": float(r["time"][-1]),
        "error_rms_m": float(np.sqrt(np.mean(e**2))), "error_max_m": float(np.max(e)), "error_final_m": float(e[-1]),
        "attitude_rms_deg": float(np.sqrt(np.mean(att**2))), "attitude_max_deg": float(np.max(att)),
        "tilt_peak_deg": float(np.degrees(max(np.max(np.abs(r[f"{plant}.roll"])), np.max(np.abs(r[f"{plant}.pitch"]))))),
        "thrust_min_n": float(np.min(f)), "thrust_max_n": float(np.max(f)),
        "rotor_cmd_max_rad_s": float(np.max(w)), "effort_rms_rad_s": float(np.sqrt(np.mean((w - hover) ** 2))),
        "saturation_share": float(np.mean(saturated)), "tilt_cmd_max_deg": tilt_cmd,
    }


def run_task(task: dict, version: str = "fmi3") -> dict:
    return fly(task["airframe"], task["law"], task["mission"], task["disturbance"], task["stop"], version)


def _run_task(args):
    return run_task(*args)


def run_all(tasks: list[dict], version: str = "fmi3", workers: int = 1, report=print) -> list[dict]:
    """Every task's row in plan order, in this process or on `workers` forked processes."""
    started = time.monotonic()
    rows: list[dict] = []
    if workers <= 1:
        results = map(_run_task, ((t, version) for t in tasks))
        pool = None
    else:
        import multiprocessing

        pool = multiprocessing.get_context("fork").Pool(min(workers, os.cpu_count() or 1))
        results = pool.imap(_run_task, [(t, version) for t in tasks])
    try:
        for row in results:
            rows.append(row)
            report(f"  {len(rows)}/{len(tasks)} {row['law']} {row['mission']} {row['disturbance']}: "
                   f"RMS {row['error_rms_m']:.4g} m ({time.monotonic() - started:.0f} s)")
    finally:
        if pool is not None:
            pool.close()
            pool.join()
    return rows


# ---- the report ------------------------------------------------------------------------------

COLUMNS = ["airframe", "law", "mission", "disturbance", "duration_s", "error_rms_m", "error_max_m", "error_final_m",
           "attitude_rms_deg", "attitude_max_deg", "tilt_peak_deg", "thrust_min_n", "thrust_max_n",
           "rotor_cmd_max_rad_s", "effort_rms_rad_s", "saturation_share", "tilt_cmd_max_deg", "nmpc_solves",
           "nmpc_fallbacks", "seed_position_order_m", "seed_attitude_order_rad", "seed_note", "wall_s"]


def _g(value, digits: int = 3) -> str:
    """A number to `digits` significant digits; empty for NaN and the -1 of "not this law"."""
    if isinstance(value, (int, np.integer)):
        return "" if value < 0 else str(value)
    if value is None or math.isnan(value):
        return ""
    return f"{value:.{digits}g}"


def _order(value) -> str:
    return "" if value is None or math.isnan(value) else f"1e{round(math.log10(value))}"


def short(law: str) -> str:
    return law.removesuffix("Tracker").removesuffix("Controller")


def table(rows: list[dict]) -> str:
    """Every flight as a Markdown table, the seed's orders of magnitude beside ours."""
    header = ["law", "mission", "d(t)", "t [s]", "pos. err RMS [m]", "pos. err max [m]", "seed's pos. err [m]",
              "att. err max [deg]", "seed's att. err [rad]", "tilt peak [deg]", "thrust [N]", "rotor cmd max [rad/s]",
              "tilt cmd max [deg]", "saturated", "NMPC fallbacks / solves", "seed's figure"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        nmpc = f"{r['nmpc_fallbacks']} / {r['nmpc_solves']}" if r["nmpc_solves"] >= 0 else ""
        cells = [short(r["law"]), r["mission"], "yes" if r["disturbance"] == "disturbed" else "no",
                 _g(r["duration_s"]), _g(r["error_rms_m"]), _g(r["error_max_m"]), _order(r["seed_position_order_m"]),
                 _g(r["attitude_max_deg"]), _order(r["seed_attitude_order_rad"]), _g(r["tilt_peak_deg"]),
                 f"{r['thrust_min_n']:.2f}-{r['thrust_max_n']:.2f}", _g(r["rotor_cmd_max_rad_s"], 4),
                 _g(r["tilt_cmd_max_deg"]), _g(r["saturation_share"]), nmpc, r["seed_note"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _find(rows, law, mission, disturbance):
    return next((r for r in rows if (r["law"], r["mission"], r["disturbance"]) == (law, mission, disturbance)), None)


def findings(rows: list[dict]) -> str:
    """The seed's comparisons, measured: ASMC against hierarchical under d(t), the NMPC against the
    holocopter law, every flight stable (error below 1 m) and the NMPC's fallback share."""
    lines = []
    for mission in MISSIONS["coplanar"]:
        a, h = _find(rows, "AsmcTracker", mission, "disturbed"), _find(rows, "HierarchicalTracker", mission, "disturbed")
        if a and h:
            less = 100 * (1 - a["error_rms_m"] / h["error_rms_m"])
            verdict = f"{less:.1f} % smaller, as the seed concludes" if less > 0 else \
                f"{-less:.1f} % larger, where the seed finds it smaller"
            lines.append(f"- {mission} under d(t): ASMC {a['error_rms_m']:.3g} m RMS against hierarchical "
                         f"{h['error_rms_m']:.3g} m: {verdict} (its orders: {_order(a['seed_position_order_m'])} "
                         f"against {_order(h['seed_position_order_m'])} m).")
    for mission in MISSIONS["tilting"]:
        for d in DISTURBANCES:
            n, h = _find(rows, "NmpcController", mission, d), _find(rows, "HolocopterController", mission, d)
            if n and h:
                lines.append(f"- {mission}, {d}: NMPC {n['error_rms_m']:.3g} m RMS against holocopter "
                             f"{h['error_rms_m']:.3g} m ({h['error_rms_m'] / n['error_rms_m']:.1f} times smaller).")
    unstable = [r for r in rows if not r["error_max_m"] < 1.0]
    lines.append(f"- Every flight's position error stays below 1 m ({len(rows) - len(unstable)} of {len(rows)})"
                 + (": not " + ", ".join(f"{short(r['law'])} {r['mission']} {r['disturbance']}" for r in unstable)
                    if unstable else "."))
    nmpc = [r for r in rows if r["nmpc_solves"] > 0]
    if nmpc:
        solves, fallbacks = sum(r["nmpc_solves"] for r in nmpc), sum(r["nmpc_fallbacks"] for r in nmpc)
        lines.append(f"- NMPC: {fallbacks} fallbacks in {solves} solves ({100 * fallbacks / solves:.2f} %; the bar is <= 1 %).")
    return "\n".join(lines)


def static_error(law: str, prefix: str, mass: float) -> float:
    """The quasi-static error [m] of a PD position loop under d(t)'s peak, 1 N on each axis:
    |(1 / (m k_xy), 1 / (m k_xy), 1 / (m k_z))| with the law's gains `<prefix>_xy`, `<prefix>_z`."""
    g = parameters(law)
    return math.sqrt(2 / (mass * g[f"{prefix}_xy"].start) ** 2 + 1 / (mass * g[f"{prefix}_z"].start) ** 2)


def why(rows: list[dict]) -> str:
    """Why our errors are larger than the seed's orders of magnitude: the plants' and laws'
    constants (read from the modelDescriptions) and the measured range of the nominal errors."""
    q, t = parameters("Quadrotor"), parameters("TiltingQuadrotor")
    hier, holo, nmpc = parameters("HierarchicalTracker"), parameters("HolocopterController"), parameters("NmpcController")
    nominal = sorted((r for r in rows if r["disturbance"] == "nominal"), key=lambda r: r["error_rms_m"])
    measured = ""
    if nominal:
        lo, hi = nominal[0], nominal[-1]
        measured = (f": nominal RMS errors from {lo['error_rms_m']:.2g} m ({short(lo['law'])}, {lo['mission']}) to "
                    f"{hi['error_rms_m']:.2g} m ({short(hi['law'])}, {hi['mission']})")
    peaks = []
    for law, prefix, airframe in (("HierarchicalTracker", "hier_kp", "Quadrotor"),
                                  ("HolocopterController", "holo_kp", "TiltingQuadrotor")):
        flown = [r["error_max_m"] for r in rows if r["law"] == law and r["disturbance"] == "disturbed"]
        if flown:
            bound = static_error(law, prefix, parameters(airframe)["mass"].start)
            peaks.append(f"{short(law)} {bound:.3g} m, {max(flown):.3g} m flown")
    return (
        "Why ours differ from the seed's: the seed flies ideal models, the thrust and torques (co-planar) or the "
        "wrench (tilting) applied directly, with gains tuned for them. Here the rotors follow their commands with "
        f"a first-order motor lag ({1e3 * q['tau_motor'].start:.1f} ms), the tilts through a servo "
        f"({1e3 * t['tau_servo'].start:.0f} ms lag, {t['tilt_rate_max'].start:.0f} rad/s rate limit), every law "
        f"samples and holds its command for {1e3 * hier['sample_period'].start:.0f} ms (the NMPC solves every "
        f"{1e3 * nmpc['sample_period'].start:.0f} ms), and both plants have drag (A_T {q['drag_x'].start} N s/m "
        "horizontally) that no law cancels. With those lags the seed's gains do not hold (e.g. the ASMC's lambda_L = k_L = "
        "diag(20, 20, 50) leaves the square by metres: tests/mission_tracking.rs), so the laws fly slower loops "
        f"(e.g. the hierarchical law's k_p = {hier['hier_kp_xy'].start:g} 1/s^2 horizontally, the holocopter's "
        f"{holo['holo_kp_xy'].start:g} 1/s^2){measured}, against the seed's 1e-6 to 1e-3 m. Under d(t) no law has a "
        "disturbance estimate (the wrench estimator is off, as in the seed), so the error is about the disturbance "
        "over the position gain: at d(t)'s 1 N peak on each axis, |(1/(m k_xy), 1/(m k_xy), 1/(m k_z))| = "
        + ("; ".join(peaks) if peaks else "-") + ". The ASMC's adaptive bounds, at the seed's Gamma = 0.001, stay "
        "near 0, so it flies as a PD (docs/tracking-family.md). Cascade, Geometric and Passivity are seed 001's laws: "
        "seed 003 gives no figure for them."
    )


def render(rows: list[dict], seconds: float, quick: bool, figures: list[str]) -> str:
    """The Markdown report: the command, the findings, the table, why ours differ, the figures."""
    parts = ["# mission-bench",
             f"{len(rows)} flights{' (--quick: the first %g s of each)' % QUICK_STOP if quick else ''} in "
             f"{seconds:.0f} s (`python -m quadfmu.cli.mission_bench`; python/quadfmu/bench/mission_bench.py). "
             "Seed 003's missions through wiring/mission_tracking.json and wiring/mission_tilting.json on the fmpy "
             "master, 2 ms exchange, nominal and under d(t) = sin(0.2 t) N on each force axis; statistics at every "
             "exchange. Position error: the mission's reference minus the plant's position. Attitude error: the "
             "angle between the plant's attitude and the one to hold (tilting: the mission's roll, pitch and yaw; "
             "co-planar: the law's roll_des, pitch_des, yaw_des). Thrust: the law's command (tilting: the norm of its "
             "body force). Saturated: the share of exchanges with a rotor command at w_min or w_max (tilting: with the "
             "allocation clamped). The seed's columns are its stated orders of magnitude (its text beside the figure "
             "named); empty where it states none.",
             findings(rows), table(rows), why(rows)]
    if figures:
        parts.append("## Figures\n\n" + "\n".join(f"![{f}](figures/{f})" for f in figures))
    return "\n\n".join(parts) + "\n"
