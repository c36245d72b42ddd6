#!/usr/bin/env bash
# The code follows .clang-format: every C++ file of the repository as clang-format
# would write it. Skipped (exit 77) without clang-format, except under CI.
#   clang_format_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
format=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$format" ]; then
  [ "${PROTEAN_CI:-}" = 1 ] && { echo "FAIL: clang-format is missing (tools/install_deps.sh installs it)"; exit 1; }
  echo "skipped: no clang-format"; exit 77
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null || find sim controllers render tools tests -name '*.[ch]pp')
"$format" --dry-run --Werror "${files[@]}"
echo "${#files[@]} files follow .clang-format"
