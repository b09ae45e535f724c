"""The fmpy floor benchmark's trivial FMUs (`quadfmu.bench.floor`): they stand in for ours with the
same model description, keep what is set, and run through the same master loop."""

import pathlib

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

from quadfmu.bench import floor
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.wiring import load


def test_a_trivial_twin_echoes_values_and_steps(tmp_path: pathlib.Path):
    library = floor.build_trivial(tmp_path)
    path = floor.twin("Quadrotor", library, tmp_path)
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path), str(tmp_path / "x")),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="twin")
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    fmu.setFloat64([vr["rotor_speed_cmd_1"], vr["wind_x"]], [123.5, -2.0])
    assert fmu.getFloat64([vr["rotor_speed_cmd_1"], vr["wind_x"], vr["x"]]) == [123.5, -2.0, 0.0]
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.002)
    # nothing is computed: the plant's position stays at the trivial 0
    assert fmu.getFloat64([vr["x"]]) == [0.0]
    fmu.terminate()
    fmu.freeInstance()


def test_the_master_runs_the_same_loop_over_the_twins(tmp_path: pathlib.Path):
    library = floor.build_trivial(tmp_path)
    twins = {name: floor.twin(name, library, tmp_path) for name in load().order}
    sim = CoSimulation({"scene": "forest-sparse"}, fmus=twins)
    rows = sim.run(0.1, progress=False)
    sim.close()
    assert len(rows) == 11  # the start and every 5th of 50 exchanges
    # no model behind the twins: the plant stays where the master's start values put it
    assert np.all(rows["Quadrotor.x"] == rows["Quadrotor.x"][0]) and rows["Quadrotor.x"][0] != 0.0
