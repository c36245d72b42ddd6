#!/usr/bin/env bash
# The fuzz runner on a target that fails on purpose must exit 1 (a failure, not the
# skip code 77 and not success) and keep the reproducer.
#   finding_fails_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
build_dir=$(realpath -m "$2")
rm -f "$build_dir"/crash-*
bash "$1/tests/fuzz/run_fuzzer.sh" "$1" "$2" 30 protean_crashing_fuzzer
status=$?
if ((status != 1)); then
  echo "the runner exited $status on a crashing target; expected 1"
  exit 1
fi
if ! ls "$build_dir"/crash-* >/dev/null 2>&1; then
  echo "the reproducer was not kept in $build_dir"
  exit 1
fi
echo "a finding fails the test and its reproducer is kept"
