"""mission-bench's figures, like seed 003's (quadfmu.bench.mission_bench flies the runs): position
errors over time of every law on each mission, nominal and under d(t), with the seed's stated order
of magnitude; the commanded thrust; the inputs (rotor speeds, and the tilts of the tilting
airframe); the attitude against the one to hold. Each row carries its record ("record", every
10 ms) and the instance names of its law and plant ("units")."""

from __future__ import annotations

import numpy as np

from quadfmu.report.controller_figures import _save
from quadfmu.report.figures import _pyplot

SOURCE = "MissionTrajectory"


def _short(law: str) -> str:
    return law.removesuffix("Tracker").removesuffix("Controller")


def _pick(rows, mission: str, disturbance: str, laws=None) -> list[dict]:
    return [r for r in rows if r["mission"] == mission and r["disturbance"] == disturbance
            and "record" in r and (laws is None or r["law"] in laws)]


def _error(row) -> np.ndarray:
    r, plant = row["record"], row["units"]["plant"]
    return np.sqrt(sum((r[f"{SOURCE}.ref_{a}"] - r[f"{plant}.{a}"]) ** 2 for a in "xyz"))


def error_figure(rows, mission: str, out) -> list:
    """The position error norm of every law on `mission`, nominal and under d(t) (log scale); a
    dashed line at the seed's stated order where it states one (the seed's Figs. 1, 3, 9, 11, 15-28)."""
    plt = _pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    drawn = False
    for ax, d in zip(axes, ("nominal", "disturbed")):
        for row in _pick(rows, mission, d):
            line, = ax.semilogy(row["record"]["time"], np.maximum(_error(row), 1e-7), lw=1, label=_short(row["law"]))
            drawn = True
            if np.isfinite(row["seed_position_order_m"]):
                ax.axhline(row["seed_position_order_m"], ls="--", lw=0.8, color=line.get_color(),
                           label=f"seed 003, {_short(row['law'])}")
        ax.set_ylabel("|p_ref - p| [m]" + (", d(t)" if d == "disturbed" else ", nominal"))
        ax.legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("time [s]")
    if not drawn:
        plt.close(fig)
        return []
    return [_save(fig, out / f"errors-{mission}.png", f"{mission}: position error of every law (dashed: the seed's order)")]


def thrust_figure(rows, missions, out, name: str) -> list:
    """The commanded thrust of every law on each of `missions`, nominal (the seed's Figs. 7-8,
    13-14: u_T and the z component of U_f; 25-26: the z component of f_P, here the body force
    command's z and the norm)."""
    plt = _pyplot()
    fig, axes = plt.subplots(len(missions), 1, figsize=(9, 3 * len(missions)), sharex=True, squeeze=False)
    for ax, mission in zip(axes[:, 0], missions):
        for row in _pick(rows, mission, "nominal"):
            r, law = row["record"], row["units"]["law"]
            if f"{law}.thrust_cmd" in r.dtype.names:
                ax.plot(r["time"], r[f"{law}.thrust_cmd"], lw=1, label=f"{_short(row['law'])} u_T")
            else:
                line, = ax.plot(r["time"], r[f"{law}.force_cmd_z"], lw=1, label=f"{_short(row['law'])} f_z (body)")
                norm = np.sqrt(sum(r[f"{law}.force_cmd_{a}"] ** 2 for a in "xyz"))
                ax.plot(r["time"], norm, lw=0.8, ls=":", color=line.get_color(), label=f"{_short(row['law'])} |f|")
        ax.set_ylabel(f"thrust [N], {mission}")
        ax.legend(fontsize=7, ncol=3)
    axes[-1, 0].set_xlabel("time [s]")
    return [_save(fig, out / f"thrust-{name}.png", f"commanded thrust, nominal ({name})")]


def inputs_figure(rows, mission: str, laws, out, name: str) -> list:
    """The rotor speed commands (and the tilt commands, where the law has them) of `laws` on
    `mission`, nominal: one column per law."""
    kept = [r for law in laws for r in _pick(rows, mission, "nominal", [law])]
    if not kept:
        return []
    tilting = any(f"{r['units']['law']}.tilt_cmd_1" in r["record"].dtype.names for r in kept)
    plt = _pyplot()
    fig, axes = plt.subplots(2 if tilting else 1, len(kept), figsize=(9, 6 if tilting else 3.5), sharex=True,
                             squeeze=False)
    for col, row in enumerate(kept):
        r, law = row["record"], row["units"]["law"]
        for i in range(1, 5):
            axes[0, col].plot(r["time"], r[f"{law}.rotor_speed_cmd_{i}"], lw=0.8, label=f"w_{i}")
            if tilting:
                axes[1, col].plot(r["time"], np.degrees(r[f"{law}.tilt_cmd_{i}"]), lw=0.8, label=f"alpha_{i}")
        axes[0, col].set_title(_short(row["law"]), fontsize=9)
        axes[0, col].set_ylabel("rotor speed cmd [rad/s]")
        if tilting:
            axes[1, col].set_ylabel("tilt cmd [deg]")
        for ax in axes[:, col]:
            ax.legend(fontsize=7, ncol=4)
        axes[-1, col].set_xlabel("time [s]")
    return [_save(fig, out / f"inputs-{name}.png", f"{mission}, nominal: inputs")]


def attitude_figure(rows, mission: str, laws, out, name: str) -> list:
    """Roll, pitch and yaw of the plant against the attitude to hold (the mission's reference on
    the tilting airframe, the law's command on the co-planar one) of `laws` on `mission`, nominal
    (the seed's Figs. 5-6)."""
    kept = [r for law in laws for r in _pick(rows, mission, "nominal", [law])]
    if not kept:
        return []
    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for row in kept:
        r, law, plant = row["record"], row["units"]["law"], row["units"]["plant"]
        own = f"{law}.roll_des" in r.dtype.names
        for ax, angle in zip(axes, ("roll", "pitch", "yaw")):
            want = r[f"{law}.{angle}_des"] if own else r[f"{SOURCE}.ref_{angle}"]
            line, = ax.plot(r["time"], np.degrees(r[f"{plant}.{angle}"]), lw=1, label=f"{_short(row['law'])} {angle}")
            ax.plot(r["time"], np.degrees(want), lw=0.8, ls="--", color=line.get_color(),
                    label=f"{_short(row['law'])} {angle}_des" if own else f"{angle} reference")
    for ax, angle in zip(axes, ("roll", "pitch", "yaw")):
        ax.set_ylabel(f"{angle} [deg]")
        ax.legend(fontsize=7, ncol=4)
    axes[-1].set_xlabel("time [s]")
    return [_save(fig, out / f"attitude-{name}.png", f"{mission}, nominal: attitude against the one to hold (dashed)")]


def mission_figures(rows, out, coplanar_missions, tilting_missions, seed_coplanar, tilting_laws) -> list:
    """The bench's ten figures: the error of every law on each of the four missions, thrust,
    inputs and attitude of each airframe (`seed_coplanar`: the co-planar laws shown for the
    inputs and attitude, seed 003's hierarchical and ASMC)."""
    written = []
    for mission in (*coplanar_missions, *tilting_missions):
        written += error_figure(rows, mission, out)
    written += thrust_figure(rows, coplanar_missions, out, "coplanar")
    written += thrust_figure(rows, tilting_missions, out, "tilting")
    written += inputs_figure(rows, coplanar_missions[0], seed_coplanar, out, "coplanar")
    written += inputs_figure(rows, tilting_missions[-1], tilting_laws, out, "tilting")
    written += attitude_figure(rows, coplanar_missions[0], seed_coplanar, out, "coplanar")
    written += attitude_figure(rows, tilting_missions[-1], tilting_laws, out, "tilting")
    return written
