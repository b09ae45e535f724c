"""The parts of a loop come from the wiring's ports, not from model names (`quadfmu.sim.roles`):
a controller FMU under another model and instance name flies the loop and is recorded, measured
and drawn with no Python edit, bit for bit as FollowController."""

import json
import zipfile

import numpy as np
import pytest

from quadfmu import ROOT, fmu_path
from quadfmu.report.figures import figures
from quadfmu.report.metrics import metrics
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.roles import loop, loops
from quadfmu.sim.wiring import WiringError, load, parse

WIRING = ROOT / "wiring" / "person_following.json"


def renamed_controller(directory, model: str):
    """FollowController's FMU under modelIdentifier `model` (the same library: it picks the
    model by the instantiation token, as every quadfmu FMU does)."""
    path = directory / f"{model}.fmu"
    with zipfile.ZipFile(fmu_path("FollowController", "fmi3")) as source, zipfile.ZipFile(path, "w") as target:
        for item in source.infolist():
            data = source.read(item.filename)
            name = item.filename.replace("FollowController.so", f"{model}.so")
            if item.filename == "modelDescription.xml":
                data = data.replace(b'modelIdentifier="FollowController"', f'modelIdentifier="{model}"'.encode())
            target.writestr(name, data)
    return path


def wiring_with_controller(name: str, model: str):
    data = json.loads(WIRING.read_text().replace('"FollowController', f'"{name}'))
    next(u for u in data["units"] if u["name"] == name)["model"] = model
    return parse(data)


def test_the_default_wiring_names_its_parts_by_their_ports():
    part = loop()
    assert (part.plant.name, part.controller.name, part.person.name, part.sensors.name) == \
        ("Quadrotor", "FollowController", "PersonTarget", "ProximitySensors")


def test_two_drones_are_two_loops_sharing_the_person():
    found = loops(load(ROOT / "wiring" / "two_drones.json"))
    assert [(p.plant.name, p.controller.name, p.sensors.name) for p in found] == \
        [("drone1", "controller1", "sensors1"), ("drone2", "controller2", "sensors2")]
    assert {p.person.name for p in found} == {"person"}
    with pytest.raises(WiringError, match="found 2"):
        loop(load(ROOT / "wiring" / "two_drones.json"))


def test_a_controller_under_another_name_flies_and_is_reported_like_follow_controller(tmp_path):
    seconds = 6.0
    wiring = wiring_with_controller("law", "OtherController")
    assert loop(wiring).controller.name == "law" and loop(wiring).controller.model == "OtherController"
    sim = CoSimulation({"scene": "open"}, fmus={"law": renamed_controller(tmp_path, "OtherController")}, wiring=wiring)
    other = sim.run(seconds, progress=False)
    scenario = sim.scenario
    sim.close()
    sim = CoSimulation({"scene": "open"})
    reference = sim.run(seconds, progress=False)
    sim.close()
    # the same columns, the controller's under its instance name, every output its XML lists
    assert [n.replace("law.", "FollowController.") for n in other.dtype.names] == list(reference.dtype.names)
    assert "law.setpoint_x" in other.dtype.names and "law.torque_z" in other.dtype.names
    for name in reference.dtype.names:
        assert np.array_equal(other[name.replace("FollowController.", "law.")], reference[name]), name
    assert metrics(other, scenario, transient=1.0, loop=loop(wiring)) == metrics(reference, scenario, transient=1.0)
    written = figures(other, scenario.data(), tmp_path, scenario, loop(wiring))
    assert len(written) == 7 and all(p.stat().st_size > 10_000 for p in written)
