"""`python -m quadfmu.cli.scaling_dask --quick` (the Dask sweep's scaling) runs end to end: the
serial and distributed sweeps give the same rows, every table has its rows, every figure is
finite and positive. No wall-time thresholds."""

import math
import re

from quadfmu.bench.scaling_dask import FORMULA, estimate, same_rows
from quadfmu.cli import scaling_dask


def table(text: str, header: str) -> list[list[str]]:
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([cell.strip() for cell in line.strip("|").split("|")])
    return rows


def positive(cell: str) -> bool:
    x = float(cell)
    return math.isfinite(x) and x > 0


def test_quick_run_fills_every_table(tmp_path):
    out = tmp_path / "scaling_dask.md"
    assert scaling_dask.main(["--quick", "--out", str(out)]) == 0  # 0: the cluster rows equal the serial rows
    text = out.read_text()
    sweeps = table(text, "| run |")
    assert [r[1] for r in sweeps] == ["1 (this process)", "1", "2"]
    assert all(r[-1] == "identical" for r in sweeps[1:])
    assert all(positive(r[k]) for r in sweeps for k in (2, 3, 4))
    assert all(positive(r[5]) for r in sweeps[1:])
    overhead = table(text, "| workers | trivial tasks |")
    assert [r[0] for r in overhead] == ["1", "2"] and all(positive(r[3]) for r in overhead)
    estimates = table(text, "| task list |")
    assert len(estimates) == 2 and all(positive(c) for r in estimates for c in r[1:])
    assert FORMULA in text and "an estimate" in text
    assert re.search(r"S = [0-9.]+ s, o = [0-9.]+ ms", text)


def test_estimate_is_amdahl_with_whole_tasks():
    assert estimate(100, 64, 2.0, 0.001, 1.0) == 2.0 + 0.1 + 2 * 1.0
    assert estimate(128, 64, 0.0, 0.0, 0.5) == 1.0
    assert estimate(10, 1, 0.0, 0.0, 1.0) == 10.0


def test_same_rows_takes_nan_as_equal():
    nan = float("nan")
    assert same_rows([{"a": 1.0, "b": nan}], [{"a": 1.0, "b": nan}])
    assert not same_rows([{"a": 1.0}], [{"a": 2.0}])
    assert not same_rows([{"a": 1.0}], [])
