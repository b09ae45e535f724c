"""Every FMU that fmu-build packs, read from dist/manifest.json (one entry per model of the Rust
registry, src/fmus/mod.rs), for each FMI version and each interface it declares:

- the manifest lists every registered model, and each .fmu exists and says what the manifest says;
- fmpy's validation reports no problem;
- the default experiment simulates through the interface, with fmpy and with fmi-sim (rust-fmi's
  simulator, the second importer: harness.importable);
- the bad-input cases every FMU must pass (the machinery is corpus.py; the cases about one FMU's
  own inputs, states and scenes are test_bad_input_corpus.py).

Nothing here names a model: a new FMU is covered by its registry row.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
from ctypes import c_bool, c_int, c_uint32

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from corpus import ERROR, NO_LOG, OK, Case, call, do_step, real_names, reals, run, set_real, vrs
from harness import ROOT, Fmu, fmi_sim, importable, manifest

ENTRIES = manifest()
PAIRS = [(e, v) for e in ENTRIES for v in e.versions]
CASES = [(e, v, i) for e, v in PAIRS for i in e.interfaces[v]]
PAIR_IDS = [f"{e.identifier}-{v}" for e, v in PAIRS]
CASE_IDS = [f"{e.identifier}-{v}-{i}" for e, v, i in CASES]
FMI_SIM_INTERFACE = {"ModelExchange": "model-exchange", "CoSimulation": "co-simulation"}


def described(version: str) -> list[str]:
    """The models with a checked-in modelDescription (tests/model_description.rs fails unless every
    model of the registry has one that equals what its table generates)."""
    return sorted(p.stem for p in (ROOT / "modelDescription" / version).glob("*.xml"))


def test_the_manifest_lists_every_registered_model():
    listed = [e.identifier for e in ENTRIES]
    assert listed and len(set(listed)) == len(listed), listed
    for version in ("fmi2", "fmi3"):
        assert sorted(listed) == described(version), (
            "dist/manifest.json is stale or misses a model: run cargo run --release -p fmu-build")
    assert all(e.versions == ["fmi2", "fmi3"] for e in ENTRIES)


@pytest.mark.parametrize("entry, version", PAIRS, ids=PAIR_IDS)
def test_the_fmu_is_built_and_says_what_the_manifest_says(entry, version):
    path = entry.paths[version]
    assert path.is_file(), f"{path} is missing: run cargo run --release -p fmu-build"
    packed = zipfile.ZipFile(path).read("modelDescription.xml").decode()
    checked_in = (ROOT / "modelDescription" / version / f"{entry.identifier}.xml").read_text()
    assert packed == checked_in, f"{path} is stale: run cargo run --release -p fmu-build"
    root = ET.fromstring(packed)
    fmi2 = version == "fmi2"
    assert root.get("guid" if fmi2 else "instantiationToken") == entry.token
    declared = tuple(tag for tag in ("ModelExchange", "CoSimulation") if root.find(tag) is not None)
    assert declared == entry.interfaces[version] and "CoSimulation" in declared
    flag = "providesDirectionalDerivative" if fmi2 else "providesDirectionalDerivatives"
    assert {root.find(tag).get(flag) for tag in declared} == {"true" if entry.differentiable else "false"}
    structure = root.find("ModelStructure")
    if fmi2:
        derivatives = structure.find("Derivatives")
        states = 0 if derivatives is None else len(derivatives)
        indicators = int(root.get("numberOfEventIndicators"))
    else:
        states = len(structure.findall("ContinuousStateDerivative"))
        indicators = len(structure.findall("EventIndicator"))
    assert states == entry.continuous_states == len(entry.states)
    assert indicators == entry.event_indicators
    variables = root.find("ModelVariables")
    for causality, names in (("input", entry.inputs), ("output", entry.outputs), ("parameter", entry.parameters)):
        assert tuple(v.get("name") for v in variables if v.get("causality") == causality) == names, causality


@pytest.mark.parametrize("entry, version", PAIRS, ids=PAIR_IDS)
def test_fmpy_validate_reports_no_problems(entry, version):
    assert validate_fmu(str(entry.paths[version])) == []


def real_outputs(md) -> list[str]:
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]


@pytest.mark.parametrize("entry, version, interface", CASES, ids=CASE_IDS)
def test_fmpy_simulates_the_default_experiment(entry, version, interface):
    path = str(entry.paths[version])
    md = read_model_description(path)
    outputs = real_outputs(md)
    assert outputs
    result = simulate_fmu(path, fmi_type=interface, output=outputs)  # start, stop and step from the XML
    assert result["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert len(result) > 100
    for name in outputs:
        assert np.all(np.isfinite(result[name])), name


@pytest.mark.parametrize("entry, version, interface", CASES, ids=CASE_IDS)
def test_fmi_sim_simulates_the_default_experiment(entry, version, interface, tmp_path):
    rows = fmi_sim(importable(version, entry.identifier, tmp_path), FMI_SIM_INTERFACE[interface],
                   tmp_path / "out.csv", "--step", "0.01")
    assert len(rows) > 100
    stop = float(rows[-1]["time"])
    assert stop > 5.0
    for row in rows:
        for name, text in row.items():
            if text not in ("true", "false"):
                assert math.isfinite(float(text)), (name, row["time"])


# -- the bad-input cases every FMU passes ------------------------------------------------------

def every_non_finite(fmu: Fmu):
    """NaN, +Inf and -Inf on every Real input and parameter: each one Error; the worst status."""
    statuses = [set_real(fmu, n, bad) for n in real_names(fmu) for bad in (math.nan, math.inf, -math.inf)]
    return min(statuses) if all(s == ERROR for s in statuses) else OK


def every_huge(fmu: Fmu):
    """1e300 on every bounded Real parameter: each one Error (above its maximum)."""
    names = [v.name for v in fmu.md.modelVariables if v.type in ("Real", "Float64") and v.causality == "parameter"
             and v.max is not None and float(v.max) < 1e300]
    assert names
    statuses = [set_real(fmu, n, 1e300) for n in names]
    return ERROR if all(s == ERROR for s in statuses) else OK


def fixed_parameters(md) -> list[tuple[str, float]]:
    return [(v.name, float(v.start)) for v in md.modelVariables if v.causality == "parameter"
            and v.variability == "fixed" and v.type in ("Real", "Float64") and v.start is not None]


def every_fixed_parameter(fmu: Fmu):
    """Every fixed Real parameter set to its own start value after initialization: each one Error
    (the value is legal, the time is not), each logged message naming that parameter."""
    for name, start in fixed_parameters(fmu.md):
        before = len(fmu.errors())
        if set_real(fmu, name, start) != ERROR:
            return OK
        logged = " | ".join(fmu.errors()[before:])
        assert name in logged, (name, logged)
    return ERROR


def get_null_references(f: Fmu):
    if f.version == "fmi2":
        return call(f.fmu.fmi2GetReal, f.fmu.component, None, 1, reals(1))
    return call(f.fmu.fmi3GetFloat64, f.fmu.component, None, 1, reals(1), 1)


def set_null_values(f: Fmu):
    if f.version == "fmi2":
        return call(f.fmu.fmi2SetReal, f.fmu.component, vrs(f, "time"), 1, None)
    return call(f.fmu.fmi3SetFloat64, f.fmu.component, vrs(f, "time"), 1, None, 1)


def get_unknown_reference(f: Fmu):
    if f.version == "fmi2":
        return call(f.fmu.fmi2GetReal, f.fmu.component, (c_uint32 * 1)(987654), 1, reals(1))
    return call(f.fmu.fmi3GetFloat64, f.fmu.component, (c_uint32 * 1)(987654), 1, reals(1), 1)


def set_boolean_on_a_real(f: Fmu):
    if f.version == "fmi2":
        return call(f.fmu.fmi2SetBoolean, f.fmu.component, vrs(f, real_names(f)[0]), 1, (c_int * 1)(1))
    return call(f.fmu.fmi3SetBoolean, f.fmu.component, vrs(f, real_names(f)[0]), 1, (c_bool * 1)(True), 1)


def _corpus() -> list[Case]:
    cases: list[Case] = []
    for entry, version, interface in CASES:
        model = entry.identifier
        label = f"{model} {version} {interface}"

        def add(what, phase, action, words, **kw):
            cases.append(Case(f"{label}: {what}", model, version, interface, phase, action, kw.pop("status", ERROR),
                              words, **kw))

        # NULL arrays with a count > 0, unknown value references, wrong types
        add("get with NULL value references", "initialized", get_null_references, ("NULL",))
        add("set with NULL values", "instantiated", set_null_values, ("NULL",))
        add("unknown value reference", "initialized", get_unknown_reference, ("987654",))
        add("Boolean set on a Real", "instantiated", set_boolean_on_a_real, ("not Boolean",))
        # non-finite and huge values on every input and parameter; fixed parameters after initialization
        add("NaN/Inf on every Real input and parameter", "instantiated", every_non_finite, ("not a finite number",))
        add("1e300 on every bounded parameter", "instantiated", every_huge, ("maximum",))
        path = entry.paths[version]  # (a missing one fails test_the_fmu_is_built_and_says_what_the_manifest_says)
        if path.is_file() and fixed_parameters(read_model_description(str(path))):
            add("every fixed parameter set after initialization", "initialized", every_fixed_parameter,
                ("cannot be set",))
        if interface != "CoSimulation":
            continue
        # steps
        add("doStep on a NULL instance", "initialized", lambda f: do_step(f, 0.0, 0.01, component=None), NO_LOG)
        add("doStep with a negative step", "initialized", lambda f: do_step(f, 0.0, -0.01),
            ("communicationStepSize = -0.01",))
        add("doStep with a zero step", "initialized", lambda f: do_step(f, 0.0, 0.0), ("must be positive",))
        add("doStep with a huge step", "initialized", lambda f: do_step(f, 0.0, 1e9), ("limit",))
        add("doStep going back in time", "initialized", lambda f: (do_step(f, 0.0, 0.02), do_step(f, 0.0, 0.02))[1],
            ("goes backwards",))
        add("doStep before initialization", "instantiated", lambda f: do_step(f, 0.0, 0.01),
            ("illegal call sequence",))
        add("doStep after terminate", "initialized", lambda f: (call(f.fmu.terminate), do_step(f, 0.0, 0.01))[1],
            ("illegal call sequence",), usable=False)
    return cases


CORPUS = _corpus()


def test_the_corpus_covers_every_interface_of_every_fmu():
    covered = {(c.model, c.version, c.interface) for c in CORPUS}
    assert covered == {(e.identifier, v, i) for e, v, i in CASES}
    steps = {(c.model, c.version) for c in CORPUS if "doStep" in c.name}
    assert steps == {(e.identifier, v) for e, v in PAIRS}, "every FMU has Co-Simulation"


@pytest.mark.parametrize("case", CORPUS, ids=[c.name for c in CORPUS])
def test_bad_input(case: Case):
    run(case)

