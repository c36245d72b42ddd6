#!/usr/bin/env bash
# Generated patrol worlds with FTOs on: every world feasible without FTOs must complete
# every one of its eight Table-1 timings with no collision, inside its workspace.
#   tools/traps/patrol_check.sh N SEED OUT [PROTEAN]
# writes OUT/worlds (8 N scenario files), OUT/feasible (the FTO-free runs), OUT/fto (the
# FTO runs) and OUT/check.txt; exit 1 when any feasible world misses. About 10 minutes
# for 200 worlds on two cores.
set -euo pipefail
n=$1; seed=$2; out=$3
here=$(cd "$(dirname "$0")" && pwd)
protean=${4:-$here/../../build/bin/protean}
rm -rf "$out/worlds" "$out/feasible" "$out/fto" && mkdir -p "$out/worlds"
python3 "$here/patrol_worlds.py" generate "$n" "$seed" "$out/worlds"
# Feasibility: each world once, without FTOs (the case-1 file; the timings differ only in FTOs).
"$protean" compare "$out"/worlds/*_case1.yaml --avoiders tangent_bug --out "$out/feasible" --quiet \
  --set fto.enabled=false
"$protean" compare "$out"/worlds/*.yaml --avoiders tangent_bug --out "$out/fto" --quiet
python3 "$here/patrol_worlds.py" check "$out/feasible/compare.csv" "$out/fto/compare.csv" | tee "$out/check.txt"
exit "${PIPESTATUS[0]}"
