"""Directional derivatives (exact, forward-mode dual numbers inside the FMU) against central
finite differences through the real FMUs, FMI 2 and FMI 3, at hover and at a tilted, moving
state; adjoint derivatives against directional ones; CS output derivatives."""

import math

import numpy as np
import pytest

from conftest import VERSIONS
from harness import Fmu

W = math.sqrt(1.5 * 9.80665 / (4 * 5.84e-6))


def euler_quaternion(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return dict(qw=cr * cp * cy + sr * sp * sy, qx=sr * cp * cy - cr * sp * sy,
                qy=cr * sp * cy + sr * cp * sy, qz=cr * cp * sy - sr * sp * cy)


HOVER = {"z": 1.5, **{f"rotor_speed_{i}": W for i in range(1, 5)}, **{f"rotor_speed_cmd_{i}": W for i in range(1, 5)}}
TILTED = {
    "x": 0.3, "y": -1.2, "z": 0.45, "vx": 1.0, "vy": -2.0, "vz": 0.5, "p": 0.5, "q": -0.3, "r": 0.2,
    **euler_quaternion(0.3, -0.2, 1.0),
    "rotor_speed_1": 700.0, "rotor_speed_2": 820.0, "rotor_speed_3": 760.0, "rotor_speed_4": 905.0,
    "rotor_speed_cmd_1": 650.0, "rotor_speed_cmd_2": 850.0, "rotor_speed_cmd_3": 800.0, "rotor_speed_cmd_4": 880.0,
    "wind_x": 2.0, "wind_y": 1.0, "wind_z": -0.5, "force_ext_x": 0.5, "torque_ext_z": 0.01,
}
POINTS = {"hover": (HOVER, False), "tilted-moving-ground-effect": (TILTED, True)}


def model_at(version, point):
    values, ground = POINTS[point]
    fmu = Fmu(version, "ModelExchange")
    fmu.initialize(ground_effect=ground, **values)
    return fmu


def jacobians(fmu):
    states = [d.variable.derivative.name for d in fmu.md.derivatives]
    inputs = [v.name for v in fmu.md.modelVariables if v.causality == "input"]
    ders = [d.variable.name for d in fmu.md.derivatives]
    outputs = [o.variable.name for o in fmu.md.outputs]
    unknowns = ders + outputs
    knowns = states + inputs
    exact = np.array([fmu.directional(unknowns, [k], [1.0]) for k in knowns]).T

    x0 = fmu.states()
    base_inputs = dict(zip(inputs, fmu.get(*inputs)))

    def evaluate():
        return np.concatenate([fmu.derivatives(), fmu.get(*outputs)])

    numeric = np.zeros_like(exact)
    for j, k in enumerate(knowns):
        if j < len(states):
            h = 1e-6 * max(1.0, abs(x0[j]))
            for sign in (1, -1):
                x = x0.copy()
                x[j] += sign * h
                fmu.set_states(x)
                numeric[:, j] += sign * evaluate()
            fmu.set_states(x0)
        else:
            h = 1e-6 * max(1.0, abs(base_inputs[k]))
            for sign in (1, -1):
                fmu.set(**{k: base_inputs[k] + sign * h})
                numeric[:, j] += sign * evaluate()
            fmu.set(**{k: base_inputs[k]})
        numeric[:, j] /= 2 * h
    return exact, numeric, unknowns, knowns


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("point", list(POINTS))
def test_directional_derivatives_equal_central_differences(version, point):
    fmu = model_at(version, point)
    exact, numeric, unknowns, knowns = jacobians(fmu)
    assert exact.shape == (len(unknowns), len(knowns)) == (17 + 24, 17 + 13)
    # Central differences with h = 1e-6 max(1, |x|) err by truncation h^2 |f'''| / 6 (about
    # 1e-12 for the O(1) third derivatives of the attitude terms) plus round-off eps |f| / h
    # (<~ 2e-10 relative to the row's magnitude). So: relative 1e-6, and an absolute floor of
    # 1e-10 + 1e-9 x (largest entry of the row) for entries that are zero or tiny.
    row_scale = np.max(np.abs(exact), axis=1, keepdims=True)
    tolerance = np.maximum(1e-6 * np.abs(exact), 1e-10 + 1e-9 * row_scale)
    bad = np.argwhere(np.abs(exact - numeric) > tolerance)
    assert not len(bad), [(unknowns[i], knowns[j], exact[i, j], numeric[i, j]) for i, j in bad[:10]]
    assert np.count_nonzero(exact) > 60, "the Jacobian must not be trivially sparse"
    fmu.free()


def test_directional_derivatives_carry_the_physics():
    fmu = model_at("fmi3", "hover")
    # d(der(vz))/d(w_i) = 2 k_f w / m at hover; d(ax)/d(force_ext_x) = 1/m
    dw = fmu.directional(["der(vz)"], ["rotor_speed_1"], [1.0])[0]
    assert dw == pytest.approx(2 * 5.84e-6 * W / 1.5, rel=1e-14)
    assert fmu.directional(["ax"], ["force_ext_x"], [1.0])[0] == pytest.approx(1 / 1.5, rel=1e-14)
    fmu.free()


@pytest.mark.parametrize("interface", ["ModelExchange", "CoSimulation"])
def test_adjoint_derivatives_are_the_transpose_of_directional_ones(interface):
    fmu = Fmu("fmi3", interface)
    fmu.initialize(ground_effect=True, **TILTED)
    unknowns = ["ax", "ay", "az", "thrust", "roll"]
    knowns = ["rotor_speed_1", "qx", "wind_y", "force_ext_z", "vz"]
    u = [fmu.vr[n] for n in unknowns]
    k = [fmu.vr[n] for n in knowns]
    J = np.array([fmu.directional(unknowns, [n], [1.0]) for n in knowns]).T
    seed = [0.3, -1.0, 2.0, 0.5, 1.5]
    adjoint = fmu.fmu.getAdjointDerivative(u, k, seed, nSensitivity=len(k))
    assert np.allclose(adjoint, np.array(seed) @ J, rtol=1e-14, atol=1e-14)
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_co_simulation_provides_output_derivatives_after_steps(version):
    fmu = Fmu(version, "CoSimulation")
    fmu.initialize(**HOVER)
    for n in range(10):
        fmu.step(n * 0.01, 0.01)
    assert fmu.directional(["az"], ["force_ext_z"], [2.0]) == [pytest.approx(2 / 1.5, rel=1e-14)]
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("point", list(POINTS))
def test_every_nonzero_jacobian_entry_is_declared_in_the_model_structure(version, point):
    fmu = model_at(version, point)
    exact, _, unknowns, knowns = jacobians(fmu)
    declared = {}
    for unknown in list(fmu.md.derivatives) + list(fmu.md.outputs):
        declared[unknown.variable.name] = {d.name for d in unknown.dependencies}
    for i, j in np.argwhere(exact != 0.0):
        assert knowns[j] in declared[unknowns[i]], f"{unknowns[i]} depends on {knowns[j]} but the XML omits it"
    fmu.free()


TRACKERS = [e.identifier for e in __import__("harness").manifest() if e.identifier.endswith("Tracker")]
#: off the reference, tilted and turning, every input moved, away from every clamp of the laws
#: (tilt, error bound, yaw acceleration, rotor limits), so central differences apply
TRACKED = {
    "x": 0.2, "y": -0.3, "z": 1.4, "vx": 0.3, "vy": -0.2, "vz": 0.1, "p": 0.1, "q": -0.05, "r": 0.08,
    **euler_quaternion(0.08, -0.06, 0.3),
    "ref_x": 0.4, "ref_y": -0.1, "ref_z": 1.6, "ref_vx": 0.2, "ref_vy": 0.1, "ref_vz": -0.05, "ref_ax": 0.1,
    "ref_ay": -0.05, "ref_az": 0.05, "ref_jx": 0.02, "ref_jy": -0.01, "ref_jz": 0.01, "ref_yaw": 0.4,
    "ref_yaw_rate": 0.05,
}


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("member", TRACKERS)
def test_every_tracker_has_exact_directional_derivatives(version, member):
    """Every tracking-family member with its estimator on and its estimator states away from 0 (and
    AsmcTracker's bound estimates inside their caps): the same comparison and tolerances as the
    plant's."""
    fmu = Fmu(version, "ModelExchange", member)
    fmu.initialize(wrench_estimator=True, **TRACKED)
    x = fmu.states()
    rng = np.random.default_rng(3)
    names = [d.variable.derivative.name for d in fmu.md.derivatives]
    for i, name in enumerate(names):
        if name.startswith("est_"):
            x[i] += rng.uniform(-0.3, 0.3)
        elif name.startswith("asmc_theta_"):
            # AsmcTracker's bound estimates inside their [0, cap] (the law reads them clamped:
            # at 0 a central difference would straddle the clamp's kink)
            x[i] = rng.uniform(0.05, 0.5)
    fmu.set_states(x)
    exact, numeric, unknowns, knowns = jacobians(fmu)
    row_scale = np.max(np.abs(exact), axis=1, keepdims=True)
    tolerance = np.maximum(1e-6 * np.abs(exact), 1e-10 + 1e-9 * row_scale)
    bad = np.argwhere(np.abs(exact - numeric) > tolerance)
    assert not len(bad), [(unknowns[i], knowns[j], exact[i, j], numeric[i, j]) for i, j in bad[:10]]
    # the estimator's rates depend on the commands, the vehicle state and its own states
    assert np.count_nonzero(exact) > 200, np.count_nonzero(exact)
    fmu.free()
