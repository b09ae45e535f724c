#!/usr/bin/env bash
# The main job: build every FMU (dist/fmi2, dist/fmi3) and run the default scenario.
# The scenario: the four FMUs co-simulated through forest-sparse (python/quadfmu/cli/run.py: metrics,
# figures, the animated top view), the loop margins from the linearized FMUs
# (python/quadfmu/analysis/loops.py), then the Quadrotor hover-then-step demo; results go to results/
# (replaced on every run: --force).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --release -p fmu-build
.venv/bin/python -m quadfmu.cli.ssp
.venv/bin/python -m quadfmu.cli.container
.venv/bin/python -m quadfmu.cli.run --out results --force
.venv/bin/python -m quadfmu.cli.loops --out results
.venv/bin/python -m quadfmu.cli.demo --out results
