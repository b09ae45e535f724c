"""The learning-curve figure reads `examples/q_learning_curve.rs`'s CSV columns and draws every
seed asked for (the training itself is tested in Rust: planning::q_learning::tests)."""

import pytest

from quadfmu.report.learning_curve import learning_curve_figure, read_curve

HEADER = "episode_end,mean_reward,min_reward,max_reward,mean_moves,positive_share\n"


def test_the_curves_are_read_by_column_and_drawn_per_seed(tmp_path):
    for seed in (1, 2, 10):
        (tmp_path / f"curve-{seed}.csv").write_text(HEADER + "1000,-70.5,-160,-54,14.3,0\n2000,12.25,-140,46.6,51.3,0.84\n")
    curve = read_curve(tmp_path / "curve-1.csv")
    assert curve["episode_end"] == [1000.0, 2000.0] and curve["mean_reward"] == [-70.5, 12.25]
    assert curve["positive_share"] == [0.0, 0.84]
    out = learning_curve_figure(tmp_path, tmp_path / "curve.png", [1, 2])
    assert out.stat().st_size > 10_000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # a seed asked for and not there is an error, not a silent gap
    with pytest.raises(FileNotFoundError):
        learning_curve_figure(tmp_path, tmp_path / "missing.png", [3])
