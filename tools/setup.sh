#!/usr/bin/env bash
# Installs what is missing, configures and builds protean into build/ (Release).
# Safe to run again: each step only does what is left to do.
#   bash tools/setup.sh            everything (the program, the tests, their tools)
#   bash tools/setup.sh protean    the program only (what `protean run` needs): faster
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$#" -gt 0 ]; then bash tools/install_deps.sh --program-only; else bash tools/install_deps.sh; fi
# A unity build (six files a unit) parses the shared headers (Bullet, Eigen, CLI11,
# Catch2) a sixth as often: a fresh build takes half the CPU time. Outputs are the same
# byte for byte (-ffp-contract=off). Building by hand without it rebuilds less after an edit.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=6 \
  ${PROTEAN_CMAKE_ARGS:-} >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
