"""Stability margins of every loop of the closed loop, from the FMUs' exact linear models: the
sampled interconnection, the loop breaks, the margins, the figures.
Command line: `python -m quadfmu.cli.loops`.
"""

from __future__ import annotations

import math
import pathlib
import warnings
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg

from quadfmu import fmu_path
from quadfmu.analysis.linearize import linearize
from quadfmu.analysis.trim import (ADAPTIVE_PREFIX, CONTROLLER, PERSON_POSITION, PLANT, POSE, PLANT_OUTPUTS, SENSORS, ROTOR_COMMANDS, WRENCH,
                                   OperatingPoint, following, hover, turn)
from quadfmu.sim.wiring import load

CHANNELS = ["thrust", "roll", "pitch", "yaw"]
POSITION_LOOPS = ["x", "y", "z"]


@dataclass
class Margins:
    loop: str
    gain_margin_db: float  # the gain increase to instability (inf: none)
    lower_gain_margin_db: float  # the gain decrease to instability, <= 0 (-inf: none)
    phase_margin_deg: float  # the smallest over the gain crossovers
    disk_margin: float
    disk_gain_margin_db: float
    disk_phase_margin_deg: float
    crossover: float  # the highest gain crossover [rad/s]
    peak_sensitivity: float  # Ms = max |S|


@dataclass
class LoopModel:
    """The discrete-time pieces at one operating point."""

    point: OperatingPoint
    plant: control.StateSpace  # wrench u_* -> plant outputs
    controller: control.StateSpace  # *_meas (+ person, sensors) -> wrench c_*
    sensors: control.StateSpace | None
    mixer: np.ndarray  # rotor commands = mixer @ wrench
    mixer_residual: float
    period: float

    def systems(self, broken: tuple[str, str] | None) -> list:
        """Every block, with every loop connection closed except `broken` = (from, to): that
        connection is cut and `to` is driven by the injection `d` instead."""
        dt = self.period
        blocks = [self.plant, self.controller] + ([self.sensors] if self.sensors is not None else [])
        for c in CHANNELS:
            if broken is None or broken[1] != f"u_{c}":
                blocks.append(control.ss([], [], [], [[1.0]], dt=dt, inputs=[f"c_{c}"], outputs=[f"u_{c}"], name=f"close_{c}"))
        for s in PLANT_OUTPUTS:
            if broken is None or broken[1] != f"{s}_meas":
                blocks.append(control.ss([], [], [], [[1.0]], dt=dt, inputs=[s], outputs=[f"{s}_meas"], name=f"close_{s}"))
        if broken is not None:
            blocks.append(control.ss([], [], [], [[1.0]], dt=dt, inputs=["d"], outputs=[broken[1]], name="inject"))
        return blocks

    def loop(self, broken: tuple[str, str]) -> control.StateSpace:
        """The loop transfer at a break: L = -(from / d)."""
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            g = control.interconnect(self.systems(broken), inplist=["d"], outlist=[broken[0]], check_unused=False)
        return control.ss(g.A, g.B, -g.C, -g.D, dt=self.period, name=f"L_{broken[0]}")

    def closed(self, inputs: list[str], outputs: list[str]) -> control.StateSpace:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return control.interconnect(self.systems(None), inplist=inputs, outlist=outputs, check_unused=False)


def wrench_break(channel: str) -> tuple[str, str]:
    return (f"c_{channel}", f"u_{channel}")


def measurement_break(signal: str) -> tuple[str, str]:
    return (signal, f"{signal}_meas")


def held_states_removed(sys_: control.StateSpace, kept: list[str]) -> control.StateSpace:
    """`sys_` with only the states `kept`. The others must be held (zero rows of A and B) and
    read by nothing (zero columns of A and C, exactly): modes at s = 0 that no input reaches and
    no output sees, so every transfer function is unchanged, and they are no closed-loop poles.
    Frozen adaptive estimates (`trim.ADAPTIVE_PREFIX`) are parameters of the linear model, not
    states: they are removed unchecked (a perturbation of them is 0 by definition)."""
    labels = list(sys_.state_labels)
    keep = [labels.index(s) for s in kept]
    drop = [i for i in range(len(labels)) if i not in keep and not labels[i].startswith(ADAPTIVE_PREFIX)]
    coupled = np.abs(sys_.A[drop]).max(initial=0.0) + np.abs(sys_.B[drop]).max(initial=0.0) \
        + np.abs(sys_.A[:, drop]).max(initial=0.0) + np.abs(sys_.C[:, drop]).max(initial=0.0)
    if coupled != 0.0:
        raise ValueError(f"{sys_.name}: states {[labels[i] for i in drop]} are not held and unread (coupling {coupled:.1e})")
    return control.ss(sys_.A[np.ix_(keep, keep)], sys_.B[keep], sys_.C[:, keep], sys_.D, states=kept,
                      inputs=sys_.input_labels, outputs=sys_.output_labels, name=sys_.name)


def loop_model(point: OperatingPoint, version: str = "fmi3") -> LoopModel:
    spec = point.spec
    period = float(point.controller.get("sample_period", 0.002))
    plant = linearize(fmu_path(PLANT.model, version), point.plant, inputs=ROTOR_COMMANDS, outputs=PLANT_OUTPUTS)
    sensor_inputs = [c.input for c in load().into(CONTROLLER.name) if c.source == SENSORS.name]
    real_sensor_inputs = [n for n in sensor_inputs if not isinstance(point.controller.get(n), bool) and n in point.controller]
    controller_inputs = PLANT_OUTPUTS + spec.reference_position + (real_sensor_inputs if point.sensors else [])
    controller = linearize(fmu_path(spec.model, version), point.controller, inputs=controller_inputs,
                           outputs=ROTOR_COMMANDS + WRENCH)
    if list(controller.state_labels) != spec.states:
        controller = held_states_removed(controller, spec.states)
    n = len(ROTOR_COMMANDS)
    jac = np.hstack([controller.C, controller.D])
    rotor_rows, wrench_rows = jac[:n], jac[n:]
    mixer = rotor_rows @ np.linalg.pinv(wrench_rows)
    mixer_residual = float(np.linalg.norm(rotor_rows - mixer @ wrench_rows) / np.linalg.norm(rotor_rows))
    plant_w = control.ss(plant.A, plant.B @ mixer, plant.C, plant.D @ mixer, inputs=[f"u_{c}" for c in CHANNELS],
                         outputs=PLANT_OUTPUTS, states=plant.state_labels, name=PLANT.name)
    controller_w = control.ss(controller.A, controller.B, controller.C[n:], controller.D[n:],
                              inputs=[f"{s}_meas" for s in PLANT_OUTPUTS] + controller_inputs[len(PLANT_OUTPUTS):],
                              outputs=[f"c_{c}" for c in CHANNELS], states=controller.state_labels, name=CONTROLLER.name)
    sensors = None
    if point.sensors:
        by_input = {c.input: c.output for c in load().into(CONTROLLER.name) if c.source == SENSORS.name}
        lin = linearize(fmu_path(SENSORS.model, version), {"scene": point.motion.scene, **point.sensors}, inputs=POSE,
                        outputs=[by_input[n] for n in real_sensor_inputs])
        sensors = control.ss([], [], [], lin.D, dt=period, inputs=POSE, outputs=real_sensor_inputs, name=SENSORS.name)
        sensors.method = lin.method
    plant_d = control.c2d(plant_w, period, method="zoh")
    controller_d = control.c2d(controller_w, period, method="euler")
    return LoopModel(point, plant_d, controller_d, sensors, mixer, mixer_residual, period)


def frequency_grid(dt: float, points: int = 20000) -> np.ndarray:
    """Log-spaced frequencies from 1e-3 rad/s to just below the Nyquist frequency pi/dt."""
    return np.logspace(-3, math.log10(0.999 * math.pi / dt), points)


def frequency_response(L: control.StateSpace, omega: np.ndarray) -> np.ndarray:
    """L(e^(j omega dt)) of a discrete-time SISO loop on the whole grid at once: A = Q T Q* (the
    complex Schur form, backward stable), then (zI - T) y = Q* B by back substitution for every
    z together, L = C Q y + D. python-control solves (zI - A) x = B point by point."""
    z = np.exp(1j * omega * L.dt)
    T, Q = scipy.linalg.schur(L.A, output="complex")
    n = T.shape[0]
    b = Q.conj().T @ L.B[:, 0]
    y = np.zeros((n, len(z)), dtype=complex)
    for i in range(n - 1, -1, -1):
        y[i] = (b[i] + T[i, i + 1:] @ y[i + 1:]) / (z - T[i, i])
    return (L.C @ Q)[0] @ y + L.D[0, 0]


def disk_margins(l_jw: np.ndarray) -> tuple[float, float, float]:
    """The balanced (skew 0) disk margin of a SISO loop from its frequency response, and its
    gain and phase margins: python-control's `disk_margins` for one loop, vectorized. alpha =
    1 / max |S - 1/2|; the disk's gains are (1 - alpha/2) / (1 + alpha/2) and the inverse."""
    alpha = 1.0 / np.abs(1.0 / (1.0 + l_jw) - 0.5)
    with np.errstate(divide="ignore", invalid="ignore"):
        gamma_min, gamma_max = (1 - 0.5 * alpha) / (1 + 0.5 * alpha), (1 + 0.5 * alpha) / (1 - 0.5 * alpha)
        dgm = 20 * np.log10(np.minimum(1 / gamma_min, gamma_max))
        dgm[np.isnan(dgm)] = math.inf
        cosine = (1 + gamma_min * gamma_max) / (gamma_min + gamma_max)
        dpm = np.where(np.isinf(gamma_max), 90.0, np.where(np.abs(cosine) >= 1.0, math.inf, np.degrees(np.arccos(np.clip(cosine, -1, 1)))))
    gm = math.inf if np.isinf(dgm).all() else float(np.min(dgm))
    return float(np.min(alpha)), gm, float(np.min(dpm))


def _crossings(values: np.ndarray) -> np.ndarray:
    """Indices i where values changes sign between i and i + 1."""
    return np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)[0]


def margins(L: control.StateSpace, name: str) -> Margins:
    """Classical margins from L's frequency response on a dense grid (interpolated crossings:
    python-control's polynomial method is ill-conditioned for these 20-state sampled loops),
    the disk margin (python-control) and Ms. The phase margin is the smallest phase change, lag
    or lead, that brings a gain crossover onto -180 deg (through the active constraint of the
    wall-following point the x loop crosses over at +70 deg: 110 deg from -180 either way);
    stability itself is checked on the closed loop's eigenvalues."""
    omega = frequency_grid(L.dt)
    l_jw = frequency_response(L, omega)
    log_mag = np.log10(np.abs(l_jw))
    phase = np.degrees(np.unwrap(np.angle(l_jw)))
    from_minus_180 = (phase + 180.0 + 180.0) % 360.0 - 180.0  # the phase distance to -180, in (-180, 180]
    pm, crossover = math.inf, math.nan
    for i in _crossings(log_mag):
        f = log_mag[i] / (log_mag[i] - log_mag[i + 1])
        pm = min(pm, abs(from_minus_180[i] + f * (from_minus_180[i + 1] - from_minus_180[i])))
        crossover = omega[i] * (omega[i + 1] / omega[i]) ** f
    gm_up, gm_down = math.inf, -math.inf
    for i in _crossings(from_minus_180):
        if abs(from_minus_180[i + 1] - from_minus_180[i]) > 180.0:
            continue  # the wrap at +-180 (phase 0), not a crossing of -180
        f = from_minus_180[i] / (from_minus_180[i] - from_minus_180[i + 1])
        gm = -20.0 * (log_mag[i] + f * (log_mag[i + 1] - log_mag[i]))
        if gm > 0:
            gm_up = min(gm_up, gm)
        else:
            gm_down = max(gm_down, gm)
    dm, dgm, dpm = disk_margins(l_jw[::10])
    ms = float(np.max(np.abs(1.0 / (1.0 + l_jw))))
    return Margins(name, gm_up, gm_down, float(pm), float(dm), float(dgm), float(dpm), float(crossover), ms)


def closed_loop_poles(model: LoopModel) -> np.ndarray:
    """The discrete-time closed loop's poles (eigenvalues: every state of every block)."""
    return np.linalg.eigvals(model.closed(model.point.spec.reference_position, PLANT_OUTPUTS).A)


def closed_loop_is_stable(model: LoopModel) -> bool:
    return bool(np.all(np.abs(closed_loop_poles(model)) < 1.0 - 1e-12))


def analyse(point: OperatingPoint, version: str = "fmi3") -> tuple[LoopModel, list[Margins]]:
    model = loop_model(point, version)
    rows = [margins(model.loop(wrench_break(c)), f"{c} (plant input)") for c in CHANNELS]
    rows += [margins(model.loop(measurement_break(s)), f"{s} position (measurement)") for s in POSITION_LOOPS]
    return model, rows


def separation(rows: list[Margins]) -> dict[str, float]:
    """Inner/outer bandwidth separation: attitude crossover over position crossover."""
    by = {r.loop.split()[0]: r for r in rows}
    return {"roll / y": by["roll"].crossover / by["y"].crossover, "pitch / x": by["pitch"].crossover / by["x"].crossover}


#: The margin table's columns: heading, and the cell of a Margins row
COLUMNS = {
    "GM [dB]": lambda r: f"{r.gain_margin_db:.1f}",
    "lower GM [dB]": lambda r: f"{r.lower_gain_margin_db:.1f}",
    "PM [deg]": lambda r: f"{r.phase_margin_deg:.1f}",
    "disk margin": lambda r: f"{r.disk_margin:.3f}",
    "disk GM [dB]": lambda r: f"{r.disk_gain_margin_db:.1f}",
    "disk PM [deg]": lambda r: f"{r.disk_phase_margin_deg:.1f}",
    "crossover [rad/s]": lambda r: f"{r.crossover:.2f}",
    "Ms": lambda r: f"{r.peak_sensitivity:.2f}",
}


def margin_table(results: dict[str, list[Margins]], columns: list[str] = list(COLUMNS), first: str = "operating point") -> list[str]:
    """Markdown rows: one per loop of every point of `results`, with `columns` of COLUMNS."""
    lines = [f"| {first} | loop | " + " | ".join(columns) + " |", "|---|---|" + "---|" * len(columns)]
    for point, rows in results.items():
        lines += [f"| {point} | {r.loop} | " + " | ".join(COLUMNS[c](r) for c in columns) + " |" for r in rows]
    return lines


def table(results: dict[str, list[Margins]], separations: dict[str, dict[str, float]]) -> str:
    lines = margin_table(results)
    lines.append("")
    lines.append("| operating point | " + " | ".join(f"separation {k}" for k in next(iter(separations.values()))) + " |")
    lines.append("|---|" + "---|" * len(next(iter(separations.values()))))
    for point, sep in separations.items():
        lines.append(f"| {point} | " + " | ".join(f"{v:.1f}x" for v in sep.values()) + " |")
    return "\n".join(lines)


def default_points(directory) -> list:
    from quadfmu.analysis.trim import near_wall, wall_following

    return [hover(), following(1.5), turn(1.5), near_wall(0.5, directory), near_wall(0.8, directory),
            wall_following(0.42, 1.0, directory)]


def bode_figure(loops: dict[str, control.StateSpace], rows: list[Margins], title: str, path: pathlib.Path) -> None:
    """Bode plots of the loops, with each loop's gain crossover (PM) marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_mag, ax_phase) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for (name, L), r in zip(loops.items(), rows):
        omega = frequency_grid(L.dt, 3000)
        l_jw = L.frequency_response(omega).complex.ravel()
        phase = np.degrees(np.unwrap(np.angle(l_jw)))
        line, = ax_mag.semilogx(omega, 20 * np.log10(np.abs(l_jw)), label=f"{name}: PM {r.phase_margin_deg:.0f} deg, GM {r.gain_margin_db:.0f} dB")
        # unwrapped, shifted by whole turns so the phase at crossover lies in (-360, 0]
        at = np.interp(r.crossover, omega, phase) if np.isfinite(r.crossover) else phase[0]
        ax_phase.semilogx(omega, phase - 360.0 * math.ceil(at / 360.0), color=line.get_color())
        if np.isfinite(r.crossover):
            ax_mag.plot([r.crossover], [0.0], "o", color=line.get_color())
            ax_phase.plot([r.crossover], [-180.0 + r.phase_margin_deg], "o", color=line.get_color())
            ax_phase.vlines(r.crossover, -180.0, -180.0 + r.phase_margin_deg, color=line.get_color(), linewidth=2)
    ax_mag.axhline(0.0, color="k", linewidth=0.8)
    ax_phase.axhline(-180.0, color="k", linewidth=0.8)
    ax_mag.set_ylabel("|L| [dB]")
    ax_mag.set_ylim(-60, 80)
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_xlabel("frequency [rad/s] (Nyquist at %.0f rad/s)" % (math.pi / next(iter(loops.values())).dt))
    ax_mag.set_title(title)
    ax_mag.legend(fontsize=8)
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def nyquist_figure(loops: dict[str, control.StateSpace], title: str, path: pathlib.Path) -> None:
    """Nyquist curves near -1, with the unit circle and the critical point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 7))
    for name, L in loops.items():
        omega = frequency_grid(L.dt, 3000)
        l_jw = L.frequency_response(omega).complex.ravel()
        keep = np.abs(l_jw) < 5
        ax.plot(l_jw.real[keep], l_jw.imag[keep], label=name)
        ax.plot(l_jw.real[keep], -l_jw.imag[keep], linestyle=":", color=ax.lines[-1].get_color())
    t = np.linspace(0, 2 * math.pi, 200)
    ax.plot(np.cos(t), np.sin(t), color="0.6", linewidth=0.8)
    ax.plot([-1], [0], "r+", markersize=14)
    ax.set_xlim(-3, 2)
    ax.set_ylim(-2.5, 2.5)
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def step_figure(models: dict[str, LoopModel], path: pathlib.Path, duration: float = 8.0) -> None:
    """Closed-loop responses of the drone position to 1 m steps of the person's position."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    for name, model in models.items():
        closed = model.closed(PERSON_POSITION, ["x", "y", "z"])
        t = np.arange(0.0, duration, model.period)
        response = control.step_response(closed, T=t)
        for k, ax in enumerate(axes):
            ax.plot(response.time, response.outputs[k, k, :], label=name)
    for k, ax in enumerate(axes):
        ax.set_title(f"{'xyz'[k]}: 1 m step of the person's {'xyz'[k]}")
        ax.set_xlabel("t [s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("drone position change [m]")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
