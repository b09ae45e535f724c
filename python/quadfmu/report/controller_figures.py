"""controller-bench's figures, like seed 001's (quadfmu.bench.controller_bench flies the runs):
position and velocity errors, inputs, the navigator's forces, estimated vs true wrench, height at
the ground/ceiling boundary, and every law's error on the representative run."""

from __future__ import annotations

import numpy as np

from quadfmu.report.figures import _pyplot


def _save(fig, path, title: str):
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    _pyplot().close(fig)
    return path


def run_figures(row: dict, out, goal: bool, boundary: float | None, true_wrench) -> list:
    """The seed's plots of one kept run: position and velocity errors, inputs (thrust, torques),
    the navigator's forces (a goal mission), estimated vs true wrench (`true_wrench(t)`, the six
    components), height at the boundary zone (`boundary`)."""
    plt = _pyplot()
    r, t = row["record"], row["record"]["time"]
    name = f"{row['law']}-{row['scenario']}-{row['disturbance']}-est-{row['estimator']}"
    title = f"{row['law']}, {row['scenario']}, disturbance {row['disturbance']}, estimator {row['estimator']}"
    written = []
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for a in "xyz":
        axes[0].plot(t, r[f"Tracker.error_{a}"], label=f"e_{a} = ref_{a} - {a}")
        axes[1].plot(t, r[f"ApfNavigator.ref_v{a}"] - r[f"Quadrotor.v{a}"], label=f"ref_v{a} - v{a}")
    axes[0].set_ylabel("position error [m]")
    axes[1].set_ylabel("velocity error [m/s]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(fontsize=8)
    written.append(_save(fig, out / f"{name}-errors.png", title + ": position and velocity errors"))
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(t, r["Tracker.thrust_cmd"], label="u_T (thrust_cmd)")
    axes[0].set_ylabel("thrust [N]")
    for a in "xyz":
        axes[1].plot(t, r[f"Tracker.torque_{a}"], label=f"tau_{a}")
    axes[1].set_ylabel("torque [N m]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(fontsize=8)
    written.append(_save(fig, out / f"{name}-inputs.png", title + ": inputs"))
    if goal:
        fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
        for ax, kind in zip(axes, ("att", "rep", "esc")):
            for a in "xyz":
                ax.plot(t, r[f"ApfNavigator.f_{kind}_{a}"], label=f"F_{kind},{a}")
            ax.set_ylabel(f"F_{kind} [m/s]")
            ax.legend(fontsize=8)
        axes[-1].set_xlabel("time [s]")
        written.append(_save(fig, out / f"{name}-forces.png", title + ": APF forces at the reference point"))
    if row["estimator"] == "on":
        true = np.stack([true_wrench(float(s)) for s in t])
        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        for i, a in enumerate("xyz"):
            line, = axes[0].plot(t, r[f"Tracker.est_force_{a}"], label=f"estimated f_{a}")
            axes[0].plot(t, true[:, i], ls="--", color=line.get_color(), label=f"true f_{a}")
            line, = axes[1].plot(t, r[f"Tracker.est_torque_{a}"], label=f"estimated tau_{a}")
            axes[1].plot(t, true[:, 3 + i], ls="--", color=line.get_color(), label=f"true tau_{a}")
        axes[0].set_ylabel("force [N] (world)")
        axes[1].set_ylabel("torque [N m] (body)")
        axes[1].set_xlabel("time [s]")
        for ax in axes:
            ax.legend(fontsize=7, ncol=3)
        written.append(_save(fig, out / f"{name}-wrench.png", title + ": estimated vs true wrench"))
    if boundary:
        fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        axes[0].plot(t, r["Quadrotor.z"], label="z")
        axes[0].plot(t, r["ApfNavigator.ref_z"], ls="--", label="ref_z")
        axes[0].axhline(boundary, color="k", lw=0.8, label="the seed's boundary (4 rho)")
        axes[0].set_ylabel("z [m]")
        axes[1].plot(t, r["Quadrotor.thrust"], label="thrust u_T (with the effect)")
        axes[1].set_ylabel("thrust [N]")
        axes[1].set_xlabel("time [s]")
        for ax in axes:
            ax.legend(fontsize=8)
        written.append(_save(fig, out / f"{name}-height.png", title + ": height and thrust at the boundary zone"))
    return written


def comparison_figure(rows: list[dict], out, representative: tuple[str, str]) -> list:
    """The seed's Figure 28: every law's position error norm on the representative run (scenario,
    disturbance), estimator off and on."""
    kept = [r for r in rows if "record" in r and (r["scenario"], r["disturbance"]) == representative]
    if not kept:
        return []
    fig, axes = _pyplot().subplots(2, 1, figsize=(9, 6), sharex=True)
    for ax, est in zip(axes, ("off", "on")):
        for r in (k for k in kept if k["estimator"] == est):
            rec = r["record"]
            ax.plot(rec["time"], np.sqrt(rec["Tracker.error_x"] ** 2 + rec["Tracker.error_y"] ** 2 + rec["Tracker.error_z"] ** 2),
                    label=r["law"])
        ax.set_ylabel(f"|e| [m], estimator {est}")
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("time [s]")
    return [_save(fig, out / "laws-three-obstacles-seed.png",
                  "seed001-three-obstacles with the seed's disturbance: position error of every law")]
