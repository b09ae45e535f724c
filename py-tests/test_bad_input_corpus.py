"""The bad-input corpus, FMU by FMU: the cases about one FMU's own inputs, states and scenes
(FMI 2 and 3, ME and CS). The cases every FMU must pass, for every interface it declares, are in
test_every_fmu.py; the machinery (`Case`, the raw calls, `run`) is corpus.py.

Each case drives the real shared library through its C functions (NULL for pointer
arguments, counts off by one, steps after another instance was freed, non-finite tolerances,
truncated, garbage and foreign state blobs, malformed scenes) and states:
- the status it must return;
- words the logged message must contain (it names the problem);
- whether the instance must still work afterwards (the next legal calls succeed and give
  finite outputs), where the standard allows it.
Nothing may crash: a crash takes the whole pytest process down.
"""

from __future__ import annotations

import json
import math
from ctypes import byref, c_bool, c_double, c_size_t, c_ubyte, c_void_p, create_string_buffer

import pytest

from corpus import ERROR, OK, WARNING, Case, call, do_step, get_real, reals, run, set_real, set_string, vrs
from harness import Fmu, manifest


def state_blob(model: str, version: str, interface: str = "CoSimulation") -> bytes:
    other = Fmu(version, interface, model)
    other.initialize()
    data = other.serialize()
    other.free()
    return data


def deserialize(fmu: Fmu, data: bytes):
    if fmu.version == "fmi2":
        state = c_void_p()
        return call(fmu.fmu.fmi2DeSerializeFMUstate, fmu.fmu.component, create_string_buffer(data, len(data)), len(data),
                    byref(state))
    state = c_void_p()
    return call(fmu.fmu.fmi3DeserializeFMUState, fmu.fmu.component, (c_ubyte * len(data))(*data), len(data), byref(state))


def foreign_state(fmu: Fmu):
    """A state taken from another live instance of the same FMU: refused, not read."""
    other = Fmu(fmu.version, fmu.interface, fmu.md.modelName)
    other.initialize()
    state = other.fmu.getFMUstate() if fmu.version == "fmi2" else other.fmu.getFMUState()
    status = call(fmu.fmu.fmi2SetFMUstate if fmu.version == "fmi2" else fmu.fmu.fmi3SetFMUState, fmu.fmu.component, state)
    other.free()  # frees the other instance's states with it
    return status


def freed_state(fmu: Fmu):
    state = fmu.fmu.getFMUstate() if fmu.version == "fmi2" else fmu.fmu.getFMUState()
    stale = c_void_p(state.value)  # the importer kept a copy of the pointer
    (fmu.fmu.freeFMUstate if fmu.version == "fmi2" else fmu.fmu.freeFMUState)(state)
    return call(fmu.fmu.fmi2SetFMUstate if fmu.version == "fmi2" else fmu.fmu.fmi3SetFMUState, fmu.fmu.component, stale)


def other_format_version(blob: bytes) -> bytes:
    """The blob with its format version (after the 8-byte magic) set to 2 and its checksum redone
    the way the FMU computes it, so only the version is wrong."""
    import struct

    body = bytearray(blob[:-8])
    body[8:12] = struct.pack("<I", 2)
    return bytes(body) + struct.pack("<Q", fnv1a(bytes(body)))


def fnv1a(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def exit_initialization(fmu: Fmu):
    fmu.enter_initialization()
    return call(fmu.fmu.exitInitializationMode)


def with_scene(text: str, suffix=".json"):
    """Sets the `scene` parameter to a file holding `text`, then tries to initialize."""
    import tempfile

    def action(fmu: Fmu):
        path = tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False)
        path.write(text)
        path.close()
        assert set_string(fmu, "scene", path.name) == OK
        return exit_initialization(fmu)

    return action


def with_scene_path(make):
    """Sets the `scene` parameter to the path `make()` returns (a pipe, a device, a directory)."""

    def action(fmu: Fmu):
        assert set_string(fmu, "scene", str(make())) == OK
        return exit_initialization(fmu)

    return action


def named_pipe():
    import os
    import tempfile

    path = os.path.join(tempfile.mkdtemp(prefix="quadfmu-pipe-"), "scene.json")
    os.mkfifo(path)
    return path


def resealed(blob: bytes, at: int, new: bytes) -> bytes:
    """`blob` with bytes at `at` replaced and its FNV-1a checksum recomputed (an edit, not an accident)."""
    body = bytearray(blob[:-8])
    body[at:at + len(new)] = new
    return bytes(body) + fnv1a(bytes(body)).to_bytes(8, "little")


def mode_offset(blob: bytes) -> int:
    return 16 + int.from_bytes(blob[12:16], "little") + 1


def fix_scene(fmu: Fmu):
    """The user's recovery after a bad scene: a bundled scene (and, for ApfNavigator, a waypoint:
    the open field has no route), then leave initialization."""
    assert set_string(fmu, "scene", "open") == OK
    if fmu.md.modelName == "ApfNavigator":
        assert set_string(fmu, "waypoints", "5,0,1.5") == OK
    fmu.fmu.exitInitializationMode()


GOOD_SCENE = json.loads((__import__("harness").ROOT / "scenes" / "open.json").read_text())


def scene_with(**changes) -> str:
    scene = json.loads(json.dumps(GOOD_SCENE))
    for key, value in changes.items():
        scene[key] = value
    return json.dumps(scene)


CYLINDER = {"type": "cylinder", "center": [3.0, 4.0], "radius": 0.3, "height": 3.0}


def _cases() -> list[Case]:
    cases: list[Case] = []
    add = cases.append
    # counts off by one (FMI 3 passes array sizes)
    add(Case("Quadrotor fmi3: nValues one short", "Quadrotor", "fmi3", "CoSimulation", "initialized",
             lambda f: get_real(f, ["x", "y"], n=1), ERROR, ("nValues",)))
    add(Case("FollowController fmi3: nValues one long", "FollowController", "fmi3", "CoSimulation", "initialized",
             lambda f: get_real(f, ["x", "y"], values=reals(3), n=3), ERROR, ("nValues",)))
    add(Case("Quadrotor fmi3: directional derivative with nSeed off by one", "Quadrotor", "fmi3", "ModelExchange",
             "initialized", lambda f: call(f.fmu.fmi3GetDirectionalDerivative, f.fmu.component, vrs(f, "der(vx)"), 1,
                                           vrs(f, "qy"), 1, (c_double * 2)(1.0, 0.0), 2, reals(1), 1), ERROR, ("nSeed",)))
    # NULL out-pointers
    add(Case("Quadrotor fmi3: doStep with NULL eventHandlingNeeded", "Quadrotor", "fmi3", "CoSimulation", "initialized",
             lambda f: call(f.fmu.fmi3DoStep, f.fmu.component, 0.0, 0.01, True, None, byref(c_bool()), byref(c_bool()),
                            byref(c_double())), ERROR, ("eventHandlingNeeded",)))
    add(Case("FollowController fmi2: newDiscreteStates with a NULL event info", "FollowController", "fmi2", "ModelExchange",
             "initialized", lambda f: (f.fmu.enterEventMode(), call(f.fmu.fmi2NewDiscreteStates, f.fmu.component, None))[1],
             ERROR, ("fmi2EventInfo",), repair=lambda f: (f.fmu.newDiscreteStates(), f.fmu.enterContinuousTimeMode())))
    add(Case("Quadrotor fmi3: getContinuousStates into NULL", "Quadrotor", "fmi3", "ModelExchange", "initialized",
             lambda f: call(f.fmu.fmi3GetContinuousStates, f.fmu.component, None, f.nx), ERROR, ("NULL",)))
    add(Case("ProximitySensors fmi3: getFMUState into NULL", "ProximitySensors", "fmi3", "CoSimulation", "initialized",
             lambda f: call(f.fmu.fmi3GetFMUState, f.fmu.component, None), ERROR, ("NULL",)))
    add(Case("PersonTarget fmi3: serializedFMUStateSize of a wild state pointer", "PersonTarget", "fmi3", "CoSimulation",
             "initialized", lambda f: call(f.fmu.fmi3SerializedFMUStateSize, f.fmu.component, c_void_p(1), byref(c_size_t())),
             ERROR, ("not a live state",)))
    add(Case("Quadrotor fmi2: setFMUstate with a state of another instance", "Quadrotor", "fmi2", "CoSimulation",
             "initialized", foreign_state, ERROR, ("not a live state",)))
    add(Case("Quadrotor fmi3: setFMUState with a freed state", "Quadrotor", "fmi3", "CoSimulation", "initialized",
             freed_state, ERROR, ("not a live state",)))
    add(Case("Quadrotor fmi2: deserialize from NULL", "Quadrotor", "fmi2", "CoSimulation", "initialized",
             lambda f: call(f.fmu.fmi2DeSerializeFMUstate, f.fmu.component, None, 10, byref(c_void_p())), ERROR, ("NULL",)))
    add(Case("FollowController fmi3: getString into NULL", "PersonTarget", "fmi3", "CoSimulation", "initialized",
             lambda f: call(f.fmu.fmi3GetString, f.fmu.component, vrs(f, "scene"), 1, None, 1), ERROR, ("NULL",)))
    # state blobs: truncated, garbage, another FMU's, another FMI version's
    for model, version in [("Quadrotor", "fmi2"), ("ProximitySensors", "fmi3"), ("FollowController", "fmi3")]:
        add(Case(f"{model} {version}: truncated state blob", model, version, "CoSimulation", "initialized",
                 lambda f: deserialize(f, state_blob(f.md.modelName, f.version)[:-9]), ERROR, ("truncated",)))
        add(Case(f"{model} {version}: garbage state blob", model, version, "CoSimulation", "initialized",
                 lambda f: deserialize(f, bytes(range(256)) * 3), ERROR, ("state",)))
    add(Case("FollowController fmi3: a ProximitySensors state blob", "FollowController", "fmi3", "CoSimulation", "initialized",
             lambda f: deserialize(f, state_blob("ProximitySensors", "fmi3")), ERROR, ("ProximitySensors",)))
    add(Case("Quadrotor fmi3: a state blob of another format version", "Quadrotor", "fmi3", "CoSimulation", "initialized",
             lambda f: deserialize(f, other_format_version(state_blob("Quadrotor", "fmi3"))), ERROR, ("format version 2",)))
    add(Case("Quadrotor fmi3: a ModelExchange state blob in CoSimulation", "Quadrotor", "fmi3", "CoSimulation",
             "initialized", lambda f: deserialize(f, state_blob("Quadrotor", "fmi3", "ModelExchange")), ERROR, ("ModelExchange",)))
    # the same model's blob from its FMI 2 build is the same state: accepted
    add(Case("Quadrotor fmi3: the FMI 2 build's state blob is accepted", "Quadrotor", "fmi3", "CoSimulation",
             "initialized", lambda f: deserialize(f, state_blob("Quadrotor", "fmi2")), OK))
    # another instance freed in between: this one is untouched
    for model in ("Quadrotor", "PersonFollowing"):
        def after_free(f, model=model):
            other = Fmu(f.version, "CoSimulation", model)
            other.initialize()
            other.free()
            return do_step(f, 0.0, 0.01)
        add(Case(f"{model} fmi3: steps after another instance was freed", model, "fmi3", "CoSimulation", "initialized",
                 after_free, OK))
    # malformed scenes, for each FMU that reads one (has a `scene` parameter), FMI 3 and 2 in turn
    readers = [e.identifier for e in manifest() if "scene" in e.parameters]
    assert len(readers) >= 3, readers
    for k, model in enumerate(readers):
        version = ("fmi3", "fmi2")[k % 2]
        for label, text, words in [
            ("a JSON syntax error", '{"name": "x", "bounds": ', ("line",)),
            ("an unknown key", scene_with(colour="red"), ("colour",)),
            ("a cylinder of radius 0", scene_with(obstacles=[{**CYLINDER, "radius": 0.0}]), ("radius",)),
            ("a missing field", json.dumps({k: v for k, v in GOOD_SCENE.items() if k != "bounds"}), ("bounds",)),
        ]:
            add(Case(f"{model} {version}: scene with {label}", model, version, "CoSimulation", "instantiated",
                     with_scene(text), ERROR, ("scene", *words), repair=fix_scene))
        # scene files that would block, read without end, or overflow the arithmetic
        for label, make, words in [
            ("a named pipe", named_pipe, ("named pipe",)),
            ("/dev/zero", lambda: "/dev/zero", ("character device",)),
            ("a directory", lambda: __import__("tempfile").mkdtemp(), ("directory",)),
        ]:
            add(Case(f"{model} {version}: scene is {label}", model, version, "CoSimulation", "instantiated",
                     with_scene_path(make), ERROR, ("not a regular file", *words), repair=fix_scene))
        for label, text, words in [
            ("bounds of 1e308", scene_with(bounds={"min": [-1e308, -1e308, 0.0], "max": [1e308, 1e308, 10.0]}),
             ("bounds.min[0]", "farther than the limit")),
            ("a 1e-9 m radius", scene_with(obstacles=[{**CYLINDER, "radius": 1e-9}]), ("radius", "size between")),
        ]:
            add(Case(f"{model} {version}: scene with {label}", model, version, "CoSimulation", "instantiated",
                     with_scene(text), ERROR, ("scene", *words), repair=fix_scene))
        add(Case(f"{model} {version}: scene file that does not exist", model, version, "CoSimulation", "instantiated",
                 lambda f: (set_string(f, "scene", "/no/such/scene.json"), exit_initialization(f))[1], ERROR,
                 ("/no/such/scene.json",), repair=fix_scene))
    # a valid scene 2,000 km wide: planning stops at its wall-clock limit with a named Error
    huge = scene_with(bounds={"min": [-1e6, -1e6, 0.0], "max": [1e6, 1e6, 10.0]},
                      person={**GOOD_SCENE["person"], "start": [-9e5, 0.0], "goal": [9e5, 0.0]})

    def plan_huge(f):
        assert set_real(f, "plan_time_limit", 0.5) == OK
        return with_scene(huge)(f)

    for version in ("fmi2", "fmi3"):
        add(Case(f"PersonTarget {version}: a 2,000 km scene stops at plan_time_limit", "PersonTarget", version,
                 "CoSimulation", "instantiated", plan_huge, ERROR, ("too much work", "plan_time_limit = 0.5 s"),
                 repair=fix_scene))
    # a non-finite tolerance (FMI 3 passes it to EnterInitializationMode)
    add(Case("Quadrotor fmi3: tolerance NaN", "Quadrotor", "fmi3", "CoSimulation", "instantiated",
             lambda f: call(f.fmu.fmi3EnterInitializationMode, f.fmu.component, True, math.nan, 0.0, False, 0.0),
             ERROR, ("tolerance = NaN",)))
    add(Case("Quadrotor fmi2: tolerance Inf", "Quadrotor", "fmi2", "CoSimulation", "instantiated",
             lambda f: call(f.fmu.fmi2SetupExperiment, f.fmu.component, 1, math.inf, 0.0, 0, 0.0),
             ERROR, ("tolerance = inf",)))
    # edited and resealed blobs: a mode the interface never has (tests/restore.rs edits every field)
    for model, version, code, words in [("Quadrotor", "fmi3", 3, "ContinuousTimeMode"), ("Quadrotor", "fmi3", 6, "Error"),
                                        ("FollowController", "fmi2", 2, "EventMode")]:
        add(Case(f"{model} {version}: a resealed CS blob in mode {words}", model, version, "CoSimulation", "initialized",
                 lambda f, c=code: deserialize(f, resealed(blob := state_blob(f.md.modelName, f.version), mode_offset(blob),
                                                            bytes([c]))), ERROR, (words, "never in")))
    # the tracking family (every *Tracker of the manifest): its own parameters and inputs
    trackers = [e.identifier for e in manifest() if e.identifier.endswith("Tracker")]
    assert trackers
    for k, model in enumerate(trackers):
        version = ("fmi3", "fmi2")[k % 2]

        def w_max_below_w_min(f):
            assert set_real(f, "w_max", 0.0) == OK
            return exit_initialization(f)

        def repair_w_max(f):
            assert set_real(f, "w_max", 1100.0) == OK
            f.fmu.exitInitializationMode()

        add(Case(f"{model} {version}: w_max not above w_min", model, version, "CoSimulation", "instantiated",
                 w_max_below_w_min, ERROR, ("w_max", "must exceed"), repair=repair_w_max))
        add(Case(f"{model} {version}: a layout that is not + or x", model, version, "ModelExchange", "instantiated",
                 lambda f: (set_string(f, "layout", "h"), exit_initialization(f))[1], ERROR, ("layout",),
                 repair=lambda f: (set_string(f, "layout", "x"), f.fmu.exitInitializationMode())))

        def zero_attitude(f):
            for name in ("qw", "qx", "qy", "qz"):
                assert set_real(f, name, 0.0) == OK
            return do_step(f, 0.0, 0.01)

        add(Case(f"{model} {version}: a zero attitude quaternion is read as level", model, version, "CoSimulation",
                 "initialized", zero_attitude, WARNING, ("not a rotation", "level")))
    return cases


CASES = _cases()


def test_the_corpus_is_large_enough():
    """With the cases every FMU gets (test_every_fmu.py), every FMU of the manifest is covered."""
    from test_every_fmu import CORPUS

    assert len(CASES) >= 60
    assert len(CASES) + len(CORPUS) >= 200
    models = {e.identifier for e in manifest()}
    assert {c.model for c in CORPUS} == models
    assert {c.model for c in CASES} <= models


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_bad_input(case: Case):
    run(case)
