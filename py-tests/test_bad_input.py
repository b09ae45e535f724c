"""Bad input against the real shared library: every rejection returns Error, logs a message
naming the variable and the value, and leaves the instance fit for the next legal call."""

import math
import re

import pytest

from conftest import INTERFACES, VERSIONS
from harness import Fmu, expect_error

CASES = ["fmi2-ModelExchange", "fmi2-CoSimulation", "fmi3-ModelExchange", "fmi3-CoSimulation"]


def rust_repr(x: float) -> str:
    """How the FMU prints a double (Rust's shortest round-trip form: 1e-6, not 1e-06)."""
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), repr(x))


def make(case):
    version, interface = case.split("-")
    return Fmu(version, interface)


def still_works(fmu):
    """The instance completes a normal initialization and a step afterwards."""
    fmu.initialize()
    if fmu.interface == "CoSimulation":
        fmu.step(0.0, 0.01)
    assert all(math.isfinite(v) for v in fmu.get("x", "y", "z", "roll", "thrust"))


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("name, value", [
    ("mass", 0.0), ("mass", -1.5), ("Ixx", 0.0), ("Iyy", -0.01), ("Izz", 0.0),
    ("k_f", 0.0), ("k_f", -5.84e-6), ("internal_step", 0.0), ("internal_step", -1e-3),
    ("internal_step", 0.2), ("tau_motor", 0.0), ("w_min", -1.0),
])
def test_out_of_range_parameters_are_rejected(case, name, value):
    fmu = make(case)
    text = expect_error(fmu, lambda: fmu.set(**{name: value}), f"{name} = {rust_repr(value)}")
    assert "minimum" in text or "maximum" in text
    still_works(fmu)
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_non_finite_values_on_every_real_input_and_parameter_are_rejected(case):
    fmu = make(case)
    names = [v.name for v in fmu.md.modelVariables
             if v.type in ("Real", "Float64") and v.causality in ("input", "parameter")]
    assert len(names) > 30
    for name in names:
        for bad in (math.nan, math.inf, -math.inf):
            expect_error(fmu, lambda: fmu.set(**{name: bad}), name, "not a finite number")
    still_works(fmu)
    for name in [v.name for v in fmu.md.modelVariables if v.causality == "input"]:
        expect_error(fmu, lambda: fmu.set(**{name: math.nan}), name)  # after init too
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_w_max_not_above_w_min_is_rejected_at_initialization_and_can_be_fixed(case):
    fmu = make(case)
    fmu.set(w_min=500.0, w_max=400.0)
    fmu.enter_initialization()
    expect_error(fmu, fmu.fmu.exitInitializationMode, "w_max", "400", "w_min")
    fmu.set(w_max=1100.0)  # still in initialization mode: fix it and go on
    fmu.fmu.exitInitializationMode()
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_do_step_rejections(version):
    fmu = Fmu(version, "CoSimulation")
    expect_error(fmu, lambda: fmu.step(0.0, 0.01), "illegal call sequence")  # before initialization
    fmu.initialize()
    expect_error(fmu, lambda: fmu.step(0.0, 0.0), "communicationStepSize", "positive")
    expect_error(fmu, lambda: fmu.step(0.0, -0.01), "communicationStepSize = -0.01")
    expect_error(fmu, lambda: fmu.step(0.0, math.nan), "not finite")
    expect_error(fmu, lambda: fmu.step(0.0, 1e6), "internal steps", "limit")
    for n in range(10):
        fmu.step(n * 0.01, 0.01)
    expect_error(fmu, lambda: fmu.step(0.05, 0.01), "backwards")
    expect_error(fmu, lambda: fmu.step(0.2, 0.01), "skips ahead")
    expect_error(fmu, lambda: fmu.set(x=1.0), "x", "cannot be set", "StepMode")
    expect_error(fmu, lambda: fmu.set(mass=2.0), "mass", "cannot be set")
    fmu.step(0.1, 0.01)  # the next legal call works
    assert fmu.get("time") == [pytest.approx(0.11)]
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_stop_time_bounds_the_steps(version):
    fmu = Fmu(version, "CoSimulation")
    fmu.initialize(stop=0.05)
    expect_error(fmu, lambda: fmu.step(0.0, 0.1), "stop time")
    fmu.step(0.0, 0.05)
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_model_exchange_time_may_not_go_backwards(version):
    fmu = Fmu(version, "ModelExchange")
    fmu.initialize()
    fmu.fmu.setTime(0.5)
    fmu.fmu.completedIntegratorStep()
    expect_error(fmu, lambda: fmu.fmu.setTime(0.2), "backwards")
    expect_error(fmu, lambda: fmu.fmu.setTime(math.inf), "not a finite")
    bad = [0.0] * fmu.nx
    bad[3] = math.nan
    expect_error(fmu, lambda: fmu.set_states(bad), "vx", "not a finite")
    fmu.fmu.setTime(0.6)
    assert all(math.isfinite(v) for v in fmu.derivatives())
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_unknown_references_wrong_types_and_wrong_modes(case):
    fmu = make(case)
    getter = fmu.fmu.getReal if fmu.version == "fmi2" else fmu.fmu.getFloat64
    if fmu.version == "fmi3":  # FMI 3 reads start values before initialization; FMI 2 does not
        expect_error(fmu, lambda: getter([9999]), "unknown value reference 9999")
        assert getter([fmu.vr["z"]]) == [1.5]
    expect_error(fmu, lambda: fmu.fmu.setBoolean([fmu.vr["mass"]], [True]), "mass", "not Boolean")
    expect_error(fmu, lambda: fmu.fmu.exitInitializationMode(), "illegal call sequence")
    if fmu.version == "fmi2":
        expect_error(fmu, lambda: getter([fmu.vr["x"]]), "illegal call sequence")  # FMI 2: no get before init
    fmu.initialize()
    expect_error(fmu, lambda: getter([fmu.vr["x"], 100000]), "unknown value reference 100000")
    expect_error(fmu, lambda: fmu.fmu.enterInitializationMode() if fmu.version == "fmi2"
                 else fmu.fmu.enterInitializationMode(startTime=0.0), "illegal call sequence")
    expect_error(fmu, lambda: fmu.directional(["der(vx)"], ["roll"], [1.0]), "roll", "not a known")
    fmu.fmu.terminate()
    expect_error(fmu, lambda: fmu.fmu.terminate(), "illegal call sequence")
    assert all(math.isfinite(v) for v in getter([fmu.vr["z"]]))
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_reset_returns_to_start_values(version):
    fmu = Fmu(version, "CoSimulation")
    fmu.initialize(vx=2.0)
    for n in range(10):
        fmu.step(n * 0.01, 0.01)
    fmu.fmu.reset()
    fmu.initialize()
    assert fmu.get("x", "vx") == [0.0, 0.0]
    fmu.free()


def test_scheduled_execution_is_refused_with_a_logged_reason():
    from fmpy.fmi3 import FMU3ScheduledExecution
    from quadfmu import fmu_path
    from harness import read_model_description, unzipped

    md = read_model_description(str(fmu_path("Quadrotor", "fmi3")))
    messages = []
    fmu = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=unzipped(fmu_path("Quadrotor", "fmi3")),
                                 modelIdentifier="Quadrotor", instanceName="se")
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(loggingOn=True, logMessage=lambda env, status, cat, msg: messages.append(msg.decode()))
    assert any("Scheduled Execution" in m for m in messages)
    fmu.freeLibrary()


@pytest.mark.parametrize("case", CASES)
def test_resources_are_located_from_the_importers_uri_or_path(case):
    fmu = make(case)
    located = [m for (_, cat, m) in fmu.messages if m.startswith("resources at ")]
    assert located, fmu.messages
    import pathlib

    folder = pathlib.Path(located[0].removeprefix("resources at "))
    assert (folder / "airframes" / "crazyflie2.json").is_file()
    fmu.free()


@pytest.mark.parametrize("case", CASES)
def test_debug_logging_categories(case):
    fmu = make(case)
    expect_error(fmu, lambda: fmu.fmu.setDebugLogging(True, ["logNoSuchThing"]), "logNoSuchThing", "logEvents")
    fmu.fmu.setDebugLogging(False, [])
    quiet = len(fmu.messages)
    fmu.initialize()
    assert len(fmu.messages) == quiet, "debug categories are off"
    expect_error(fmu, lambda: fmu.set(mass=-1.0), "mass")  # errors are still reported
    fmu.fmu.setDebugLogging(True, ["logEvents"])
    fmu.fmu.terminate()
    events = [m for (_, cat, m) in fmu.messages[quiet:] if cat == "logEvents"]
    assert any("Terminated" in m for m in events), events
    fmu.free()


@pytest.mark.parametrize("version", VERSIONS)
def test_format_directives_in_names_are_printed_not_interpreted(version):
    fmu = Fmu(version, "CoSimulation", name="%s%n%s%x%p")
    expect_error(fmu, lambda: fmu.set(mass=math.inf), "mass")
    assert fmu.md.guid
    fmu.free()
