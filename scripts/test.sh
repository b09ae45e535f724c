#!/usr/bin/env bash
# Every test: formatting and lints, the FMU build, Rust unit and integration tests (including
# the modelDescription drift check), and the Python tests against the built FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/setup-test-tools.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo run --release -p fmu-build
cargo test --workspace --release
scripts/memcheck.sh 100
.venv/bin/python -m quadfmu.docs --check
.venv/bin/python -m pytest -q py-tests
