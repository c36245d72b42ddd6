#include "sim/robot/mesh_uri.hpp"

namespace protean::sim {

std::optional<std::filesystem::path> resolve_mesh_uri(const std::string& uri, const std::filesystem::path& urdf_dir,
                                                      const std::vector<std::string>& package_paths) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const auto& folder : package_paths) {
      const fs::path root(folder);
      if (fs::is_regular_file(root / package / inside, ec)) return root / package / inside;
      if (root.filename() == package && fs::is_regular_file(root / inside, ec)) return root / inside;
    }
    return std::nullopt;
  }
  fs::path path = uri.rfind(file_scheme, 0) == 0 ? fs::path(uri.substr(file_scheme.size())) : fs::path(uri);
  if (path.is_relative()) path = urdf_dir / path;
  if (fs::is_regular_file(path, ec)) return path;
  return std::nullopt;
}

}  // namespace protean::sim
