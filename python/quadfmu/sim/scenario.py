"""The scenario: a scene, the FMU parameter values that differ from the modelDescription
defaults, and the drone's start pose. It is the one source that the co-simulation, the metrics,
the figures, the SSP package and the container read the follow distance, the altitude, the
drone's radius and the thresholds from.

The drone starts at the scenario's setpoint: `follow_dist` behind the person's start along the
scene's start heading (`drone.yaw`), `lateral_offset` to the left, `altitude` above the floor
(`bounds.min[2]`). At the defaults (1.2 m, 0 m, 1.5 m) that is the bundled scenes' `drone.start`.
The metric parameters `drone_radius` and `clearance_threshold` are PersonFollowing's (the FMU
that computes the same metrics), also for the four-FMU co-simulation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from quadfmu.sim.parameters import ParameterError, parameters
from quadfmu.sim.scenes import fmu_scene, scene_data

FMUS = ["PersonTarget", "ProximitySensors", "FollowController", "Quadrotor"]
METRICS = "PersonFollowing"  # the component whose drone_radius and clearance_threshold the metrics use
METRIC_PARAMETERS = ("drone_radius", "clearance_threshold")
COMPONENTS = FMUS + [METRICS]
_LEGACY_KEYS = {"person": "PersonTarget", "sensors": "ProximitySensors", "controller": "FollowController"}


def setpoint_start(scene: dict, follow_dist: float, altitude: float, lateral_offset: float = 0.0,
                   person_start=None) -> tuple[float, float, float, float]:
    """x, y, z [m] and yaw [rad] of the setpoint behind the person's start (module docstring)."""
    yaw = float(scene["drone"]["yaw"])
    px, py = person_start if person_start is not None else scene["person"]["start"]
    c, s = math.cos(yaw), math.sin(yaw)
    return (px - follow_dist * c - lateral_offset * s, py - follow_dist * s + lateral_offset * c,
            scene["bounds"]["min"][2] + altitude, yaw)


def settable() -> dict[str, dict]:
    """What --set may name in a four-FMU run: every parameter of the four FMUs, and
    PersonFollowing's two metric parameters."""
    tables = {fmu: parameters(fmu) for fmu in FMUS}
    tables[METRICS] = {n: parameters(METRICS)[n] for n in METRIC_PARAMETERS}
    return tables


@dataclass
class Scenario:
    scene: str = "forest-sparse"  # a bundled name or a path
    settings: dict[str, dict] = field(default_factory=dict)  # component -> {parameter: value}
    start: tuple[float, ...] | None = None  # the drone's x, y, z [m] (, yaw [rad]); None: the setpoint

    @classmethod
    def of(cls, scenario) -> Scenario:
        """A Scenario from itself or from the dict form {"scene", "person_seed", "person",
        "sensors", "controller", "start"} (the last three: start values of one FMU)."""
        if isinstance(scenario, Scenario):
            return scenario
        settings = {fmu: dict(scenario.get(key, {})) for key, fmu in _LEGACY_KEYS.items() if scenario.get(key)}
        if "person_seed" in scenario:
            settings.setdefault("PersonTarget", {})["seed"] = int(scenario["person_seed"])
        return cls(scenario["scene"], settings, scenario.get("start"))

    def data(self) -> dict:
        return scene_data(self.scene)

    def value(self, component: str, name: str):
        """The value a parameter takes in this scenario: set, or the modelDescription's start."""
        if name in self.settings.get(component, {}):
            return self.settings[component][name]
        if component == "PersonTarget" and name == "seed":
            return int(self.data()["person"]["seed"])
        return parameters(component)[name].start

    @property
    def follow_dist(self) -> float:
        return float(self.value("FollowController", "follow_dist"))

    @property
    def altitude(self) -> float:
        return float(self.value("FollowController", "altitude"))

    @property
    def drone_radius(self) -> float:
        return float(self.value(METRICS, "drone_radius"))

    @property
    def clearance_threshold(self) -> float:
        return float(self.value(METRICS, "clearance_threshold"))

    @property
    def rotor_limits(self) -> tuple[float, float]:
        """The controller's rotor speed command limits [rad/s] (saturation is a command at one)."""
        return float(self.value("FollowController", "w_min")), float(self.value("FollowController", "w_max"))

    def person_start(self) -> tuple[float, float]:
        if self.value("PersonTarget", "endpoints_from_scene"):
            return tuple(self.data()["person"]["start"])
        return float(self.value("PersonTarget", "start_x")), float(self.value("PersonTarget", "start_y"))

    def drone_start(self) -> tuple[float, float, float, float]:
        """x, y, z [m], yaw [rad]: --start, or the setpoint (module docstring)."""
        scene = self.data()
        if self.start is not None:
            x, y, z, *rest = self.start
            pose = (float(x), float(y), float(z), float(rest[0]) if rest else float(scene["drone"]["yaw"]))
        else:
            pose = setpoint_start(scene, self.follow_dist, self.altitude,
                                  float(self.value("FollowController", "lateral_offset")), self.person_start())
        low, high = scene["bounds"]["min"], scene["bounds"]["max"]
        if not all(low[a] <= pose[a] <= high[a] for a in range(3)):
            raise ParameterError(f"the drone's start ({pose[0]:g}, {pose[1]:g}, {pose[2]:g}) m is outside the scene's "
                                 f"bounds {low} to {high}")
        return pose

    def start_values(self) -> dict[str, dict]:
        """Start values per FMU of the closed loop (the four FMUs, and DepthSections for the
        fuzzy-sections loop)."""
        x, y, z, yaw = self.drone_start()
        scene = fmu_scene(self.scene)
        return {
            "PersonTarget": {"scene": scene, "seed": self.value("PersonTarget", "seed"), **self.settings.get("PersonTarget", {})},
            "Quadrotor": {"x": x, "y": y, "z": z, "qw": math.cos(yaw / 2), "qz": math.sin(yaw / 2),
                          **self.settings.get("Quadrotor", {})},
            "ProximitySensors": {"scene": scene, **self.settings.get("ProximitySensors", {})},
            "FollowController": dict(self.settings.get("FollowController", {})),
            # the fuzzy-sections loop's camera (wiring/person_following_fuzzy.json)
            "DepthSections": {"scene": scene, **self.settings.get("DepthSections", {})},
        }

    def changed(self) -> list[str]:
        """The settings as NAME=VALUE strings (booleans as true/false), for titles and banners."""
        def text(v):
            return ("true" if v else "false") if isinstance(v, bool) else f"{v:g}" if isinstance(v, float) else str(v)

        return [f"{n}={text(v)}" for c in COMPONENTS for n, v in self.settings.get(c, {}).items()]

    def label(self) -> str:
        """One line for titles: scene, follow distance and altitude, and every other setting."""
        rest = [s for s in self.changed() if not s.startswith(("follow_dist=", "altitude="))]
        return ", ".join([f"{scene_data(self.scene)['name']}: follow {self.follow_dist:g} m at {self.altitude:g} m", *rest])
