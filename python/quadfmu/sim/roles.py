"""Which wiring unit plays which part of a follow loop, found from the connections by the
shared port names, never by model name: the controller is the unit that drives a plant's
`rotor_speed_cmd_1`, the plant the unit it drives, the person and the sensors the units wired
into the controller's `person_x` and `d_min`. A controller FMU with another law inside but the
same ports takes the same part with no Python edit."""

from __future__ import annotations

from dataclasses import dataclass

from quadfmu.sim.wiring import WIRING_FILE, Unit, Wiring, WiringError, load

ROTOR_COMMAND = "rotor_speed_cmd_1"  # the controller -> plant port that defines a loop
PERSON_PORT = "person_x"
SENSOR_PORT = "d_min"


@dataclass(frozen=True)
class Loop:
    """The units of one drone's loop (wiring units: instance name and model)."""

    plant: Unit
    controller: Unit
    person: Unit | None
    sensors: Unit | None


def loops(wiring: Wiring) -> list[Loop]:
    """Every loop of `wiring`, in the order of its plants."""
    def source_into(target: str, port: str) -> Unit | None:
        return next((wiring.unit(c.source) for c in wiring.into(target) if c.input == port), None)

    found = []
    for unit in wiring.units:
        controller = source_into(unit.name, ROTOR_COMMAND)
        if controller is not None:
            found.append(Loop(unit, controller, source_into(controller.name, PERSON_PORT),
                              source_into(controller.name, SENSOR_PORT)))
    return found


def loop(wiring: Wiring | None = None) -> Loop:
    """The one loop of a single-drone wiring (the default wiring unless told)."""
    wiring = wiring or load(WIRING_FILE)
    found = loops(wiring)
    if len(found) != 1:
        raise WiringError(f"expected one controller driving one plant's {ROTOR_COMMAND}, found {len(found)}")
    return found[0]


def prefixes(part_of: Loop | None = None) -> tuple[str, str, str, str]:
    """The column prefixes "<instance>." of the plant, the controller, the person and the
    sensors in a run the master recorded (`quadfmu.sim.cosim`) of `part_of` (the default
    wiring's loop unless told)."""
    found = part_of or loop()
    return tuple(f"{u.name}." if u is not None else "" for u in (found.plant, found.controller, found.person, found.sensors))
