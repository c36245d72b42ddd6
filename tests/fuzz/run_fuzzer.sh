#!/usr/bin/env bash
# Builds the scenario fuzzer with clang (libFuzzer, AddressSanitizer, UBSan) in its own
# build folder and runs it for a bounded time on a seed corpus from worlds/ and the
# malformed corpus. Any crash, sanitizer report, uncaught exception, leak or hang fails
# (exit 1, the reproducer kept in BUILD_DIR); only a missing clang skips (exit 77, and
# not on CI). libFuzzer's own exit code for a finding is 77 too: it is set to 10 here,
# so that no finding can ever read as a skip.
#   run_fuzzer.sh SOURCE_DIR BUILD_DIR SECONDS [TARGET]
set -euo pipefail
source_dir=$(realpath "$1")
build_dir=$(realpath -m "$2")
seconds=${3:-60}
target=${4:-protean_scenario_fuzzer}
if ! command -v clang++ >/dev/null; then
  echo "needs clang++ with libFuzzer (Debian: clang-14, libclang-rt-14-dev)"
  [[ -n ${PROTEAN_CI:-} ]] && exit 1 || exit 77
fi
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DPROTEAN_FUZZ=ON -DPROTEAN_SANITIZER_TEST=OFF -DPROTEAN_PYTHON=OFF -DPROTEAN_ROS=OFF \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=6 >"$build_dir.configure.log" 2>&1 ||
    { cat "$build_dir.configure.log"; exit 1; }
fi
cmake --build "$build_dir" -j2 --target "$target" >"$build_dir.build.log" 2>&1 ||
  { tail -30 "$build_dir.build.log"; exit 1; }

work=$(mktemp -d /tmp/protean-fuzz.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/seeds"
cp "$source_dir"/worlds/*.yaml "$source_dir"/tests/data/bad/*.yaml "$work/seeds/"
# Seeds with overrides, so the --set parser is in play from the start.
printf '%s\n#--set\n%s\n%s\n' "$(cat "$source_dir/worlds/paper_empty.yaml")" "ground.friction=0.3" "obstacles.0.size_m=[1, 1, 1]" \
  >"$work/seeds/with_sets.yaml"
printf 'version: 1\n#--set\nsensor.ray_count=72\nfto.seed_xy=[0.2, 0.3]\nmission.waypoints_m=[[1, 1], [2, 2]]\n' \
  >"$work/seeds/sets_only.yaml"
cd "$work"
status=0
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  "$build_dir/bin/$target" -max_total_time="$seconds" -max_len=8192 -timeout=20 -rss_limit_mb=2048 \
  -error_exitcode=10 -timeout_exitcode=11 -print_final_stats=1 "$work/corpus" "$work/seeds" >"$work/fuzz.log" 2>&1 ||
  status=$?
tail -25 "$work/fuzz.log"
if ((status != 0)); then
  cp "$work"/crash-* "$work"/timeout-* "$work"/leak-* "$work"/oom-* "$build_dir/" 2>/dev/null || true
  echo "the fuzzer found a failing input (exit $status); the reproducer is in $build_dir:"
  ls "$build_dir"/crash-* "$build_dir"/timeout-* "$build_dir"/leak-* "$build_dir"/oom-* 2>/dev/null || true
  exit 1
fi
