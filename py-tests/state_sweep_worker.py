"""Runs in its own process for test_state_sweep: "record" runs one FMU uninterrupted, saving
the serialized state at 100 random steps and the outputs after every step; "restore" takes each
saved state into a fresh instance in this (other) process and runs it to the end. SETUP gives a
model the start values and the inputs over time that make its outputs move; a model without an
entry runs from its start values with constant inputs."""

import pathlib
import random
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from harness import Fmu  # noqa: E402

H = 0.02
STEPS = 250
SAVES = 100
SETUP = {
    "Quadrotor": ({"vx": 1.0, "r": 0.3, "rotor_speed_cmd_1": 797.0, "rotor_speed_cmd_3": 795.0}, lambda t: {}),
    "ProximitySensors": ({"scene": "forest-dense", "range_noise_std": 0.02, "dropout_probability": 0.1},
                         lambda t: {"x": -8.0 + 0.8 * t, "y": 0.5 * t}),
    # the held inputs (update_period > 0) are part of the state
    "DepthSections": ({"scene": "forest-dense", "update_period": 0.1},
                      lambda t: {"x": -8.0 + 0.8 * t, "y": 0.5 * t, "vx": 0.8, "vy": 0.5}),
    "PersonTarget": ({"scene": "forest-dense", "seed": 11}, lambda t: {}),
    "FollowController": ({}, lambda t: {"person_x": 1.2 + 0.3 * t, "person_y": 0.1 * t, "vx": 0.2}),
    "TiltingQuadrotor": ({"vx": 1.0, "r": 0.3, "rotor_speed_cmd_1": 797.0, "tilt_cmd_3": 0.2}, lambda t: {}),
    "HolocopterController": ({}, lambda t: {"ref_x": 0.5 * t, "ref_roll": 0.1 * t, "vx": 0.3, "z": 1.5 - 0.05 * t}),
    # the plan (the warm start) is part of the state: a restore must solve alike
    "NmpcController": ({}, lambda t: {"ref_x": 0.5 * t, "ref_roll": 0.1 * t, "vx": 0.3, "z": 1.5 - 0.05 * t}),
}
NO_SETUP = ({}, lambda t: {})
# every tracking-family member: a reference that moves away and a vehicle that drifts, the
# estimator on (its 12 states are part of the FMU state)
TRACKER = ({"wrench_estimator": True}, lambda t: {"ref_x": 0.5 * t, "ref_yaw": 0.2 * t, "vx": 0.3, "z": 1.5 - 0.05 * t})


def setup(model: str):
    return SETUP.get(model, TRACKER if model.endswith("Tracker") else NO_SETUP)


def outputs(fmu: Fmu) -> list[str]:
    return [v.name for v in fmu.md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


def run(fmu: Fmu, model: str, first: int, last: int) -> list[list[float]]:
    names, rows = outputs(fmu), []
    for n in range(first, last):
        inputs = setup(model)[1](n * H)
        if inputs:
            fmu.set(**inputs)
        fmu.step(n * H, H)
        rows.append(fmu.get(*names))
    return rows


def main(version: str, model: str, mode: str, directory: str) -> None:
    folder = pathlib.Path(directory)
    saves = sorted(random.Random(f"{version}-{model}").sample(range(1, STEPS), SAVES))
    if mode == "record":
        fmu = Fmu(version, "CoSimulation", model)
        fmu.initialize(**setup(model)[0])
        rows, at = [], 0
        for k in saves:
            rows += run(fmu, model, at, k)
            (folder / f"state-{k}.bin").write_bytes(fmu.serialize())
            at = k
        rows += run(fmu, model, at, STEPS)
        np.save(folder / "recorded.npy", np.array(rows))
        fmu.free()
    else:
        recorded = np.load(folder / "recorded.npy")
        mismatches = []
        for k in saves:
            fmu = Fmu(version, "CoSimulation", model)
            fmu.restore((folder / f"state-{k}.bin").read_bytes())
            rest = np.array(run(fmu, model, k, STEPS))
            if not np.array_equal(rest.view(np.uint64), recorded[k:].view(np.uint64)):
                mismatches.append(k)
            fmu.free()
        (folder / "mismatches.txt").write_text(" ".join(map(str, mismatches)))


if __name__ == "__main__":
    main(*sys.argv[1:])
