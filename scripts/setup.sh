#!/usr/bin/env bash
# Installs what the main job and the tests need: the Python venv with pinned packages (fmpy,
# numpy, matplotlib, pytest, jsonschema, ...), the project's Python package, the pinned zig and
# cargo-zigbuild that fmu-build links the library with for glibc 2.17 (fmu-build/requirements.txt),
# and Debian's ffmpeg for the animated top view (through apt, as root or with sudo, only when it
# is missing; without it the animation is a GIF). Rust crates are fetched by cargo. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v ffmpeg >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  { $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q ffmpeg; } \
    || echo "setup.sh: could not install ffmpeg; the animation will be a GIF" >&2
fi
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r py-tests/requirements.txt \
  -r fmu-build/requirements.txt
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps -e python
