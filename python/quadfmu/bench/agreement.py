"""The default scenario run five ways (our master in FMI 2 and 3, PersonFollowing in FMI 2 and 3,
the SSP package, the container FMU) and the drone-position gap between two runs.
Command line: `python -m quadfmu.cli.agreement`.
"""

from __future__ import annotations


import numpy as np

from quadfmu import fmu_path
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.ssp import DEFAULT_SCENARIO
from quadfmu.sim.wiring import load

AXES = ("x", "y", "z")


def _trajectory(times, columns) -> dict:
    return {"time": np.round(np.asarray(times, dtype=float), 9), **{a: np.asarray(c, dtype=float) for a, c in zip(AXES, columns)}}


def four_fmus(version: str, stop: float) -> dict:
    sim = CoSimulation(DEFAULT_SCENARIO, version=version)
    r = sim.run(stop, progress=False)
    sim.close()
    return _trajectory(r["time"], [r[f"Quadrotor.{a}"] for a in AXES])


def person_following(version: str, stop: float) -> dict:
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmu_path("PersonFollowing", version)), stop_time=stop, step_size=0.01, output_interval=0.01,
                     start_values={"scene": DEFAULT_SCENARIO.scene}, output=list(AXES))
    return _trajectory(r["time"], [r[a] for a in AXES])


def ssp(stop: float) -> dict:
    from quadfmu.sim import ssp as package

    r = package.simulate(package.build(), stop)
    # fmpy's SSP master labels each row with the time at the start of the step it just took
    return _trajectory(r["time"] + load().step, [r[f"Quadrotor.{a}"] for a in AXES])


def container(stop: float) -> dict:
    from fmpy import simulate_fmu

    from quadfmu.sim import container as package

    r = simulate_fmu(str(package.build()), stop_time=stop, output_interval=0.01)
    return _trajectory(r["time"], [r[f"Quadrotor.{a}"] for a in AXES])


def gap(a: dict, b: dict) -> float:
    """The largest distance between the two drone positions at their common times."""
    common, ia, ib = np.intersect1d(a["time"], b["time"], return_indices=True)
    if len(common) < 10:
        raise ValueError("the two runs share fewer than 10 output times")
    d = np.sqrt(sum((a[x][ia] - b[x][ib]) ** 2 for x in AXES))
    return float(np.max(d))
