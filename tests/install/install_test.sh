#!/usr/bin/env bash
# protean installed as a user installs it, with the clone out of sight: cmake --install into
# a temporary prefix P, then, in a mount namespace where the source and build trees are
# empty folders (unshare; where no namespace can be made, the same checks run with the
# clone in view, and the worlds must still come from P),
#   P/bin/protean --version, run paper_empty --laps 1 (and export it as a bag, with the ROS
#   module), table1 --engine kinematic --cases 1 --laps 2;
#   examples/plugin built against P with only CMAKE_PREFIX_PATH=P, and with pkg-config;
#   a run whose avoider is the plugin's (its lap completes), one under the plugin's FTO
#   source, and the plugin's names in `protean schema`;
#   the Python module from P/lib/python3/dist-packages, by world name.
# usage: install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/protean-install-test.XXXXXX)
trap 'rm -rf "$work"' EXIT

hide=1
if ! unshare --mount true 2>/dev/null; then
  echo "install_test: no mount namespace here (unshare --mount): the checks run with the clone in view"
  hide=0
fi

prefix="$work/P"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
cp -r "$source_dir/examples/plugin" "$work/plugin-src"
cp -r "$source_dir/tests/install/sim_program" "$work/sim-program-src"

cat >"$work/checks.sh" <<'CHECKS'
set -euo pipefail
work=$1 prefix=$1/P source_dir=$2 build_dir=$3 hide=$4
if [ "$hide" = 1 ]; then
  # Out of sight: the clone and its build become empty folders for this process.
  mount -t tmpfs protean-hidden "$source_dir"
  if [ -d "$build_dir" ] && [ "${build_dir#"$source_dir"/}" = "$build_dir" ]; then mount -t tmpfs protean-hidden "$build_dir"; fi
  [ -z "$(ls -A "$source_dir")" ] || { echo "FAIL: the source tree is still visible"; exit 1; }
fi
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$prefix/bin/protean" --version | tee version.txt
grep -q "^protean [0-9][0-9.]* (commit [^)]*)$" version.txt || fail "--version names no version and commit"
grep -q "^built with .*bullet [0-9].*yaml-cpp [0-9]" version.txt || fail "--version names no library versions"
grep -q "worlds: $prefix/share/protean/worlds" version.txt || fail "the worlds are not found under the prefix"

"$prefix/bin/protean" run paper_empty --laps 1 --quiet --out "$work/run"
grep -q '"laps_completed": 1' "$work/run/summary.json" || fail "paper_empty did not complete its lap"
grep -q "\"protean\": \"$(sed -n 's/^protean \([^ ]*\).*/\1/p' version.txt)\"" "$work/run/summary.json" ||
  fail "summary.json does not record the version"
[ -s "$work/run/trajectory.png" ] || fail "no trajectory image"
# The ROS module, when this build has one: export loads it from the prefix.
if ls "$prefix"/lib*/protean/libprotean_ros_commands.so >/dev/null 2>&1 || ls "$prefix"/lib/*/protean/libprotean_ros_commands.so >/dev/null 2>&1; then
  "$prefix/bin/protean" export "$work/run" --bag "$work/run.bag" >export.txt
  grep -q "trajectory.csv (.*byte for byte" export.txt || fail "protean export did not check the run made again"
  [ -s "$work/run.bag" ] || fail "protean export wrote no bag"
  [ -x "$(ls "$prefix"/lib*/protean/ros/protean/protean_fto_filter "$prefix"/lib/*/protean/ros/protean/protean_fto_filter 2>/dev/null | head -1)" ] ||
    fail "the FTO filter node is not installed in its package folder"
fi
"$prefix/bin/protean" table1 --engine kinematic --cases 1 --laps 2 --out "$work/table1" >table1.txt
grep -q "case" table1.txt || fail "table1 printed no table"

# The example plugin, out of tree: only CMAKE_PREFIX_PATH says where protean is.
cmake -S "$work/plugin-src" -B "$work/plugin-build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/plugin-build" >/dev/null
plugin="$work/plugin-build/libexample_plugin.so"
"$prefix/bin/protean" run paper_empty --laps 1 --quiet --no-render --plugin "$plugin" \
  --set controller.avoider=example_cautious --set strategy.name=none --out "$work/plugin-run"
grep -q '"laps_completed": 1' "$work/plugin-run/summary.json" || fail "the plugin's avoider did not complete a lap"
grep -q ",cautious," "$work/plugin-run/trajectory.csv" || fail "the plugin's avoider did not drive"
"$prefix/bin/protean" run paper_empty --laps 1 --quiet --no-render --plugin "$plugin" \
  --set strategy.name=example_metronome --out "$work/metronome-run"
grep -q '"laps_completed": 1' "$work/metronome-run/summary.json" || fail "the lap under the plugin's FTO source did not complete"
[ "$(wc -l <"$work/metronome-run/ftos.csv")" -gt 2 ] || fail "the plugin's FTO source made no FTOs"
"$prefix/bin/protean" schema --plugin "$plugin" | grep -q '| strategy | `example_speed_wave` |' ||
  fail "protean schema does not list the plugin's strategy"
# The same plugin with pkg-config and the compiler alone.
PKG_CONFIG_PATH="$prefix/lib/pkgconfig" c++ -shared -fPIC -o "$work/by-pkg-config.so" \
  $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags protean) "$work"/plugin-src/*.cpp
"$prefix/bin/protean" check paper_empty --plugin "$work/by-pkg-config.so" --set controller.avoider=example_cautious |
  grep -q "avoider 'example_cautious'" || fail "the pkg-config build is not a loadable plugin"

# A program of one's own on protean::sim. It is not installed beside P/bin, so it finds
# the worlds where PROTEAN_WORLDS_DIR says (or in the prefix protean was configured for).
cmake -S "$work/sim-program-src" -B "$work/sim-program-build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/sim-program-build" >/dev/null
PROTEAN_WORLDS_DIR="$prefix/share/protean/worlds" "$work/sim-program-build/one_lap" paper_empty "$work/sim-run" |
  tee sim-program.txt
grep -q "^completed 1$" sim-program.txt || fail "the program on protean::sim did not complete its lap"

# The Python module as installed, by world name.
if [ -d "$prefix/lib/python3/dist-packages/protean" ]; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import protean
r = protean.run('paper_empty', set={'mission.laps': 1, 'physics.engine': 'kinematic'})
assert r.summary['laps_completed'] == 1, r.summary
print('python: a lap of paper_empty by name from', protean.__file__)
"
fi
echo "install_test: every check passed"
CHECKS
if [ "$hide" = 1 ]; then
  unshare --mount --propagation private bash "$work/checks.sh" "$work" "$source_dir" "$build_dir" 1
else
  bash "$work/checks.sh" "$work" "$source_dir" "$build_dir" 0
fi
