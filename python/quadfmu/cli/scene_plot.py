"""Top views of a scene with paths drawn on it.

    python -m quadfmu.cli.scene_plot SCENE.json PATH.csv OUT.png   # paths from `person-path`
"""

from __future__ import annotations

import sys

from quadfmu.cli import options
from quadfmu.report.scene_plot import plot_paths


def main(argv: list[str] | None = None) -> int:
    p = options.parser(__doc__, "python -m quadfmu.cli.scene_plot")
    p.add_argument("scene", help="the scene JSON file")
    p.add_argument("paths", help="the paths' CSV, as `person-path` writes it")
    p.add_argument("out", help="the PNG to write")
    args = p.parse_args(argv)
    plot_paths(args.scene, args.paths, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
