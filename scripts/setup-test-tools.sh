#!/usr/bin/env bash
# Installs the tools only the tests need, beside the venv of setup.sh:
# - Debian packages: libclang-dev (bindgen, for fmi-sim's fmi-sys) and valgrind (memcheck);
# - fmi-sim 0.7.0 from crates.io (rust-fmi's simulator: the second, independent importer),
#   into .tools/bin. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
need=()
dpkg -s libclang-dev >/dev/null 2>&1 || need+=(libclang-dev)
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${need[@]}"
fi
if [ ! -x .tools/bin/fmi-sim ]; then
  cargo install fmi-sim --version 0.7.0 --locked --root .tools
fi
