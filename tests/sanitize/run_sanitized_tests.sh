#!/usr/bin/env bash
# Builds the fast test binaries with AddressSanitizer (leak checks on) and
# UndefinedBehaviorSanitizer in their own build folder and runs them: any report fails.
# (The render and CLI tests are left out: OSMesa's LLVM is not ours to sanitize, and the
# CLI tests run the release binary.)
#   run_sanitized_tests.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$(realpath "$1")
build_dir=$(realpath -m "$2")
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  # -O1 -g1: the sanitizers' reports keep their lines, and the tree builds in half the
  # time of -O2 -g (the test code itself at -O0, Catch2's main unsanitized: tests/CMakeLists.txt).
  # A unity build (six files a unit) parses the shared headers (Bullet, Eigen, Catch2) a
  # sixth as often: the libraries build in 58 % of the CPU time. This tree only runs tests.
  cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DPROTEAN_SANITIZE=ON -DPROTEAN_SANITIZER_TEST=OFF -DPROTEAN_PYTHON=OFF -DPROTEAN_ROS=OFF \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=6 \
    >"$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
fi
binaries=(protean_scenario_tests protean_controllers_tests protean_sim_tests protean_scenario_run_tests)
cmake --build "$build_dir" -j2 --target "${binaries[@]}" >"$build_dir.build.log" 2>&1 ||
  { tail -30 "$build_dir.build.log"; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The whole-run expectations (40-lap runs, ten of them for the reference statistics) and
# the strategies' mission runs (about a hundred runs; the strategies themselves are
# sanitized through protean_controllers_tests) run the code paths the other scenario tests
# run, for minutes under the sanitizers: left out. So are the team studies of
# protean_sim_tests ([heavy]: some twenty team runs; one small team run stays in).
# The two long binaries run side by side (a core each), then the two short ones.
sanitized() {
  local binary=$1 start=$SECONDS args=()
  [[ $binary == protean_scenario_run_tests ]] && args=("~[expectations]~[strategies]")
  [[ $binary == protean_sim_tests ]] && args=("~[heavy]~[.]")  # a spec of exclusions alone also takes in the hidden [.slow] ones
  if "$build_dir/bin/$binary" "${args[@]}" >"$build_dir/$binary.log" 2>&1; then
    printf '%-30s clean (%d s)\n' "$binary" $((SECONDS - start)) >"$build_dir/$binary.verdict"
  else
    { echo "$binary: FAILED under the sanitizers:"; tail -40 "$build_dir/$binary.log"; } >"$build_dir/$binary.verdict"
    return 1
  fi
}
failed=0
pids=()
for binary in protean_scenario_run_tests protean_sim_tests; do
  sanitized "$binary" &
  pids+=($!)
done
for binary in protean_scenario_tests protean_controllers_tests; do sanitized "$binary" || failed=1; done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
for binary in "${binaries[@]}"; do cat "$build_dir/$binary.verdict"; done
exit $failed
