"""The wiring files (docs/wiring-format.md): strict parsing, templates, and the two-drone loop of
`wiring/two_drones.json` run by the Python master over fmpy and by the Rust composite engine
(`examples/wiring.rs`), compared bit for bit."""

import copy
import json
import subprocess

import numpy as np
import pytest

from quadfmu import ROOT
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.wiring import WiringError, load, parse, start_values

TWO_DRONES = ROOT / "wiring" / "two_drones.json"
SMALL = {"description": "d", "step": 0.002, "vehicles": 2,
         "units": [{"name": "person", "model": "PersonTarget"},
                   {"name": "c{i}", "model": "FollowController", "parameters": {"follow_dist": [1.0, 2.0]}}],
         "connections": [{"from": "person.x", "to": "c{i}.person_x"}]}


def test_the_bundled_wirings_expand_as_the_rust_side_counts_them():
    single = load()
    assert single.order == ["PersonTarget", "ProximitySensors", "FollowController", "Quadrotor"]
    assert len(single.connections) == 64
    two = load(TWO_DRONES)
    assert [u.name for u in two.units] == ["person", "sensors1", "sensors2", "controller1", "controller2", "drone1", "drone2"]
    assert len(two.connections) == 128
    assert sum(c.target == "controller2" for c in two.connections) == 13 + 7 + 33  # drone, person, sensors
    # per-vehicle values: drone 2 starts 1 m to the left, its controller holds 1 m to the left
    starts = start_values(two, {"Quadrotor": {"x": -16.2, "y": 0.5}, "FollowController": {}})
    assert starts["drone1"]["y"] == 0.5 and starts["drone2"]["y"] == 1.5 and starts["drone2"]["x"] == -16.2
    assert starts["controller1"]["lateral_offset"] == 0.0 and starts["controller2"]["lateral_offset"] == 1.0


def _broken(change):
    data = copy.deepcopy(SMALL)
    change(data)
    return data


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(extra=1), "unknown field `extra`"),
    (lambda d: d["units"][0].update(modl="x"), "unknown field `modl`"),
    (lambda d: d["units"].insert(0, {"name": "person", "model": "PersonTarget"}), "two units are named person"),
    (lambda d: d["connections"][0].update({"from": "persn.x"}), "names the unit persn"),
    (lambda d: d["connections"].append({"from": "person.y", "to": "c1.person_x"}), "driven twice"),
    (lambda d: d.pop("vehicles"), "gives no \"vehicles\""),
    (lambda d: d["units"][1]["parameters"].update(follow_dist=[1.0]), "lists 1 values for 2 vehicles"),
    (lambda d: d.update(step=0), "must be positive"),
    (lambda d: d.update(vehicles=1000), "must be from 1"),
    (lambda d: d["units"][1].update(name="c.{i}"), "is not a name"),
    (lambda d: d["units"][1]["parameters"].update(follow_dist=[None, None]), "a binding is"),
])
def test_every_kind_of_mistake_is_refused_with_its_reason(change, message):
    assert len(parse(copy.deepcopy(SMALL)).connections) == 2
    with pytest.raises(WiringError, match=message.replace(".", r"\.").replace("{", r"\{")):
        parse(_broken(change))


def test_a_parameter_bound_twice_and_unknown_variables_are_refused(tmp_path):
    path = tmp_path / "w.json"
    path.write_text(json.dumps(SMALL).replace('"follow_dist": [1.0, 2.0]', '"follow_dist": 1.0, "follow_dist": 2.0'))
    with pytest.raises(WiringError, match="follow_dist is given twice"):
        load(path)
    for text, message in [(json.dumps(SMALL).replace("person.x", "person.nope"), "has no variable nope"),
                          (json.dumps(SMALL).replace("person.x", "person.arrived"), "different types"),
                          (json.dumps(SMALL).replace("person.x", "person.scene"), "is not an output"),
                          (json.dumps(SMALL).replace('"follow_dist"', '"x"'), "cannot be bound")]:
        path.write_text(text)
        with pytest.raises(WiringError, match=message):
            CoSimulation({"scene": "open"}, wiring=path)


def rust_engine(path, scene: str, seconds: float) -> dict:
    """The positions of every drone from the Rust composite engine, as f64 bits."""
    out = subprocess.run(["cargo", "run", "--quiet", "--release", "--example", "wiring", "--", str(path), scene, str(seconds)],
                         cwd=ROOT, check=True, capture_output=True, text=True).stdout.splitlines()
    header = out[0].split(",")
    rows = [line.split(",") for line in out[1:]]
    return {name: np.array([int(r[k], 16) for r in rows], dtype=np.uint64) for k, name in enumerate(header) if k > 0}


def test_two_drones_run_from_the_wiring_file_alone_identically_in_python_and_rust():
    seconds = 4.0
    sim = CoSimulation({"scene": "open"}, wiring=TWO_DRONES)
    r = sim.run(seconds, every=5, progress=False)
    sim.close()
    rust = rust_engine(TWO_DRONES, "open", seconds)
    assert sorted(rust) == sorted(f"drone{i}.{a}" for i in (1, 2) for a in "xyz")
    for name, bits in rust.items():
        assert len(bits) == len(r) == 1 + round(seconds / 0.01)
        assert np.array_equal(r[name].view(np.uint64), bits), name  # bit for bit: same FMUs, same order
    # and the second drone really flies its own offset path 1 m to the left of the first
    gap = r["drone2.y"] - r["drone1.y"]
    assert np.all(np.abs(gap - 1.0) < 0.05), (gap.min(), gap.max())
    assert r["drone1.x"][-1] - r["drone1.x"][0] > 1.0
