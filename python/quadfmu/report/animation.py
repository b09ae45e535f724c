"""An animated top view of a recorded run: the person and the drone (its radius to scale) moving
over the scene, their trails, the setpoint, and the drone's body turning red in contact. MP4
through ffmpeg when it is installed (scripts/setup.sh installs Debian's), a GIF through Pillow
otherwise."""

from __future__ import annotations

import pathlib
import textwrap

import numpy as np

from quadfmu.report.metrics import clearance_surface
from quadfmu.report.scene_plot import draw_scene
from quadfmu.report.top_view import data_limits
from quadfmu.sim.roles import Loop, prefixes


def animate(r: np.ndarray, scene: dict, out: pathlib.Path, scenario, frame_dt: float = 0.2, speedup: float = 2.0,
            loop: Loop | None = None) -> pathlib.Path:
    """Writes top_view.mp4 (or top_view.gif) into `out`: a frame every `frame_dt` s of
    simulated time, played `speedup` times faster than real time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation
    from matplotlib.patches import Circle

    t = r["time"]
    frames = np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, frame_dt))
    p, c, h, _ = prefixes(loop)
    surface = clearance_surface(r, scenario, loop)
    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    draw_scene(ax, scene)
    (x0, x1), (y0, y1) = data_limits(r, scene, loop=loop)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.plot(*scene["person"]["goal"], "*", color="k", ms=12)
    ax.set_title("\n".join(textwrap.wrap(scenario.label(), 70)), fontsize=9)
    person_trail, = ax.plot([], [], color="tab:green", lw=1.5)
    drone_trail, = ax.plot([], [], color="tab:blue", lw=1.0)
    person, = ax.plot([], [], "o", color="tab:green", ms=7, label="person")
    setpoint, = ax.plot([], [], "+", color="k", ms=9, label="setpoint")
    body = ax.add_patch(Circle((r[p + "x"][0], r[p + "y"][0]), scenario.drone_radius, color="tab:blue",
                               alpha=0.6, label=f"drone (radius {scenario.drone_radius:g} m)"))
    clock = ax.text(0.98, 0.02, "", transform=ax.transAxes, ha="right", fontsize=9)
    ax.legend(loc="upper left", fontsize=7)
    fig.tight_layout()

    def draw(i):
        k = frames[i]
        person_trail.set_data(r[h + "x"][:k + 1], r[h + "y"][:k + 1])
        drone_trail.set_data(r[p + "x"][:k + 1], r[p + "y"][:k + 1])
        person.set_data([r[h + "x"][k]], [r[h + "y"][k]])
        setpoint.set_data([r[c + "setpoint_x"][k]], [r[c + "setpoint_y"][k]])
        body.center = (r[p + "x"][k], r[p + "y"][k])
        body.set_color("red" if surface[k] < 0 else "tab:purple" if r[c + "blocked"][k] > 0.5 else "tab:blue")
        clock.set_text(f"t = {t[k]:5.1f} s   clearance {surface[k]:+.2f} m")
        return person_trail, drone_trail, person, setpoint, body, clock

    movie = animation.FuncAnimation(fig, draw, frames=len(frames), blit=True)
    fps = speedup / frame_dt
    if animation.writers.is_available("ffmpeg"):
        path = out / "top_view.mp4"
        movie.save(path, writer=animation.FFMpegWriter(fps=fps, bitrate=1200), dpi=90)
    else:
        path = out / "top_view.gif"
        movie.save(path, writer=animation.PillowWriter(fps=fps), dpi=70)
    plt.close(fig)
    return path
