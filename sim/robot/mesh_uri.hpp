#pragma once
// Where a URDF's mesh URI points on this machine.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace protean::sim {

/// `package://NAME/path` in one of `package_paths` (a folder holding NAME/path, or a
/// folder itself named NAME holding path), `file:///abs/path`, or a path relative to
/// `urdf_dir`. Nothing when no such file exists.
std::optional<std::filesystem::path> resolve_mesh_uri(const std::string& uri, const std::filesystem::path& urdf_dir,
                                                      const std::vector<std::string>& package_paths);

}  // namespace protean::sim
