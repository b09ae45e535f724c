"""quadfmu.cli.run and the other command lines as a user meets them: the scenario on the command line
(--set, --start) reaches the FMUs, the metrics and the start pose; errors are one line; --help
is whole; an output folder is never overwritten silently; logs get one line per 10 %."""

import importlib
import io

import numpy as np
import pytest

from quadfmu.cli import options, run
from quadfmu.report import metrics
from quadfmu.sim.progress import Progress


def metrics_file(path) -> dict[str, str]:
    lines = path.read_text().splitlines()[1:]  # the first line names the scenario
    return {line[:-10].strip(): line[-10:].strip() for line in lines}


def test_a_run_at_2_m_and_3_m_starts_at_its_setpoint_and_reports_its_own_errors(tmp_path, capsys):
    out = tmp_path / "far"
    assert run.main(["--scene", "open", "--set", "follow_dist=2.0", "--set", "altitude=3", "--stop", "14",
                     "--out", str(out), "--no-animation"]) == 0
    printed = capsys.readouterr().out
    assert printed.startswith("scenario open: follow 2 m at 3 m"), printed
    r = np.genfromtxt(out / "run.csv", delimiter=",", names=True)
    # the start: 2 m behind the person's start (-15, 0) along the scene's yaw 0, at 3 m
    header = (out / "run.csv").read_text().splitlines()[0].split(",")
    x0, z0 = (r[r.dtype.names[header.index(n)]][0] for n in ("Quadrotor.x", "Quadrotor.z"))
    assert (x0, z0) == (pytest.approx(-17.0, abs=1e-12), pytest.approx(3.0, abs=1e-12))
    m = metrics_file(out / "metrics.txt")
    # the open-field bar of test_closed_loop, now about the 2 m reference: a 1.2 m reference
    # would report about 0.8 m here
    assert float(m["follow error RMS [m]"]) <= 0.10 and float(m["follow error max [m]"]) <= 0.25, m
    assert float(m["altitude error max [m]"]) <= 0.05, m  # starting at 3 m: no climb
    assert float(m["rotor saturation time [s]"]) == 0.0 and m["collision"] == "false", m
    # the CSV names each clearance by its reference
    assert np.allclose(r["clearance_surface"], r["clearance_center"] - 0.35, atol=1e-12)


@pytest.mark.parametrize("argv, words", [
    (["--scene", "forest-spares"], ["did you mean forest-sparse?", "city, corridor, forest-dense, forest-sparse, open"]),
    (["--set", "body_radius=0.4"], ["ProximitySensors.body_radius or FollowController.body_radius"]),
    (["--set", "folow_dist=2"], ["did you mean follow_dist?"]),
    (["--set", "safety_filter=yes"], ["Boolean: give true or false"]),
    (["--set", "follow_dist=500"], ["outside its range [0, 100] m"]),
    (["--start", "100,0,1.5"], ["outside the scene's bounds"]),
    (["--start", "1,2"], ["write X,Y,Z or X,Y,Z,YAW"]),
])
def test_a_bad_option_is_one_line_on_stderr_and_exit_code_2(argv, words, capsys, tmp_path):
    assert run.main([*argv, "--out", str(tmp_path / "never")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("quadfmu.cli.run: error: "), err
    assert all(w in err for w in words), err
    assert not (tmp_path / "never").exists()  # checked before anything is written


def test_a_truncated_scene_file_is_named_in_one_line(tmp_path, capsys):
    path = tmp_path / "cut.json"
    path.write_text('{"name": "cut", "bounds": {"min": [0, 0')
    assert run.main(["--scene", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"quadfmu.cli.run: error: {path}:1: ") and "truncated" in err and err.count("\n") == 1, err


def test_an_output_folder_with_files_is_refused_without_force(tmp_path, capsys, monkeypatch):
    (tmp_path / "old.txt").write_text("keep")
    assert run.main(["--out", str(tmp_path)]) == 2
    assert "add --force" in capsys.readouterr().err and (tmp_path / "old.txt").read_text() == "keep"
    monkeypatch.setattr(options, "ROOT", tmp_path)
    folder = options.output_folder(None, "open", force=False)
    assert folder.parent == tmp_path / "results" and folder.name.startswith("open-") and folder.is_dir()


MODULES = ["run", "bench", "ssp", "container", "loops", "demo", "agreement", "docs", "peers", "floor", "trim",
           "freqcheck", "scene_plot"]


@pytest.mark.parametrize("name", MODULES)
def test_help_is_whole_and_every_option_explains_itself(name, capsys):
    module = importlib.import_module(f"quadfmu.cli.{name}")
    with pytest.raises(SystemExit) as done:
        module.main(["--help"])
    assert done.value.code == 0
    text = capsys.readouterr().out
    last = [line for line in module.__doc__.strip().splitlines() if line.strip()][-1].strip()
    assert last in text  # the whole docstring, not its first line cut mid-sentence
    lines = text.split("options:", 1)[1].splitlines()
    for i, line in enumerate(lines):
        if line.startswith("  -"):
            # the help follows the option on its line (after a gap) or on the next, indented
            same_line = "  " in line.strip()
            assert same_line or (i + 1 < len(lines) and lines[i + 1].startswith(" " * 20)), (name, line)


def test_help_shows_defaults_and_units():
    text = io.StringIO()
    p = options.parser(run.__doc__, "python -m quadfmu.cli.run")
    options.add_scenario_options(p)
    p.add_argument("--stop", type=float, default=36.0, help="simulated time [s]")
    p.print_help(text)
    help_text = " ".join(text.getvalue().split())
    assert "(default: forest-sparse)" in help_text and "simulated time [s] (default: 36.0)" in help_text
    assert "[m, m, m, rad]" in help_text


def test_booleans_print_as_true_or_false():
    text = metrics.table({"collision": True, "person arrived": False, "avoidance switches": 3, "min clearance [m]": 0.5})
    assert "true" in text and "false" in text and "1.0000" not in text and "0.0000" not in text
    assert text.splitlines()[2].endswith("         3")


def test_progress_off_a_terminal_is_one_line_per_10_percent():
    stream = io.StringIO()
    bar = Progress("co-simulation", 1000, stream)
    for k in range(1, 1001):
        bar.update(k, f"t = {k}")
    lines = stream.getvalue().splitlines()
    assert [int(line.split()[1]) for line in lines] == list(range(0, 101, 10)), lines
    assert "\r" not in stream.getvalue()
