"""Seed 002's learning curves (section 4.1, "convergence in the total reward per episode"): the
total reward per episode of the leader's Q-learning, per bin of 1000 episodes (mean, and the
bin's range shaded), and the share of episodes with a positive total (each reached the goal), one
line per seed. The CSVs are `examples/q_learning_curve.rs`'s."""

from __future__ import annotations

import csv
import pathlib

from quadfmu.report.controller_figures import _save
from quadfmu.report.figures import _pyplot


def read_curve(path) -> dict[str, list[float]]:
    """One curve file as columns of floats."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def learning_curve_figure(folder, out, seeds) -> pathlib.Path:
    """The figure of `folder`'s `curve-<seed>.csv` for each of `seeds` (in that order; other
    files in the folder are left out), written to `out` (PNG)."""
    folder = pathlib.Path(folder)
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for seed in seeds:
        c = read_curve(folder / f"curve-{seed}.csv")
        episodes = c["episode_end"]
        line, = top.plot(episodes, c["mean_reward"], lw=1, label=f"seed {seed}")
        top.fill_between(episodes, c["min_reward"], c["max_reward"], color=line.get_color(), alpha=0.12, lw=0)
        bottom.plot(episodes, c["positive_share"], lw=1, color=line.get_color(), label=f"seed {seed}")
    top.set_ylabel("total reward per episode\n(mean of 1000; range shaded)")
    top.axhline(0.0, color="0.5", lw=0.5)
    top.legend(loc="lower right", fontsize=8)
    bottom.set_ylabel("share of episodes\nwith a positive total")
    bottom.set_xlabel("episode")
    bottom.set_ylim(-0.02, 1.02)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    return _save(fig, out, "Q-learning of the virtual leader, seed 002's grid and parameters (alpha 0.1, gamma 0.8, epsilon 0.1)")
