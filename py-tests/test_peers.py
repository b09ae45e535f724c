"""The rotorpy comparison (`quadfmu.bench.peers`): the same airframe in both simulators, and both
flying the same maneuver. Speed is measured by `python -m quadfmu.cli.peers`, not here."""

import numpy as np

from quadfmu.bench import peers


def test_rotorpy_and_our_plant_are_the_same_airframe():
    # Open loop, drag off (the one term the two model differently), 2 s of rotor doublets:
    # the same rigid body, rotors, mixer and motor lag give the same path. rotorpy's RK45 runs
    # at rtol 1e-10 and our 1 ms RK4 has a local error ~1e-12 here; a wrong rotor position,
    # turning direction or coefficient moves the drone by centimetres within the 2 s.
    gap = peers.same_airframe_check(2.0)
    assert gap < 1e-6, gap


def test_both_fly_the_hover_and_waypoints_maneuver():
    # 4 s: the 2 s hover and the first leg at 1 m/s. Each controller tracks the same
    # reference within 0.5 m (the leg's start is a velocity step), and they end near each other.
    theirs = peers.fly_rotorpy(4.0)
    ours = peers.fly_quadfmu(4.0)
    assert theirs["steps"] == ours["steps"] == 4000
    assert theirs["max_error"] < 0.5 and ours["max_error"] < 0.5, (theirs, ours)
    assert np.linalg.norm(np.array(theirs["final"]) - np.array(ours["final"])) < 0.3, (theirs, ours)
    assert abs(ours["final"][2] - peers.ALTITUDE) < 0.05


def test_our_fmus_fly_the_obstacle_world_with_the_sensors():
    ours = peers.fly_quadfmu(4.0, world=True)
    assert ours["steps"] == 4000 and ours["max_error"] < 0.8, ours
