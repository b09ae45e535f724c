"""docs/scene.schema.json and quadfmu.sim.scene_check against the scene files: every bundled scene
and the annotated example of docs/scene-format.md pass; broken examples fail with the file, the
line and the field, and the Rust parser (ProximitySensors at initialization) refuses them too."""

import copy
import json
import re

import jsonschema
import pytest

from quadfmu import ROOT
from quadfmu.sim import scene_check
from quadfmu.sim.scenes import bundled, scene_file

BUNDLED = bundled()


def test_the_bundled_scenes_are_the_nine_documented_ones():
    assert BUNDLED == ["city", "corridor", "forest-dense", "forest-sparse", "open",
                       "seed001-city", "seed001-local-minimum", "seed001-three-obstacles", "seed002-formation"]


@pytest.mark.parametrize("name", BUNDLED)
def test_every_bundled_scene_validates_against_the_schema(name):
    data = json.loads(scene_file(name).read_text())
    jsonschema.Draft202012Validator.check_schema(scene_check.schema())
    jsonschema.validate(data, scene_check.schema())
    scene_check.load(scene_file(name))  # and the checks a schema cannot state


def test_the_documented_example_validates():
    text = (ROOT / "docs" / "scene-format.md").read_text()
    block = re.search(r"```json\n(.*?)```", text, re.S).group(1)
    example = json.loads(re.sub(r"\s*//[^\n]*", "", block))  # the annotations are // comments
    jsonschema.validate(example, scene_check.schema())


def _open():
    return json.loads(scene_file("open").read_text())


def _with(change):
    scene = copy.deepcopy(_open())
    scene["obstacles"] = [{"type": "cylinder", "center": [0.0, 3.0], "radius": 0.3, "height": 3.0},
                          {"type": "box", "center": [5.0, 0.0, 1.5], "half_extents": [1.0, 0.2, 1.5], "yaw": 0.3}]
    change(scene)
    return scene


BROKEN = {
    # name: (change, the field the message names, a word of the reason, text on the reported line)
    "unknown key": (lambda s: s["person"].update(sed=1), "person", "unknown field", '"person"'),
    "missing field": (lambda s: s["drone"].pop("yaw"), "drone", "'yaw' is a required property", '"drone"'),
    "negative radius": (lambda s: s["obstacles"][0].update(radius=-0.3), "obstacles[0].radius", "less than the minimum",
                        '"radius": -0.3'),
    "zero half extent": (lambda s: s["obstacles"][1]["half_extents"].__setitem__(1, 0.0), "obstacles[1].half_extents[1]",
                         "less than the minimum", "0.0"),
    "huge coordinate": (lambda s: s["bounds"].update(min=[-1e308, -20.0, 0.0]), "bounds.min[0]",
                        "less than the minimum", "-1e+308"),
    "tiny radius": (lambda s: s["obstacles"][0].update(radius=1e-9), "obstacles[0].radius", "less than the minimum",
                    '"radius": 1e-09'),
    "wrong type": (lambda s: s["person"].update(speed="fast"), "person.speed", "not of type", '"speed": "fast"'),
    "unknown obstacle type": (lambda s: s["obstacles"][1].update(type="cone"), "obstacles[1].type", "is not one of",
                              '"type": "cone"'),
    "2-D box center": (lambda s: s["obstacles"][1].update(center=[5.0, 0.0]), "obstacles[1].center", "too short", '"center"'),
    "box field on a cylinder": (lambda s: s["obstacles"][0].update(yaw=0.0), "obstacles[0]", "unknown field", "{"),
    "inverted bounds": (lambda s: s["bounds"].update(max=[20.0, -30.0, 6.0]), "bounds.max[1]", "must exceed", "-30.0"),
    "obstacle outside": (lambda s: s["obstacles"][0].update(center=[19.9, 3.0]), "obstacles[0]", "outside the bounds", "{"),
    "drone outside": (lambda s: s["drone"].update(start=[-16.2, 0.0, 7.0]), "drone.start", "outside the bounds", '"start"'),
    "goal outside": (lambda s: s["person"].update(goal=[25.0, 0.0]), "person.goal", "outside the bounds", '"goal"'),
}


@pytest.mark.parametrize("case", BROKEN)
def test_a_broken_scene_is_one_located_error(case, tmp_path):
    change, field, reason, on_line = BROKEN[case]
    path = tmp_path / "broken.json"
    text = json.dumps(_with(change), indent=2)
    path.write_text(text)
    with pytest.raises(scene_check.SceneError) as error:
        scene_check.load(path)
    message = str(error.value)
    assert "\n" not in message and message.startswith(f"{path}:{error.value.line}: {field}: "), message
    assert error.value.field == field and reason in error.value.reason, message
    assert on_line in text.splitlines()[error.value.line - 1], (message, text.splitlines()[error.value.line - 1])


@pytest.mark.parametrize("case", ["unknown key", "negative radius", "inverted bounds", "obstacle outside",
                                  "huge coordinate", "tiny radius"])
def test_the_rust_parser_refuses_the_broken_examples_too(case, tmp_path):
    from fmpy import simulate_fmu
    from quadfmu import fmu_path

    change = BROKEN[case][0]
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(_with(change), indent=2))
    with pytest.raises(Exception):
        simulate_fmu(str(fmu_path("ProximitySensors", "fmi3")), stop_time=0.01, output_interval=0.01,
                     start_values={"scene": str(path)})
    good = tmp_path / "good.json"
    good.write_text(json.dumps(_with(lambda s: None), indent=2))
    scene_check.load(good)
    simulate_fmu(str(fmu_path("ProximitySensors", "fmi3")), stop_time=0.01, output_interval=0.01,
                 start_values={"scene": str(good)})


def test_a_truncated_file_names_the_file_and_the_line(tmp_path):
    text = scene_file("city").read_text()
    path = tmp_path / "cut.json"
    path.write_text(text[:300])
    with pytest.raises(scene_check.SceneError) as error:
        scene_check.load(path)
    assert str(error.value).startswith(f"{path}:{text[:300].count(chr(10)) + 1}:"), error.value
    assert "truncated" in str(error.value)


def test_non_finite_numbers_are_refused(tmp_path):
    path = tmp_path / "nan.json"
    path.write_text(scene_file("open").read_text().replace('"speed": 1.0', '"speed": NaN'))
    with pytest.raises(scene_check.SceneError, match="NaN is not a finite number"):
        scene_check.load(path)


def test_a_misspelled_scene_name_lists_the_bundled_ones():
    with pytest.raises(scene_check.SceneError) as error:
        scene_file("forest-spares")
    assert "did you mean forest-sparse?" in str(error.value)
    assert all(name in str(error.value) for name in BUNDLED)
