"""One simulated hour of PersonFollowing (the person walking the forest route as a loop):
no non-finite value, the plant's quaternion norm within 1e-11 of 1 throughout, and bounded
memory (the process's resident set does not grow between the first and the last quarter)."""

import math


from harness import Fmu

HOUR = 3600.0
STEP = 0.5


def resident_kib() -> int:
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS:"))


def test_one_simulated_hour_stays_finite_normalized_and_bounded():
    fmu = Fmu("fmi3", "CoSimulation", "PersonFollowing")
    fmu.set(scene="forest-sparse", loop_walk=True)
    fmu.initialize(stop=HOUR)
    outputs = [v.name for v in fmu.md.modelVariables if v.causality == "output" and v.type == "Float64"]
    worst_norm, samples, steps = 0.0, {}, int(HOUR / STEP)
    travelled, last = 0.0, None
    for n in range(steps):
        fmu.step(n * STEP, STEP)
        assert not fmu.errors()
        fmu.messages.clear()  # the harness keeps every logged call; that list is not the FMU's memory
        values = dict(zip(outputs, fmu.get(*outputs)))
        assert all(math.isfinite(v) for v in values.values()), (n * STEP, values)
        worst_norm = max(worst_norm, values["attitude_norm_error"])
        if last is not None:
            travelled += math.hypot(values["x"] - last[0], values["y"] - last[1])
        last = (values["x"], values["y"])
        if n + 1 in (steps // 4, steps):
            samples[n + 1] = resident_kib()
    assert fmu.get("time")[0] == HOUR
    # measured 2.0e-12 with the default yaw scan (the attitude turns +-22.5 deg every 2.5 s for the
    # whole hour); below 1e-12 while the heading only followed the person. Both are at the level
    # of the RK4 step's rounding: the norm stabilization holds |q| at 1
    assert worst_norm < 1e-11, worst_norm
    assert travelled > 1000.0, travelled  # the drone really followed for the hour (about 1 m/s)
    growth = samples[steps] - samples[steps // 4]
    assert growth < 512, f"resident set grew by {growth} KiB over 45 simulated minutes"
    print(f"hour: worst | |q| - 1 | = {worst_norm:.1e}, travelled {travelled:.0f} m, RSS growth {growth} KiB, "
          f"collision {fmu.get_bools('collision')[0]}")
    fmu.free()
