#!/usr/bin/env bash
# Installs what is missing, configures and builds protean into build/ (Release).
# Safe to run again: each step only does what is left to do.
#   bash tools/setup.sh            everything (the program, the tests, their tools)
#   bash tools/setup.sh protean    the program only (what `protean run` needs): faster
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${PROTEAN_CMAKE_ARGS:-} >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
