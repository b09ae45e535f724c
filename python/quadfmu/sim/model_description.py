"""The checked-in `modelDescription/<version>/<Model>.xml` files (fmu-build writes them from the
variable tables; `tests/model_description.rs` fails when they drift): what the Python analysis
needs to know about an FMU's variables without naming them by hand."""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET

from quadfmu import ROOT


@functools.cache
def root(model: str, version: str = "fmi3") -> ET.Element:
    """The parsed modelDescription.xml of `model` (a modelIdentifier)."""
    return ET.parse(ROOT / "modelDescription" / version / f"{model}.xml").getroot()


def states(model: str) -> list[str]:
    """The continuous states of `model`, in the order of its state vector (the order of the
    `<ContinuousStateDerivative>` elements, FMI 3)."""
    description = root(model)
    by_reference = {v.get("valueReference"): v for v in description.find("ModelVariables")}
    derivatives = description.find("ModelStructure").findall("ContinuousStateDerivative")
    return [by_reference[by_reference[d.get("valueReference")].get("derivative")].get("name") for d in derivatives]
