"""What the command lines share: help that shows every default, the scenario options (--scene,
--set, --start), the output folder rule, and one-line errors instead of tracebacks."""

from __future__ import annotations

import argparse
import functools
import pathlib
import sys
import time

from quadfmu import ROOT
from quadfmu.sim.parameters import ParameterError, parse_settings
from quadfmu.sim.scenario import COMPONENTS, METRIC_PARAMETERS, METRICS, Scenario, settable
from quadfmu.sim.scene_check import SceneError
from quadfmu.sim.scenes import bundled


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """The module docstring as written, and "(default: ...)" after every option that has one."""

    def _get_help_string(self, action):
        text = action.help or ""
        if action.default not in (None, False, [], argparse.SUPPRESS) and "%(default)" not in text:
            text += " (default: %(default)s)"
        return text


class OutputExists(ValueError):
    pass


def parser(doc: str, prog: str | None) -> argparse.ArgumentParser:
    return argparse.ArgumentParser(prog=prog, description=doc, formatter_class=HelpFormatter)


def add_set_option(p: argparse.ArgumentParser, components: str, example: str) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help=f"an FMU parameter's start value (repeatable): any parameter of {components}; "
                        "booleans true/false, numbers in the parameter's unit (docs/fmus/<Model>.md lists "
                        f"them with their defaults), e.g. {example}")


def add_scenario_options(p: argparse.ArgumentParser, default_scene: str = "forest-sparse") -> None:
    p.add_argument("--scene", default=default_scene,
                   help=f"a bundled scene ({', '.join(bundled())}) or the path of a scene JSON file (docs/scene-format.md)")
    add_set_option(p, f"{', '.join(COMPONENTS[:-1])} (qualify a name that several have, e.g. "
                      f"FollowController.body_radius=0.4), and {METRICS}'s {' and '.join(METRIC_PARAMETERS)} "
                      "for the metrics", "--set follow_dist=2.0 --set altitude=3")
    p.add_argument("--start", default=None, metavar="X,Y,Z[,YAW]",
                   help="the drone's start [m, m, m, rad]; default: the scenario's setpoint, follow_dist behind the "
                        "person's start along the scene's drone.yaw, at altitude")


def parse_start(text: str | None) -> tuple[float, ...] | None:
    if text is None:
        return None
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) not in (3, 4):
        raise ParameterError(f"--start {text!r}: write X,Y,Z or X,Y,Z,YAW (m, rad), e.g. --start -16,0,2")
    return values


def scenario(args: argparse.Namespace) -> Scenario:
    """The Scenario the options describe, checked: the scene, every setting, the start."""
    s = Scenario(args.scene, parse_settings(args.set, settable()), parse_start(args.start))
    s.drone_start()  # loads and checks the scene, and that the start lies inside it
    return s


def output_folder(out: str | None, scene_name: str, force: bool) -> pathlib.Path:
    """--out, refused when it holds files unless --force; by default results/<scene>-<time>."""
    if out is None:
        folder = ROOT / "results" / f"{scene_name}-{time.strftime('%Y%m%d-%H%M%S')}"
    else:
        folder = pathlib.Path(out)
        if folder.is_dir() and any(folder.iterdir()) and not force:
            raise OutputExists(f"{folder} exists and is not empty: choose another --out, or add --force to overwrite")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def one_line_errors(main):
    """Runs `main`; a scene, parameter or output error is one line on stderr and exit code 2."""
    @functools.wraps(main)
    def wrapped(argv=None) -> int:
        try:
            return main(argv)
        except (SceneError, ParameterError, OutputExists) as error:
            spec = main.__globals__.get("__spec__")
            name = spec.name if spec is not None else main.__module__
            print(f"{name}: error: {error}", file=sys.stderr)
            return 2
    return wrapped


def report_main(argv, doc: str, seconds: float, out_name: str, produce) -> int:
    """The command line of a timing report (`peers`, `floor`): --seconds of simulated time,
    --out for the markdown `produce(seconds)` returns, which is also printed."""
    p = parser(doc, None)
    p.add_argument("--seconds", type=float, default=seconds, help="simulated time per run [s]")
    p.add_argument("--out", type=pathlib.Path, default=ROOT / "results" / out_name, help="the markdown file to write")
    args = p.parse_args(argv)
    text = produce(args.seconds)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)
    return 0
