"""The linear loop models checked against the nonlinear FMUs: sinusoids injected at the loop
breaks in a Co-Simulation of the plant and the controller, and the measured loop frequency
response compared with the linear model's. Command line: `python -m quadfmu.cli.freqcheck`.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass

import numpy as np

from quadfmu.analysis.loops import CHANNELS, LoopModel, wrench_break
from quadfmu.analysis.trim import CONTROLLER, CONTROLLER_STATES, PLANT, PERSON, PLANT_OUTPUTS, ROTOR_COMMANDS, WRENCH
from quadfmu.sim.cosim import Unit

AMPLITUDE = {"thrust": 0.2, "roll": 0.005, "pitch": 0.005, "yaw": 0.005}  # N, N m
FREQUENCY_FACTORS = (0.2, 0.35, 0.5, 0.7, 1.0)  # times the loop's crossover


@dataclass
class Point:
    channel: str
    omega: float
    linear: complex
    measured: complex

    @property
    def gain_error_db(self) -> float:
        return 20 * math.log10(abs(self.measured) / abs(self.linear))

    @property
    def phase_error_deg(self) -> float:
        return math.degrees(np.angle(self.measured / self.linear))


def measure(model: LoopModel, channel: str, omega: float, version: str = "fmi3", settle: float = 6.0,
            periods: int = 6) -> complex:
    """The loop's frequency response at `omega`, from the nonlinear FMUs."""
    op = model.point
    period = model.period
    with tempfile.TemporaryDirectory(prefix="quadfmu-freq-") as work:
        plant = Unit(PLANT.name, version, f"{work}/plant", model=PLANT.model)
        controller = Unit(CONTROLLER.name, version, f"{work}/controller", model=CONTROLLER.model)
        plant.set_start({k: v for k, v in op.plant.items() if k in plant.var})
        controller.set_start({k: v for k, v in op.controller.items()
                              if k in controller.var and controller.var[k].causality in ("parameter", "input")})
        controller.set_start({k: op.controller[k] for k in CONTROLLER_STATES})
        for unit in (plant, controller):
            if version == "fmi2":
                unit.fmu.setupExperiment(startTime=0.0)
                unit.fmu.enterInitializationMode()
            else:
                unit.fmu.enterInitializationMode(startTime=0.0)
            unit.fmu.exitInitializationMode()
        out_vr, in_vr = plant.vrs(PLANT_OUTPUTS), controller.vrs(PLANT_OUTPUTS)
        person_vr = controller.vrs(PERSON)
        command_vr, wrench_vr = controller.vrs(ROTOR_COMMANDS), controller.vrs(WRENCH)
        plant_in = plant.vrs(ROTOR_COMMANDS)
        column = model.mixer[:, CHANNELS.index(channel)]
        person0 = np.array([op.controller[n] for n in PERSON])
        velocity = np.array([op.controller["person_vx"], op.controller["person_vy"]])
        cycles = max(periods, math.ceil(settle * omega / (2 * math.pi)))
        n_settle = round(2 * math.pi * cycles / omega / period)
        n_window = round(2 * math.pi * periods / omega / period)
        c_log, d_log = np.zeros(n_window), np.zeros(n_window)
        a = AMPLITUDE[channel]
        i = CHANNELS.index(channel)
        for k in range(n_settle + n_window):
            t = k * period
            person = person0.copy()
            person[0:2] += velocity * t
            controller.set_reals(in_vr, plant.get_reals(out_vr))
            controller.set_reals(person_vr, list(person))
            commands = np.array(controller.get_reals(command_vr))
            d = a * math.sin(omega * t)
            plant.set_reals(plant_in, list(commands + column * d))
            if k >= n_settle:
                c_log[k - n_settle] = controller.get_reals([wrench_vr[i]])[0]
                d_log[k - n_settle] = d
            plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=period)
            controller.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=period)
        for unit in (plant, controller):
            unit.fmu.terminate()
            unit.fmu.freeInstance()
    t = (n_settle + np.arange(n_window)) * period
    basis = np.exp(-1j * omega * t)
    c = c_log - np.mean(c_log)
    C, D = c @ basis, d_log @ basis
    return complex(-C / (C + D))


def check(model: LoopModel, channel: str, crossover: float, version: str = "fmi3") -> list[Point]:
    L = model.loop(wrench_break(channel))
    points = []
    for factor in FREQUENCY_FACTORS:
        omega = factor * crossover
        linear = complex(L.frequency_response([omega]).complex.ravel()[0])
        points.append(Point(channel, omega, linear, measure(model, channel, omega, version)))
    return points
