#!/usr/bin/env bash
# Random trap worlds, each with the outcome a complete avoider must have: TangentBug on
# the real physics must have it in every one (reach it, or find it unreachable), with no
# collision. Arguments: protean executable, source dir, scratch dir.
set -uo pipefail
exe=$1; src=$2; out=$3
rm -rf "$out" && mkdir -p "$out/worlds" || exit 1
python3 "$src/tools/traps/trap_worlds.py" random 24 500 "$out/worlds" || exit 1
"$exe" compare "$out"/worlds/*.yaml --avoiders tangent_bug --out "$out/cmp" --quiet --set output.render=false || exit 1
python3 "$src/tools/traps/trap_worlds.py" check "$out/cmp/compare.csv" "$out"/worlds/*.yaml
