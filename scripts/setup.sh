#!/usr/bin/env bash
# Installs what the main job and the tests need: the Python venv with pinned packages (fmpy,
# numpy, matplotlib, pytest, ...) and the project's Python package. Rust crates are fetched by
# cargo itself. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r py-tests/requirements.txt
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps -e python
