#!/usr/bin/env bash
# tools/reproduce_docs.sh --quick writes every results page and docs image from a build,
# and the docs hold nothing it does not write:
#   * every page of docs/results/ is one the script writes (no hand-made results page);
#   * every image in docs/images/ is one the script writes (no image that can go stale);
#   * every image the README and the docs link exists.
#   reproduce_docs_test.sh BUILD_DIR SOURCE_DIR OUT_DIR
set -euo pipefail
build=$1 source=$2 out=$3
bash "$source/tools/reproduce_docs.sh" --quick --build "$build" --out "$out"

fail=0
for page in "$source"/docs/results/*.md; do
  name=$(basename "$page")
  [ -s "$out/docs/results/$name" ] || { echo "FAIL: docs/results/$name is not written by tools/reproduce_docs.sh"; fail=1; }
done
for image in "$source"/docs/images/*; do
  name=$(basename "$image")
  [ -s "$out/docs/images/$name" ] || { echo "FAIL: docs/images/$name is not written by tools/reproduce_docs.sh"; fail=1; }
done
for page in "$out"/docs/results/*.md; do
  name=$(basename "$page")
  [ -s "$source/docs/results/$name" ] || { echo "FAIL: the script writes docs/results/$name, which the repository lacks"; fail=1; }
  grep -q "^Written by \`tools/reproduce_docs.sh --quick\` at commit " "$page" || { echo "FAIL: $name does not say who wrote it"; fail=1; }
  grep -q "^This page's commands took [0-9]* s of wall time" "$page" || { echo "FAIL: $name does not give its wall time"; fail=1; }
done
cd "$source"
for doc in README.md docs/*.md docs/results/*.md; do
  for link in $(grep -o '([^)]*images/[^)]*\.png)' "$doc" | tr -d '()'); do
    target=$(realpath -m "$(dirname "$doc")/$link")
    [ -f "$target" ] || { echo "FAIL: $doc links $link, which does not exist"; fail=1; }
  done
done
[ $fail = 0 ] && echo "every results page and image is written by tools/reproduce_docs.sh"
exit $fail
