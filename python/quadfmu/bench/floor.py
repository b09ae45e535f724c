"""What our four FMUs add on top of fmpy: the master on the default scenario against the same loop
over trivial twin FMUs. Command line: `python -m quadfmu.cli.floor`.
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess
import tempfile
import time
import zipfile

import fmpy

from quadfmu import ROOT, fmu_path
from quadfmu.sim.cosim import CoSimulation
from quadfmu.sim.wiring import WIRING_FILE, load

SOURCE = ROOT / "benches" / "fmpy_floor" / "trivial.c"


def build_trivial(directory: pathlib.Path) -> pathlib.Path:
    """Compiles the trivial FMU's shared library."""
    headers = pathlib.Path(fmpy.__file__).parent / "c-code"
    library = directory / "trivial.so"
    sources = [str(SOURCE), str(SOURCE.with_name("stubs.c"))]
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-I", str(headers), "-o", str(library), *sources], check=True)
    return library


def twin(model: str, library: pathlib.Path, directory: pathlib.Path) -> pathlib.Path:
    """Our FMU of `model` (FMI 3) with its binary replaced by the trivial one."""
    source, target = fmu_path(model, "fmi3"), directory / f"{model}.fmu"
    binary = f"binaries/x86_64-linux/{model}.so"
    with zipfile.ZipFile(source) as zin, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zout:
        names = zin.namelist()
        if binary not in names:
            raise RuntimeError(f"{source} has no {binary}")
        for name in names:
            zout.writestr(name, library.read_bytes() if name == binary else zin.read(name))
    return target


#: The loops measured: the default one (FollowController flies the drone) and the tracked one
#: (FollowController guides, CascadeTracker flies: docs/tracking-family.md)
LOOPS = {"person_following": WIRING_FILE, "person_following_tracked": ROOT / "wiring" / "person_following_tracked.json"}


def time_run(seconds: float, fmus: dict | None = None, repeats: int = 3, wiring=WIRING_FILE) -> float:
    """The best wall time [s] of the master over `seconds` of the default scenario (recording
    every 5 steps, as the main job does) on `wiring`'s loop."""
    best = float("inf")
    for _ in range(repeats):
        sim = CoSimulation({"scene": "forest-sparse"}, fmus=fmus, wiring=wiring)
        started = time.perf_counter()
        sim.run(seconds, progress=False)
        best = min(best, time.perf_counter() - started)
        sim.close()
        shutil.rmtree(sim.directory, ignore_errors=True)
    return best


def measure(seconds: float, wiring=WIRING_FILE) -> dict:
    loop = load(wiring)
    with tempfile.TemporaryDirectory() as tmp:
        directory = pathlib.Path(tmp)
        library = build_trivial(directory)
        # a twin per unit (two units of one model share the model's twin)
        twins = {unit.name: twin(unit.model, library, directory) for unit in loop.units}
        floor = time_run(seconds, twins, wiring=wiring)
        ours = time_run(seconds, None, wiring=wiring)
    exchanges = round(seconds / loop.step)
    models = ", ".join(unit.model for unit in loop.units)
    return {"seconds": seconds, "exchanges": exchanges, "ours_s": ours, "floor_s": floor, "units": len(loop.units),
            "models": models, "loop": pathlib.Path(wiring).stem}


def markdown(r: dict) -> str:
    per = lambda wall: 1e6 * wall / r["exchanges"]  # noqa: E731
    added = r["ours_s"] - r["floor_s"]
    n = r["units"]
    return (
        f"`wiring/{r['loop']}.json` ({r['models']}), default scenario (forest-sparse), {r['seconds']:g} s simulated = "
        f"{r['exchanges']} exchanges of 2 ms, {n} FMI 3 FMUs through quadfmu.sim.cosim over fmpy (best of 3):\n\n"
        "| loop | wall [s] | per exchange [µs] | real-time factor |\n|---|---|---|---|\n"
        f"| our {n} FMUs | {r['ours_s']:.3f} | {per(r['ours_s']):.1f} | {r['seconds'] / r['ours_s']:.2f} |\n"
        f"| {n} trivial FMUs (fmpy's floor) | {r['floor_s']:.3f} | {per(r['floor_s']):.1f} | {r['seconds'] / r['floor_s']:.2f} |\n"
        f"| what our FMUs add | {added:.3f} | {per(added):.1f} | {100 * added / r['ours_s']:.1f} % of the run |\n"
    )


def report(seconds: float) -> str:
    """Both loops' tables."""
    return "\n".join(markdown(measure(seconds, wiring)) for wiring in LOOPS.values())
