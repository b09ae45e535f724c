#!/usr/bin/env bash
# Every test: formatting and lints, the FMU build, Rust unit and integration tests (including
# the modelDescription drift check), memcheck, and the Python tests against the built FMUs.
#   scripts/test.sh           everything (first run on a clean clone about 16 min, of which
#                             building fmi-sim is about 10; setup may call apt as root)
#   scripts/test.sh --quick   the Python side only, against the FMUs already in dist/: the docs
#                             check and pytest (about 4.5 min); no setup, no Rust, no memcheck
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--quick" ]; then
  .venv/bin/python -m quadfmu.cli.docs --check
  exec .venv/bin/python -m pytest -q py-tests
fi
scripts/setup.sh
scripts/setup-test-tools.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo run --release -p fmu-build
cargo test --workspace --release
scripts/memcheck.sh 100
.venv/bin/python -m quadfmu.cli.docs --check
.venv/bin/python -m pytest -q py-tests
