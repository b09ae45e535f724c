"""The shared library exports exactly the functions of the two standards: `nm -D` lists only
fmi2*/fmi3* symbols, and every function FMI 2.0 (fmi2Functions.h) and FMI 3.0
(fmi3FunctionTypes.h) names is there, in both FMUs' binaries. Every binary of every FMU needs
no glibc above 2.17 (manylinux2014) and no GLIBC_PRIVATE symbol."""

import io
import re
import subprocess
import zipfile

import pytest

from conftest import VERSIONS
from quadfmu import fmu_path
from harness import DIST, ROOT

GLIBC_BASELINE = (2, 17)

FMI2_FUNCTIONS = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2EnterEventMode", "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep", "fmi2SetTime",
    "fmi2SetContinuousStates", "fmi2GetDerivatives", "fmi2GetEventIndicators",
    "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
]

FMI3_FUNCTIONS = [
    "fmi3GetVersion",
    "fmi3ActivateModelPartition", "fmi3CompletedIntegratorStep", "fmi3DeserializeFMUState",
    "fmi3DoStep", "fmi3EnterConfigurationMode", "fmi3EnterContinuousTimeMode", "fmi3EnterEventMode",
    "fmi3EnterInitializationMode", "fmi3EnterStepMode", "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode", "fmi3ExitInitializationMode", "fmi3FreeFMUState",
    "fmi3FreeInstance", "fmi3GetAdjointDerivative", "fmi3GetBinary", "fmi3GetBoolean",
    "fmi3GetClock", "fmi3GetContinuousStateDerivatives", "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative", "fmi3GetEventIndicators", "fmi3GetFMUState", "fmi3GetFloat32",
    "fmi3GetFloat64", "fmi3GetInt16", "fmi3GetInt32", "fmi3GetInt64", "fmi3GetInt8",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies", "fmi3GetOutputDerivatives", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3GetString", "fmi3GetUInt16", "fmi3GetUInt32", "fmi3GetUInt64",
    "fmi3GetUInt8", "fmi3GetVariableDependencies", "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange", "fmi3InstantiateScheduledExecution", "fmi3Reset",
    "fmi3SerializeFMUState", "fmi3SerializedFMUStateSize", "fmi3SetBinary", "fmi3SetBoolean",
    "fmi3SetClock", "fmi3SetContinuousStates", "fmi3SetDebugLogging", "fmi3SetFMUState",
    "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt16", "fmi3SetInt32", "fmi3SetInt64",
    "fmi3SetInt8", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction", "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction", "fmi3SetString", "fmi3SetTime", "fmi3SetUInt16", "fmi3SetUInt32",
    "fmi3SetUInt64", "fmi3SetUInt8", "fmi3Terminate", "fmi3UpdateDiscreteStates",
]


def exported(version, tmp_path):
    platform = "linux64" if version == "fmi2" else "x86_64-linux"
    with zipfile.ZipFile(fmu_path("Quadrotor", version)) as z:
        library = tmp_path / "Quadrotor.so"
        library.write_bytes(z.read(f"binaries/{platform}/Quadrotor.so"))
    out = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True, capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


@pytest.mark.parametrize("version", VERSIONS)
def test_only_fmi_symbols_and_all_of_them(version, tmp_path):
    symbols = exported(version, tmp_path)
    assert {s for s in symbols if not s.startswith(("fmi2", "fmi3"))} == set()
    assert set(FMI2_FUNCTIONS) <= symbols
    assert set(FMI3_FUNCTIONS) <= symbols
    assert symbols == set(FMI2_FUNCTIONS) | set(FMI3_FUNCTIONS)
    assert len(FMI2_FUNCTIONS) == 44 and len(FMI3_FUNCTIONS) == 75


def glibc_versions(library):
    """The GLIBC_* versions the library's dynamic symbols (`objdump -T`) and its version
    references (`objdump -p`) name: a set of tuples, and "PRIVATE" for GLIBC_PRIVATE."""
    found = set()
    for flag in ("-T", "-p"):
        out = subprocess.run(["objdump", flag, str(library)], check=True, capture_output=True, text=True).stdout
        for match in re.finditer(r"GLIBC_(PRIVATE|\d+(?:\.\d+)+)", out):
            tag = match.group(1)
            found.add(tag if tag == "PRIVATE" else tuple(int(part) for part in tag.split(".")))
    return found


# fmpy's container runtime, inside the container FMU that `python -m quadfmu.cli.container` writes to
# dist/fmi3: fmpy's build, not ours (fmpy 0.3.32's needs GLIBC_2.34); its nested FMUs are ours
FMPY_RUNTIME = ("PersonFollowingContainer.fmu", "binaries/x86_64-linux/container_fmu.so")


def elf_files(archive, label):
    """(label, entry name, bytes) of every ELF file in a zip, and in every .fmu nested in it."""
    with zipfile.ZipFile(archive) as z:
        for name in z.namelist():
            data = z.read(name)
            if data.startswith(b"\x7fELF"):
                yield label, name, data
            elif name.endswith(".fmu"):
                yield from elf_files(io.BytesIO(data), f"{label}:{name}")


@pytest.mark.parametrize("version", VERSIONS)
def test_every_binary_needs_glibc_2_17_at_most(version, tmp_path):
    fmus = sorted((DIST / version).glob("*.fmu"))
    ours = {path.stem for path in (ROOT / "modelDescription" / version).glob("*.xml")}
    assert ours and ours <= {fmu.stem for fmu in fmus}
    platform = "linux64" if version == "fmi2" else "x86_64-linux"
    checked = set()
    for fmu in fmus:
        for index, (label, name, data) in enumerate(elf_files(fmu, f"{version}/{fmu.name}")):
            library = tmp_path / f"{index}.so"
            library.write_bytes(data)
            found = glibc_versions(library)
            numbered = sorted(tag for tag in found if tag != "PRIVATE")
            # a library built for Linux always names some glibc version (memcpy, malloc, ...)
            assert numbered, f"{label}:{name}: objdump found no GLIBC_ version"
            highest = ".".join(map(str, numbered[-1]))
            print(f"{label}:{name}: highest GLIBC_{highest}")
            if (fmu.name, name) == FMPY_RUNTIME:
                continue
            assert "PRIVATE" not in found, f"{label}:{name} needs GLIBC_PRIVATE"
            assert numbered[-1] <= GLIBC_BASELINE, f"{label}:{name} needs GLIBC_{highest} (> 2.17)"
            checked.add((label, name))
    for identifier in ours:
        assert (f"{version}/{identifier}.fmu", f"binaries/{platform}/{identifier}.so") in checked
