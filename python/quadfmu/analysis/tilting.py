"""Stability margins of seed 003's tilting airframe (docs/tilting.md) at hover: TiltingQuadrotor
with HolocopterController, and with NmpcController. Command line:
`python -m quadfmu.cli.tilting_margins`; the report is docs/tilting-margins.md.

The method is docs/margins.md's: the loop in discrete time at the controller's sample period,
the plant (rigid body, motor lag, tilt servo lag) discretized exactly with a zero-order hold,
the controller a static gain K from the 13 vehicle-state measurements to the 8 actuator
commands (4 rotor speeds, 4 tilts), the loops cut one at a time at each command (the plant
input) and at the position and attitude measurements, the margins by `quadfmu.analysis.loops`.

- HolocopterController is a static law: K is the D matrix of its Model Exchange linearization
  (exact directional derivatives). It samples every 2 ms and its outputs follow its inputs at
  the same instant, so in the Gauss-Seidel exchange (quadfmu.sim.cosim, tests/common/tilting.rs)
  the plant holds K x(t_k) over [t_k, t_k + 2 ms): the FollowController model of loops.py.
- NmpcController solves at every 10 ms sample and holds its outputs, which depend on no input at
  the same instant: directional derivatives say nothing about it. K comes from central finite
  differences through the Co-Simulation FMU: from one saved FMU state at a sample instant (the
  warm start is part of it), each measurement is perturbed by +-eps, one doStep of one sample
  period solves, and the commands are read. Every solve must converge (a solve that does not
  flies the holocopter law's wrench instead), so the tolerance is tightened (NMPC_TOLERANCES).
  In the 2 ms exchange the command solved at t_k reaches the plant at the next exchange,
  t_k + 2 ms, and holds until t_(k+1) + 2 ms: the plant is discretized at 10 ms with that input
  delay (`sampled`, `delay`), exactly.

The quaternion: the plant keeps its four components as states, as in loops.py for the
Quadrotor. At hover the scalar part qw is decoupled (no command moves it to first order and
neither law reads it; `SampledLoop.loop_poles` checks this) and its norm stabilization,
-2 k_norm, is a stable mode of the closed loop.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg
from fmpy import extract, read_model_description
from scipy.optimize import minimize

from quadfmu import fmu_path
from quadfmu.analysis.family import GAIN_MARGIN_DB, PHASE_MARGIN_DEG
from quadfmu.analysis.linearize import linearize
from quadfmu.analysis.loops import Margins, margin_table, margins

PLANT, HOLOCOPTER, NMPC = "TiltingQuadrotor", "HolocopterController", "NmpcController"
#: The vehicle state: the plant's outputs the laws read, in the order of the laws' inputs
STATE = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"]
COMMANDS = [f"rotor_speed_cmd_{i}" for i in range(1, 5)] + [f"tilt_cmd_{i}" for i in range(1, 5)]
#: The measurement cuts: position, and attitude by the quaternion's vector part (at hover
#: 2 qx, 2 qy, 2 qz are the roll, pitch and yaw angles)
MEASUREMENT_LOOPS = {"x": "x position", "y": "y position", "z": "z position",
                     "qx": "qx (roll) attitude", "qy": "qy (pitch) attitude", "qz": "qz (yaw) attitude"}
ALTITUDE = 2.0  # [m]; the plant has no ground or ceiling effect, so any altitude is the same point
EXCHANGE = 0.002  # the co-simulation's exchange step [s] (tests/common/tilting.rs' H, the wiring's step)
#: The NMPC's solver tolerances for the finite differences, tightest first: K is taken at the
#: first at which every solve converges within the iteration budget the FMU allows (its
#: nmpc_max_iterations maximum). The solver's error over eps is the finite differences' error:
#: PANOC stalls near 1.5e-10 and needs thousands of iterations for 1e-9; at the default 1e-4
#: (and eps 1e-3) K is 20 % off and the margins 5 dB and 30 deg.
NMPC_TOLERANCES = (1e-9, 1e-8, 1e-7, 1e-6)
#: The perturbations [SI units] of the NMPC's measurements: K at the first, checked at the
#: second. The larger, the smaller the solver's error over eps (central differences' own error
#: is of order eps^2); measured, 3e-3 still converges at 1e-7 within 1000 iterations.
NMPC_EPS = (3e-3, 1e-3)
SETTLE_SAMPLES = 3  # solves at hover before the linearization's sample instant


@dataclass
class Hover:
    """The hover point: the vehicle at rest, level, at its reference; the actuators at the
    holocopter law's commands there."""

    reference: dict  # the laws' reference inputs
    vehicle: dict  # the vehicle state (STATE), what the laws measure
    plant: dict  # TiltingQuadrotor states and inputs
    commands: np.ndarray  # the 8 commands
    residual: float  # the largest plant state derivative there (0 at a trim point)


def hover(version: str = "fmi3") -> Hover:
    """The hover point, from the FMUs: HolocopterController's commands for the vehicle at rest at
    ref_z = ALTITUDE, the plant's rotor speeds and tilts set to them, and its derivatives there."""
    reference = {"ref_z": ALTITUDE}
    vehicle = {**dict.fromkeys(STATE, 0.0), "z": ALTITUDE, "qw": 1.0}
    law = linearize(fmu_path(HOLOCOPTER, version), {**reference, **vehicle}, inputs=STATE, outputs=COMMANDS)
    commands = np.asarray(law.y0, dtype=float)
    actuators = {f"rotor_speed_{i}": commands[i - 1] for i in range(1, 5)}
    actuators |= {f"tilt_{i}": commands[3 + i] for i in range(1, 5)}
    plant = {**vehicle, **actuators, **dict(zip(COMMANDS, commands))}
    lin = linearize(fmu_path(PLANT, version), plant, inputs=COMMANDS, outputs=STATE)
    return Hover(reference, vehicle, plant, commands, float(np.max(np.abs(lin.xdot0))))


def plant_model(point: Hover, version: str = "fmi3") -> control.StateSpace:
    """TiltingQuadrotor's exact continuous-time linear model at the point: the 8 commands to the
    13 vehicle-state outputs, with the rotor speeds and tilts (motor and servo lags) as states."""
    return linearize(fmu_path(PLANT, version), point.plant, inputs=COMMANDS, outputs=STATE)


def holocopter_gain(point: Hover, version: str = "fmi3") -> np.ndarray:
    """HolocopterController's K = d commands / d vehicle state (8 x 13), exact."""
    law = linearize(fmu_path(HOLOCOPTER, version), {**point.reference, **point.vehicle}, inputs=STATE, outputs=COMMANDS)
    if law.nstates != 0:
        raise ValueError(f"{HOLOCOPTER} has {law.nstates} states: the analysis takes it for a static law")
    return np.asarray(law.D)


@dataclass
class NmpcGain:
    """The NMPC's K by finite differences, and what the solves did."""

    K: np.ndarray  # 8 x 13, at eps[0]
    K_check: np.ndarray  # at eps[1]
    eps: tuple[float, float]
    tolerance: float
    max_iterations: float
    period: float
    iterations: int  # the most PANOC iterations of any solve
    commands: np.ndarray  # the commands at hover (the unperturbed solve)

    @property
    def agreement(self) -> float:
        """max |K - K_check| over each command's row, relative to the row's largest entry."""
        scale = np.max(np.abs(self.K), axis=1, keepdims=True)
        return float(np.max(np.abs(self.K - self.K_check) / scale))


class CoSimulationInstance:
    """One Co-Simulation instance of an FMU (fmpy), initialized at time 0 with `values` (by
    name); its unpacked folder is removed when it is closed."""

    def __init__(self, path, values: dict, version: str):
        from fmpy.fmi2 import FMU2Slave
        from fmpy.fmi3 import FMU3Slave

        self.fmi3 = version == "fmi3"
        self.md = read_model_description(str(path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self._dir = tempfile.mkdtemp(prefix="quadfmu-tilting-")
        self.fmu = (FMU3Slave if self.fmi3 else FMU2Slave)(guid=self.md.guid, unzipDirectory=extract(str(path), self._dir),
                                                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="tilting")
        self.fmu.instantiate()
        self.set(values)
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def vrs(self, names):
        return [self.variables[n].valueReference for n in names]

    def set(self, values: dict):
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(self.vrs(list(values)), [float(v) for v in values.values()])

    def get(self, names) -> np.ndarray:
        return np.array((self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)(self.vrs(names)))

    def get_flag(self, name) -> bool:
        return bool(self.fmu.getBoolean(self.vrs([name]))[0])

    def get_integer(self, name) -> int:
        return int((self.fmu.getInt32 if self.fmi3 else self.fmu.getInteger)(self.vrs([name]))[0])

    def get_state(self):
        return self.fmu.getFMUState() if self.fmi3 else self.fmu.getFMUstate()

    def set_state(self, state):
        (self.fmu.setFMUState if self.fmi3 else self.fmu.setFMUstate)(state)

    def free_state(self, state):
        (self.fmu.freeFMUState if self.fmi3 else self.fmu.freeFMUstate)(state)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self._dir, ignore_errors=True)


def nmpc_gain(point: Hover, version: str = "fmi3", eps: tuple[float, float] = NMPC_EPS,
              tolerance: float | None = None, max_iterations: float | None = None) -> NmpcGain:
    """NmpcController's K = d commands / d vehicle state (8 x 13) at the hover point, by central
    differences through the Co-Simulation FMU (`nmpc_gain_at`), at `tolerance`, or else at the
    first of NMPC_TOLERANCES at which every solve converges; `max_iterations` defaults to the
    most the FMU allows."""
    if max_iterations is None:
        declared = _attribute(NMPC, "nmpc_max_iterations", "max", version)
        max_iterations = float(declared if declared is not None else _start(NMPC, "nmpc_max_iterations", version))
    if tolerance is not None:
        return nmpc_gain_at(point, version, eps, tolerance, max_iterations)
    for tolerance in NMPC_TOLERANCES:
        try:
            return nmpc_gain_at(point, version, eps, tolerance, max_iterations)
        except NotConverged:
            continue
    raise NotConverged(f"{NMPC}: no tolerance of {NMPC_TOLERANCES} converges within {max_iterations:g} iterations")


class NotConverged(RuntimeError):
    pass


def nmpc_gain_at(point: Hover, version: str, eps: tuple[float, float], tolerance: float, max_iterations: float) -> NmpcGain:
    """K by central differences at one solver setting: SETTLE_SAMPLES solves at hover, the FMU
    state saved at that sample instant t_k, then for each measurement and sign the state
    restored, the measurement set to its hover value +- eps, one doStep from t_k over one sample
    period (one solve, at t_k, from those inputs) and the commands read. Raises NotConverged
    if any solve did not converge (its commands would be the fallback law's)."""
    vehicle = point.vehicle
    inst = CoSimulationInstance(fmu_path(NMPC, version), {"nmpc_tolerance": tolerance, "nmpc_max_iterations": max_iterations,
                                                          **point.reference, **vehicle}, version)
    try:
        period = float(inst.get(["sample_period"])[0])
        most = 0

        def solve(t: float) -> np.ndarray:
            nonlocal most
            inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=period)
            if not inst.get_flag("nmpc_converged"):
                raise NotConverged(f"{NMPC}: a solve at t = {t} did not converge (tolerance {tolerance:g}, "
                                   f"{max_iterations:g} iterations): its commands are the fallback law's")
            most = max(most, inst.get_integer("nmpc_iterations"))
            return inst.get(COMMANDS)

        t = 0.0
        for _ in range(SETTLE_SAMPLES):
            commands = solve(t)
            t += period
        saved = inst.get_state()
        gains = []
        for h in eps:
            K = np.zeros((len(COMMANDS), len(STATE)))
            for j, name in enumerate(STATE):
                columns = []
                for sign in (1.0, -1.0):
                    inst.set_state(saved)
                    inst.set({name: vehicle[name] + sign * h})
                    columns.append(solve(t))
                K[:, j] = (columns[0] - columns[1]) / (2 * h)
            gains.append(K)
        inst.set_state(saved)
        inst.free_state(saved)
    finally:
        inst.close()
    return NmpcGain(gains[0], gains[1], tuple(eps), tolerance, max_iterations, period, most, commands)


def hold(A: np.ndarray, B: np.ndarray, s: float) -> tuple[np.ndarray, np.ndarray]:
    """(e^(A s), int_0^s e^(A r) dr B): the state transition and the input response over s of
    a zero-order hold, from one matrix exponential."""
    n, m = B.shape
    M = scipy.linalg.expm(np.block([[A, B], [np.zeros((m, n + m))]]) * s)
    return M[:n, :n], M[:n, n:]


@dataclass
class SampledLoop:
    """The discrete-time loop x+ = F x + G u, y = H x, u = K y at the controller's period. With
    an input delay, x is the plant's state followed by the previous command."""

    F: np.ndarray
    G: np.ndarray
    H: np.ndarray
    K: np.ndarray
    period: float
    delay: float
    plant_states: list[str]

    @property
    def closed(self) -> np.ndarray:
        return self.F + self.G @ self.K @ self.H

    def closed_loop_poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.closed)

    def loop_poles(self, decoupled: str = "qw") -> np.ndarray:
        """The closed-loop poles without the mode of the state `decoupled`, which must be
        decoupled (its row and column of the closed loop zero but the diagonal): at hover the
        quaternion's scalar part, whose norm stabilization is e^(-2 k_norm T)."""
        i = self.plant_states.index(decoupled)
        closed = self.closed
        row, column = np.delete(closed[i], i), np.delete(closed[:, i], i)
        if np.abs(row).max() + np.abs(column).max() != 0.0:
            raise ValueError(f"{decoupled} is coupled to the loop: {np.abs(row).max():.1e}, {np.abs(column).max():.1e}")
        keep = [k for k in range(len(closed)) if k != i]
        return np.linalg.eigvals(closed[np.ix_(keep, keep)])

    def input_loop(self, i: int) -> control.StateSpace:
        """The loop cut at plant input i (the others closed): L = -(command i) / (injection at
        plant input i)."""
        others = self.K.copy()
        others[i] = 0.0
        return control.ss(self.F + self.G @ others @ self.H, self.G[:, [i]], -self.K[[i]] @ self.H, [[0.0]], dt=self.period)

    def measurement_loop(self, j: int) -> control.StateSpace:
        """The loop cut at measurement j (the others closed): L = -(measured j) / (injection at
        the law's input j)."""
        others = self.H.copy()
        others[j] = 0.0
        return control.ss(self.F + self.G @ self.K @ others, self.G @ self.K[:, [j]], -self.H[[j]], [[0.0]], dt=self.period)


def sampled(plant: control.StateSpace, K: np.ndarray, period: float, delay: float = 0.0) -> SampledLoop:
    """The plant under a zero-order hold at `period` with the law u_k = K y(t_k). With `delay`
    (0 <= delay < period) the command of sample k reaches the plant `delay` after t_k, so over
    [t_k, t_k + delay) the plant still holds u_(k-1): x_(k+1) = e^(A T) x_k
    + e^(A (T - delay)) G(delay) u_(k-1) + G(T - delay) u_k, exact."""
    A, B, C = np.asarray(plant.A), np.asarray(plant.B), np.asarray(plant.C)
    if np.any(np.asarray(plant.D) != 0.0):
        raise ValueError("the plant's outputs are its states: no direct feedthrough expected")
    if not 0.0 <= delay < period:
        raise ValueError(f"delay {delay} must lie in [0, period = {period})")
    states = list(plant.state_labels)
    if delay == 0.0:
        F, G = hold(A, B, period)
        return SampledLoop(F, G, C, K, period, delay, states)
    n, m = B.shape
    late, G_late = hold(A, B, period - delay)
    early, G_early = hold(A, B, delay)
    F = np.block([[late @ early, late @ G_early], [np.zeros((m, n + m))]])
    G = np.vstack([G_late, np.eye(m)])
    H = np.hstack([C, np.zeros((C.shape[0], m))])
    return SampledLoop(F, G, H, K, period, delay, states)


def loop_margins(loop: SampledLoop) -> list[Margins]:
    """Every cut: the 8 plant inputs, then the position and attitude measurements."""
    rows = [margins(loop.input_loop(i), f"{c} (plant input)") for i, c in enumerate(COMMANDS)]
    rows += [margins(loop.measurement_loop(STATE.index(s)), f"{label} (measurement)") for s, label in MEASUREMENT_LOOPS.items()]
    return rows


def multiloop_input_disk_margin(loop: SampledLoop, points: int = 1000) -> float:
    """A lower bound of the balanced disk margin at the plant input for independent, simultaneous
    perturbations of all 8 channels: alpha >= 1 / max_w mu_ub(S(w) - I/2), with S = (I + L)^-1
    the input sensitivity, L = -K H (zI - F)^-1 G (python-control's multi-loop disk margin
    needs slycot for mu; this is its D-scaled upper bound). At each frequency mu_ub is
    sigma_max(D M D^-1) for Osborne's balance D of M; at the frequencies where that could be
    the largest, D is refined by a local search, which only lowers it. Every D gives an upper
    bound of mu, so on the frequency grid the result is a guaranteed, slightly conservative,
    lower bound."""
    omega = np.logspace(-3, math.log10(0.999 * math.pi / loop.period), points)
    m = loop.G.shape[1]
    KH = loop.K @ loop.H
    sensitivities = []
    for w in omega:
        L = -KH @ np.linalg.solve(np.exp(1j * w * loop.period) * np.eye(loop.F.shape[0]) - loop.F, loop.G)
        sensitivities.append(np.linalg.inv(np.eye(m) + L) - 0.5 * np.eye(m))
    scales = [_osborne(M) for M in sensitivities]
    balanced = np.array([_scaled_norm(M, d) for M, d in zip(sensitivities, scales)])
    worst = 0.0
    for i in np.argsort(-balanced):
        if balanced[i] <= worst:
            break  # no frequency left can exceed the worst bound found
        M = sensitivities[i]
        refined = minimize(lambda d: _scaled_norm(M, d), scales[i], method="BFGS").fun
        worst = max(worst, min(balanced[i], refined))
    return 1.0 / worst


def common_margins(loop: SampledLoop) -> tuple[float, float]:
    """The gain increase [dB] and the phase lag [deg] that, applied to all 8 commands at once,
    make the closed loop unstable (by bisection on its poles): one simultaneous perturbation,
    so an upper bound of what the multi-loop disk margin guarantees."""
    def unstable(c: complex) -> bool:
        return bool(np.max(np.abs(np.linalg.eigvals(loop.F + loop.G @ (c * loop.K) @ loop.H))) >= 1.0)

    def edge(perturbation, high: float) -> float:
        low = 0.0
        if not unstable(perturbation(high)):
            return math.inf
        for _ in range(40):
            mid = 0.5 * (low + high)
            low, high = (low, mid) if unstable(perturbation(mid)) else (mid, high)
        return 0.5 * (low + high)

    return (edge(lambda db: 10.0 ** (db / 20.0), 80.0),
            edge(lambda deg: np.exp(-1j * math.radians(deg)), 180.0))


def _scaled_norm(M: np.ndarray, log_d: np.ndarray) -> float:
    """sigma_max(D M D^-1), D = diag(exp(log_d))."""
    d = np.exp(log_d - log_d[0])
    return float(np.linalg.norm(d[:, None] * M / d[None, :], 2))


def _osborne(M: np.ndarray, sweeps: int = 30) -> np.ndarray:
    """log D of Osborne's balance: each d_i in turn minimizes the Frobenius norm of D M D^-1."""
    a = np.abs(M) ** 2
    np.fill_diagonal(a, 0.0)
    d = np.ones(len(M))
    for _ in range(sweeps):
        for i in range(len(M)):
            into, out = a[:, i] @ d ** 2, a[i] @ d ** -2.0
            if into > 0 and out > 0:
                d[i] = (into / out) ** 0.25
    return np.log(d)


#: The offsets from hover of the nonlinear check [m, m, 1]: 1 cm east, 5 mm south, 0.57 deg of yaw
CHECK_OFFSETS = {"x": 0.01, "y": -0.005, "qz": 0.005}


def nonlinear_check(point: Hover, law: str, loop: SampledLoop, settings: dict, duration: float = 0.5,
                    offsets: dict = CHECK_OFFSETS, version: str = "fmi3") -> float:
    """The linear loop against the FMUs: TiltingQuadrotor and `law` (with `settings`) in
    Co-Simulation, exchanged every EXCHANGE as tests/common/tilting.rs does (the law gets the
    plant's outputs, then the plant the law's commands, then both step), from hover with
    `offsets` (the law initialized there too), for `duration`. Returns the largest difference
    between the vehicle state at the loop's samples and the linear loop's response from the same
    offsets, over the offset states, relative to the offsets."""
    start = {**point.vehicle, **{k: point.vehicle[k] + v for k, v in offsets.items()}}
    controller = CoSimulationInstance(fmu_path(law, version), {**settings, **point.reference, **start}, version)
    plant = CoSimulationInstance(fmu_path(PLANT, version), {**point.plant, **offsets}, version)
    every = round(loop.period / EXCHANGE)
    samples = []
    try:
        for k in range(round(duration / EXCHANGE)):
            t = k * EXCHANGE
            controller.set(dict(zip(STATE, plant.get(STATE))))
            plant.set(dict(zip(COMMANDS, controller.get(COMMANDS))))
            if k % every == 0:
                samples.append(plant.get(STATE))
            controller.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=EXCHANGE)
            plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=EXCHANGE)
    finally:
        controller.close()
        plant.close()
    measured = np.array(samples) - np.array([point.vehicle[s] for s in STATE])
    xi = np.zeros(loop.F.shape[0])
    for name, value in offsets.items():
        xi[loop.plant_states.index(name)] = value
    if loop.delay > 0.0:
        xi[len(loop.plant_states):] = loop.K @ loop.H @ xi  # the command solved at initialization, flown until the first exchange
    closed = loop.closed
    linear = []
    for _ in samples:
        linear.append(loop.H @ xi)
        xi = closed @ xi
    columns = [STATE.index(name) for name in offsets]
    scale = np.array([abs(v) for v in offsets.values()])
    return float(np.max(np.abs(np.array(linear)[:, columns] - measured[:, columns]) / scale))


#: The bar: the tracking family's (quadfmu.analysis.family) per loop, and for the balanced disk
#: margins the smallest disk that still guarantees the 6 dB: (2 + a) / (2 - a) = 2 at a = 2/3
#: (and +-36.9 deg together with it)
DISK_MARGIN = 2.0 / 3.0


@dataclass
class Law:
    """One law's loop at hover: its margins, its multi-loop input disk margin and the check of
    the linear loop against the FMUs."""

    name: str
    loop: SampledLoop
    rows: list[Margins]
    multiloop_disk_margin: float
    common: tuple[float, float]  # common_margins
    nonlinear_error: float  # nonlinear_check's relative difference

    @property
    def largest_pole(self) -> float:
        """The largest closed-loop |z| (every mode, the quaternion's norm mode included)."""
        return float(np.max(np.abs(self.loop.closed_loop_poles())))

    @property
    def largest_loop_pole(self) -> float:
        """The largest closed-loop |z| without the quaternion's decoupled norm mode."""
        return float(np.max(np.abs(self.loop.loop_poles())))

    def misses(self) -> list[str]:
        """Every loop below the bar, and the closed loop if it is not stable."""
        out = [r.loop for r in self.rows if r.gain_margin_db < GAIN_MARGIN_DB or r.phase_margin_deg < PHASE_MARGIN_DEG
               or r.disk_margin < DISK_MARGIN]
        if self.multiloop_disk_margin < DISK_MARGIN:
            out.append("multi-loop input disk margin")
        if self.largest_pole >= 1.0:
            out.append("closed-loop stability")
        return out


def analyse_law(name: str, point: Hover, plant: control.StateSpace, K: np.ndarray, period: float, delay: float,
                settings: dict, version: str = "fmi3") -> Law:
    """The law of FMU `name`, static gain K, sampled at `period` with the command reaching the
    plant `delay` after each sample; `settings` are its parameters in the nonlinear check."""
    loop = sampled(plant, K, period, delay)
    return Law(name, loop, loop_margins(loop), multiloop_input_disk_margin(loop), common_margins(loop),
               nonlinear_check(point, name, loop, settings, version=version))


@dataclass
class Result:
    point: Hover
    holocopter: Law
    nmpc_gain: NmpcGain
    nmpc: Law
    nmpc_check_rows: list[Margins]  # the NMPC's margins with K_check
    nmpc_no_delay: Law  # the NMPC's loop with its command at the plant at the sample instant
    nmpc_defaults: dict  # the FMU's default solver settings
    nmpc_default_error: float  # nonlinear_check of the NMPC loop with them


def analyse(version: str = "fmi3") -> Result:
    """Both laws' loops at hover (see the module docstring)."""
    point = hover(version)
    plant = plant_model(point, version)
    holocopter_period = float(_start(HOLOCOPTER, "sample_period", version))
    holocopter = analyse_law(HOLOCOPTER, point, plant, holocopter_gain(point, version), holocopter_period, 0.0, {}, version)
    gain = nmpc_gain(point, version)
    settings = {"nmpc_tolerance": gain.tolerance, "nmpc_max_iterations": gain.max_iterations}
    nmpc = analyse_law(NMPC, point, plant, gain.K, gain.period, EXCHANGE, settings, version)
    check_rows = loop_margins(sampled(plant, gain.K_check, gain.period, EXCHANGE))
    no_delay = analyse_law(NMPC, point, plant, gain.K, gain.period, 0.0, settings, version)
    defaults = {name: _start(NMPC, name, version) for name in settings}
    default_error = nonlinear_check(point, NMPC, nmpc.loop, defaults, version=version)
    return Result(point, holocopter, gain, nmpc, check_rows, no_delay, defaults, default_error)


def _attribute(model: str, name: str, attribute: str, version: str):
    """An attribute (start, max, ...) of a variable, from the FMU's modelDescription."""
    md = read_model_description(str(fmu_path(model, version)))
    return getattr(next(v for v in md.modelVariables if v.name == name), attribute)


def _start(model: str, name: str, version: str) -> float:
    return float(_attribute(model, name, "start", version))


def largest_margin_change(a: list[Margins], b: list[Margins]) -> tuple[float, float]:
    """The largest |GM difference| [dB] and |PM difference| [deg] between two analyses' rows."""
    gm = max(abs(x.gain_margin_db - y.gain_margin_db) for x, y in zip(a, b))
    pm = max(abs(x.phase_margin_deg - y.phase_margin_deg) for x, y in zip(a, b))
    return gm, pm


def disk_gain_margin_db(alpha: float) -> float:
    """The gain margin [dB] a balanced disk margin alpha guarantees: 20 log10((2 + alpha) / (2 - alpha))."""
    return math.inf if alpha >= 2.0 else 20.0 * math.log10((2.0 + alpha) / (2.0 - alpha))


def disk_phase_margin_deg(alpha: float) -> float:
    """The phase margin [deg] a balanced disk margin alpha guarantees: 2 atan(alpha / 2)."""
    return math.degrees(2.0 * math.atan(alpha / 2.0))


COLUMNS = ["GM [dB]", "lower GM [dB]", "PM [deg]", "crossover [rad/s]", "disk margin", "disk GM [dB]", "disk PM [deg]", "Ms"]


def _law_lines(law: Law, label: str) -> list[str]:
    rate = math.log(law.largest_loop_pole) / law.loop.period
    alpha = law.multiloop_disk_margin
    misses = law.misses()
    return [f"- {label}: closed loop stable: {'yes' if law.largest_pole < 1.0 else 'NO'}; largest |z| "
            f"{law.largest_pole:.6f} per {law.loop.period * 1e3:g} ms (the quaternion's norm mode, decoupled), "
            f"{law.largest_loop_pole:.6f} without it ({rate:.2f} 1/s).",
            f"- {label}: multi-loop disk margin at the plant input (all 8 channels at once, a lower bound): "
            f"{alpha:.3f}, so +-{disk_gain_margin_db(alpha):.1f} dB and +-{disk_phase_margin_deg(alpha):.1f} deg together; "
            f"a common gain or phase lag on all 8 commands destabilizes at +{law.common[0]:.1f} dB or {law.common[1]:.1f} deg.",
            f"- {label}: the linear loop against the FMUs (nonlinear_check, 0.5 s from the offsets {CHECK_OFFSETS}): "
            f"largest difference {law.nonlinear_error:.1e} of the offsets.",
            f"- {label}: meets GM >= {GAIN_MARGIN_DB:g} dB, PM >= {PHASE_MARGIN_DEG:g} deg, disk margin >= {DISK_MARGIN:.3f} "
            "(loop-at-a-time and multi-loop) and stability: " + ("yes" if not misses else "NO (" + ", ".join(misses) + ")")]


def report(r: Result) -> str:
    """The Markdown report: the margin table and, per law, the closed loop and the checks."""
    g = r.nmpc_gain
    dgm, dpm = largest_margin_change(r.nmpc.rows, r.nmpc_check_rows)
    worst_gm = min(x.gain_margin_db for x in r.nmpc_no_delay.rows)
    worst_pm = min(x.phase_margin_deg for x in r.nmpc_no_delay.rows)
    qw = STATE.index("qw")
    lines = margin_table({f"{HOLOCOPTER} (2 ms)": r.holocopter.rows, f"{NMPC} (10 ms, +2 ms exchange)": r.nmpc.rows},
                         COLUMNS, first="law")
    lines += ["", f"Hover: z = ref_z = {ALTITUDE:g} m, level, at rest; rotor speeds {r.point.commands[0]:.4f} rad/s, "
              f"tilts 0 (HolocopterController's commands there); the plant's largest state derivative there "
              f"{r.point.residual:.1e}.", ""]
    lines += _law_lines(r.holocopter, HOLOCOPTER)
    lines += _law_lines(r.nmpc, NMPC)
    lines += ["", f"{NMPC}'s K (8 x 13) by central differences through the Co-Simulation FMU: nmpc_tolerance "
              f"{g.tolerance:g}, nmpc_max_iterations {g.max_iterations:g} (every solve converged; the most iterations "
              f"{g.iterations}), one doStep of {g.period * 1e3:g} ms from the FMU state saved at t = "
              f"{SETTLE_SAMPLES * g.period:g} s. K at eps = {g.eps[0]:g} against eps = {g.eps[1]:g}: largest difference "
              f"{g.agreement:.1e} of each command's largest entry; the margins move by at most {dgm:.2f} dB and "
              f"{dpm:.2f} deg. Its qw column: {np.abs(g.K[:, qw]).max():.1e}. Its hover rotor speeds differ from "
              f"{HOLOCOPTER}'s by {np.abs(g.commands - r.point.commands).max():.1e} rad/s, mostly because each solve that converges at "
              "once keeps PANOC's Lipschitz probe step, +1e-6 of the warm start (optimization_engine 0.12 does not undo it).",
              "", f"Without the 2 ms exchange delay (the command at the plant at the sample instant, as with Model "
              f"Exchange time events) the NMPC's smallest GM is {worst_gm:.1f} dB and PM {worst_pm:.1f} deg; the linear "
              f"loop then differs from the FMUs by {r.nmpc_no_delay.nonlinear_error:.1e} of the offsets "
              f"(with the delay: {r.nmpc.nonlinear_error:.1e}). With its default solver settings ("
              + ", ".join(f"{k} {v:g}" for k, v in r.nmpc_defaults.items()) + ") "
              f"the flown NMPC differs from the linear loop by {r.nmpc_default_error:.1e} of the offsets."]
    return "\n".join(lines)
