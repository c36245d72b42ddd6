#pragma once
// Where protean finds the worlds, robots and meshes it ships, wherever it runs from: the
// build tree, an install prefix (cmake --install, the Debian package) or a Python wheel.

#include <filesystem>
#include <vector>

namespace protean::sim::scenario {

/// The folder of the shipped worlds (with robots/ and meshes/ in it), the first of
/// worlds_dir_candidates() that holds paper_empty.yaml; the source tree's worlds/ when
/// none does (a path that then does not exist, named by the errors that follow).
std::filesystem::path worlds_dir();

/// Where worlds_dir() looks, in order:
///   1. $PROTEAN_WORLDS_DIR, when set;
///   2. share/protean/worlds beside or above the file this code was loaded from (F): for
///      the program P/bin/protean that is P/share/protean/worlds; for the Python module
///      .../protean/_core.so, .../protean/share/protean/worlds (a wheel) or
///      P/share/protean/worlds four folders up (P/lib/python3/dist-packages/protean);
///   3. the source tree's worlds/, only while F is inside the build tree it was built in;
///   4. the prefix protean was configured to install into (CMAKE_INSTALL_PREFIX, /usr for
///      the Debian package): what a program of one's own linked with protean::sim finds.
std::vector<std::filesystem::path> worlds_dir_candidates();

/// The file this code was loaded from: the program, or the shared library (the Python
/// module) it is linked into.
std::filesystem::path code_file();

/// A scenario named on a command line: `path` itself when it exists or names a folder;
/// else, for a bare name such as paper_empty or paper_empty.yaml, the shipped world of that
/// name in worlds_dir() when there is one; else `path` (whose loading then fails).
std::filesystem::path resolve_scenario_path(const std::filesystem::path& path);

}  // namespace protean::sim::scenario
