"""Setting FMU variables of any type by name through fmpy, for FMI 2 and FMI 3 alike."""

from __future__ import annotations


def set_values(fmu, variables: dict, fmi3: bool, values: dict) -> None:
    """Sets each `values` entry (name -> value) on `fmu`, typed by its model variable."""
    for name, value in values.items():
        vr = [variables[name].valueReference]
        kind = variables[name].type
        if kind == "String":
            fmu.setString(vr, [value])
        elif kind == "Boolean":
            fmu.setBoolean(vr, [bool(value)])
        elif kind in ("Integer", "Int32"):
            (fmu.setInt32 if fmi3 else fmu.setInteger)(vr, [int(value)])
        else:
            (fmu.setFloat64 if fmi3 else fmu.setReal)(vr, [float(value)])
