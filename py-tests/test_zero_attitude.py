"""A master that starts every connector at 0 (fmpy's SSP master) hands the sensors and the
controller a zero quaternion before its first exchange: they read it as level, log a Warning
that names the inputs, return Warning, and go back to OK once a quaternion arrives."""

import ctypes

import pytest

from harness import Fmu

ZERO = {"qw": 0.0, "qx": 0.0, "qy": 0.0, "qz": 0.0}
OUTPUTS = {"ProximitySensors": ["range_N", "range_E", "hit_NE_x", "clearance"],
           "DepthSections": ["min_depth_V", "occupied_IV", "nearest_depth", "camera_azimuth"],
           "FollowController": ["rotor_speed_cmd_1", "rotor_speed_cmd_2", "roll_des", "thrust_cmd"]}


def do_step(fmu: Fmu, t: float, h: float) -> int:
    if fmu.version == "fmi2":
        return fmu.fmu.fmi2DoStep(fmu.fmu.component, t, h, 1)
    flags = [ctypes.c_bool() for _ in range(3)]
    last = ctypes.c_double()
    return fmu.fmu.fmi3DoStep(fmu.fmu.component, t, h, True, *[ctypes.byref(f) for f in flags], ctypes.byref(last))


def started(version, model, **inputs) -> Fmu:
    fmu = Fmu(version, "CoSimulation", model)
    fmu.initialize(x=-16.2, z=1.5, **inputs)
    return fmu


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("model", sorted(OUTPUTS))
def test_a_zero_quaternion_reads_as_level_with_a_warning(version, model):
    zero, level = started(version, model, **ZERO), started(version, model)
    assert do_step(zero, 0.0, 0.002) == 1  # Warning
    assert do_step(level, 0.0, 0.002) == 0
    warnings = [m for (status, _, m) in zero.messages if status == 1]
    assert len(warnings) == 1 and "not a rotation" in warnings[0] and "(qw, qx, qy, qz) = (0, 0, 0, 0)" in warnings[0]
    assert zero.get(*OUTPUTS[model]) == level.get(*OUTPUTS[model])
    zero.set(qw=1.0)
    assert do_step(zero, 0.002, 0.002) == 0 and len([m for (s, _, m) in zero.messages if s == 1]) == 1
    zero.free()
    level.free()


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_a_non_finite_quaternion_is_still_an_error(version):
    from harness import expect_error

    fmu = started(version, "FollowController")
    expect_error(fmu, lambda: fmu.set(qw=float("nan")), "qw", "not a finite number")
    fmu.free()
