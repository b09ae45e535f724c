"""The plug-in promise of the tracking family, through fmpy's own SSP master: in the SSP package of
the tracked loop (wiring/person_following_tracked.json: FollowController guides, the Tracker flies the
Quadrotor), swapping the law is replacing the Tracker component's FMU inside the package and nothing
else, and every member then follows the person.

fmpy's master cannot set String parameters, so the package runs the FMUs' start scene
(forest-sparse), not the open field; the open-field bar (follow error RMS <= 0.10 m after a 3 s
transient) is applied there. tests/tracking_family.rs holds every member to it on the open scene
through the PersonFollowing FMU (`tracker`)."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

from harness import manifest
from quadfmu import ROOT, fmu_path
from quadfmu.sim import ssp

TRACKED = ROOT / "wiring" / "person_following_tracked.json"
MEMBERS = [e.identifier for e in manifest() if e.identifier.endswith("Tracker")]
STOP = 20.0


def swapped(package, member: str, out):
    """`package` with its Tracker FMU (resources/CascadeTracker.fmu) replaced by `member`'s, byte for
    byte everything else."""
    with zipfile.ZipFile(package) as source, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == "resources/CascadeTracker.fmu":
                data = fmu_path(member, "fmi2").read_bytes()
            target.writestr(item, data)
    return out


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    return ssp.build(tmp_path_factory.mktemp("tracked") / "tracked.ssp", wiring_file=TRACKED)


def test_the_family_is_in_the_manifest():
    assert {"CascadeTracker", "GeometricTracker", "HierarchicalTracker", "PassivityTracker"} <= set(MEMBERS)


@pytest.mark.parametrize("member", MEMBERS)
def test_swapping_the_trackers_fmu_alone_swaps_the_law(package, member, tmp_path):
    path = swapped(package, member, tmp_path / f"{member}.ssp")
    with zipfile.ZipFile(package) as a, zipfile.ZipFile(path) as b:
        assert a.namelist() == b.namelist()
        changed = [n for n in a.namelist() if a.read(n) != b.read(n)]
    assert changed == ([] if member == "CascadeTracker" else ["resources/CascadeTracker.fmu"])
    r = ssp.simulate(path, STOP, wiring_file=TRACKED)
    late = r["time"] >= 3.0
    distance = np.hypot(r["Quadrotor.x"] - r["PersonTarget.x"], r["Quadrotor.y"] - r["PersonTarget.y"])
    follow_dist = 1.2  # FollowController's default, which the package keeps
    rms = float(np.sqrt(np.mean((distance[late] - follow_dist) ** 2)))
    print(f"{member}: follow error RMS {rms:.4f} m over {STOP} s in fmpy's SSP master")
    assert rms <= 0.10, rms
