#!/usr/bin/env bash
# valgrind memcheck over instantiate / simulate / serialize / free of every FMU, CYCLES times
# each (default 1000): fails on any invalid read or write and any definite or indirect leak.
set -euo pipefail
cd "$(dirname "$0")/.."
cycles="${1:-1000}"
cargo build --release --example lifecycle
valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 \
  target/release/examples/lifecycle "$cycles"
