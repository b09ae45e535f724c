"""Generates docs/fmus/<Model>.md, each FMU's interface table (parameters, inputs, outputs, with
units, start values and descriptions), from the checked-in modelDescription/fmi3/*.xml files.

    python -m quadfmu.cli.docs            # rewrite docs/fmus/
    python -m quadfmu.cli.docs --check    # exit 1 if a file in docs/fmus/ is stale, missing or extra
"""

from __future__ import annotations

import sys

from quadfmu.cli import options
from quadfmu.report.docs import FOLDER, render, stale


def main(argv: list[str] | None = None) -> int:
    parser = options.parser(__doc__, "python -m quadfmu.cli.docs")
    parser.add_argument("--check", action="store_true", help="only check that docs/fmus/ is current (exit 1 if not)")
    args = parser.parse_args(argv)
    if args.check:
        wrong = stale()
        if wrong:
            print(f"docs/fmus/ is stale ({', '.join(wrong)}): run python -m quadfmu.cli.docs", file=sys.stderr)
            return 1
        return 0
    FOLDER.mkdir(parents=True, exist_ok=True)
    for p in FOLDER.glob("*.md"):
        p.unlink()
    for name, text in render().items():
        (FOLDER / name).write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
