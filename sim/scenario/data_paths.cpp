#include "sim/scenario/data_paths.hpp"

#include <dlfcn.h>

#include <cerrno>
#include <cstdlib>
#include <string>
#include <system_error>

namespace protean::sim::scenario {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarkerFile = "paper_empty.yaml";  ///< a worlds folder holds it

/// Whether `inner` is `outer` or lies inside it (both absolute and normal).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

}  // namespace

fs::path code_file() {
  Dl_info info{};
  std::error_code error;
  // The program itself: dladdr names it by argv[0], which need not be a path.
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (dladdr(reinterpret_cast<void*>(&code_file), &info) != 0 && info.dli_fname != nullptr &&
      std::string(info.dli_fname) != program_invocation_name) {
    const fs::path library = fs::weakly_canonical(info.dli_fname, error);
    if (!error) return library;
  }
  return self;
}

std::vector<fs::path> worlds_dir_candidates() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("PROTEAN_WORLDS_DIR"); env != nullptr && *env != '\0') candidates.emplace_back(env);
  const fs::path file = code_file();
  const fs::path folder = file.parent_path();
  const fs::path share = fs::path("share") / "protean" / "worlds";
  candidates.push_back((folder.parent_path() / share).lexically_normal());    // P/bin/protean
  candidates.push_back((folder / share).lexically_normal());                  // a wheel's protean/_core.so
  candidates.push_back((folder / "../../../.." / share).lexically_normal());  // P/lib/python3/dist-packages/protean
  if (within(file.lexically_normal(), fs::path(PROTEAN_BUILD_DIR).lexically_normal()))
    candidates.emplace_back(PROTEAN_SOURCE_WORLDS_DIR);
  candidates.emplace_back(PROTEAN_INSTALL_WORLDS_DIR);
  return candidates;
}

fs::path worlds_dir() {
  const auto candidates = worlds_dir_candidates();
  for (const fs::path& dir : candidates) {
    std::error_code error;
    if (fs::is_regular_file(dir / kMarkerFile, error)) return dir;
  }
  return fs::path(PROTEAN_SOURCE_WORLDS_DIR);
}

fs::path resolve_scenario_path(const fs::path& path) {
  std::error_code error;
  if (path.empty() || fs::exists(path, error) || path.has_parent_path()) return path;
  const fs::path dir = worlds_dir();
  for (const fs::path& name : {path, fs::path(path.string() + ".yaml")}) {
    if (fs::is_regular_file(dir / name, error)) return dir / name;
  }
  return path;
}

}  // namespace protean::sim::scenario
