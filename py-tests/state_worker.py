"""Runs in its own process for test_state_restart: either the uninterrupted run (saving the
serialized state at t = 2 s) or the continuation from a serialized state."""

import sys
import pathlib

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from harness import Fmu  # noqa: E402

OUTPUTS = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r", "rotor_speed_1", "ax", "thrust"]
H = 0.01


def start_values(w=793.6):
    return {"vx": 1.0, "vy": -0.5, "r": 0.3, "rotor_speed_cmd_1": w + 4.0, "rotor_speed_cmd_2": w + 6.0,
            "rotor_speed_cmd_3": w + 2.0, "rotor_speed_cmd_4": w - 1.0}


def run(fmu, t0, t1):
    rows = []
    n0, n1 = round(t0 / H), round(t1 / H)
    for n in range(n0, n1):
        fmu.step(n * H, H)
        rows.append(fmu.get(*OUTPUTS))
    return np.array(rows)


def main(version, mode, state_file, out_file):
    fmu = Fmu(version, "CoSimulation")
    fmu.initialize(**start_values())
    if mode == "uninterrupted":
        first = run(fmu, 0.0, 2.0)
        pathlib.Path(state_file).write_bytes(fmu.serialize())
        rest = run(fmu, 2.0, 5.0)
        np.save(out_file, rest)
        assert first.shape[0] == 200
    else:
        fmu.restore(pathlib.Path(state_file).read_bytes())
        np.save(out_file, run(fmu, 2.0, 5.0))
    fmu.free()


if __name__ == "__main__":
    main(*sys.argv[1:])
