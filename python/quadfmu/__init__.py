"""quadfmu's Python side: the co-simulation master and runners, SSP and container packaging,
metrics and figures, follow-bench, linearization, trim and loop margins, demos and doc helpers.

The FMUs are built into ``dist/fmi2`` and ``dist/fmi3`` by ``cargo run --release -p fmu-build``.
"""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"


def fmu_path(model: str = "Quadrotor", version: str = "fmi3") -> pathlib.Path:
    """The built FMU of `model` for FMI `version` ('fmi2' or 'fmi3')."""
    return DIST / version / f"{model}.fmu"


def report_main(argv, doc: str, seconds: float, out_name: str, produce) -> int:
    """The command line of a timing report (`peers`, `floor`): --seconds of simulated time,
    --out for the markdown `produce(seconds)` returns, which is also printed."""
    from .cli import parser as make_parser

    parser = make_parser(doc, None)
    parser.add_argument("--seconds", type=float, default=seconds, help="simulated time per run [s]")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "results" / out_name, help="the markdown file to write")
    args = parser.parse_args(argv)
    text = produce(args.seconds)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)
    return 0
