#!/usr/bin/env bash
# Installs what is missing, configures and builds protean into build/ (Release).
# Safe to run again: each step only does what is left to do.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${PROTEAN_CMAKE_ARGS:-} >/dev/null
cmake --build build -j "$(nproc)"
